"""The QFT designs of Sec. 4 end to end: the plant sets, the Nichols bounds, our hose controller and both checks.

The paper designs one force controller per line (hoses and pipes) for the
specifications of Eqs. (29)-(33). It prints the pipe design (Eqs. 36-37) but
not the hose design (Eq. 34 is lost in the extracted text), so
:func:`force_control_designs` does what Sec. 4 does with what survives:

1. the plant set of each line over Table 2's box (:func:`~mechrepro.hydraulics.qft_problem.qft_problem`;
   the pipes' ``K_H`` from Eqs. (23)-(24) with their own volume, nominal at
   mid-stroke, where it is lowest) and its templates on ``Omega_1``;
2. the composite bounds (stability, disturbance rejection, tracking) of each
   set, for the Nichols chart of Fig. 7;
3. our hose controller and prefilter, designed by :func:`mechrepro.qft.solve`
   (bounds on ``n_omega`` frequencies, success only after a dense
   verification). Above the band ``|T| <= high_frequency_limit`` is *ours*:
   Eq. (31) is silent there, where the servovalve loses phase (with
   ``|T| <= delta_1`` at every frequency no controller was found, and with
   nothing there one plant rings at about 321 rad/s);
4. :func:`mechrepro.qft.verify` of our hose design and of the paper's pipe
   design on every plant of its set, densely in frequency and in the step
   envelope.

References
----------
Ledezma Perez, De Pieri, De Negri, SV-JME 64 (2018) 10, 579-589, Sec. 4,
Eqs. (29)-(37), Table 2, Fig. 7.
"""

from __future__ import annotations

from collections.abc import Mapping
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass

import control
import numpy as np

from .. import qft
from ..signal.steps import step_metrics
from ..validation import positive
from .linear import LinearPlant, open_loop_tf
from .qft_problem import QFTSpecs, qft_problem, worst_case
from .system import HydraulicSystem

__all__ = ["ForceControlDesigns", "force_control_designs", "loop_diagnosis"]


@dataclass(frozen=True)
class ForceControlDesigns:
    """What :func:`force_control_designs` returns: the Sec. 4 plant sets, bounds, our hose design and both checks.

    Parameters
    ----------
    templates : dict
        ``"hoses"`` / ``"pipes"`` -> :class:`mechrepro.qft.Templates` on ``Omega_1`` (Eq. 16 over Table 2).
    bounds : dict
        The same keys -> the composite :class:`mechrepro.qft.Bounds` (stability, disturbance, tracking;
        Eqs. 31-33).
    solution : mechrepro.qft.Solution
        Our hose design (``solution.design.G`` [V/N], ``solution.prefilter.F`` [-]).
    checks : dict
        ``"hoses, our G and F"`` and ``"pipes, Eqs. (36)-(37)"`` -> :func:`mechrepro.qft.verify` results.

    Examples
    --------
    The fields are filled by :func:`force_control_designs`; stand-ins show the lookups (made-up numbers):

    >>> from types import SimpleNamespace as NS
    >>> import numpy as np
    >>> d = ForceControlDesigns(templates={"hoses": NS(cases={"f_v": np.array([100.0, 200.0])}, n_plants=2)},
    ...                         bounds={}, solution=NS(design=NS(G="G"), prefilter=NS(F="F")),
    ...                         checks={"hoses, our G and F": NS(violations={"tracking (dB)": np.array([0.5, -1.0])})})
    >>> d.hose_controller, d.worst_case("hoses", "tracking")
    ('G', {'violation': 0.5, 'plant': 0, 'f_v': 100.0})
    """

    templates: dict
    bounds: dict
    solution: object
    checks: dict

    @property
    def hose_controller(self):
        """Our hose controller ``G`` (a ``control.TransferFunction``)."""
        return self.solution.design.G

    @property
    def hose_prefilter(self):
        """Our hose prefilter ``F`` (a ``control.TransferFunction``)."""
        return self.solution.prefilter.F

    def summary(self, k_c0: float | None = None) -> dict:
        """The numbers the notebook quotes about both designs: worst violations, the pipes' worst plant, our margin.

        Parameters
        ----------
        k_c0 : float, optional
            Null-point flow-pressure coefficient ``K_c0`` [m^3/(s Pa)], Eq. (12), > 0; with it the ratio
            ``kc_ratio`` is added.

        Returns
        -------
        dict
            For each line (``ours`` = hoses, ``pipe``) and specification (``sensitivity``, ``tracking``,
            ``step``) the worst violation ``<line>_<spec>`` (dB, or fraction of the step); ``pipe_bad_kc``: the
            ``K_c`` [m^3/(s Pa)] of the pipes' worst disturbance-rejection plant (Eq. 32); ``kc_ratio`` [-]:
            ``pipe_bad_kc / k_c0`` (only with ``k_c0``); ``n_plants``: plants per template; ``hose_worst``: the
            worst excess of our design [dB]; ``hose_met``: "meets" or "does not meet" (every specification).

        Raises
        ------
        ValueError
            When ``k_c0`` is given and not positive, or a check lacks one of the specifications.

        Examples
        --------
        Stand-ins for the fields (made-up numbers):

        >>> from types import SimpleNamespace as NS
        >>> import numpy as np
        >>> check = NS(violations={"sensitivity (dB)": np.array([-2.0, 1.0]), "tracking (dB)": np.array([-0.5, -1.0]),
        ...                        "step (fraction)": np.array([0.0, 0.25])})
        >>> tp = NS(cases={"k_c": np.array([1e-12, 4e-12])}, n_plants=2)
        >>> d = ForceControlDesigns(templates={"hoses": tp, "pipes": tp}, bounds={},
        ...                         solution=NS(design=NS(violations=np.array([-0.5, -0.1]), success=True)),
        ...                         checks={"hoses, our G and F": check, "pipes, Eqs. (36)-(37)": check})
        >>> out = d.summary(k_c0=2e-12)
        >>> out["pipe_sensitivity"], out["pipe_bad_kc"], out["kc_ratio"], out["hose_worst"], out["hose_met"]
        (1.0, 4e-12, 2.0, -0.1, 'meets')
        """
        out = {f"{k}_{s}": self.worst_case(line, s)["violation"] for s in ("sensitivity", "tracking", "step")
               for k, line in {"ours": "hoses", "pipe": "pipes"}.items()}
        design = self.solution.design
        return {**out, "pipe_bad_kc": self.worst_case("pipes", "sensitivity")["k_c"],
                "n_plants": self.templates["hoses"].n_plants, "hose_worst": float(np.max(design.violations)),
                "hose_met": "meets" if design.success else "does not meet",
                **({} if k_c0 is None else {"kc_ratio": self.worst_case("pipes", "sensitivity")["k_c"]
                                            / float(positive("k_c0", k_c0))})}

    def nichols_figure(self, specs: QFTSpecs, pipe_controller):
        """Fig. 5 redrawn: both lines' bounds and nominal loops on a Nichols chart.

        Drawn by :func:`~mechrepro.hydraulics.plots.nichols_figure`: our controller for the hoses and
        ``pipe_controller`` (Eq. 36) for the pipes, marked at the design frequencies, with the
        ``|T| = delta_1`` (Eq. 31), 6 dB and -3 dB loci; loops drawn from 0.005 to 3000 rad/s.

        Parameters
        ----------
        specs : QFTSpecs
            The specifications (its design frequencies ``omega`` [rad/s] and ``delta1`` [-] are used).
        pipe_controller : control.TransferFunction
            The pipe controller ``G(s)`` [V/N], Eq. (36).

        Returns
        -------
        matplotlib.figure.Figure
            The chart (no example here: it needs the full design of :func:`force_control_designs`).
        """
        from .plots import nichols_figure

        return nichols_figure(self.templates, self.bounds, {"hoses": ("hoses: our G", self.hose_controller),
                                                            "pipes": ("pipes: G of Eq. (36)", pipe_controller)},
                              omega=np.geomspace(0.005, 3000, 600), omega_marks=specs.omega,
                              mcircles=(20 * np.log10(specs.delta1), 6.0, -3.0))

    def worst_case(self, line: str, spec: str) -> dict:
        """The worst plant of one specification for one line, with its parameters.

        Parameters
        ----------
        line : str
            ``"hoses"`` or ``"pipes"`` (a key of ``templates``).
        spec : str
            The start of the specification's name (``"stability"``, ``"sensitivity"``, ``"tracking"``,
            ``"step"``).

        Returns
        -------
        dict
            ``violation`` (worst over the plants: dB, or fraction of the step), ``plant`` (its index) and its
            parameters from the template's cases, as :func:`~mechrepro.hydraulics.qft_problem.worst_case`
            gives.

        Raises
        ------
        ValueError
            When ``line`` is not a key of ``templates``, no verification of that line is in ``checks``, or no
            specification starts with ``spec``.

        Examples
        --------
        See :class:`ForceControlDesigns`.
        """
        if line not in self.templates:
            raise ValueError(f"line must be one of {sorted(self.templates)}, got {line!r}")
        label = next((k for k in self.checks if k.startswith(line)), None)
        if label is None:
            raise ValueError(f"no verification of the {line!r} design among {sorted(self.checks)}")
        return worst_case(self.checks[label], spec, self.templates[line].cases)


def force_control_designs(hoses: HydraulicSystem, pipes: HydraulicSystem, uncertainty: Mapping[str, tuple],
                          specs: QFTSpecs, *, pipe_design: tuple, high_frequency_limit: float = 3.0,
                          n_omega: int = 36, structure: tuple = (1, 4, 4), seed: int = 0, popsize: int = 5,
                          dense: int = 300, t=None) -> ForceControlDesigns:
    """The QFT designs of Sec. 4 for both lines, and their verification.

    Parameters
    ----------
    hoses, pipes : HydraulicSystem
        The rig with the HVE hoses and with rigid pipes.
    uncertainty : mapping
        Table 2: parameter -> (low, nominal, high), as :func:`~mechrepro.hydraulics.qft_problem.qft_problem` takes.
    specs : QFTSpecs
        The specifications of Eqs. (29)-(33) and the design frequencies.
    pipe_design : (control.TransferFunction, control.TransferFunction)
        The paper's pipe controller and prefilter, Eqs. (36)-(37).
    high_frequency_limit : float
        ``|T|`` allowed above ``Omega_1`` in our hose design [-] (not in the paper).
    n_omega : int
        Frequencies of the hose design's bounds.
    structure : tuple
        ``(gain terms, zeros, poles)`` of the controller searched by :func:`mechrepro.qft.solve`.
    seed : int
        Seed of the controller search.
    popsize : int
        Population of the controller search per search variable (``differential_evolution``); a small
        population reaches the feasible region in fewer evaluations here.
    dense : int
        Log-spaced frequencies of the verification over ``Omega_1``'s span.
    t : array_like, optional
        Times of the step-envelope check [s] (default: 0 to 1.5 s, 751 points).

    Returns
    -------
    ForceControlDesigns
        The templates, bounds, our hose solution and the checks of both designs.

    Raises
    ------
    ValueError
        When ``pipe_design`` is not a (controller, prefilter) pair, ``high_frequency_limit`` is not positive,
        or ``pipes`` has no line volume (the stroke-end stiffness of Eq. 23 needs one).

    Examples
    --------
    The full design takes seconds (notebook 01 runs it); the inputs are checked first:

    >>> import pathlib, mechrepro
    >>> from mechrepro import hydraulics as h
    >>> data = pathlib.Path(mechrepro.__file__).parents[2] / "data" / "01-hydraulic-force-control"
    >>> tf = h.read_transfer_functions(data)
    >>> specs = h.qft_specs(tf, h.read_design_frequencies(data), delta1=1.3)
    >>> force_control_designs(h.system_from_tables(data), h.system_from_tables(data, line="pipe"), {}, specs,
    ...                       pipe_design=(tf["g_pipe"],))
    Traceback (most recent call last):
    ...
    ValueError: pipe_design must be (controller, prefilter), Eqs. (36)-(37)
    """
    if len(pipe_design) != 2:
        raise ValueError("pipe_design must be (controller, prefilter), Eqs. (36)-(37)")
    high_frequency_limit = float(positive("high_frequency_limit", high_frequency_limit))
    k_pipe = pipes.stiffness_range()  # Eqs. (24) and (23) with the pipe volume; nominal: mid-stroke, the lowest
    problems = {"hoses": qft_problem(hoses, uncertainty, specs),
                "pipes": qft_problem(pipes, uncertainty, specs, k_h=k_pipe[:1] + k_pipe)}
    templates = {k: qft.templates(p.plant, p.params, specs.omega, nominal=p.nominal) for k, p in problems.items()}
    kw = dict(phase_step=2.0, mag_range=(-80.0, 220.0))
    bounds = {k: qft.intersect(qft.stability_bound(tp, specs.delta1, **kw),
                               qft.sensitivity_bound(tp, specs.delta2, omega=specs.omega_disturbance, **kw),
                               qft.tracking_bound(tp, specs.upper, specs.lower, **kw))
              for k, tp in templates.items()}
    band1 = (specs.omega.min(), specs.omega.max())
    band2 = (specs.omega_disturbance.min(), specs.omega_disturbance.max())
    problem = qft.Problem("paper 01, hoses", templates["hoses"], (
        qft.Spec("stability", qft.BandedWeight(specs.delta1, high_frequency_limit, band1)),
        qft.Spec("sensitivity", specs.delta2, band=band2),
        qft.Spec("tracking", (specs.upper, specs.lower), band=band1)))
    options = specs.verify_options(dense=dense, t=np.linspace(0, 1.5, 751) if t is None else t)
    # the pipe design's check does not depend on the hose design: a second process runs it meanwhile
    with ProcessPoolExecutor(max_workers=1) as pool:
        pipe_check = pool.submit(qft.verify, templates["pipes"].plants_tf, *pipe_design, **options)
        # the solution's own verification without margins: the checks below are the ones reported
        solution = qft.solve(problem, structure, n_omega=n_omega, gain_range=(1e-6, 1e4), seed=seed, restarts=0,
                             popsize=int(positive("popsize", popsize)), verify_options={"margins": False})
        checks = {"hoses, our G and F": qft.verify(templates["hoses"].plants_tf, solution.design.G,
                                                   solution.prefilter.F, **options),
                  "pipes, Eqs. (36)-(37)": pipe_check.result()}
    return ForceControlDesigns(templates=templates, bounds=bounds, solution=solution, checks=checks)


def loop_diagnosis(plant: LinearPlant, controller, prefilter=None, *, t_end: float = 1.5, points: int = 3001) -> dict:
    """Why a PI loop of Eq. (16) with a prefilter responds like the prefilter alone (the pipe design of Sec. 5).

    With ``G = (k_p s + k_i)/s`` the loop has one slow closed-loop pole next to
    the controller's zero ``-k_i/k_p``: a pole-zero dipole of negligible
    residue, so ``F T`` is nearly ``F``. This computes the pieces of that
    argument from the full Eq. (16) and from the first-order model of Eq. (19).

    Parameters
    ----------
    plant : LinearPlant
        The nominal plant (null-point coefficients).
    controller : control.LTI
        ``G(s)`` [V/N] (a PI controller for the Eq. 19 coefficients).
    prefilter : control.LTI, optional
        ``F(s)`` [-] (default 1).
    t_end : float
        End of the step responses [s], > 0.
    points : int
        Samples of the step responses (>= 2).

    Returns
    -------
    dict
        ``crossover`` [rad/s]: where ``|P G| = 1``; ``zero`` [1/s]: the controller zero
        nearest the origin; ``slow_pole`` [1/s]: the closed-loop pole of ``T`` nearest it;
        ``dipole_residue`` [-]: the residue of ``T`` at that pole (its weight in a unit
        step); ``eq19_b``, ``eq19_c``: the closed-loop polynomial of Eq. (19) with ``G``,
        ``s^2 + b s + c`` (PI controllers); ``ft_overshoot`` [%], ``ft_settling`` [s]:
        the linear step response of ``F T`` (1 % band); ``f_overshoot``, ``f_settling``:
        those of ``F`` alone; ``prefilter_damping`` [-] of a second-order ``F``.

    Raises
    ------
    ValueError
        When ``controller`` has no zero (the dipole argument needs a PI controller), or the loop gain does not
        cross 1 between 1e-2 and 1e4 rad/s.

    References
    ----------
    Eqs. (16), (19), (36)-(37) and Sec. 5 of Ledezma Perez et al. (2018).

    Examples
    --------
    A made-up plant (``K_eq = 5e6`` N/m) with ``G = (0.001 s + 0.002)/s`` and a critically damped prefilter
    ``F = 100/(s + 10)^2`` (which settles to 1 % in ``6.64/omega_n`` = 0.664 s): Eq. (19) gives
    ``s^2 + (1.25 + 200) s + 400``, the slow pole sits next to the zero at -2 with a small residue, and
    ``F T`` settles like ``F``:

    >>> p = LinearPlant(k_qu=4e-5, k_c=2.5e-13, k_h=1e7, a_u=1e-3, m=10.0, f_v=100.0, k_s=1e7,
    ...                 omega_nv=1000.0, xi_v=0.7)
    >>> d = loop_diagnosis(p, control.tf([1e-3, 2e-3], [1.0, 0.0]), control.tf([100.0], [1.0, 20.0, 100.0]))
    >>> round(d["eq19_b"], 6), round(d["eq19_c"], 6), d["zero"], round(d["slow_pole"], 2)
    (201.25, 400.0, -2.0, -2.01)
    >>> d["dipole_residue"] < 0.01, d["f_settling"], abs(d["ft_settling"] - d["f_settling"]) < 0.02
    (True, 0.664, True)
    """
    p_u = open_loop_tf(plant)[0]
    F = control.tf([1.0], [1.0]) if prefilter is None else prefilter
    L = p_u * controller
    T = control.feedback(L, 1)
    zeros = np.asarray(control.zeros(controller))
    if zeros.size == 0:
        raise ValueError("controller has no zero: the dipole argument needs one (a PI controller)")
    zero = complex(zeros[np.argmin(np.abs(zeros))])
    poles = np.asarray(control.poles(T))
    slow = complex(poles[np.argmin(np.abs(poles - zero))])
    w = np.geomspace(1e-2, 1e4, 4001)
    mag = np.abs(np.asarray(control.frequency_response(L, w).complex).ravel())
    if not (mag[0] >= 1.0 and np.any(mag < 1.0)):
        raise ValueError("the loop gain |L| does not fall through 1 between 1e-2 and 1e4 rad/s: no crossover to report")
    k = int(np.argmax(mag < 1.0))
    crossover = float(np.exp(np.interp(0.0, [np.log(mag[k]), np.log(mag[k - 1])], [np.log(w[k]), np.log(w[k - 1])])))
    num, den = (np.ravel(c[0][0]) for c in control.tfdata(T))
    others = poles[np.abs(poles - slow) > 1e-12 * max(1.0, abs(slow))]
    residue = complex(np.polyval(num, slow) / (np.prod(slow - others) * den[0]) / slow)
    num_g, den_g = (np.ravel(c[0][0]) for c in control.tfdata(control.tf(controller)))
    b = plant.k_qu * plant.k_eq / plant.a_u
    a = plant.k_c * plant.k_eq / plant.a_u**2
    kp, ki = (num_g[-2] / den_g[0], num_g[-1] / den_g[0]) if num_g.size >= 2 else (0.0, num_g[-1] / den_g[0])
    t = np.linspace(0.0, float(t_end), int(points))
    out = {"crossover": crossover, "zero": zero.real, "slow_pole": slow.real, "dipole_residue": abs(residue),
           "eq19_b": float(a + b * kp), "eq19_c": float(b * ki)}
    for name, sys in (("ft", F * T), ("f", F)):
        y = np.ravel(control.step_response(sys, T=t).outputs)
        m = step_metrics(t, y, t0=0.0, final=float(np.real(control.dcgain(sys))), initial=0.0)
        out[f"{name}_overshoot"], out[f"{name}_settling"] = m["overshoot"], m["settling_time"]
    f_den = np.ravel(control.tfdata(control.tf(F))[1][0][0])
    out["prefilter_damping"] = float(f_den[1] / (2 * np.sqrt(f_den[2] * f_den[0]))) if f_den.size == 3 else float("nan")
    return out
