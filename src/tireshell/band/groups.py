"""The report's dimensionless groups and the load scale, from the band and its foundation.

The running band is a thin ring of radius ``a``, width ``b``, thickness ``h`` and Young's modulus
``E``, on an elastic foundation of modulus ``k``.  As in Eq. (9) of the report the foundation
pressure is ``-k zeta`` with ``zeta = w/a`` dimensionless, so ``k`` is a pressure [Pa] (the
pressure per unit dimensionless deflection; the Winkler modulus per metre of radial deflection is
``k/a`` [Pa/m]).  Likewise the damping pressure is ``-c dzeta/dt``, so ``c`` is in [Pa s].

All functions take SI floats or NumPy arrays and broadcast.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", report (1960s), Sections III-IV.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..common.checks import (
    as_float_array,
    broadcast_checked,
    check_nonnegative,
    check_positive,
    check_representable,
    check_scalar_positive,
    scalar_or_array,
)
from ..common.errors import ParameterError

__all__ = [
    "alpha_squared",
    "check_thin",
    "damping_group",
    "foundation_ratio",
    "kbar",
    "load_scale",
    "pbar",
    "pressure_scale",
    "product_of_powers",
    "speed_group",
    "tension_group",
    "time_scale",
    "tread_compliance",
]

FloatArray = NDArray[np.float64]


def alpha_squared(radius: ArrayLike, thickness: ArrayLike) -> float | FloatArray:
    """Bending parameter ``alpha^2 = h^2 / (12 a^2)`` (Section III).

    Parameters
    ----------
    radius : array_like
        Undeformed band radius ``a`` [m].
    thickness : array_like
        Band thickness ``h`` [m], with ``h < a``.

    Returns
    -------
    float or ndarray
        ``alpha^2`` [-].

    Examples
    --------
    >>> round(alpha_squared(0.35, 0.01), 15)
    6.8027210884e-05
    """
    a, h = _band(radius=radius, thickness=thickness)
    return scalar_or_array(
        product_of_powers("alpha^2 = h^2/(12 a^2)", 1.0 / 12.0, thickness=(h, 2), radius=(a, -2))
    )


def kbar(
    radius: ArrayLike, thickness: ArrayLike, modulus: ArrayLike, foundation_modulus: ArrayLike
) -> float | FloatArray:
    """Dimensionless foundation modulus ``kbar = k a / (E h)``, Eq. (11).

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    thickness : array_like
        Band thickness ``h`` [m], ``h < a``.
    modulus : array_like
        Young's modulus ``E`` of the band [Pa].
    foundation_modulus : array_like
        Foundation modulus ``k`` [Pa] (pressure per unit ``zeta = w/a``).

    Returns
    -------
    float or ndarray
        ``kbar`` [-].

    Examples
    --------
    >>> kbar(0.35, 0.01, 1.0e8, 1.0e5)
    0.035
    """
    a, h, e, k = _band(
        radius=radius, thickness=thickness, modulus=modulus, foundation_modulus=foundation_modulus
    )
    return scalar_or_array(
        product_of_powers(
            "kbar = k a/(E h)",
            1.0,
            radius=(a, 1),
            thickness=(h, -1),
            modulus=(e, -1),
            foundation_modulus=(k, 1),
        )
    )


def pbar(
    radius: ArrayLike, thickness: ArrayLike, modulus: ArrayLike, pressure: ArrayLike
) -> float | FloatArray:
    """Dimensionless pressure ``pbar = p a / (E h)``, Eq. (11).

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    thickness : array_like
        Band thickness ``h`` [m], ``h < a``.
    modulus : array_like
        Young's modulus ``E`` [Pa].
    pressure : array_like
        Pressure ``p`` [Pa], positive inward; either sign.

    Returns
    -------
    float or ndarray
        ``pbar`` [-].

    Examples
    --------
    >>> pbar(0.35, 0.01, 1.0e8, 2.0e5)
    0.07
    """
    a, h, e, p = _band(radius=radius, thickness=thickness, modulus=modulus, pressure=pressure)
    return scalar_or_array(
        product_of_powers(
            "pbar = p a/(E h)",
            1.0,
            radius=(a, 1),
            thickness=(h, -1),
            modulus=(e, -1),
            pressure=(p, 1),
        )
    )


def foundation_ratio(
    radius: ArrayLike, thickness: ArrayLike, modulus: ArrayLike, foundation_modulus: ArrayLike
) -> float | FloatArray:
    """The tire's single static parameter ``K = kbar/alpha^2 = 12 (k/E)(a/h)^3``, Eq. (17).

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    thickness : array_like
        Band thickness ``h`` [m], ``h < a``.
    modulus : array_like
        Young's modulus ``E`` of the band [Pa].
    foundation_modulus : array_like
        Foundation modulus ``k`` [Pa].

    Returns
    -------
    float or ndarray
        ``K`` [-].

    Examples
    --------
    >>> round(foundation_ratio(0.35, 0.01, 1.0e8, 1.0e5), 6)
    514.5
    """
    a, h, e, k = _band(
        radius=radius, thickness=thickness, modulus=modulus, foundation_modulus=foundation_modulus
    )
    return scalar_or_array(
        product_of_powers(
            "K = 12 (k/E)(a/h)^3",
            12.0,
            radius=(a, 3),
            thickness=(h, -3),
            modulus=(e, -1),
            foundation_modulus=(k, 1),
        )
    )


def time_scale(radius: ArrayLike, modulus: ArrayLike, density: ArrayLike) -> float | FloatArray:
    """Seconds per unit of dimensionless time: ``t = tau * a sqrt(rho/E)`` (Section III).

    Parameters
    ----------
    radius : array_like
        Band radius ``a`` [m].
    modulus : array_like
        Young's modulus ``E`` [Pa].
    density : array_like
        Band density ``rho`` [kg/m^3].

    Returns
    -------
    float or ndarray
        ``a sqrt(rho/E)`` [s].

    Examples
    --------
    >>> round(time_scale(0.35, 1.0e8, 1000.0), 12)
    0.001106797181
    """
    a, e, rho = _band(radius=radius, modulus=modulus, density=density)
    return scalar_or_array(
        product_of_powers(
            "a sqrt(rho/E)", 1.0, radius=(a, 1), modulus=(e, -0.5), density=(rho, 0.5)
        )
    )


def load_scale(
    radius: float,
    width: float | None,
    *,
    thickness: float | None = None,
    modulus: float | None = None,
    foundation_modulus: float | None = None,
    K: float | None = None,
) -> float:
    """Force per unit dimensionless load, ``b E h^3/(12 a^2)``.

    From the band (``thickness`` and ``modulus``), or from the foundation
    (``foundation_modulus`` and ``K``): by Eq. (17) ``E h^3 = 12 k a^3/K``, so the scale is
    ``b k a/K``.  A line load of dimensionless magnitude ``F`` (the integral of
    ``pbar/alpha^2`` over ``theta``) is a force ``F * load_scale`` on the band.

    Parameters
    ----------
    radius : float
        Band radius ``a`` [m].
    width : float
        Band width ``b`` [m].
    thickness, modulus : float, optional
        Band thickness ``h`` [m] and Young's modulus ``E`` [Pa], given together.
    foundation_modulus : float, optional
        Foundation modulus ``k`` [Pa], instead of ``thickness`` and ``modulus``, with ``K``.
    K : float, optional
        Foundation ratio (Eq. 17) [-], with ``foundation_modulus``.

    Returns
    -------
    float
        The load scale [N].

    Raises
    ------
    ParameterError
        Naming the missing or conflicting parameter when neither pair is complete.

    Examples
    --------
    >>> s1 = load_scale(0.35, 0.15, thickness=0.01, modulus=1e8)
    >>> k = 1e5
    >>> s2 = load_scale(0.35, 0.15, foundation_modulus=k,
    ...                 K=foundation_ratio(0.35, 0.01, 1e8, k))
    >>> bool(np.isclose(s1, s2))
    True
    """
    by_band = thickness is not None or modulus is not None
    if foundation_modulus is not None and by_band:
        raise ParameterError(
            "foundation_modulus", foundation_modulus, "given instead of thickness and modulus"
        )
    if width is None:
        given = "thickness/modulus" if by_band else "foundation_modulus"
        raise ParameterError("width", None, f"given with {given} (forces need the band width)")
    check_scalar_positive("radius", radius)
    b = check_scalar_positive("width", width)
    # a pressure on the band of width b over the arc a dtheta: the pressure scale times a b
    return _per_unit_q(
        ("the load scale b E h^3/(12 a^2)", "the load scale b k a/K"),
        radius,
        (thickness, modulus, foundation_modulus, K),
        width=b,
    )


def pressure_scale(
    radius: float,
    *,
    thickness: float | None = None,
    modulus: float | None = None,
    foundation_modulus: float | None = None,
    K: float | None = None,
) -> float:
    """Pascals per unit of the dimensionless pressure ``q = pbar/alpha^2``: ``E h^3/(12 a^3)``.

    By Eq. (11) ``pbar = p a/(E h)`` and ``alpha^2 = h^2/(12 a^2)``, so the contact pressure
    of Eq. (12) is ``p = q alpha^2 E h/a = q E h^3/(12 a^3)``; from the foundation instead
    (Eq. 17, ``E h^3 = 12 k a^3/K``) it is ``k/K``: ``q = K zeta`` is the pressure ``k zeta``
    of the foundation alone.  The load scale is this times ``a b`` (:func:`load_scale`).

    Parameters
    ----------
    radius : float
        Band radius ``a`` [m].
    thickness, modulus : float, optional
        Band thickness ``h`` [m] and Young's modulus ``E`` [Pa], given together.
    foundation_modulus : float, optional
        Foundation modulus ``k`` [Pa], instead of ``thickness`` and ``modulus``, with ``K``.
    K : float, optional
        Foundation ratio (Eq. 17) [-], with ``foundation_modulus``.

    Returns
    -------
    float
        The pressure scale [Pa].

    Raises
    ------
    ParameterError
        Naming the missing or conflicting parameter when neither pair is complete.

    Examples
    --------
    >>> round(pressure_scale(0.35, thickness=0.01, modulus=1e8), 6)
    194.36346
    >>> pressure_scale(0.35, foundation_modulus=1e5, K=500.0)
    200.0
    """
    return _per_unit_q(
        ("the pressure scale E h^3/(12 a^3)", "the pressure scale k/K"),
        radius,
        (thickness, modulus, foundation_modulus, K),
    )


def _per_unit_q(
    what: tuple[str, str],
    radius: float,
    band: tuple[float | None, float | None, float | None, float | None],
    width: float | None = None,
) -> float:
    """``E h^3/(12 a^3)`` or ``k/K`` [Pa], times ``a b`` with a ``width`` (the load scale).

    One product of all the inputs, so that an overflow names them (``what`` for the band and
    for the foundation); ``band`` is ``(thickness, modulus, foundation_modulus, K)``.
    """
    thickness, modulus, foundation_modulus, K = band
    by_band = thickness is not None or modulus is not None
    if foundation_modulus is not None and by_band:
        raise ParameterError(
            "foundation_modulus", foundation_modulus, "given instead of thickness and modulus"
        )
    a = check_scalar_positive("radius", radius)
    area = {} if width is None else {"width": (width, 1.0)}
    extra = 0.0 if width is None else 1.0  # the arc a dtheta of the load
    if by_band:
        if thickness is None:
            raise ParameterError("thickness", None, "given with modulus (or foundation_modulus)")
        if modulus is None:
            raise ParameterError("modulus", None, "given with thickness (or foundation_modulus)")
        h = check_scalar_positive("thickness", thickness)
        e = check_scalar_positive("modulus", modulus)
        check_thin(np.asarray(a), np.asarray(h))
        return float(
            product_of_powers(
                what[0],
                1.0 / 12.0,
                radius=(a, extra - 3.0),
                **area,
                thickness=(h, 3),
                modulus=(e, 1),
            )
        )
    if foundation_modulus is None:
        raise ParameterError(
            "thickness", None, "given with modulus, or foundation_modulus instead, for forces"
        )
    if K is None:
        raise ParameterError("K", None, "given with foundation_modulus")
    k = check_scalar_positive("foundation_modulus", foundation_modulus)
    return float(
        product_of_powers(
            what[1],
            1.0,
            radius=(a, extra),
            **area,
            foundation_modulus=(k, 1),
            K=(check_scalar_positive("K", K), -1),
        )
    )


def product_of_powers(what: str, constant: float, **factors: tuple[ArrayLike, float]) -> FloatArray:
    """``constant * prod(x**p)`` over ``name=(x, p)``, without overflow in between.

    Each ``x = m 2^e`` (:func:`numpy.frexp`, ``0.5 <= |m| < 1``) contributes ``m^p`` to a
    mantissa of modest size and ``e p`` to a binary exponent, applied once at the end
    (:func:`numpy.ldexp`): a result that is a float is found whatever its factors, and one that
    is not is refused rather than returned as ``inf`` or ``0``.

    Parameters
    ----------
    what : str
        The result, for the error message (``"kbar = k a/(E h)"``).
    constant : float
        Positive constant factor [-].
    **factors : tuple of (array_like, float)
        By parameter name: the checked, broadcast value ``x`` (nonzero where ``p < 0``, and
        positive where ``p`` is not an integer), in its unit, and the power ``p``, an integer or
        half an odd integer.

    Returns
    -------
    ndarray
        The product, in the unit of the product of the factors.

    Raises
    ------
    ParameterError
        If the product overflows, or underflows below the smallest normal float while no
        factor is zero; names every factor and its value.

    Examples
    --------
    >>> float(product_of_powers("x y^2", 1.0, x=(1e300, 1), y=(1e-200, 2)))
    1e-100
    """
    top, bottom = np.asarray(constant, dtype=float), np.asarray(1.0)
    exponent = np.asarray(0, dtype=np.int64)
    for x, power in factors.values():
        m, e = np.frexp(np.asarray(x, dtype=float))
        scaled = e * power  # an integer or half of one
        whole = np.floor(scaled)
        exponent = exponent + whole.astype(np.int64)
        if power > 0:
            top = top * m**power * np.exp2(scaled - whole)
        else:
            bottom = bottom * m**-power * np.exp2(whole - scaled)
    mantissa = top / bottom  # numerator over denominator, as the formulas are written
    with np.errstate(over="ignore", under="ignore"):
        result = np.ldexp(mantissa, exponent)
    lost = (mantissa != 0.0) & (np.abs(result) < np.finfo(float).tiny)
    inputs = {name: x for name, (x, _) in factors.items()}
    return check_representable(what, result, inputs, underflow=lost)


#: Parameters of :func:`_band` that may have either sign (the others must be positive).
_SIGNED = ("pressure",)


def _band(**named: ArrayLike) -> tuple[FloatArray, ...]:
    """Check each ``name=value`` (positive, or finite if signed) and broadcast them together,
    naming one whose shape does not fit; the radius and thickness also as thin."""
    values = {
        name: (as_float_array if name in _SIGNED else check_positive)(name, value)
        for name, value in named.items()
    }
    arrays = dict(zip(values, broadcast_checked(**values), strict=True))
    if "radius" in arrays and "thickness" in arrays:
        check_thin(arrays["radius"], arrays["thickness"])
    return tuple(arrays.values())


def check_thin(a: FloatArray, h: FloatArray) -> None:
    """Check ``h < a`` element-wise (broadcasting): a thin band is thinner than its radius.

    Parameters
    ----------
    a : ndarray
        Band radius [m].
    h : ndarray
        Band thickness [m].
    """
    bad = np.broadcast_to(h >= a, np.broadcast_shapes(a.shape, h.shape))
    if np.any(bad):
        hb = np.broadcast_to(h, bad.shape)[bad].ravel()[0]
        ab = np.broadcast_to(a, bad.shape)[bad].ravel()[0]
        raise ParameterError("thickness", float(hb), f"< radius = {float(ab):g}")


def tension_group(
    radius: ArrayLike, thickness: ArrayLike, modulus: ArrayLike, pressure: ArrayLike
) -> FloatArray:
    """The tension group of the inflated band, ``S = T a^2/(E I) = 12 p_i a^3/(E h^3)`` [-].

    The hoop tension is ``T = p_i b a`` and ``I = b h^3/12`` (issue 8, point 1).

    Parameters
    ----------
    radius, thickness : array_like
        Band radius ``a`` and thickness ``h`` [m].
    modulus : array_like
        Young's modulus ``E`` [Pa].
    pressure : array_like
        Inflation pressure ``p_i`` [Pa], ``>= 0``.

    Returns
    -------
    ndarray
        ``S`` [-].

    Examples
    --------
    >>> round(float(tension_group(0.3, 0.01, 1.0e8, 2.0e5)), 9)
    648.0
    """
    p = check_nonnegative("pressure", pressure)
    return product_of_powers(
        "S = 12 p_i a^3/(E h^3)",
        12.0,
        pressure=(p, 1),
        radius=(check_positive("radius", radius), 3),
        modulus=(check_positive("modulus", modulus), -1),
        thickness=(check_positive("thickness", thickness), -3),
    )


def speed_group(
    radius: ArrayLike,
    thickness: ArrayLike,
    modulus: ArrayLike,
    density: ArrayLike,
    speed: ArrayLike,
) -> FloatArray:
    """Speed group of the rolling band, ``M = wbar^2/alpha^2 = 12 rho V^2 a^2/(E h^2)`` [-].

    ``wbar = V sqrt(rho/E)`` is the spin ``w = V/a`` in the report's time ``tau = t/(a
    sqrt(rho/E))`` and ``alpha^2 = h^2/(12 a^2)`` (issue 8, point 4).  It scales the convected
    inertia and the centrifugal pressure of Eq. (9) in steady rolling
    (:attr:`~tireshell.band.operator.BandOperator.even`).

    Parameters
    ----------
    radius, thickness : array_like
        Band radius ``a`` and thickness ``h`` [m].
    modulus : array_like
        Young's modulus ``E`` [Pa].
    density : array_like
        Band density ``rho`` [kg/m^3].
    speed : array_like
        Rolling speed ``V`` [m/s], ``>= 0``.

    Returns
    -------
    ndarray
        ``M`` [-].

    Examples
    --------
    >>> round(float(speed_group(0.3, 0.01, 1.0e8, 1000.0, 10.0)), 9)
    10.8
    """
    return product_of_powers(
        "M = 12 rho V^2 a^2/(E h^2)",
        12.0,
        speed=(check_nonnegative("speed", speed), 2),
        density=(check_positive("density", density), 1),
        radius=(check_positive("radius", radius), 2),
        modulus=(check_positive("modulus", modulus), -1),
        thickness=(check_positive("thickness", thickness), -2),
    )


def damping_group(
    radius: ArrayLike,
    thickness: ArrayLike,
    modulus: ArrayLike,
    damping: ArrayLike,
    speed: ArrayLike,
) -> FloatArray:
    """Damping group of the rolling band, ``D = cbar wbar/alpha^2 = 12 c V a^2/(E h^3)`` [-].

    The damping pressure ``-c dzeta/dt`` of Eq. (9) in the road frame, ``d/dt -> -w
    d/dtheta``, is ``c (V/a) zeta'``: in the units of ``q`` (pressures over ``E h^3/(12
    a^3)``, Eq. 12) the coefficient ``12 c V a^2/(E h^3)``, which is ``cbar wbar/alpha^2`` with
    ``cbar = c/(h sqrt(rho E))`` (issue 8, point 4; the density cancels).

    Parameters
    ----------
    radius, thickness : array_like
        Band radius ``a`` and thickness ``h`` [m].
    modulus : array_like
        Young's modulus ``E`` [Pa].
    damping : array_like
        Foundation damping ``c`` [Pa s], ``>= 0``.
    speed : array_like
        Rolling speed ``V`` [m/s], ``>= 0``.

    Returns
    -------
    ndarray
        ``D`` [-].

    Examples
    --------
    >>> round(float(damping_group(0.3, 0.01, 1.0e8, 1000.0, 10.0)), 9)
    108.0
    """
    return product_of_powers(
        "D = 12 c V a^2/(E h^3)",
        12.0,
        damping=(check_nonnegative("damping", damping), 1),
        speed=(check_nonnegative("speed", speed), 1),
        radius=(check_positive("radius", radius), 2),
        modulus=(check_positive("modulus", modulus), -1),
        thickness=(check_positive("thickness", thickness), -3),
    )


def tread_compliance(
    radius: ArrayLike, thickness: ArrayLike, modulus: ArrayLike, tread_stiffness: ArrayLike
) -> FloatArray:
    """The tread compliance group ``c = E h^3/(12 a^4 k_tr)`` of a Winkler tread layer [-].

    Between the band and the road the tread rubber is compressed locally, a Winkler layer of
    stiffness ``k_tr`` [Pa/m]: a pressure ``p = k_tr delta`` [Pa] for a compression ``delta``
    [m] (issue 8, point 2).  Where the layer touches the road its compression is the
    interference of the band with the surface less the band's inward displacement along the
    ray, ``delta = a (g - zeta)`` (``g = 1 - s/a`` the gap function, ``zeta = w/a``).  In the
    pressure of Eq. (12), ``q = pbar/alpha^2 = (p a/(E h)) (12 a^2/h^2) = 12 p a^3/(E h^3)``
    (Eqs. 11, 12, ``alpha^2 = h^2/(12 a^2)``), this reads
    ``q = 12 a^4 k_tr (g - zeta)/(E h^3)``, i.e. ``zeta + c q = g`` with the group above.  With
    Eq. (17), ``c K = (k/a)/k_tr``: the foundation's Winkler modulus per metre against the
    tread's.

    Parameters
    ----------
    radius, thickness : array_like
        Band radius ``a`` and thickness ``h`` [m].
    modulus : array_like
        Young's modulus ``E`` of the band [Pa].
    tread_stiffness : array_like
        Tread layer stiffness ``k_tr`` [Pa/m] (pressure per metre of compression), ``> 0``.

    Returns
    -------
    ndarray
        ``c`` [-].

    Examples
    --------
    >>> round(float(tread_compliance(0.3, 0.01, 1.0e8, 5.0e8)), 15)
    2.057613169e-06
    """
    return product_of_powers(
        "c = E h^3/(12 a^4 k_tr)",
        1.0 / 12.0,
        modulus=(check_positive("modulus", modulus), 1),
        thickness=(check_positive("thickness", thickness), 3),
        radius=(check_positive("radius", radius), -4),
        tread_stiffness=(check_positive("tread_stiffness", tread_stiffness), -1),
    )
