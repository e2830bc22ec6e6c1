"""Natural frequencies of the band on its foundation, axle fixed, for mode ``n``.

Two models, both on the band operator of Eq. (12) with the tension group ``S``: the stiffness
of the mode ``zeta = cos(n theta)`` is the symbol ``P_n = (n^2-1)^2 + S (n^2-1) + K``
(:meth:`BandOperator.symbol`, in units of ``alpha^2``); the models differ in the inertia.

``report``
    Eq. (9) as printed: radial inertia only, ``zeta_tautau + alpha^2 P_n zeta = 0``, so
    ``Omega_n^2 = alpha^2 P_n`` in the report's time ``tau = t/(a sqrt(rho/E))``.
``inextensible``
    The tangential inertia that inextensibility implies kept.  By Eq. (7a) the midsurface is
    inextensible, ``psi' = zeta`` (``psi = v/a`` the tangential displacement; the sign of ``psi``
    does not enter the energies).  For ``zeta = W cos(n theta)``, ``psi = (W/n) sin(n theta)``,
    so per unit midsurface, averaged over the circle, the kinetic energy is
    ``(rho h a^2/4)(1 + 1/n^2) W_t^2`` and the potential energy
    ``(E h/4)(alpha^2 P_n + kbar_t/n^2) W^2`` with the tangential
    foundation (pressure ``-k_t psi``, ``kbar_t = k_t a/(E h) = alpha^2 K_t``).  Lagrange's
    equation gives

        Omega_n^2 = alpha^2 (n^2 P_n + K_t)/(n^2 + 1),

    the report's value times ``n^2/(n^2 + 1)`` plus the tangential foundation.  ``n = 0`` is
    the rigid rotation (``zeta = 0``, ``psi`` constant) on ``k_t`` alone,
    ``Omega_0^2 = alpha^2 K_t``; ``n = 1`` is the rigid translation on ``k`` and ``k_t``,
    ``Omega_1^2 = alpha^2 (K + K_t)/2``.  With ``K = S = K_t = 0`` it is Hoppe's free ring,
    ``omega_n^2 = (E I/(rho A a^4)) n^2 (n^2-1)^2/(n^2+1)``.

The foundation damping ``-c dzeta/dt`` acts on the radial motion; the modal damping ratio is
``cbar g_n/(2 Omega_n)`` with ``cbar = c/(h sqrt(rho E))`` and ``g_n = 1`` (``report``) or
``n^2/(n^2+1)`` (``inextensible``, the radial share of the modal mass).

Every function takes floats or NumPy arrays that broadcast together (parameter sets against
orders ``n``): one call evaluates 10^6 (parameter set, n) pairs.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (7a), (9), (11), (17).
.. [2] Hoppe, R., "Vibrationen eines Ringes in seiner Ebene", J. reine angew. Math. 73 (1871),
       158-170 (the free ring, ``n^2 (n^2-1)^2/(n^2+1)``).
.. [3] Soedel, W., "Vibrations of Shells and Plates", 3rd ed., Marcel Dekker, 2004, Sec. 5.3
       (ring modes, inextensional approximation; prestressed ring).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..band.groups import (
    alpha_squared,
    foundation_ratio,
    product_of_powers,
    tension_group,
    time_scale,
)
from ..band.operator import BandOperator
from ..common.checks import as_float_array, check_nonnegative, check_positive, reject_first
from ..common.errors import ParameterError

__all__ = [
    "MODELS",
    "check_orders",
    "damping_parameter",
    "damping_ratio",
    "modal_stiffness",
    "natural_frequencies",
    "radial_share",
]

FloatArray = NDArray[np.float64]

#: The vibration models of this module.
MODELS = ("report", "inextensible")


def check_model(model: str) -> str:
    """``model``, checked to be one of :data:`MODELS`.

    Parameters
    ----------
    model : str
        The model name.

    Returns
    -------
    str
        ``model``.
    """
    if model not in MODELS:
        raise ParameterError("model", model, f"one of {', '.join(MODELS)}")
    return model


def check_orders(n: ArrayLike) -> FloatArray:
    """The mode orders ``n``, checked to be non-negative integers (as floats).

    Parameters
    ----------
    n : array_like
        Circumferential orders [-].

    Returns
    -------
    ndarray
        ``n`` as a float array.

    Examples
    --------
    >>> check_orders([0, 2, 3]).tolist()
    [0.0, 2.0, 3.0]
    """
    m = as_float_array("n", n)
    reject_first("n", m, (m < 0) | (m != np.round(m)), "a non-negative integer")
    return m


def modal_stiffness(
    n: ArrayLike,
    K: ArrayLike,
    S: ArrayLike = 0.0,
    K_t: ArrayLike = 0.0,
    *,
    model: str = "report",
) -> FloatArray:
    """``Omega_n^2/alpha^2``: the squared natural frequency of mode ``n`` in units of ``alpha^2``.

    ``report``: ``P_n``, the band symbol; ``inextensible``: ``(n^2 P_n + K_t)/(n^2 + 1)``
    (derivation in the module docstring).

    Parameters
    ----------
    n : array_like
        Mode orders, non-negative integers [-].
    K : array_like
        Foundation ratio (Eq. 17) [-], ``>= 0``.
    S : array_like, optional
        Tension group ``12 p_i a^3/(E h^3)`` [-]; 0 is the report's model.
    K_t : array_like, optional
        Tangential foundation ratio ``12 (k_t/E)(a/h)^3`` [-], ``>= 0``; ``inextensible`` only.
    model : {"report", "inextensible"}
        The inertia model.

    Returns
    -------
    ndarray
        ``Omega_n^2/alpha^2`` [-], broadcast over the inputs.

    Examples
    --------
    Hoppe's free ring, ``n^2 (n^2-1)^2/(n^2+1)``, and the report's ``(n^2-1)^2 + K``:

    >>> modal_stiffness([2, 3], 0.0, model="inextensible").tolist()
    [7.2, 57.6]
    >>> modal_stiffness([1, 2], 336.0).tolist()
    [336.0, 345.0]
    """
    m = check_orders(n)
    kt = check_nonnegative("K_t", K_t)
    symbol = np.asarray(BandOperator(K, S).symbol(m), dtype=float)
    if check_model(model) == "report":
        if np.any(kt != 0.0):
            raise ParameterError("K_t", float(kt.ravel()[0]), "0 for the report model")
        return symbol
    return (m**2 * symbol + kt) / (m**2 + 1.0)


def radial_share(n: ArrayLike, model: str = "report") -> FloatArray:
    """``g_n``, the radial share of the modal mass: 1 (``report``), ``n^2/(n^2+1)`` otherwise.

    Parameters
    ----------
    n : array_like
        Mode orders [-].
    model : {"report", "inextensible"}
        The inertia model.

    Returns
    -------
    ndarray
        ``g_n`` [-].

    Examples
    --------
    >>> radial_share([0, 1, 2], "inextensible").tolist()
    [0.0, 0.5, 0.8]
    """
    m = check_orders(n)
    if check_model(model) == "report":
        return np.ones_like(m)
    return m**2 / (m**2 + 1.0)


def natural_frequencies(
    n: ArrayLike,
    *,
    radius: ArrayLike,
    thickness: ArrayLike,
    modulus: ArrayLike,
    density: ArrayLike,
    foundation_modulus: ArrayLike | None = None,
    K: ArrayLike | None = None,
    pressure: ArrayLike = 0.0,
    tangential_modulus: ArrayLike = 0.0,
    model: str = "report",
) -> FloatArray:
    """Natural frequencies ``f_n = Omega_n/(2 pi a sqrt(rho/E))`` of the band, axle fixed [Hz].

    Parameters
    ----------
    n : array_like
        Mode orders, non-negative integers [-].
    radius, thickness : array_like
        Band radius ``a`` and thickness ``h`` [m].
    modulus : array_like
        Young's modulus ``E`` [Pa].
    density : array_like
        Band density ``rho`` [kg/m^3], ``> 0``.
    foundation_modulus : array_like, optional
        Radial foundation modulus ``k`` [Pa] (pressure per unit ``zeta``); or give ``K``.
    K : array_like, optional
        Foundation ratio (Eq. 17) [-], instead of ``foundation_modulus``.
    pressure : array_like, optional
        Inflation pressure ``p_i`` [Pa], giving ``S = 12 p_i a^3/(E h^3)``; 0 by default.
    tangential_modulus : array_like, optional
        Tangential foundation modulus ``k_t`` [Pa] (pressure per unit ``psi``);
        ``inextensible`` only.
    model : {"report", "inextensible"}
        The inertia model.

    Returns
    -------
    ndarray
        ``f_n`` [Hz], broadcast over the inputs.

    Examples
    --------
    The free ring (Hoppe), ``f_2 = sqrt(E h^2/(12 rho a^4) * 36/5)/(2 pi)``:

    >>> f = natural_frequencies(2, radius=0.3, thickness=0.01, modulus=1e8, density=1000.0,
    ...                         K=0.0, model="inextensible")
    >>> bool(np.isclose(f, np.sqrt(1e8 * 1e-4 / (12 * 1e3 * 0.3**4) * 7.2) / (2 * np.pi)))
    True
    """
    a2, ratio, tensions, tangential = band_groups(
        radius, thickness, modulus, foundation_modulus, K, pressure, tangential_modulus
    )
    lam = modal_stiffness(n, ratio, tensions, tangential, model=model)
    omega = np.sqrt(a2 * lam)
    return omega / (2.0 * np.pi * time_scale(radius, modulus, check_positive("density", density)))


def band_groups(
    radius: ArrayLike,
    thickness: ArrayLike,
    modulus: ArrayLike,
    foundation_modulus: ArrayLike | None,
    K: ArrayLike | None,
    pressure: ArrayLike,
    tangential_modulus: ArrayLike,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """``alpha^2, K, S, K_t`` from the dimensional band (``k`` or ``K`` given, not both).

    Parameters
    ----------
    radius, thickness : array_like
        Band radius ``a`` and thickness ``h`` [m].
    modulus : array_like
        Young's modulus ``E`` [Pa].
    foundation_modulus : array_like or None
        Radial foundation modulus ``k`` [Pa].
    K : array_like or None
        Foundation ratio [-], when ``foundation_modulus`` is None.
    pressure : array_like
        Inflation pressure ``p_i`` [Pa].
    tangential_modulus : array_like
        Tangential foundation modulus ``k_t`` [Pa].

    Returns
    -------
    tuple of ndarray
        ``alpha^2``, ``K``, ``S``, ``K_t`` [-].
    """
    if (foundation_modulus is None) == (K is None):
        raise ParameterError("K", K, "given, or foundation_modulus instead (exactly one)")
    a2 = np.asarray(alpha_squared(radius, thickness))
    ratio = (
        foundation_ratio(radius, thickness, modulus, foundation_modulus)
        if foundation_modulus is not None
        else check_nonnegative("K", K)  # type: ignore[arg-type]  # not None: checked above
    )
    Kt = product_of_powers(
        "K_t = 12 (k_t/E)(a/h)^3",
        12.0,
        tangential_modulus=(check_nonnegative("tangential_modulus", tangential_modulus), 1),
        modulus=(check_positive("modulus", modulus), -1),
        radius=(check_positive("radius", radius), 3),
        thickness=(check_positive("thickness", thickness), -3),
    )
    S = tension_group(radius, thickness, modulus, pressure)
    return a2, np.asarray(ratio, dtype=float), S, Kt


def damping_ratio(
    n: ArrayLike,
    *,
    thickness: ArrayLike,
    modulus: ArrayLike,
    density: ArrayLike,
    damping: ArrayLike,
    omega: ArrayLike,
    model: str = "report",
) -> FloatArray:
    """Modal damping ratio ``cbar g_n/(2 Omega_n)`` of the foundation damping [-].

    Parameters
    ----------
    n : array_like
        Mode orders [-].
    thickness : array_like
        Band thickness ``h`` [m].
    modulus : array_like
        Young's modulus ``E`` [Pa].
    density : array_like
        Band density ``rho`` [kg/m^3].
    damping : array_like
        Foundation damping ``c`` [Pa s], ``>= 0`` (pressure ``-c dzeta/dt``).
    omega : array_like
        ``Omega_n`` in the report's time [-] (``2 pi f_n a sqrt(rho/E)``).
    model : {"report", "inextensible"}
        The inertia model.

    Returns
    -------
    ndarray
        The ratio [-]; ``inf`` for a damped mode of zero stiffness, 0 without damping.

    Examples
    --------
    >>> r = damping_ratio(2, thickness=0.01, modulus=1e8, density=1e4, damping=1e3, omega=0.5)
    >>> round(float(r), 12)
    0.1
    """
    cbar = damping_parameter(thickness=thickness, modulus=modulus, density=density, damping=damping)
    top = cbar * radial_share(n, model)
    w = check_nonnegative("omega", omega)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(top == 0.0, 0.0, top / (2.0 * w))


def damping_parameter(
    *, thickness: ArrayLike, modulus: ArrayLike, density: ArrayLike, damping: ArrayLike
) -> FloatArray:
    """``cbar = c/(h sqrt(rho E))``: the foundation damping in the report's time [-].

    The damping pressure ``-c dzeta/dt`` of Eq. (9) (ERRATA: ``c`` in Pa s, ``t`` the
    dimensional time) is ``-cbar dzeta/dtau`` per ``E h/a``, with ``tau = t/(a sqrt(rho/E))``.

    Parameters
    ----------
    thickness : array_like
        Band thickness ``h`` [m].
    modulus : array_like
        Young's modulus ``E`` [Pa].
    density : array_like
        Band density ``rho`` [kg/m^3].
    damping : array_like
        Foundation damping ``c`` [Pa s], ``>= 0``.

    Returns
    -------
    ndarray
        ``cbar`` [-].

    Examples
    --------
    >>> round(float(damping_parameter(thickness=0.01, modulus=1e8, density=1e4, damping=1e3)), 12)
    0.1
    """
    return product_of_powers(
        "c/(h sqrt(rho E))",
        1.0,
        damping=(check_nonnegative("damping", damping), 1),
        thickness=(check_positive("thickness", thickness), -1),
        modulus=(check_positive("modulus", modulus), -0.5),
        density=(check_positive("density", density), -0.5),
    )
