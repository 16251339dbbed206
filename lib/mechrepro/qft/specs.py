"""QFT specifications: closed-loop magnitude limits over the plant set, and margins to weights.

A :class:`Spec` is one closed-loop requirement of the unity-feedback loop
``L = P G`` (controller ``G``, plant ``P``, prefilter ``F``), in the
notation of the MATLAB QFT toolbox's ``sisobnds`` (its ``ptype``, with ``H = 1``):

=====================  =========================  =====  =======================================
kind                   closed loop bounded        ptype  what it expresses
=====================  =========================  =====  =======================================
``stability``          ``|L/(1+L)| <= δ1``        1      robust margins (gain and phase margin)
``sensitivity``        ``|1/(1+L)| <= δ2``        2      output-disturbance rejection
``input_disturbance``  ``|P/(1+L)| <= δ3``        3      plant-input disturbance rejection
``control_effort``     ``|G/(1+L)| <= δ4``        4      control effort (from output disturbance
                                                         or sensor noise to the control signal)
``noise``              ``|L/(1+L)| <= δ6``        6      sensor noise to the output (bandwidth)
``tracking``           ``B_L <= |F L/(1+L)|``     7      2-DOF tracking between two models
                       ``<= B_U``
=====================  =========================  =====  =======================================

Every kind but tracking is a linear-fractional function ``(a + b L)/(c + d L)``
of the loop with plant-dependent coefficients, which is what makes its bound
a closed-form quadratic inequality (:mod:`mechrepro.qft.bounds`).

References
----------
- C. Borghesani, Y. Chait, O. Yaniv (2003), *QFT Frequency Domain Control
  Design Toolbox, User's Guide*, Terasoft, Table 1 (specification types) and
  ch. 3 (margins: lower gain margin ``1 + 1/W_s``, lower phase margin
  ``180° - acos(0.5/W_s² - 1)``).
- C. H. Houpis, S. J. Rasmussen, M. Garcia-Sanz (2006), *Quantitative
  Feedback Theory: Fundamentals and Applications*, 2nd ed., CRC Press, ch. 3.
"""

from __future__ import annotations

from dataclasses import dataclass

import control
import numpy as np

from ..validation import positive
from .frequency import check_omega, db, magnitude_spec

__all__ = ["KINDS", "Spec", "BandedWeight", "closed_loop", "disk_worst", "lft_coefficients",
           "margins_from_stability_spec", "radius_values", "stability_spec_from_margins"]

# kind -> (name used in verification reports, closed loop in words)
KINDS = {
    "stability": ("stability |T| (dB)", "|L/(1+L)|"),
    "sensitivity": ("sensitivity |S| (dB)", "|1/(1+L)|"),
    "input_disturbance": ("input disturbance |PS| (dB)", "|P/(1+L)|"),
    "control_effort": ("control effort |GS| (dB)", "|G/(1+L)|"),
    "noise": ("noise |T| (dB)", "|L/(1+L)|"),
    "tracking": ("tracking |FT| (dB)", "B_L <= |F L/(1+L)| <= B_U"),
    "general": ("general |(A+BG)/(C+DG)| (dB)", "|(A + B G)/(C + D G)|"),
}


def lft_coefficients(kind: str, P) -> tuple:
    """Coefficients ``(a, b, c, d)`` of a specification's closed loop ``(a + b L)/(c + d L)``.

    Parameters
    ----------
    kind : str
        One of the LFT kinds of :data:`KINDS` (all but ``tracking``).
    P : array_like
        Complex plant responses ``P_i(jω)`` (any shape).

    Returns
    -------
    tuple of numpy.ndarray
        ``a, b, c, d`` broadcastable to the shape of ``P``, with ``L = P G`` the plant's loop.

    Raises
    ------
    ValueError
        If ``kind`` is not one of the LFT kinds (``tracking`` is not one).

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, Table 1 (``sisobnds`` ptypes 1-6, ``H = 1``).

    Examples
    --------
    >>> a, b, c, d = lft_coefficients("sensitivity", [2.0 + 0j])
    >>> [complex(x.ravel()[0]) for x in (a, b, c, d)]
    [(1+0j), 0j, (1+0j), (1+0j)]
    """
    P = np.asarray(P, complex)
    one, zero = np.ones_like(P), np.zeros_like(P)
    if kind in ("stability", "noise"):
        return zero, one, one, one
    if kind == "sensitivity":
        return one, zero, one, one
    if kind == "input_disturbance":
        return P, zero, one, one
    if kind == "control_effort":
        return zero, 1.0 / P, one, one
    raise ValueError(f"kind must be one of {sorted(k for k in KINDS if k not in ('tracking', 'general'))}, "
                     f"got {kind!r}")


def _g_coefficients(kind: str, N, D) -> tuple:
    """``(a, b, c, d)`` of a spec's closed loop ``(a + b G)/(c + d G)`` for a plant ``N/D``: the coefficients of
    :func:`lft_coefficients` multiplied by ``D``, finite where the plant has a pole on the imaginary axis."""
    N, D = np.broadcast_arrays(np.asarray(N, complex), np.asarray(D, complex))
    zero = np.zeros_like(N)
    if kind in ("stability", "noise", "tracking"):
        return zero, N, D, N
    if kind == "sensitivity":
        return D, zero, D, N
    if kind == "input_disturbance":
        return N, zero, D, N
    if kind == "control_effort":
        return zero, D, D, N
    raise ValueError(f"kind must be one of {sorted(KINDS)}, got {kind!r}")


def _closed_loop_fraction(kind: str, N, D, Gn, Gd) -> np.ndarray:
    """A spec's closed loop from plant ``N/D`` and controller ``Gn/Gd`` values: ``(a Gd + b Gn)/(c Gd + d Gn)``."""
    a, b, c, d = _g_coefficients(kind, N, D)
    with np.errstate(all="ignore"):
        return (a * Gd + b * Gn) / (c * Gd + d * Gn)


def disk_worst(kind: str, N, D, Gn, Gd, radius) -> np.ndarray:
    """Worst closed-loop magnitude over a disk of plants ``P (1 + Δ)``, ``|Δ| <= r``: exact, in closed form.

    With ``P = N/D`` and ``G = Gn/Gd`` the closed loop of a kind is a Möbius map of Δ,
    ``(α + β Δ)/(γ + ε Δ)``, whose image of the disk ``|Δ| <= r`` is a disk; its largest modulus is
    ``(|α γ̄ - β ε̄ r²| + r |α ε - β γ|)/(|γ|² - r² |ε|²)``, infinite when the denominator can vanish
    (``|γ| <= r |ε|``: some plant of the disk has a closed-loop pole at that frequency).

    Parameters
    ----------
    kind : str
        A kind of :data:`KINDS` (``tracking`` bounds ``|T|`` itself).
    N, D : array_like
        Complex numerator and denominator values of the nominal plant ``P`` at ``s = jω`` (broadcast).
    Gn, Gd : array_like
        Complex numerator and denominator values of the controller (``Gd = 1`` for a response ``G``).
    radius : array_like
        ``r(ω) >= 0`` [-], the radius of the multiplicative uncertainty.

    Returns
    -------
    numpy.ndarray
        ``max_{|Δ|<=r} |closed loop|`` [-] (linear), ``inf`` where unbounded.

    Raises
    ------
    ValueError
        If ``kind`` is unknown.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 2 ("non-parametric uncertainty",
    ``sisobnds`` with a disk radius ``R``) and ch. 5 Example 3.

    Examples
    --------
    >>> round(float(disk_worst("stability", 1.0, 1.0, 1.0, 1.0, 0.5)), 6)   # L = 1 + Δ: at Δ = 0.5, 1.5/2.5
    0.6
    >>> Ls = 1 + 0.5 * np.exp(1j * np.linspace(0, 2 * np.pi, 100001))   # brute force on the disk's edge
    >>> round(float(np.max(np.abs(Ls / (1 + Ls)))), 6)
    0.6
    """
    N, D, Gn, Gd, r = np.broadcast_arrays(*(np.asarray(x, complex) for x in (N, D, Gn, Gd)),
                                          np.asarray(radius, float))
    r = r.real
    a0, b0, c0, d0 = _g_coefficients(kind, N, D)
    aN, bN, cN, dN = _g_coefficients(kind, N, np.zeros_like(D))  # the part proportional to N: P Δ
    alpha, beta = a0 * Gd + b0 * Gn, aN * Gd + bN * Gn
    gamma, eps = c0 * Gd + d0 * Gn, cN * Gd + dN * Gn
    den = np.abs(gamma) ** 2 - r ** 2 * np.abs(eps) ** 2
    with np.errstate(all="ignore"):
        out = (np.abs(alpha * np.conj(gamma) - beta * np.conj(eps) * r ** 2)
               + r * np.abs(alpha * eps - beta * gamma)) / den
    return np.where(den > 0, out, np.inf)


def radius_values(radius, omega, n_plants: int) -> np.ndarray:
    """The disk radius ``r_i(ω)`` of each plant at some frequencies.

    Parameters
    ----------
    radius : float, callable, control LTI or sequence
        One radius for all plants (a number, a callable of ω [rad/s] or an LTI system ``R`` giving
        ``|R(jω)|``), or a sequence of those, one per plant (the toolbox's ``R`` per plant element).
    omega : array_like
        Frequencies [rad/s].
    n_plants : int
        Number of plants.

    Returns
    -------
    numpy.ndarray
        (n_w, n_plants) radii [-], >= 0.

    Raises
    ------
    ValueError
        If a radius is negative or not finite, or a sequence does not have one entry per plant.

    Examples
    --------
    >>> radius_values([0.1, 0.05], [1.0, 2.0], 2).tolist()
    [[0.1, 0.05], [0.1, 0.05]]
    """
    w = check_omega(omega)

    def one(x):
        if isinstance(x, control.LTI):
            v = np.abs(np.asarray(x(1j * w), complex)).reshape(w.shape)
        elif callable(x):
            v = np.abs(np.broadcast_to(np.asarray(x(w), complex), w.shape))
        else:
            v = np.broadcast_to(np.asarray(x, float), w.shape)
        v = np.asarray(v, float)
        if not np.all(np.isfinite(v) & (v >= 0)):
            raise ValueError(f"an uncertainty radius must be finite and >= 0 at every frequency, got {v.tolist()}")
        return v

    if isinstance(radius, list | tuple) or (isinstance(radius, np.ndarray) and radius.ndim == 1):
        if len(radius) != n_plants:
            raise ValueError(f"radius has {len(radius)} entries for {n_plants} plants: give one per plant or one "
                             "for all")
        return np.column_stack([one(x) for x in radius])
    return np.repeat(one(radius)[:, None], n_plants, axis=1)


def closed_loop(kind: str, P, L) -> np.ndarray:
    """The closed-loop response a specification bounds, from plant and loop responses.

    Parameters
    ----------
    kind : str
        A kind of :data:`KINDS`; for ``tracking`` the result is ``T = L/(1+L)``
        (the prefilter is applied by the caller).
    P, L : array_like
        Complex plant ``P(jω)`` and loop ``L(jω) = P(jω) G(jω)`` responses (broadcast).

    Returns
    -------
    numpy.ndarray
        Complex closed-loop response.

    Raises
    ------
    ValueError
        If ``kind`` is not a key of :data:`KINDS`.

    Examples
    --------
    >>> complex(closed_loop("stability", 1.0, 1.0))
    (0.5+0j)
    """
    P, L = np.broadcast_arrays(np.asarray(P, complex), np.asarray(L, complex))
    if kind == "tracking":
        return L / (1.0 + L)
    a, b, c, d = lft_coefficients(kind, P)
    return (a + b * L) / (c + d * L)


@dataclass(frozen=True, eq=False)
class Spec:
    """One QFT specification over the plant set.

    Parameters
    ----------
    kind : str
        A key of :data:`KINDS`.
    weight : float, array_like, callable, control LTI or tuple
        The linear magnitude limit (δ) [-]: a scalar, one value per frequency of
        ``omega``, a callable of ω [rad/s] or an LTI system ``W`` (``|W(jω)|``);
        for ``tracking`` the pair ``(upper, lower)`` of tracking models B_U, B_L
        (same forms).
    band : tuple of float, optional
        ``(lo, hi)`` [rad/s] where the specification applies; None means every
        frequency for ``stability`` and the range of ``omega`` for the others.
    omega : array_like, optional
        The frequencies [rad/s] the specification was stated at: those of an
        array weight (interpolated in dB over log ω between them) and, without
        ``band``, the band's ends.
    radius : float, callable, control LTI or sequence, optional
        Non-parametric (disk) uncertainty: the specification must hold for every plant ``P_i (1 + Δ)``
        with ``|Δ(jω)| <= r_i(ω)`` (see :func:`radius_values`; the toolbox's ``R`` argument). Bounds and
        verification then use the exact worst case over each disk (:func:`disk_worst`). Not for tracking.
    hardware : float, array_like, callable or control LTI, optional
        Loop hardware ``H`` (sensor, actuator, ...) *included in the plants of the templates*: the loop is
        ``L = P H G`` with the templates holding ``P H``, as the toolbox's demos pass ``L = P*M*A*S``. The
        closed loops that hold ``P`` alone (toolbox Table 1 with ``H``) are then met by scaling the weight:
        ``input_disturbance`` ``|P/(1 + L)| <= δ`` is ``|P H/(1 + L)| <= δ |H|`` and ``noise`` (ptype 6,
        ``|P G/(1 + L)|``) is ``|L/(1 + L)| <= δ |H|``; the other kinds do not involve ``P`` apart from ``L``.
        Not for tracking.
    plant_weights : array_like, optional
        (n_p,) positive factors [-] of the weight for each plant (the toolbox's per-plant ``Ws``: a column of
        weights, one per plant element): plant ``i`` must meet ``δ(ω) w_i``.
    coefficients : callable, optional
        For ``kind="general"`` (and only then): ``coefficients(P, omega)`` -> ``(A, B, C, D)``, complex arrays
        of shape (n_p,) for the plant responses ``P`` (n_p,) of the templates at one frequency ``omega``
        [rad/s]; the specification is ``|(A + B G)/(C + D G)| <= δ`` for the controller ``G`` (the toolbox's
        ``genbnds``/``chkgen``, ptype 10). Bounds (:func:`~mechrepro.qft.bounds.spec_bound`), verification
        and the design search all check it.
    prefiltered : bool
        The closed loop is seen through the prefilter ``F`` (the toolbox's ``pfshape``/``chksiso`` with ``F``):
        ``|F X| <= δ`` for the kind's closed loop ``X``. :func:`~mechrepro.qft.verification.verify` applies
        its ``F`` to it and :func:`~mechrepro.qft.design.shape_prefilter` designs ``F`` for it; the bounds on
        the loop are those with ``F = 1`` (the loop is designed first, as the manual's two-step design; for a
        known ``F`` divide the weight by ``|F|``). Tracking always involves ``F`` and does not take it.
    label : str, optional
        The specification's name in verification reports (default from the kind, see :attr:`name`): needed
        to tell apart several specifications of one kind, e.g. the general-form specs of a cascade.

    Raises
    ------
    ValueError
        For an unknown kind, a malformed band or weight.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, Table 1 and ch. 6 (``sisobnds``); Houpis,
    Rasmussen and Garcia-Sanz (2006), *Quantitative Feedback Theory*, ch. 3 (performance specifications).

    Examples
    --------
    >>> sp = Spec("sensitivity", 0.5, band=(0.1, 10.0))
    >>> sp.name, sp.applies([0.01, 1.0]).tolist()
    ('sensitivity |S| (dB)', [False, True])
    """

    kind: str
    weight: object
    band: tuple | None = None
    omega: np.ndarray | None = None
    radius: object = None
    hardware: object = None
    plant_weights: np.ndarray | None = None
    coefficients: object = None
    label: str | None = None
    prefiltered: bool = False

    def __post_init__(self):
        if not isinstance(self.prefiltered, bool | np.bool_):
            raise ValueError(f"prefiltered must be True or False, got {self.prefiltered!r}")
        if self.prefiltered and self.kind == "tracking":
            raise ValueError("a tracking spec always involves the prefilter: prefiltered is for the other kinds")
        if self.label is not None and not (isinstance(self.label, str) and self.label.strip()):
            raise ValueError(f"label must be a non-empty string, got {self.label!r}")
        if (self.kind == "general") != (self.coefficients is not None):
            raise ValueError("a general spec needs coefficients(P, omega) -> (A, B, C, D), and only it takes them")
        if self.coefficients is not None and not callable(self.coefficients):
            raise ValueError("coefficients must be a callable (P, omega) -> (A, B, C, D)")
        if self.kind == "general" and (self.radius is not None or self.hardware is not None):
            raise ValueError("a general spec takes neither radius nor hardware: write them into A, B, C, D")
        for label, value in (("disk uncertainty (radius)", self.radius), ("loop hardware", self.hardware),
                             ("plant_weights", self.plant_weights)):
            if value is not None and self.kind == "tracking":
                raise ValueError(f"{label} is supported for the closed-loop magnitude kinds, not for tracking")
        if self.plant_weights is not None:
            pw = np.atleast_1d(np.asarray(self.plant_weights, float))
            if pw.ndim != 1 or not np.all(np.isfinite(pw) & (pw > 0)):
                raise ValueError(f"plant_weights must be a 1-D array of positive factors, got {self.plant_weights!r}")
            object.__setattr__(self, "plant_weights", pw)
        if self.kind not in KINDS:
            raise ValueError(f"kind must be one of {sorted(KINDS)}, got {self.kind!r}")
        if self.omega is not None:
            object.__setattr__(self, "omega", check_omega(self.omega, "spec omega"))
        if self.band is not None:
            lo, hi = (float(x) for x in self.band)
            if not (0 <= lo <= hi and np.isfinite(lo)):
                raise ValueError(f"band must be (lo, hi) rad/s with 0 <= lo <= hi, got {self.band!r}")
            object.__setattr__(self, "band", (lo, hi))
        if self.kind == "tracking":
            if not (isinstance(self.weight, tuple | list) and len(self.weight) == 2):
                raise ValueError("a tracking spec's weight must be the pair (upper, lower) of tracking models")
            object.__setattr__(self, "weight", tuple(self.weight))
        if self.omega is not None:  # evaluate once: a bad weight fails here, not in a design
            self.limits(self.omega)

    @property
    def name(self) -> str:
        """The name of the specification in verification reports (e.g. ``'stability |T| (dB)'``, or its label)."""
        return self.label if self.label is not None else KINDS[self.kind][0]

    @property
    def frequency_range(self) -> tuple[float, float]:
        """``(lo, hi)`` rad/s where the specification applies (``(0, inf)`` for all frequencies)."""
        if self.band is not None:
            return self.band
        if self.kind == "stability" or self.omega is None:
            return (0.0, np.inf)
        return (float(self.omega.min()), float(self.omega.max()))

    def applies(self, omega) -> np.ndarray:
        """Where the specification applies.

        Parameters
        ----------
        omega : array_like
            Frequencies [rad/s].

        Returns
        -------
        numpy.ndarray
            Boolean mask, True inside :attr:`frequency_range` (ends included, relative tolerance 1e-12).
        """
        w = np.asarray(omega, float)
        lo, hi = self.frequency_range
        return (w >= lo * (1 - 1e-12)) & (w <= hi * (1 + 1e-12))

    def _mag(self, label, value, omega):
        return magnitude_spec(label, value, omega, given_omega=self.omega)

    def limits(self, omega) -> tuple[np.ndarray, np.ndarray]:
        """Allowed range of the closed-loop magnitude [dB].

        Parameters
        ----------
        omega : array_like
            Frequencies [rad/s].

        Returns
        -------
        lo_db, hi_db : numpy.ndarray
            ``-inf`` and ``20 log10 δ`` [dB] for the LFT kinds; ``|B_L|`` and ``|B_U|``
            [dB] for tracking.

        Raises
        ------
        ValueError
            If ``omega`` is not a non-empty 1-D array of positive finite frequencies, or the weight cannot be
            evaluated there as a positive finite magnitude.

        Examples
        --------
        >>> s = control.tf("s")
        >>> lo, hi = Spec("sensitivity", s / (s + 1)).limits([1.0])   # |jω/(jω + 1)| = 1/sqrt(2) at 1 rad/s
        >>> lo.tolist(), hi.round(4).tolist()
        ([-inf], [-3.0103])
        """
        w = check_omega(omega)
        if self.kind == "tracking":
            upper, lower = self.weight
            hi, lo = db(self._mag("upper", upper, w)), db(self._mag("lower", lower, w))
            return lo, hi
        hi = db(self._mag("delta", self.weight, w))
        if self.hardware is not None and self.kind in ("input_disturbance", "noise"):
            hi = hi + db(self._mag("hardware", self.hardware, w))  # |P X| <= δ  <=>  |P H X| <= δ |H|
        return np.full(w.shape, -np.inf), hi

    def plant_limits_db(self, omega, n_plants: int) -> np.ndarray:
        """Upper limit of each plant's closed-loop magnitude [dB], the per-plant weights included.

        Parameters
        ----------
        omega : array_like
            Frequencies [rad/s].
        n_plants : int
            Number of plants (must match :attr:`plant_weights` when given).

        Returns
        -------
        numpy.ndarray
            (n_w, n_plants) ``20 log10(δ(ω) w_i)`` [dB] (the upper limit of :meth:`limits` for every plant
            without per-plant weights).

        Raises
        ------
        ValueError
            If the spec is a tracking one, or :attr:`plant_weights` has not ``n_plants`` entries.

        Examples
        --------
        >>> Spec("stability", 1.0, plant_weights=[1.0, 10.0]).plant_limits_db([1.0], 2).tolist()
        [[0.0, 20.0]]
        """
        if self.kind == "tracking":
            raise ValueError("plant_limits_db is defined for the closed-loop magnitude kinds, not tracking")
        hi = self.limits(omega)[1][:, None]
        if self.plant_weights is None:
            return np.repeat(hi, int(n_plants), axis=1)
        if self.plant_weights.size != int(n_plants):
            raise ValueError(f"the spec has {self.plant_weights.size} plant_weights for {n_plants} plants")
        return hi + db(self.plant_weights)[None, :]

    def allowed_spread_db(self, omega) -> np.ndarray:
        """Tracking: the allowed spread of the closed loops over the plants.

        Parameters
        ----------
        omega : array_like
            Frequencies [rad/s].

        Returns
        -------
        numpy.ndarray
            ``|B_U|dB - |B_L|dB`` [dB] (must be positive for a feasible spec).

        Raises
        ------
        ValueError
            If the specification is not a tracking one, or as :meth:`limits`.

        Examples
        --------
        >>> sp = Spec("tracking", (2.0, 0.5))
        >>> sp.allowed_spread_db([1.0]).round(4).tolist()   # 20 log10(2/0.5)
        [12.0412]
        """
        if self.kind != "tracking":
            raise ValueError("allowed_spread_db is defined for tracking specs only")
        lo, hi = self.limits(omega)
        return hi - lo

    def describe(self) -> str:
        """A one-line description, e.g. ``'stability |L/(1+L)| <= 1.2'``.

        Returns
        -------
        str
            The kind, its closed loop and the weight (a number, a band, ``|W(jw)|`` or ``delta(w)``).

        Examples
        --------
        >>> Spec("input_disturbance", 0.1).describe()
        'input_disturbance |P/(1+L)| <= 0.1'
        """
        if self.kind == "tracking":
            return "tracking B_L <= |F T| <= B_U"
        w = self.weight
        if isinstance(w, BandedWeight):
            txt = f"{w.inside:g} on {w.band[0]:g}..{w.band[1]:g} rad/s, {w.outside:g} elsewhere"
        elif isinstance(w, control.LTI):
            txt = "|W(jw)|"
        elif callable(w) or np.ndim(w) > 0:
            txt = "delta(w)"
        else:
            txt = f"{float(w):g}"
        disk = "" if self.radius is None else " for every P (1 + Delta), |Delta| <= R(w)"
        per = "" if self.plant_weights is None else " x w_i per plant"
        hw = "" if self.hardware is None else " (hardware H in the loop)"
        return f"{self.kind} {KINDS[self.kind][1]} <= {txt}{per}{disk}{hw}"


def stability_spec_from_margins(gain_margin_db: float | None = None, phase_margin_deg: float | None = None, *,
                                kind: str = "stability") -> float:
    """The largest weight δ whose robust-margin spec guarantees the given gain and phase margins.

    ``|L/(1+L)| <= δ`` keeps the loop outside the M-circle of δ, which guarantees
    a gain margin of at least ``1 + 1/δ`` and a phase margin of at least
    ``2 asin(1/(2δ))``; ``|1/(1+L)| <= δ`` (``kind="sensitivity"``) keeps it
    outside the circle of radius ``1/δ`` about -1: gain margin at least
    ``δ/(δ - 1)``, phase margin at least ``2 asin(1/(2δ))``.

    Parameters
    ----------
    gain_margin_db : float, optional
        Required gain margin [dB] (> 0).
    phase_margin_deg : float, optional
        Required phase margin [deg] (0 < PM < 180).
    kind : str
        ``"stability"`` (complementary sensitivity, the toolbox's ptype 1) or ``"sensitivity"`` (ptype 2).

    Returns
    -------
    float
        δ [-] (linear), the minimum over the margins given.

    Raises
    ------
    ValueError
        If no margin is given or a margin is out of range.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), ch. 3: lower gain margin ``1 + W_s^{-1}``,
    lower phase margin ``180° - acos(0.5 W_s^{-2} - 1)`` (equal to ``2 asin(1/(2 W_s))``).

    Examples
    --------
    >>> round(stability_spec_from_margins(gain_margin_db=20 * np.log10(2.0)), 12)   # GM of 2 needs delta = 1
    1.0
    >>> round(stability_spec_from_margins(phase_margin_deg=60.0), 12)   # 2 asin(1/2) = 60 deg
    1.0
    >>> round(stability_spec_from_margins(20 * np.log10(2.0), 90.0), 4)   # the stricter of 1 and 1/sqrt(2)
    0.7071
    """
    if gain_margin_db is None and phase_margin_deg is None:
        raise ValueError("give gain_margin_db, phase_margin_deg or both")
    if kind not in ("stability", "sensitivity"):
        raise ValueError(f"kind must be 'stability' or 'sensitivity', got {kind!r}")
    deltas = []
    if gain_margin_db is not None:
        g = 10.0 ** (float(positive("gain_margin_db", gain_margin_db)) / 20.0)
        deltas.append(1.0 / (g - 1.0) if kind == "stability" else g / (g - 1.0))
    if phase_margin_deg is not None:
        pm = float(positive("phase_margin_deg", phase_margin_deg))
        if pm >= 180.0:
            raise ValueError(f"phase_margin_deg must be below 180, got {phase_margin_deg!r}")
        deltas.append(1.0 / (2.0 * np.sin(np.radians(pm) / 2.0)))
    return float(min(deltas))


def margins_from_stability_spec(delta: float, *, kind: str = "stability") -> tuple[float, float]:
    """Gain margin (dB) and phase margin (deg) guaranteed by ``|T| <= δ`` (or ``|S| <= δ``).

    Parameters
    ----------
    delta : float
        Linear weight δ [-] (> 0; > 1 for ``kind="sensitivity"``).
    kind : str
        ``"stability"`` or ``"sensitivity"``, as in :func:`stability_spec_from_margins`.

    Returns
    -------
    gain_margin_db, phase_margin_deg : float
        The lower margins [dB] and [deg] (a phase margin of 180 deg means no limit).

    Raises
    ------
    ValueError
        If ``delta`` is not finite and positive (or not above 1 for ``kind="sensitivity"``), or ``kind`` is
        neither ``"stability"`` nor ``"sensitivity"``.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 3 (lower gain margin ``1 + 1/W_s``,
    lower phase margin ``180° - acos(0.5/W_s² - 1)``).

    Examples
    --------
    >>> gm, pm = margins_from_stability_spec(1.0)   # |T| <= 1: GM >= 2 (6.02 dB), PM >= 60 deg
    >>> round(10 ** (gm / 20), 6), round(pm, 6)
    (2.0, 60.0)
    >>> gm, pm = margins_from_stability_spec(2.0, kind="sensitivity")   # |S| <= 2: GM >= 2, PM >= 29 deg
    >>> round(10 ** (gm / 20), 6), round(pm, 2)
    (2.0, 28.96)
    """
    d = float(positive("delta", delta))
    if kind == "stability":
        gm = 1.0 + 1.0 / d
    elif kind == "sensitivity":
        if d <= 1:
            raise ValueError(f"|S| <= delta needs delta > 1 for a finite gain margin, got {delta!r}")
        gm = d / (d - 1.0)
    else:
        raise ValueError(f"kind must be 'stability' or 'sensitivity', got {kind!r}")
    pm = 180.0 if 2 * d <= 1 else float(np.degrees(2.0 * np.arcsin(1.0 / (2.0 * d))))
    return float(20.0 * np.log10(gm)), pm


@dataclass(frozen=True)
class BandedWeight:
    """A weight that is ``inside`` over a band of frequencies and ``outside`` elsewhere (a callable of ω).

    For instance robust margins ``|T| <= 1.3`` over a specification band and a looser
    ``|T| <= 3`` (a gain margin of at least 2.5 dB) at every other frequency, so that the
    design keeps a margin where the band's specification says nothing.

    Parameters
    ----------
    inside, outside : float
        Linear weights [-] (> 0) inside and outside the band.
    band : tuple of float
        ``(lo, hi)`` [rad/s], inclusive.

    Raises
    ------
    ValueError
        If a weight is not finite and positive, or ``band`` is not ``(lo, hi)`` with ``0 <= lo <= hi``.

    Examples
    --------
    >>> w = BandedWeight(1.3, 3.0, (0.01, 150.0))
    >>> w(np.array([1.0, 150.0, 300.0])).tolist()
    [1.3, 1.3, 3.0]
    """

    inside: float
    outside: float
    band: tuple

    def __post_init__(self):
        positive("inside", self.inside)
        positive("outside", self.outside)
        lo, hi = (float(x) for x in self.band)
        if not (0 <= lo <= hi):
            raise ValueError(f"band must be (lo, hi) rad/s with 0 <= lo <= hi, got {self.band!r}")
        object.__setattr__(self, "band", (lo, hi))

    def __call__(self, omega) -> np.ndarray:
        w = np.asarray(omega, float)
        lo, hi = self.band
        inside = (w >= lo * (1 - 1e-12)) & (w <= hi * (1 + 1e-12))
        return np.where(inside, float(self.inside), float(self.outside))
