"""Steady rolling contact: the band rolling at a constant speed on a flat road or a drum.

In the road frame the band material moves through the contact at ``V = w a``, so Eq. (9)
with ``d/dt -> d/dt - w d/dtheta`` has steady (road-fixed) solutions solving the static
problem of Eq. (12) with the steady operator of :class:`~tireshell.band.operator.BandOperator`,

    zeta'''' + (2 - S + M) zeta'' + (1 - S + K - M) zeta - D zeta' = q,

(symbol ``(n^2-1)^2 + S (n^2-1) + K - M (n^2+1) - i D n``; speed group ``M = wbar^2/alpha^2``,
damping group ``D = cbar wbar/alpha^2``, :func:`~tireshell.band.groups.speed_group` and
:func:`~tireshell.band.groups.damping_group`), and the unilateral contact conditions of
Eq. (12) against the gap less the uniform centrifugal growth of the band
(:meth:`~tireshell.band.operator.BandOperator.centrifugal_growth`: deflections are measured
against the band at rest).  Below the standing-wave speed (:mod:`tireshell.dynamics.speed`)
every mode of that symbol is stiff and its compliance positive definite, so the discretised
problem is a linear complementarity problem with a unique solution, solved as the static one
(:mod:`tireshell.contact.lcp`; Lemke's method where NNLS needs symmetry).

The damping makes the operator non-symmetric: the band is pushed down ahead of the axle and
lags behind it, the contact moves forward and the pressure with it, and the radial pressure's
horizontal resultant ``F_x = -integral q sin(theta)`` resists the motion.  Its power balances
the dissipation of the foundation damper,

    P = integral c (Dzeta/Dt) (Dw/Dt) b a dtheta = b c V^2 integral zeta'^2 dtheta,

and in the discretised problem exactly: with the central difference ``delta`` (antisymmetric,
commuting with the even part ``E`` of the operator) ``q . delta zeta = (E zeta - D delta
zeta) . delta zeta = -D |delta zeta|^2``.  The power of the contact pressure on the moving
band, ``-V integral q zeta'``, differs from ``-F_x V`` only by the inclination of the road to
the rays: on the contact ``zeta' = g'`` and the flat road's ``g' = -sin(theta) cos(theta0)/
cos^2(theta)``, ``-sin(theta)`` to second order in the patch angle (the order of the linear
theory).

For a foundation very stiff against bending (``K -> inf``) the operator tends to ``K zeta -
D zeta'`` and ``f_r = -F_x/F_z -> D/K = c V/(k a)``, the rigid-ring limit of the issue.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (9), (12).
.. [2] Fryba, L., "Vibration of Solids and Structures under Moving Loads", Noordhoff, 1972,
       Ch. 2 (the damped beam on a foundation under a moving load: the same symbol).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from ..contact.solution import ContactSolution
from ..contact.solve import Method, solve_contact
from ..contact.surfaces import Surface

__all__ = ["SteadyRolling", "solve_rolling"]

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class SteadyRolling:
    """The band in steady rolling, and what the damping does to it (dimensionless).

    Attributes
    ----------
    solution : ContactSolution
        The contact solution (band against the band at rest, zones, pressure, line loads,
        vertical load ``F_z`` and horizontal force ``F_x`` in units of the load scale).
    rolling_resistance : float
        ``f_r = -F_x/F_z`` [-], positive when the force resists the motion.
    dissipation : float
        ``D integral zeta'^2 dtheta`` [-]: the damper's power over ``V`` times the load scale
        ``b E h^3/(12 a^2)``.
    pressure_power : float
        ``-integral q zeta' dtheta`` [-]: the contact pressure's power on the moving band, in
        the same units (equal to :attr:`dissipation` up to rounding).
    """

    solution: ContactSolution
    rolling_resistance: float
    dissipation: float
    pressure_power: float


def solve_rolling(
    radius: float,
    deflection: float,
    K: float,
    surface: Surface | None = None,
    *,
    S: float = 0.0,
    M: float = 0.0,
    D: float = 0.0,
    tread_compliance: float = 0.0,
    method: Method = "exact",
    nodes: int | None = None,
    progress: Callable[[float], None] | None = None,
) -> SteadyRolling:
    """Steady rolling contact of the band pressed ``deflection`` onto ``surface``.

    Parameters
    ----------
    radius : float
        Band radius ``a`` [m].
    deflection : float
        Deflection ``H`` of the axle against the level road, from the band at rest [m].
    K : float
        Foundation ratio (Eq. 17) [-].
    surface : Surface, optional
        Flat road (default) or drum; any surface of :mod:`tireshell.contact.surfaces`.
    S : float, optional
        Tension group of the inflated band [-]; default 0.
    M : float, optional
        Speed group ``12 rho V^2 a^2/(E h^2)`` [-], below its standing-wave value; default 0.
    D : float, optional
        Damping group ``12 c V a^2/(E h^3)`` [-]; default 0.
    tread_compliance : float, optional
        Tread compliance group ``E h^3/(12 a^4 k_tr)`` of a tread layer [-]
        (:func:`~tireshell.band.groups.tread_compliance`); default 0.
    method : {"exact", "discrete"}
        ``"exact"`` is the closed form at rest (``M = D = 0``) and the discretised solution
        when rolling; ``"discrete"`` always the latter.
    nodes : int, optional
        Grid size of the discretised solution; default 4096.
    progress : callable, optional
        Called with the fraction of the work done.

    Returns
    -------
    SteadyRolling
        The contact, ``f_r``, the dissipation and the pressure's power.

    Raises
    ------
    ParameterError
        If a value is out of range, ``M`` at or above its standing-wave value among them.
    ContactSolverError
        If the contact problem is not solved on this grid.

    Examples
    --------
    The damped band leans forward and resists the motion; the contact pressure does the work
    the damper dissipates:

    >>> r = solve_rolling(0.3665, 0.0254, 336.0, M=10.0, D=5.0)
    >>> r.solution.zones[0][1] > -r.solution.zones[0][0], r.rolling_resistance > 0
    (True, True)
    >>> bool(abs(r.pressure_power / r.dissipation - 1.0) < 1e-9)
    True
    """
    sol = solve_contact(
        radius, deflection, K, surface, method=method, nodes=nodes, progress=progress,
        S=S, M=M, D=D, tread_compliance=tread_compliance,
    )  # fmt: skip
    dissipation = power = 0.0
    if sol.method == "discrete":
        dissipation, power = _powers(sol)
    load = sol.load_parameter
    resistance = -sol.horizontal_load_parameter / load if load > 0.0 else 0.0
    return SteadyRolling(sol, resistance + 0.0, dissipation, power)


def _powers(sol: ContactSolution) -> tuple[float, float]:
    """``D sum (delta zeta)^2 h`` and ``-sum q delta zeta h`` on the grid of the solution."""
    op = sol.problem.operator
    zeta = sol.zeta - op.centrifugal_growth()  # the load's part: L_h of it is the pressure
    h = 2.0 * np.pi / zeta.size
    slope = (np.roll(zeta, -1) - np.roll(zeta, 1)) / (2.0 * h)
    q = op.apply_stencil(zeta, h)
    return float(op.D * np.sum(slope**2) * h), float(-np.sum(q * slope) * h)
