"""Load-deflection curves, vertical stiffness and calibration with the exact contact solution.

The contact solution gives the dimensionless load ``F(H/a; K)`` carried on a surface
(:mod:`tireshell.contact`); the force is ``W = S F`` with the load scale
``S = b E h^3/(12 a^2)`` [N] (:attr:`tireshell.BandParameters.load_scale`).  From measurements:

* :func:`fit_K_exact`: ``K`` from (deflection, patch length) pairs, by least squares on the
  patch length of the exact solution (the report's calibration, Section V, with the exact
  contact in place of Eq. 16);
* :func:`fit_load_scale`: ``S`` (hence ``E h^3`` with ``b``, and ``k`` with ``K``) from
  (deflection, load) pairs at a known ``K``, by linear least squares, or ``K`` and ``S``
  together when ``K`` is not given.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Sections IV-V.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..common.checks import check_deflection, check_positive, check_scalar_positive
from ..common.errors import ParameterError
from .grid import DEFAULT_NODES
from .limits import check_contact_deflection, check_contact_K, check_curve_work
from .solve import Method, check_method, check_progress, contact_problem, solve_contact
from .surfaces import Surface

__all__ = ["MAX_POINTS", "LoadDeflectionCurve", "load_deflection"]

FloatArray = NDArray[np.float64]

#: Most deflections on one curve: each is a contact solve (up to about a second on the finest
#: grids), so that a curve ends in reasonable time.
MAX_POINTS = 1001


@dataclass(frozen=True)
class LoadDeflectionCurve:
    """Load against deflection on one surface.

    Attributes
    ----------
    deflection : ndarray
        Deflections ``H`` [m].
    load_parameter : ndarray
        Vertical load ``F`` [-] at each deflection.
    stiffness_parameter : ndarray
        ``dF/dH`` [1/m] (second-order differences along the curve).
    patch_length : ndarray
        Total contact length on the road [m].
    regime : list of str
        Contact regime at each deflection.
    radius, K : float
        Band radius [m] and foundation ratio [-].
    S : float
        Tension group of the inflated band [-] (0 in the report).
    tread_compliance : float
        Tread compliance group ``c`` [-] of a tread layer (0: the bare band of the report).
    """

    deflection: FloatArray
    load_parameter: FloatArray
    stiffness_parameter: FloatArray
    patch_length: FloatArray
    regime: list[str]
    radius: float
    K: float
    S: float = 0.0
    tread_compliance: float = 0.0

    def load(self, load_scale: float) -> FloatArray:
        """Vertical force [N] for the load scale ``b E h^3/(12 a^2)`` [N].

        Parameters
        ----------
        load_scale : float
            Load scale ``S = b E h^3/(12 a^2)`` [N], > 0.

        Returns
        -------
        ndarray
            Vertical load ``W = S F`` on the axle [N] at each deflection.
        """
        return self.load_parameter * float(check_positive("load_scale", load_scale))

    def stiffness(self, load_scale: float) -> FloatArray:
        """Vertical stiffness ``dW/dH`` [N/m].

        Parameters
        ----------
        load_scale : float
            Load scale ``S = b E h^3/(12 a^2)`` [N], > 0.

        Returns
        -------
        ndarray
            ``S dF/dH`` [N/m] at each deflection; NaN for a curve of one point.
        """
        return self.stiffness_parameter * float(check_positive("load_scale", load_scale))

    def to_dict(self, load_scale: float | None = None) -> dict[str, object]:
        """SI JSON of the curve (unit-suffixed keys; a slope that cannot be formed is None).

        Parameters
        ----------
        load_scale : float, optional
            ``b E h^3/(12 a^2)`` [N]; adds the loads and stiffnesses in newtons.

        Returns
        -------
        dict
            ``radius_m``, ``K``, ``tension_group_S``, ``tread_compliance_c``, ``points``,
            the lists ``deflection_m``,
            ``load_parameter`` [-], ``stiffness_parameter_per_m`` [1/m], ``patch_length_m``,
            ``regime``; and
            ``load_scale_N``, ``load_N``, ``stiffness_N_per_m`` (None without
            ``load_scale``).
        """

        def finite(values: FloatArray) -> list[float | None]:
            return [float(v) if np.isfinite(v) else None for v in values]

        return {
            "radius_m": self.radius,
            "K": self.K,
            "tension_group_S": self.S,
            "tread_compliance_c": self.tread_compliance,
            "points": int(self.deflection.size),
            "deflection_m": self.deflection.tolist(),
            "load_parameter": self.load_parameter.tolist(),
            "stiffness_parameter_per_m": finite(self.stiffness_parameter),
            "patch_length_m": self.patch_length.tolist(),
            "regime": list(self.regime),
            "load_scale_N": load_scale,
            "load_N": None if load_scale is None else self.load(load_scale).tolist(),
            "stiffness_N_per_m": (
                None if load_scale is None else finite(self.stiffness(load_scale))
            ),
        }


def load_deflection(
    radius: float,
    deflections: ArrayLike,
    K: float,
    surface: Surface | None = None,
    *,
    method: Method = "exact",
    nodes: int | None = None,
    progress: Callable[[float], None] | None = None,
    S: float = 0.0,
    tread_compliance: float = 0.0,
) -> LoadDeflectionCurve:
    """Load-deflection curve: the contact problem solved at each deflection.

    Parameters
    ----------
    radius : float
        Band radius ``a`` [m].
    deflections : array_like
        Deflections ``H`` [m]: 1 to :data:`MAX_POINTS` of them, increasing,
        ``0 <= H <= 0.5 a`` (:data:`~tireshell.contact.limits.MAX_DEFLECTION_RATIO`).
    K : float
        Foundation ratio (Eq. 17) [-], in ``[1e-6, 1e12]``.
    surface : Surface, optional
        Default the flat road.
    method, nodes
        As in :func:`tireshell.contact.solve.solve_contact`.  A discretised curve solves at most
        :data:`~tireshell.contact.limits.MAX_CURVE_WORK` grid nodes in all (points x nodes).
    progress : callable, optional
        Called with the fraction of the deflections done (0 to 1) after each one.
    S : float, optional
        Tension group of the inflated band [-]
        (:func:`~tireshell.contact.solve.contact_problem`); default 0, the report's model.
    tread_compliance : float, optional
        Tread compliance group ``c`` [-] of a tread layer
        (:func:`~tireshell.contact.solve.contact_problem`); default 0, the bare band.  With
        ``c > 0`` the ``"exact"`` method is the discretised one.

    Returns
    -------
    LoadDeflectionCurve

    Raises
    ------
    ParameterError
        If a parameter is out of range, checked before any solve.

    Examples
    --------
    >>> curve = load_deflection(0.35, [0.005, 0.01, 0.02], 336.0)
    >>> bool(np.all(np.diff(curve.load_parameter) > 0))
    True
    """
    a = check_scalar_positive("radius", radius)
    k = check_contact_K(K)
    h = _deflections(deflections, a)
    check_method(method)
    check_progress(progress)
    deepest = contact_problem(a, float(h[-1]), k, surface, S=S, tread_compliance=tread_compliance)
    road, c = deepest.surface, deepest.tread_compliance  # checked at the deepest
    if method == "discrete" or (method == "exact" and not (road.symmetric_smooth and c == 0.0)):
        check_curve_work(h.size, DEFAULT_NODES if nodes is None else nodes)
    solutions = []
    for x in h:
        solutions.append(
            solve_contact(
                a, float(x), k, surface, method=method, nodes=nodes, S=S, tread_compliance=c
            )
        )
        if progress is not None:
            progress(len(solutions) / h.size)
    loads = np.array([s.load_parameter for s in solutions])
    slope = np.gradient(loads, h) if h.size > 1 else np.full(1, np.nan)
    return LoadDeflectionCurve(
        deflection=h,
        load_parameter=loads,
        stiffness_parameter=slope,
        patch_length=np.array([s.patch_length for s in solutions]),
        regime=[s.regime for s in solutions],
        radius=a,
        K=k,
        S=float(S),
        tread_compliance=c,
    )


def _deflections(deflections: ArrayLike, radius: float) -> FloatArray:
    """The deflections checked: a non-empty increasing 1-D sequence within the limits."""
    h = np.atleast_1d(check_deflection("deflections", deflections, radius))
    valid = f"a 1-D increasing sequence of 1 to {MAX_POINTS} deflections"
    if h.ndim != 1 or not 1 <= h.size <= MAX_POINTS:
        raise ParameterError("deflections", h, valid)
    steps = np.flatnonzero(np.diff(h) <= 0.0)
    if steps.size:
        i = int(steps[0]) + 1
        raise ParameterError("deflections", float(h[i]), valid, f"element {i}")
    check_contact_deflection("deflections", float(h[-1]), radius)
    return h
