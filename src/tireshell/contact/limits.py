"""Documented limits of the contact solvers, checked before any work starts.

Each limit is a module constant (the command line and the README quote them) with the reason
it exists; each check raises :class:`~tireshell.common.errors.ParameterError` naming the
parameter, its value and the limit.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (12), (17).
"""

from __future__ import annotations

import math

import numpy as np

from ..common.checks import as_float_array
from ..common.errors import ParameterError
from ..report.criterion import K_MAX

__all__ = [
    "K_MAX",
    "K_MIN",
    "LAYER_NODES",
    "MAX_CURVE_WORK",
    "MAX_DEFLECTION_RATIO",
    "MAX_INCIDENCE",
    "MAX_TREAD_COMPLIANCE",
    "check_contact_K",
    "check_contact_deflection",
    "check_curve_work",
    "check_resolution",
    "check_tread_compliance",
    "layer_K",
    "nodes_for",
]

#: Least foundation ratio ``K`` of a contact problem.  ``K = 12 (k/E)(a/h)^3`` (Eq. 17) is the
#: stiffness of the ring's rigid translation (``n = 1``) under a line load; as ``K -> 0`` the
#: problem becomes singular (the free ring moves rigidly) and responses grow like ``1/K``.  The
#: closed-form Green's function meets a double characteristic root (below about 1e-14), and a
#: difference form on ``N`` nodes misplaces that mode's stiffness by ``(2 pi/N)^4/144``, which
#: stays below 1e-3 of ``K`` on every allowed grid only for ``K >= 1e-3``.  Measured tires have
#: ``K`` in the hundreds; a thin band (``a/h >= 10``) with ``k/E >= 1e-6`` has ``K >= 0.012``.
#: Eq. (16) alone has no such limit (:func:`tireshell.report.criterion.check_K`).
K_MIN = 1.0e-3

#: Largest deflection ratio ``H/a`` of a contact problem.  Eq. (12) takes the contact pressure
#: radial, which is right near the vertical: at a patch end at angle ``theta`` the radial
#: pressure holding the band on a flat road is ``1/cos(theta)`` times the road's normal push per
#: unit deflection, and its vertical part ``cos(theta)`` of it.  At ``H/a = 0.5`` the geometric
#: contact reaches 60 degrees, where the two differ four-fold; beyond about 0.87 the vertical
#: resultant even falls as ``H`` grows (its energy-conjugate load ``int q dg/dH`` still grows),
#: and on rough profiles the solves slow down with the many contact zones.  The report's own
#: tables stop at 0.4; tires in service stay below about 0.3.
MAX_DEFLECTION_RATIO = 0.5

#: Largest angle [rad] between a ray from the axle and the normal of the surface where a contact
#: on a drum may sit: 60 degrees, the incidence at the ends of the geometric contact on the flat
#: road at :data:`MAX_DEFLECTION_RATIO` (there the incidence is ``theta`` itself).  Radial
#: pressures beyond it describe a band wrapping round a small drum, which they cannot.
MAX_INCIDENCE = math.pi / 3.0

#: Most grid-node solves ``points x nodes`` of one discretised load-deflection curve: 16 points
#: on 65,536 nodes, 256 on 4,096 (the default 51 points on 4,096 nodes is within).  The slowest
#: discretised solve measured within the limits (a rough profile, ``H/a = 0.5``, 65,536 nodes,
#: 39 contact zones) takes about 3.6 s on one core, so a curve stays under a minute.
MAX_CURVE_WORK = 2**20

#: Least number of grid intervals across the boundary layer ``K^(-1/4)`` [rad] of the band on
#: its foundation.  With fewer, the edge line loads of a discretised solution are off by more
#: than a few per cent (19 % at 3.7 intervals, 0.3 % at 20, against the semi-analytic ones on
#: the flat road) and on rough profiles come out negative.
LAYER_NODES = 8.0

#: Largest tread compliance group ``c = E h^3/(12 a^4 k_tr)``
#: (:func:`~tireshell.band.groups.tread_compliance`).  ``c K = (k/a)/k_tr`` is the band's
#: deflection per unit pressure of its rigid translation against the layer's compression; at
#: ``c = 1e6`` it is at least ``1e3`` even for :data:`K_MIN`: the band is rigid against so
#: soft a layer, whose pressure is then the Winkler one, ``q = g/c``, to ``1/(c K)``, and
#: a softer layer adds nothing but smaller numbers.  Tires have ``c K`` of about 1e-3 to 1e-1.
MAX_TREAD_COMPLIANCE = 1.0e6


def check_contact_K(K: float) -> float:
    """A single foundation ratio in the range of the contact solvers.

    Parameters
    ----------
    K : float
        Foundation ratio ``kbar/alpha^2`` (Eq. 17) [-].

    Returns
    -------
    float
        ``K``, in ``[K_MIN, K_MAX]``.

    Raises
    ------
    ParameterError
        If ``K`` is not one finite number in ``[K_MIN, K_MAX]``.

    Examples
    --------
    >>> check_contact_K(336)
    336.0
    """
    valid = f"a single number in [{K_MIN:g}, {K_MAX:g}]"
    k = as_float_array("K", K)
    if k.ndim != 0:
        raise ParameterError("K", K, valid)
    value = float(k)
    if not K_MIN <= value <= K_MAX:
        raise ParameterError("K", value, valid)
    return value


def check_tread_compliance(c: object) -> float:
    """A single tread compliance group ``c`` in ``[0, MAX_TREAD_COMPLIANCE]``, as a float.

    Parameters
    ----------
    c : object
        The group ``c = E h^3/(12 a^4 k_tr)`` [-] as given; 0 is the bare band.

    Returns
    -------
    float
        ``c`` [-].

    Raises
    ------
    ParameterError
        If ``c`` is not one finite number in ``[0, MAX_TREAD_COMPLIANCE]``.

    Examples
    --------
    >>> check_tread_compliance(1e-4)
    0.0001
    """
    valid = f"a single finite number in [0, {MAX_TREAD_COMPLIANCE:g}] (0: no tread layer)"
    if isinstance(c, bool):  # True is not a compliance
        raise ParameterError("tread_compliance", c, valid)
    t = as_float_array("tread_compliance", c)  # type: ignore[arg-type]
    if t.ndim != 0:
        raise ParameterError("tread_compliance", c, valid)
    value = float(t)
    if not 0.0 <= value <= MAX_TREAD_COMPLIANCE:
        raise ParameterError("tread_compliance", value, valid)
    return value + 0.0


def check_contact_deflection(name: str, deflection: float, radius: float) -> None:
    """Refuse a deflection beyond :data:`MAX_DEFLECTION_RATIO` of the radius.

    Parameters
    ----------
    name : str
        Parameter name for the message.
    deflection : float
        Deflection ``H`` [m], already checked ``0 <= H < a``.
    radius : float
        Band radius ``a`` [m].

    Raises
    ------
    ParameterError
        If ``H > MAX_DEFLECTION_RATIO a``.

    Examples
    --------
    >>> check_contact_deflection("deflection", 0.02, 0.35)
    """
    if deflection > MAX_DEFLECTION_RATIO * radius:
        raise ParameterError(
            name,
            deflection,
            f"<= {MAX_DEFLECTION_RATIO:g} radius = {MAX_DEFLECTION_RATIO * radius:g} "
            "(the limit of the contact solvers)",
        )


def check_curve_work(points: int, nodes: int) -> None:
    """Refuse a discretised curve of more than :data:`MAX_CURVE_WORK` grid-node solves.

    Parameters
    ----------
    points : int
        Number of deflections of the curve.
    nodes : int
        Grid size of each discretised solve.

    Raises
    ------
    ParameterError
        Naming ``nodes`` and the most points (or nodes) allowed.

    Examples
    --------
    >>> check_curve_work(51, 4096)
    """
    if points * nodes > MAX_CURVE_WORK:
        raise ParameterError(
            "nodes",
            nodes,
            f"at most {MAX_CURVE_WORK:,} grid-node solves per curve, points x nodes: "
            f"{points} points x {nodes} nodes is more; use at most "
            f"{max(MAX_CURVE_WORK // nodes, 1)} points on {nodes} nodes, or fewer nodes",
        )


def nodes_for(K: float) -> float:
    """Least grid size that resolves the boundary layer of ``K`` (:data:`LAYER_NODES`).

    Parameters
    ----------
    K : float
        Foundation ratio [-].

    Returns
    -------
    float
        ``2 pi LAYER_NODES K^(1/4)``: grids of at least this many nodes are accepted.

    Examples
    --------
    >>> round(nodes_for(1e8))
    5027
    """
    return 2.0 * np.pi * LAYER_NODES * K**0.25


def check_resolution(nodes: int, K: float, S: float = 0.0) -> None:
    """Refuse a grid too coarse for the boundary layer of the band (:data:`LAYER_NODES`).

    Parameters
    ----------
    nodes : int
        Grid size (already a valid size).
    K : float
        Foundation ratio [-].
    S : float, optional
        Tension group of the inflated band [-]: a tension large against ``sqrt K`` thins the
        boundary layer (:func:`layer_K`); default 0.

    Raises
    ------
    ParameterError
        Naming ``nodes`` and the least grid for this ``K`` (and ``S``).

    Examples
    --------
    >>> check_resolution(4096, 336.0)
    """
    need = nodes_for(layer_K(K, S))
    if nodes < need:
        band = f"K = {K:g}" if S == 0.0 else f"K = {K:g}, S = {S:g}"
        raise ParameterError(
            "nodes",
            nodes,
            f">= {math.ceil(need)} for {band} (2 pi x {LAYER_NODES:g} K^(1/4): "
            f"{LAYER_NODES:g} intervals across the boundary layer K^(-1/4))",
        )


def layer_K(K: float, S: float) -> float:
    """The ``K`` whose boundary layer is as thin as that of the band with tension ``S``.

    The free band decays as ``exp(r theta)`` with ``r^2 = -1 - u`` and ``u^2 + S u + K = 0``;
    the fastest root has ``|r|^4 = |1 + u|^2``, which is ``1 - S + K`` for complex ``u``
    (``S^2 < 4 K``) and ``(1 + u)^2`` at the larger ``|u|`` otherwise.  ``K`` itself at
    ``S = 0`` (the report's band, ``|r|^4 = 1 + K``, is counted as ``K``), the larger of the
    two otherwise.

    Parameters
    ----------
    K : float
        Foundation ratio [-].
    S : float
        Tension group [-].

    Returns
    -------
    float
        The equivalent ``K`` for :func:`nodes_for` [-].

    Examples
    --------
    >>> layer_K(336.0, 0.0), round(layer_K(336.0, 100.0), 2)
    (336.0, 9123.84)
    """
    if S == 0.0:
        return K
    disc = S * S - 4.0 * K
    if disc < 0.0:
        return max(K, 1.0 - S + K)
    u = 0.5 * (-S - math.copysign(math.sqrt(disc), S))
    return max(K, (1.0 + u) ** 2)
