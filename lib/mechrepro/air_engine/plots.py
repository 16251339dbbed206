"""Figures of the four-valve CAE reconstruction (counterparts of the paper's Figs. 2-3, 5, 6, 8 and 10).

Each function draws one figure from library results and returns the
matplotlib Figure (7 inches wide, at most two panels a row, labelled axes
with units); the caller glues or saves it. Plotting is this module's only
purpose.
"""

from __future__ import annotations

import numpy as np

from .components import P_ATM, kinetic_share, polytropic_loss
from .cycle import Engine, valve_areas
from .paper import Reconstruction

__all__ = ["air_power_figure", "fig5_figure", "fig6_figure", "fig10_figure", "spans_figure", "valve_area_figure"]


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


def fig5_figure(rec: Reconstruction, peak: tuple[float, float] | None = None):
    """Fig. 5: efficiency and power of the four- and two-valve engines over speed.

    The span of the readings is shaded and the calibration point ``peak`` starred.

    Parameters
    ----------
    rec : Reconstruction
        The reconstruction (its ``fig5`` curves and readings).
    peak : tuple of float, optional
        The calibration target (power [kW], speed [rpm]) to mark; None: no mark.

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
    'speed [rpm]'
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
        ax.axvspan(rec.readings.fig5_low_rpm, rec.readings.fig5_high_rpm, color="0.92", zorder=0)
        ax.set(xlabel="speed [rpm]", ylabel=label)
        ax.legend(fontsize=8)
    fig.tight_layout()
    return fig


def fig6_figure(rec: Reconstruction):
    """Fig. 6: output power and efficiency of the four-valve engine over the supply pressure.

    Parameters
    ----------
    rec : Reconstruction
        The reconstruction (its ``fig6`` curve).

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
    ax.plot(rec.fig6.index, rec.fig6["power [kW]"], "C0o-", ms=3, label="output power")
    ax.set(xlabel="supply pressure [MPa]", ylabel="output power [kW]")
    right = ax.twinx()
    right.plot(rec.fig6.index, rec.fig6["efficiency [%]"], "C1s-", ms=3, label="efficiency")
    right.set_ylabel("energy efficiency [%]")
    right.grid(False)
    fig.legend(loc="upper left", bbox_to_anchor=(0.1, 0.9))
    fig.tight_layout()
    return fig


def fig10_figure(rec: Reconstruction, parameters=(("IVC", "deg"), ("EPD", "mm"))):
    """Fig. 10: efficiency (top) and power (bottom) against some of the eight parameters.

    Parameters
    ----------
    rec : Reconstruction
        The reconstruction (its ``fig10`` one-factor studies).
    parameters : sequence of tuple of str
        ``(parameter, unit)`` of each column of panels: keys of ``rec.fig10`` (LC, IVL, IVC, IHD, EVL, EVC, EPD,
        EHD) and the unit of their table (mm or deg).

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
    'IVC [deg]'
    """
    fig, axes = _figure(2, len(parameters), 5.0, sharey="row")
    for j, (name, unit) in enumerate(parameters):
        study = rec.fig10[name]
        axes[0, j].plot(study.index, study["efficiency [%]"], "o-")
        axes[1, j].plot(study.index, study["power [kW]"], "o-", color="C1")
        axes[1, j].set_xlabel(f"{name} [{unit}]")
    axes[0, 0].set_ylabel("efficiency [%]")
    axes[1, 0].set_ylabel("output power [kW]")
    fig.tight_layout()
    return fig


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
