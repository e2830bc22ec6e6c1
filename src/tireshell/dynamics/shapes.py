"""Mode shapes of the band, axle fixed: radial and tangential displacement against ``theta``.

The report's notation: ``zeta = w/a`` is the radial displacement, positive inward (toward the
axle; ERRATA), and ``psi = v/a`` the tangential one, positive toward increasing ``theta``.  The
circumferential strain of the midsurface is then ``eps = psi' - zeta`` (Eq. 7a), the outward
radial displacement being ``-a zeta``.  The shapes, normalised to a unit radial amplitude:

``report``
    Eq. (9) has radial motion only: ``zeta = cos(n theta)``, ``psi = 0`` for every ``n``
    (``n = 0`` is the uniform breathing of the band on its foundation).
``inextensible``, ``rotating``
    The inextensible midsurface, ``psi' = zeta`` (Eq. 7a with ``eps = 0``): for ``n >= 1``
    ``zeta = cos(n theta)``, ``psi = sin(n theta)/n`` (``psi`` is fixed up to a rigid
    rotation, which is the ``n = 0`` mode and orthogonal to it).  ``n = 1`` is the rigid
    translation: the displacement vector ``a(-zeta e_r + psi e_theta) = -a e_x`` is the same
    at every point.  ``n = 0`` cannot breathe (``zeta`` has zero mean on the closed
    inextensible ring), so it is the rigid rotation ``zeta = 0``, ``psi = 1``.  The spinning
    band's forward and backward waves (:mod:`tireshell.dynamics.rotating`) are these shapes
    travelling, ``cos(n theta -+ Lambda tau)``.

Distinct orders are orthogonal with respect to the mass of each model, ``int (zeta_m zeta_n +
psi_m psi_n) dtheta = 0`` (``int zeta_m zeta_n dtheta`` for ``report``), and each shape's
Rayleigh quotient is :func:`tireshell.dynamics.modes.modal_stiffness`.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Eqs. (7a), (9).
.. [2] Soedel, W., "Vibrations of Shells and Plates", 3rd ed., Marcel Dekker, 2004, Sec. 5.3
       (inextensional ring modes).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..common.checks import as_float_array, check_single, reject_first
from ..common.errors import ParameterError
from .modes import MODELS, check_orders

__all__ = ["SHAPE_MODELS", "displacement_vector", "mode_shape"]

FloatArray = NDArray[np.float64]

#: The models whose shapes :func:`mode_shape` gives (``rotating``: the inextensible shapes).
SHAPE_MODELS = (*MODELS, "rotating")


def mode_shape(n: int, theta: ArrayLike, model: str = "report") -> tuple[FloatArray, FloatArray]:
    """Radial ``zeta`` (inward) and tangential ``psi`` shape of mode ``n`` at ``theta``.

    Parameters
    ----------
    n : int
        Mode order, a non-negative integer [-].
    theta : array_like
        Angles [rad], finite.
    model : {"report", "inextensible", "rotating"}
        The inertia model (``rotating`` has the inextensible shapes).

    Returns
    -------
    zeta, psi : ndarray
        The shapes [-], unit radial amplitude (``psi = 1`` for the inextensible ``n = 0``,
        the rigid rotation), the shape of ``theta``.

    Examples
    --------
    >>> z, p = mode_shape(2, [0.0, np.pi / 4], "inextensible")
    >>> np.round(z, 12).tolist(), np.round(p, 12).tolist()
    ([1.0, 0.0], [0.0, 0.5])
    """
    order = check_single("n", n, check_orders(n), "a single non-negative integer")
    t = as_float_array("theta", theta)
    reject_first("theta", t, ~np.isfinite(t), "finite")
    if model not in SHAPE_MODELS:
        raise ParameterError("model", model, f"one of {', '.join(SHAPE_MODELS)}")
    if model == "report":
        return np.cos(order * t), np.zeros_like(t)
    if order == 0.0:
        return np.zeros_like(t), np.ones_like(t)
    return np.cos(order * t), np.sin(order * t) / order


def displacement_vector(
    zeta: ArrayLike, psi: ArrayLike, theta: ArrayLike
) -> tuple[FloatArray, FloatArray]:
    """Cartesian components of the displacement ``-zeta e_r + psi e_theta`` (per unit ``a``).

    ``e_r = (cos theta, sin theta)`` points outward and ``zeta`` is positive inward.

    Parameters
    ----------
    zeta, psi : array_like
        Radial (inward) and tangential displacement over ``a`` [-].
    theta : array_like
        Angles [rad].

    Returns
    -------
    ux, uy : ndarray
        The displacement's ``x`` and ``y`` components over ``a`` [-].

    Examples
    --------
    The rigid translation, ``n = 1`` of the inextensible band, moves every point by ``-e_x``:

    >>> t = np.array([0.0, 1.0, 2.5])
    >>> ux, uy = displacement_vector(*mode_shape(1, t, "inextensible"), t)
    >>> np.round(ux, 12).tolist(), np.round(uy, 12).tolist()
    ([-1.0, -1.0, -1.0], [0.0, 0.0, 0.0])
    """
    z, p, t = np.broadcast_arrays(*(np.asarray(x, dtype=float) for x in (zeta, psi, theta)))
    c, s = np.cos(t), np.sin(t)
    return -z * c - p * s, -z * s + p * c
