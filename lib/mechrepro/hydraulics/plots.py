"""Figures of the hydraulic force-control models (plotting is this module's only purpose).

Each function draws one figure from results computed elsewhere in
:mod:`mechrepro.hydraulics` and returns the matplotlib figure (closed, ready
to be glued or saved). Sizes follow the book's style: 7 inches wide.

References
----------
Ledezma Perez, De Pieri, De Negri, SV-JME 64 (2018) 10, 579-589,
doi:10.5545/sv-jme.2018.5339.
"""

from __future__ import annotations

import control
import numpy as np

from .linear import LinearPlant, comparison_frequencies, open_loop_tf, reduced_tf

__all__ = ["bode_comparison_figure", "hose_inputs_figure", "nichols_figure", "scenario_figure", "tradeoff_figure"]


def _plt():
    import matplotlib.pyplot as plt

    return plt


def bode_comparison_figure(plant: LinearPlant, omega=None):
    """Bode diagram of ``F_e/U_C``: Eq. (16) and its factorised approximation Eq. (18).

    Parameters
    ----------
    plant : LinearPlant
        The inputs of both models.
    omega : array_like, optional
        Frequencies [rad/s] (default :func:`~mechrepro.hydraulics.comparison_frequencies`).

    Returns
    -------
    matplotlib.figure.Figure
        Magnitude [dB re 1 N/V] and phase [deg] against frequency [rad/s].

    Examples
    --------
    >>> p = LinearPlant(k_qu=5.6e-5, k_c=6.4e-13, k_h=2.24e6, a_u=1.5833e-3, m=13.1, f_v=100.0, k_s=9.8e7,
    ...                 omega_nv=1099.0, xi_v=0.9)
    >>> len(bode_comparison_figure(p, omega=np.geomspace(0.1, 1e4, 50)).axes)
    2
    """
    plt = _plt()
    w = comparison_frequencies(plant) if omega is None else np.asarray(omega, float)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
    for sys_, label, style in ((open_loop_tf(plant)[0], "Eq. (16)", "-"), (reduced_tf(plant), "Eq. (18)", "--")):
        resp = control.frequency_response(sys_, w)
        ax1.semilogx(w, 20 * np.log10(np.ravel(resp.magnitude)), style, label=label)
        ax2.semilogx(w, np.degrees(np.unwrap(np.ravel(resp.phase))), style, label=label)
    ax1.set_ylabel(r"magnitude $|F_e/U_C|$ [dB re 1 N/V]")
    ax2.set_ylabel("phase [deg]")
    ax2.set_xlabel(r"angular frequency $\omega$ [rad/s]")
    ax1.legend()
    plt.close(fig)
    return fig


def hose_inputs_figure(system, k_h: float, *, beta_0, eps_catalogue: float, box=None):
    """The pairs (fluid bulk modulus, hose dE/dp) for which the system's hose gives the stiffness ``k_h``.

    Parameters
    ----------
    system : HydraulicSystem
        A system whose line is a :class:`~mechrepro.hydraulics.Hose`.
    k_h : float
        The stiffness [N/m] (e.g. the printed one).
    beta_0 : array_like
        Fluid bulk moduli [Pa] at which the needed ``dE/dp`` is computed
        (:func:`~mechrepro.hydraulics.hose_eps_for_stiffness`).
    eps_catalogue : float
        The catalogue secant ``E/p`` [m^3/(m Pa)] (a horizontal line).
    box : ((float, float), (float, float)), optional
        A swept range ``((beta_lo, beta_hi), (eps_lo, eps_hi))`` drawn shaded.

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import pathlib, mechrepro
    >>> from mechrepro.hydraulics import system_from_tables
    >>> sys = system_from_tables(pathlib.Path(mechrepro.__file__).parents[2] / "data" / "01-hydraulic-force-control")
    >>> fig = hose_inputs_figure(sys, 2.2e6, beta_0=[1.2e9, 1.8e9], eps_catalogue=2.2e-12)
    >>> fig.axes[0].get_xlabel().startswith("fluid bulk modulus")
    True
    """
    from .stiffness import hose_eps_for_stiffness

    plt = _plt()
    b0 = np.asarray(beta_0, float)
    eps = hose_eps_for_stiffness(k_h, system.line, system.cylinder, system.fluid, beta_0=b0)
    fig, ax = plt.subplots(figsize=(7, 3.8))
    ax.plot(b0 / 1e9, np.asarray(eps) * 1e12, "-", label=rf"$\varepsilon$ for $K_H$ = {k_h:.3g} N/m")
    ax.axhline(eps_catalogue * 1e12, color="C3", ls="--", label=r"catalogue secant $E/p$")
    if box is not None:
        (b_lo, b_hi), (e_lo, e_hi) = box
        ax.add_patch(plt.Rectangle((b_lo / 1e9, e_lo * 1e12), (b_hi - b_lo) / 1e9, (e_hi - e_lo) * 1e12,
                                   color="0.85", zorder=0, label="swept range"))
        values = np.concatenate([np.asarray(eps, float).ravel(), [e_lo, e_hi, eps_catalogue]]) * 1e12
        ax.set_ylim(0.9 * values.min(), 1.1 * values.max())
    ax.set_xlabel(r"fluid bulk modulus $\beta_0$ [GPa]")
    ax.set_ylabel(r"hose expansion slope $\varepsilon = dE/dp$ [$10^{-12}$ m³/(m·Pa)]")
    ax.legend()
    plt.close(fig)
    return fig


def tradeoff_figure(system, k_p, *, tau_d: float, marks=(), highlight: float | None = None):
    """The trade-off of Sec. 3.2: hose length against required stiffness over a range of gains, chosen gains marked.

    Parameters
    ----------
    system : HydraulicSystem
        A system whose line is a :class:`~mechrepro.hydraulics.Hose`.
    k_p : array_like
        Proportional gains of the curve [V/N] (:func:`~mechrepro.hydraulics.design_tradeoff`).
    tau_d : float
        Desired time constant [s].
    marks : sequence of float
        Gains [V/N] to mark and annotate.
    highlight : float, optional
        The gain among ``marks`` drawn in red (the paper's design point).

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> import pathlib, mechrepro
    >>> from mechrepro.hydraulics import system_from_tables
    >>> sys = system_from_tables(pathlib.Path(mechrepro.__file__).parents[2] / "data" / "01-hydraulic-force-control")
    >>> len(tradeoff_figure(sys, np.geomspace(2e-4, 1e-3, 20), tau_d=0.05, marks=[3e-4]).axes[0].lines)
    2
    """
    from .sizing import design_tradeoff

    plt = _plt()
    curve = design_tradeoff(system, k_p, tau_d=tau_d)
    fig, ax = plt.subplots(figsize=(7, 4))
    ok = curve["feasible"]
    ax.loglog(curve["k_h"][ok], curve["l_ho"][ok], color="C0", label=rf"Eqs. (21) + (28), $\tau_d$ = {tau_d:g} s")
    if len(marks):
        m = design_tradeoff(system, marks, tau_d=tau_d)
        for kp, k_h, l_ho, ok_ in zip(m["k_p"], m["k_h"], m["l_ho"], m["feasible"], strict=True):
            if ok_:
                ax.plot(k_h, l_ho, "o", color="C3" if highlight is not None and np.isclose(kp, highlight) else "C1")
                ax.annotate(f"$K_p$ = {kp:.1e} V/N", (k_h, l_ho), textcoords="offset points", xytext=(6, 4))
    ax.set_xlabel(r"required hydraulic stiffness $K_H$ [N/m]")
    ax.set_ylabel(r"hose length per chamber $L_{ho}$ [m]")
    ax.legend()
    plt.close(fig)
    return fig


def _padded(values, pad: float = 0.15):
    """Limits around ``values`` padded by a share of their span."""
    lo, hi = float(np.min(values)), float(np.max(values))
    span = hi - lo or abs(hi) * 0.01 or 1.0
    return lo - pad * span, hi + pad * span


def scenario_figure(results: dict, *, disturbance_time: float | None = None, scenario=None, claims=None,
                    prefix: str = "fig8"):
    """Force, load pressure and control signal of several runs of one scenario (the layout of Fig. 8).

    With ``claims``, the overshoot and settling time the paper prints for a run (claims
    ``<prefix>.<name>.overshoot`` [%] and ``<prefix>.<name>.settling`` [s], where they exist) are marked on the
    force panel in the run's colour (:func:`mechrepro.book.plots.mark_printed`): the overshoot as a level of force
    (the printed percentage of the step above the reference's final value; the time of the peak is not printed),
    the settling time as a level of time after the step, on a zoom of the end of the step.

    Parameters
    ----------
    results : dict
        ``name -> SimulationResult`` (:func:`~mechrepro.hydraulics.run_scenario`).
    disturbance_time : float, optional
        Time of the load displacement [s], marked by a grey line.
    scenario : ForceStepScenario, optional
        The scenario (its ``disturbance_time`` when ``disturbance_time`` is not given, and its ``step_time``).
    claims : mechrepro.book.claims.Claims, optional
        The paper's claims, to mark the printed values (needs ``scenario``).
    prefix : str
        First part of the ids of the printed values.

    Returns
    -------
    matplotlib.figure.Figure
        Three panels sharing the time axis [s]: ``F_e`` [kN] with the reference,
        ``p_A - p_B`` [MPa], ``U_C`` [V].

    Raises
    ------
    ValueError
        For ``claims`` without ``scenario``.
    """
    from ..book.plots import mark_printed

    if claims is not None and scenario is None:
        raise ValueError("scenario_figure: marking the printed values needs the scenario (its step time)")
    if disturbance_time is None and scenario is not None:
        disturbance_time = scenario.disturbance_time
    plt = _plt()
    fig, axes = plt.subplots(3, 1, figsize=(7, 7.5), sharex=True, layout="constrained")
    ids = set() if claims is None else {c.id for c in claims}
    marked = [(k, name, what) for k, name in enumerate(results) for what in ("overshoot", "settling")
              if f"{prefix}.{name}.{what}" in ids]
    zoom = None
    if marked:  # the printed values are a few % of the step: marked on a zoom of the step's end
        zoom = axes[0].inset_axes([0.61, 0.08, 0.37, 0.5])  # lower right, clear of the step and of the load push
        settle = [claims.published_value(f"{prefix}.{n}.settling") for _, n, w in marked if w == "settling"]
        window = (scenario.step_time, scenario.step_time + 1.6 * max(settle, default=0.3))
    levels = []  # the forces the zoom must show [kN]: the end of each response, the printed overshoots
    for k, (name, r) in enumerate(results.items()):
        axes[0].plot(r.t, r.F_e / 1e3, label=name)
        axes[1].plot(r.t, (r.p_A - r.p_B) / 1e6, label=name)
        axes[2].plot(r.t, r.U_C, label=name)
        if zoom is not None:
            late = (r.t >= window[0] + 0.4 * (window[1] - window[0])) & (r.t <= window[1])  # past the rise
            inside = (r.t >= window[0]) & (r.t <= window[1])
            zoom.plot(r.t[inside], r.F_e[inside] / 1e3, color=f"C{k}")
            levels.extend(r.F_e[late] / 1e3)
    first = next(iter(results.values()))
    axes[0].plot(first.t, first.F_ref / 1e3, "k:", lw=0.8, label="reference")
    for k, name, what in marked:
        f0, f1 = first.F_ref[0] / 1e3, first.F_ref[-1] / 1e3  # kN, before and after the step
        scale, offset = ((f1 - f0) / 100, f1) if what == "overshoot" else (1.0, scenario.step_time)
        drawn = mark_printed(zoom, claims, f"{prefix}.{name}.{what}", axis="y" if what == "overshoot" else "x",
                             scale=scale, offset=offset, color=f"C{k}", ms=5, legend=False,
                             label=f"printed {'overshoot' if what == 'overshoot' else 'settling time'}, {name}")
        if what == "overshoot":
            levels.extend(drawn[0].get_ydata())
    words = (r"force $F_e$ [kN]", r"load pressure $p_A - p_B$ [MPa]", r"control signal $U_C$ [V]")
    for ax, text in zip(axes, words, strict=True):
        ax.set_ylabel(text)
        if disturbance_time is not None:
            ax.axvline(disturbance_time, color="0.8", lw=0.8)
    axes[2].set_xlabel("time [s]")
    if zoom is not None:
        zoom.set(xlim=window, ylim=_padded(np.asarray(levels, dtype=float)))
        zoom.tick_params(labelsize=8)
        zoom.set_title("end of the step: force [kN] against time [s]", fontsize=8)
        handles, labels = axes[0].get_legend_handles_labels()
        more = zoom.get_legend_handles_labels()
        fig.legend(handles + more[0], labels + more[1], loc="outside upper center", ncols=3, fontsize=8)
    else:
        axes[0].legend()
    plt.close(fig)
    return fig


def nichols_figure(templates: dict, bounds: dict, controllers: dict, *, omega=None, omega_marks=None,
                   mcircles=(), ylim=(-60.0, 200.0)):
    """QFT bounds and nominal loops on Nichols charts, one panel per case (the layout of Fig. 5), stacked.

    Draws with :func:`mechrepro.qft.plot_nichols`.

    Parameters
    ----------
    templates, bounds : dict
        ``case -> mechrepro.qft.Templates`` and ``case -> mechrepro.qft.Bounds`` (intersected).
    controllers : dict
        ``case -> (title, controller)``.
    omega : array_like, optional
        Frequencies of the nominal loop [rad/s].
    omega_marks : array_like, optional
        Frequencies marked on the loop [rad/s] (the design frequencies).
    mcircles : sequence of float
        Constant-``|T|`` loci to draw [dB].
    ylim : (float, float)
        Open-loop gain range [dB].

    Returns
    -------
    matplotlib.figure.Figure
    """
    from .. import qft

    plt = _plt()
    fig, axes = plt.subplots(len(controllers), 1, figsize=(7, 4.5 * len(controllers)), squeeze=False)
    for ax, (case, (title, G)) in zip(axes[:, 0], controllers.items(), strict=True):
        qft.plot_nichols(templates[case], bounds[case], controller=G, omega=omega, omega_marks=omega_marks,
                         mcircles=tuple(mcircles), ax=ax)
        ax.set(title=title, ylim=ylim)
    fig.tight_layout()
    plt.close(fig)
    return fig
