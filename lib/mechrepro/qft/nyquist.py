"""Closed-loop stability of measured (FRD) loops from the Nyquist criterion on their frequency response.

A measured plant has no rational model for an eigenvalue or Routh test, but its loop ``L = P G`` is known on
the measured band ``[ω_min, ω_max]``. If the open loop has ``n`` poles in the right half-plane (0 for a stable
plant with a stable controller) and ``1 + L`` stays in the right half-plane outside the band (``Re L > -1``:
a loop gain below 1 there is enough, as is a low-frequency loop within ±90 deg), the number of
counter-clockwise turns of ``1 + L`` around the origin along the whole Nyquist contour is

``N = (2 Δθ + 2 θ(ω_min) - 2 θ(ω_max)) / 2π``,

with ``Δθ`` the unwrapped change of ``arg(1 + L)`` over the band and ``θ`` its principal value at the ends
(conjugate symmetry gives the negative frequencies). The closed loop is stable if and only if ``N = n``.
:func:`nyquist_stable` checks ``Re L > -1`` at both ends of the band and that the grid follows the phase
(steps below 90 deg), and reports an unresolved case as not stable; that it holds outside the band is the
caller's assumption, which measured data cannot show.

References
----------
H. Nyquist (1932), "Regeneration theory", *Bell System Technical Journal* 11, 126-147; C. Borghesani,
Y. Chait, O. Yaniv (2003), *QFT Frequency Domain Control Design Toolbox, User's Guide*, ch. 5 Example 11 (a
measured plant).
"""

from __future__ import annotations

import numpy as np

from .frequency import check_omega

__all__ = ["nyquist_stable"]


def nyquist_stable(L, omega, *, unstable_poles: int = 0) -> np.ndarray:
    """Closed-loop stability of loops known on a frequency grid, by the Nyquist criterion.

    Parameters
    ----------
    L : array_like
        (..., n_w) complex loop responses ``L(jω)`` on ``omega``.
    omega : array_like
        (n_w,) increasing frequencies [rad/s], the measured band.
    unstable_poles : int
        Open-loop poles in the right half-plane (0 for stable plants and controllers).

    Returns
    -------
    numpy.ndarray
        (...) booleans: True where the closed loop is stable, given ``Re L > -1`` outside the band; False
        where it is unstable, where ``Re L <= -1`` at an end of the band, or where the grid is too coarse to
        follow ``arg(1 + L)`` (a step of 90 deg or more).

    Raises
    ------
    ValueError
        If ``omega`` is not increasing and positive, ``L`` does not end in an axis of its length, or
        ``unstable_poles`` is negative.

    Examples
    --------
    >>> w = np.geomspace(1e-3, 1e3, 2000)
    >>> s = 1j * w
    >>> nyquist_stable(np.stack([4.0 / (s + 1) ** 3, 12.0 / (s + 1) ** 3]), w).tolist()   # gain margin 8
    [True, False]
    """
    w = check_omega(omega)
    if w.size < 2 or np.any(np.diff(w) <= 0):
        raise ValueError("omega must be increasing, with at least 2 frequencies")
    L = np.asarray(L, complex)
    if L.shape[-1:] != w.shape:
        raise ValueError(f"L must end in an axis of {w.size} frequencies, got shape {L.shape}")
    n = int(unstable_poles)
    if n < 0:
        raise ValueError(f"unstable_poles must be >= 0, got {unstable_poles!r}")
    F = 1.0 + L
    with np.errstate(invalid="ignore"):
        ang = np.angle(F)
        step = np.diff(ang, axis=-1)
        step = (step + np.pi) % (2 * np.pi) - np.pi
        resolved = np.all(np.abs(step) < np.pi / 2, axis=-1) & np.all(np.isfinite(F), axis=-1)
        ends = (F[..., 0].real > 0) & (F[..., -1].real > 0)
        turns = (2 * step.sum(axis=-1) + 2 * ang[..., 0] - 2 * ang[..., -1]) / (2 * np.pi)
    return resolved & ends & (np.abs(turns - n) < 0.25)
