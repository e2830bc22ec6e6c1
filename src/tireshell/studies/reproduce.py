"""The report's results recomputed: the content of ``tireshell reproduce``.

:func:`reproduce_report` returns plain data (SI and dimensionless numbers) that the CLI prints
and the tests check; nothing here formats or writes.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Sections V-VI, Figs. 5, 7, 8.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..band.geometry import geometric_length, theta0_from_deflection
from ..contact.calibration import calibrate_K_exact
from ..contact.solve import solve_contact
from ..report import reference as ref
from ..report.calibration import calibrate_K, footprint_length_parameter
from ..report.criterion import min_deflection, report_patch_end
from ..report.stresses import (
    critical_pressure,
    deflection_ratio_for_parameter,
    max_critical_pressure_parameter,
)

__all__ = [
    "DEFLECTIONS_IN",
    "DEFLECTION_RATIOS",
    "RADIUS_TABLE_IN",
    "aircraft_calibration",
    "auto_calibration",
    "auto_patch_table",
    "critical_pressure_table",
    "exact_contact_table",
    "reproduce_report",
]

#: Radii [in] of the K-versus-radius table of the 8:00-14 calibration.
RADIUS_TABLE_IN = (13.5, 13.8, 14.0, 14.2, 14.35, 14.43, 14.6, 15.0)
#: Deflections [in] of the patch-length table of the 8:00-14 tire.
DEFLECTIONS_IN = (0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0)
#: Deflection ratios H/a of the critical-pressure table.
DEFLECTION_RATIOS = (0.0, 0.02, 0.05, 0.1, 0.15, 0.2, 0.233, 0.3, 0.4)


def auto_calibration() -> dict[str, Any]:
    """The 8:00-14 calibration: radius reproducing K = 336, and K against the radius assumed.

    Returns
    -------
    dict
        The measured ``deflection_m`` and ``patch_length_m`` [m], ``K_report`` [-], the
        ``radius_for_report_K_m`` and ``diameter_for_report_K_m`` [m], the
        ``published_diameter_range_m`` [m] with the ``K_at_published_diameters`` [-], and the
        ``radius_table`` rows (``radius_m`` [m], ``K`` [-]).
    """
    a = ref.auto_radius()
    radii = np.array(RADIUS_TABLE_IN) * ref.INCH
    return {
        "deflection_m": ref.AUTO_DEFLECTION,
        "patch_length_m": ref.AUTO_PATCH_LENGTH,
        "K_report": ref.AUTO_K,
        "radius_for_report_K_m": a,
        "diameter_for_report_K_m": 2.0 * a,
        "published_diameter_range_m": list(ref.AUTO_DIAMETER_RANGE),
        "K_at_published_diameters": np.atleast_1d(
            calibrate_K(
                np.array(ref.AUTO_DIAMETER_RANGE) / 2.0, ref.AUTO_DEFLECTION, ref.AUTO_PATCH_LENGTH
            )
        ).tolist(),
        "radius_table": [
            {"radius_m": float(r), "K": float(k)}
            for r, k in zip(
                radii,
                np.atleast_1d(calibrate_K(radii, ref.AUTO_DEFLECTION, ref.AUTO_PATCH_LENGTH)),
                strict=True,
            )
        ],
    }


def aircraft_calibration() -> dict[str, Any]:
    """Footprint-length parameter of the aircraft tire at H/D = 0.06 with K = 284.

    Returns
    -------
    dict
        ``K_report`` [-], ``deflection_parameter`` ``H/D`` [-], and the
        ``footprint_length_parameter`` and ``geometric_length_parameter`` ``L/D`` [-].
    """
    d = ref.AIRCRAFT_DEFLECTION_PARAMETER
    return {
        "K_report": ref.AIRCRAFT_K,
        "deflection_parameter": d,
        "footprint_length_parameter": float(footprint_length_parameter(d, ref.AIRCRAFT_K)),
        "geometric_length_parameter": float(geometric_length(0.5, d)),  # L/D: D = 1
    }


def auto_patch_table() -> dict[str, Any]:
    """Patch length against deflection for the 8:00-14 (Fig. 5), K = 336.

    Returns
    -------
    dict
        ``radius_m`` [m], ``K`` [-], ``min_deflection_m`` [m] (below it Eq. (16) has no root),
        and ``rows``, one per deflection: ``deflection_m`` [m], ``has_patch``,
        ``half_angle_rad`` [rad], ``patch_length_m`` and ``geometric_length_m`` [m].
    """
    a = ref.auto_radius()
    h = np.array(DEFLECTIONS_IN) * ref.INCH
    end = report_patch_end(h / a, ref.AUTO_K)
    return {
        "radius_m": a,
        "K": ref.AUTO_K,
        "min_deflection_m": float(min_deflection(a, ref.AUTO_K)),
        "rows": [
            {
                "deflection_m": float(hi),
                "has_patch": bool(has),
                "half_angle_rad": float(half),
                "patch_length_m": float(length),
                "geometric_length_m": float(chord),
            }
            for hi, has, half, length, chord in zip(
                h,
                np.atleast_1d(end.has_patch),
                np.atleast_1d(end.half_angle),
                np.atleast_1d(end.patch_length(a)),
                np.atleast_1d(geometric_length(a, h)),
                strict=True,
            )
        ],
    }


def exact_contact_table() -> dict[str, Any]:
    """8:00-14 on the flat road: exact contact against the Eq. (16) criterion, K = 336.

    The exact solution of the contact problem (12) (point contact, then a patch bounded by line
    loads) is computed semi-analytically; its patch is much shorter than the criterion's.

    Returns
    -------
    dict
        ``radius_m`` [m], ``K`` [-], ``K_exact_calibration`` [-] (K from the measured pair with
        the exact solution), and ``rows``, one per deflection: ``deflection_m`` [m],
        ``regime``, ``exact_half_angle_rad`` [rad], ``exact_patch_length_m`` [m],
        ``exact_load_parameter`` [-], ``edge_line_load_parameter`` [-] (None unless a patch),
        ``point_load_parameter`` [-] (None unless a point contact), ``report_patch_length_m``
        [m] and ``report_load_parameter`` [-].
    """
    a = ref.auto_radius()
    rows = []
    for h in np.array(DEFLECTIONS_IN) * ref.INCH:
        exact = solve_contact(a, float(h), ref.AUTO_K)
        report = solve_contact(a, float(h), ref.AUTO_K, method="report")
        rows.append(
            {
                "deflection_m": float(h),
                "regime": exact.regime,
                "exact_half_angle_rad": exact.half_angle,
                "exact_patch_length_m": exact.patch_length,
                "exact_load_parameter": exact.load_parameter,
                "edge_line_load_parameter": exact.edge_line_load
                if exact.regime == "patch"
                else None,
                "point_load_parameter": exact.point_load if exact.regime == "point" else None,
                "report_patch_length_m": report.patch_length,
                "report_load_parameter": report.load_parameter,
            }
        )
    k_exact = calibrate_K_exact(a, ref.AUTO_DEFLECTION, ref.AUTO_PATCH_LENGTH)
    return {"radius_m": a, "K": ref.AUTO_K, "rows": rows, "K_exact_calibration": k_exact}


def critical_pressure_table() -> dict[str, Any]:
    """Eq. (25) against deflection (Fig. 8), the 0.5-1.2 range and the worked example.

    Returns
    -------
    dict
        ``rows``, one per deflection ratio: ``deflection_ratio`` ``H/a`` [-], ``theta0_rad``
        [rad], ``critical_pressure_parameter`` ``p_i a^2/(E h^2)`` [-]; the
        ``parameter_range`` [-]; ``deflection_ratio_at_1_2`` [-]; and the ``example`` rows
        (``radius_m`` [m], ``h2_m2`` [m^2], ``modulus_Pa`` and ``critical_pressure_Pa`` [Pa]).
    """
    ratios = np.array(DEFLECTION_RATIOS)
    theta0 = np.asarray(theta0_from_deflection(1.0, ratios))
    example_ratio = deflection_ratio_for_parameter(ref.STRESS_EXAMPLE_PARAMETER)
    example_theta0 = float(np.arccos(1.0 - example_ratio))  # H/a = 1 - cos(theta0)
    a, e = ref.STRESS_EXAMPLE_RADIUS_IN, ref.STRESS_EXAMPLE_MODULUS_PSI
    return {
        "rows": [
            {
                "deflection_ratio": float(r),
                "theta0_rad": float(t),
                "critical_pressure_parameter": float(max_critical_pressure_parameter(t)),
            }
            for r, t in zip(ratios, theta0, strict=True)
        ],
        "parameter_range": [0.5, 1.2],
        "deflection_ratio_at_1_2": float(deflection_ratio_for_parameter(1.2)),
        "example": [
            {
                "radius_m": a * ref.INCH,
                "h2_m2": h2 * ref.INCH**2,
                "modulus_Pa": e * ref.PSI,
                "critical_pressure_Pa": float(critical_pressure(a, np.sqrt(h2), e, example_theta0))
                * ref.PSI,
            }
            for h2 in ref.STRESS_EXAMPLE_H2_IN2
        ],
    }


def reproduce_report() -> dict[str, Any]:
    """All the report's numerical results, recomputed.

    Returns
    -------
    dict
        ``automotive_calibration`` (:func:`auto_calibration`), ``aircraft_calibration``
        (:func:`aircraft_calibration`), ``automotive_patch_lengths`` (:func:`auto_patch_table`),
        ``exact_contact`` (:func:`exact_contact_table`) and ``stresses``
        (:func:`critical_pressure_table`); SI numbers, keys suffixed by their unit.

    Examples
    --------
    >>> out = reproduce_report()
    >>> [round(x["critical_pressure_Pa"] / ref.PSI, 9) for x in out["stresses"]["example"]]
    [100.0, 10.0]
    """
    return {
        "automotive_calibration": auto_calibration(),
        "aircraft_calibration": aircraft_calibration(),
        "automotive_patch_lengths": auto_patch_table(),
        "exact_contact": exact_contact_table(),
        "stresses": critical_pressure_table(),
    }
