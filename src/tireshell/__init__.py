"""tireshell: pneumatic tire mechanics from the cylindrical-shell analog.

The running band of the tire is a thin ring on an elastic foundation, after the report
"An Analog for the Static Loading of a Pneumatic Tire".  The core takes SI floats or NumPy
arrays; units, files, plots and the command line sit at the edge.

Packages, from the bottom up: :mod:`tireshell.common` (input checks, the error type),
:mod:`tireshell.band` (parameters, geometry, the band operator, equations of motion),
:mod:`tireshell.report` (the report's criterion, calibration, stresses),
:mod:`tireshell.contact` (surfaces and the exact contact), :mod:`tireshell.studies`
(the report reproduced), :mod:`tireshell.io` (units, tables), :mod:`tireshell.plots` and
:mod:`tireshell.cli`.

Arguments follow one order: the band (radius, width, thickness, modulus, foundation modulus,
density), then its inflation pressure and deflection, then the dimensionless groups (``K``),
then the data or the points of evaluation (patch lengths, loads, ``theta``), then options
(``surface``, ``method``, ``nodes``).
"""

from typing import Any

from .band.geometry import (
    contact_shape,
    deflection_from_theta0,
    footprint_coordinate,
    geometric_length,
    theta0_from_deflection,
)
from .band.operator import BandOperator
from .band.parameters import (
    BandParameters,
    alpha_squared,
    foundation_ratio,
    kbar,
    load_scale,
    pbar,
    time_scale,
)
from .common.errors import ParameterError
from .contact.calibration import (
    ExactKFit,
    LoadScaleFit,
    calibrate_K_exact,
    exact_patch_length,
    fit_K_exact,
    fit_load_scale,
)
from .contact.loaddeflection import LoadDeflectionCurve, load_deflection
from .contact.problem import ContactProblem
from .contact.solution import ContactSolution, ContactSolverError, LineLoad
from .contact.solve import solve_contact
from .contact.surfaces import Cleat, Cleats, Drum, DrumCleat, FlatRoad, Profile, Step, Surface
from .io.profiles import read_profile
from .report.calibration import KFit, calibrate_K, fit_K, footprint_length_parameter, radius_for_K
from .report.criterion import (
    PatchEnd,
    interior_pressure,
    min_deflection,
    min_deflection_ratio,
    report_patch_end,
    report_patch_length,
)
from .report.stresses import (
    bending_moment,
    critical_pressure,
    critical_pressure_parameter,
    inflation_stress,
    max_critical_pressure_parameter,
    outer_fibre_bending_stress,
    tension_margin,
)

__version__ = "0.2.0"


def __getattr__(name: str) -> Any:
    """``tireshell.sweep``, imported on first use (it brings xarray, Dask and Zarr)."""
    if name == "sweep":
        from .cli.study.sweep import sweep

        return sweep
    raise AttributeError(f"module 'tireshell' has no attribute {name!r}")


__all__ = [
    "BandOperator",
    "BandParameters",
    "Cleat",
    "Cleats",
    "ContactProblem",
    "ContactSolution",
    "ContactSolverError",
    "Drum",
    "DrumCleat",
    "ExactKFit",
    "FlatRoad",
    "KFit",
    "LineLoad",
    "LoadDeflectionCurve",
    "LoadScaleFit",
    "ParameterError",
    "PatchEnd",
    "Profile",
    "Step",
    "Surface",
    "__version__",
    "alpha_squared",
    "bending_moment",
    "calibrate_K",
    "calibrate_K_exact",
    "contact_shape",
    "critical_pressure",
    "critical_pressure_parameter",
    "deflection_from_theta0",
    "exact_patch_length",
    "fit_K",
    "fit_K_exact",
    "fit_load_scale",
    "footprint_coordinate",
    "footprint_length_parameter",
    "foundation_ratio",
    "geometric_length",
    "inflation_stress",
    "interior_pressure",
    "kbar",
    "load_deflection",
    "load_scale",
    "max_critical_pressure_parameter",
    "min_deflection",
    "min_deflection_ratio",
    "outer_fibre_bending_stress",
    "pbar",
    "radius_for_K",
    "read_profile",
    "report_patch_end",
    "report_patch_length",
    "solve_contact",
    "sweep",
    "tension_margin",
    "theta0_from_deflection",
    "time_scale",
]
