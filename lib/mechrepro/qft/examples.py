"""Published QFT problems and the whole design pipeline in one call.

- :func:`qftex1`: the main example of the MATLAB QFT toolbox (Borghesani, Chait
  and Yaniv): ``P = k/((s + a)(s + b))``, ``k ∈ [1, 10]``, ``a ∈ [1, 5]``,
  ``b ∈ [20, 30]``; robust margins ``|T| <= 1.2``, output-disturbance rejection
  ``|S| <= |W2|`` for ω <= 10 rad/s, input-disturbance rejection ``|P S| <= 0.01``
  for ω <= 50 rad/s; the published controller
  ``G = 379 (s/42 + 1)/(s²/247² + s/247 + 1)``.
- :func:`qftex2`: its 2-DOF tracking example: ``P = k a/(s(s + a))``,
  ``k, a ∈ [1, 10]``; ``|T| <= 1.2`` and tracking between two models for
  ω <= 10 rad/s; the published controller and prefilter.
- :func:`qftex3`: non-parametric (disk) uncertainty ``P0 (1 + Δ)``, ``|Δ(jω)| <= |R(jω)|``,
  ``P0 = 10/(s(0.1 s + 1))``; ``|T| <= 1.2`` and ``|S| <= 0.089 ω²`` for ω <= 5 rad/s.
- :func:`qftex6`: missile stabilisation: three plants with loop hardware (servo, amplifier, rate gyro),
  per-plant weights and a disk of uncertainty per plant.
- :func:`qftex8`: the outer stage of an outer-inner cascaded design, with a general-form
  (``genbnds``) output-disturbance specification over the products of two plant sets.
- :func:`qftex8_inner`: its inner stage, the inner controller designed against both loops' specifications
  (template arithmetic, :func:`~mechrepro.qft.arithmetic.outer_inner`).
- :func:`qftex11`: active vibration isolation: a measured (FRD) plant.
- :func:`qftex5`: the ACC benchmark ``k/(s²(s² + 2k))``, ``k ∈ [0.5, 2]``, a plant set
  with undamped modes; ``|T| <= 2.25``.
- :func:`solve`: bounds, loop shaping, prefilter and verification of a
  :class:`Problem`.

The problem data are transcribed from the toolbox's demo files and manual
(inputs of the examples, used by the tests to check this package against
the toolbox's published analysis).

References
----------
C. Borghesani, Y. Chait, O. Yaniv (2003), *QFT Frequency Domain Control Design
Toolbox, User's Guide*, Terasoft: ch. 3 (the main example, Figs. 11-29) and
ch. 5 (Examples 1, 2, 3, 5, 6, 8 and 11); demo files ``qftex1.m``, ``qftex2.m``, ``qftex3.m``,
``qftex5.m``, ``qftex6.m``, ``qftex8.m`` and ``qftex11.m``
(public copy: github.com/oygx210/QFT, ``QFTDemos/``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import control
import numpy as np

from .arithmetic import outer_inner
from .bounds import Bounds, compute_bounds
from .design import ControllerDesign, PrefilterDesign, design_controller, design_prefilter
from .frequency import check_omega
from .plants import Templates, plant_set
from .specs import Spec
from .verification import Verification, verify

__all__ = ["Problem", "Solution", "qftex1", "qftex1_plants", "qftex2", "qftex3", "qftex5", "qftex6", "qftex8",
           "qftex8_inner", "qftex11", "solve"]


@dataclass(frozen=True, eq=False)
class Problem:
    """A QFT design problem: the plant set, the specifications and the design frequencies.

    Parameters
    ----------
    name : str
        Short name.
    plants : Templates
        The plant set (its frequencies are the design frequencies).
    specs : sequence of Spec
        The specifications.
    published : dict
        Published design, if any: ``G`` (controller) and ``F`` (prefilter) as transfer functions.
    reference : str
        Where the problem is published.

    Raises
    ------
    ValueError
        If ``plants`` is not a Templates or ``specs`` is empty or not made of Spec.
    """

    name: str
    plants: Templates
    specs: tuple
    published: dict = field(default_factory=dict)
    reference: str = ""

    def __post_init__(self):
        if not isinstance(self.plants, Templates):
            raise ValueError(f"plants must be a qft Templates, got {type(self.plants).__name__}")
        specs = tuple(self.specs)
        if not specs or not all(isinstance(s, Spec) for s in specs):
            raise ValueError("specs must be a non-empty sequence of qft.Spec")
        object.__setattr__(self, "specs", specs)

    @property
    def omega(self) -> np.ndarray:
        """The design frequencies, rad/s."""
        return self.plants.omega

    def spec(self, kind: str) -> Spec:
        """The specification of a kind (ValueError if there is none).

        Parameters
        ----------
        kind : str
            A :class:`~mechrepro.qft.specs.Spec` kind (``"stability"``, ``"sensitivity"``, ``"tracking"``, ...).

        Returns
        -------
        Spec
            The first specification of that kind.

        Raises
        ------
        ValueError
            When the problem has no specification of that kind.

        Examples
        --------
        >>> p = qftex1()
        >>> p.spec("sensitivity").kind
        'sensitivity'
        >>> p.spec("tracking")
        Traceback (most recent call last):
        ...
        ValueError: problem 'qftex1' has no tracking specification
        """
        for s in self.specs:
            if s.kind == kind:
                return s
        raise ValueError(f"problem {self.name!r} has no {kind} specification")


@dataclass(frozen=True, eq=False)
class Solution:
    """Result of :func:`solve`: bounds, controller, prefilter and the final verification.

    Parameters
    ----------
    problem : Problem
        The problem solved.
    bounds : Bounds
        The bounds at the problem's design frequencies.
    design : ControllerDesign
        The loop-shaping result (with its own dense bounds and verification).
    prefilter : PrefilterDesign or None
        The prefilter (problems with a tracking specification).
    verification : Verification
        Every specification with the controller and the prefilter (tracking as the
        band ``B_L <= |F T| <= B_U``), and the step responses when times were given.
    """

    problem: Problem
    bounds: Bounds
    design: ControllerDesign
    prefilter: PrefilterDesign | None
    verification: Verification

    @property
    def success(self) -> bool:
        """True if the design succeeded and the final verification passed."""
        return bool(self.design.success and self.verification.passed)

    def summary(self) -> str:
        """The design's and the final verification's reports.

        Returns
        -------
        str
            A first line ``QFT solution of <name>: PASSED`` (or ``FAILED``), then the controller design's,
            the prefilter's (if any) and the final verification's summaries, one block each.
        """
        parts = [f"QFT solution of {self.problem.name}: {'PASSED' if self.success else 'FAILED'}",
                 self.design.summary()]
        if self.prefilter is not None:
            parts.append(self.prefilter.summary())
        parts.append("final " + self.verification.summary())
        return "\n".join(parts)

    def __str__(self) -> str:
        return self.summary()


def solve(problem: Problem, structure="pi-pole", *, phase_step: float = 2.0, prefilter: str | None = "second-order",
          t=None, verify_options: dict | None = None, **design_options) -> Solution:
    """Bounds, loop shaping, prefilter and verification of a problem in one call.

    Parameters
    ----------
    problem : Problem
        The plant set, the specifications and the design frequencies.
    structure : str, tuple, dict or Structure
        Controller structure (:func:`~mechrepro.qft.controllers.as_structure`).
    phase_step : float
        Phase grid of the bounds, deg.
    prefilter : str or None
        Prefilter structure for a tracking specification (``"first-order"`` or
        ``"second-order"``); None: no prefilter.
    t : array_like, optional
        Times (s) for the step-envelope check of the final verification.
    verify_options : dict, optional
        Keywords of :func:`~mechrepro.qft.verification.verify` for the final verification.
    **design_options : dict
        Keywords of :func:`~mechrepro.qft.design.design_controller` (``n_omega``,
        ``gain_range``, ``seed``, ``maxiter``, ...).

    Returns
    -------
    Solution
        The bounds, the controller and prefilter designs and the final verification.

    Raises
    ------
    ValueError
        When ``problem`` is not a :class:`Problem`, and for options the design functions reject.

    Examples
    --------
    >>> sol = solve(qftex1(), "zero-complex-pole", n_omega=12, maxiter=100)
    >>> sol.success, sol.design.structure.describe()
    (True, '1 zero, 1 complex pole pair')
    """
    if not isinstance(problem, Problem):
        raise ValueError(f"problem must be a qft Problem, got {type(problem).__name__}")
    bounds = compute_bounds(problem.plants, problem.specs, phase_step=phase_step)
    design = design_controller(problem.plants, bounds, structure, **design_options)
    pre = None
    F = None
    tracking = [s for s in problem.specs if s.kind == "tracking"]
    if tracking and prefilter is not None:
        sp = tracking[0]
        upper, lower = sp.weight
        w_t = check_omega(problem.omega[sp.applies(problem.omega)], "tracking frequencies")
        pre = design_prefilter(problem.plants, design.G, upper, lower, w_t, structure=prefilter)
        F = pre.F
    check = verify(problem.plants, design.G, F, specs=problem.specs, t=t, **(verify_options or {}))
    return Solution(problem=problem, bounds=bounds, design=design, prefilter=pre, verification=check)


# ----------------------------------------------------------------------------- qftex1


def qftex1_plants(n_edge: int = 10) -> list:
    """The plant set of ``qftex1``: ``k/((s + a)(s + b))`` along the boundary of the parameter box.

    Parameters
    ----------
    n_edge : int
        Cases per edge: 10 gives the 40 plants of the bound computation, 25 the 100
        plants of the manual's analysis.

    Returns
    -------
    list of control.TransferFunction
        In the demo's order: ``k = 10, b = 20, a`` from 1 to 5; ``k = 1, b = 30, a``
        from 1 to 5; ``b = 30, a = 5, k`` from 1 to 10; ``b = 20, a = 1, k`` from 1 to 10.
        The nominal plant (``k = 1, a = 5, b = 30``) is index ``2 n_edge`` (the demo's ``nompt = 21``).

    Raises
    ------
    ValueError
        When ``n_edge`` is below 2.

    Examples
    --------
    >>> P = qftex1_plants()
    >>> len(P), float(P[20].dcgain()) == 1 / 150
    (40, True)
    """
    n = int(n_edge)
    if n < 2:
        raise ValueError(f"n_edge must be >= 2, got {n_edge!r}")
    cases = ([(10.0, a, 20.0) for a in np.linspace(1, 5, n)] + [(1.0, a, 30.0) for a in np.linspace(1, 5, n)]
             + [(k, 5.0, 30.0) for k in np.linspace(1, 10, n)] + [(k, 1.0, 20.0) for k in np.linspace(1, 10, n)])
    return [control.tf([k], [1.0, a + b, a * b]) for k, a, b in cases]


def qftex1(n_edge: int = 10, omega: Sequence[float] = (0.1, 5.0, 10.0, 100.0)) -> Problem:
    """The main example of the QFT toolbox (``qftex1``): plant set, specifications, design frequencies.

    Parameters
    ----------
    n_edge : int
        Plant cases per edge of the parameter box (:func:`qftex1_plants`).
    omega : sequence of float
        Design frequencies, rad/s (the demo's ``w = [0.1, 5, 10, 100]``).

    Returns
    -------
    Problem
        Specs: ``stability`` ``|T| <= 1.2`` at all frequencies; ``sensitivity``
        ``|S| <= |W2(jω)|``, ``W2 = 0.02 (s³ + 64 s² + 748 s + 2400)/(s² + 14.4 s + 169)``,
        for ω in [0, 10] rad/s; ``input_disturbance`` ``|P S| <= 0.01`` for ω in
        [0, 50] rad/s. ``published["G"]`` is the manual's strictly proper controller
        ``379 (s/42 + 1)/(s²/247² + s/247 + 1)``, ``published["G_proper"]`` the demo's
        alternative ``379 (s/42 + 1)/(s/165 + 1)``.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), ch. 3 and ch. 5 Example 1; ``qftex1.m``.

    Examples
    --------
    >>> pb = qftex1()
    >>> pb.plants.n_plants, pb.plants.nominal_index, [s.kind for s in pb.specs]
    (40, 20, ['stability', 'sensitivity', 'input_disturbance'])
    """
    s = control.tf("s")
    W2 = 0.02 * (s ** 3 + 64 * s ** 2 + 748 * s + 2400) / (s ** 2 + 14.4 * s + 169)
    plants = plant_set(qftex1_plants(n_edge), check_omega(omega), nominal=2 * int(n_edge))
    specs = (Spec("stability", 1.2), Spec("sensitivity", W2, band=(0.0, 10.0)),
             Spec("input_disturbance", 0.01, band=(0.0, 50.0)))
    G = 379 * (s / 42 + 1) / (s ** 2 / 247 ** 2 + s / 247 + 1)
    G_proper = 379 * (s / 42 + 1) / (s / 165 + 1)
    return Problem("qftex1", plants, specs, published={"G": G, "G_proper": G_proper},
                   reference="Borghesani, Chait, Yaniv (2003), QFT Toolbox User's Guide, ch. 3; qftex1.m")


# ----------------------------------------------------------------------------- qftex2


def qftex2(omega: Sequence[float] = (0.1, 0.5, 1.0, 2.0, 10.0, 15.0, 100.0)) -> Problem:
    """The 2-DOF tracking example of the QFT toolbox (``qftex2``).

    Parameters
    ----------
    omega : sequence of float
        Design frequencies, rad/s (the demo's ``w``; tracking bounds at the first five).

    Returns
    -------
    Problem
        14 plants ``k a/(s(s + a))`` on the boundary of ``k, a ∈ [1, 10]``, nominal
        ``k = a = 1``; specs ``stability`` ``|T| <= 1.2`` at all frequencies and
        ``tracking`` between ``B_L = 120/(s³ + 17 s² + 82 s + 120)`` and
        ``B_U = 0.6584 (s + 30)/(s² + 4 s + 19.752)`` for ω <= 10 rad/s (the demo's code;
        the manual's text prints 0.6854 and 828, typos: with them the models would not
        have unit DC gain, or the lower one would be far faster than the upper). Published:
        ``G = (3.0787e6 s² + 3.5365e8 s + 3.8529e8)/(s³ + 1.5288e3 s² + 1.0636e6 s + 4.2810e7)``
        and ``F = 1/(s²/16 + 0.35 s + 1)``.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), ch. 5 Example 2; ``qftex2.m``; after
    Horowitz (1993), ch. 21.

    Examples
    --------
    >>> pb = qftex2()
    >>> pb.plants.n_plants, round(float(pb.spec("tracking").weight[0].dcgain()), 4)
    (14, 1.0)
    """
    s = control.tf("s")
    cases = ([(k, 1.0) for k in (1, 2.5, 6, 10)] + [(k, 10.0) for k in (1, 2.5, 6, 10)]
             + [(1.0, a) for a in (1.5, 3, 6)] + [(10.0, a) for a in (1.5, 3, 6)])
    plants = plant_set([control.tf([k * a], [1.0, a, 0.0]) for k, a in cases], check_omega(omega), nominal=0)
    upper = 0.6584 * (s + 30) / (s ** 2 + 4 * s + 19.752)
    lower = control.tf([120.0], [1.0, 17.0, 82.0, 120.0])
    specs = (Spec("stability", 1.2), Spec("tracking", (upper, lower), band=(0.0, 10.0)))
    G = control.tf([3.0787e6, 3.5365e8, 3.8529e8], [1.0, 1.5288e3, 1.0636e6, 4.2810e7])
    F = control.tf([1.0], [1 / 4 ** 2, 2 * 0.7 / 4, 1.0])
    return Problem("qftex2", plants, specs, published={"G": G, "F": F},
                   reference="Borghesani, Chait, Yaniv (2003), QFT Toolbox User's Guide, ch. 5 Example 2; qftex2.m")


# ----------------------------------------------------------------------------- qftex3


def qftex3(omega: Sequence[float] = (0.05, 0.5, 2.0, 5.0, 90.0)) -> Problem:
    """Non-parametric (disk) uncertainty, the QFT toolbox's ``qftex3``.

    Parameters
    ----------
    omega : sequence of float
        Design frequencies [rad/s] (the demo's ``w``; sensitivity bounds at the first four).

    Returns
    -------
    Problem
        One nominal plant ``P0 = 10/(s (0.1 s + 1))`` with multiplicative uncertainty ``P0 (1 + Δ)``,
        ``|Δ(jω)| <= |R(jω)|``, ``R = 0.9 (s/0.91 + 1)/(s/1.001 + 1)``, carried by each spec's ``radius``;
        specs ``stability`` ``|T| <= 1.2`` at all frequencies and ``sensitivity`` ``|S| <= |0.089 s²|`` for
        ω <= 5 rad/s. ``published["G"]`` is the demo's 9th-order controller ``C0`` (``nc0``, ``dc0``).

    References
    ----------
    Borghesani, Chait and Yaniv (2003), ch. 5 Example 3; ``qftex3.m``.

    Examples
    --------
    >>> pb = qftex3()
    >>> pb.plants.n_plants, [sp.radius is not None for sp in pb.specs]
    (1, [True, True])
    """
    s = control.tf("s")
    P0 = 10 / (s * (0.1 * s + 1))
    R = 0.9 * (s / 0.91 + 1) / (s / 1.001 + 1)
    plants = plant_set([P0], check_omega(omega))
    specs = (Spec("stability", 1.2, radius=R), Spec("sensitivity", 0.089 * s ** 2, band=(0.0, 5.0), radius=R))
    num = [5.032245193701399e15, 1.047651224010599e21, 2.783298073926963e25, 2.091612032833357e29,
           3.180392975934304e32, 8.265557006790552e34, 2.627506261665202e36, 4.929810064633756e36,
           2.260724023982798e36]
    den = [1.0, 1.123537042440132e6, 2.734200460173087e12, 7.574140703600440e17, 4.919207207185055e22,
           7.266655789062400e26, 2.669203151502317e30, 1.910241138970628e33, 1.932735079737017e35, 0.0]
    return Problem("qftex3", plants, specs, published={"G": control.tf(num, den), "R": R},
                   reference="Borghesani, Chait, Yaniv (2003), QFT Toolbox User's Guide, ch. 5 Example 3; qftex3.m")


# ----------------------------------------------------------------------------- qftex5


def qftex5(n_plants: int = 100, omega: Sequence[float] = (0.01, 0.1, 0.9, 0.99, 1.01, 1.5, 2.01, 20.0)) -> Problem:
    """The ACC benchmark of the QFT toolbox (``qftex5``): a two-mass-spring plant with an undamped mode.

    Parameters
    ----------
    n_plants : int
        Plant cases, ``k`` evenly spaced over [0.5, 2] (the demo's 100).
    omega : sequence of float
        Design frequencies [rad/s] (the demo's ``w``; none is a mode frequency of the nominal plant).

    Returns
    -------
    Problem
        Plants ``k/(s²(s² + 2k))`` (``m1 = m2 = 1``), nominal ``k = 0.5`` (the demo's first plant), whose
        mode at ``sqrt(2k)`` rad/s sweeps [1, 2] rad/s: each plant's response is infinite at its own mode.
        Spec ``stability`` ``|T| <= 2.25`` at all frequencies. ``published["G"]`` is the demo's
        ``0.032 (10 s + 1)/(s²/0.25 + s/0.5 + 1)``.

    Raises
    ------
    ValueError
        When ``n_plants`` is below 2.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), ch. 5 Example 5; ``qftex5.m``.

    Examples
    --------
    >>> pb = qftex5()
    >>> pb.plants.n_plants, float(pb.plants.plants_tf[0].dcgain()) == float("inf")
    (100, True)
    """
    n = int(n_plants)
    if n < 2:
        raise ValueError(f"n_plants must be >= 2, got {n_plants!r}")
    s = control.tf("s")
    plants = plant_set([control.tf([k], [1.0, 0.0, 2.0 * k, 0.0, 0.0]) for k in np.linspace(0.5, 2.0, n)],
                       check_omega(omega), nominal=0)
    G = 0.032 * (10 * s + 1) / (s ** 2 / 0.5 ** 2 + s / 0.5 + 1)
    return Problem("qftex5", plants, (Spec("stability", 2.25),), published={"G": G},
                   reference="Borghesani, Chait, Yaniv (2003), QFT Toolbox User's Guide, ch. 5 Example 5; qftex5.m")


# ----------------------------------------------------------------------------- qftex6


def qftex6(omega: Sequence[float] = (1.0, 3.0, 5.0, 10.0, 30.0), disks: bool = True) -> Problem:
    """Missile stabilisation, the QFT toolbox's ``qftex6``: loop hardware, per-plant weights, disks.

    Parameters
    ----------
    omega : sequence of float
        Design frequencies [rad/s] (the demo's ``w``; input-disturbance bounds at those in [1, 10]).
    disks : bool
        Include the manual's multiplicative uncertainty ``P_i (1 + Δ)``, ``|Δ| <= R_i``, ``R = (0.1, 0.05,
        0.075)`` (manual p. 5-9); the demo file defines ``R`` but computes its bounds without it.

    Returns
    -------
    Problem
        Templates of the three loop plants ``P_i M A D`` (the demo's ``L = P*M*A*S``: missile ``P_i =
        (a1 s + a2)/(b1 s³ + b2 s² + b3 s + b4)``, servo ``M = (1/107)/(0.001 s² + 0.13 s + 1)``, amplifier
        ``A = 1/(0.01 s + 1)``, rate gyro ``D = 27 s/(s²/40² + 1.2 s/40 + 1)``), nominal the first; specs
        ``stability`` ``|L/(1 + L)| <= W1_i``, ``W1 = (1.3, 1.2, 1.25)``, at all frequencies and
        ``input_disturbance`` ``|P_i/(1 + L)| <= W3_i``, ``W3 = (0.04, 0.036, 0.038)``, for ω in [1, 10]
        rad/s (the demo's ``wbd3``; the manual's text says [1, 8]), with ``hardware = M A D``.
        ``published["G"]`` is the demo's unstable controller ``C0`` (zeros ``zc``, poles ``pc``, gain ``kc``),
        ``published["H"]`` the hardware, ``published["P"]`` the missile plants without it.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), ch. 5 Example 6; ``qftex6.m``.

    Examples
    --------
    >>> pb = qftex6()
    >>> pb.plants.n_plants, pb.spec("input_disturbance").plant_weights.tolist()
    (3, [0.04, 0.036, 0.038])
    """
    cases = [(335, 237, 20.7, 39, 257, -9.5), (315, 227, 19.7, 37, 247, -9.0), (345, 247, 23.7, 36, 267, -10.5)]
    P = [control.tf([a1, a2], [b1, b2, b3, b4]) for a1, a2, b1, b2, b3, b4 in cases]
    M = control.tf([1 / 107], [0.001, 0.13, 1.0])
    A = control.tf([1.0], [0.01, 1.0])
    D = control.tf([27.0, 0.0], [1 / 40 ** 2, 1.2 / 40, 1.0])
    H = M * A * D
    plants = plant_set([p * H for p in P], check_omega(omega), nominal=0)
    R = [0.1, 0.05, 0.075] if disks else None
    specs = (Spec("stability", 1.0, plant_weights=[1.3, 1.2, 1.25], radius=R),
             Spec("input_disturbance", 1.0, band=(1.0, 10.0), hardware=H, plant_weights=[0.04, 0.036, 0.038],
                  radius=R))
    zc = [-26.176 + 32.764j, -26.176 - 32.764j, -8.9383 + 10.620j, -8.9383 - 10.620j, -377.34, -144.42, -70.175,
          -6.1421]
    pc = [16.848, -5129.3 + 5232.9j, -5129.3 - 5232.9j, -1270.2 + 1693.6j, -1270.2 - 1693.6j, -1133.0,
          -818.36 + 35.211j, -818.36 - 35.211j, -0.38289]
    G = control.tf(control.zpk(zc, pc, 1.7204e14))
    return Problem("qftex6", plants, specs, published={"G": G, "H": H, "P": P},
                   reference="Borghesani, Chait, Yaniv (2003), QFT Toolbox User's Guide, ch. 5 Example 6; qftex6.m")


# ----------------------------------------------------------------------------- qftex11


def qftex11(frf1, frf2) -> Problem:
    """Active vibration isolation with a measured plant, the QFT toolbox's ``qftex11``.

    Parameters
    ----------
    frf1, frf2 : array_like
        The two measured frequency responses of the demo's ``lorddata.mat`` (courtesy of LORD Corporation),
        each (n, 3): frequency [Hz], magnitude [dB], phase [deg]. As the demo does, ``frf2`` gives 30 Hz to
        1000 Hz and ``frf1`` the points above 1000 Hz up to 6000 Hz, the phase unwrapped over both.

    Returns
    -------
    Problem
        A plant set of one measured plant (``control.FrequencyResponseData`` on the measured frequencies
        [rad/s]); design frequencies the demo's ``wbd1 = wl(150)`` and the measured frequencies of the
        sensitivity band; specs ``stability`` ``|T| <= 2`` at all frequencies and ``sensitivity``
        ``|S| <= 0.1`` over the demo's check range 75-225 Hz (the manual's text says 100-200 Hz).
        ``published["G"]`` is the demo's controller ``C0`` (``nc0``, ``dc0``), ``published["P"]`` the FRD.

    Raises
    ------
    ValueError
        If an array is not (n, 3) with increasing frequencies.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), ch. 5 Example 11; ``qftex11.m``.

    Examples
    --------
    >>> f = np.column_stack([np.arange(0.0, 1000.1, 2.5), np.zeros(401), np.full(401, -90.0)])
    >>> pb = qftex11(f, f)   # a made-up flat response, for the shapes only
    >>> pb.plants.n_plants, pb.plants.plants_tf is None
    (1, True)
    """
    arrays = []
    for name, a in (("frf1", frf1), ("frf2", frf2)):
        a = np.asarray(a, float)
        if a.ndim != 2 or a.shape[1] != 3 or a.shape[0] < 2 or np.any(np.diff(a[:, 0]) <= 0):
            raise ValueError(f"{name} must be an (n, 3) array of increasing frequency [Hz], dB, deg")
        arrays.append(a)
    f1, f2 = arrays

    def index(col, value, default):
        k = np.flatnonzero(col == value)
        return int(k[0]) if k.size else default

    s1, e1 = index(f1[:, 0], 1000.0, 0) + 1, index(f1[:, 0], 6000.0, f1.shape[0] - 1)
    s2, e2 = index(f2[:, 0], 30.0, 0), index(f2[:, 0], 1000.0, f2.shape[0] - 1)
    data = np.vstack([f2[s2:e2 + 1], f1[s1:e1 + 1]])
    wl = 2 * np.pi * data[:, 0]
    phase = np.degrees(np.unwrap(np.radians(data[:, 2])))
    P = control.frd(10.0 ** (data[:, 1] / 20.0) * np.exp(1j * np.radians(phase)), wl)
    band = (75.0 * 2 * np.pi, 225.0 * 2 * np.pi)
    in_band = wl[(wl >= band[0]) & (wl <= band[1])]
    plants = plant_set([P], np.unique(np.r_[wl[min(149, wl.size - 1)], in_band]))
    specs = (Spec("stability", 2.0), Spec("sensitivity", 0.1, band=band))
    num = 0.77 * np.polymul([1 / 0.75, 1], np.polymul([1 / 603, 1], [1 / 2488 ** 2, 2 * 0.36 / 2488, 1]))
    den = np.polymul([1 / 367, 1], np.polymul([1 / 60 ** 2, 2 * 0.7 / 60, 1], [1 / 2027 ** 2, 2 * 0.73 / 2027, 1]))
    return Problem("qftex11", plants, specs, published={"G": control.tf(num, den), "P": P},
                   reference="Borghesani, Chait, Yaniv (2003), QFT Toolbox User's Guide, ch. 5 Example 11; qftex11.m")


# ----------------------------------------------------------------------------- qftex8


def qftex8(omega: Sequence[float] = (0.1, 1.0, 5.0, 10.0, 15.0, 25.0, 50.0, 500.0)) -> Problem:
    """The outer stage of the QFT toolbox's outer-inner cascaded design ``qftex8``: a general-form spec.

    The outer loop ``G1`` is designed first with the inner loop open, on the outer plant ``P1`` alone for the
    margins and on the products ``P1 P2`` for output-disturbance rejection: the demo's
    ``genbnds(10, wbd2, W2, 1, 0, 1, multmpl(P1, P2, 2), P1(1,1,1))``, i.e.
    ``|1/(1 + P1 P2 G1)| <= |W2|``. The inner stage (bounds on ``G2`` from the closed outer loop) is
    :func:`qftex8_inner`.

    Parameters
    ----------
    omega : sequence of float
        Design frequencies [rad/s] (the demo's ``w``; the disturbance bounds at those up to 10 rad/s).

    Returns
    -------
    Problem
        70 cases, each outer plant ``P1 = 1/((s + a)(s + b))`` of the demo's 14-point boundary of
        ``a ∈ [1, 5]``, ``b ∈ [20, 30]`` paired with each inner gain ``P2 = k``, ``k`` in
        ``linspace(1, 10, 5)``; the templates hold ``P1`` (the loop of ``G1``), nominal ``a = 1, b = 20``
        (``P1(1,1,1)``). Specs ``stability`` ``|P1 G1/(1 + P1 G1)| <= 1.2`` at all frequencies and
        ``general`` with ``(A, B, C, D) = (1, 0, 1, P1 k)`` and ``W2 = 0.02 (s³ + 64 s² + 748 s + 2400)/(s² +
        14.4 s + 169)`` for ω <= 10 rad/s. ``published["G"]`` is the demo's outer controller ``C10``,
        ``published["k"]`` the inner gain of each case.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), ch. 5 Example 8 and Table 2 (ptype 10); ``qftex8.m``.

    Examples
    --------
    >>> pb = qftex8()
    >>> pb.plants.n_plants, [sp.kind for sp in pb.specs]
    (70, ['stability', 'general'])
    """
    s = control.tf("s")
    a_s, b_s = np.linspace(1, 5, 5), np.linspace(20, 30, 3)
    outer = ([(a, b_s[0]) for a in a_s] + [(a, b_s[2]) for a in a_s] + [(a_s[0], b) for b in b_s[1:]]
             + [(a_s[4], b) for b in b_s[1:]])
    cases = [(a, b, k) for a, b in outer for k in np.linspace(1, 10, 5)]
    k = np.array([c[2] for c in cases])
    plants = plant_set([control.tf([1.0], [1.0, a + b, a * b]) for a, b, _ in cases], check_omega(omega), nominal=0)
    W2 = 0.02 * (s ** 3 + 64 * s ** 2 + 748 * s + 2400) / (s ** 2 + 14.4 * s + 169)

    def disturbance(P, w):  # |1/(1 + P1 P2 G1)|: A = 1, B = 0, C = 1, D = P1 P2
        one = np.ones_like(P)
        return one, 0 * one, one, P * k

    specs = (Spec("stability", 1.2), Spec("general", W2, band=(0.0, 10.0), coefficients=disturbance))
    G = control.tf([2.0488e14], [1.0, 2.0053e5, 4.106052e9, 5.304e11])
    return Problem("qftex8", plants, specs, published={"G": G, "k": k},
                   reference="Borghesani, Chait, Yaniv (2003), QFT Toolbox User's Guide, ch. 5 Example 8; qftex8.m")


def qftex8_inner(omega: Sequence[float] = (0.1, 1.0, 5.0, 10.0, 15.0, 25.0, 50.0, 500.0)) -> Problem:
    """The inner stage of the QFT toolbox's outer-inner cascaded design ``qftex8``.

    With the outer stage's nominal loop ``L10 = C10 P10`` fixed (the demo's ``C10``, see :func:`qftex8`), the
    inner controller ``G2`` is designed on the nominal loop ``P20 G2`` against four specifications of both
    loops, each a bilinear function of ``G2`` (:func:`~mechrepro.qft.arithmetic.outer_inner`); the outer
    controller is then ``G1 = C10 (1 + G2 P20)/(G2 P20)``. The demo builds the same sets with ``multmpl``
    and ``genbnds``; its output-disturbance ``B = A multmpl(P2, P1/P1, 2)`` orders the cases inner-slowest
    while its ``C`` and ``D`` are outer-slowest. Paired element by element as written, a case's numerator
    gain would be up to 10 times its denominator's, and for some cases ``|B/D|``, the closed loop at high
    ``|L20|``, exceeds ``|W2|`` at every bound frequency, so that no loop could meet the bound; here each case
    keeps one ``(P1, P2)`` pair throughout, as the manual's formula (p. 5-14).

    Parameters
    ----------
    omega : sequence of float
        Design frequencies [rad/s] (the demo's ``w``).

    Returns
    -------
    Problem
        Templates of the 70 equivalent inner plants (the 14 outer plants of :func:`qftex8` times the 5 gains
        ``P2 = k``, ``k`` in ``linspace(1, 10, 5)``; nominal ``a = 1, b = 20, k = 1``); specs ``inner_margins``
        ``|P2 G2/(1 + P2 G2)| <= 1.2`` and ``outer_margins`` ``|L1/(1 + L1)| <= 1.2`` at all frequencies,
        ``output_disturbance`` ``|Y/D| <= |W2|`` for ω <= 10 rad/s (the demo's ``wbd3``) and
        ``input_disturbance`` ``|Y/V| <= 0.01`` for ω <= 50 rad/s (``wbd4``). ``published["G"]`` is the demo's
        ``C20 = 4e9/(s² + 200400 s + 8e7)``, ``published["G1"]`` the outer controller it implies,
        ``published["C10"]`` the outer stage's controller and ``published["cascade"]`` the
        :class:`~mechrepro.qft.arithmetic.OuterInner` (its ``stable(G2)`` checks the whole cascade).

    References
    ----------
    Borghesani, Chait and Yaniv (2003), ch. 5 Example 8 (p. 5-12 to 5-14); ``qftex8.m``.

    Examples
    --------
    >>> pb = qftex8_inner()
    >>> pb.plants.n_plants, [sp.name.split()[0] for sp in pb.specs]
    (70, ['inner_margins', 'outer_margins', 'output_disturbance', 'input_disturbance'])
    >>> pb.published["G1"].num[0][0].round(0).tolist(), pb.published["G1"].den[0][0].round(6).tolist()
    ([51220.0], [1.0, 130.0])
    """
    s = control.tf("s")
    a_s, b_s = np.linspace(1, 5, 5), np.linspace(20, 30, 3)
    outer = ([(a, b_s[0]) for a in a_s] + [(a, b_s[2]) for a in a_s] + [(a_s[0], b) for b in b_s[1:]]
             + [(a_s[4], b) for b in b_s[1:]])
    P1 = [control.tf([1.0], [1.0, a + b, a * b]) for a, b in outer]
    P2 = [control.tf([k], [1.0]) for k in np.linspace(1, 10, 5)]
    C10 = control.tf([2.0488e14], [1.0, 2.0053e5, 4.106052e9, 5.304e11])
    cascade = outer_inner(P1, P2, C10 * P1[0], check_omega(omega))
    W2 = 0.02 * (s ** 3 + 64 * s ** 2 + 748 * s + 2400) / (s ** 2 + 14.4 * s + 169)
    specs = (cascade.spec("inner_margins", 1.2), cascade.spec("outer_margins", 1.2),
             cascade.spec("output_disturbance", W2, band=(0.0, 10.0)),
             cascade.spec("input_disturbance", 0.01, band=(0.0, 50.0)))
    G2 = control.tf([4e9], [1.0, 200400.0, 8e7])
    return Problem("qftex8_inner", cascade.templates, specs,
                   published={"G": G2, "G1": cascade.outer_controller(G2), "C10": C10, "cascade": cascade},
                   reference="Borghesani, Chait, Yaniv (2003), QFT Toolbox User's Guide, ch. 5 Example 8; qftex8.m")
