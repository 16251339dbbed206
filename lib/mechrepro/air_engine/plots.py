"""Figures of the four-valve CAE reconstruction (counterparts of the paper's Figs. 2-3, 5, 6, 8 and 10).

Each function draws one figure from library results and returns the
matplotlib Figure (7 inches wide, at most two panels a row, labelled axes
with units); the caller glues or saves it. Given the paper's claims, the
figures of the paper's statements mark the values it prints for them
(:func:`mechrepro.book.plots.mark_printed`, by claim id). Plotting is this
module's only purpose.
"""

from __future__ import annotations

import numpy as np

from ..book.plots import mark_printed
from .components import P_ATM, kinetic_share, polytropic_loss
from .cycle import Engine, valve_areas
from .paper import Reconstruction

__all__ = ["air_power_figure", "fig5_figure", "fig6_figure", "fig10_figure", "spans_figure", "valve_area_figure"]

#: the values Sec. 4 prints for Fig. 10, at the ends of its two printed sweeps: (parameter, row) -> claim ids
FIG10_PRINTED = {("IVC", "efficiency"): ("fig10.ivc.eff70", "fig10.ivc.eff130"),
                 ("EPD", "efficiency"): ("fig10.epd.eff10", "fig10.epd.eff16"),
                 ("EPD", "power"): ("fig10.epd.power10", "fig10.epd.power16")}
#: the Fig. 10 values printed as a position on the parameter's axis (no value of the curve printed there)
FIG10_LEVELS = {("IVC", "power"): "fig10.ivc.power_peak"}


def _figure(rows: int, cols: int, height: float, **kw):
    import matplotlib.pyplot as plt

    return plt.subplots(rows, cols, figsize=(7.0, height), squeeze=False, **kw)


def air_power_figure(statements, *, temperature: float = 293.15, gauge_mpa=(0.3, 0.5, 1.0, 2.0),
                     volume_ratios=(2.0, 5.0, 10.0, 20.0)):
    """Figs. 2 and 3: the kinetic share of the air power against velocity, and the polytropic expansion loss.

    Parameters
    ----------
    statements : sequence of dict
        The Fig. 2 statements (their bounds are drawn dashed).
    temperature : float
        Air temperature [K].
    gauge_mpa : sequence of float
        Gauge pressures of the curves [MPa].
    volume_ratios : sequence of float
        Expansion volume ratios of the loss curves [-].

    Returns
    -------
    matplotlib.figure.Figure

    Examples
    --------
    >>> rows = [{"statement": "low", "velocity_m_s": 150, "pressure_MPa": 0.4, "bound_percent": 10, "sense": "below"}]
    >>> air_power_figure(rows).axes[1].get_xlabel()
    'polytropic exponent [-]'
    """
    fig, axes = _figure(1, 2, 3.2)
    ax1, ax2 = axes[0]
    v = np.linspace(0, 300, 301)
    for p in gauge_mpa:
        ax1.plot(v, 100 * kinetic_share(v, p * 1e6 + P_ATM, temperature), label=f"{p:g} MPa")
    for s in statements:
        ax1.axhline(s["bound_percent"], color="0.5", lw=0.8, ls="--")
    ax1.set(xlabel="mean air velocity [m/s]", ylabel="kinetic share of the air power [%]")
    ax1.legend(title="gauge", fontsize=8)
    n = np.linspace(1.0, 1.4, 41)
    for r in volume_ratios:
        ax2.plot(n, 100 * polytropic_loss(r, n), label=f"V2/V1 = {r:g}")
    ax2.set(xlabel="polytropic exponent [-]", ylabel="loss against isothermal [%]")
    ax2.legend(fontsize=8)
    fig.tight_layout()
    return fig


def valve_area_figure(engine: Engine):
    """Fig. 8: effective intake and exhaust areas over one revolution of an engine.

    Parameters
    ----------
    engine : Engine
        The engine (its valve train and regulator).

    Returns
    -------
    matplotlib.figure.Figure
        One panel: the areas [mm^2] against crank angle after TDC [deg].

    Examples
    --------
    >>> valve_area_figure(Engine()).axes[0].get_ylabel()
    'effective area [mm²]'
    """
    fig, axes = _figure(1, 1, 3.0)
    ax = axes[0, 0]
    phi = np.linspace(0, 360, 721)
    a_in, a_ex = valve_areas(engine, phi)
    ax.plot(phi, a_in * 1e6, label=f"intake ({engine.n_intake} valves)")
    ax.plot(phi, a_ex * 1e6, label=f"exhaust ({engine.n_exhaust} valves)")
    ax.set(xlabel="crank angle after TDC [deg]", ylabel="effective area [mm²]", xticks=range(0, 361, 45))
    ax.legend()
    fig.tight_layout()
    return fig


def fig5_figure(rec: Reconstruction, peak: tuple[float, float] | None = None, *, claims=None):
    """Fig. 5: efficiency and power of the four- and two-valve engines over speed.

    The span of the readings is shaded; the calibration point is marked from the claims (``claims``: the
    printed highest power at its printed speed, both with their printed precision) or starred (``peak``).

    Parameters
    ----------
    rec : Reconstruction
        The reconstruction (its ``fig5`` curves and readings).
    peak : tuple of float, optional
        The calibration target (power [kW], speed [rpm]) to star; None: no star.
    claims : mechrepro.book.claims.Claims, optional, keyword-only
        The paper's claims: mark ``fig5.peak_power`` at ``fig5.peak_speed`` (Sec. 3.6 text).

    Returns
    -------
    matplotlib.figure.Figure
        Two panels: efficiency [%] and power [kW] against speed [rpm].

    Examples
    --------
    >>> from pathlib import Path
    >>> from mechrepro.air_engine.paper import PaperTables, reconstruct
    >>> root = Path(__file__).resolve().parents[3]  # the book's root (an editable install)
    >>> rec = reconstruct(PaperTables.read(root / "data" / "06-four-valve-air-engine", fig5_peak=(3.0, 500.0)))
    >>> fig5_figure(rec).axes[0].get_xlabel()
    'crankshaft speed [rpm]'
    """
    fig, axes = _figure(1, 2, 3.2)
    ax1, ax2 = axes[0]
    for name in ("four-valve", "two-valve"):
        frame = rec.fig5[name]
        ax1.plot(frame.index, frame["efficiency [%]"], "o-", ms=3, label=name)
        ax2.plot(frame.index, frame["power [kW]"], "o-", ms=3, label=name)
    if peak is not None:
        ax2.plot([peak[1]], [peak[0]], "k*", ms=10, label="calibration (paper)")
    for ax, label in ((ax1, "energy efficiency [%]"), (ax2, "output power [kW]")):
        ax.axvspan(rec.readings.fig5_low_rpm, rec.readings.fig5_high_rpm, color="0.92", zorder=0,
                   label="span of the statements" if ax is ax1 else None)
        ax.set(xlabel="crankshaft speed [rpm]", ylabel=label)
        ax.legend(fontsize=8)
    if claims is not None:
        mark_printed(ax2, claims, "fig5.peak_power", at="fig5.peak_speed",
                     label="printed peak (text, Sec. 3.6)")
        ax2.legend(fontsize=8, loc="lower left")  # below the curves' peaks
    fig.tight_layout()
    return fig


def fig6_figure(rec: Reconstruction, *, claims=None):
    """Fig. 6: output power and efficiency of the four-valve engine over the supply pressure.

    Parameters
    ----------
    rec : Reconstruction
        The reconstruction (its ``fig6`` curve).
    claims : mechrepro.book.claims.Claims, optional, keyword-only
        The paper's claims: mark ``fig6.efficiency_peak``, the supply pressure beyond which the efficiency falls
        (Sec. 3.6 text), as a level on the pressure axis (the efficiency there is not printed).

    Returns
    -------
    matplotlib.figure.Figure
        One panel: power [kW] (left axis) and efficiency [%] (right axis) against supply pressure [MPa].

    Examples
    --------
    >>> from pathlib import Path
    >>> from mechrepro.air_engine.paper import PaperTables, reconstruct
    >>> root = Path(__file__).resolve().parents[3]  # the book's root (an editable install)
    >>> rec = reconstruct(PaperTables.read(root / "data" / "06-four-valve-air-engine", fig5_peak=(3.0, 500.0)))
    >>> fig6_figure(rec).axes[0].get_xlabel()
    'supply pressure [MPa]'
    """
    fig, axes = _figure(1, 1, 3.4)
    ax = axes[0, 0]
    (power,) = ax.plot(rec.fig6.index, rec.fig6["power [kW]"], "C0o-", ms=3, label="output power (model)")
    ax.set(xlabel="supply pressure [MPa]", ylabel="output power [kW]")
    right = ax.twinx()
    (eff,) = right.plot(rec.fig6.index, rec.fig6["efficiency [%]"], "C1s-", ms=3, label="efficiency (model)")
    right.set_ylabel("energy efficiency [%]")
    right.grid(False)
    right.legend(handles=[power, eff], loc="upper left")  # on the upper axes, so no curve hides it
    if claims is not None:
        mark_printed(right, claims, "fig6.efficiency_peak", axis="x",
                     label="printed: efficiency falls beyond (text, Sec. 3.6)")
    fig.tight_layout()
    return fig


def fig10_figure(rec: Reconstruction, parameters=(("IVC", "deg"), ("EPD", "mm")), *, claims=None):
    """Fig. 10: efficiency (top) and power (bottom) against some of the eight parameters.

    Parameters
    ----------
    rec : Reconstruction
        The reconstruction (its ``fig10`` one-factor studies).
    parameters : sequence of tuple of str
        ``(parameter, unit)`` of each column of panels: keys of ``rec.fig10`` (LC, IVL, IVC, IHD, EVL, EVC, EPD,
        EHD) and the unit of their table (mm or deg).
    claims : mechrepro.book.claims.Claims, optional, keyword-only
        The paper's claims: mark the values Sec. 4 prints (:data:`FIG10_PRINTED` at the two ends of each study,
        which are the ends of the printed sweeps; :data:`FIG10_LEVELS` as a level on the parameter's axis).

    Returns
    -------
    matplotlib.figure.Figure
        Two rows of panels, one column per parameter: efficiency [%] and power [kW] against its value.

    Examples
    --------
    >>> from pathlib import Path
    >>> from mechrepro.air_engine.paper import PaperTables, reconstruct
    >>> root = Path(__file__).resolve().parents[3]  # the book's root (an editable install)
    >>> rec = reconstruct(PaperTables.read(root / "data" / "06-four-valve-air-engine", fig5_peak=(3.0, 500.0)))
    >>> fig10_figure(rec).axes[2].get_xlabel()
    'intake valve close angle IVC [deg]'
    """
    fig, axes = _figure(2, len(parameters), 5.0, sharey="row")
    for j, (name, unit) in enumerate(parameters):
        study = rec.fig10[name]
        axes[0, j].plot(study.index, study["efficiency [%]"], "o-", label="model")
        axes[1, j].plot(study.index, study["power [kW]"], "o-", color="C1", label="model")
        axes[1, j].set_xlabel(f"{_FIG10_WORDS.get(name, name)} {name} [{unit}]")
        for i, row in enumerate(("efficiency", "power")):
            ax = axes[i, j]
            if claims is not None and (name, row) in FIG10_PRINTED:
                mark_printed(ax, claims, FIG10_PRINTED[name, row], at=study.index[[0, -1]].to_numpy(dtype=float),
                             label="printed (text, Sec. 4)")
            if claims is not None and (name, row) in FIG10_LEVELS:
                mark_printed(ax, claims, FIG10_LEVELS[name, row], axis="x", label="printed: power falls beyond")
            if ax.get_legend() is None:
                ax.legend()
    axes[0, 0].set_ylabel("energy efficiency [%]")
    axes[1, 0].set_ylabel("output power [kW]")
    fig.tight_layout()
    return fig


_FIG10_WORDS = {"LC": "clearance distance", "IVL": "intake cam maximum lift", "IVC": "intake valve close angle",
                "IHD": "intake valve head diameter", "EVL": "exhaust cam maximum lift", "EVC": "exhaust valve close angle",
                "EPD": "exhaust passage diameter", "EHD": "exhaust valve head diameter"}


def spans_figure(rec: Reconstruction):
    """How much each of the eight Fig. 10 parameters moves the power and the efficiency.

    Parameters
    ----------
    rec : Reconstruction
        The reconstruction (its ``spans``).

    Returns
    -------
    matplotlib.figure.Figure
        Two bar panels: the span of power [kW] and of efficiency [percentage points] of each parameter.

    Examples
    --------
    >>> from pathlib import Path
    >>> from mechrepro.air_engine.paper import PaperTables, reconstruct
    >>> root = Path(__file__).resolve().parents[3]  # the book's root (an editable install)
    >>> rec = reconstruct(PaperTables.read(root / "data" / "06-four-valve-air-engine", fig5_peak=(3.0, 500.0)))
    >>> spans_figure(rec).axes[0].get_xlabel()
    'power span [kW]'
    """
    fig, axes = _figure(1, 2, 3.0, sharey=True)
    ax1, ax2 = axes[0]
    names = list(rec.spans.index)
    y = np.arange(len(names))
    ax1.barh(y, rec.spans["power span [kW]"], color="C1")
    ax2.barh(y, rec.spans["efficiency span [points]"], color="C0")
    ax1.set_yticks(y, names)
    ax1.invert_yaxis()
    ax1.set(xlabel="power span [kW]")
    ax2.set(xlabel="efficiency span [points]")
    fig.tight_layout()
    return fig
