"""Regenerate assets/replay_blueprint.rbl from msk.record.blueprint.replay_blueprint()."""

from msk.record.blueprint import main

if __name__ == "__main__":
    raise SystemExit(main())
