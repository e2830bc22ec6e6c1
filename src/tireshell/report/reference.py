"""The report's worked data, in SI, and the results derived from them.

Everything the report states numerically lives here once, so that the CLI, the figures, the
benchmarks and the tests use the same values.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Sections V-VI.
.. [2] Smiley, R. F. and Horne, W. B., NACA TN 4110 (1958).
"""

from __future__ import annotations

from functools import cache

from .calibration import radius_for_K

__all__ = [
    "AIRCRAFT_DEFLECTION_PARAMETER",
    "AIRCRAFT_K",
    "AUTO_DEFLECTION",
    "AUTO_DIAMETER_RANGE",
    "AUTO_K",
    "AUTO_PATCH_LENGTH",
    "AUTO_SECTION_WIDTH",
    "INCH",
    "PSI",
    "STRESS_EXAMPLE_H2_IN2",
    "STRESS_EXAMPLE_MODULUS_PSI",
    "STRESS_EXAMPLE_PARAMETER",
    "STRESS_EXAMPLE_PRESSURE_PSI",
    "STRESS_EXAMPLE_RADIUS_IN",
    "auto_radius",
]

INCH = 0.0254  # [m], exact
PSI = 6894.757293168361  # [Pa], lbf/in^2

#: 8:00-14 automotive tire: the calibration pair of Section V and the K it gave.
AUTO_DEFLECTION = 1.0 * INCH  # [m]
AUTO_PATCH_LENGTH = 8.0 * INCH  # [m]
AUTO_K = 336.0  # [-]
#: Overall diameter of an 8.00-14 tire, published range [m] (about 27.6-28.7 in).
AUTO_DIAMETER_RANGE = (27.6 * INCH, 28.7 * INCH)
#: Nominal section width of an 8.00-14 tire [m].
AUTO_SECTION_WIDTH = 8.0 * INCH

#: Aircraft tire of Smiley and Horne: K from a deflection of 0.06 diameter.
AIRCRAFT_K = 284.0  # [-]
AIRCRAFT_DEFLECTION_PARAMETER = 0.06  # H / D [-]

#: Section VI worked example (in, in^2, psi): parameter 1 with a = 10, E = 1e5.
STRESS_EXAMPLE_PARAMETER = 1.0
STRESS_EXAMPLE_RADIUS_IN = 10.0
STRESS_EXAMPLE_MODULUS_PSI = 1.0e5
STRESS_EXAMPLE_H2_IN2 = (1.0e-1, 1.0e-2)
STRESS_EXAMPLE_PRESSURE_PSI = (100.0, 10.0)


@cache
def auto_radius() -> float:
    """Band radius [m] with which the 8:00-14 pair calibrates to the report's ``K = 336``.

    The report does not state the radius it used; this is the one that reproduces its ``K``.

    Returns
    -------
    float
        Band radius [m].

    Examples
    --------
    >>> round(auto_radius() / INCH, 2)
    14.43
    """
    return radius_for_K(AUTO_DEFLECTION, AUTO_K, AUTO_PATCH_LENGTH)
