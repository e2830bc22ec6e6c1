"""What a property file says about the structure: the MF formulas with a file's parameters.

The glue between :mod:`tireshell.io.tir` (the file, in SI) and :mod:`tireshell.mf` (the
formulas on plain floats): the vertical-force parameters of a file, and its nominal quantities
(stiffness, deflection, contact length and width at ``FNOMIN``) as ``tireshell tir`` prints
them.  The file is evaluated at its ``INFLPRES`` against ``NOMPRES`` (both, or neither), at
rest, with no in-plane forces.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..common.errors import ParameterError
from ..mf import patch, ring, vertical
from .tir import TirFile

__all__ = ["curve_deflection_at_load", "nominal_quantities", "vertical_parameters"]


def _number(tir: TirFile, key: str, default: float | None = None) -> float:
    value = tir.value(key, default)
    if value is None:
        raise ParameterError(tir.name, f"no {key}", f"a property file that gives {key}")
    if isinstance(value, str):
        raise ParameterError(tir.name, value, f"a number for {key}")
    return float(value)


def vertical_parameters(tir: TirFile) -> dict[str, float]:
    """The keyword arguments of :func:`tireshell.mf.vertical.vertical_force` for a file.

    Parameters
    ----------
    tir : TirFile
        The property file (SI).

    Returns
    -------
    dict
        ``unloaded_radius`` [m], ``nominal_load`` [N], ``vertical_stiffness`` [N/m],
        ``q_fz2`` [-] (0 when absent: MF 5.x and PAC2002 are linear), ``q_fz1`` [-] (0: from
        the stiffness) and ``factor`` [-] (pressure ``INFLPRES`` against ``NOMPRES`` with
        ``PFZ1``, at rest).

    Raises
    ------
    ParameterError
        If the file lacks ``UNLOADED_RADIUS``, ``FNOMIN`` or ``VERTICAL_STIFFNESS``.

    Examples
    --------
    >>> from tireshell.io.tir import read_tir, shipped_files
    >>> vertical_parameters(read_tir(shipped_files()["fed_60psi"]))["vertical_stiffness"]
    565190.0
    """
    pressures = {}
    if tir.value("INFLPRES") is not None and tir.value("NOMPRES") is not None:
        pressures = {
            "pressure": _number(tir, "INFLPRES"),
            "nominal_pressure": _number(tir, "NOMPRES"),
        }
    factor = vertical.correction_factor(pfz1=_number(tir, "PFZ1", 0.0), **pressures)
    return {
        "unloaded_radius": _number(tir, "UNLOADED_RADIUS"),
        "nominal_load": _number(tir, "FNOMIN"),
        "vertical_stiffness": _number(tir, "VERTICAL_STIFFNESS"),
        "q_fz2": _number(tir, "Q_FZ2", 0.0),
        "q_fz1": _number(tir, "Q_FZ1", 0.0),
        "factor": factor,
    }


def curve_deflection_at_load(tir: TirFile, load: float) -> float | None:
    """The deflection of the file's measured ``[DEFLECTION_LOAD_CURVE]`` at ``load`` [m].

    Parameters
    ----------
    tir : TirFile
        The property file (SI).
    load : float
        Vertical force [N].

    Returns
    -------
    float or None
        Linear interpolation of the table's ``pen`` against ``fz`` [m]; None when the file has
        no such table or the load is beyond it.

    Examples
    --------
    >>> from tireshell.io.tir import read_tir, shipped_files
    >>> round(curve_deflection_at_load(read_tir(shipped_files()["fed_60psi"]), 21124.16), 6)
    0.04
    """
    table = tir.tables.get("DEFLECTION_LOAD_CURVE")
    if table is None or len(table.columns) != 2:
        return None
    pen, fz = table.column(table.columns[0]), table.column(table.columns[1])
    if not (np.all(np.diff(fz) > 0) and fz[0] <= load <= fz[-1]):
        return None
    return float(np.interp(load, fz, pen))


def nominal_quantities(tir: TirFile) -> dict[str, Any]:
    """The file's structural quantities at ``FNOMIN`` (the ``derived`` of ``tireshell tir``).

    Parameters
    ----------
    tir : TirFile
        The property file (SI).

    Returns
    -------
    dict
        ``nominal_load_N``; ``vertical_stiffness_N_m`` (the MF tangent stiffness at the nominal
        load: ``VERTICAL_STIFFNESS`` itself at ``INFLPRES = NOMPRES``);
        ``deflection_at_nominal_load_m`` (MF curve) and, with a measured table,
        ``curve_deflection_at_nominal_load_m``; ``contact_length_at_nominal_load_m`` (``2 a``)
        and ``contact_width_at_nominal_load_m`` (``2 b``), None when the file has no contact
        patch parameters; ``belt_translation_stiffness_N_m`` and
        ``belt_windup_stiffness_N_m_per_rad`` from ``FREQ_LONG``/``FREQ_WINDUP`` when the file
        has them; ``notes`` (list of str) on what is missing.

    Raises
    ------
    ParameterError
        If the file lacks the vertical parameters or they are out of range.

    Examples
    --------
    >>> from tireshell.io.tir import read_tir, shipped_files
    >>> d = nominal_quantities(read_tir(shipped_files()["mf61"]))
    >>> round(d["contact_length_at_nominal_load_m"], 5)
    0.15246
    >>> round(d["contact_width_at_nominal_load_m"], 5)
    0.21302
    """
    params = vertical_parameters(tir)
    fz0 = params["nominal_load"]
    rho = float(vertical.deflection_at_load(fz0, **params))
    notes: list[str] = []
    out: dict[str, Any] = {
        "nominal_load_N": fz0,
        "vertical_stiffness_N_m": float(vertical.tangent_stiffness(rho, **params)),
        "deflection_at_nominal_load_m": rho,
        "curve_deflection_at_nominal_load_m": curve_deflection_at_load(tir, fz0),
        **_patch(tir, params, notes),
        **_ring(tir, notes),
    }
    if tir.value("Q_FZ2") is None:
        notes.append("no Q_FZ2: the MF vertical spring is linear (MF 5.x / PAC2002)")
    out["notes"] = notes
    return out


def _patch(tir: TirFile, params: dict[str, float], notes: list[str]) -> dict[str, float | None]:
    fz0, r0 = params["nominal_load"], params["unloaded_radius"]
    cz = params["vertical_stiffness"] * params["factor"]  # Cz (1 + PFZ1 dp_i)
    if tir.value("Q_RA1") is not None and tir.value("Q_RA2") is not None:
        a = patch.half_length(fz0, unloaded_radius=r0, vertical_stiffness=cz,
                              q_ra1=_number(tir, "Q_RA1"), q_ra2=_number(tir, "Q_RA2"))  # fmt: skip
    elif tir.value("Q_A1") is not None and tir.value("Q_A2") is not None:
        a = patch.half_length_52(fz0, unloaded_radius=r0, nominal_load=fz0,
                                 q_a1=_number(tir, "Q_A1"), q_a2=_number(tir, "Q_A2"))  # fmt: skip
    else:
        notes.append("no Q_RA1/Q_RA2 (6.x) or Q_A1/Q_A2 (5.2): no MF contact length")
        a = None
    b = None
    if tir.value("Q_RB1") is not None and tir.value("Q_RB2") is not None:
        b = patch.half_width(fz0, unloaded_radius=r0, width=_number(tir, "WIDTH"),
                             vertical_stiffness=cz, q_rb1=_number(tir, "Q_RB1"),
                             q_rb2=_number(tir, "Q_RB2"))  # fmt: skip
    elif a is not None and tir.value("Q_A1") is not None:
        b = _number(tir, "WIDTH") / 2.0  # MF 5.2: b = W / 2
    return {
        "contact_length_at_nominal_load_m": None if a is None else 2.0 * float(a),
        "contact_width_at_nominal_load_m": None if b is None else 2.0 * float(b),
    }


def _ring(tir: TirFile, notes: list[str]) -> dict[str, float]:
    out = {}
    for freq, inertia, key in (
        ("FREQ_LONG", "BELT_MASS", "belt_translation_stiffness_N_m"),
        ("FREQ_WINDUP", "BELT_IYY", "belt_windup_stiffness_N_m_per_rad"),
    ):
        if tir.value(freq) is not None and tir.value(inertia) is not None:
            out[key] = ring.ring_stiffness(_number(tir, freq), _number(tir, inertia))
        else:
            notes.append(f"no {freq} with {inertia}: no rigid-ring stiffness from it")
    return out
