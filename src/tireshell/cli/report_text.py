"""Plain-text presentation of :func:`tireshell.studies.reproduce.reproduce_report` (engineering
units)."""

from __future__ import annotations

from typing import Any

from ..report.reference import INCH, PSI

__all__ = ["format_report"]


def _inch(x: float) -> str:
    return f"{x / INCH:7.3f}"


def format_report(results: dict[str, Any]) -> str:
    """Format the reproduced results as the tables printed by ``tireshell reproduce``.

    Parameters
    ----------
    results : dict
        The results of :func:`tireshell.studies.reproduce.reproduce_report` (SI units: keys
        suffixed ``_m`` in [m], ``_Pa`` in [Pa]).

    Returns
    -------
    str
        The five tables in engineering units (inches, psi), separated by blank lines.
    """
    return "\n\n".join(
        [
            _auto_calibration(results["automotive_calibration"]),
            _aircraft(results["aircraft_calibration"]),
            _patch_table(results["automotive_patch_lengths"]),
            _exact_table(results["exact_contact"]),
            _stresses(results["stresses"]),
        ]
    )


def _auto_calibration(c: dict[str, Any]) -> str:
    lo, hi = c["published_diameter_range_m"]
    k_lo, k_hi = c["K_at_published_diameters"]
    a = c["radius_for_report_K_m"]
    lines = [
        "1. Calibration of K, 8:00-14 automotive tire (Section V)",
        f"   measured: deflection {_inch(c['deflection_m']).strip()} in, patch length "
        f"{_inch(c['patch_length_m']).strip()} in; report: K = {c['K_report']:g}",
        "   The report does not give the radius it used.  K = 336 is reproduced with",
        f"   radius a = {a / INCH:.3f} in (diameter {2 * a / INCH:.2f} in); a published 8.00-14 "
        f"is {lo / INCH:.1f}-{hi / INCH:.1f} in",
        f"   in diameter (K = {k_lo:.0f} to {k_hi:.0f}): the diameter that gives K = 336 is "
        f"{(2 * a - hi) / INCH:.2f} in above",
        "   the largest published one.  K against the radius assumed:",
        "   radius [in]      K",
    ]
    lines += [f"   {row['radius_m'] / INCH:10.3f}  {row['K']:8.1f}" for row in c["radius_table"]]
    return "\n".join(lines)


def _aircraft(c: dict[str, Any]) -> str:
    return "\n".join(
        [
            f"2. Aircraft tire (Smiley and Horne, Fig. 7), K = {c['K_report']:g}",
            f"   at deflection/diameter H/D = {c['deflection_parameter']:g}: "
            f"footprint length/diameter L/D = {c['footprint_length_parameter']:.4f}",
            f"   (geometric intersection: {c['geometric_length_parameter']:.4f})",
        ]
    )


def _patch_table(t: dict[str, Any]) -> str:
    lines = [
        f"3. Patch length vs deflection, 8:00-14, K = {t['K']:g}, a = {t['radius_m'] / INCH:.3f} in"
        " (Fig. 5)",
        f"   Eq. (16) has no root below H = 7a/(K+8) = {t['min_deflection_m'] / INCH:.3f} in",
        "   deflection [in]  Eq.(16) patch [in]  geometric [in]  ratio",
    ]
    for row in t["rows"]:
        ratio = row["patch_length_m"] / row["geometric_length_m"]
        flag = "" if row["has_patch"] else "  (no root: point contact)"
        lines.append(
            f"   {_inch(row['deflection_m'])}          {_inch(row['patch_length_m'])}"
            f"          {_inch(row['geometric_length_m'])}    {ratio:5.3f}{flag}"
        )
    return "\n".join(lines)


def _exact_table(t: dict[str, Any]) -> str:
    lines = [
        f"4. Exact contact vs the Eq. (16) criterion, 8:00-14 on a flat road, K = {t['K']:g}",
        "   (dimensionless loads F = integral of q cos(theta); W = b E h^3/(12 a^2) F)",
        "   deflection [in]  regime  exact patch [in]  edge (point) load  exact F  "
        "Eq.(16) patch [in]  Eq.(16) F",
    ]
    for r in t["rows"]:
        lines.append(
            f"   {_inch(r['deflection_m'])}          {r['regime']:6s}  "
            f"{_inch(r['exact_patch_length_m'])}           {_edge(r):7.3f}"
            f"  {r['exact_load_parameter']:7.3f}  {_inch(r['report_patch_length_m'])}"
            f"             {r['report_load_parameter'] + 0.0:7.3f}"
        )
    lines.append(
        "   The exact patch is far shorter than the criterion's.  Calibrated with the exact "
        "solution,"
    )
    lines.append(
        f"   the same pair (1.0 in, 8.0 in) gives K = {t['K_exact_calibration']:,.0f} instead of "
        f"{t['K']:g}."
    )
    return "\n".join(lines)


def _edge(row: dict[str, Any]) -> float:
    """The edge line load of a patch, or the single load of a point contact (0 for none)."""
    for key in ("edge_line_load_parameter", "point_load_parameter"):
        if row.get(key) is not None:
            return float(row[key])
    return 0.0


def _stresses(s: dict[str, Any]) -> str:
    lo, hi = s["parameter_range"]
    lines = [
        "5. Critical inflation pressure, Eq. (25) (Fig. 8)",
        "   H/a      theta0 [rad]   p_i a^2/(E h^2)",
    ]
    lines += [
        f"   {r['deflection_ratio']:5.3f}    {r['theta0_rad']:10.5f}   "
        f"{r['critical_pressure_parameter']:10.4f}"
        for r in s["rows"]
    ]
    lines.append(
        f"   The parameter lies between {lo:g} and {hi:g} for H/a from 0 to "
        f"{s['deflection_ratio_at_1_2']:.4f}."
    )
    for ex in s["example"]:
        ex = {
            "radius_in": ex["radius_m"] / INCH,
            "h2_in2": ex["h2_m2"] / INCH**2,
            "modulus_psi": ex["modulus_Pa"] / PSI,
            "critical_pressure_psi": ex["critical_pressure_Pa"] / PSI,
        }
        lines.append(
            f"   worked example: parameter 1, a = {ex['radius_in']:g} in, "
            f"h^2 = {ex['h2_in2']:g} in^2, E = {ex['modulus_psi']:g} psi -> "
            f"p_i = {ex['critical_pressure_psi']:.4g} psi"
        )
    return "\n".join(lines)
