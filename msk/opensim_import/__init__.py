"""``msk import-osim``: OpenSim 4 models (.osim) to MJCF that :func:`msk.model.model_from_xml` and
:func:`msk.simulate` accept, with a :class:`ConversionReport` of what was approximated."""

from ..errors import OsimImportError
from .convert import OsimImportWarning, convert_osim, import_osim, import_osim_text, write_mjcf
from .motion_options import opensim_motion_options
from .report import ConversionReport, MuscleCoordinateError, PathComparison

__all__ = ["import_osim", "import_osim_text", "convert_osim", "write_mjcf", "ConversionReport", "PathComparison",
           "MuscleCoordinateError", "OsimImportError", "OsimImportWarning", "opensim_motion_options"]
