"""QFT bounds: where on the Nichols chart the nominal loop must not be, so that every plant meets a spec.

For the nominal loop ``L0 = P0 G = m e^{jφ}`` every plant's loop is
``L_i = L0 P_i/P0``, so a specification on all ``L_i`` at one frequency is a
set of forbidden magnitudes ``m`` at each phase ``φ``: the bound. A
:class:`Bounds` holds, for each frequency and each phase of a grid spanning
-360..0 deg, the forbidden intervals ``(lo, hi)`` of ``|L0|`` in dB
(``lo = -inf`` for an "open" bound below which everything is forbidden,
NaN-padded where a phase has fewer intervals). Bounds are periodic in phase
with period 360 deg.

How they are computed:

- **Linear-fractional specifications** (stability, sensitivity, input
  disturbance, control effort, noise, and any ``|(A + B G)/(C + D G)| <= δ``
  of :func:`lft_bound`, the toolbox's ``genbnds``): for each plant,
  ``|A + B G|² - δ²|C + D G|² > 0`` is a quadratic inequality in ``m``, solved
  in closed form; the bound is the union over plants of at most two intervals
  each, merged for all phases at once (vectorised numpy). Exact at every
  magnitude: no magnitude grid, nothing missed between grid points.
- **Tracking** (the spread ``max_i |T_i| / min_i |T_i| <= |B_U|/|B_L|``, the
  toolbox's ``sisobnds(7, ...)``): not a per-plant condition; the spread is
  evaluated over all plants on a magnitude grid and every change of sign is
  refined by bisection, in a compiled (numba) kernel, in parallel over phases.
  The grid spans by default a range derived from the template and the allowed
  spread so that nothing can change outside it (see :func:`tracking_bound`).
- **Any other specification** (:func:`bound`): the same grid-and-bisection
  scheme in numpy, for a margin function ``spec(L, omega)``.

References
----------
- I. Horowitz (1993), *Quantitative Feedback Design Theory (QFT)*, QFT
  Publications, Boulder, ch. 3-4 (bounds).
- Y. Chait, O. Yaniv (1993), "Multi-input/single-output computer-aided control
  design using the quantitative feedback theory", *International Journal of
  Robust and Nonlinear Control* 3, 47-54 (bounds as quadratic inequalities).
- C. Borghesani, Y. Chait, O. Yaniv (2003), *QFT Frequency Domain Control
  Design Toolbox, User's Guide*, Terasoft, ch. 3 and 6 (``sisobnds``, ``genbnds``).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import control
import numpy as np

from ..validation import positive
from .frequency import check_omega, db, freqresp, magnitude_spec, nichols_coordinates
from .plants import Templates
from .specs import Spec, _g_coefficients, disk_worst, radius_values

__all__ = ["Bounds", "bound", "bound_violation", "compute_bounds", "control_effort_bound",
           "input_disturbance_bound", "intersect", "lft_bound", "meets_bounds", "noise_bound", "sensitivity_bound",
           "spec_bound", "stability_bound", "tracking_bound"]


@dataclass(frozen=True, eq=False)
class Bounds:
    """QFT bounds on the nominal loop ``L0(jω)`` on the Nichols chart.

    Built by the bound functions of this module; the constructor does not check its arguments.

    Parameters
    ----------
    omega : numpy.ndarray
        (n_w,) frequencies [rad/s].
    phase : numpy.ndarray
        (n_phi,) phase grid of the nominal loop [deg], -360..0 inclusive (evenly spaced).
    forbidden : numpy.ndarray
        (n_w, n_phi, n_k, 2) forbidden intervals ``(lo, hi)`` of ``|L0|`` [dB];
        ``lo = -inf`` for an open (lower) bound, ``hi = +inf`` where forbidden up to
        any magnitude, NaN padding where a phase has fewer than ``n_k`` intervals.
    name : str
        Description of the specification.
    spec : Spec or None
        The specification these bounds encode (None for a combination or a custom spec).
    parts : tuple of Bounds
        For an intersection (:func:`intersect`), the bounds it combines; else empty.
    exact : callable or None
        ``exact(omega, phase_deg)`` -> (n, n_k, 2) forbidden intervals [dB] at any phases [deg] of one bound
        frequency [rad/s], computed as the grid's are (closed form, or root-found for tracking); used by
        :func:`bound_violation` to check a loop at its own phase. None: only the grid is known.

    References
    ----------
    Horowitz (1993), *Quantitative Feedback Design Theory*, ch. 3-4; Borghesani, Chait and Yaniv (2003), *QFT
    Toolbox User's Guide*, ch. 3 and 6 (``sisobnds``: bounds per frequency over a phase grid).

    Examples
    --------
    >>> F = np.full((1, 5, 1, 2), np.nan)
    >>> F[0, 2, 0] = (-3.0, 3.0)                       # forbidden from -3 to 3 dB at -180 deg only
    >>> b = Bounds(np.array([1.0]), np.linspace(-360.0, 0.0, 5), F)
    >>> b.lower_db.tolist(), b.upper_db.tolist()
    ([[nan, nan, 3.0, nan, nan]], [[nan, nan, -3.0, nan, nan]])
    >>> b.violation([-180.0], [1.0]).tolist(), b.violation([-180.0], [6.0]).tolist()
    ([2.0], [-3.0])
    """

    omega: np.ndarray
    phase: np.ndarray
    forbidden: np.ndarray
    name: str = "bound"
    spec: Spec | None = None
    parts: tuple = field(default=())
    exact: Callable | None = field(default=None, repr=False)

    def __len__(self) -> int:
        return self.omega.size

    def _k(self, omega: float) -> int:
        k = np.flatnonzero(np.isclose(self.omega, omega, rtol=1e-9, atol=0))
        if k.size == 0:
            raise ValueError(f"omega={omega:g} rad/s is not a bound frequency {self.omega.tolist()}")
        return int(k[0])

    def at(self, omega: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The bound at one frequency.

        Parameters
        ----------
        omega : float
            A bound frequency [rad/s] (relative tolerance 1e-9).

        Returns
        -------
        phase_deg, lo_db, hi_db : numpy.ndarray
            The phase grid [deg] and the (n_phi, n_k) ends of the forbidden intervals of ``|L0|`` [dB].

        Raises
        ------
        ValueError
            If ``omega`` is not a bound frequency.
        """
        f = self.forbidden[self._k(omega)]
        return self.phase, f[..., 0], f[..., 1]

    def select(self, omega) -> Bounds:
        """The bounds at a subset of their frequencies.

        Parameters
        ----------
        omega : array_like
            Bound frequencies [rad/s].

        Returns
        -------
        Bounds
            Those frequencies only; each part keeps the ones it has.

        Raises
        ------
        ValueError
            If ``omega`` is not a non-empty 1-D array of positive finite frequencies, or one of them is not a
            bound frequency.
        """
        ws = check_omega(omega)
        ks = [self._k(w) for w in ws]
        parts = []
        for p in self.parts:
            keep = [w for w in ws if np.any(np.isclose(p.omega, w, rtol=1e-9, atol=0))]
            if keep:
                parts.append(p.select(keep))
        return Bounds(self.omega[ks], self.phase, self.forbidden[ks], self.name, self.spec, tuple(parts), self.exact)

    def exact_violation(self, phase_deg, mag_db) -> np.ndarray:
        """Violation [dB] of one nominal-loop point per bound frequency, each checked at its own phase.

        The bound of every specification is recomputed at the point's exact phase (closed form for the
        linear-fractional kinds, root-found for tracking), so no phase grid enters; parts known only on their
        grid (:func:`bound` results combined by hand, say) are read off the grid conservatively.

        Parameters
        ----------
        phase_deg, mag_db : array_like
            (n_w,) nominal-loop phase [deg] and gain [dB], one per bound frequency.

        Returns
        -------
        numpy.ndarray
            (n_w,) as :meth:`violation`: inside a forbidden interval the distance to its nearer edge [dB],
            outside minus the distance to the nearest edge (``-inf`` where no interval exists).

        Raises
        ------
        ValueError
            If the points do not have one entry per bound frequency.

        Examples
        --------
        >>> from mechrepro.qft import templates
        >>> tpl = templates(lambda s, k: k / (s + 1.0), {"k": [1.0]}, [1.0])
        >>> b = stability_bound(tpl, 1.2, phase_step=90.0)   # a grid of -360, -270, ..., 0 deg
        >>> float(b.exact_violation([-170.0], [0.0])[0].round(3))   # M-circle at -170 deg: -5.105 to 15.403 dB
        5.105
        >>> float(b.violation([-170.0], [0.0])[0].round(3))   # read off the grid (at -180 deg: -5.265 dB)
        5.265
        """
        ph = np.asarray(phase_deg, float)
        mag = np.asarray(mag_db, float)
        if ph.shape != self.omega.shape or mag.shape != self.omega.shape:
            raise ValueError(f"loop points must have one entry per bound frequency ({self.omega.size})")
        out = np.full(self.omega.shape, -np.inf)
        for part in self.parts or (self,):
            for k, w in enumerate(part.omega):
                j = int(np.flatnonzero(np.isclose(self.omega, w, rtol=1e-9, atol=0))[0])
                if part.exact is None:
                    v = float(part.violation(ph[j:j + 1], mag[j:j + 1], index=[k])[0])
                else:
                    v = _interval_distance(part.exact(float(w), ph[j:j + 1])[0], mag[j])
                out[j] = max(out[j], v)
        return out

    @property
    def lower_db(self) -> np.ndarray:
        """(n_w, n_phi) top of the highest forbidden interval [dB]: the loop is allowed above it (NaN: no bound)."""
        hi = self.forbidden[..., 1]
        with np.errstate(all="ignore"):
            return np.where(np.all(np.isnan(hi), -1), np.nan, np.nanmax(np.where(np.isnan(hi), -np.inf, hi), -1))

    @property
    def upper_db(self) -> np.ndarray:
        """(n_w, n_phi) bottom of the lowest forbidden interval [dB]: the loop is allowed below it.

        ``-inf`` for an open bound, NaN where there is no bound.
        """
        lo = self.forbidden[..., 0]
        with np.errstate(all="ignore"):
            return np.where(np.all(np.isnan(lo), -1), np.nan, np.nanmin(np.where(np.isnan(lo), np.inf, lo), -1))

    def violation(self, phase_deg, mag_db, conservative: bool = True, *, index=None) -> np.ndarray:
        """Distance [dB] by which nominal-loop points violate the bounds (<= 0: outside every forbidden region).

        Parameters
        ----------
        phase_deg, mag_db : array_like
            Nominal-loop points (phase [deg], gain [dB]), broadcast to shape (..., n): one point per
            bound frequency (or per entry of ``index``).
        conservative : bool
            Between two grid phases take the larger of the two neighbours' values
            (default; near the steep sides of a closed bound a linear interpolation of
            vertical distances can miss violations by a few tenths of a dB), else
            interpolate linearly.
        index : array_like of int, optional
            Which bound frequency each point of the last axis is checked against
            (default ``0..n_w-1``).

        Returns
        -------
        numpy.ndarray
            Inside a forbidden interval the distance [dB] to its nearer edge;
            outside, minus the distance to the nearest edge at that phase (``-inf``
            where no interval exists).

        Raises
        ------
        ValueError
            If the points' last axis does not have one entry per bound frequency (or per ``index``), or an
            ``index`` is out of range.
        """
        from . import kernels  # numba: imported on first use

        ph, mag = np.broadcast_arrays(np.asarray(phase_deg, float), np.asarray(mag_db, float))
        iw = np.arange(self.omega.size) if index is None else np.asarray(index, np.int64)
        if ph.shape[-1:] != iw.shape:
            raise ValueError(f"loop points must have a last axis of {iw.size} (one per bound frequency)")
        if iw.size and (iw.min() < 0 or iw.max() >= self.omega.size):
            raise ValueError(f"index must lie in 0..{self.omega.size - 1}")
        shape = ph.shape
        ph2 = ph.reshape(-1, shape[-1]) if ph.ndim else ph.reshape(1, 1)
        step = (self.phase[-1] - self.phase[0]) / (self.phase.size - 1)
        if not np.allclose(np.diff(self.phase), step, rtol=0, atol=1e-9):
            # a non-uniform grid: each phase mapped to the uniform grid of as many points, by the grid index it
            # falls at (piecewise linear), so the kernel's neighbours and weights are those of the real grid
            wrapped = self.phase[0] + (ph2 - self.phase[0]) % 360.0
            ph2 = self.phase[0] + step * np.interp(wrapped, self.phase, np.arange(self.phase.size))
        pts = np.ascontiguousarray(np.stack([ph2, mag.reshape(ph2.shape)]))
        out = kernels.bound_violation_points(np.ascontiguousarray(self.forbidden),
                                             np.array([self.phase[0], step], float), pts, iw, bool(conservative))
        return out.reshape(shape)


# ----------------------------------------------------------------------------- helpers


def _phase_grid(phase_step) -> np.ndarray:
    """The bounds' phase grid [deg]: a uniform step dividing 360, or the phases themselves (the toolbox's ``phs``:
    any increasing or decreasing grid over one turn, e.g. finer near -180), shifted into [-360, 0]."""
    if np.ndim(phase_step) == 1:
        ph = np.sort(np.asarray(phase_step, float))
        if ph.size < 5 or not np.all(np.isfinite(ph)) or np.any(np.diff(ph) <= 0):
            raise ValueError("a phase grid must hold at least 5 distinct finite phases [deg]")
        if not np.isclose(ph[-1] - ph[0], 360.0, rtol=0, atol=1e-9):
            raise ValueError(f"a phase grid must span exactly one turn (360 deg, e.g. 0:-5:-360), got "
                             f"{ph[0]:g} to {ph[-1]:g} deg")
        shift = 360.0 * np.round(ph[-1] / 360.0)
        return ph - shift
    step = float(positive("phase_step", phase_step))
    n = int(round(360.0 / step))
    if n < 4 or not np.isclose(n * step, 360.0, rtol=1e-9):
        raise ValueError(f"phase_step must divide 360 deg into at least 4 steps, got {phase_step!r}")
    return np.linspace(-360.0, 0.0, n + 1)


def _check_templates(tpl) -> Templates:
    if not isinstance(tpl, Templates):
        raise ValueError(f"tpl must be a Templates (from qft.templates or qft.plant_set), got {type(tpl).__name__}")
    if tpl.n_plants == 0:
        raise ValueError("the template has 0 plants")
    return tpl


def _frequencies(tpl: Templates, omega) -> tuple[np.ndarray, Templates]:
    """The bound frequencies and a template holding exactly them (re-evaluated if needed)."""
    if omega is None:
        return tpl.omega, tpl
    ws = check_omega(omega)
    known = [np.flatnonzero(np.isclose(tpl.omega, w, rtol=1e-9, atol=0)) for w in ws]
    if all(k.size for k in known):
        ks = [int(k[0]) for k in known]
        return ws, Templates(omega=ws, P=tpl.P[ks], nominal_index=tpl.nominal_index, cases=tpl.cases,
                             plant=tpl.plant, delay=tpl.delay, systems=tpl.systems, delay_name=tpl.delay_name)
    if tpl.plant is None and tpl.systems is None:
        missing = [float(w) for w, k in zip(ws, known, strict=True) if not k.size]
        raise ValueError(f"omega={missing} rad/s are not template frequencies {tpl.omega.tolist()} and the "
                         "template has no plant to evaluate there")
    return ws, tpl.at(ws)


def _interval_distance(intervals: np.ndarray, m: float) -> float:
    """``max_k min(m - lo_k, hi_k - m)`` over the (n_k, 2) intervals (NaN rows skipped; -inf if none), dB."""
    lo, hi = intervals[:, 0], intervals[:, 1]
    keep = ~np.isnan(lo)
    if not np.any(keep):
        return -np.inf
    return float(np.max(np.minimum(m - lo[keep], hi[keep] - m)))


def _exact_at(ws: np.ndarray, forbidden_at):
    """``exact(omega, phase_deg)`` from a per-frequency function ``forbidden_at(k, phase_deg)``."""
    ws = np.asarray(ws, float)

    def exact(w: float, phase_deg) -> np.ndarray:
        k = np.flatnonzero(np.isclose(ws, w, rtol=1e-9, atol=0))
        if k.size == 0:
            raise ValueError(f"omega={w:g} rad/s is not a bound frequency {ws.tolist()}")
        return forbidden_at(int(k[0]), np.atleast_1d(np.asarray(phase_deg, float)))

    return exact


def _merge(rows: np.ndarray, lo: np.ndarray, hi: np.ndarray, n_phi: int) -> np.ndarray:
    """Union of intervals (lo, hi) (dB, may be +-inf) per phase row -> (n_phi, n_k, 2), NaN padded."""
    if rows.size == 0:
        return np.full((n_phi, 1, 2), np.nan)
    big = 1e6  # beyond any magnitude in dB; rows are separated by offsets of 1e7
    lo_f = np.clip(lo, -big, big)
    hi_f = np.clip(hi, -big, big)
    order = np.lexsort((lo_f, rows))
    r, a, b = rows[order], lo_f[order], hi_f[order]
    off = r * 1e7
    run = np.maximum.accumulate(b + off)  # running maximum of ends within each row (rows increase)
    prev = np.r_[-np.inf, run[:-1]]
    new = (a + off) > prev
    starts = a[new]
    ends = np.maximum.reduceat(b, np.flatnonzero(new))
    grow = r[new]
    counts = np.bincount(grow, minlength=n_phi)
    n_k = max(int(counts.max()), 1)
    slot = np.arange(grow.size) - np.repeat(np.cumsum(counts) - counts, counts)
    out = np.full((n_phi, n_k, 2), np.nan)
    out[grow, slot, 0] = np.where(starts <= -big, -np.inf, starts)
    out[grow, slot, 1] = np.where(ends >= big, np.inf, ends)
    return out


def _stack(per_w: list[np.ndarray], n_phi: int) -> np.ndarray:
    n_k = max(f.shape[1] for f in per_w)
    F = np.full((len(per_w), n_phi, n_k, 2), np.nan)
    for i, f in enumerate(per_w):
        F[i, :, :f.shape[1]] = f
    return F


def _lft_quadratic(A, B, C, D, delta, P0) -> np.ndarray:
    """(4, n_p) ``alpha, gamma, Re K, Im K`` of the quadratic in ``m = |L0|`` (see ``kernels.lft_intervals``)."""
    d2 = np.asarray(delta, float) ** 2  # one δ per plant, or one for all
    Bp, Dp = B / P0, D / P0
    alpha = np.abs(Bp) ** 2 - d2 * np.abs(Dp) ** 2
    gamma = np.abs(A) ** 2 - d2 * np.abs(C) ** 2
    K = A * np.conj(Bp) - d2 * C * np.conj(Dp)
    return np.ascontiguousarray(np.stack([alpha, gamma, K.real, K.imag]).astype(float))


def _lft_intervals(coefficients: np.ndarray, phase) -> np.ndarray:
    """Forbidden intervals (n_phi, n_k, 2) [dB] of the quadratics ``coefficients`` at the phases [deg]."""
    from . import kernels  # numba: imported on first use

    n_k = 4
    while True:
        out, count = kernels.lft_intervals(coefficients, np.radians(phase), n_k)
        if np.all(count >= 0):
            return out[:, :max(int(count.max()), 1)]
        n_k *= 4


# ----------------------------------------------------------------------------- bounds of the LFT kinds


def lft_bound(tpl: Templates, coefficients: Callable, delta, *, omega=None, phase_step: float = 1.0,
              name: str = "lft", spec: Spec | None = None) -> Bounds:
    """Bounds of ``|(A + B G)/(C + D G)| <= δ`` for every plant: the toolbox's ``genbnds`` (ptype 10).

    Parameters
    ----------
    tpl : Templates
        The plant set.
    coefficients : callable
        ``coefficients(P, omega)`` -> ``(A, B, C, D)``: complex arrays of shape
        (n_p,) for the plant responses ``P`` (n_p,) at frequency ``omega`` [rad/s],
        with ``G`` the controller (so ``L = P G``). Example: input disturbance is
        ``(P, 0, 1, P)``.
    delta : float, array_like, callable or control LTI
        The linear magnitude limit δ [-] (see :func:`~mechrepro.qft.frequency.magnitude_spec`); ignored when
        ``spec`` is given (its limits are used).
    omega : array_like, optional
        Bound frequencies [rad/s], default the template's (others are evaluated if the template can).
    phase_step : float or array_like
        Phase grid step [deg] (must divide 360 deg into at least 4 steps), or the grid's phases themselves
        [deg] (the toolbox's ``phs``: one turn, e.g. ``0:-5:-360`` or a grid finer near -180 deg).
    name : str
        Description.
    spec : Spec, optional
        The specification recorded in the result.

    Returns
    -------
    Bounds
        Exact forbidden intervals: for each plant ``|A + B G|² - δ²|C + D G|²`` is a
        quadratic in ``m = |L0|`` at each phase, solved in closed form.

    Raises
    ------
    ValueError
        If ``tpl`` is not a non-empty Templates, ``coefficients`` is not callable, ``omega`` is bad or cannot be
        evaluated, ``delta`` is not a positive finite magnitude, or ``phase_step`` does not divide 360 deg.

    References
    ----------
    Chait and Yaniv (1993); Borghesani, Chait and Yaniv (2003), Table 2 (ptype 10).

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / (s + 1.0), {"k": [1.0]}, [1.0])
    >>> b = lft_bound(tpl, lambda P, w: (0 * P, P, 1 + 0 * P, P), 1.2)   # |PG/(1+PG)| <= 1.2
    >>> ph, lo, hi = b.at(1.0)
    >>> float(lo[180, 0].round(4)), float(hi[180, 0].round(4))   # M-circle at -180 deg: m = 1.2/2.2 and 6
    (-5.2648, 15.563)
    """
    tpl = _check_templates(tpl)
    if not callable(coefficients):
        raise ValueError("coefficients must be a callable (P, omega) -> (A, B, C, D)")
    ws, t = _frequencies(tpl, omega)
    deltas = (spec.plant_limits_db(ws, t.n_plants) if spec is not None
              else np.repeat(db(magnitude_spec("delta", delta, ws))[:, None], t.n_plants, axis=1))
    phase = _phase_grid(phase_step)
    per_w, quadratics = [], []
    for k, w in enumerate(ws):
        P = t.P[k]
        P0 = P[t.nominal_index]
        if not (np.isfinite(P0) and P0 != 0):
            raise ValueError(f"the nominal plant's response at omega={w:g} rad/s is {P0!r} (a pole or zero on the "
                             "imaginary axis): the nominal loop L0 = P0 G and its bound are not defined there; "
                             "leave that frequency out or choose another nominal plant")
        A, B, C, D = (np.broadcast_to(np.asarray(x, complex), P.shape) for x in coefficients(P, float(w)))
        bad = ~(np.isfinite(A) & np.isfinite(B) & np.isfinite(C) & np.isfinite(D))
        if np.any(bad):
            raise ValueError(f"the coefficients (A, B, C, D) of plant {int(np.argmax(bad))} are not finite at "
                             f"omega={w:g} rad/s: its bound cannot be computed (write them from the plant's "
                             "numerator and denominator, finite at a pole on the imaginary axis)")
        quadratics.append(_lft_quadratic(A, B, C, D, 10.0 ** (deltas[k] / 20.0), P0))
        per_w.append(_lft_intervals(quadratics[-1], phase))
    return Bounds(omega=np.asarray(ws, float), phase=phase, forbidden=_stack(per_w, phase.size), name=name, spec=spec,
                  exact=_exact_at(ws, lambda k, ph: _lft_intervals(quadratics[k], ph)))


def _in_band(tpl: Templates, omega, band, *weights):
    """The bound frequencies inside ``band`` (all if None) and the weights given per frequency, cut alike."""
    ws = tpl.omega if omega is None else check_omega(omega)
    if band is None:
        return ws, *weights
    keep = Spec("stability", 1.0, band=band).applies(ws)
    if not keep.any():
        raise ValueError(f"no bound frequency lies in the band {tuple(band)}: omega = {ws.tolist()} rad/s")
    cut = [np.asarray(x, float)[keep] if np.ndim(x) == 1 and np.size(x) == ws.size else x for x in weights]
    return ws[keep], *cut


def _kind_bound(kind: str, tpl, delta, omega, phase_step, band, name):
    tpl = _check_templates(tpl)
    omega, delta = _in_band(tpl, omega, band, delta)
    ws, _ = _frequencies(tpl, omega)
    sp = Spec(kind, delta, band=band, omega=ws)
    return lft_bound(tpl, _fraction_coefficients(tpl, kind, ws), delta, omega=ws, phase_step=phase_step,
                     name=name or sp.describe(), spec=sp)


def _fraction_coefficients(tpl: Templates, kind: str, ws: np.ndarray):
    """The ``coefficients(P, w)`` of a kind in terms of G from the plants' numerators and denominators
    (finite where a plant has a pole on the imaginary axis, ``P = inf``), at the frequencies ``ws``."""
    N, D = tpl.fraction(ws)
    rows = {float(w): k for k, w in enumerate(ws)}

    def coefficients(P, w):
        k = rows[float(w)]
        return _g_coefficients(kind, N[k], D[k])

    return coefficients


def _ignored(mag_range, mag_step, tol_db):  # accepted for the grid-based bounds; the closed form needs none
    del mag_range, mag_step, tol_db


def stability_bound(tpl: Templates, delta=1.2, *, omega=None, phase_step: float = 1.0, band=None,
                    name: str | None = None, mag_range=None, mag_step: float = 1.0, tol_db: float = 1e-7) -> Bounds:
    """Robust-stability (margin) bounds: ``|L_i/(1+L_i)| <= δ1`` for all plants (toolbox ptype 1).

    Parameters
    ----------
    tpl : Templates
        The plant set.
    delta : float, array_like, callable or control LTI
        δ1 [-], linear (1.2 ~ 1.58 dB: a gain margin of at least ``1 + 1/δ1`` and a phase
        margin of at least ``2 asin(1/(2δ1))``, see
        :func:`~mechrepro.qft.specs.stability_spec_from_margins`).
    omega : array_like, optional
        Bound frequencies [rad/s] (default the template's; others are evaluated if the template can).
    phase_step : float or array_like
        Phase grid step [deg] (must divide 360 deg into at least 4 steps), or the grid's phases themselves
        [deg] (the toolbox's ``phs``: one turn, e.g. ``0:-5:-360`` or a grid finer near -180 deg).
    band : tuple of float, optional
        ``(lo, hi)`` [rad/s] where the specification applies (default: all frequencies). It is recorded in
        :attr:`Bounds.spec` (where :func:`~mechrepro.qft.verification.verify` checks it); the bounds are
        computed only at the frequencies of ``omega`` inside it (as :func:`spec_bound`).
    name : str, optional
        Description (default :meth:`Spec.describe <mechrepro.qft.specs.Spec.describe>`).
    mag_range : tuple of float, optional
        Accepted for compatibility with the grid-based bounds (:func:`tracking_bound`, :func:`bound`) and
        ignored: the bound is exact.
    mag_step : float
        Ignored, as ``mag_range`` [dB].
    tol_db : float
        Ignored, as ``mag_range`` [dB].

    Returns
    -------
    Bounds
        Closed bounds around the critical point (-180 deg, 0 dB) for δ1 > 1.

    Raises
    ------
    ValueError
        If ``tpl`` is not a non-empty :class:`~mechrepro.qft.plants.Templates`, ``omega`` is bad or cannot be
        evaluated, ``phase_step`` does not divide 360 deg, or ``band`` or ``delta`` is malformed.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), ch. 3 "Robust Stability (Margins) Bounds".

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / (s * (s + 1)), {"k": [1.0, 10.0]}, [1.0])
    >>> ph, lo, hi = stability_bound(tpl, 1.2).at(1.0)
    >>> float(lo[180, 0].round(3)), float(hi[180, 0].round(3))   # the k = 10 plant lowers the bottom by 20 dB
    (-25.265, 15.563)
    """
    _ignored(mag_range, mag_step, tol_db)
    return _kind_bound("stability", tpl, delta, omega, phase_step, band, name)


def sensitivity_bound(tpl: Templates, delta, *, omega=None, phase_step: float = 1.0, band=None,
                      name: str | None = None, mag_range=None, mag_step: float = 1.0, tol_db: float = 1e-7) -> Bounds:
    """Sensitivity (output-disturbance rejection) bounds: ``|1/(1+L_i)| <= δ2(ω)`` (toolbox ptype 2).

    Parameters
    ----------
    tpl : Templates
        The plant set.
    delta : float, array_like, callable or control LTI
        δ2 [-] (linear): for δ2 < 1 the bound is open (``lo = -inf``), the loop must lie above it.
    omega : array_like, optional
        Bound frequencies [rad/s] (default the template's; others are evaluated if the template can).
    phase_step : float or array_like
        Phase grid step [deg] (must divide 360 deg into at least 4 steps), or the grid's phases themselves
        [deg] (the toolbox's ``phs``: one turn, e.g. ``0:-5:-360`` or a grid finer near -180 deg).
    band : tuple of float, optional
        ``(lo, hi)`` [rad/s] where the specification applies (default: the range of ``omega``). It is recorded in
        :attr:`Bounds.spec` (where :func:`~mechrepro.qft.verification.verify` checks it); the bounds are
        computed only at the frequencies of ``omega`` inside it (as :func:`spec_bound`).
    name : str, optional
        Description (default :meth:`Spec.describe <mechrepro.qft.specs.Spec.describe>`).
    mag_range : tuple of float, optional
        Accepted for compatibility with the grid-based bounds (:func:`tracking_bound`, :func:`bound`) and
        ignored: the bound is exact.
    mag_step : float
        Ignored, as ``mag_range`` [dB].
    tol_db : float
        Ignored, as ``mag_range`` [dB].

    Returns
    -------
    Bounds
        Open bounds (the loop must lie above) where δ2 < 1, closed ones around -1 where δ2 > 1.

    Raises
    ------
    ValueError
        If ``tpl`` is not a non-empty :class:`~mechrepro.qft.plants.Templates`, ``omega`` is bad or cannot be
        evaluated, ``phase_step`` does not divide 360 deg, or ``band`` or ``delta`` is malformed.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), ch. 3 "Robust Performance Bounds".

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / (s + 1.0), {"k": [1.0]}, [1.0])
    >>> ph, lo, hi = sensitivity_bound(tpl, 0.5).at(1.0)
    >>> float(lo[360, 0]), float(hi[360, 0].round(4))   # at 0 deg: |1 + m| >= 2, so m >= 1 (0 dB)
    (-inf, 0.0)
    """
    _ignored(mag_range, mag_step, tol_db)
    return _kind_bound("sensitivity", tpl, delta, omega, phase_step, band, name)


def input_disturbance_bound(tpl: Templates, delta, *, omega=None, phase_step: float = 1.0, band=None,
                            name: str | None = None) -> Bounds:
    """Plant-input disturbance rejection bounds: ``|P_i/(1+L_i)| <= δ3(ω)`` (toolbox ptype 3).

    Parameters
    ----------
    tpl : Templates
        The plant set.
    delta : float, array_like, callable or control LTI
        δ3 [plant output unit per input unit] (linear).
    omega : array_like, optional
        Bound frequencies [rad/s] (default the template's; others are evaluated if the template can).
    phase_step : float or array_like
        Phase grid step [deg] (must divide 360 deg into at least 4 steps), or the grid's phases themselves
        [deg] (the toolbox's ``phs``: one turn, e.g. ``0:-5:-360`` or a grid finer near -180 deg).
    band : tuple of float, optional
        ``(lo, hi)`` [rad/s] where the specification applies (default: the range of ``omega``). It is recorded in
        :attr:`Bounds.spec` (where :func:`~mechrepro.qft.verification.verify` checks it); the bounds are
        computed only at the frequencies of ``omega`` inside it (as :func:`spec_bound`).
    name : str, optional
        Description (default :meth:`Spec.describe <mechrepro.qft.specs.Spec.describe>`).

    Returns
    -------
    Bounds
        Open bounds where ``|P_i|`` exceeds δ3 (the loop must be large enough there).

    Raises
    ------
    ValueError
        If ``tpl`` is not a non-empty :class:`~mechrepro.qft.plants.Templates`, ``omega`` is bad or cannot be
        evaluated, ``phase_step`` does not divide 360 deg, or ``band`` or ``delta`` is malformed.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), Table 1 (ptype 3) and ch. 3 (Fig. 18).

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / (s + 1.0), {"k": [1.0]}, [1.0])
    >>> ph, lo, hi = input_disturbance_bound(tpl, 0.1).at(1.0)   # |P| = -3 dB must drop to -20 dB
    >>> float(hi[360, 0].round(3))   # at 0 deg: |1 + m| >= |P|/0.1 = 7.07, m >= 6.07 (15.665 dB)
    15.665
    """
    return _kind_bound("input_disturbance", tpl, delta, omega, phase_step, band, name)


def control_effort_bound(tpl: Templates, delta, *, omega=None, phase_step: float = 1.0, band=None,
                         name: str | None = None) -> Bounds:
    """Control-effort bounds: ``|G/(1+L_i)| <= δ4(ω)`` (toolbox ptype 4).

    ``G/(1+L)`` is the transfer from an output disturbance (or, with the sign
    changed, from sensor noise) to the control signal; the bound keeps the loop
    *below* a limit at high frequency.

    Parameters
    ----------
    tpl : Templates
        The plant set.
    delta : float, array_like, callable or control LTI
        δ4 [control unit per output unit] (linear).
    omega : array_like, optional
        Bound frequencies [rad/s] (default the template's; others are evaluated if the template can).
    phase_step : float or array_like
        Phase grid step [deg] (must divide 360 deg into at least 4 steps), or the grid's phases themselves
        [deg] (the toolbox's ``phs``: one turn, e.g. ``0:-5:-360`` or a grid finer near -180 deg).
    band : tuple of float, optional
        ``(lo, hi)`` [rad/s] where the specification applies (default: the range of ``omega``). It is recorded in
        :attr:`Bounds.spec` (where :func:`~mechrepro.qft.verification.verify` checks it); the bounds are
        computed only at the frequencies of ``omega`` inside it (as :func:`spec_bound`).
    name : str, optional
        Description (default :meth:`Spec.describe <mechrepro.qft.specs.Spec.describe>`).

    Returns
    -------
    Bounds
        Forbidden regions reaching ``+inf`` where ``1/|P_i|`` exceeds δ4 (the loop must be small enough there).

    Raises
    ------
    ValueError
        If ``tpl`` is not a non-empty :class:`~mechrepro.qft.plants.Templates`, ``omega`` is bad or cannot be
        evaluated, ``phase_step`` does not divide 360 deg, or ``band`` or ``delta`` is malformed.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), Table 1 (ptype 4), Fig. 13 (bottom).

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / (s + 1.0), {"k": [1.0]}, [10.0])
    >>> ph, lo, hi = control_effort_bound(tpl, 2.0).at(10.0)
    >>> bool(np.isinf(hi[360, 0]))   # large loops are forbidden: |G/(1+L)| -> 1/|P| = 10 > 2
    True
    """
    return _kind_bound("control_effort", tpl, delta, omega, phase_step, band, name)


def noise_bound(tpl: Templates, delta, *, omega=None, phase_step: float = 1.0, band=None,
                name: str | None = None) -> Bounds:
    """Sensor-noise (bandwidth) bounds: ``|L_i/(1+L_i)| <= δ6(ω)`` over a band (toolbox ptype 6).

    ``L/(1+L)`` is the transfer from sensor noise to the output; the weight is
    usually small at high frequency, so the bound limits the loop's bandwidth.
    (Noise to the control signal is :func:`control_effort_bound`.)

    Parameters
    ----------
    tpl : Templates
        The plant set.
    delta : float, array_like, callable or control LTI
        δ6 [-] (linear).
    omega : array_like, optional
        Bound frequencies [rad/s] (default the template's; others are evaluated if the template can).
    phase_step : float or array_like
        Phase grid step [deg] (must divide 360 deg into at least 4 steps), or the grid's phases themselves
        [deg] (the toolbox's ``phs``: one turn, e.g. ``0:-5:-360`` or a grid finer near -180 deg).
    band : tuple of float, optional
        ``(lo, hi)`` [rad/s] where the specification applies (default: the range of ``omega``). It is recorded in
        :attr:`Bounds.spec` (where :func:`~mechrepro.qft.verification.verify` checks it); the bounds are
        computed only at the frequencies of ``omega`` inside it (as :func:`spec_bound`).
    name : str, optional
        Description (default :meth:`Spec.describe <mechrepro.qft.specs.Spec.describe>`).

    Returns
    -------
    Bounds
        For δ6 < 1, forbidden regions reaching ``+inf`` (the loop must lie below them).

    Raises
    ------
    ValueError
        If ``tpl`` is not a non-empty :class:`~mechrepro.qft.plants.Templates`, ``omega`` is bad or cannot be
        evaluated, ``phase_step`` does not divide 360 deg, or ``band`` or ``delta`` is malformed.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), Table 1 (ptype 6).

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / s, {"k": [1.0]}, [10.0])
    >>> ph, lo, hi = noise_bound(tpl, 0.5 ** 0.5).at(10.0)
    >>> abs(float(lo[270, 0])) < 1e-9   # at -90 deg: |jm/(1+jm)| <= 0.707 means m <= 1 (0 dB)
    True
    """
    return _kind_bound("noise", tpl, delta, omega, phase_step, band, name)


# ----------------------------------------------------------------------------- tracking


def _auto_mags(r: np.ndarray, allowed_db: float, mag_step: float) -> np.ndarray:
    """Magnitude grid (dB of |L0|) outside which the tracking spread keeps its sign.

    With ``x_i = |L_i| = m r_i``: ``|dB|T_i| - dB x_i| <= 8.91 x_i`` for ``x_i <= 0.01``,
    so below ``m_lo = min(0.01, λ/400)/max r`` the spread is the template's own
    spread within ``0.045 λ``; ``|dB|T_i|| <= 8.91/x_i`` for ``x_i >= 100``, so above
    ``m_hi = max(100, 40/λ)/min r`` the spread is below ``0.45 λ`` (met).
    """
    lam = max(float(allowed_db), 1e-9)
    lo = db(min(1e-2, lam / 400.0) / r.max())
    hi = db(max(1e2, 40.0 / lam) / r.min())
    lo, hi = np.floor(lo / mag_step) * mag_step, np.ceil(hi / mag_step) * mag_step
    return np.arange(lo, hi + mag_step / 2, mag_step)


def tracking_bound(tpl: Templates, upper, lower, *, omega=None, phase_step: float = 1.0, band=None,
                   name: str | None = None, mag_range=None, mag_step: float = 1.0, tol_db: float = 1e-7) -> Bounds:
    """Tracking bounds: ``max_i |T_i|dB - min_i |T_i|dB <= |B_U|dB - |B_L|dB`` with ``T = L/(1+L)`` (ptype 7).

    Parameters
    ----------
    tpl : Templates
        The plant set.
    upper, lower : control LTI, callable or array_like
        The tracking models B_U, B_L (transfer functions, callables of ω [rad/s], or
        linear magnitudes per bound frequency); ``upper`` must exceed ``lower`` at every
        bound frequency. The prefilter (:func:`~mechrepro.qft.design.design_prefilter`)
        later places the band of ``|T_i|`` between them.
    omega : array_like, optional
        Bound frequencies [rad/s] (default the template's; others are evaluated if the template can).
    phase_step : float or array_like
        Phase grid step [deg] (must divide 360 deg into at least 4 steps), or the grid's phases themselves
        [deg] (the toolbox's ``phs``: one turn, e.g. ``0:-5:-360`` or a grid finer near -180 deg).
    band : tuple of float, optional
        ``(lo, hi)`` [rad/s] where the specification applies (default: the range of ``omega``); recorded in
        :attr:`Bounds.spec`, the bounds being computed only at the frequencies of ``omega`` inside it (as
        :func:`spec_bound`; per-frequency ``upper``/``lower`` arrays are cut alike).
    name : str, optional
        Description (default ``"tracking"``).
    mag_range : tuple of float, optional
        ``(lo_db, hi_db)`` search range of ``|L0|`` [dB]; default a range per frequency
        outside which the spread provably keeps its sign: below it the spread is the
        template's own within 4.5 % of the allowed one, above it the spread is under
        45 % of the allowed one.
    mag_step : float
        Grid step [dB]; a forbidden sliver thinner than this between two grid points can be missed.
    tol_db : float
        Bisection tolerance of the bound's edges [dB].

    Returns
    -------
    Bounds
        Typically open bounds at low frequency (the loop must be large enough for the spread to shrink).

    Raises
    ------
    ValueError
        If ``tpl`` is not a non-empty Templates, ``omega`` is bad, a tracking model is malformed, ``upper`` does
        not exceed ``lower`` at some bound frequency, ``mag_step`` or ``tol_db`` is not positive, ``mag_range``
        is not ``(lo, hi)`` with ``lo < hi``, or ``phase_step`` does not divide 360 deg.

    References
    ----------
    Horowitz (1993), ch. 4; Borghesani, Chait and Yaniv (2003), Table 1 (ptype 7) and Example 2.

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / s, {"k": [1.0, 10.0]}, [1.0], nominal={"k": 1.0})
    >>> ph, lo, hi = tracking_bound(tpl, 1.0, 0.5).at(1.0)   # a 20 dB gain spread must shrink to 6 dB
    >>> float(lo[90, 0]), round(float(hi[90, 0]), 3)   # open below: |L0| >= 0.566 (-4.949 dB) at -270 deg
    (-inf, -4.949)
    """
    tpl = _check_templates(tpl)
    omega, upper, lower = _in_band(tpl, omega, band, upper, lower)
    ws, t = _frequencies(tpl, omega)
    sp = Spec("tracking", (upper, lower), band=band, omega=ws)
    allowed = sp.allowed_spread_db(ws)
    if np.any(allowed <= 0):
        w = ws[np.argmax(allowed <= 0)]
        raise ValueError(f"upper must exceed lower at every tracking frequency: not at omega={w:g} rad/s")
    step = float(positive("mag_step", mag_step))
    tol = float(positive("tol_db", tol_db))
    if mag_range is not None:
        lo_m, hi_m = (float(x) for x in mag_range)
        if not (np.isfinite(lo_m) and np.isfinite(hi_m) and hi_m > lo_m):
            raise ValueError(f"mag_range must be (lo_db, hi_db) with lo < hi, got {mag_range!r}")
    phase = _phase_grid(phase_step)
    n_bisect = int(np.ceil(np.log2(step / tol))) + 1
    per_w, data = [], []
    for k in range(ws.size):
        R = t.P[k] / t.P[k, t.nominal_index]
        if not np.all(np.isfinite(R) & (R != 0)):
            raise ValueError(f"a plant's response relative to the nominal is {R[~np.isfinite(R) | (R == 0)][0]!r} at "
                             f"omega={ws[k]:g} rad/s (a pole or zero on the imaginary axis): the tracking bound is "
                             "not computed there; leave that frequency out")
        order = np.argsort(np.abs(R))  # largest and smallest first: an exceeded spread is found early
        inter = np.empty_like(order)
        inter[0::2], inter[1::2] = order[::-1][:(order.size + 1) // 2], order[:order.size // 2]
        r, th = np.ascontiguousarray(np.abs(R[inter])), np.ascontiguousarray(np.angle(R[inter]))
        mags = (np.arange(lo_m, hi_m + step / 2, step) if mag_range is not None
                else _auto_mags(r, allowed[k], step))
        lam2 = 10.0 ** (allowed[k] / 10.0)
        data.append((np.ascontiguousarray(np.stack([r, th])), mags, np.array([lam2, n_bisect], float)))
        per_w.append(_tracking_intervals(*data[-1], phase))
    return Bounds(omega=np.asarray(ws, float), phase=phase, forbidden=_stack(per_w, phase.size),
                  name=name or "tracking", spec=sp, exact=_exact_at(ws, lambda k, ph: _tracking_intervals(*data[k], ph)))


def _tracking_intervals(ratio, mags, settings, phase) -> np.ndarray:
    """Tracking forbidden intervals (n_phi, n_k, 2) [dB] at the phases [deg] (``kernels.tracking_intervals``)."""
    from . import kernels  # numba: imported on first use

    n_k = 8
    while True:
        out, count = kernels.tracking_intervals(ratio, np.ascontiguousarray(np.radians(phase)), mags, settings, n_k)
        if np.all(count >= 0):
            return out[:, :max(int(count.max()), 1)]
        n_k *= 4


# ----------------------------------------------------------------------------- generic, specs, combinations


def bound(tpl: Templates, spec: Callable, *, omega=None, phase_step: float = 1.0, mag_range=(-60.0, 100.0),
          mag_step: float = 1.0, tol_db: float = 1e-7, name: str = "custom") -> Bounds:
    """Bounds of a generic specification: ``spec(L, omega) <= 0`` must hold for the set of loops.

    Parameters
    ----------
    tpl : Templates
        The plant set.
    spec : callable
        ``spec(L, w)`` receives ``L = L0 P_i/P0`` of shape (..., n_p) (all plants at
        frequency ``w`` [rad/s] for a batch of nominal loops ``L0``) and returns a
        real margin of shape (...), positive where the specification is violated
        (a dB-like, continuous measure is best: it is root-found).
    omega : array_like, optional
        Bound frequencies [rad/s] (default the template's).
    phase_step : float or array_like
        Phase grid step [deg] (must divide 360 deg into at least 4 steps), or the grid's phases themselves
        [deg] (the toolbox's ``phs``: one turn, e.g. ``0:-5:-360`` or a grid finer near -180 deg).
    mag_range : tuple of float
        ``(lo_db, hi_db)`` magnitude grid of ``|L0|`` [dB]; nothing is found outside it.
    mag_step : float
        Grid step [dB]; forbidden slivers thinner than it between two grid points can be missed.
    tol_db : float
        Bisection tolerance [dB].
    name : str
        Description.

    Returns
    -------
    Bounds
        Forbidden intervals where ``spec > 0``, their edges located by bisection (``spec`` is not recorded:
        :attr:`Bounds.spec` is None).

    Raises
    ------
    ValueError
        If ``tpl`` is not a non-empty Templates, ``spec`` is not callable or returns the wrong shape,
        ``omega`` is bad, ``mag_range`` is not ``(lo, hi)`` with ``lo < hi``, ``mag_step`` or ``tol_db`` is not
        positive, or ``phase_step`` does not divide 360 deg.

    References
    ----------
    Horowitz (1993), *Quantitative Feedback Design Theory*, ch. 3-4 (bounds from templates and specifications).

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / (s + 1.0), {"k": [1.0]}, [1.0])
    >>> b = bound(tpl, lambda L, w: db(np.max(np.abs(L / (1 + L)), axis=-1)) - db(1.2))
    >>> float(b.at(1.0)[2][180, 0].round(4))   # the same M-circle as stability_bound
    15.563
    """
    tpl = _check_templates(tpl)
    if not callable(spec):
        raise ValueError("spec must be a callable spec(L, omega) returning the violation margin")
    ws, t = _frequencies(tpl, omega)
    phase = _phase_grid(phase_step)
    lo_m, hi_m = (float(x) for x in mag_range)
    if not (np.isfinite(lo_m) and np.isfinite(hi_m) and hi_m > lo_m):
        raise ValueError(f"mag_range must be (lo_db, hi_db) with lo < hi, got {mag_range!r}")
    step = float(positive("mag_step", mag_step))
    tol = float(positive("tol_db", tol_db))
    mags = np.arange(lo_m, hi_m + step / 2, step)
    ratio = t.ratio()
    n_bisect = int(np.ceil(np.log2(step / tol))) + 1
    per_w = [_generic_intervals(spec, ratio[k], float(w), phase, mags, n_bisect) for k, w in enumerate(ws)]
    return Bounds(omega=np.asarray(ws, float), phase=phase, forbidden=_stack(per_w, phase.size), name=name,
                  exact=_exact_at(ws, lambda k, ph: _generic_intervals(spec, ratio[k], float(ws[k]), ph, mags,
                                                                      n_bisect)))


def _generic_intervals(spec, R, w, phase, mags, n_bisect) -> np.ndarray:
    """Forbidden intervals (n_phi, n_k, 2) [dB] of ``spec(L, w) > 0`` at the phases [deg]: grid and bisection."""
    e = np.exp(1j * np.radians(phase))
    chunk = max(1, int(4_000_000 // (mags.size * R.size)))
    g = np.empty((phase.size, mags.size))
    for a in range(0, phase.size, chunk):
        L0 = e[a:a + chunk, None] * 10.0 ** (mags[None, :] / 20.0)
        value = np.asarray(spec(L0[..., None] * R, w), float)
        if value.shape != L0.shape:
            raise ValueError("spec must return a real margin of shape L.shape[:-1]")
        if np.any(np.isnan(value)):  # a NaN would silently count as met: refuse it
            raise ValueError(f"spec returned NaN at omega={w:g} rad/s (is a plant's response infinite there?): "
                             "the bound cannot be computed")
        g[a:a + chunk] = value
    pos = g > 0
    rows, cols = np.nonzero(pos[:, 1:] != pos[:, :-1])
    a_db, b_db = mags[cols].copy(), mags[cols + 1].copy()
    sa = pos[rows, cols]
    ee = e[rows]
    for _ in range(n_bisect):
        mid = 0.5 * (a_db + b_db)
        same = (spec((ee * 10.0 ** (mid / 20.0))[:, None] * R, w) > 0) == sa
        a_db = np.where(same, mid, a_db)
        b_db = np.where(same, b_db, mid)
    x = 0.5 * (a_db + b_db)
    start_r = np.r_[np.flatnonzero(pos[:, 0]), rows[~sa]]
    start_v = np.r_[np.full(int(pos[:, 0].sum()), -np.inf), x[~sa]]
    end_r = np.r_[rows[sa], np.flatnonzero(pos[:, -1])]
    end_v = np.r_[x[sa], np.full(int(pos[:, -1].sum()), np.inf)]
    o_s, o_e = np.lexsort((start_v, start_r)), np.lexsort((end_v, end_r))
    return _merge(start_r[o_s], start_v[o_s], end_v[o_e], phase.size)


def spec_bound(tpl: Templates, spec: Spec, *, omega=None, phase_step: float = 1.0, **kw) -> Bounds:
    """The bounds of one :class:`~mechrepro.qft.specs.Spec` at the bound frequencies inside its band.

    Parameters
    ----------
    tpl : Templates
        The plant set.
    spec : Spec
        The specification (its ``omega`` array weights are interpolated to the bound frequencies).
    omega : array_like, optional
        Candidate frequencies [rad/s] (default the template's); those outside the spec's band are dropped.
    phase_step : float or array_like
        Phase grid step [deg], or the grid's phases (one turn, any spacing).
    **kw : dict
        ``mag_range``, ``mag_step``, ``tol_db`` for tracking (see :func:`tracking_bound`) and for a spec with
        disk uncertainty (its ``radius``: the exact worst case over each disk, edges root-found on a grid of
        ``|L0|``, default -100..160 dB in steps of 0.5 dB); accepted and not needed for the other kinds (their
        bounds are exact); any other name is refused.

    Returns
    -------
    Bounds
        With :attr:`Bounds.spec` set to ``spec``.

    Raises
    ------
    ValueError
        If ``spec`` is not a Spec, ``tpl`` is not a non-empty Templates, ``omega`` is bad, no candidate
        frequency lies in the spec's band, or as the bound function of its kind.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, Table 1 and ch. 6 (``sisobnds``).

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / (s * (s + 1)), {"k": [1.0, 10.0]}, [0.1, 1.0, 10.0])
    >>> spec_bound(tpl, Spec("sensitivity", 0.3, band=(0.0, 1.0))).omega.tolist()
    [0.1, 1.0]
    """
    if not isinstance(spec, Spec):
        raise ValueError(f"spec must be a qft.Spec, got {type(spec).__name__}")
    unknown = sorted(set(kw) - {"mag_range", "mag_step", "tol_db"})
    if unknown:
        raise ValueError(f"unknown option(s) {', '.join(unknown)}: spec_bound takes mag_range, mag_step and tol_db")
    tpl = _check_templates(tpl)
    ws = tpl.omega if omega is None else check_omega(omega)
    ws = ws[spec.applies(ws)]
    if ws.size == 0:
        raise ValueError(f"no bound frequency lies in the band {spec.frequency_range} of the {spec.kind} spec")
    if spec.kind == "tracking":
        upper, lower = spec.weight
        if spec.omega is not None:
            upper = 10.0 ** (spec.limits(ws)[1] / 20.0)
            lower = 10.0 ** (spec.limits(ws)[0] / 20.0)
        b = tracking_bound(tpl, upper, lower, omega=ws, phase_step=phase_step, band=spec.frequency_range, **kw)
        return Bounds(b.omega, b.phase, b.forbidden, b.name, spec, exact=b.exact)
    _, t = _frequencies(tpl, ws)
    if spec.radius is not None:
        return _disk_bound(t, spec, ws, phase_step, **kw)
    if spec.kind == "general":
        return lft_bound(t, spec.coefficients, None, omega=ws, phase_step=phase_step, name=spec.describe(),
                         spec=spec)
    return lft_bound(t, _fraction_coefficients(t, spec.kind, ws), None, omega=ws, phase_step=phase_step,
                     name=spec.describe(), spec=spec)


def _disk_bound(t: Templates, spec: Spec, ws, phase_step, mag_range=(-100.0, 160.0), mag_step=0.5,
                tol_db=1e-7) -> Bounds:
    """Bounds of a spec with disk uncertainty: the exact worst case over each disk (``disk_worst``), its edges
    root-found over a magnitude grid of ``|L0|`` (:func:`bound`)."""
    N, D = t.fraction(ws)
    P0 = t.P[:, t.nominal_index]
    r = radius_values(spec.radius, ws, t.n_plants)
    limit = spec.plant_limits_db(ws, t.n_plants)
    rows = {float(w): k for k, w in enumerate(ws)}

    def margin(L, w):
        k = rows[float(w)]
        G = L[..., t.nominal_index:t.nominal_index + 1] / P0[k]  # G = L0/P0, the same for every plant
        worst = disk_worst(spec.kind, N[k], D[k], G, np.ones_like(G), r[k])
        with np.errstate(divide="ignore"):
            return np.max(db(worst) - limit[k], axis=-1)

    b = bound(t, margin, omega=ws, phase_step=phase_step, mag_range=(-100.0, 160.0) if mag_range is None
              else mag_range, mag_step=mag_step, tol_db=tol_db, name=spec.describe())
    return Bounds(b.omega, b.phase, b.forbidden, b.name, spec, exact=b.exact)


def intersect(*bounds: Bounds) -> Bounds:
    """The combined (most restrictive) bounds: per frequency, the union of all forbidden intervals.

    Parameters
    ----------
    *bounds : Bounds
        Bounds on the same phase grid (same ``phase_step``).

    Returns
    -------
    Bounds
        At the union of the inputs' frequencies; :attr:`Bounds.parts` holds the
        inputs (flattened), so a design can still tell which specification each came from.

    Raises
    ------
    ValueError
        If no bounds are given, one is not a Bounds, or their phase grids differ.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 3 and 6 (grouping and intersecting the
    bounds of several specifications before loop shaping).

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / (s * (s + 1)), {"k": [1.0, 10.0]}, [0.1, 1.0])
    >>> both = intersect(stability_bound(tpl, 1.2), sensitivity_bound(tpl, 0.3, omega=[0.1]))
    >>> both.omega.tolist(), len(both.parts)
    ([0.1, 1.0], 2)
    """
    if not bounds or not all(isinstance(b, Bounds) for b in bounds):
        raise ValueError("intersect needs one or more Bounds")
    phase = bounds[0].phase
    for b in bounds[1:]:
        if b.phase.shape != phase.shape or not np.allclose(b.phase, phase):
            raise ValueError("bounds to intersect must have the same phase grid (phase_step or the same phases)")
    parts = tuple(p for b in bounds for p in (b.parts or (b,)))
    ws = np.unique(np.concatenate([b.omega for b in bounds]))
    per_w = []
    for w in ws:
        chunks = [b.forbidden[np.isclose(b.omega, w, rtol=1e-9, atol=0)][0] for b in bounds
                  if np.any(np.isclose(b.omega, w, rtol=1e-9, atol=0))]
        allint = np.concatenate(chunks, axis=1)  # (n_phi, K, 2)
        rows = np.broadcast_to(np.arange(phase.size)[:, None], allint.shape[:2])
        keep = ~np.isnan(allint[..., 0])
        per_w.append(_merge(rows[keep], allint[..., 0][keep], allint[..., 1][keep], phase.size))
    return Bounds(omega=ws, phase=phase, forbidden=_stack(per_w, phase.size),
                  name=" & ".join(b.name for b in bounds), parts=parts)


def compute_bounds(tpl: Templates, specs: Sequence[Spec], *, phase_step: float = 1.0, **kw) -> Bounds:
    """The intersection of the bounds of several specifications at the template frequencies.

    Parameters
    ----------
    tpl : Templates
        The plant set (its frequencies are the candidate bound frequencies).
    specs : sequence of Spec
        The specifications; each gets bounds at the template frequencies inside its band.
    phase_step : float or array_like
        Phase grid step [deg], or the grid's phases (one turn, any spacing).
    **kw : dict
        Passed to :func:`spec_bound` (tracking grid options: ``mag_range``, ``mag_step``, ``tol_db``).

    Returns
    -------
    Bounds
        :func:`intersect` of the specs' bounds.

    Raises
    ------
    ValueError
        If ``specs`` is empty, or as :func:`spec_bound` for one of them.

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / (s * (s + 1)), {"k": [1.0, 10.0]}, [0.1, 1.0, 10.0])
    >>> b = compute_bounds(tpl, [Spec("stability", 1.2), Spec("sensitivity", 0.3, band=(0, 1))])
    >>> [p.spec.kind for p in b.parts], [p.omega.size for p in b.parts]
    (['stability', 'sensitivity'], [3, 2])
    """
    specs = list(specs)
    if not specs:
        raise ValueError("compute_bounds needs at least one Spec")
    return intersect(*(spec_bound(tpl, sp, phase_step=phase_step, **kw) for sp in specs))


# ----------------------------------------------------------------------------- loop checks


def bound_violation(bounds: Bounds, loop, *, grid: bool = False) -> np.ndarray:
    """dB by which the nominal loop violates the bounds at each bound frequency (<= 0: met).

    Each specification's bound is evaluated at the loop's own phase (:meth:`Bounds.exact_violation`), so the
    result does not depend on the phase grid the bounds were drawn on; ``grid=True`` reads the bounds off
    their grid instead (the larger of the two neighbouring grid phases, :meth:`Bounds.violation`), which shows
    what a coarse grid does on its own.

    Parameters
    ----------
    bounds : Bounds
        The bounds.
    loop : control LTI, callable or array_like
        The nominal loop ``L0`` as a transfer function, a callable of ω [rad/s]
        returning complex values, or a complex array with one value per bound frequency.
    grid : bool
        Read the bounds off their phase grid (conservatively) instead of at the loop's exact phase.

    Returns
    -------
    numpy.ndarray
        (n_w,) violation [dB] (see :meth:`Bounds.violation`).

    Raises
    ------
    ValueError
        If ``bounds`` is not a Bounds, or ``loop`` does not give one finite value per bound frequency.

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / (s + 1.0), {"k": [1.0]}, [1.0])
    >>> b = stability_bound(tpl, 1.2)
    >>> bool(bound_violation(b, [-1.0 + 0j])[0] > 0), bool(bound_violation(b, [0.1 + 0j])[0] <= 0)
    (True, True)
    """
    if not isinstance(bounds, Bounds):
        raise ValueError(f"bounds must be a Bounds, got {type(bounds).__name__}")
    if isinstance(loop, control.LTI):
        L = freqresp(loop, bounds.omega)
    elif callable(loop):
        L = np.asarray(loop(bounds.omega), complex)
    else:
        L = np.asarray(loop, complex)
    if L.shape != bounds.omega.shape:
        raise ValueError(f"loop must give one value per bound frequency ({bounds.omega.size}), got shape {L.shape}")
    if not np.all(np.isfinite(L)):
        raise ValueError("loop values must be finite")
    ph, mag = nichols_coordinates(L, unwrap=False)
    return bounds.violation(ph, mag) if grid else bounds.exact_violation(ph, mag)


def meets_bounds(bounds: Bounds, loop, tol_db: float = 0.0) -> bool:
    """True if the nominal loop violates no bound by more than ``tol_db`` [dB] at any bound frequency.

    Parameters
    ----------
    bounds : Bounds
        The bounds.
    loop : control LTI, callable or array_like
        As in :func:`bound_violation`.
    tol_db : float
        Tolerance [dB].

    Returns
    -------
    bool
        Whether every entry of :func:`bound_violation` is at most ``tol_db``.

    Raises
    ------
    ValueError
        As :func:`bound_violation`.

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / (s + 1.0), {"k": [1.0]}, [1.0])
    >>> meets_bounds(stability_bound(tpl, 1.2), [0.1 + 0j])
    True
    """
    return bool(np.all(bound_violation(bounds, loop) <= tol_db))
