"""Band and foundation parameters and the report's dimensionless groups.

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

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..common.checks import (
    as_float_array,
    check_nonnegative,
    check_positive,
    scalar_or_array,
)
from ..common.errors import ParameterError
from .operator import BandOperator

__all__ = [
    "BandParameters",
    "alpha_squared",
    "foundation_ratio",
    "kbar",
    "load_scale",
    "pbar",
    "time_scale",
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
    a = check_positive("radius", radius)
    h = check_positive("thickness", thickness)
    _check_thin(a, h)
    return scalar_or_array(h**2 / (12.0 * a**2))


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
        "radius",
        radius,
        "thickness",
        thickness,
        "modulus",
        modulus,
        "foundation_modulus",
        foundation_modulus,
    )
    return scalar_or_array(k * a / (e * h))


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
    a, h, e = _band("radius", radius, "thickness", thickness, "modulus", modulus)
    p = as_float_array("pressure", pressure)
    return scalar_or_array(p * a / (e * h))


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
        "radius",
        radius,
        "thickness",
        thickness,
        "modulus",
        modulus,
        "foundation_modulus",
        foundation_modulus,
    )
    return scalar_or_array(12.0 * (k / e) * (a / h) ** 3)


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
    a = check_positive("radius", radius)
    e = check_positive("modulus", modulus)
    rho = check_positive("density", density)
    return scalar_or_array(a * np.sqrt(rho / e))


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
    a = float(check_positive("radius", radius))
    b = float(check_positive("width", width))
    if by_band:
        for name, value in (("thickness", thickness), ("modulus", modulus)):
            if value is None:
                other = "modulus" if name == "thickness" else "thickness"
                raise ParameterError(name, None, f"given with {other} (or foundation_modulus)")
        _, h, e = _band("radius", a, "thickness", thickness, "modulus", modulus)
        return b * float(e) * float(h) ** 3 / (12.0 * a**2)
    if foundation_modulus is None:
        raise ParameterError(
            "thickness", None, "given with modulus, or foundation_modulus instead, for forces"
        )
    if K is None:
        raise ParameterError("K", None, "given with foundation_modulus")
    k = float(check_positive("foundation_modulus", foundation_modulus))
    return b * k * a / float(check_positive("K", K))


def _band(*named: object) -> tuple[FloatArray, ...]:
    """Check (name, value) pairs as positive, the radius and thickness also as thin."""
    values = {
        str(named[i]): check_positive(str(named[i]), named[i + 1])  # type: ignore[arg-type]
        for i in range(0, len(named), 2)
    }
    if "radius" in values and "thickness" in values:
        _check_thin(values["radius"], values["thickness"])
    return tuple(values.values())


def _check_thin(a: FloatArray, h: FloatArray) -> None:
    bad = np.broadcast_to(h >= a, np.broadcast_shapes(a.shape, h.shape))
    if np.any(bad):
        hb = np.broadcast_to(h, bad.shape)[bad].ravel()[0]
        ab = np.broadcast_to(a, bad.shape)[bad].ravel()[0]
        raise ParameterError("thickness", float(hb), f"< radius = {float(ab):g}")


@dataclass(frozen=True)
class BandParameters:
    """Running band and foundation of the cylindrical-shell analog.

    Either give the dimensional properties (``radius``, ``thickness``, ``modulus`` and
    ``foundation_modulus`` at least), or make the object from ``K`` alone with
    :meth:`from_K` for the dimensionless problems.

    Parameters
    ----------
    radius : float, optional
        Undeformed band radius ``a`` [m].
    width : float, optional
        Band width ``b`` [m]; needed only for forces.
    thickness : float, optional
        Band thickness ``h`` [m], ``0 < h < a``.
    modulus : float, optional
        Young's modulus ``E`` [Pa].
    foundation_modulus : float, optional
        Foundation modulus ``k`` [Pa] (pressure per unit ``zeta``).
    density : float, optional
        Band density ``rho`` [kg/m^3]; needed only for dynamics.
    damping : float, optional
        Distributed damping ``c`` [Pa s]; 0 by default.
    K_given : float, optional
        ``K`` when the object is made from ``K`` alone; use :meth:`from_K`.

    Examples
    --------
    >>> band = BandParameters(radius=0.35, width=0.2, thickness=0.01, modulus=1e8,
    ...                       foundation_modulus=1e5)
    >>> round(band.K, 6)
    514.5
    >>> BandParameters.from_K(336).K
    336.0
    """

    radius: float | None = None
    width: float | None = None
    thickness: float | None = None
    modulus: float | None = None
    foundation_modulus: float | None = None
    density: float | None = None
    damping: float = 0.0
    K_given: float | None = None

    def __post_init__(self) -> None:
        for name in ("radius", "width", "thickness", "modulus", "foundation_modulus", "density"):
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, float(check_positive(name, value)))
        object.__setattr__(self, "damping", float(check_nonnegative("damping", self.damping)))
        if self.radius is not None and self.thickness is not None:
            _check_thin(np.asarray(self.radius), np.asarray(self.thickness))
        if self.K_given is not None:
            object.__setattr__(self, "K_given", float(check_positive("K", self.K_given)))
            if self.foundation_modulus is not None:
                raise ParameterError(
                    "K", self.K_given, "given alone or derived from foundation_modulus, not both"
                )
        else:
            for name in ("radius", "thickness", "modulus", "foundation_modulus"):
                if getattr(self, name) is None:
                    raise ParameterError(
                        name,
                        None,
                        "given (radius, thickness, modulus and foundation_modulus are needed, "
                        "or make the parameters from K alone with BandParameters.from_K)",
                    )

    @classmethod
    def from_K(cls, K: float, **dimensions: float) -> BandParameters:
        """Parameters for the dimensionless problems, fixed by ``K`` alone (Eq. 12).

        Dimensional properties other than ``foundation_modulus`` may be added as keywords.
        """
        return cls(K_given=K, **dimensions)

    def _need(self, *names: str) -> tuple[float, ...]:
        missing = [n for n in names if getattr(self, n) is None]
        if missing:
            raise ParameterError(
                missing[0], None, "given: this BandParameters does not define it (made from K?)"
            )
        return tuple(float(getattr(self, n)) for n in names)

    @property
    def K(self) -> float:
        """``K = kbar/alpha^2 = 12 (k/E)(a/h)^3``, Eq. (17) [-]."""
        if self.K_given is not None:
            return self.K_given
        a, h, e, k = self._need("radius", "thickness", "modulus", "foundation_modulus")
        return float(foundation_ratio(a, h, e, k))

    @property
    def alpha_squared(self) -> float:
        """``alpha^2 = h^2/(12 a^2)`` [-]."""
        a, h = self._need("radius", "thickness")
        return float(alpha_squared(a, h))

    @property
    def kbar(self) -> float:
        """``kbar = k a/(E h)``, Eq. (11) [-]; with ``K`` given, ``K alpha^2``."""
        if self.foundation_modulus is None:
            return self.K * self.alpha_squared
        a, h, e, k = self._need("radius", "thickness", "modulus", "foundation_modulus")
        return float(kbar(a, h, e, k))

    @property
    def implied_foundation_modulus(self) -> float:
        """``k`` [Pa] implied by ``K`` and the band: ``k = K E h^3 / (12 a^3)`` (Eq. 17)."""
        if self.foundation_modulus is not None:
            return self.foundation_modulus
        e, a, h = self._need("modulus", "radius", "thickness")
        return self.K * e * h**3 / (12.0 * a**3)

    @property
    def time_scale(self) -> float:
        """Seconds per unit ``tau``: ``a sqrt(rho/E)`` [s]."""
        a, e, rho = self._need("radius", "modulus", "density")
        return float(time_scale(a, e, rho))

    @property
    def damping_parameter(self) -> float:
        """Coefficient of ``d zeta/d tau`` in Eq. (9) after division by ``E h / a`` [-].

        The report writes ``c a/(E h)``; with its pressure ``-c dzeta/dt`` and
        ``t = tau a sqrt(rho/E)`` the coefficient of the ``tau``-derivative is
        ``c / (h sqrt(E rho))``, which is what this returns.
        """
        h, e, rho = self._need("thickness", "modulus", "density")
        return self.damping / (h * np.sqrt(e * rho))

    @property
    def load_scale(self) -> float:
        """Force per unit dimensionless load, ``b E h^3 / (12 a^2)`` [N].

        From the band's thickness and modulus, or else from the foundation modulus and ``K``
        (:func:`load_scale`).
        """
        (a,) = self._need("radius")
        if self.thickness is not None and self.modulus is not None:
            return load_scale(a, self.width, thickness=self.thickness, modulus=self.modulus)
        return load_scale(a, self.width, foundation_modulus=self.foundation_modulus, K=self.K)

    @property
    def operator(self) -> BandOperator:
        """The band operator of Eq. (12) for this band's ``K``."""
        return BandOperator(self.K)

    def pbar(self, pressure: ArrayLike) -> float | FloatArray:
        """``pbar = p a/(E h)``, Eq. (11) [-], for a pressure [Pa] (positive inward)."""
        a, h, e = self._need("radius", "thickness", "modulus")
        return pbar(a, h, e, pressure)
