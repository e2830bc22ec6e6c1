"""The MF contact patch: half-length ``a`` and half-width ``b`` against the vertical load.

MF-Tyre/MF-Swift 6.1 and 6.2, on the load measure ``xi = Fz / (Cz R0)`` with the vertical
stiffness corrected for pressure, ``Cz = VERTICAL_STIFFNESS (1 + PFZ1 dp_i)``::

    a = R0 (Q_RA2 xi + Q_RA1 sqrt(xi)),        b = W (Q_RB2 xi + Q_RB1 xi^(1/3)).

MF 5.2 (``Q_A1``, ``Q_A2`` on ``Fz / Fz0``)::

    a = R0 (Q_A2 Fz / Fz0 + Q_A1 sqrt(Fz / Fz0)),   b = W / 2.

The contact length is ``2 a`` and the width ``2 b``.  (mfeval fills in a 5.2 file without
``Q_A1``/``Q_A2`` by an empirical fit of its own; that is not a formula of MF and is not used
here.)

References
----------
.. [1] H. B. Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., Butterworth-Heinemann, 2012,
   Sec. 9.4 and App. 3 (the MF-Swift contact patch).
.. [2] M. Furlan Tassara, mfeval 4.0 (MATLAB), ``Solver.calculateContactPatch`` (after the
   MF-Tyre equation manual), which outputs ``2 a`` and ``2 b``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..common.checks import check_nonnegative, check_scalar_positive, scalar_or_array

__all__ = ["half_length", "half_length_52", "half_width", "load_measure"]


def load_measure(load: ArrayLike, *, vertical_stiffness: float, unloaded_radius: float) -> Any:
    """The dimensionless load of the MF 6.x patch, ``xi = Fz / (Cz R0)`` [-].

    Parameters
    ----------
    load : array_like
        Vertical force Fz >= 0 [N].
    vertical_stiffness : float
        Cz, already corrected for pressure [N/m].
    unloaded_radius : float
        ``UNLOADED_RADIUS`` R0 [m].

    Returns
    -------
    float or ndarray
        ``Fz / (Cz R0)`` [-], the shape of ``load``.

    Raises
    ------
    ParameterError
        If a load is negative or a parameter not positive.

    Examples
    --------
    >>> load_measure(3000.0, vertical_stiffness=2e5, unloaded_radius=0.3)
    0.05
    """
    fz = check_nonnegative("load", load)
    cz = check_scalar_positive("VERTICAL_STIFFNESS", vertical_stiffness)
    r0 = check_scalar_positive("UNLOADED_RADIUS", unloaded_radius)
    return scalar_or_array(fz / (cz * r0))


def half_length(
    load: ArrayLike,
    *,
    unloaded_radius: float,
    vertical_stiffness: float,
    q_ra1: float,
    q_ra2: float,
) -> Any:
    """MF 6.x contact half-length ``a = R0 (Q_RA2 xi + Q_RA1 sqrt(xi))`` [m].

    Parameters
    ----------
    load : array_like
        Vertical force Fz >= 0 [N].
    unloaded_radius : float
        ``UNLOADED_RADIUS`` R0 [m].
    vertical_stiffness : float
        Cz, already corrected for pressure [N/m].
    q_ra1, q_ra2 : float
        ``Q_RA1`` (square-root term) and ``Q_RA2`` (linear term) [-].

    Returns
    -------
    float or ndarray
        Half-length a [m], the shape of ``load``.

    Raises
    ------
    ParameterError
        As :func:`load_measure`.

    Examples
    --------
    >>> round(half_length(3000.0, unloaded_radius=0.3, vertical_stiffness=2e5,
    ...                   q_ra1=0.5, q_ra2=1.0), 6)
    0.048541
    """
    xi = np.asarray(load_measure(load, vertical_stiffness=vertical_stiffness,
                                 unloaded_radius=unloaded_radius))  # fmt: skip
    return scalar_or_array(unloaded_radius * (q_ra2 * xi + q_ra1 * np.sqrt(xi)))


def half_width(
    load: ArrayLike,
    *,
    unloaded_radius: float,
    width: float,
    vertical_stiffness: float,
    q_rb1: float,
    q_rb2: float,
) -> Any:
    """MF 6.x contact half-width ``b = W (Q_RB2 xi + Q_RB1 xi^(1/3))`` [m].

    Parameters
    ----------
    load : array_like
        Vertical force Fz >= 0 [N].
    unloaded_radius : float
        ``UNLOADED_RADIUS`` R0 [m].
    width : float
        ``WIDTH`` W, the nominal section width [m].
    vertical_stiffness : float
        Cz, already corrected for pressure [N/m].
    q_rb1, q_rb2 : float
        ``Q_RB1`` (cube-root term) and ``Q_RB2`` (linear term) [-].

    Returns
    -------
    float or ndarray
        Half-width b [m], the shape of ``load``.

    Raises
    ------
    ParameterError
        As :func:`load_measure`, or if ``width`` is not positive.

    Examples
    --------
    >>> round(half_width(3000.0, unloaded_radius=0.3, width=0.2, vertical_stiffness=2e5,
    ...                  q_rb1=1.0, q_rb2=-1.0), 6)
    0.063681
    """
    w = check_scalar_positive("WIDTH", width)
    xi = np.asarray(load_measure(load, vertical_stiffness=vertical_stiffness,
                                 unloaded_radius=unloaded_radius))  # fmt: skip
    return scalar_or_array(w * (q_rb2 * xi + q_rb1 * np.cbrt(xi)))


def half_length_52(
    load: ArrayLike, *, unloaded_radius: float, nominal_load: float, q_a1: float, q_a2: float
) -> Any:
    """MF 5.2 contact half-length ``a = R0 (Q_A2 Fz/Fz0 + Q_A1 sqrt(Fz/Fz0))`` [m].

    Parameters
    ----------
    load : array_like
        Vertical force Fz >= 0 [N].
    unloaded_radius : float
        ``UNLOADED_RADIUS`` R0 [m].
    nominal_load : float
        ``FNOMIN`` Fz0 [N].
    q_a1, q_a2 : float
        ``Q_A1`` (square-root term) and ``Q_A2`` (linear term) [-].

    Returns
    -------
    float or ndarray
        Half-length a [m], the shape of ``load``.

    Raises
    ------
    ParameterError
        If a load is negative or a parameter not positive.

    Examples
    --------
    >>> a = half_length_52(4000.0, unloaded_radius=0.3, nominal_load=4000.0, q_a1=0.2, q_a2=0.1)
    >>> round(a, 9)
    0.09
    """
    fz = check_nonnegative("load", load)
    r0 = check_scalar_positive("UNLOADED_RADIUS", unloaded_radius)
    f = fz / check_scalar_positive("FNOMIN", nominal_load)
    return scalar_or_array(r0 * (q_a2 * f + q_a1 * np.sqrt(f)))
