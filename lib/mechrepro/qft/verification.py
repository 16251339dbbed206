"""Verification of a QFT design: every specification on every plant, at every frequency and in time.

:func:`verify` is the analysis step of a QFT design (the toolbox's ``chksiso``):
the bounds were computed at a few frequencies, so the closed loops of all
plants are checked here on a dense frequency grid, with each plant's worst
frequency located by successive refinement (so that a peak between grid points
is not missed), and in the time domain. It relies on no bound: it evaluates
the closed-loop functions from the plant, controller and prefilter responses
(``S = 1/(1 + P G)`` from the factors, never from a multiplied-out closed-loop
polynomial), checks closed-loop stability from the eigenvalues of a state-space
realisation of each loop, and simulates step responses in state space.

References
----------
C. Borghesani, Y. Chait, O. Yaniv (2003), *QFT Frequency Domain Control Design
Toolbox, User's Guide*, Terasoft, ch. 3 "Analysis" (``chksiso``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import control
import numpy as np
from scipy import linalg

from ..validation import nonnegative, positive
from .frequency import check_omega, db, freqresp, tf_coefficients
from .plants import Templates, _horner, _horner_parts, _padded_coefficients, measured_frequencies
from .specs import Spec, _closed_loop_fraction, disk_worst, radius_values

__all__ = ["Verification", "critical_frequencies", "verify"]


@dataclass(frozen=True, eq=False)
class Verification:
    """Result of :func:`verify`: per specification and plant the worst violation, where it is, and stability.

    Built by :func:`verify`; the constructor does not check its arguments.

    Parameters
    ----------
    violations : dict
        Specification name -> (n_p,) worst violation of each plant: [dB] for
        frequency-domain specs, [output units] for the step envelope, [%] for
        overshoot, [s] for settling time; <= the tolerance means met.
    worst_at : dict
        Specification name -> (n_p,) where each plant's worst violation is:
        frequency [rad/s] for frequency-domain specs, time [s] for the time-domain checks.
    stable : numpy.ndarray
        (n_p,) closed-loop stability of each plant (state-space eigenvalues).
    tolerances : dict
        Specification name -> tolerance (in the unit of its violation; [dB] for frequency-domain specs).
    curves : dict
        Specification name -> ``(omega, worst_db, hi_db, lo_db, best_db)``: on the check grid [rad/s] the largest
        (and, for tracking, the smallest) closed-loop magnitude over the plants and the limits [dB].
    margins : numpy.ndarray or None
        (n_p, 2) gain margin [dB] and phase margin [deg] of each plant's loop, over all its crossovers
        (``control.stability_margins(..., returnall=True)``: the smallest gain change, up or down, and the
        smallest phase distance to -180 deg that would destabilise).
    responses : tuple or None
        ``(t, y)`` step responses of ``F T_i`` with ``y`` of shape (n_p, n_t), when time checks were made.
    specs : dict
        Specification name -> the :class:`~mechrepro.qft.specs.Spec` checked under that name.
    stability_checked : bool
        False for measured (FRD) plants, which have no model to check closed-loop stability with: then
        :attr:`stable` is all True by convention, the specifications were checked at the measured
        frequencies only, and :attr:`verdict` says that stability was not analysed (check it on the
        Nichols chart, as the toolbox's manual advises).
    problems : tuple of str
        Values that could not be computed, each saying which specification, plant and frequency (a closed
        loop that is not a number or infinite there); any problem fails the verification.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 3 "Analysis" (``chksiso``).

    Examples
    --------
    >>> v = Verification(violations={"stability |T| (dB)": np.array([-1.0, 0.5])}, worst_at={
    ...     "stability |T| (dB)": np.array([2.0, 3.0])}, stable=np.array([True, True]),
    ...     tolerances={"stability |T| (dB)": 0.01})
    >>> v.passed, v.plant_passed().tolist(), v.worst("stability |T| (dB)")
    (False, [True, False], (0.5, 1, 3.0))
    """

    violations: dict
    worst_at: dict
    stable: np.ndarray
    tolerances: dict
    curves: dict = field(default_factory=dict)
    margins: np.ndarray | None = None
    responses: tuple | None = None
    specs: dict = field(default_factory=dict)
    problems: tuple = ()
    stability_checked: bool = True

    @property
    def passed(self) -> bool:
        """True if every plant is stable and meets every specification within its tolerance, with no problem."""
        return bool(np.all(self.plant_passed())) and not self.problems

    @property
    def verdict(self) -> str:
        """``PASSED`` or ``FAILED`` with the tolerance it was judged by: ``'PASSED (all ... within 0.01 dB)'``."""
        tols = sorted({v for k, v in self.tolerances.items() if not k.startswith(("step", "overshoot", "settling"))})
        within = f" within {', '.join(f'{x:g}' for x in tols)} dB" if tols else ""
        caveat = "" if self.stability_checked else "; closed-loop stability not analysed (measured plants)"
        if self.passed:
            return f"PASSED (all specifications met{within}{caveat})"
        return f"FAILED (not all specifications met{within}{caveat})"

    def plant_passed(self) -> np.ndarray:
        """(n_p,) True where a plant is stable and meets every specification.

        Returns
        -------
        numpy.ndarray
            (n_p,) booleans: stable and every violation <= its tolerance (0 when none is recorded).
        """
        ok = self.stable.copy()
        for k, v in self.violations.items():
            ok &= v <= self.tolerances.get(k, 0.0)
        return ok

    def worst(self, name: str) -> tuple[float, int, float]:
        """The worst plant for one specification.

        Parameters
        ----------
        name : str
            A key of :attr:`violations` (e.g. ``"stability |T| (dB)"``).

        Returns
        -------
        violation : float
            [dB] (or [output units], [%], [s] for the time-domain checks); <= tolerance: met.
        plant : int
            Index of the plant (the first of equal worst ones).
        where : float
            Its worst frequency [rad/s] or time [s].

        Raises
        ------
        ValueError
            If no specification of that name was checked.
        """
        if name not in self.violations:
            raise ValueError(f"no specification {name!r} was checked; checked: {sorted(self.violations)}")
        v = self.violations[name]
        i = int(np.argmax(v))
        return float(v[i]), i, float(self.worst_at[name][i])

    def table(self):
        """pandas DataFrame: one row per plant, the worst violation of each spec, stability and pass.

        Returns
        -------
        pandas.DataFrame
            Index ``plant``; columns ``stable``, one per specification (its worst violation), the margins
            ``gain margin (dB)`` and ``phase margin (deg)`` when computed, and ``passed``.

        Examples
        --------
        >>> v = Verification(violations={"noise |T| (dB)": np.array([-2.0])}, worst_at={"noise |T| (dB)":
        ...     np.array([5.0])}, stable=np.array([True]), tolerances={"noise |T| (dB)": 0.0})
        >>> v.table().columns.tolist()
        ['stable', 'noise |T| (dB)', 'passed']
        """
        import pandas as pd

        df = pd.DataFrame({"stable": self.stable, **self.violations})
        if self.margins is not None:
            df["gain margin (dB)"], df["phase margin (deg)"] = self.margins[:, 0], self.margins[:, 1]
        df["passed"] = self.plant_passed()
        df.index.name = "plant"
        return df

    def summary(self) -> str:
        """A readable report: verdict, stability, and per spec the worst plant and where.

        Returns
        -------
        str
            Lines: ``PASSED``/``FAILED``, the count of stable plants, per specification the worst violation,
            its plant, frequency [rad/s] or time [s] and tolerance, and the smallest margins [dB], [deg].

        Examples
        --------
        >>> v = Verification(violations={"noise |T| (dB)": np.array([-2.0])}, worst_at={"noise |T| (dB)":
        ...     np.array([5.0])}, stable=np.array([True]), tolerances={"noise |T| (dB)": 0.0})
        >>> print(v.summary())
        QFT verification: PASSED (all specifications met within 0 dB)
          closed-loop stable plants: 1/1
          noise |T| (dB)                 worst   -2.0000 (plant 0 at 5 rad/s), tolerance 0
        """
        lines = [f"QFT verification: {self.verdict}",
                 f"  closed-loop stable plants: {int(self.stable.sum())}/{self.stable.size}" if self.stability_checked
                 else "  closed-loop stability: not analysed (measured plants: count crossings on the Nichols chart)"]
        for k in self.violations:
            v, i, where = self.worst(k)
            unit = "s" if k.startswith(("step", "overshoot", "settling")) else "rad/s"
            at = f" at {where:.4g} {unit}" if np.isfinite(where) else ""
            lines.append(f"  {k:<30s} worst {v:9.4f} (plant {i}{at}), tolerance {self.tolerances.get(k, 0.0):g}")
        lines += [f"  problem: {p}" for p in self.problems]
        if self.margins is not None:
            lines.append(f"  smallest gain margin {np.min(self.margins[:, 0]):.2f} dB, "
                         f"smallest phase margin {np.min(self.margins[:, 1]):.2f} deg")
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.summary()


# ----------------------------------------------------------------------------- plants


@dataclass(frozen=True, eq=False)
class _Plants:
    respond: object  # omega -> (n_w, n_p) complex, delay included
    rational: list   # transfer functions for stability (delay as Padé); None for measured plants
    n: int
    fraction: object  # omega -> (N, D), each (n_w, n_p), P = N/D, delay in N
    measured: np.ndarray | None = None  # the frequencies of measured (FRD) plants, where alone they are known


def _plants(plants, delay, pade_order) -> _Plants:
    if isinstance(plants, Templates):
        if delay is not None:
            raise ValueError("give the delay to qft.templates / qft.plant_set, not to verify, for a Templates")
        rational = plants.rational_plants(pade_order)
        measured = measured_frequencies(plants.systems or ())
        if measured.size:
            return _Plants(plants.response, None, plants.n_plants, plants.fraction, measured)
        if rational is None:
            raise ValueError("verify needs the plants as transfer functions to check closed-loop stability: build "
                             "the template from a plant callable that works with s = control.tf('s') or use plant_set")
        return _Plants(plants.response, rational, plants.n_plants, plants.fraction)
    tfs = list(plants) if plants is not None else []
    if not tfs:
        raise ValueError("plants has 0 plants: pass a Templates or a non-empty list of transfer functions")
    for t in tfs:
        tf_coefficients(t)
    d = np.zeros(len(tfs)) if delay is None else np.broadcast_to(nonnegative("delay", delay), (len(tfs),))
    rational = []
    for g, tau in zip(tfs, d, strict=True):
        g = g if isinstance(g, control.TransferFunction) else control.tf(g)
        rational.append(g * control.tf(*control.pade(float(tau), int(pade_order))) if tau > 0 else g)

    coefficients = _padded_coefficients(tfs)  # transfer functions: all evaluated in one batch, same values

    def respond(w):
        P = (_horner(*coefficients, 1j * np.asarray(w, float)) if coefficients is not None
             else np.column_stack([freqresp(g, w) for g in tfs]))
        return P * np.exp(-1j * np.asarray(w)[:, None] * d[None, :]) if np.any(d > 0) else P

    parts = coefficients if coefficients is not None else _padded_coefficients(
        [g if isinstance(g, control.TransferFunction) else control.tf(g) for g in tfs])

    def fraction(w):
        N, D = _horner_parts(*parts, 1j * np.asarray(w, float))
        return (N * np.exp(-1j * np.asarray(w)[:, None] * d[None, :]), D) if np.any(d > 0) else (N, D)

    return _Plants(respond, rational, len(tfs), fraction)


def _system_parts(sys, w) -> tuple[np.ndarray, np.ndarray]:
    """Numerator and denominator values (n_w,) of a SISO system at s = jω, scaled alike (see ``_horner_parts``)."""
    num, den = tf_coefficients(sys)
    N, D = _horner_parts(num[None, :], den[None, :], 1j * np.asarray(w, float))
    return N[:, 0], D[:, 0]


def critical_frequencies(systems: Sequence, *, max_damping: float = 0.7, neighbours: bool = True,
                         real: bool = True, spacing: float = 0.0) -> np.ndarray:
    """Natural frequencies [rad/s] of the lightly damped poles and zeros of some systems, with neighbours.

    A lightly damped pair ``ω_n, ζ`` makes a peak of width about ``2ζω_n``; the
    frequencies ``ω_n (1 + ζ)^k`` for ``k = -2..2`` are returned for each pair with
    ``ζ < max_damping`` (only ``ω_n`` without ``neighbours``), and ``|p|`` for every
    other nonzero pole and zero (with ``real``), so a frequency grid that includes
    them cannot step over a resonance.

    Parameters
    ----------
    systems : sequence of control LTI
        SISO systems.
    max_damping : float
        Damping ratio [-] below which a complex pair gets its neighbourhood sampled.
    neighbours : bool
        Include ``ω_n (1 + ζ)^{±1}`` and ``ω_n (1 + ζ)^{±2}``.
    real : bool
        Include the magnitudes of the other poles and zeros.
    spacing : float
        Merge frequencies closer than this relative spacing [-] (0: only exact duplicates).

    Returns
    -------
    numpy.ndarray
        Sorted unique positive frequencies [rad/s].

    Raises
    ------
    ValueError
        If a system is not a SISO continuous-time transfer function or state-space system.

    Examples
    --------
    >>> s = control.tf("s")
    >>> critical_frequencies([1 / (s**2 + 0.02 * s + 1)]).round(3).tolist()
    [0.98, 0.99, 1.0, 1.01, 1.02]
    """
    out = []
    for g in systems:
        num, den = tf_coefficients(g)
        for c in (num, den):
            c = np.trim_zeros(np.asarray(c, float), "f")
            if c.size < 2:
                continue
            r = np.roots(c)
            r = r[np.abs(r) > 0]
            wn = np.abs(r)
            zeta = -r.real / wn
            for w, z, im in zip(wn, zeta, r.imag, strict=True):
                if abs(im) > 0 and abs(z) < max_damping:
                    out.extend(w * (1 + max(abs(z), 1e-6)) ** np.arange(-2, 3) if neighbours else [w])
                elif real:
                    out.append(w)
    w = np.asarray(out, float)
    w = np.unique(w[np.isfinite(w) & (w > 0)])
    if spacing > 0 and w.size > 1:
        keep = [w[0]]
        for x in w[1:]:
            if x > keep[-1] * (1 + spacing):
                keep.append(x)
        w = np.asarray(keep)
    return w


# ----------------------------------------------------------------------------- checks


def _legacy_specs(stability, sensitivity, sensitivity_range, upper, lower, tracking_range, extra) -> list[Spec]:
    specs = []
    if stability is not None:
        specs.append(Spec("stability", stability))
    if sensitivity is not None:
        specs.append(Spec("sensitivity", sensitivity, band=sensitivity_range))
    if (upper is None) != (lower is None):
        raise ValueError("upper and lower tracking models must be given together")
    if upper is not None:
        specs.append(Spec("tracking", (upper, lower), band=tracking_range))
    for kind, (weight, rng) in extra.items():
        if weight is not None:
            specs.append(Spec(kind, weight, band=rng))
    return specs


def _spec_grid(spec: Spec, omega, lo_ref, hi_ref, critical, per_decade) -> np.ndarray:
    if omega is not None:
        w = omega[spec.applies(omega)]
        if w.size == 0:
            raise ValueError(f"the {spec.kind} spec's band {spec.frequency_range} contains no frequency of omega")
        return w
    lo, hi = spec.frequency_range
    a = lo if lo > 0 else lo_ref / 100.0
    b = hi if np.isfinite(hi) else hi_ref * 100.0
    n = max(int(np.ceil(np.log10(b / a) * per_decade)) + 1, 50) if b > a else 1
    w = np.geomspace(a, b, n) if b > a else np.array([a])
    c = critical[(critical >= a) & (critical <= b)]
    return np.unique(np.concatenate([w, c]))


def _general_closed_loop(sp: Spec, P: np.ndarray, G: np.ndarray, w: np.ndarray) -> np.ndarray:
    """``(A + B G)/(C + D G)`` (n_w, n_p) of a general spec, its coefficients evaluated frequency by frequency."""
    out = np.empty(P.shape, complex)
    with np.errstate(all="ignore"):
        if getattr(sp.coefficients, "vectorised", False):  # coefficients(P (n_w, n_p), omega (n_w,)) at once
            A, B, C, D = (np.broadcast_to(np.asarray(c, complex), P.shape) for c in sp.coefficients(P, w))
            return (A + B * G[:, None]) / (C + D * G[:, None])
        for k, wk in enumerate(w):
            A, B, C, D = (np.broadcast_to(np.asarray(c, complex), P.shape[1:]) for c in sp.coefficients(P[k], float(wk)))
            out[k] = (A + B * G[k]) / (C + D * G[k])
    return out


def _not_finite(name, evaluate, best, at) -> list[str]:
    """Messages for the plants whose worst value of a spec is not finite (a NaN or an infinite closed loop)."""
    out = []
    for i in np.flatnonzero(~np.isfinite(best) & ~(best < 0)):
        v = evaluate(np.array([at[i]]))[0][0, i]
        what = "not a number" if np.isnan(v) else "infinite"
        out.append(f"{name}: the closed loop of plant {i} is {what} at {at[i]:.6g} rad/s")
    return out


def _refine(evaluate, w, V, lo, hi, levels: int = 4, points: int = 17):
    """Per-plant maximum of V over [lo, hi], zooming in on each plant's worst grid frequency (NaN counts as +inf:
    a value that cannot be computed is the worst, never skipped)."""
    V = np.where(np.isnan(V), np.inf, V)
    best = V.max(axis=0)
    at = w[V.argmax(axis=0)]
    lw = np.log10(w)
    h = np.max(np.diff(lw)) if w.size > 1 else 0.0
    if h == 0.0:
        return best, at
    offsets = np.linspace(-1.0, 1.0, points)
    for _ in range(levels):
        centres = np.unique(np.round(np.log10(at), 10))
        pts = 10.0 ** (centres[:, None] + h * offsets[None, :]).ravel()
        pts = np.unique(pts[(pts >= lo) & (pts <= hi)])
        if pts.size == 0:
            break
        Vf = evaluate(pts)
        Vf = np.where(np.isnan(Vf), np.inf, Vf)
        k = Vf.argmax(axis=0)
        better = Vf[k, np.arange(Vf.shape[1])] > best
        best = np.where(better, Vf[k, np.arange(Vf.shape[1])], best)
        at = np.where(better, pts[k], at)
        h = 2.0 * h / (points - 1)
    return best, at


def _step_responses(systems, t: np.ndarray) -> np.ndarray:
    """Unit-step responses (n_sys, n_t) of SISO continuous-time state-space systems at the times ``t`` (s).

    python-control's algorithm (``control.step_response`` through ``forced_response``: the input held
    linear between samples, each system discretised by its own matrix exponential), with the recursion
    over time run for all systems of a state dimension at once instead of one system at a time.
    Systems it does not cover (no states, discrete time, unequal time steps) go to ``control.step_response``.
    """
    n_t = t.size
    dt = (t[-1] - t[0]) / (n_t - 1)
    out = np.empty((len(systems), n_t))
    groups: dict = {}
    for k, g in enumerate(systems):
        simple = (isinstance(g, control.StateSpace) and g.issiso() and g.isctime(strict=True) and g.nstates > 0
                  and np.allclose(np.diff(t), dt))
        groups.setdefault(g.nstates if simple else None, []).append(k)
    for k in groups.pop(None, []):
        out[k] = np.ravel(control.step_response(systems[k], T=t).outputs)
    for n, idx in groups.items():
        Ad, B0, B1, C, D = [], [], [], [], []
        for k in idx:
            A, B = np.asarray(systems[k].A), np.asarray(systems[k].B)
            M = np.block([[A * dt, B * dt, np.zeros((n, 1))], [np.zeros((1, n + 1)), np.identity(1)],
                          [np.zeros((1, n + 2))]])
            expM = linalg.expm(M)
            Ad.append(expM[:n, :n])
            B1.append(expM[:n, n + 1:])
            B0.append(expM[:n, n:n + 1] - expM[:n, n + 1:])
            C.append(np.asarray(systems[k].C))
            D.append(np.asarray(systems[k].D))
        Ad, B0, B1, C, D = (np.array(x) for x in (Ad, B0, B1, C, D))
        X = np.zeros((len(idx), n, n_t))
        x = np.zeros((len(idx), n, 1))
        for i in range(1, n_t):  # x_i = Ad x_{i-1} + Bd0 u_{i-1} + Bd1 u_i with u = 1
            x = Ad @ x + B0 + B1
            X[:, :, i] = x[:, :, 0]
        out[idx] = (C @ X + D)[:, 0, :]
    return out


def _margins(L) -> tuple[float, float]:
    """Gain margin (dB) and phase margin (deg) of a loop over all its crossovers (``control.stability_margins``):
    the smallest ``|20 log10 gm|`` over the phase crossovers (a gain increase or decrease that destabilises) and the
    smallest distance of the phase to -180 deg (mod 360) over the gain crossovers; inf where there is none."""
    gm, pm, *_ = control.stability_margins(L, returnall=True)
    gm, pm = np.atleast_1d(np.asarray(gm, float)), np.atleast_1d(np.asarray(pm, float))
    gm, pm = gm[np.isfinite(gm) & (gm > 0)], pm[np.isfinite(pm)]
    g = float(np.min(np.abs(20 * np.log10(gm)))) if gm.size else np.inf
    p = float(np.min(np.abs(np.mod(pm + 180.0, 360.0) - 180.0))) if pm.size else np.inf
    return g, p


def verify(plants, G, F=None, *, specs: Sequence[Spec] | None = None, stability=None, sensitivity=None,
           sensitivity_range=None, upper=None, lower=None, tracking_range=None, input_disturbance=None,
           input_disturbance_range=None, control_effort=None, control_effort_range=None, noise=None, noise_range=None,
           omega=None, t=None, step_tolerance: float = 0.02, overshoot_max: float | None = None,
           settling_time_max: float | None = None, tol_db: float = 0.01, tracking: str = "band", delay=None,
           pade_order: int = 8, points_per_decade: int = 100, margins: bool = True) -> Verification:
    """Check every specification on every plant, on a dense frequency grid and in time.

    Parameters
    ----------
    plants : Templates or sequence of control LTI
        The plant set: a :class:`~mechrepro.qft.plants.Templates` (its exact
        responses, delay included, and its transfer functions for stability) or
        a list of SISO transfer functions.
    G : control LTI
        The controller.
    F : control LTI, optional
        The prefilter (default 1): in tracking and in every spec with ``prefiltered=True``.
    specs : sequence of Spec, optional
        The specifications to check; the keywords below add to them.
    stability : float, array_like, callable or control LTI, optional
        δ1 [-] of ``|T| <= δ1`` at every frequency (a :class:`~mechrepro.qft.specs.Spec` weight).
    sensitivity : float, array_like, callable or control LTI, optional
        δ2 [-] of ``|S| <= δ2``.
    sensitivity_range : tuple of float, optional
        The band ``(lo, hi)`` [rad/s] where the sensitivity spec applies.
    upper, lower : float, array_like, callable or control LTI, optional
        Tracking models B_U, B_L of ``B_L <= |F T| <= B_U`` (given together).
    tracking_range : tuple of float, optional
        The tracking band ``(lo, hi)`` [rad/s].
    input_disturbance, control_effort, noise : float, array_like, callable or control LTI, optional
        Weights [-] of the ``|P S|``, ``|G S|`` and ``|T|`` (sensor noise) specifications.
    input_disturbance_range, control_effort_range, noise_range : tuple of float, optional
        Their bands ``(lo, hi)`` [rad/s].
    omega : array_like, optional
        The frequency grid [rad/s] for all specs, each restricted to its band. Default:
        ``points_per_decade`` log-spaced points over each spec's band (for the
        stability spec, from a hundredth of the lowest to a hundred times the highest
        characteristic frequency of the specs, plants and controller), plus the
        neighbourhoods of lightly damped poles and zeros (:func:`critical_frequencies`).
        Each plant's worst frequency is then refined by successive zooms.
    t : array_like, optional
        Times [s] (increasing from >= 0) for step responses: with tracking models, the
        step response of ``F T_i`` must lie between those of B_L and B_U.
    step_tolerance : float
        Allowed excursion outside the step envelope [output units, for a unit step].
    overshoot_max, settling_time_max : float, optional
        Limits on the overshoot [%] and the 2 % settling time [s] of ``F T_i``
        (``control.step_info``).
    tol_db : float
        Tolerance of the frequency-domain specifications [dB] (the stated numerical
        tolerance: a design that meets a spec to within it passes).
    tracking : str
        ``"band"`` (default): ``B_L <= |F T_i| <= B_U`` (``"tracking |FT| (dB)"``);
        ``"spread"``: what the controller alone must achieve before a prefilter is
        designed, ``max_j dB|T_j| - min_j dB|T_j| <= dB|B_U| - dB|B_L|`` (``"tracking
        spread (dB)"``; each plant's value is its excess over the lowest plant).
    delay : float or array_like, optional
        Time delay of each plant of a list [s]; a Templates carries its own.
    pade_order : int
        Order of the Padé approximant of a delay in the stability check and the step responses.
    points_per_decade : int
        Density of the default grid.
    margins : bool
        Also compute each plant's gain and phase margins (``control.stability_margins``).

    Returns
    -------
    Verification
        Violations (<= tolerance: met), where each plant's worst violation is, stability,
        the worst-case curves (for :func:`~mechrepro.qft.plot.plot_worst_case`) and margins.

    Raises
    ------
    ValueError
        For an empty plant set, bad systems, a delay given with a Templates, a plant set without transfer
        functions, a bad ``tracking``, ``t`` or tolerance, a tracking model given without the other, two
        specifications of the same name, time-domain envelopes from tracking models that are not LTI systems,
        or a band with no frequency of ``omega``.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), ch. 3 "Analysis".

    Examples
    --------
    >>> s = control.tf("s")
    >>> v = verify([1 / (s * (s + 1)), 2 / (s * (s + 1))], 0.5 * (s + 0.5) / (s / 5 + 1), stability=1.3)
    >>> v.passed, sorted(v.violations)
    (True, ['stability |T| (dB)'])
    """
    ps = _plants(plants, delay, pade_order)
    tf_coefficients(G)
    Fc = control.tf([1.0], [1.0]) if F is None else F
    tf_coefficients(Fc)
    tol_db = float(nonnegative("tol_db", tol_db))
    if tracking not in ("band", "spread"):
        raise ValueError(f"tracking must be 'band' or 'spread', got {tracking!r}")
    extra = {"input_disturbance": (input_disturbance, input_disturbance_range),
             "control_effort": (control_effort, control_effort_range), "noise": (noise, noise_range)}
    all_specs = list(specs or []) + _legacy_specs(stability, sensitivity, sensitivity_range, upper, lower,
                                                   tracking_range, extra)
    for sp in all_specs:
        if not isinstance(sp, Spec):
            raise ValueError(f"specs must be qft.Spec objects, got {type(sp).__name__}")
    w_user = None if omega is None else check_omega(omega)
    if ps.measured is not None and w_user is None:
        w_user = ps.measured  # measured plants are known at their own frequencies only
    per_decade = int(positive("points_per_decade", points_per_decade))
    critical = critical_frequencies([*(ps.rational or []), G, Fc])
    ends = [x for sp in all_specs for x in sp.frequency_range if 0 < x < np.inf]
    if sp_omega := [sp.omega for sp in all_specs if sp.omega is not None]:
        ends += [float(np.min(np.concatenate(sp_omega))), float(np.max(np.concatenate(sp_omega)))]
    refs = np.concatenate([np.asarray(ends, float), critical])
    lo_ref, hi_ref = (float(refs.min()), float(refs.max())) if refs.size else (1.0, 1.0)

    viol, where, tol, curves, checked, problems = {}, {}, {}, {}, {}, []
    for sp in all_specs:
        spread = sp.kind == "tracking" and tracking == "spread"
        name = "tracking spread (dB)" if spread else sp.name
        if name in viol:
            raise ValueError(f"two specifications named {name!r}: combine them into one")
        w = _spec_grid(sp, w_user, lo_ref, hi_ref, critical, per_decade)

        def evaluate(x, sp=sp, spread=spread):
            # closed loops from numerator and denominator values: T = N Gn/(D Gd + N Gn), finite at a pole of
            # the plant or the controller on the imaginary axis (where P(jω) or G(jω) itself is infinite)
            N, D = ps.fraction(x)
            Gn, Gd = _system_parts(G, x)
            if sp.kind == "general":
                cl = _general_closed_loop(sp, ps.respond(x), Gn / Gd, x)
            elif sp.radius is None:
                cl = _closed_loop_fraction(sp.kind, N, D, Gn[:, None], Gd[:, None])
            else:  # disk uncertainty: the exact worst case over each plant's disk
                cl = disk_worst(sp.kind, N, D, Gn[:, None], Gd[:, None], radius_values(sp.radius, x, ps.n))
            lo_db, hi_db = sp.limits(x)
            if sp.prefiltered:  # |F X|: the closed loop seen through the prefilter
                Fn, Fd = _system_parts(Fc, x)
                cl = cl * (Fn / Fd)[:, None]
            with np.errstate(all="ignore"):
                if spread:
                    m = db(cl)
                    return m - m.min(axis=1, keepdims=True) - (hi_db - lo_db)[:, None], m
                if sp.kind == "tracking":
                    Fn, Fd = _system_parts(Fc, x)
                    m = db(cl * (Fn / Fd)[:, None])
                    return np.maximum(m - hi_db[:, None], lo_db[:, None] - m), m
                m = db(cl)
                return m - sp.plant_limits_db(x, ps.n), m

        V, mag = evaluate(w)
        if ps.measured is None:
            best, at = _refine(lambda x, ev=evaluate: ev(x)[0], w, V, w.min(), w.max())
        else:  # nothing is known between the measured frequencies
            Vn = np.where(np.isnan(V), np.inf, V)
            best, at = Vn.max(axis=0), w[Vn.argmax(axis=0)]
        viol[name], where[name], tol[name], checked[name] = best, at, tol_db, sp
        problems += _not_finite(name, evaluate, best, at)
        lo_db, hi_db = sp.limits(w)
        top = np.max(np.where(np.isnan(mag), np.inf, mag), axis=1)
        bottom = np.min(np.where(np.isnan(mag), -np.inf, mag), axis=1)
        if spread:  # the spread against the allowed spread, both relative to the lowest plant
            curves[name] = (w, top - bottom, hi_db - lo_db, np.full(w.shape, -np.inf), np.zeros(w.shape))
        else:
            curves[name] = (w, top, hi_db, lo_db, bottom)

    if ps.measured is not None:
        if t is not None or overshoot_max is not None or settling_time_max is not None:
            raise ValueError("time responses need rational plants: measured (FRD) plants have none")
        return Verification(violations=viol, worst_at=where, stable=np.ones(ps.n, bool), tolerances=tol,
                            curves=curves, margins=None, responses=None, specs=checked, problems=tuple(problems),
                            stability_checked=False)
    Gss = control.ss(G)
    loops = [control.feedback(control.ss(P) * Gss, 1) for P in ps.rational]
    stable = np.array([bool(np.all(np.real(T.poles()) < 0)) for T in loops])
    responses = None
    if t is not None:
        tt = np.asarray(t, float)
        if tt.ndim != 1 or tt.size < 2 or np.any(np.diff(tt) <= 0) or tt[0] < 0:
            raise ValueError("t must be an increasing 1-D array of times >= 0 s")
        Fss = control.ss(Fc)
        y = _step_responses([Fss * T for T in loops], tt)
        y = np.where(np.isfinite(y), y, np.inf)
        responses = (tt, y)
        trk = [sp for sp in all_specs if sp.kind == "tracking"]
        if trk:
            up, lw = trk[0].weight
            if not (isinstance(up, control.LTI) and isinstance(lw, control.LTI)):
                raise ValueError("time-domain envelopes need upper and lower as transfer functions")
            yu = np.ravel(control.step_response(control.ss(up), T=tt).outputs)
            yl = np.ravel(control.step_response(control.ss(lw), T=tt).outputs)
            top, bot = np.maximum(yu, yl), np.minimum(yu, yl)
            exc = np.maximum(y - top, bot - y)
            viol["step envelope"] = exc.max(axis=1)
            where["step envelope"] = tt[exc.argmax(axis=1)]
            tol["step envelope"] = float(nonnegative("step_tolerance", step_tolerance))
        if overshoot_max is not None or settling_time_max is not None:
            info = [control.step_info(yi, T=tt, SettlingTimeThreshold=0.02) if ok and np.all(np.isfinite(yi))
                    else None for yi, ok in zip(y, stable, strict=True)]
            if overshoot_max is not None:
                viol["overshoot (%)"] = np.array([i["Overshoot"] - overshoot_max if i else np.inf for i in info])
                where["overshoot (%)"] = np.array([i["PeakTime"] if i else np.nan for i in info])
            if settling_time_max is not None:
                viol["settling time (s)"] = np.array([i["SettlingTime"] - settling_time_max if i else np.inf
                                                      for i in info])
                where["settling time (s)"] = np.array([i["SettlingTime"] if i else np.nan for i in info])
        for k in viol:
            if k.startswith(("step", "overshoot", "settling")):
                viol[k] = np.where(stable, viol[k], np.inf)
    mg = None
    if margins:
        mg = np.array([_margins(P * G) for P in ps.rational])
    return Verification(violations=viol, worst_at=where, stable=stable, tolerances=tol, curves=curves, margins=mg,
                        responses=responses, specs=checked, problems=tuple(problems))
