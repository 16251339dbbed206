"""QFT loop shaping and prefilter design that report success only when a dense verification passes.

:func:`design_controller` searches the controller of a given
:class:`~mechrepro.qft.controllers.Structure` with the least high-frequency
gain (the "cost of feedback") whose nominal loop keeps out of every bound
with every plant closed-loop stable. What it does so that its verdict can be
trusted:

1. **Dense bounds.** The bounds are recomputed for each specification at
   ``n_omega`` log-spaced frequencies over the band of the given bounds (plus
   the given ones), within that specification's own band, on a fine phase grid.
2. **Above the bound frequencies.** A specification over all frequencies
   (robust stability) gets bounds up to ``hf_decades`` decades above the given
   band and at the plants' lightly damped poles and zeros, and its
   highest-frequency bound is held two decades further (where the template no
   longer changes shape the bound does not either: the toolbox manual's ω_hf
   argument). Between bound frequencies nothing is interpolated: step 3
   checks there.
3. **Verified, then refined.** The design is then checked by
   :func:`~mechrepro.qft.verification.verify` on every plant at every
   frequency; where a specification is violated, a bound is computed at the
   worst frequency and the search is repeated from the last design, up to
   ``refine`` times. ``success`` is True only if that verification passes.
4. **Where it is tight.** The result names the specification, the plant's
   worst frequency and the margin left where the verification found the design
   closest to a limit.

The search is ``scipy.optimize.differential_evolution`` (vectorised over
candidates, fixed seed: deterministic) followed by Nelder-Mead; each candidate's
nominal loop is checked against the bounds and closed-loop stability of every
plant is a Routh test of the characteristic polynomials (compiled, a time delay
as a Padé approximant). The search is a heuristic: a failure says that no
design of this structure was found, not that none exists.

References
----------
- I. Horowitz (1993), *Quantitative Feedback Design Theory (QFT)*, ch. 5 (loop shaping).
- C. Borghesani, Y. Chait, O. Yaniv (2003), *QFT Frequency Domain Control
  Design Toolbox, User's Guide*, ch. 3 ("Design (Loop Shaping)", "Analysis",
  "Choosing Frequencies": analysis may show a violation between bound
  frequencies; add a frequency there and redesign).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import control
import numpy as np
from scipy import optimize

from ..validation import nonnegative, positive
from . import kernels
from .bounds import Bounds, _phase_grid, intersect, spec_bound
from .controllers import Structure, as_structure
from .frequency import check_omega, db, freqresp, magnitude_spec, nichols_coordinates, tf_coefficients
from .nyquist import nyquist_stable
from .plants import Templates, measured_frequencies
from .specs import Spec, closed_loop, disk_worst, radius_values
from .verification import Verification, critical_frequencies, verify

__all__ = ["ControllerDesign", "PrefilterDesign", "design_controller", "design_prefilter", "design_frequencies",
           "nominal_loop", "shape_prefilter"]


def nominal_loop(tpl: Templates, G, omega=None) -> np.ndarray:
    """Nominal loop ``L0(jω) = P0(jω) G(jω)`` (complex).

    Parameters
    ----------
    tpl : Templates
        The plant set (its nominal plant).
    G : control LTI
        The controller.
    omega : array_like, optional
        Frequencies [rad/s] (default the template's).

    Returns
    -------
    numpy.ndarray
        Complex nominal-loop response, one value per frequency.

    Raises
    ------
    ValueError
        If ``tpl`` is not a :class:`~mechrepro.qft.plants.Templates`, or ``omega`` is not a non-empty 1-D array
        of positive finite frequencies (or the template cannot be evaluated there).

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 3 ("Design (Loop Shaping)": the nominal
    loop ``L0 = P0 G`` shaped against the bounds).

    Examples
    --------
    >>> from mechrepro.qft import templates
    >>> tpl = templates(lambda s, k: k / s, {"k": [1.0, 2.0]}, [1.0])
    >>> complex(nominal_loop(tpl, control.tf([2.0], [1.0]))[0])
    -2j
    """
    if not isinstance(tpl, Templates):
        raise ValueError(f"tpl must be a Templates, got {type(tpl).__name__}")
    if omega is None:
        w, P0 = tpl.omega, tpl.nominal
    else:
        w = check_omega(omega)
        P0 = tpl.response(w)[:, tpl.nominal_index]
    return P0 * freqresp(G, w)


def design_frequencies(lo: float, hi: float, n: int = 36) -> np.ndarray:
    """``n`` log-spaced design frequencies from ``lo`` to ``hi`` [rad/s], rounded to 4 significant digits.

    Parameters
    ----------
    lo, hi : float
        Band [rad/s] (0 < lo <= hi).
    n : int
        Number of frequencies (about 8 per decade is dense enough for smooth plants;
        lightly damped plants need their resonances added).

    Returns
    -------
    numpy.ndarray
        Sorted unique frequencies [rad/s] (fewer than ``n`` if rounding merges some).

    Raises
    ------
    ValueError
        If ``lo`` or ``hi`` is not finite and positive, ``hi < lo``, or ``n < 1``.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 3 ("Choosing Frequencies").

    Examples
    --------
    >>> design_frequencies(0.1, 10.0, 5).tolist()
    [0.1, 0.3162, 1.0, 3.162, 10.0]
    """
    lo, hi = (float(x) for x in positive("band", [lo, hi]))
    if hi < lo or int(n) < 1:
        raise ValueError(f"need 0 < lo <= hi and n >= 1, got ({lo}, {hi}, {n})")
    w = np.geomspace(lo, hi, int(n)) if n > 1 else np.array([lo])
    return np.unique(np.array([float(f"{x:.4g}") for x in w]))


# ----------------------------------------------------------------------------- polynomials and stability


def _padded(tfs) -> tuple[np.ndarray, np.ndarray]:
    nums, dens = zip(*(tf_coefficients(t) for t in tfs), strict=True)
    n = max(max(len(x) for x in nums), max(len(x) for x in dens))
    N = np.array([np.pad(x, (n - len(x), 0)) for x in nums])
    D = np.array([np.pad(x, (n - len(x), 0)) for x in dens])
    return N, D


# ----------------------------------------------------------------------------- result


@dataclass(frozen=True, eq=False)
class ControllerDesign:
    """Result of :func:`design_controller`: the controller, its cost, stability and the verification's verdict.

    Built by :func:`design_controller`; the constructor does not check its arguments.

    Parameters
    ----------
    G : control.TransferFunction
        The controller.
    structure : Structure
        Its structure.
    parameters : dict
        ``gain``, ``zeros`` and ``poles`` [rad/s], ``complex_zeros`` and ``complex_poles``
        (``(ω, ζ)`` pairs, ω [rad/s]), ``notches`` (``(ω, ζ_z, ζ_p)``), ``lead_lags`` (``(z, p)`` [rad/s]).
    omega : numpy.ndarray
        All bound frequencies used [rad/s], the refinements included.
    violations : numpy.ndarray
        At each frequency of ``omega``, the worst excess over all plants of the
        specifications bounded there (closed-loop [dB] over the limit; for tracking the
        spread over the allowed spread; <= 0: met). This is what the bounds encode,
        evaluated at the loop's exact phase rather than on the bounds' phase grid.
    cost_db : float
        ``|G(j omega_hf)|`` [dB], the cost of feedback.
    omega_hf : float
        Frequency of the cost [rad/s].
    stable : bool
        Closed-loop stability of the nominal plant (state space).
    robustly_stable : bool or None
        Closed-loop stability of all plants (None when ``robust_stability`` was not asked for).
    success : bool
        True only if the dense verification passed: every plant stable and every specification met within
        ``tol_db`` (the message says "all specifications met within 0.01 dB" for the default).
    message : str
        What was met or violated, and where.
    verification : Verification or None
        The dense verification (None if the bounds carry no specification to verify).
    bounds : Bounds or None
        The bounds the final search used (dense, refined).
    tightest : tuple
        ``(omega, violation_db, spec)``: the specification whose worst plant is closest
        to (or furthest beyond) its limit in the verification, where [rad/s], and by how much
        ([dB]; <= 0 is the margin left).
    refinements : tuple
        Frequencies [rad/s] added by the refinement, in order.

    References
    ----------
    Horowitz (1993), *Quantitative Feedback Design Theory*, ch. 5 (loop shaping, cost of feedback); Borghesani,
    Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 3.
    """

    G: control.TransferFunction
    structure: Structure
    parameters: dict
    omega: np.ndarray
    violations: np.ndarray
    cost_db: float
    omega_hf: float
    stable: bool
    robustly_stable: bool | None
    success: bool
    message: str
    verification: Verification | None = None
    bounds: Bounds | None = None
    tightest: tuple = (np.nan, np.nan, "")
    refinements: tuple = field(default=())

    @property
    def gain(self) -> float:
        """Controller gain ``k``."""
        return float(self.parameters["gain"])

    @property
    def zeros(self) -> np.ndarray:
        """Real zeros' corner frequencies [rad/s]."""
        return np.asarray(self.parameters["zeros"], float)

    @property
    def poles(self) -> np.ndarray:
        """Real poles' corner frequencies [rad/s]."""
        return np.asarray(self.parameters["poles"], float)

    def summary(self) -> str:
        """A readable report of the controller, its cost, stability and where it is tight.

        Returns
        -------
        str
            Lines: verdict and message, structure and gain, the element parameters [rad/s], the cost [dB] at
            :attr:`omega_hf`, stability, the tightest specification, the bound frequencies and refinements, and
            the verification's own summary.
        """
        p = self.parameters
        lines = [f"QFT controller ({'met' if self.success else 'NOT MET'}: {self.message})",
                 f"  structure: {self.structure.describe()}; gain k = {self.gain:.6g}"]
        for key, label in (("zeros", "real zeros z (rad/s)"), ("poles", "real poles p (rad/s)"),
                           ("complex_zeros", "complex zeros (omega, zeta)"),
                           ("complex_poles", "complex poles (omega, zeta)"),
                           ("notches", "notches (omega, zeta_z, zeta_p)"), ("lead_lags", "lead-lags (z, p)")):
            if len(p[key]):
                lines.append(f"  {label}: {np.round(np.asarray(p[key], float), 6).tolist()}")
        lines += [f"  cost |G(j{self.omega_hf:g})| = {self.cost_db:.2f} dB",
                  f"  nominal closed loop stable: {self.stable}; all plants stable: {self.robustly_stable}",
                  f"  tightest: {self.tightest[2]} at {self.tightest[0]:.4g} rad/s ({self.tightest[1]:+.3f} dB)",
                  f"  {self.omega.size} bound frequencies"
                  + (f", {len(self.refinements)} added by refinement: {[round(w, 4) for w in self.refinements]}"
                     if self.refinements else "")]
        if self.verification is not None:
            lines += ["  " + x for x in self.verification.summary().splitlines()]
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.summary()


# ----------------------------------------------------------------------------- the search problem


def _extend(part: Bounds, new: Bounds) -> Bounds:
    ws = np.concatenate([part.omega, new.omega])
    n_k = max(part.forbidden.shape[2], new.forbidden.shape[2])
    F = np.full((ws.size, part.phase.size, n_k, 2), np.nan)
    F[:part.omega.size, :, :part.forbidden.shape[2]] = part.forbidden
    F[part.omega.size:, :, :new.forbidden.shape[2]] = new.forbidden
    order = np.argsort(ws)
    exact = None
    if part.exact is not None and new.exact is not None:  # each frequency's bound at any phase, from its source

        def exact(w, phase_deg):
            own = np.any(np.isclose(part.omega, w, rtol=1e-9, atol=0))
            return (part.exact if own else new.exact)(w, phase_deg)

    return Bounds(ws[order], part.phase, F[order], part.name, part.spec, exact=exact)


_KIND_CODE = {"stability": 0, "noise": 0, "sensitivity": 1, "input_disturbance": 2, "control_effort": 3,
              "tracking": 4}


def _same_grid(step, phase: np.ndarray) -> bool:
    """True if a phase step [deg] or a grid of phases gives the grid ``phase``."""
    grid = _phase_grid(step)
    return grid.shape == phase.shape and bool(np.allclose(grid, phase, rtol=0, atol=1e-9))


def _spec_excess(tpl, parts, G) -> tuple[np.ndarray, np.ndarray]:
    """Worst excess (dB) over all plants of the parts' specifications at their bound frequencies, for one G
    (parts without a spec: their bound violation)."""
    can_eval = tpl.plant is not None or tpl.systems is not None
    omega = np.unique(np.concatenate([p.omega for p in parts]))
    per_w = np.full(omega.size, -np.inf)
    for p in parts:
        idx = np.searchsorted(omega, p.omega)
        P = tpl.response(p.omega) if can_eval else tpl.P[[tpl.index(w) for w in p.omega]]
        if p.spec is None:
            L0 = P[:, tpl.nominal_index] * freqresp(G, p.omega)
            v = p.violation(*nichols_coordinates(L0, unwrap=False))
        elif p.spec.kind == "general":  # |(A + B G)/(C + D G)| from the spec's coefficients
            Gw = freqresp(G, p.omega)
            cl = np.array([np.asarray((A + B * g) / (C + D * g)) for A, B, C, D, g in
                           ((*(np.asarray(c, complex) for c in p.spec.coefficients(P[k], float(w))), Gw[k])
                            for k, w in enumerate(p.omega))])
            v = (db(cl) - p.spec.plant_limits_db(p.omega, tpl.n_plants)).max(axis=1)
        elif p.spec.radius is not None or p.spec.plant_weights is not None:  # disk, per-plant weights: in numpy
            Gw = freqresp(G, p.omega)[:, None]
            r = 0.0 if p.spec.radius is None else radius_values(p.spec.radius, p.omega, tpl.n_plants)
            worst = disk_worst(p.spec.kind, P, np.ones_like(P), Gw, np.ones_like(Gw), r)
            v = (db(worst) - p.spec.plant_limits_db(p.omega, tpl.n_plants)).max(axis=1)
        else:
            lo_db, hi_db = p.spec.limits(p.omega)
            lim = hi_db - lo_db if p.spec.kind == "tracking" else hi_db
            v = kernels.spec_excess(_KIND_CODE[p.spec.kind], np.ascontiguousarray(P),
                                    np.ascontiguousarray(freqresp(G, p.omega)[None, :]), 10.0 ** (lim / 10.0))[0]
        per_w[idx] = np.maximum(per_w[idx], v)
    return omega, per_w


class _Stall:
    """A callback of ``differential_evolution``: stop once the best is feasible and has stalled."""

    def __init__(self, generations, db_):
        self.generations, self.db, self.history = int(generations or 0), float(db_), []

    def __call__(self, intermediate_result):
        h, n = self.history, self.generations
        h.append(float(intermediate_result.fun))
        return bool(n and h[-1] < 1e4 and len(h) > n and h[-1 - n] - h[-1] < self.db)


class _Search:
    """Constraint points, plant polynomials and the penalised cost of a design search.

    Each loop point is checked against its part's bound at one of the part's
    frequencies: the bound frequencies themselves and, for a specification over
    all frequencies, points up to two decades above the highest one, held to the
    highest bound (where the template no longer changes shape).
    """

    def __init__(self, tpl, parts, structure, box, stab_tfs, robust, margin_db, w_hf, measured=None):
        self.tpl, self.parts, self.structure, self.box = tpl, parts, structure, box
        self.lo, self.hi = np.array([a for a, _ in box]), np.array([b for _, b in box])
        self.margin_db, self.robust = margin_db, robust
        can_eval = (tpl.plant is not None or tpl.systems is not None) and measured is None
        pts, groups = [], []
        for j, b in enumerate(parts):
            f, bi = list(b.omega), list(range(b.omega.size))
            if b.spec is not None and not np.isfinite(b.spec.frequency_range[1]):
                hf = b.omega.max() * np.logspace(0, 2.0, 17)[1:]  # the highest bound held for two decades above it
                f += list(hf)
                bi += [b.omega.size - 1] * hf.size
            groups.append((j, len(pts) + np.arange(len(f)), np.asarray(bi, int)))
            pts += f
        self.freqs = np.asarray(pts, float)
        if measured is not None:  # loop points only where the plants are known: the nearest measured frequency
            k = np.clip(np.searchsorted(measured, self.freqs), 1, measured.size - 1)
            near = np.where(np.abs(measured[k - 1] - self.freqs) <= np.abs(measured[k] - self.freqs), k - 1, k)
            self.freqs = measured[near]
        self.groups = groups
        if can_eval:
            uniq, inv = np.unique(self.freqs, return_inverse=True)
            self.P0 = tpl.response(uniq)[:, tpl.nominal_index][inv]
        elif measured is not None:  # known at the measured frequencies (the points were moved onto them)
            uniq, inv = np.unique(self.freqs, return_inverse=True)
            self.P0 = tpl.response(uniq)[:, tpl.nominal_index][inv]
        else:  # templates only at their frequencies: above the highest, an integrator-free extrapolation is
            # unknown, so the nominal plant is taken at the highest template frequency (invariant template)
            top = float(tpl.omega.max())
            self.P0 = np.array([tpl.P[tpl.index(min(f, top)), tpl.nominal_index] for f in self.freqs])
        self.s = 1j * self.freqs
        self.s_hf = np.array([1j * w_hf])
        idx = slice(None) if robust else slice(tpl.nominal_index, tpl.nominal_index + 1)
        k0 = tpl.nominal_index if robust else 0
        self.measured = measured
        if measured is not None:  # measured plants: the Nyquist criterion on their band (nyquist_stable)
            self.P_meas = tpl.response(measured)[:, idx].T  # (n_p, n_w)
            self.k0 = k0
            return
        N, D = _padded(stab_tfs)
        self.N, self.D = N[idx], D[idx]
        self.N0, self.D0 = self.N[k0:k0 + 1], self.D[k0:k0 + 1]  # the nominal plant: the cheap first test

    def _stable(self, X, num, den, nominal: bool) -> np.ndarray:
        """(S, n_plants) closed-loop stability of candidates: Routh tests, or Nyquist on measured plants."""
        if self.measured is None:
            return kernels.closed_loop_hurwitz(self.N0 if nominal else self.N, self.D0 if nominal else self.D,
                                               num, den)
        P = self.P_meas[self.k0:self.k0 + 1] if nominal else self.P_meas
        G = self.structure.response(X, 1j * self.measured)  # (S, n_w)
        return nyquist_stable(G[:, None, :] * P[None, :, :], self.measured)

    def _bounds(self, X):
        """(violations (S, n_pts) [dB], cost (S,) [dB]) of candidates X (n_vars, S) against the bounds."""
        G = self.structure.response(X, np.concatenate([self.s, self.s_hf]))
        L = self.P0[None, :] * G[:, :-1]
        ph, mag = nichols_coordinates(L, unwrap=False)
        viol = np.empty(L.shape)
        for j, cols, bidx in self.groups:
            viol[:, cols] = self.parts[j].violation(ph[:, cols], mag[:, cols], index=bidx)
        return viol, db(G[:, -1])

    def _polynomials(self, X):
        num, den = self.structure.polynomials(X)
        return np.ascontiguousarray(num), np.ascontiguousarray(den)

    def evaluate(self, X):
        """(violations (S, n_pts) in dB, cost (S,), stable (S, n_plants)) for candidates X (n_vars, S)."""
        viol, cost = self._bounds(X)
        return viol, cost, self._stable(X, *self._polynomials(X), False)

    def penalised(self, X):
        """The search's cost of candidates X ((n_vars,) or (n_vars, S)): feasible ones their cost [dB].

        Rejection is staged, cheapest first: the bounds at every point (and the nominal plant's closed
        loop, one Routh test); only a candidate that keeps out of every bound has every plant's closed
        loop tested. Infeasible candidates rank above 1e4 by how far they are from feasible.
        """
        X = np.asarray(X, float)
        X = X[:, None] if X.ndim == 1 else X
        X = np.clip(X, self.lo[:, None], self.hi[:, None])  # Nelder-Mead may step outside the box
        viol, cost = self._bounds(X)
        excess = np.maximum(0.0, np.max(viol, axis=1) + self.margin_db)
        num, den = self._polynomials(X)
        out = np.empty(excess.shape)
        bad = excess > 0
        if np.any(bad):
            nominal = self._stable(X[:, bad], num[bad], den[bad], True)[:, 0]
            out[bad] = 1e4 + 100.0 * excess[bad] + 1e3 * ~nominal
        if not np.all(bad):
            stab = self._stable(X[:, ~bad], num[~bad], den[~bad], False)
            unstable = np.sum(~stab, axis=1)
            out[~bad] = np.where(unstable > 0, 1e4 + 1e3 * (1.0 + unstable / stab.shape[1]), cost[~bad])
        return np.where(np.isfinite(out), out, 1e12)

    def _initial(self, x0, n, seed, spread):
        """A population of ``n`` around ``x0`` (normal, ``spread`` decades, clipped to the box), ``x0`` first."""
        rng = np.random.default_rng(seed)
        pop = np.clip(np.asarray(x0, float) + spread * rng.standard_normal((n, self.lo.size)), self.lo, self.hi)
        pop[0] = np.clip(x0, self.lo, self.hi)
        return pop

    def run(self, seed, maxiter, popsize, restarts, x0=None, *, stall=40, stall_db=0.05, spread=0.1):
        """Differential evolution, then Nelder-Mead from its best; ``(x, cost)``.

        Without ``x0`` the population covers the box (Sobol); with ``x0`` (a refinement: the last design,
        a new bound added) it is a cloud of ``spread`` decades around it. The evolution stops once its best
        is feasible and has improved by less than ``stall_db`` dB over ``stall`` generations (or at
        ``maxiter``, or when the population has converged).
        """
        best_x, best_f = None, np.inf
        lo, hi = self.lo, self.hi
        n_pop = max(5, int(popsize) * lo.size)
        # restarts with seeds seed+1, ... only while infeasible; a local search that ends infeasible is
        # followed by a search of the whole box that keeps x0 in its population
        plan = [(a, x0 is not None) for a in range(1 + int(restarts))]
        if x0 is not None:
            plan.insert(1, (0, False))
        for attempt, local in plan:
            init = self._initial(x0, n_pop, seed + attempt, spread) if local else "sobol"
            start = None if local or x0 is None else np.clip(x0, lo, hi)
            stalled = _Stall(stall, stall_db)

            res = optimize.differential_evolution(self.penalised, self.box, seed=seed + attempt, maxiter=maxiter,
                                                  popsize=popsize, tol=1e-5, atol=0.0, polish=False,
                                                  vectorized=True, updating="deferred", init=init, x0=start,
                                                  callback=stalled)
            x = res.x
            nm = optimize.minimize(lambda v: float(self.penalised(v)[0]), x, method="Nelder-Mead",
                                   options={"xatol": 1e-4, "fatol": 1e-3, "maxiter": 200 * len(self.box)})
            f = float(self.penalised(x)[0])
            xn = np.clip(nm.x, lo, hi)
            fn = float(self.penalised(xn)[0])
            if fn <= f:
                x, f = xn, fn
            if best_x is None or f < best_f:
                best_x, best_f = x, f
            if best_f < 1e4:
                break
        return best_x, best_f


def design_controller(tpl: Templates, bounds: Bounds, structure="pi-pole", *, plants_tf=None,
                      robust_stability: bool = True, omega_hf: float | None = None, margin_db: float = 0.05,
                      gain_range=(1e-4, 1e6), corner_range=None, zeta_range=(0.05, 2.0), seed: int = 0,
                      maxiter: int = 400, popsize: int = 20, restarts: int = 2, n_omega: int | None = 36,
                      phase_step: float | None = 0.5, refine: int = 4, tol_db: float = 0.01,
                      hf_decades: float = 1.5, pade_order: int = 8, initial=None,
                      stable_plants: bool = False) -> ControllerDesign:
    """Automatic loop shaping: the least high-frequency-gain controller of a structure meeting all bounds.

    The result is verified on every plant at every frequency (see the module docstring for the steps).

    Parameters
    ----------
    tpl : Templates
        The plant set the bounds were computed from.
    bounds : Bounds
        The bounds (usually :func:`~mechrepro.qft.bounds.intersect` of the
        specifications' bounds). Bounds that carry their :class:`~mechrepro.qft.specs.Spec`
        (all built-in ones do) are densified, refined and verified; custom ones are
        used as given and the design cannot be verified (``success`` False).
    structure : str, tuple, dict or Structure
        The controller structure (:func:`~mechrepro.qft.controllers.as_structure`):
        e.g. ``"pi"``, ``"pi-pole"``, ``"pi-lead"``, ``"lead"``, ``"lead-lag"``,
        ``"zero-complex-pole"``, ``(integrators, zeros, poles)`` or
        ``Structure(integrators=1, zeros=2, complex_poles=1, notches=1)``.
    plants_tf : sequence of control LTI, optional
        Rational plants for the stability test (default the template's, with delays as Padé).
    robust_stability : bool
        Require every plant's closed loop stable (else the nominal one only).
    omega_hf : float, optional
        Frequency of the cost ``|G(j omega_hf)|`` [rad/s] (default 10 times the highest
        frequency of ``bounds``).
    margin_db : float
        Clearance from the bounds required in the search [dB of ``|L0|``].
    gain_range : tuple of float
        Search range ``(lo, hi)`` of the gain ``k`` [controller units times s^r].
    corner_range : tuple of float, optional
        Search range of all corner and natural frequencies [rad/s] (default
        ``(min ω / 100, max ω * 100)`` of ``bounds``).
    zeta_range : tuple of float
        Search range of damping ratios [-].
    seed, maxiter, popsize, restarts : int
        Differential evolution settings; while no feasible design is found the search
        is repeated up to ``restarts`` times with seeds ``seed + 1, ...``.
    n_omega : int or None
        Number of log-spaced design frequencies over the band of ``bounds`` at which
        each specification's bounds are computed (within its own band); None or 0:
        only the frequencies of ``bounds`` (and refinements).
    phase_step : float, array_like or None
        Phase grid step [deg] of the bounds used by the search, recomputed from the specs
        (a fine grid keeps the interpolation between grid phases at the steep sides of
        the bounds from over-estimating violations), or the grid's phases (one turn, any spacing);
        None: the grid of ``bounds``.
    refine : int
        Maximum number of refinements (a bound added at the worst frequency of a
        failed verification, then a new search from the last design).
    tol_db : float
        Tolerance of the verification [dB].
    hf_decades : float
        For a specification over all frequencies (stability): its bounds are computed
        up to ``hf_decades`` decades above the highest given frequency (8 per decade,
        plus the lightly damped poles of the plants), and the highest of them is held
        for two more decades (where the template no longer changes shape).
    pade_order : int
        Padé order of a plant delay in the stability tests.
    stable_plants : bool
        For measured (FRD) plants without ``plants_tf``: declare them open-loop stable, so that closed-loop
        stability is decided by the Nyquist criterion on the measured band
        (:func:`~mechrepro.qft.nyquist.nyquist_stable`, with ``1 + L`` assumed in the right half-plane
        outside it, and checked at its ends). The bounds are used at the frequencies given (no densifying:
        the plants are known only where measured), refinements add bounds at measured frequencies.
    initial : control LTI, optional
        An initial controller of the structure (the toolbox's ``lpshape(wl, bdb, L0, G0)``), its fixed
        elements included (:class:`~mechrepro.qft.controllers.Structure` ``fixed``): the search starts from a
        cloud around it (0.1 decade) that keeps it, and only if nothing feasible is found there searches the
        whole box (which still holds it). A controller outside the search box is clipped into it.

    Returns
    -------
    ControllerDesign
        ``success`` only if every plant is closed-loop stable and meets every
        specification at every frequency of the verification, within ``tol_db``.

    Raises
    ------
    ValueError
        For inconsistent inputs: ``tpl`` or ``bounds`` of the wrong type, an unknown structure, no rational
        plants, a wrong plant count, or a range, ``phase_step``, ``omega_hf``, ``margin_db`` or ``tol_db`` out of
        range; an ``initial`` controller that does not have the structure's elements.

    References
    ----------
    Horowitz (1993), ch. 5; Borghesani, Chait and Yaniv (2003), ch. 3.

    Examples
    --------
    A lead controller for ``k/(s(s + 1))`` with ``k`` from 1 to 4:

    >>> from mechrepro.qft import templates, grid, stability_bound
    >>> tpl = templates(lambda s, k: k / (s * (s + 1)), grid(k=(1, 4, 3)), [0.5, 2.0, 8.0])
    >>> d = design_controller(tpl, stability_bound(tpl, 1.3, phase_step=2.0), "lead", n_omega=12, maxiter=60)
    >>> d.success, d.verification.passed
    (True, True)
    """
    if not isinstance(tpl, Templates):
        raise ValueError(f"tpl must be a Templates (from qft.templates or qft.plant_set), got {type(tpl).__name__}")
    if not isinstance(bounds, Bounds):
        raise ValueError(f"bounds must be a Bounds, got {type(bounds).__name__}")
    st = as_structure(structure)
    if initial is not None:
        if not isinstance(initial, control.LTI):
            raise ValueError(f"initial must be a python-control system (a controller of the structure), got "
                             f"{type(initial).__name__}")
        st.encode(initial)  # a controller without the structure's elements is refused before any work
    tfs = tpl.rational_plants(pade_order) if plants_tf is None else list(plants_tf)
    measured = measured_frequencies(tpl.systems or ()) if plants_tf is None else np.array([])
    measured = measured if measured.size else None
    if measured is not None and not stable_plants:
        raise ValueError("design_controller needs the plants as transfer functions to check closed-loop stability: "
                         "measured (FRD) plants have none; pass plants_tf= (a rational model) or, for plants known "
                         "to be open-loop stable, stable_plants=True (the Nyquist criterion on the measured band)")
    if not tfs and measured is None:
        raise ValueError("design_controller needs the plants as transfer functions to check closed-loop stability: "
                         "pass plants_tf= or build the template from a plant callable that works with s = tf('s')")
    if measured is None and len(tfs) != tpl.n_plants:
        raise ValueError(f"plants_tf has {len(tfs)} plants, the template {tpl.n_plants}")
    parts = list(bounds.parts or (bounds,))
    verifiable = all(p.spec is not None for p in parts)
    w_all = bounds.omega
    w_max, w_min = float(w_all.max()), float(w_all.min())
    if phase_step is None:  # the grid of the given bounds, uniform or not
        step = bounds.phase
    elif np.ndim(phase_step) == 1:
        step = _phase_grid(phase_step)
    else:
        step = float(positive("phase_step", phase_step))
    can_eval = (tpl.plant is not None or tpl.systems is not None) and measured is None
    if verifiable:
        dense = w_all
        if can_eval and n_omega:
            dense = np.union1d(design_frequencies(w_min, w_max, int(n_omega)), w_all)
        critical = critical_frequencies(tfs, max_damping=0.3, real=False, spacing=0.005) if can_eval else w_all[:0]
        new_parts = []
        for p in parts:
            lo, hi = p.spec.frequency_range
            lo = p.omega.min() if lo == 0 else lo
            ws = dense
            if not np.isfinite(hi):  # all frequencies: bounds computed up to hf_decades above the band
                hi = w_max * 10.0 ** float(hf_decades) if can_eval else w_max
                if can_eval and hf_decades > 0:
                    ws = np.union1d(ws, design_frequencies(w_max, hi, max(2, int(8 * hf_decades) + 1)))
            ws = np.union1d(ws, critical)
            ws = np.union1d(p.omega, ws[(ws >= lo * (1 - 1e-12)) & (ws <= hi * (1 + 1e-12))])
            if not _same_grid(step, p.phase) or ws.size > p.omega.size:
                p = spec_bound(tpl, p.spec, omega=ws, phase_step=step)
            new_parts.append(p)
        parts = new_parts
    w_hf = float(positive("omega_hf", 10 * w_max if omega_hf is None else omega_hf))
    corner = (w_min / 100, w_max * 100) if corner_range is None else corner_range
    box = st.search_box(gain_range, corner, zeta_range)
    margin = float(nonnegative("margin_db", margin_db))
    tol = float(nonnegative("tol_db", tol_db))
    x0 = None if initial is None else np.clip(st.encode(initial), [a for a, _ in box], [b for _, b in box])
    added, x, f, check = [], x0, np.inf, None
    rounds = 1 + int(refine) if verifiable and (can_eval or measured is not None) else 1
    for attempt in range(rounds):
        search = _Search(tpl, parts, st, box, tfs, robust_stability, margin, w_hf, measured)
        x, f = search.run(seed, maxiter, popsize, restarts, x0=x)
        if not verifiable:
            break
        check = verify(tpl, st.transfer_function(x), specs=[p.spec for p in parts], tol_db=tol, tracking="spread",
                       pade_order=pade_order, margins=False)
        failing = [k for k in check.violations if check.worst(k)[0] > tol]
        if check.passed or not failing or f >= 1e4 or attempt == rounds - 1:
            break
        grew = False
        for k in failing:
            w_bad = check.worst(k)[2]
            j = next(i for i, p in enumerate(parts) if p.spec is check.specs[k])
            if not np.any(np.isclose(parts[j].omega, w_bad, rtol=1e-6, atol=0)):
                parts[j] = _extend(parts[j], spec_bound(tpl, parts[j].spec, omega=[w_bad], phase_step=step))
                added.append(float(w_bad))
                grew = True
        if not grew:
            break
    G = st.transfer_function(x)
    if check is not None and check.violations:
        name = max(check.violations, key=lambda k: check.worst(k)[0])
        v, _, at = check.worst(name)
        tightest = (at, v, name)
    else:
        viol_pts = search.evaluate(np.asarray(x, float)[:, None])[0][0]
        k_t = int(np.argmax(viol_pts))
        tightest = (float(search.freqs[k_t]), float(viol_pts[k_t]), "bounds")
    omega, per_w = _spec_excess(tpl, parts, G)
    if measured is not None:
        stab = nyquist_stable(tpl.response(measured).T * freqresp(G, measured)[None, :], measured)
    elif check is not None and plants_tf is None and check.stable.size == len(tfs):
        stab = np.asarray(check.stable, bool)  # the verification's closed loops are these (same plants, same G)
    else:
        Gss = control.ss(G)
        stab = np.array([bool(np.all(np.real(control.feedback(control.ss(P) * Gss, 1).poles()) < 0)) for P in tfs])
    stable = bool(stab[tpl.nominal_index])
    robust = bool(np.all(stab)) if robust_stability else None
    feasible = f < 1e4
    if check is None:
        ok = False
        msg = "bounds carry no specification to verify: the design is unverified"
    else:
        ok = bool(feasible and check.passed and stable and (robust is not False))
        if ok:
            msg = (f"all specifications met within {tol:g} dB on a dense check of every plant; "
                   f"tightest: {tightest[2]} at {tightest[0]:.4g} rad/s")
            if measured is not None:
                msg += ("; checked at the measured frequencies, closed-loop stability by the Nyquist criterion "
                        "on the measured band (plants declared stable)")
        elif not feasible:
            msg = ("no design of this structure meets the bounds with every plant stable "
                   "-- try another structure or ranges")
        else:
            bad = [f"{k} by {v:.3g} at {w:.4g}" for k, (v, _, w) in
                   ((k, check.worst(k)) for k in check.violations) if v > tol]
            bad += list(check.problems)
            unstable = [i for i, ok_i in enumerate(stab) if not ok_i]
            if unstable:
                bad.append(f"closed loop unstable for plant(s) {unstable}")
            if not bad:
                bad.append("the nominal closed loop is unstable" if not stable else "some plant's closed loop is "
                           "unstable")
            msg = f"dense check failed (tolerance {tol:g} dB): " + "; ".join(bad)
    final_bounds = intersect(*parts)
    parameters = _parameters(st, x)
    return ControllerDesign(G=G, structure=st, parameters=parameters, omega=omega, violations=per_w,
                            cost_db=float(db(freqresp(G, [w_hf]))[0]), omega_hf=w_hf, stable=stable,
                            robustly_stable=robust, success=ok, message=msg, verification=check,
                            bounds=final_bounds, tightest=tightest, refinements=tuple(added))


def _parameters(st: Structure, x) -> dict:
    e = st.decode(np.asarray(x, float))
    return {"gain": float(e["gain"][0]), "zeros": e["zeros"][:, 0].tolist(), "poles": e["poles"][:, 0].tolist(),
            "complex_zeros": [(float(w), float(z)) for w, z in zip(e["complex_zeros"][0][:, 0],
                                                                  e["complex_zeros"][1][:, 0], strict=True)],
            "complex_poles": [(float(w), float(z)) for w, z in zip(e["complex_poles"][0][:, 0],
                                                                  e["complex_poles"][1][:, 0], strict=True)],
            "notches": [(float(a), float(b), float(c)) for a, b, c in zip(*(v[:, 0] for v in e["notches"]),
                                                                          strict=True)],
            "lead_lags": [(float(a), float(b)) for a, b in zip(*(v[:, 0] for v in e["lead_lags"]), strict=True)]}


# ----------------------------------------------------------------------------- prefilter


@dataclass(frozen=True, eq=False)
class PrefilterDesign:
    """Result of :func:`design_prefilter` or :func:`shape_prefilter`: the prefilter and its margin per frequency.

    Built by :func:`design_prefilter`; the constructor does not check its arguments.

    Parameters
    ----------
    F : control.TransferFunction
        The prefilter (unit DC gain).
    structure : str
        ``"first-order"`` or ``"second-order"``.
    params : dict
        ``a`` [rad/s], or ``omega_n`` [rad/s] and ``zeta`` [-].
    omega : numpy.ndarray
        Frequencies of the margins (the dense grid over the tracking band) [rad/s].
    margins : numpy.ndarray
        Tracking margin per frequency [dB] (>= 0 met):
        ``min(|F|dB - (B_L dB - min_i|T_i|dB), (B_U dB - max_i|T_i|dB) - |F|dB)``.
    success : bool
        True if the worst margin is at least minus the tolerance.

    References
    ----------
    Horowitz (1993), *Quantitative Feedback Design Theory* (the prefilter of a two-degree-of-freedom design);
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 5 (Example 2) and ch. 6 (``pfshape``).
    """

    F: control.TransferFunction
    structure: str
    params: dict
    omega: np.ndarray
    margins: np.ndarray
    success: bool

    @property
    def worst_margin(self) -> float:
        """The smallest tracking margin over the grid [dB]."""
        return float(self.margins.min())

    @property
    def worst_omega(self) -> float:
        """Frequency of the smallest margin [rad/s]."""
        return float(self.omega[int(np.argmin(self.margins))])

    def summary(self) -> str:
        """A readable report: structure, verdict, parameters and the worst margin.

        Returns
        -------
        str
            One line: the structure, ``met``/``NOT MET``, the parameters, the worst tracking margin [dB] and its
            frequency [rad/s], and the size of the grid.
        """
        p = ", ".join(f"{k} = {v:.6g}" for k, v in self.params.items())
        return (f"QFT prefilter ({self.structure}, {'met' if self.success else 'NOT MET'}): {p}; worst "
                f"margin {self.worst_margin:.3f} dB at {self.worst_omega:.4g} rad/s over {self.omega.size} "
                "frequencies")

    def __str__(self) -> str:
        return self.summary()


def _closed_loops(plants, G, omega):
    """T_i(jω) (n_w, n_p) from a Templates or a list of transfer functions."""
    if isinstance(plants, Templates):
        P = plants.response(omega)
    else:
        tfs = list(plants)
        if not tfs:
            raise ValueError("plants is empty: the template has 0 plants")
        P = np.column_stack([freqresp(t, omega) for t in tfs])
    L = P * freqresp(G, omega)[:, None]
    return L / (1.0 + L)


def design_prefilter(plants, G, upper, lower, omega, *, structure: str = "second-order",
                     n_omega: int = 200, tol_db: float = 0.01) -> PrefilterDesign:
    """Prefilter ``F`` putting ``|F T_i(jω)|`` between the tracking models for all plants, over the whole band.

    Parameters
    ----------
    plants : Templates or sequence of control LTI
        The plant set.
    G : control LTI
        The controller.
    upper, lower : control LTI, callable or array_like
        The tracking models B_U, B_L (arrays: linear magnitudes at ``omega``, interpolated between).
    omega : array_like
        Tracking frequencies [rad/s]; the margins are maximised over ``n_omega``
        log-spaced frequencies from their smallest to their largest, plus these.
    structure : str
        ``"first-order"`` ``F = a/(s + a)`` or ``"second-order"`` ``F = ω_n²/(s² + 2ζω_n s + ω_n²)``.
    n_omega : int
        Density of the check grid (number of log-spaced frequencies).
    tol_db : float
        Tolerance [dB]: ``success`` if the worst margin is at least ``-tol_db`` (the controller's
        design can leave a spread exactly equal to the allowed one, hence zero margin).

    Returns
    -------
    PrefilterDesign
        The parameters maximise the worst margin [dB] over the dense grid by a grid
        search then a bounded Nelder-Mead refinement (deterministic).

    Raises
    ------
    ValueError
        If ``omega`` is bad, ``plants`` is empty, a tracking model cannot be evaluated as a positive finite
        magnitude, ``n_omega`` is not positive, ``tol_db`` is negative, or ``structure`` is unknown.

    References
    ----------
    Horowitz (1993), *Quantitative Feedback Design Theory*; Borghesani, Chait and Yaniv (2003), *QFT Toolbox
    User's Guide*, ch. 5 (Example 2, the tracking design) and ch. 6 (``pfshape``).

    Examples
    --------
    >>> s = control.tf("s")
    >>> pre = design_prefilter([1 / s, 2 / s], control.tf([10.0], [1.0]), 1.1 / (s / 5 + 1), 0.9 / (s / 5 + 1),
    ...                        [0.1, 1.0], structure="first-order")
    >>> pre.success, round(float(pre.F.dcgain()), 12)
    (True, 1.0)
    """
    w0 = check_omega(omega)
    w = np.union1d(np.geomspace(w0.min(), w0.max(), int(positive("n_omega", n_omega))) if w0.size > 1 else w0, w0)
    T = np.abs(_closed_loops(plants, G, w))
    lo_req = db(magnitude_spec("lower", lower, w, given_omega=w0 if np.ndim(lower) == 1 else None)) - db(T.min(1))
    hi_req = db(magnitude_spec("upper", upper, w, given_omega=w0 if np.ndim(upper) == 1 else None)) - db(T.max(1))
    return _fit_prefilter(w, lo_req, hi_req, structure, float(nonnegative("tol_db", tol_db)), widest=False)


def _spec_closed_loops(plants, G, sp, w: np.ndarray) -> np.ndarray:
    """|X_i(jω)| [dB] (n_w, n_p) of one specification's closed loop for every plant (disk worst case included)."""
    P = plants.response(w) if isinstance(plants, Templates) else np.column_stack([freqresp(t, w) for t in plants])
    Gw = freqresp(G, w)[:, None]
    with np.errstate(all="ignore"):
        if sp.kind == "general":
            cl = np.empty(P.shape, complex)
            for k, x in enumerate(w):
                A, B, C, D = (np.broadcast_to(np.asarray(c, complex), P.shape[1:])
                              for c in sp.coefficients(P[k], float(x)))
                cl[k] = (A + B * Gw[k]) / (C + D * Gw[k])
            return db(cl)
        if sp.radius is not None:
            return db(disk_worst(sp.kind, P, np.ones_like(P), Gw, np.ones_like(Gw),
                                 radius_values(sp.radius, w, P.shape[1])))
        return db(closed_loop(sp.kind, P, P * Gw))


def shape_prefilter(plants, G, specs, omega, *, structure: str = "first-order", n_omega: int = 200,
                    tol_db: float = 0.01) -> PrefilterDesign:
    """Prefilter design for any closed loop it enters, the toolbox's ``pfshape(ptype, ...)``.

    With the controller ``G`` given, ``F`` must bring ``|F X_i(jω)|`` within every specification for every
    plant: below the upper limit of each spec with ``prefiltered=True`` (any kind, per-plant weights and
    disks included), and between the models of a tracking spec. Without tracking, the prefilter with the
    widest bandwidth that meets them all is returned (a slower prefilter meets an upper limit more easily:
    the least sluggish one is wanted); with tracking, the one with the largest worst margin (as
    :func:`design_prefilter`).

    Parameters
    ----------
    plants : Templates or sequence of control LTI
        The plant set.
    G : control LTI
        The controller.
    specs : sequence of Spec
        The specifications; those neither prefiltered nor tracking are ignored (``F`` does not enter them).
    omega : array_like
        Frequencies [rad/s] of the check (the toolbox's ``w``): ``n_omega`` log-spaced ones from the lowest
        to the highest, plus these, each spec checked inside its own band.
    structure : str
        ``"first-order"`` ``F = a/(s + a)`` or ``"second-order"`` ``F = ω_n²/(s² + 2ζω_n s + ω_n²)``.
    n_omega : int
        Density of the check grid.
    tol_db : float
        Tolerance [dB] of the verdict.

    Returns
    -------
    PrefilterDesign
        ``margins`` per frequency: the least, over the specs that apply there, of the limit minus the worst
        plant's ``|F X_i|`` [dB] (and ``|F X_i|`` minus the lower model for tracking); ``success`` if the
        worst is at least ``-tol_db``.

    Raises
    ------
    ValueError
        For no spec that involves the prefilter, a spec object of the wrong type, a bad ``omega``,
        ``n_omega`` or ``tol_db``, or an unknown structure.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 3 ("Design (Pre-Filter Shaping)"),
    ch. 7 (``pfshape``, its ptype table) and ch. 5 Example 9 (``pfshape(4, ...)``, a control-effort limit).

    Examples
    --------
    >>> from mechrepro.qft.specs import Spec
    >>> s = control.tf("s")
    >>> plants, G = [10 / (s * (s + 1)), 20 / (s * (s + 1))], 2 * (s + 1) / (s / 50 + 1)
    >>> pre = shape_prefilter(plants, G, [Spec("control_effort", 3.0, prefiltered=True)], [0.1, 1000.0])
    >>> pre.success, pre.structure
    (True, 'first-order')
    """
    specs = list(specs)
    for sp in specs:
        if not isinstance(sp, Spec):
            raise ValueError(f"specs must be qft.Spec objects, got {type(sp).__name__}")
    used = [sp for sp in specs if sp.prefiltered or sp.kind == "tracking"]
    if not used:
        raise ValueError("no specification involves the prefilter: give tracking or prefiltered=True specs")
    w0 = check_omega(omega)
    w = np.union1d(np.geomspace(w0.min(), w0.max(), int(positive("n_omega", n_omega))) if w0.size > 1 else w0, w0)
    tol = float(nonnegative("tol_db", tol_db))
    lo_req = np.full(w.size, -np.inf)  # |F| dB must be >= lo_req and <= hi_req at each frequency
    hi_req = np.full(w.size, np.inf)
    for sp in used:
        on = sp.applies(w)
        if not on.any():
            continue
        x = w[on]
        if sp.kind == "tracking":
            T = db(_closed_loops(plants, G, x))
            lo_db, hi_db = sp.limits(x)
            lo_req[on] = np.maximum(lo_req[on], lo_db - T.min(axis=1))
            hi_req[on] = np.minimum(hi_req[on], hi_db - T.max(axis=1))
        else:
            X = _spec_closed_loops(plants, G, sp, x)
            n_p = X.shape[1]
            hi_req[on] = np.minimum(hi_req[on], np.nanmin(sp.plant_limits_db(x, n_p) - X, axis=1))
    return _fit_prefilter(w, lo_req, hi_req, structure, tol, widest=not np.any(np.isfinite(lo_req)))


def _fit_prefilter(w, lo_req, hi_req, structure, tol, *, widest):
    """The first- or second-order prefilter whose |F| [dB] lies in [lo_req, hi_req] at ``w``: the best worst margin,
    or (``widest``, when a grid point meets every limit) the widest bandwidth that does, refined by bisection."""
    lw = np.log10(w)
    box = (lw.min() - 2.0, lw.max() + 2.0)
    if structure == "first-order":
        grid_pts = np.linspace(*box, 801)[:, None]
        bounds_box = [box]

        def fmag(p):  # p (..., 1): log10 a
            a = 10.0 ** p[..., :1]
            return db(a / np.sqrt(a * a + w * w))
    elif structure == "second-order":
        g1, g2 = np.meshgrid(np.linspace(*box, 161), np.linspace(0.2, 3.0, 57), indexing="ij")
        grid_pts = np.column_stack([g1.ravel(), g2.ravel()])
        bounds_box = [box, (0.2, 3.0)]

        def fmag(p):  # log10 wn, zeta
            wn, z = 10.0 ** p[..., :1], p[..., 1:2]
            return db(wn * wn / np.sqrt((wn * wn - w * w) ** 2 + (2 * z * wn * w) ** 2))
    else:
        raise ValueError(f"structure must be 'first-order' or 'second-order', got {structure!r}")

    def margins(p):
        f = fmag(np.asarray(p, float))
        return np.minimum(f - lo_req, hi_req - f)

    score = margins(grid_pts).min(axis=-1)
    if not widest or not np.any(score >= 0):  # the best worst margin
        p = grid_pts[int(np.argmax(score))]
        res = optimize.minimize(lambda q: -float(margins(q[None])[0].min()), p, method="Nelder-Mead",
                                bounds=bounds_box, options={"xatol": 1e-10, "fatol": 1e-12, "maxiter": 4000})
        p = res.x if -res.fun >= score.max() else p
    else:  # the widest bandwidth that meets every limit, refined by bisection on the corner between grid points
        ok = np.flatnonzero(score >= 0)
        p = grid_pts[ok[np.argmax(grid_pts[ok, 0])]].copy()
        step = grid_pts[1, 0] - grid_pts[0, 0] if structure == "first-order" else (box[1] - box[0]) / 160
        lo, hi = p[0], min(p[0] + step, box[1])
        for _ in range(50):
            mid = 0.5 * (lo + hi)
            q = p.copy()
            q[0] = mid
            lo, hi = (mid, hi) if margins(q[None])[0].min() >= 0 else (lo, mid)
        p[0] = lo
    m = margins(p[None])[0]
    if structure == "first-order":
        a = 10.0 ** p[0]
        F, params = control.tf([a], [1.0, a]), {"a": float(a)}
    else:
        wn, z = 10.0 ** p[0], float(p[1])
        F, params = control.tf([wn * wn], [1.0, 2 * z * wn, wn * wn]), {"omega_n": float(wn), "zeta": z}
    return PrefilterDesign(F=F, structure=structure, params=params, omega=w, margins=m, success=bool(m.min() >= -tol))
