"""Equations of motion of the running band, Eqs. (4)-(12), as residuals.

Each function returns the left side of one of the report's equations for given fields, so that
a solver (static or dynamic) can drive it to zero and a test can check a candidate solution.
Fields are samples of ``zeta(theta)`` and ``psi(theta)`` on a uniform periodic grid of ``n``
points ``theta_j = 2 pi j / n``; their ``theta``-derivatives are spectral
(:func:`periodic_derivative`).  Time derivatives (dots, with respect to ``tau``) are passed in.
Pressures enter as ``pbar = p a/(E h)`` (Eq. 11), positive inward; ``zeta = w/a`` is positive
inward, ``psi = phi - theta`` (Eqs. 1-3).

Per the errata, the first terms of (4a) and (4b) are the time derivatives ``zeta_tt`` and
``psi_tt`` (as in (5)), and the first term of (8) is ``zeta_tt``.

References
----------
.. [1] "An Analog for the Static Loading of a Pneumatic Tire", Section III.
.. [2] Goodier, J. N. and McIvor, I. K., ASME Paper 63-APMW-6 (1963).
.. [3] Flügge, W., "Stresses in Shells", Springer, 1960.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..common.checks import as_float_array, check_nonnegative, check_positive
from ..common.errors import ParameterError
from .operator import BandOperator

__all__ = [
    "BandFields",
    "goodier_mcivor_first",
    "goodier_mcivor_second",
    "linear_shell",
    "periodic_derivative",
    "static_band",
    "tire_band",
]

FloatArray = NDArray[np.float64]


def periodic_derivative(values: ArrayLike, order: int = 1) -> FloatArray:
    """Spectral ``order``-th derivative in ``theta`` of samples on a uniform periodic grid.

    Parameters
    ----------
    values : array_like
        Samples at ``theta_j = 2 pi j / n``, ``j = 0..n-1`` (last axis).
    order : int
        Derivative order, >= 0.

    Returns
    -------
    ndarray
        The ``order``-th derivative at the same points, same shape as ``values`` (unit of
        ``values`` per [rad]^order).

    Raises
    ------
    ParameterError
        If ``order`` is negative.

    Examples
    --------
    >>> theta = 2 * np.pi * np.arange(16) / 16
    >>> bool(np.allclose(periodic_derivative(np.sin(3 * theta), 2), -9 * np.sin(3 * theta)))
    True
    """
    f = as_float_array("values", values)
    if order < 0:
        raise ParameterError("order", order, "an integer >= 0")
    n = f.shape[-1]
    m = np.fft.rfftfreq(n, d=1.0 / n)
    multiplier = (1j * m) ** order
    if n % 2 == 0 and order % 2 == 1:
        multiplier[-1] = 0.0  # the Nyquist mode has no odd derivative on the grid
    return np.fft.irfft(np.fft.rfft(f, axis=-1) * multiplier, n=n, axis=-1)


@dataclass(frozen=True)
class BandFields:
    """Displacement fields of the band and their ``theta``-derivatives on a periodic grid.

    Build with :meth:`from_samples`; attributes ``z1, z2`` are ``zeta', zeta''`` and
    ``p1, p2`` are ``psi', psi''``.
    """

    zeta: FloatArray
    psi: FloatArray
    z1: FloatArray
    z2: FloatArray
    p1: FloatArray
    p2: FloatArray

    @classmethod
    def from_samples(cls, zeta: ArrayLike, psi: ArrayLike | None = None) -> BandFields:
        """Fields from samples of ``zeta`` and ``psi`` (default: ``psi`` with ``psi' = zeta``
        up to its mean, the inextensional band of Eq. 7a, which needs a zero-mean ``zeta``).

        Parameters
        ----------
        zeta : array_like
            Samples of ``zeta = w/a`` [-], positive inward, at ``theta_j = 2 pi j / n``,
            ``j = 0..n-1`` (last axis).
        psi : array_like, optional
            Samples of ``psi = phi - theta`` [-] at the same points, the shape of ``zeta``;
            default the zero-mean inextensional ``psi`` (``psi' = zeta``, Eq. 7a).

        Returns
        -------
        BandFields
            ``zeta``, ``psi`` and their first and second spectral ``theta``-derivatives
            (``z1, z2, p1, p2``) [-].

        Raises
        ------
        ParameterError
            If ``psi`` does not have the shape of ``zeta``, or ``psi`` is not given and
            ``zeta`` does not have zero mean.
        """
        z = as_float_array("zeta", zeta)
        if psi is None:
            psi = _inextensional_psi(z)
        p = as_float_array("psi", psi)
        if p.shape != z.shape:
            raise ParameterError("psi", f"shape {p.shape}", f"the shape of zeta {z.shape}")
        d = periodic_derivative
        return cls(z, p, d(z, 1), d(z, 2), d(p, 1), d(p, 2))

    def bending(self) -> FloatArray:
        """``zeta'''' + 2 zeta'' + zeta``, the ring bending operator.

        Returns
        -------
        ndarray
            ``zeta'''' + 2 zeta'' + zeta`` at the grid points, with spectral derivatives [-].
        """
        # the band operator with no foundation
        return BandOperator(0.0).apply(self.zeta)

    def membrane_strain(self) -> FloatArray:
        """Circumferential strain ``epsilon_phi = psi' - zeta``, Eq. (7a).

        Returns
        -------
        ndarray
            ``psi' - zeta`` at the grid points [-]; zero for an inextensional band.
        """
        return self.p1 - self.zeta


def _inextensional_psi(zeta: FloatArray) -> FloatArray:
    n = zeta.shape[-1]
    spectrum = np.fft.rfft(zeta, axis=-1)
    if abs(spectrum[..., 0]).max() > 1e-12 * max(1.0, abs(spectrum).max()):
        raise ParameterError("zeta", "non-zero mean", "zero-mean for an inextensional psi (Eq. 7a)")
    m = np.fft.rfftfreq(n, d=1.0 / n)
    m[0] = 1.0
    spectrum = spectrum / (1j * m)
    spectrum[..., 0] = 0.0
    return np.fft.irfft(spectrum, n=n, axis=-1)


def goodier_mcivor_first(
    f: BandFields,
    alpha2: float,
    pbar: ArrayLike = 0.0,
    zeta_tt: ArrayLike = 0.0,
    psi_tt: ArrayLike = 0.0,
) -> tuple[FloatArray, FloatArray]:
    """Residuals of the first nonlinear form, Eqs. (4a) and (4b).

    (4a) ``zeta_tt + alpha^2 (zeta'''' + 2 zeta'' + zeta) - (psi' - zeta)
    - [zeta''(psi' - zeta) - zeta^2 + zeta' psi'' - zeta'^2/2] - pbar``;
    (4b) ``psi_tt - (psi'' - zeta') - (zeta' zeta'' - 2 zeta' psi') + zeta' pbar``.

    Parameters
    ----------
    f : BandFields
        The band's fields ``zeta``, ``psi`` and their ``theta``-derivatives [-].
    alpha2 : float
        ``alpha^2 = h^2/(12 a^2)`` [-].
    pbar : array_like
        External pressure ``p a/(E h)`` [-], positive inward.
    zeta_tt, psi_tt : array_like
        Second ``tau``-derivatives of ``zeta`` and ``psi`` [-].

    Returns
    -------
    radial : ndarray
        The residual of Eq. (4a) [-].
    tangential : ndarray
        The residual of Eq. (4b) [-].
    """
    quadratic = f.z2 * f.membrane_strain() - f.zeta**2 + f.z1 * f.p2 - 0.5 * f.z1**2
    return _shell_residuals(f, alpha2, pbar, zeta_tt, psi_tt, quadratic, _tangential_quadratic(f))


def goodier_mcivor_second(
    f: BandFields,
    alpha2: float,
    pbar: ArrayLike = 0.0,
    zeta_tt: ArrayLike = 0.0,
    psi_tt: ArrayLike = 0.0,
) -> tuple[FloatArray, FloatArray]:
    """Residuals of the second nonlinear form, Eqs. (5a) and (5b).

    (5a) ``zeta_tt + alpha^2 (...) - (psi' - zeta)
    - [zeta''(psi' - zeta) + psi'^2 - 2 zeta psi' + zeta' psi'' - zeta'^2/2] - pbar``;
    (5b) is (4b).

    Parameters
    ----------
    f : BandFields
        The band's fields ``zeta``, ``psi`` and their ``theta``-derivatives [-].
    alpha2 : float
        ``alpha^2 = h^2/(12 a^2)`` [-].
    pbar : array_like
        External pressure ``p a/(E h)`` [-], positive inward.
    zeta_tt, psi_tt : array_like
        Second ``tau``-derivatives of ``zeta`` and ``psi`` [-].

    Returns
    -------
    radial : ndarray
        The residual of Eq. (5a) [-].
    tangential : ndarray
        The residual of Eq. (5b) [-].
    """
    quadratic = (
        f.z2 * f.membrane_strain() + f.p1**2 - 2.0 * f.zeta * f.p1 + f.z1 * f.p2 - 0.5 * f.z1**2
    )
    return _shell_residuals(f, alpha2, pbar, zeta_tt, psi_tt, quadratic, _tangential_quadratic(f))


def linear_shell(
    f: BandFields,
    alpha2: float,
    pbar: ArrayLike = 0.0,
    zeta_tt: ArrayLike = 0.0,
    psi_tt: ArrayLike = 0.0,
) -> tuple[FloatArray, FloatArray]:
    """Residuals of the linearised shell, Eqs. (6a) and (6b).

    (6a) ``zeta_tt + alpha^2 (zeta'''' + 2 zeta'' + zeta) - (psi' - zeta) - pbar``;
    (6b) ``psi_tt - (psi'' - zeta') + zeta' pbar``: Eqs. (4) and (5) without their products of
    displacements.

    Parameters
    ----------
    f : BandFields
        The band's fields ``zeta``, ``psi`` and their ``theta``-derivatives [-].
    alpha2 : float
        ``alpha^2 = h^2/(12 a^2)`` [-].
    pbar : array_like
        External pressure ``p a/(E h)`` [-], positive inward.
    zeta_tt, psi_tt : array_like
        Second ``tau``-derivatives of ``zeta`` and ``psi`` [-].

    Returns
    -------
    radial : ndarray
        The residual of Eq. (6a) [-].
    tangential : ndarray
        The residual of Eq. (6b) [-].
    """
    return _shell_residuals(f, alpha2, pbar, zeta_tt, psi_tt, 0.0, 0.0)


def _tangential_quadratic(f: BandFields) -> FloatArray:
    """The bracket ``zeta' zeta'' - 2 zeta' psi'`` of (4b) and (5b)."""
    return f.z1 * f.z2 - 2.0 * f.z1 * f.p1


def _shell_residuals(
    f: BandFields,
    alpha2: float,
    pbar: ArrayLike,
    zeta_tt: ArrayLike,
    psi_tt: ArrayLike,
    radial_quadratic: FloatArray | float,
    tangential_quadratic: FloatArray | float,
) -> tuple[FloatArray, FloatArray]:
    """Radial and tangential residuals shared by Eqs. (4), (5) and (6)."""
    p = as_float_array("pbar", pbar)
    eps = f.membrane_strain()
    r_a = as_float_array("zeta_tt", zeta_tt) + alpha2 * f.bending() - eps - radial_quadratic - p
    r_b = as_float_array("psi_tt", psi_tt) - (f.p2 - f.z1) - tangential_quadratic + f.z1 * p
    return r_a, r_b


def tire_band(
    f: BandFields,
    alpha2: float,
    kbar: float,
    pbar: ArrayLike = 0.0,
    zeta_t: ArrayLike = 0.0,
    zeta_tt: ArrayLike = 0.0,
    damping: float = 0.0,
    spin: float = 0.0,
) -> FloatArray:
    """Residual of the inextensional tire band, Eq. (9) (Eq. 8 with the foundation pressures).

    ``zeta_tt + damping zeta_t + kbar zeta + alpha^2 (zeta'''' + 2 zeta'' + zeta)
    + spin (1 - zeta) - pbar``, with ``kbar = k a/(E h)`` (Eq. 11), ``damping`` the
    coefficient of the ``tau``-derivative (see ``BandParameters.damping_parameter``) and
    ``spin = rho a^2 omega^2 / E``, the centrifugal term ``rho h a omega^2 a/(E h)``.  The
    foundation and bending terms together are ``alpha^2 L[zeta]``, the band operator of
    Eq. (12) for ``K = kbar/alpha^2``.

    Parameters
    ----------
    f : BandFields
        The band's fields.
    alpha2 : float
        ``alpha^2 = h^2/(12 a^2)`` [-].
    kbar : float
        ``k a/(E h)`` [-], Eq. (11).
    pbar : array_like
        External pressure ``p a/(E h)`` [-], positive inward.
    zeta_t, zeta_tt : array_like
        First and second ``tau``-derivatives of ``zeta`` [-].
    damping : float
        Coefficient of ``zeta_t`` [-].
    spin : float
        ``rho a^2 omega^2/E`` [-].

    Returns
    -------
    ndarray
        The residual of Eq. (9) [-].

    Examples
    --------
    A band at rest under the pressure its own foundation and bending need:

    >>> theta = 2 * np.pi * np.arange(16) / 16
    >>> f = BandFields.from_samples(1e-3 * np.cos(2 * theta))
    >>> q = (0.02 + 1e-4 * 9) * f.zeta
    >>> bool(np.allclose(tire_band(f, 1e-4, 0.02, pbar=q), 0.0, atol=1e-18))
    True
    """
    a2 = float(check_positive("alpha2", alpha2))
    k = float(check_nonnegative("kbar", kbar))
    check_nonnegative("damping", damping)
    check_nonnegative("spin", spin)
    p = as_float_array("pbar", pbar)
    return (
        as_float_array("zeta_tt", zeta_tt)
        + damping * as_float_array("zeta_t", zeta_t)
        + a2 * BandOperator(k / a2).apply(f.zeta)
        + spin * (1.0 - f.zeta)
        - p
    )


def static_band(zeta: ArrayLike, K: float, q: ArrayLike = 0.0) -> FloatArray:
    """Residual of Eq. (12), ``zeta'''' + 2 zeta'' + (1 + K) zeta - q``.

    Eq. (12) is Eq. (10) divided by ``alpha^2`` with ``K = kbar/alpha^2`` (Eq. 17) and
    ``q = pbar/alpha^2``; its left side is the band operator
    (:class:`~tireshell.band.operator.BandOperator`) applied spectrally.

    Parameters
    ----------
    zeta : array_like
        Samples of ``zeta`` on ``theta_j = 2 pi j/N`` [-].
    K : float
        Foundation ratio [-].
    q : array_like
        Pressure ``pbar/alpha^2`` at the same points [-].

    Returns
    -------
    ndarray
        The residual [-].

    Examples
    --------
    The rigid translation ``cos(theta)`` is held by the foundation alone, ``q = K cos``:

    >>> theta = 2 * np.pi * np.arange(32) / 32
    >>> bool(np.allclose(static_band(np.cos(theta), 10.0, 10 * np.cos(theta)), 0.0))
    True
    """
    z = as_float_array("zeta", zeta)
    return BandOperator(float(check_positive("K", K))).apply(z) - as_float_array("q", q)
