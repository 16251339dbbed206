"""Quantitative Feedback Theory (QFT) for SISO plants with parametric uncertainty.

QFT (Horowitz) designs a two-degree-of-freedom loop -- controller ``G`` in the
loop, prefilter ``F`` in front of it -- so that closed-loop specifications hold
for *every* plant of an uncertainty set, with the least "cost of feedback"
(high-frequency controller gain). The steps, the modules and the functions:

1. **Templates** (:mod:`~mechrepro.qft.plants`: :func:`grid`, :func:`templates`,
   :func:`plant_set`): the plant's frequency response ``P_i(jω)`` for every
   plant case ``i`` at the design frequencies, a time delay included.
2. **Specifications** (:mod:`~mechrepro.qft.specs`: :class:`Spec`,
   :func:`stability_spec_from_margins`): robust margins ``|T| <= δ1``,
   sensitivity ``|S| <= δ2``, input disturbance ``|P S| <= δ3``, control
   effort ``|G S| <= δ4``, sensor noise ``|T| <= δ6`` over a band, and tracking
   ``B_L <= |F T| <= B_U`` (``T = L/(1+L)``, ``S = 1/(1+L)``, ``L = P G``).
3. **Bounds** (:mod:`~mechrepro.qft.bounds`: :func:`stability_bound`,
   :func:`sensitivity_bound`, :func:`input_disturbance_bound`,
   :func:`control_effort_bound`, :func:`noise_bound`, :func:`tracking_bound`,
   :func:`lft_bound`, :func:`compute_bounds`, :func:`intersect`): the
   forbidden region of the nominal loop ``L0 = P0 G`` on the Nichols chart,
   exact (closed form) for all but tracking.
4. **Loop shaping** (:mod:`~mechrepro.qft.design`: :func:`design_controller`
   over the :class:`Structure` of :mod:`~mechrepro.qft.controllers`): the
   controller with the least high-frequency gain whose loop clears densified
   bounds with every plant stable; reported successful only after a dense
   verification passes. **Prefilter**: :func:`design_prefilter`.
5. **Verification** (:mod:`~mechrepro.qft.verification`: :func:`verify`):
   every specification on every plant at every frequency (worst frequency
   located), closed-loop stability in state space, step responses.
6. **Plots** (:mod:`~mechrepro.qft.plot`): :func:`plot_nichols`,
   :func:`plot_bounds`, :func:`plot_worst_case`.

:mod:`~mechrepro.qft.arithmetic` combines plant sets (:func:`multiply`, :func:`add`, :func:`feedback`: the
toolbox's template arithmetic) and sets up the inner stage of an outer-inner cascade (:func:`outer_inner`).

:mod:`~mechrepro.qft.examples` holds published problems (the QFT toolbox's
``qftex1``, ``qftex2`` and the ACC benchmark ``qftex5``) and
:func:`~mechrepro.qft.examples.solve`, the whole pipeline in one call.

Plants with poles on the imaginary axis (undamped modes, integrators) are
handled: closed loops and bounds are built from the plants' numerator and
denominator values (``T = N G/(D + N G)``), finite where ``P(jω)`` is not; a
value that still cannot be computed fails the verification with a message
saying where. Out of scope: discrete-time plants (sampled-data design) and
MIMO (multi-loop) design; the book's page *The QFT toolbox and this toolkit*
lists what replaces each toolbox function.

Conventions: frequencies in rad/s, magnitudes in dB (``20 log10``), phases in
degrees; weights (``delta``, ``upper``, ``lower``) are *linear* magnitudes or
transfer functions / callables of ω.

References
----------
- I. Horowitz (1993), *Quantitative Feedback Design Theory (QFT)*, QFT
  Publications, Boulder, Colorado.
- C. Borghesani, Y. Chait, O. Yaniv (2003), *QFT Frequency Domain Control
  Design Toolbox, User's Guide*, Terasoft (first edition: The MathWorks, 1994).
- C. H. Houpis, S. J. Rasmussen, M. Garcia-Sanz (2006), *Quantitative
  Feedback Theory: Fundamentals and Applications*, 2nd ed., CRC Press.
"""

from .arithmetic import OuterInner, add, feedback, multiply, outer_inner, pairs
from .bounds import (
    Bounds,
    bound,
    bound_violation,
    compute_bounds,
    control_effort_bound,
    input_disturbance_bound,
    intersect,
    lft_bound,
    meets_bounds,
    noise_bound,
    sensitivity_bound,
    spec_bound,
    stability_bound,
    tracking_bound,
)
from .controllers import NAMED_STRUCTURES, Structure, as_structure, controller_tf
from .design import (
    ControllerDesign,
    PrefilterDesign,
    design_controller,
    design_frequencies,
    design_prefilter,
    nominal_loop,
    shape_prefilter,
)
from .examples import (
    Problem,
    Solution,
    qftex1,
    qftex1_plants,
    qftex2,
    qftex3,
    qftex5,
    qftex6,
    qftex8,
    qftex8_inner,
    qftex11,
    solve,
)
from .frequency import check_omega, db, freqresp, magnitude_spec, nichols_coordinates, tf_coefficients
from .nyquist import nyquist_stable
from .plants import Templates, grid, measured_frequencies, plant_set, templates
from .plot import plot_bounds, plot_nichols, plot_worst_case
from .specs import (
    KINDS,
    BandedWeight,
    Spec,
    closed_loop,
    disk_worst,
    lft_coefficients,
    margins_from_stability_spec,
    radius_values,
    stability_spec_from_margins,
)
from .verification import Verification, critical_frequencies, verify

__all__ = [
    "BandedWeight", "Bounds", "ControllerDesign", "KINDS", "NAMED_STRUCTURES", "OuterInner", "PrefilterDesign",
    "Problem", "Solution", "Spec", "Structure", "Templates", "Verification", "add", "as_structure", "bound",
    "bound_violation", "check_omega", "closed_loop", "compute_bounds", "control_effort_bound", "controller_tf",
    "critical_frequencies", "db", "design_controller", "design_frequencies", "design_prefilter", "disk_worst",
    "feedback", "freqresp", "grid", "input_disturbance_bound", "intersect", "lft_bound", "lft_coefficients",
    "magnitude_spec", "margins_from_stability_spec", "measured_frequencies", "meets_bounds", "multiply",
    "nichols_coordinates", "noise_bound", "nominal_loop", "nyquist_stable", "outer_inner", "pairs", "plant_set",
    "plot_bounds", "plot_nichols", "plot_worst_case", "qftex1", "qftex11", "qftex1_plants", "qftex2", "qftex3",
    "qftex5", "qftex6", "qftex8", "qftex8_inner", "radius_values", "sensitivity_bound", "shape_prefilter", "solve",
    "spec_bound", "stability_bound", "stability_spec_from_margins", "templates", "tf_coefficients", "tracking_bound",
    "verify",
]
