"""The main job behind the CLI: motion -> musculoskeletal pipeline -> contact -> files and replay.

Functions here are what ``msk simulate`` / ``msk liner`` / ``msk hipstress`` run; notebooks and the sweep engine
call the stage APIs (``msk.simulate``, ``contact``) directly. Output files are written atomically.
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TextIO

from .errors import OutputExistsError

__all__ = ["prepare_output_dir", "TqdmProgress", "run_simulate", "run_liner", "run_hipstress"]


def prepare_output_dir(path: Path, *, overwrite: bool) -> Path:
    """Create ``path``; refuse a non-empty existing folder unless ``overwrite`` (then files are replaced)."""
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise OutputExistsError(f"output path {path} exists and is not a folder")
    if path.is_dir() and any(p for p in path.iterdir() if not p.name.startswith(".")) and not overwrite:
        raise OutputExistsError(f"output folder {path} is not empty; pass --overwrite to replace its results "
                                "or choose another --out")
    path.mkdir(parents=True, exist_ok=True)
    return path


class TqdmProgress:
    """A ``progress(done, total)`` callable drawing a tqdm bar on stderr (silent when disabled)."""

    def __init__(self, label: str, *, enabled: bool = True) -> None:
        self.label, self.enabled, self._bar = label, enabled, None

    def __call__(self, done: int, total: int) -> None:
        if not self.enabled:
            return
        if self._bar is None:
            from tqdm import tqdm

            self._bar = tqdm(total=total, desc=self.label, unit="frame", file=sys.stderr, leave=False)
        self._bar.n = done
        self._bar.refresh()
        if done >= total:
            self.close()

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None


def run_simulate(args, *, stream: TextIO = sys.stdout) -> dict:
    raise NotImplementedError("msk simulate is being wired to the pipeline")


def run_liner(args, *, stream: TextIO = sys.stdout) -> dict:
    raise NotImplementedError("msk liner is being wired to the contact model")


def run_hipstress(args, *, stream: TextIO = sys.stdout) -> dict:
    raise NotImplementedError("msk hipstress is being wired to the analytic model")
