"""The band and its foundation as one object: :class:`BandParameters`.

The groups it derives (Eqs. 11 and 17, the time and load scales) are computed by
:mod:`tireshell.band.groups`, re-exported here.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Sections III-IV.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..common.checks import check_nonnegative, check_scalar_positive, check_single
from ..common.errors import ParameterError
from .groups import (
    alpha_squared,
    check_thin,
    foundation_ratio,
    kbar,
    load_scale,
    pbar,
    pressure_scale,
    product_of_powers,
    time_scale,
)
from .operator import BandOperator

__all__ = [
    "BandParameters",
    "alpha_squared",
    "foundation_ratio",
    "kbar",
    "load_scale",
    "pbar",
    "pressure_scale",
    "time_scale",
]

FloatArray = NDArray[np.float64]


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
                object.__setattr__(self, name, check_scalar_positive(name, value))
        damping = check_single("damping", self.damping, check_nonnegative("damping", self.damping))
        object.__setattr__(self, "damping", damping)
        if self.radius is not None and self.thickness is not None:
            check_thin(np.asarray(self.radius), np.asarray(self.thickness))
        if self.K_given is not None:
            object.__setattr__(self, "K_given", check_scalar_positive("K", self.K_given))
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
            _ = self.K  # refuse a band whose K is not a float

    @classmethod
    def from_K(cls, K: float, **dimensions: float) -> BandParameters:
        """Parameters for the dimensionless problems, fixed by ``K`` alone (Eq. 12).

        Dimensional properties other than ``foundation_modulus`` may be added as keywords.

        Parameters
        ----------
        K : float
            Foundation ratio ``K = kbar/alpha^2`` (Eq. 17) [-], > 0.
        **dimensions : float
            Any of ``radius`` [m], ``width`` [m], ``thickness`` [m], ``modulus`` [Pa],
            ``density`` [kg/m^3] and ``damping`` [Pa s], as in the constructor; the
            foundation modulus is then implied by ``K``
            (:attr:`implied_foundation_modulus`).

        Returns
        -------
        BandParameters
            With ``K_given = K``.

        Raises
        ------
        ParameterError
            If ``K`` or a dimension is out of range, or ``foundation_modulus`` is given.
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
        k = product_of_powers(
            "k = K E h^3/(12 a^3)",
            1.0 / 12.0,
            K=(self.K, 1),
            modulus=(e, 1),
            thickness=(h, 3),
            radius=(a, -3),
        )
        return float(k)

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
        ratio = product_of_powers(
            "c/(h sqrt(E rho))",
            1.0,
            damping=(self.damping, 1),
            thickness=(h, -1),
            modulus=(e, -0.5),
            density=(rho, -0.5),
        )
        return float(ratio)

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
        """``pbar = p a/(E h)``, Eq. (11) [-], for a pressure [Pa] (positive inward).

        Parameters
        ----------
        pressure : array_like
            Pressure ``p`` [Pa], positive inward; either sign.

        Returns
        -------
        float or ndarray
            ``pbar`` [-], shaped like ``pressure``.

        Raises
        ------
        ParameterError
            If the band's ``radius``, ``thickness`` or ``modulus`` is not given.
        """
        a, h, e = self._need("radius", "thickness", "modulus")
        return pbar(a, h, e, pressure)
