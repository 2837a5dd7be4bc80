"""One error family for the musculoskeletal side; each message says what, where and what is allowed."""

from __future__ import annotations

__all__ = [
    "MskError",
    "MotionFormatError",
    "UnknownNameError",
    "UnknownCoordinateError",
    "InfeasibleFrameError",
    "NoContactError",
    "OutputExistsError",
    "OsimImportError",
    "MotionParameterError",
]


class MskError(Exception):
    """Base class of every error raised by :mod:`msk`."""


class MotionFormatError(MskError):
    """A motion, ground-reaction or marker file (or array) is malformed.

    The message names the file, and the line / column / frame when known.
    """

    def __init__(self, message: str, *, path: str | None = None, line: int | None = None,
                 column: str | int | None = None, frame: int | None = None) -> None:
        where = []
        if path is not None:
            where.append(str(path))
        if line is not None:
            where.append(f"line {line}")
        if column is not None:
            where.append(f"column {column!r}" if isinstance(column, str) else f"column {column}")
        if frame is not None:
            where.append(f"frame {frame}")
        prefix = (", ".join(where) + ": ") if where else ""
        super().__init__(prefix + message)
        self.path, self.line, self.column, self.frame = path, line, column, frame


class UnknownNameError(MskError, KeyError):
    """A body, joint, site, muscle or coordinate name is not in the model; lists the valid ones."""

    def __init__(self, kind: str, name: str, valid: list[str] | tuple[str, ...]) -> None:
        shown = ", ".join(sorted(valid)[:200])
        super().__init__(f"unknown {kind} {name!r}; valid {kind} names: {shown}")
        self.kind, self.name, self.valid = kind, name, tuple(valid)

    def __str__(self) -> str:  # KeyError would otherwise repr() the message
        return str(self.args[0])


class UnknownCoordinateError(UnknownNameError):
    """A coordinate name (in a file or an argument) does not exist in the model."""

    def __init__(self, name: str, valid: list[str] | tuple[str, ...]) -> None:
        super().__init__("coordinate", name, valid)


class InfeasibleFrameError(MskError):
    """Static optimisation failed or was infeasible on the listed frames."""

    def __init__(self, frames: list[int], detail: str = "") -> None:
        super().__init__(f"static optimisation failed on frames {frames}" + (f": {detail}" if detail else ""))
        self.frames = list(frames)


class NoContactError(MskError):
    """Ground reactions cannot be predicted from kinematics: no contact candidate (foot, seat) touches its
    supporting surface in any frame; the message gives the thresholds and the closest approach."""


class OutputExistsError(MskError):
    """The output folder already holds results and --overwrite was not given."""


class OsimImportError(MskError):
    """An OpenSim model cannot be converted to MJCF; the message names the file and the element path."""

    def __init__(self, message: str, *, path: str | None = None, element: str | None = None) -> None:
        where = ", ".join(s for s in (str(path) if path else "", element or "") if s)
        super().__init__((where + ": " if where else "") + message)
        self.path, self.element = path, element


class MotionParameterError(MskError, ValueError):
    """A parameter of a built-in motion (seat height, side, frame count) is outside what the model can do; the
    message names the parameter and the allowed range or values."""
