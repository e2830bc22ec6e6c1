"""Between property files and the band: a ``.tir`` file as measurements, a tire as a ``.tir``.

:func:`tir_measurements` samples what a file says about the structure over its load range
(:data:`~tireshell.fitting.mftyre.LOAD_RANGE` times ``FNOMIN``): the file's measured
``[DEFLECTION_LOAD_CURVE]`` where it has one, else the MF vertical force; the MF contact
length ``2a`` (6.x or 5.2) at the same loads; and the rigid-ring frequencies ``FREQ_LONG``
(the band's ``n = 1``) and ``FREQ_WINDUP`` (``n = 0``), for the inextensible inertia.
:func:`tire_to_tir` writes the ``[DIMENSION]``, ``[VERTICAL]``, ``[CONTACT_PATCH]``,
``[INERTIA]`` and ``[STRUCTURAL]`` parameters of a tire (:mod:`tireshell.fitting.mftyre`) into
a new property file or into a copy of an existing one.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..band.tire import Tire
from ..common.errors import ParameterError
from ..fitting.identify import Measurements
from ..fitting.mftyre import (
    LOAD_RANGE,
    StaticBand,
    contact_patch_parameters,
    pressure_parameter,
    structural_parameters,
    vertical_parameters,
)
from ..mf import patch, vertical
from .tir import TirFile
from .tir_model import vertical_parameters as file_vertical

__all__ = [
    "PRESSURE_SPAN",
    "SI_UNITS",
    "band_at_pressure",
    "tir_measurements",
    "tire_band",
    "tire_to_tir",
]

#: The ``[UNITS]`` of a file tireshell writes from scratch.
SI_UNITS = {
    "LENGTH": "meter",
    "FORCE": "newton",
    "ANGLE": "radians",
    "MASS": "kg",
    "TIME": "second",
}
_SAMPLES = 12
#: Loads sampled by load (``by_load``): each asks the band for its deflection, a root search.
_SAMPLES_BY_LOAD = 5


def tir_measurements(
    tir: TirFile, load_range: tuple[float, float] = LOAD_RANGE, *, by_load: bool = False
) -> tuple[Measurements, dict[str, Any]]:
    """What a property file says about the structure, as measurements of the band.

    Parameters
    ----------
    tir : TirFile
        The property file (SI).
    load_range : (float, float)
        Loads sampled from the MF formulas, in units of ``FNOMIN``; default
        :data:`~tireshell.fitting.mftyre.LOAD_RANGE`.
    by_load : bool
        Give the MF tangent stiffness (from the MF formula even where the file has a measured
        table) ``dFz/drho`` and contact length at each load
        (``stiffnesses`` and ``footprints_by_load``: the band is then asked for them at its
        own deflection under that load) instead of the load and contact length at the MF
        deflection.  A band whose load curve is shaped unlike the MF one (the MF curve at
        ``FNOMIN`` is nearly linear, the band's stiffens) can match the file's
        ``VERTICAL_STIFFNESS`` and contact length at ``FNOMIN`` this way, at the price of its
        deflection there.

    Returns
    -------
    measurements : Measurements
        Radius ``UNLOADED_RADIUS``, width ``WIDTH``; loads, footprints where the file has a
        contact patch, the rigid-ring frequencies where it has them.
    info : dict
        ``nominal_load_N`` and ``sources`` (which part of the file each kind came from).

    Raises
    ------
    ParameterError
        If the file lacks what the vertical force needs.

    Examples
    --------
    >>> from tireshell.io.tir import read_tir, shipped_files
    >>> m, info = tir_measurements(read_tir(shipped_files()["mf61"]))
    >>> m.count("loads"), m.count("footprints"), m.frequencies[0].tolist()
    (12, 12, [1.0, 0.0])
    """
    params = file_vertical(tir)
    r0, fz0 = params["unloaded_radius"], params["nominal_load"]
    width = tir.value("WIDTH")
    sources: dict[str, str] = {}
    table = tir.tables.get("DEFLECTION_LOAD_CURVE")
    if table is not None and table.rows.shape[0] >= 2 and load_range == LOAD_RANGE and not by_load:
        h, w = table.rows[:, 0], table.rows[:, 1]
        keep = h > 0.0
        h, w = h[keep], w[keep]
        sources["loads"] = "[DEFLECTION_LOAD_CURVE]"
    else:
        w = np.linspace(*load_range, _SAMPLES_BY_LOAD if by_load else _SAMPLES) * fz0
        h = np.asarray(vertical.deflection_at_load(w, **_mf_args(params)))
        sources["loads"] = "the MF vertical force (VERTICAL_STIFFNESS, Q_FZ2)"
    footprints = _footprints(tir, params, h, w, sources)
    frequencies = _frequencies(tir, sources)
    kinds: dict[str, Any] = {"loads": (h, w), "footprints": footprints}
    if by_load:
        stiffness = vertical.tangent_stiffness(h, **_mf_args(params))
        sources.pop("loads")
        sources["stiffnesses"] = "the MF vertical tangent stiffness (VERTICAL_STIFFNESS, Q_FZ2)"
        kinds = {"stiffnesses": (w, np.asarray(stiffness))}
        if footprints is not None:
            kinds["footprints_by_load"] = (w, footprints[1])
            sources["footprints_by_load"] = sources.pop("footprints")
    data = Measurements.of(
        r0, width=None if width is None else float(width), frequencies=frequencies, **kinds
    )
    return data, {"nominal_load_N": fz0, "sources": sources}


def _mf_args(params: dict[str, float]) -> dict[str, Any]:
    return {k: v for k, v in params.items() if k != "q_fz1" or v}


def _footprints(
    tir: TirFile, params: dict[str, float], h: Any, w: Any, sources: dict[str, str]
) -> tuple[Any, Any] | None:
    """The MF contact length ``2a`` at the loads, where the file has a contact patch."""
    r0 = params["unloaded_radius"]
    cz = params["vertical_stiffness"] * params["factor"]
    if tir.value("Q_RA1") is not None and tir.value("Q_RA2") is not None:
        a = patch.half_length(
            w, unloaded_radius=r0, vertical_stiffness=cz,
            q_ra1=float(tir.value("Q_RA1")), q_ra2=float(tir.value("Q_RA2")),
        )  # fmt: skip
        sources["footprints"] = "the MF 6.x contact length (Q_RA1, Q_RA2)"
    elif tir.value("Q_A1") is not None and tir.value("Q_A2") is not None:
        a = patch.half_length_52(
            w, unloaded_radius=r0, nominal_load=params["nominal_load"],
            q_a1=float(tir.value("Q_A1")), q_a2=float(tir.value("Q_A2")),
        )  # fmt: skip
        sources["footprints"] = "the MF 5.2 contact length (Q_A1, Q_A2)"
    else:
        return None
    return h, 2.0 * np.asarray(a)


def _frequencies(tir: TirFile, sources: dict[str, str]) -> tuple[Any, Any] | None:
    """``FREQ_LONG`` (the ring's translation, ``n = 1``), ``FREQ_WINDUP`` (rotation, ``n = 0``)."""
    pairs = [(1.0, tir.value("FREQ_LONG")), (0.0, tir.value("FREQ_WINDUP"))]
    given = [(n, float(f)) for n, f in pairs if isinstance(f, int | float) and f > 0]
    if not given:
        return None
    sources["frequencies"] = "FREQ_LONG (n = 1), FREQ_WINDUP (n = 0)"
    return np.array([n for n, _ in given]), np.array([f for _, f in given])


def tire_band(tire: Tire) -> StaticBand:
    """The static band of a tire file (its groups and load scale).

    Parameters
    ----------
    tire : Tire
        The tire (radius and load scale known).

    Returns
    -------
    StaticBand

    Raises
    ------
    ParameterError
        If the tire lacks the radius or the load scale.
    """
    if tire.radius is None:
        raise ParameterError("radius", None, "in the tire file ([band] radius)")
    return StaticBand(
        tire.radius,
        tire.K_value(),
        tire.S_value(),
        tire.tread_compliance_value(),
        tire.load_scale_value(),
    )


def tire_to_tir(tire: Tire, nominal_load: float, base: TirFile | None = None) -> TirFile:
    """The MF parameters a tire's band gives, in a new property file or a copy of ``base``.

    Parameters
    ----------
    tire : Tire
        The tire.
    nominal_load : float
        ``FNOMIN`` [N].
    base : TirFile, optional
        A property file to merge into (its other sections kept); default a new file.

    Returns
    -------
    TirFile
        With ``[DIMENSION]`` (``UNLOADED_RADIUS``, ``WIDTH``), ``[VERTICAL]`` (``FNOMIN``,
        ``VERTICAL_STIFFNESS``, ``Q_FZ2``, and ``PFZ1`` when the tire has an inflation
        pressure, width and load scale), ``[CONTACT_PATCH]`` (``Q_RA1``, ``Q_RA2``), and
        with the band's dimensions and density ``[INERTIA]`` (``BELT_MASS``, ``BELT_IYY``) and
        ``[STRUCTURAL]`` (``FREQ_LONG``, ``FREQ_WINDUP``); ``NOMPRES`` with the inflation.
    """
    band = tire_band(tire)
    r0 = band.radius
    tir = TirFile(name="tireshell.tir") if base is None else base
    if base is None:
        tir.sections["UNITS"] = dict(SI_UNITS)
    dims = tir.sections.setdefault("DIMENSION", {})
    dims["UNLOADED_RADIUS"] = r0
    if tire.width is not None:
        dims["WIDTH"] = tire.width
    vert = vertical_parameters(band, nominal_load, r0)
    tir.sections.setdefault("VERTICAL", {}).update(
        {k: vert[k] for k in ("FNOMIN", "VERTICAL_STIFFNESS", "Q_FZ2")}
    )
    contact = contact_patch_parameters(band, nominal_load, r0, vert["VERTICAL_STIFFNESS"])
    tir.sections.setdefault("CONTACT_PATCH", {}).update(
        {"Q_RA1": contact["Q_RA1"], "Q_RA2": contact["Q_RA2"]}
    )
    if tire.inflation_pressure is not None:
        tir.sections.setdefault("OPERATING_CONDITIONS", {})["NOMPRES"] = tire.inflation_pressure
        pfz1 = _pressure_effect(tire, nominal_load)
        if pfz1 is not None:
            tir.sections["VERTICAL"]["PFZ1"] = pfz1
    structural = _structural(tire)
    if structural:
        tir.sections.setdefault("INERTIA", {}).update(
            {k: structural[k] for k in ("BELT_MASS", "BELT_IYY")}
        )
        tir.sections.setdefault("STRUCTURAL", {}).update(
            {k: structural[k] for k in ("FREQ_LONG", "FREQ_WINDUP")}
        )
    return tir


#: Pressures, relative to the tire's, at which the band's stiffness gives ``PFZ1``.
PRESSURE_SPAN = (0.8, 1.0, 1.2)


def band_at_pressure(tire: Tire, pressure: float) -> StaticBand:
    """The tire's band at another inflation pressure: one band, its groups follow exactly.

    With the load scale ``Lambda`` and the width ``b``, ``E h^3 = 12 a^2 Lambda/b``, so
    ``S(p) = p a b/Lambda`` grows in proportion to ``p`` and ``K(p) = k(p) a b/Lambda`` with
    ``k(p) = k(p_i) + k'(p - p_i)`` (``k' = foundation_pressure_slope``) (issue 9, point 4;
    :mod:`tireshell.fitting.identify`).

    Parameters
    ----------
    tire : Tire
        The tire, with its inflation pressure (> 0), width and load scale.
    pressure : float
        The other pressure [Pa].

    Returns
    -------
    StaticBand
        The band at ``pressure``.

    Raises
    ------
    ParameterError
        If the tire lacks what the pressure dependence needs, or ``k(p) <= 0``.
    """
    band = tire_band(tire)
    p_i = tire.inflation_pressure
    if p_i is None or not p_i > 0.0 or tire.width is None:
        raise ParameterError("inflation_pressure", p_i, "> 0, with the width, for another pressure")
    per_k = band.radius * tire.width / band.load_scale  # K per unit k
    k = band.K / per_k + tire.foundation_pressure_slope * (pressure - p_i)
    if not k > 0.0:
        raise ParameterError("pressure", pressure, f"such that k(p) > 0 (here {k:.6g} Pa)")
    return StaticBand(
        band.radius, k * per_k, band.S * pressure / p_i, band.tread_compliance, band.load_scale
    )


def _pressure_effect(tire: Tire, nominal_load: float) -> float | None:
    """``PFZ1`` of the band's stiffness at :data:`PRESSURE_SPAN` times its pressure, or None
    when the tire does not say how its band changes with the pressure."""
    if tire.width is None or not (tire.inflation_pressure or 0.0) > 0.0:
        return None
    p_i = float(tire.inflation_pressure)  # type: ignore[arg-type]  # checked above
    pressures = np.array(PRESSURE_SPAN) * p_i
    stiffness = [band_at_pressure(tire, float(p)).stiffness(nominal_load) for p in pressures]
    return pressure_parameter(pressures, np.array(stiffness), p_i)


def _structural(tire: Tire) -> dict[str, float] | None:
    need = (tire.radius, tire.width, tire.thickness, tire.modulus, tire.density)
    if any(v is None for v in need):
        return None
    a, b, h, e, rho = (float(v) for v in need)  # type: ignore[arg-type]
    return structural_parameters(
        radius=a, width=b, thickness=h, modulus=e, density=rho, K=tire.K_value(),
        S=tire.S_value(), tangential_modulus=tire.tangential_foundation_modulus,
    )  # fmt: skip
