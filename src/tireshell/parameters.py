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

from ._validation import (
    ParameterError,
    as_float_array,
    check_nonnegative,
    check_positive,
    scalar_or_array,
)

FloatArray = NDArray[np.float64]


def alpha_squared(radius: ArrayLike, thickness: ArrayLike) -> float | FloatArray:
    """Bending parameter ``alpha^2 = h^2 / (12 a^2)`` (Section III) [-].

    Parameters
    ----------
    radius : array_like
        Undeformed band radius ``a`` [m].
    thickness : array_like
        Band thickness ``h`` [m], with ``h < a``.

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
    foundation_modulus: ArrayLike, radius: ArrayLike, modulus: ArrayLike, thickness: ArrayLike
) -> float | FloatArray:
    """Dimensionless foundation modulus ``kbar = k a / (E h)``, Eq. (11) [-].

    Examples
    --------
    >>> kbar(1.0e5, 0.35, 1.0e8, 0.01)
    0.035
    """
    k = check_positive("foundation_modulus", foundation_modulus)
    a = check_positive("radius", radius)
    e = check_positive("modulus", modulus)
    h = check_positive("thickness", thickness)
    _check_thin(a, h)
    return scalar_or_array(k * a / (e * h))


def pbar(
    pressure: ArrayLike, radius: ArrayLike, modulus: ArrayLike, thickness: ArrayLike
) -> float | FloatArray:
    """Dimensionless pressure ``pbar = p a / (E h)``, Eq. (11) [-].

    ``pressure`` is positive inward and may take either sign.

    Examples
    --------
    >>> pbar(2.0e5, 0.35, 1.0e8, 0.01)
    0.07
    """
    p = as_float_array("pressure", pressure)
    a = check_positive("radius", radius)
    e = check_positive("modulus", modulus)
    h = check_positive("thickness", thickness)
    _check_thin(a, h)
    return scalar_or_array(p * a / (e * h))


def foundation_ratio(
    foundation_modulus: ArrayLike, modulus: ArrayLike, radius: ArrayLike, thickness: ArrayLike
) -> float | FloatArray:
    """The tire's single static parameter ``K = kbar/alpha^2 = 12 (k/E)(a/h)^3``, Eq. (17) [-].

    Parameters
    ----------
    foundation_modulus : array_like
        Foundation modulus ``k`` [Pa].
    modulus : array_like
        Young's modulus ``E`` of the band [Pa].
    radius : array_like
        Band radius ``a`` [m].
    thickness : array_like
        Band thickness ``h`` [m].

    Examples
    --------
    >>> round(foundation_ratio(1.0e5, 1.0e8, 0.35, 0.01), 6)
    514.5
    """
    k = check_positive("foundation_modulus", foundation_modulus)
    e = check_positive("modulus", modulus)
    a = check_positive("radius", radius)
    h = check_positive("thickness", thickness)
    _check_thin(a, h)
    return scalar_or_array(12.0 * (k / e) * (a / h) ** 3)


def time_scale(radius: ArrayLike, modulus: ArrayLike, density: ArrayLike) -> float | FloatArray:
    """Seconds per unit of dimensionless time: ``t = tau * a sqrt(rho/E)`` (Section III) [s].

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
    width: float,
    radius: float,
    *,
    modulus: float | None = None,
    thickness: float | None = None,
    foundation_modulus: float | None = None,
    K: float | None = None,
) -> float:
    """Force per unit dimensionless load, ``b E h^3/(12 a^2)`` [N].

    From the band (``modulus`` and ``thickness``), or from the foundation (``foundation_modulus``
    and ``K``): by Eq. (17) ``E h^3 = 12 k a^3/K``, so the scale is ``b k a/K``.

    Examples
    --------
    >>> s1 = load_scale(0.15, 0.35, modulus=1e8, thickness=0.01)
    >>> k = 1e5
    >>> s2 = load_scale(0.15, 0.35, foundation_modulus=k,
    ...                 K=foundation_ratio(k, 1e8, 0.35, 0.01))
    >>> bool(np.isclose(s1, s2))
    True
    """
    b = float(check_positive("width", width))
    a = float(check_positive("radius", radius))
    if modulus is not None and thickness is not None:
        e = float(check_positive("modulus", modulus))
        h = float(check_positive("thickness", thickness))
        _check_thin(np.asarray(a), np.asarray(h))
        return b * e * h**3 / (12.0 * a**2)
    if foundation_modulus is not None and K is not None:
        k = float(check_positive("foundation_modulus", foundation_modulus))
        return b * k * a / float(check_positive("K", K))
    raise ParameterError(
        "load_scale", "underdetermined", "given modulus and thickness, or foundation_modulus and K"
    )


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
        k, e, a, h = self._need("foundation_modulus", "modulus", "radius", "thickness")
        return float(foundation_ratio(k, e, a, h))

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
        k, a, e, h = self._need("foundation_modulus", "radius", "modulus", "thickness")
        return float(kbar(k, a, e, h))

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

        A line load of dimensionless magnitude ``F`` (the integral of ``pbar/alpha^2`` over
        ``theta``) is a force ``F * load_scale`` on the band.
        """
        b, e, h, a = self._need("width", "modulus", "thickness", "radius")
        return load_scale(b, a, modulus=e, thickness=h)

    def pbar(self, pressure: ArrayLike) -> float | FloatArray:
        """``pbar = p a/(E h)``, Eq. (11) [-], for a pressure [Pa] (positive inward)."""
        a, e, h = self._need("radius", "modulus", "thickness")
        return pbar(pressure, a, e, h)
