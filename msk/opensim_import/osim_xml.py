"""Reading an OpenSim 4 ``.osim`` safely: XML parsing that refuses entity declarations, element paths for error
messages, vectors, and the OpenSim functions the importer evaluates (Constant, LinearFunction, PolynomialFunction,
SimmSpline, MultiplierFunction).

XML safety: an ``.osim`` is data from anywhere. The parser (``xml.etree`` on expat) refuses every entity
declaration and every external entity reference before anything is expanded, so a billion-laughs payload or an
external entity never reaches the model (the ``defusedxml`` approach, without the dependency).
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import OsimImportError

__all__ = ["OsimDocument", "parse_osim", "parse_osim_text", "OsimFunction", "read_function", "vec", "text_of",
           "float_of", "bool_of"]


class _Refused(Exception):
    pass


def _refuse(*args) -> None:
    raise _Refused(str(args[0]) if args else "?")


def _parse(data: bytes, source: str) -> ET.Element:
    # expat pass that stops at the first entity declaration (before any reference could expand), then the tree
    from xml.parsers import expat

    scan = expat.ParserCreate()
    scan.EntityDeclHandler = _refuse
    scan.UnparsedEntityDeclHandler = _refuse
    scan.ExternalEntityRefHandler = _refuse
    try:
        scan.Parse(data, True)
        return ET.fromstring(data)
    except _Refused as exc:
        raise OsimImportError(f"the XML declares an entity ({exc}); entity declarations are refused (they can "
                              "expand without bound or read other files), nothing was converted",
                              path=source) from None
    except (expat.ExpatError, ET.ParseError) as exc:
        line = getattr(exc, "lineno", None) or (exc.position[0] if getattr(exc, "position", None) else None)
        raise OsimImportError(f"not well-formed XML ({exc})" + (f" near line {line}" if line else ""),
                              path=source) from None


@dataclass(frozen=True, eq=False)
class OsimDocument:
    """A parsed OpenSim document: ``model`` is the ``<Model>`` element; ``parents`` maps an element to its parent."""

    path: str
    root: ET.Element
    model: ET.Element
    parents: dict

    def where(self, el: ET.Element) -> str:
        """Element path for messages, e.g. ``Model/ForceSet/objects/Thelen2003Muscle[name=glut_med1_r]``."""
        parts = []
        while el is not None and el is not self.root:
            parts.append(el.tag + (f"[name={el.get('name')}]" if el.get("name") else ""))
            el = self.parents.get(el)
        return "/".join(reversed(parts))

    def error(self, message: str, el: ET.Element | None = None) -> OsimImportError:
        return OsimImportError(message, path=self.path, element=self.where(el) if el is not None else None)


def parse_osim_text(data: str | bytes, source: str = "<string>") -> OsimDocument:
    """Parse ``.osim`` text; raises :class:`OsimImportError` unless it is an OpenSim 4 ``<OpenSimDocument><Model>``."""
    root = _parse(data.encode("utf-8") if isinstance(data, str) else data, source)
    if root.tag != "OpenSimDocument":
        raise OsimImportError(f"not an OpenSim model: the root element is <{root.tag}>, not <OpenSimDocument>",
                              path=source)
    model = root.find("Model")
    if model is None:
        raise OsimImportError("not an OpenSim model: <OpenSimDocument> holds no <Model>", path=source)
    version = int(root.get("Version", "0") or 0)
    if version < 30500 or model.find("JointSet") is None:
        raise OsimImportError(f"OpenSim document version {version} without a <JointSet>: only the OpenSim 4 format "
                              "is read (open and save the model in OpenSim 4 to convert it)", path=source)
    parents = {c: p for p in root.iter() for c in p}
    return OsimDocument(source, root, model, parents)


def parse_osim(path: str | os.PathLike[str]) -> OsimDocument:
    p = str(path)
    try:
        with open(p, "rb") as fh:
            data = fh.read()
    except OSError as exc:
        raise OsimImportError(f"cannot read the file: {exc.strerror or exc}", path=p) from None
    return parse_osim_text(data, p)


def text_of(el: ET.Element, tag: str, default: str | None = None) -> str | None:
    child = el.find(tag)
    if child is None or child.text is None:
        return default
    return child.text.strip()


def vec(doc: OsimDocument, el: ET.Element, tag: str, n: int = 3, default=None) -> np.ndarray:
    """The ``n`` floats of child ``tag`` (``default`` when absent); errors name the element."""
    s = text_of(el, tag)
    if s is None:
        if default is None:
            raise doc.error(f"missing <{tag}>", el)
        return np.array(default, dtype=float)
    try:
        v = np.array([float(t) for t in s.split()], dtype=float)
    except ValueError:
        raise doc.error(f"<{tag}> is not {n} numbers: {s!r}", el) from None
    if v.size != n or not np.all(np.isfinite(v)):
        raise doc.error(f"<{tag}> must hold {n} finite numbers, got {s!r}", el)
    return v


def float_of(doc: OsimDocument, el: ET.Element, tag: str, default: float | None = None) -> float:
    s = text_of(el, tag)
    if s is None:
        if default is None:
            raise doc.error(f"missing <{tag}>", el)
        return float(default)
    try:
        v = float(s)
    except ValueError:
        raise doc.error(f"<{tag}> is not a number: {s!r}", el) from None
    if not math.isfinite(v):
        raise doc.error(f"<{tag}> is not finite: {s!r}", el)
    return v


def bool_of(el: ET.Element, tag: str, default: bool = False) -> bool:
    s = text_of(el, tag)
    return default if s is None else s.lower() == "true"


# ------------------------------------------------------------------------------------------------- functions
@dataclass(frozen=True)
class OsimFunction:
    """A scalar function of one variable, vectorised. kind: ``constant``, ``identity`` (slope 1, intercept 0),
    ``linear``, ``polynomial``, ``spline``; ``value(x)`` evaluates it as OpenSim does."""

    kind: str
    value: Callable[[np.ndarray], np.ndarray]
    constant: float | None = None
    linear: tuple[float, float] | None = None   # (slope, intercept) when the function is linear

    def __call__(self, x) -> np.ndarray:
        return np.asarray(self.value(np.asarray(x, dtype=float)), dtype=float)


def _simm_spline(x: np.ndarray, y: np.ndarray) -> Callable[[np.ndarray], np.ndarray]:
    """OpenSim's SimmSpline: the cubic spline of Forsythe, Malcolm & Moler (end conditions matching the third
    derivative of the cubic through the first / last four points), extrapolated linearly with the end slopes."""
    n = x.size
    b, c, d = np.zeros(n), np.zeros(n), np.zeros(n)
    if n < 3:
        b[:] = (y[1] - y[0]) / (x[1] - x[0])
    else:
        nm1 = n - 1
        d[0] = x[1] - x[0]
        c[1] = (y[1] - y[0]) / d[0]
        for i in range(1, nm1):
            d[i] = x[i + 1] - x[i]
            b[i] = 2.0 * (d[i - 1] + d[i])
            c[i + 1] = (y[i + 1] - y[i]) / d[i]
            c[i] = c[i + 1] - c[i]
        b[0], b[nm1] = -d[0], -d[n - 2]
        c[0] = c[nm1] = 0.0
        if n > 3:
            d1 = c[2] / (x[3] - x[1]) - c[1] / (x[2] - x[0])
            d2 = c[n - 2] / (x[n - 1] - x[n - 3]) - c[n - 3] / (x[n - 2] - x[n - 4])
            c[0] = d1 * d[0] * d[0] / (x[3] - x[0])
            c[nm1] = -d2 * d[n - 2] * d[n - 2] / (x[n - 1] - x[n - 4])
        for i in range(1, n):
            t = d[i - 1] / b[i - 1]
            b[i] -= t * d[i - 1]
            c[i] -= t * c[i - 1]
        c[nm1] /= b[nm1]
        for i in range(nm1 - 1, -1, -1):
            c[i] = (c[i] - d[i] * c[i + 1]) / b[i]
        b[nm1] = (y[nm1] - y[n - 2]) / d[n - 2] + d[n - 2] * (c[n - 2] + 2.0 * c[nm1])
        for i in range(nm1):
            b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i])
            d[i] = (c[i + 1] - c[i]) / d[i]
            c[i] = 3.0 * c[i]
        c[nm1] = 3.0 * c[nm1]
        d[nm1] = d[n - 2]

    def value(q: np.ndarray) -> np.ndarray:
        k = np.clip(np.searchsorted(x, q, side="right") - 1, 0, n - 1)
        dx = q - x[k]
        out = y[k] + dx * (b[k] + dx * (c[k] + dx * d[k]))
        out = np.where(q < x[0], y[0] + b[0] * (q - x[0]), out)
        return np.where(q > x[-1], y[-1] + b[-1] * (q - x[-1]), out)

    return value


def _numbers(doc: OsimDocument, el: ET.Element, tag: str) -> np.ndarray:
    s = text_of(el, tag)
    if s is None:
        raise doc.error(f"missing <{tag}>", el)
    try:
        v = np.array([float(t) for t in s.split()], dtype=float)
    except ValueError:
        raise doc.error(f"<{tag}> is not a list of numbers", el) from None
    if not np.all(np.isfinite(v)):
        raise doc.error(f"<{tag}> holds non-finite numbers", el)
    return v


SUPPORTED_FUNCTIONS = ("Constant", "LinearFunction", "PolynomialFunction", "SimmSpline", "NaturalCubicSpline",
                       "MultiplierFunction")


def read_function(doc: OsimDocument, el: ET.Element) -> OsimFunction:
    """The :class:`OsimFunction` of OpenSim function element ``el`` (raises naming it when unsupported)."""
    tag = el.tag
    if tag == "Constant":
        v = float_of(doc, el, "value")
        return OsimFunction("constant", lambda q: np.full_like(q, v), v)
    if tag == "LinearFunction":
        a = _numbers(doc, el, "coefficients")
        if a.size != 2:
            raise doc.error("a LinearFunction needs 2 coefficients (slope, intercept)", el)
        kind = "identity" if a[0] == 1.0 and a[1] == 0.0 else ("constant" if a[0] == 0.0 else "linear")
        return OsimFunction(kind, lambda q: a[0] * q + a[1], float(a[1]) if a[0] == 0.0 else None,
                            (float(a[0]), float(a[1])))
    if tag == "PolynomialFunction":
        a = _numbers(doc, el, "coefficients")  # highest power first (OpenSim's convention)
        if a.size == 0:
            raise doc.error("a PolynomialFunction needs coefficients", el)
        return OsimFunction("polynomial", lambda q: np.polyval(a, q))
    if tag in ("SimmSpline", "NaturalCubicSpline"):
        x, y = _numbers(doc, el, "x"), _numbers(doc, el, "y")
        if x.size != y.size or x.size < 2 or np.any(np.diff(x) <= 0):
            raise doc.error("a spline needs at least 2 points with increasing <x> and as many <y>", el)
        if np.all(y == y[0]):
            v = float(y[0])
            return OsimFunction("constant", lambda q: np.full_like(q, v), v)
        if tag == "SimmSpline":
            return OsimFunction("spline", _simm_spline(x, y))
        from scipy.interpolate import CubicSpline

        cs = CubicSpline(x, y, bc_type="natural", extrapolate=True)
        return OsimFunction("spline", cs)
    if tag == "MultiplierFunction":
        s = float_of(doc, el, "scale", 1.0)
        inner = el.find("function")
        inner = inner[0] if inner is not None and len(inner) else None
        if inner is None:
            raise doc.error("a MultiplierFunction needs a <function>", el)
        f = read_function(doc, inner)
        if f.kind == "constant":
            v = s * f.constant
            return OsimFunction("constant", lambda q: np.full_like(q, v), v)
        kind = f.kind if s == 1.0 else ("linear" if f.kind == "identity" else f.kind)
        lin = None if f.linear is None else (s * f.linear[0], s * f.linear[1])
        return OsimFunction(kind, lambda q: s * f(q), None, lin)
    raise doc.error(f"unsupported function type <{tag}>; supported: {', '.join(SUPPORTED_FUNCTIONS)}", el)


def function_child(doc: OsimDocument, el: ET.Element, tag: str | None = None) -> ET.Element:
    """The function element inside ``el`` (``<tag>`` wrapper, or a child named ``function``)."""
    holder = el.find(tag) if tag else el
    if holder is None:
        raise doc.error(f"missing <{tag}>", el)
    for child in holder:
        if child.tag in SUPPORTED_FUNCTIONS or child.get("name") == "function" or tag:
            return child
    raise doc.error("no function element", holder)
