"""A tire as tireshell knows it: :class:`Tire`, the record of a tire file.

A tire is known by its band's dimensions (radius, width, thickness, modulus, density), its
foundation and inflation, and a tread layer; or, when the dimensions are not known (a band
identified from measurements), by the groups ``K`` and ``S`` of the report's equations and
the load scale that turns their loads into newtons.  The record keeps what is given and
derives the rest with :mod:`tireshell.band.groups`; given values that contradict each other
(a ``K`` beside the dimensions that imply another) are refused.  Files are read and written by
:mod:`tireshell.io.tirefile`.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (11), (17).
.. [2] tireshell issue 8 (the tension group ``S`` and the tread compliance ``c``) and issue 9
   (the tire file; the foundation modulus growing with the inflation, ``k(p)``).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..common.checks import (
    as_float_array,
    check_nonnegative,
    check_scalar_positive,
    check_single,
)
from ..common.errors import ParameterError
from .groups import check_thin, foundation_ratio, load_scale, tension_group, tread_compliance
from .parameters import BandParameters

__all__ = ["CONSISTENCY", "Tire"]

#: Relative difference beyond which a given group and the one its dimensions imply disagree.
CONSISTENCY = 1e-9

#: Fields that must be > 0, >= 0, or only finite (``S < 0`` is an external pressure).
_POSITIVE = (
    "radius",
    "width",
    "thickness",
    "modulus",
    "density",
    "foundation_modulus",
    "tread_stiffness",
    "K",
    "load_scale",
)
_NONNEGATIVE = (
    "inflation_pressure",
    "tangential_foundation_modulus",
    "damping",
    "tread_compliance",
)
_FINITE = ("foundation_pressure_slope", "S")


@dataclass(frozen=True)
class Tire:
    """A tire: its band, foundation, inflation and tread, or the groups of its equations.

    Every quantity is a plain SI float; None means not known.

    Parameters
    ----------
    name : str
        What the tire is called (free text).
    size : str, optional
        Its size designation (``"205/55R16 91V"``), as text.
    inflation_pressure : float, optional
        Inflation pressure ``p_i`` [Pa], gauge, ``>= 0``.
    radius, width, thickness : float, optional
        Band radius ``a``, width ``b`` and thickness ``h`` [m], ``0 < h < a``.
    modulus : float, optional
        Young's modulus ``E`` of the band [Pa].
    density : float, optional
        Band density ``rho`` [kg/m^3].
    foundation_modulus : float, optional
        Radial foundation modulus ``k`` [Pa] (pressure per unit ``w/a``), at
        ``inflation_pressure``.
    foundation_pressure_slope : float
        ``dk/dp_i`` [-]: the foundation at another pressure is
        ``k(p) = k + slope (p - p_i)`` (:meth:`foundation_modulus_at`); 0 by default.
    tangential_foundation_modulus : float
        Tangential foundation modulus ``k_t`` [Pa]; 0 by default.
    damping : float
        Foundation damping ``c`` [Pa s]; 0 by default.
    tread_stiffness : float, optional
        Stiffness ``k_tr`` of a Winkler tread layer [Pa/m], > 0.
    tread_compliance : float, optional
        Tread compliance group ``c = E h^3/(12 a^4 k_tr)`` [-], ``>= 0``.
    K : float, optional
        Foundation ratio ``K = 12 (k/E)(a/h)^3`` (Eq. 17) [-], > 0, for a tire whose
        dimensions are not known.
    S : float, optional
        Tension group ``S = 12 p_i a^3/(E h^3)`` [-].
    load_scale : float, optional
        Force per unit dimensionless load ``b E h^3/(12 a^2)`` [N], > 0.
    fit : dict
        Provenance written by an identification (standard errors, residuals, the data
        source): free-form, kept as it is.

    Raises
    ------
    ParameterError
        Naming the field: a value out of range or of the wrong type, or a ``K``, ``S``,
        ``tread_compliance`` or ``load_scale`` that the dimensions given contradict (beyond
        :data:`CONSISTENCY`, relative).

    Examples
    --------
    >>> tire = Tire(radius=0.35, thickness=0.01, modulus=1e8, foundation_modulus=1e5)
    >>> round(tire.K_value(), 6)
    514.5
    >>> Tire(K=336.0, S=2.0).S_value()
    2.0
    >>> Tire(radius=0.35, thickness=0.01, modulus=1e8, foundation_modulus=1e5, K=500.0)
    Traceback (most recent call last):
    ...
    tireshell.common.errors.ParameterError: K = 500.0 is invalid: must be ... 514.5 ...
    """

    name: str = ""
    size: str | None = None
    inflation_pressure: float | None = None
    radius: float | None = None
    width: float | None = None
    thickness: float | None = None
    modulus: float | None = None
    density: float | None = None
    foundation_modulus: float | None = None
    foundation_pressure_slope: float = 0.0
    tangential_foundation_modulus: float = 0.0
    damping: float = 0.0
    tread_stiffness: float | None = None
    tread_compliance: float | None = None
    K: float | None = None
    S: float | None = None
    load_scale: float | None = None
    fit: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if not isinstance(self.name, str):
            raise ParameterError("name", self.name, "a text")
        if self.size is not None and not isinstance(self.size, str):
            raise ParameterError("size", self.size, "a size designation text, such as 205/55R16")
        if not isinstance(self.fit, Mapping) or not all(isinstance(k, str) for k in self.fit):
            raise ParameterError("fit", self.fit, "a table (a dict with text keys)")
        object.__setattr__(self, "fit", dict(self.fit))
        checks: list[tuple[tuple[str, ...], Callable[[str, Any], float]]] = [
            (_POSITIVE, check_scalar_positive),
            (_NONNEGATIVE, lambda n, v: check_single(n, v, check_nonnegative(n, v))),
            (_FINITE, lambda n, v: check_single(n, v, as_float_array(n, v))),
        ]
        for names, check in checks:
            for name in names:
                value = getattr(self, name)
                if value is not None:
                    if isinstance(value, bool):  # a flag is no quantity
                        raise ParameterError(name, value, "a number")
                    object.__setattr__(self, name, check(name, value))
        if self.radius is not None and self.thickness is not None:
            check_thin(np.asarray(self.radius), np.asarray(self.thickness))
        self._check_consistent()

    # ------------------------------------------------------------------ derived groups

    def _given(self, *names: str) -> bool:
        return all(getattr(self, n) is not None for n in names)

    def _check_consistent(self) -> None:
        """Each group given beside the dimensions that imply it must agree with them."""
        pairs: list[tuple[str, Callable[[], float], str]] = []
        if self._given("K", "radius", "thickness", "modulus", "foundation_modulus"):
            pairs.append(("K", self._K_from_dimensions, "K = 12 (k/E)(a/h)^3 (Eq. 17)"))
        if self._given("S", "inflation_pressure", "radius", "thickness", "modulus"):
            pairs.append(("S", self._S_from_dimensions, "S = 12 p_i a^3/(E h^3)"))
        if self._given("tread_compliance", "tread_stiffness", "radius", "thickness", "modulus"):
            pairs.append(("tread_compliance", self._c_from_dimensions, "c = E h^3/(12 a^4 k_tr)"))
        if self.load_scale is not None and self._load_scale_known():
            pairs.append(("load_scale", self._load_scale_from_dimensions, "b E h^3/(12 a^2)"))
        for name, implied, formula in pairs:
            given, value = float(getattr(self, name)), implied()
            if not math.isclose(given, value, rel_tol=CONSISTENCY, abs_tol=0.0):
                raise ParameterError(
                    name,
                    given,
                    f"the {formula} = {value:.10g} of the dimensions given (within "
                    f"{CONSISTENCY:g} relative), or left out",
                )

    def _K_from_dimensions(self) -> float:
        return float(
            foundation_ratio(self.radius, self.thickness, self.modulus, self.foundation_modulus)  # type: ignore[arg-type]
        )

    def _S_from_dimensions(self) -> float:
        return float(
            tension_group(self.radius, self.thickness, self.modulus, self.inflation_pressure)  # type: ignore[arg-type]
        )

    def _c_from_dimensions(self) -> float:
        return float(
            tread_compliance(self.radius, self.thickness, self.modulus, self.tread_stiffness)  # type: ignore[arg-type]
        )

    def _load_scale_known(self) -> bool:
        if not self._given("radius", "width"):
            return False
        by_foundation = self.foundation_modulus is not None and (
            self.K is not None or self._given("thickness", "modulus")
        )
        return self._given("thickness", "modulus") or by_foundation

    def _load_scale_from_dimensions(self) -> float:
        a, b = float(self.radius), float(self.width)  # type: ignore[arg-type]
        if self._given("thickness", "modulus"):
            return load_scale(a, b, thickness=self.thickness, modulus=self.modulus)
        return load_scale(a, b, foundation_modulus=self.foundation_modulus, K=self.K_value())

    def K_value(self) -> float:
        """The foundation ratio: ``K`` as given, or ``12 (k/E)(a/h)^3`` (Eq. 17).

        Returns
        -------
        float
            ``K`` [-].

        Raises
        ------
        ParameterError
            Naming ``K`` when it is neither given nor derivable.

        Examples
        --------
        >>> Tire(K=336.0).K_value()
        336.0
        """
        if self.K is not None:
            return self.K
        if self._given("radius", "thickness", "modulus", "foundation_modulus"):
            return self._K_from_dimensions()
        raise ParameterError(
            "K",
            None,
            "given, or radius, thickness, modulus and foundation_modulus for "
            "K = 12 (k/E)(a/h)^3 (Eq. 17)",
        )

    def S_value(self) -> float:
        """The tension group: ``S`` as given, ``12 p_i a^3/(E h^3)``, or 0 uninflated.

        Returns
        -------
        float
            ``S`` [-]; 0 when neither ``S`` nor ``inflation_pressure`` is given (the report's
            uninflated band).

        Raises
        ------
        ParameterError
            Naming ``S`` when an inflation pressure is given without the radius, thickness
            and modulus that turn it into ``S``.

        Examples
        --------
        >>> tire = Tire(radius=0.3, thickness=0.01, modulus=1e8, inflation_pressure=2e5)
        >>> round(tire.S_value(), 9)
        648.0
        >>> Tire().S_value()
        0.0
        """
        if self.S is not None:
            return self.S
        if self.inflation_pressure is None:
            return 0.0
        if self._given("radius", "thickness", "modulus"):
            return self._S_from_dimensions()
        raise ParameterError(
            "S", None, "given, or radius, thickness and modulus with the inflation pressure"
        )

    def tread_compliance_value(self) -> float:
        """The tread compliance group: ``c`` as given, ``E h^3/(12 a^4 k_tr)``, or 0.

        Returns
        -------
        float
            ``c`` [-]; 0 when the tire has no tread layer.

        Raises
        ------
        ParameterError
            Naming ``tread_compliance`` when a tread stiffness is given without the radius,
            thickness and modulus.

        Examples
        --------
        >>> Tire(tread_compliance=1e-6).tread_compliance_value()
        1e-06
        """
        if self.tread_compliance is not None:
            return self.tread_compliance
        if self.tread_stiffness is None:
            return 0.0
        if self._given("radius", "thickness", "modulus"):
            return self._c_from_dimensions()
        raise ParameterError(
            "tread_compliance",
            None,
            "given, or radius, thickness and modulus with the tread stiffness",
        )

    def load_scale_value(self) -> float:
        """Force per unit dimensionless load: as given, ``b E h^3/(12 a^2)`` or ``b k a/K``.

        Returns
        -------
        float
            The load scale [N] (:func:`~tireshell.band.groups.load_scale`).

        Raises
        ------
        ParameterError
            Naming ``load_scale`` when it is neither given nor derivable.

        Examples
        --------
        >>> round(Tire(radius=0.35, width=0.15, thickness=0.01, modulus=1e8).load_scale_value(), 6)
        10.204082
        """
        if self.load_scale is not None:
            return self.load_scale
        if self._load_scale_known():
            return self._load_scale_from_dimensions()
        raise ParameterError(
            "load_scale",
            None,
            "given, or radius and width with thickness and modulus, or with "
            "foundation_modulus and K",
        )

    def foundation_modulus_at(self, pressure: float) -> float:
        """The foundation modulus at an inflation pressure: ``k(p) = k + slope (p - p_i)``.

        ``k`` is the foundation modulus given (at ``inflation_pressure``), or the one ``K``
        implies with the band, ``K E h^3/(12 a^3)`` (Eq. 17); the linear growth with the
        inflation is issue 9's model of an identified tire [2]_.

        Parameters
        ----------
        pressure : float
            Inflation pressure ``p`` [Pa].

        Returns
        -------
        float
            ``k(p)`` [Pa].

        Raises
        ------
        ParameterError
            If ``k`` is not known, the slope is not 0 and ``inflation_pressure`` is not
            given, or ``k(p)`` is not > 0 (named ``pressure``).

        Examples
        --------
        >>> tire = Tire(foundation_modulus=6e5, inflation_pressure=2e5,
        ...             foundation_pressure_slope=0.5)
        >>> tire.foundation_modulus_at(3e5)
        650000.0
        """
        p = check_single("pressure", pressure, as_float_array("pressure", pressure))
        k = self.foundation_modulus
        if k is None:
            k = self.band_parameters().implied_foundation_modulus
        if self.foundation_pressure_slope == 0.0:
            return float(k)
        if self.inflation_pressure is None:
            raise ParameterError(
                "inflation_pressure", None, "given with foundation_pressure_slope (k is at p_i)"
            )
        grown = k + self.foundation_pressure_slope * (p - self.inflation_pressure)
        if not grown > 0.0:
            raise ParameterError(
                "pressure", p, f"such that k(p) = k + slope (p - p_i) > 0 (here {grown:.6g} Pa)"
            )
        return float(grown)

    def band_parameters(self) -> BandParameters:
        """The band as :class:`~tireshell.band.parameters.BandParameters`.

        From the dimensions when ``radius``, ``thickness``, ``modulus`` and
        ``foundation_modulus`` are all given, else from ``K`` with the dimensions known
        (:meth:`BandParameters.from_K`).

        Returns
        -------
        BandParameters
            The band and its foundation (density and damping where given).

        Raises
        ------
        ParameterError
            Naming ``K`` when neither the dimensions nor ``K`` are given.

        Examples
        --------
        >>> Tire(K=336.0, radius=0.366).band_parameters().K
        336.0
        """
        known = {
            name: getattr(self, name)
            for name in ("radius", "width", "thickness", "modulus", "density")
            if getattr(self, name) is not None
        }
        if self._given("radius", "thickness", "modulus", "foundation_modulus"):
            return BandParameters(
                foundation_modulus=self.foundation_modulus, damping=self.damping, **known
            )
        return BandParameters.from_K(self.K_value(), damping=self.damping, **known)
