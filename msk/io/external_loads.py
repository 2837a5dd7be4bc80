"""OpenSim ExternalLoads .xml: which columns of a .mot hold the force, point and torque on which body.

An ``ExternalForce`` names a body (``applied_to_body``), the frames its force and point are expressed in, and three
column *identifiers*. An identifier is a label **prefix**: the columns it stands for are every column whose label
starts with it, in file order, and there must be exactly three (x, y, z) -- OpenSim's own rule, see
:func:`identifier_columns`. So ``force_identifier = "ground_force_v"`` finds ``ground_force_vx``, ``ground_force_vy``,
``ground_force_vz``, and ``torque_identifier = "1_ground_torque"`` finds ``1_ground_torque_x/_y/_z``. ``datafile``
names the .mot, relative to the .xml's folder. Both the OpenSim 3 (``isDisabled``) and 4 (``appliesForce``)
spellings are read.
"""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from xml.sax.saxutils import escape

from ..errors import MotionFormatError
from .atomic import write_text_atomic

_QUOTE = {'"': "&quot;"}

__all__ = ["ExternalForceSpec", "ExternalLoadsSpec", "identifier_columns", "read_external_loads",
           "write_external_loads"]


def identifier_columns(labels, identifier: str) -> tuple[str, ...]:
    """The labels an ExternalForce identifier selects: every label that starts with ``identifier``, in file order.

    labels: all column labels of the data file, ``time`` included (OpenSim searches it too). An empty identifier
    selects nothing. The caller requires exactly three matches, as OpenSim does.

    This is OpenSim's rule, not a guess: ``Storage::getColumnIndicesForIdentifier`` (opensim-core,
    ``OpenSim/Common/Storage.cpp``, 4.x up to 4.6) appends every ``i`` with
    ``_columnLabels[i].compare(0, identifier.length(), identifier) == 0`` -- a case-sensitive prefix test over all
    labels in order -- and ``ExternalForce::extendConnectToModel`` (``OpenSim/Simulation/Model/ExternalForce.cpp``)
    throws "3 unique force components could not be found ... Please make sure data file contains exactly 3 unique
    columns with this common prefix" unless it finds three (the same for point and torque), then uses them as
    x, y, z in file order. So ``ground_force_v`` does match ``ground_force_vx``, and ``ground_force`` matches the
    nine columns ``ground_force_v*`` and ``ground_force_p*`` (refused).
    """
    if not identifier:
        return ()
    return tuple(s for s in labels if s.startswith(identifier))


@dataclass(frozen=True)
class ExternalForceSpec:
    """One ``ExternalForce`` entry. Identifiers may be empty: no point (the body origin), no torque, or no force
    (a pure torque); a force or a torque is always there.

    Identifiers are column-label prefixes (:func:`identifier_columns` finds a data file's columns);
    :meth:`columns` and the ``*_columns`` properties give the conventional spelling ``identifier + x/y/z``, which
    is what :func:`write_external_loads`' callers write."""

    name: str
    applied_to_body: str
    force_expressed_in_body: str = "ground"
    point_expressed_in_body: str = "ground"
    force_identifier: str = ""
    point_identifier: str = ""
    torque_identifier: str = ""
    data_source_name: str = "Unassigned"
    enabled: bool = True

    @staticmethod
    def columns(identifier: str) -> tuple[str, str, str]:
        """The conventional three labels for an identifier (``"ground_force_v"`` -> ``ground_force_vx`` ...), as
        written by the project; reading a file matches by prefix instead (:func:`identifier_columns`)."""
        return (identifier + "x", identifier + "y", identifier + "z")

    @property
    def force_columns(self) -> tuple[str, str, str]:
        return self.columns(self.force_identifier)

    @property
    def point_columns(self) -> tuple[str, str, str] | None:
        return self.columns(self.point_identifier) if self.point_identifier else None

    @property
    def torque_columns(self) -> tuple[str, str, str] | None:
        return self.columns(self.torque_identifier) if self.torque_identifier else None


@dataclass(frozen=True)
class ExternalLoadsSpec:
    """A parsed ExternalLoads file. ``datafile``: the data file as resolved beside the .xml (``None`` if unset)."""

    forces: tuple[ExternalForceSpec, ...]
    datafile: Path | None = None
    path: str | None = None
    name: str = "externalloads"

    @property
    def enabled_forces(self) -> tuple[ExternalForceSpec, ...]:
        return tuple(f for f in self.forces if f.enabled)


def _text(el: ET.Element, tag: str) -> str | None:
    child = el.find(tag)
    if child is None:
        return None
    return (child.text or "").strip()


def read_external_loads(path: str | os.PathLike[str]) -> ExternalLoadsSpec:
    """Parse an ExternalLoads .xml (OpenSim 3 or 4). Raises :class:`MotionFormatError` naming the file and entry."""
    p = str(path)
    try:
        root = ET.parse(p).getroot()
    except OSError as exc:
        raise MotionFormatError(f"cannot read the file: {exc.strerror or exc}", path=p) from None
    except ET.ParseError as exc:
        line = exc.position[0] if getattr(exc, "position", None) else None
        raise MotionFormatError(f"not well-formed XML ({exc})", path=p, line=line) from None
    loads = root if root.tag == "ExternalLoads" else root.find("ExternalLoads")
    if loads is None:
        raise MotionFormatError(f"no <ExternalLoads> element (root is <{root.tag}>)", path=p)
    forces = []
    objects = loads.find("objects")
    for el in (objects if objects is not None else loads).findall("ExternalForce"):
        name = el.get("name", "") or f"ExternalForce_{len(forces) + 1}"
        body = _text(el, "applied_to_body")
        if not body:
            raise MotionFormatError(f"ExternalForce {name!r} has no <applied_to_body>", path=p)
        enabled = True
        disabled = _text(el, "isDisabled")
        applies = _text(el, "appliesForce")
        if disabled is not None and disabled.lower() == "true":
            enabled = False
        if applies is not None and applies.lower() == "false":
            enabled = False
        fid = _text(el, "force_identifier") or ""
        pid = _text(el, "point_identifier") or ""
        tid = _text(el, "torque_identifier") or ""
        # OpenSim (ExternalForce.cpp) needs a force or a torque, and a point only with a force
        if not fid and not tid and enabled:
            raise MotionFormatError(f"ExternalForce {name!r} has neither a <force_identifier> nor a "
                                    "<torque_identifier>", path=p)
        if not fid and pid and enabled:
            raise MotionFormatError(f"ExternalForce {name!r} has a <point_identifier> but no <force_identifier> "
                                    "(a point of application needs a force)", path=p)
        forces.append(ExternalForceSpec(
            name=name, applied_to_body=body,
            force_expressed_in_body=_text(el, "force_expressed_in_body") or "ground",
            point_expressed_in_body=_text(el, "point_expressed_in_body") or "ground",
            force_identifier=fid, point_identifier=pid, torque_identifier=tid,
            data_source_name=_text(el, "data_source_name") or "Unassigned", enabled=enabled))
    if not forces:
        raise MotionFormatError("the ExternalLoads file has no <ExternalForce> entries", path=p)
    names = [f.name for f in forces]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise MotionFormatError(f"duplicated ExternalForce names {dup}", path=p)
    datafile = _text(loads, "datafile")
    resolved = (Path(p).parent / datafile) if datafile else None
    return ExternalLoadsSpec(tuple(forces), resolved, p, loads.get("name", "externalloads"))


def write_external_loads(path: str | os.PathLike[str], forces, datafile: str | os.PathLike[str] | None = None, *,
                         name: str = "externalloads") -> None:
    """Write an OpenSim 4 ExternalLoads .xml, atomically.

    forces: :class:`ExternalForceSpec` values. ``datafile`` is written as given (OpenSim resolves a relative
    name against the .xml's folder; pass the data file's name when both sit in one folder).
    """
    blocks = []
    for f in forces:
        rows = [
            ("appliesForce", "true" if f.enabled else "false"),
            ("applied_to_body", f.applied_to_body),
            ("force_expressed_in_body", f.force_expressed_in_body),
            ("point_expressed_in_body", f.point_expressed_in_body),
            ("force_identifier", f.force_identifier),
            ("point_identifier", f.point_identifier),
            ("torque_identifier", f.torque_identifier),
            ("data_source_name", f.data_source_name),
        ]
        inner = "".join(f"\t\t\t\t<{k}>{escape(v)}</{k}>\n" for k, v in rows)
        blocks.append(f'\t\t\t<ExternalForce name="{escape(f.name, _QUOTE)}">\n{inner}\t\t\t</ExternalForce>\n')
    df = "" if datafile is None else escape(str(datafile))
    text = ('<?xml version="1.0" encoding="UTF-8" ?>\n<OpenSimDocument Version="40000">\n'
            f'\t<ExternalLoads name="{escape(name, _QUOTE)}">\n\t\t<objects>\n{"".join(blocks)}\t\t</objects>\n'
            f"\t\t<groups />\n\t\t<datafile>{df}</datafile>\n\t</ExternalLoads>\n</OpenSimDocument>\n")
    write_text_atomic(path, text)
