"""tireshell: pneumatic tire mechanics from the cylindrical-shell analog.

The running band of the tire is a thin ring on an elastic foundation, after the report
"An Analog for the Static Loading of a Pneumatic Tire".  The core takes SI floats or NumPy
arrays; units, files, plots and the command line sit at the edge.
"""

from ._validation import ParameterError
from .calibration import KFit, calibrate_K, fit_K, footprint_length_parameter, radius_for_K
from .geometry import (
    contact_shape,
    deflection_from_theta0,
    footprint_coordinate,
    geometric_length,
    theta0_from_deflection,
)
from .parameters import BandParameters, alpha_squared, foundation_ratio, kbar, pbar, time_scale
from .patch import (
    PatchEnd,
    interior_pressure,
    min_deflection,
    min_deflection_ratio,
    report_patch_end,
    report_patch_length,
)
from .stresses import (
    bending_moment,
    critical_pressure,
    critical_pressure_parameter,
    inflation_stress,
    max_critical_pressure_parameter,
    outer_fibre_bending_stress,
    tension_margin,
)

__version__ = "0.1.0"

__all__ = [
    "BandParameters",
    "KFit",
    "ParameterError",
    "PatchEnd",
    "__version__",
    "alpha_squared",
    "bending_moment",
    "calibrate_K",
    "contact_shape",
    "critical_pressure",
    "critical_pressure_parameter",
    "deflection_from_theta0",
    "fit_K",
    "footprint_coordinate",
    "footprint_length_parameter",
    "foundation_ratio",
    "geometric_length",
    "inflation_stress",
    "interior_pressure",
    "kbar",
    "max_critical_pressure_parameter",
    "min_deflection",
    "min_deflection_ratio",
    "outer_fibre_bending_stress",
    "pbar",
    "radius_for_K",
    "report_patch_end",
    "report_patch_length",
    "tension_margin",
    "theta0_from_deflection",
    "time_scale",
]
