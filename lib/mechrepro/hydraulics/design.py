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
from dataclasses import dataclass

import numpy as np

from .. import qft
from ..validation import positive
from .qft_problem import QFTSpecs, qft_problem, worst_case
from .system import HydraulicSystem

__all__ = ["ForceControlDesigns", "force_control_designs"]


@dataclass(frozen=True)
class ForceControlDesigns:
    """What :func:`force_control_designs` returns.

    Attributes
    ----------
    templates : dict
        ``"hoses"`` / ``"pipes"`` -> :class:`mechrepro.qft.Templates` on ``Omega_1``.
    bounds : dict
        The same keys -> the composite :class:`mechrepro.qft.Bounds` (stability, disturbance, tracking).
    solution : mechrepro.qft.Solution
        Our hose design (``solution.design.G``, ``solution.prefilter.F``).
    checks : dict
        ``"hoses, our G and F"`` and ``"pipes, Eqs. (36)-(37)"`` -> :func:`mechrepro.qft.verify` results.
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

    def worst_case(self, line: str, spec: str) -> dict:
        """The worst plant of one specification for one line (``"hoses"`` or ``"pipes"``), with its parameters
        (:func:`~mechrepro.hydraulics.qft_problem.worst_case`)."""
        if line not in self.templates:
            raise ValueError(f"line must be one of {sorted(self.templates)}, got {line!r}")
        label = next(k for k in self.checks if k.startswith(line))
        return worst_case(self.checks[label], spec, self.templates[line].cases)


def force_control_designs(hoses: HydraulicSystem, pipes: HydraulicSystem, uncertainty: Mapping[str, tuple],
                          specs: QFTSpecs, *, pipe_design: tuple, high_frequency_limit: float = 3.0,
                          n_omega: int = 36, structure: tuple = (1, 4, 4), seed: int = 0, dense: int = 300,
                          t=None) -> ForceControlDesigns:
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
    dense : int
        Log-spaced frequencies of the verification over ``Omega_1``'s span.
    t : array_like, optional
        Times of the step-envelope check [s] (default: 0 to 1.5 s, 751 points).

    Returns
    -------
    ForceControlDesigns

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
    solution = qft.solve(problem, structure, n_omega=n_omega, gain_range=(1e-6, 1e4), seed=seed, restarts=0)
    options = specs.verify_options(dense=dense, t=np.linspace(0, 1.5, 751) if t is None else t)
    checks = {"hoses, our G and F": qft.verify(templates["hoses"].plants_tf, solution.design.G, solution.prefilter.F,
                                               **options),
              "pipes, Eqs. (36)-(37)": qft.verify(templates["pipes"].plants_tf, *pipe_design, **options)}
    return ForceControlDesigns(templates=templates, bounds=bounds, solution=solution, checks=checks)
