"""The replay's viewer layout (rerun blueprint), and the generator of the shipped ``assets/replay_blueprint.rbl``.

Layout: the 3-D scene on the left, above a view of the bearing surface alone (in its own frame); on the
right, tabs of time-series plots (hip force %BW, pressure MPa, contact
area %, reserves and residual, all series) above the summary text. The time panel starts on ``cycle_pct_x100``
(the cycle in hundredths of a percent).

Regenerate the shipped file with ``python scripts/write_blueprint.py`` (writes assets/replay_blueprint.rbl).
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

import rerun.blueprint as rrb

from ..io.atomic import atomic_path
from .entities import ENTITY_CONTACT, ENTITY_PLOTS, ENTITY_SUMMARY, ENTITY_WORLD, TIMELINE_CYCLE

__all__ = ["replay_blueprint", "write_blueprint", "DEFAULT_BLUEPRINT_PATH", "main"]

DEFAULT_BLUEPRINT_PATH = Path(__file__).resolve().parents[2] / "assets" / "replay_blueprint.rbl"


def replay_blueprint(*, contact: bool = True) -> rrb.Blueprint:
    """The blueprint sent with every replay (entity paths as documented in :mod:`msk.record.rerun_log`).

    contact: include the "Bearing pressure" view of ``/world/contact`` and the pressure and contact-area plots
    (False for a replay without a contact surface, so that no view is left empty)."""
    contact_plots = [
        rrb.TimeSeriesView(name="Pressure (MPa)", origin=f"/{ENTITY_PLOTS}/pressure_mpa"),
        rrb.TimeSeriesView(name="Contact area (%)", origin=f"/{ENTITY_PLOTS}/contact_area_pct"),
    ]
    plots = rrb.Tabs(
        rrb.TimeSeriesView(name="Hip force (%BW)", origin=f"/{ENTITY_PLOTS}/hip_force_bw"),
        *(contact_plots if contact else []),
        rrb.TimeSeriesView(
            name="Reserves and residual",
            origin=f"/{ENTITY_PLOTS}",
            contents=["$origin/reserves/**", "$origin/residual/**"],
        ),
        rrb.TimeSeriesView(name="All series", origin=f"/{ENTITY_PLOTS}"),
        active_tab=0,
    )
    scene = rrb.Spatial3DView(name="Hip replay", origin=f"/{ENTITY_WORLD}")
    if contact:
        scene = rrb.Vertical(
            scene,
            # the bearing sits inside the femoral-head mesh in the whole-body view: show it on its own too
            rrb.Spatial3DView(
                name="Bearing pressure", origin=f"/{ENTITY_CONTACT}", line_grid=False,
                # bearing frame: origin at the sphere centre, +z toward the dome; look into the cup's opening
                eye_controls=rrb.EyeControls3D(position=(0.0, -0.045, -0.035), look_target=(0.0, 0.0, 0.004),
                                               eye_up=(1.0, 0.0, 0.0)),
            ),
            row_shares=[3, 2],
        )
    return rrb.Blueprint(
        rrb.Horizontal(
            scene,
            rrb.Vertical(plots, rrb.TextDocumentView(name="Summary", origin=f"/{ENTITY_SUMMARY}"), row_shares=[3, 1]),
            column_shares=[3, 2],
        ),
        rrb.TimePanel(timeline=TIMELINE_CYCLE),
        collapse_panels=False,
    )


def write_blueprint(
    path: str | os.PathLike[str] = DEFAULT_BLUEPRINT_PATH, *, application_id: str = "hipcontact"
) -> Path:
    """Write :func:`replay_blueprint` as an ``.rbl`` file (atomically); returns the path."""
    with atomic_path(path) as tmp:
        replay_blueprint().save(application_id, tmp)
    return Path(path)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Write the hip-contact replay blueprint (.rbl).")
    parser.add_argument("path", nargs="?", default=str(DEFAULT_BLUEPRINT_PATH))
    parser.add_argument("--application-id", default="hipcontact")
    args = parser.parse_args(argv)
    out = write_blueprint(args.path, application_id=args.application_id)
    print(f"wrote {out} ({out.stat().st_size} bytes)")
    return 0

