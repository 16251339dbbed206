"""Charts of the tool-path paper (matplotlib): the readable points and times of its Fig. 3, the generated tool
paths of the case study, and Table 1's forces beside a force model.

Each function returns a new figure; fonts follow the matplotlib rcParams (the book's style sets 10-point
text), annotations are never smaller than 8 points.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from .book.plots import mark_printed

__all__ = ["fig3_times", "force_bars", "tool_paths"]

#: how each status of a printed time is marked: (marker, colour, size, legend text)
_STATUS_MARKS = {
    "reproduced": ("x", "C2", 8, "printed, reproduced"),
    "unavailable": ("x", "C3", 8, "printed, the two copies disagree"),
    "discrepancy": ("+", "C4", 10, "printed alike in both copies, not Eq. (1)"),
}


def _needs(frame: pd.DataFrame, columns: Sequence[str], what: str) -> None:
    missing = [c for c in columns if c not in frame.columns]
    if missing:
        raise ValueError(f"{what} needs the column(s) {', '.join(missing)}; it has {list(frame.columns)}")


def fig3_times(points: pd.DataFrame, times: pd.DataFrame, printed: Mapping, *, claims=None,
               prefix: str = "fig3.t.") -> plt.Figure:
    """The readable points of Fig. 3 (left) and their times by Eq. (1) against the printed ones (right).

    Parameters
    ----------
    points : pandas.DataFrame
        The points with known coordinates, indexed by point number, columns ``x`` and ``y`` [mm].
    times : pandas.DataFrame
        From :func:`mechrepro.isf.chained_times`: indexed by point, columns ``anchor`` and ``time`` [s] (one
        line per anchor's chain).
    printed : mapping
        Point -> ``(printed time [s], status)``: ``reproduced``, ``unavailable`` or ``discrepancy`` (another
        status, such as ``FAILED``, is drawn as a grey dot with its name).
    claims : mechrepro.book.claims.Claims, optional, keyword-only
        The paper's claims: each printed time is then drawn from its claim ``<prefix><point>``
        (:func:`mechrepro.book.plots.mark_printed`, with its printed precision), ``printed`` giving its status.
    prefix : str, keyword-only
        First part of the ids of the printed times.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For missing columns.
    """
    _needs(points, ("x", "y"), "points")
    _needs(times, ("anchor", "time"), "times")
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(7.0, 3.4), layout="constrained")
    ax1.plot(points.x, points.y, "o-", ms=3)
    for p, (x, y) in points[["x", "y"]].iterrows():
        ax1.annotate(str(p), (x, y), fontsize=9, xytext=(3, 3), textcoords="offset points")
    ax1.set(aspect="equal", xlabel="X [mm]", ylabel="Y [mm]")
    for k, (anchor, chain) in enumerate(times.groupby("anchor", sort=True)):
        ax2.plot(chain.index, chain.time, "s-", ms=4, color=f"C{k}", label=f"Eq. (1) from {anchor}")
    marks = dict(_STATUS_MARKS)
    marks.update({s: ("o", "C7", 6, f"printed, {s}") for _, s in printed.values() if s not in marks})
    for status, (marker, colour, size, text) in marks.items():
        at = [p for p, (_, s) in printed.items() if s == status]
        if at and claims is not None:
            mark_printed(ax2, claims, [f"{prefix}{p}" for p in at], at=at, marker=marker, color=colour, ms=size,
                         mew=2 if marker == "+" else 1, capsize=0, label=text, legend=False)
        elif at:
            ax2.plot(at, [printed[p][0] for p in at], marker, ms=size, mew=2 if marker == "+" else 1,
                     color=colour, ls="none", label=text)
    ax2.legend(fontsize=8, loc="upper left")
    first, last = int(min(times.index)), int(max(times.index))
    ax2.set(xlabel="point number", ylabel="calculated time [s]", xticks=range(first - 1, last + 1, 4))
    return fig


def tool_paths(study, parts: Sequence) -> plt.Figure:
    """The generated path of the last part in 3-D (left) and the wall profiles of every part (right).

    Parameters
    ----------
    study : mechrepro.isf.ToolPathStudy
        From :func:`mechrepro.isf.frustum_tool_paths` (its ``paths`` and ``layers`` by part name).
    parts : sequence of mechrepro.isf.Frustum
        The parts, in the legend's order (the last one is drawn in 3-D).

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For no parts, or a part the study does not hold.
    """
    if not parts:
        raise ValueError("tool_paths needs at least one part")
    missing = [p.name for p in parts if p.name not in study.paths]
    if missing:
        raise ValueError(f"the study has no tool path for {', '.join(missing)}")
    path = study.paths[parts[-1].name]
    fig = plt.figure(figsize=(7.0, 3.6))
    fig.subplots_adjust(left=0.0, right=0.98, wspace=0.45, bottom=0.14)
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    ax.plot(path.x, path.y, path.z, lw=0.4)
    ax.set(xlabel="X [mm]", ylabel="Y [mm]", zlabel="Z [mm]")
    ax2 = fig.add_subplot(1, 2, 2)
    for part in parts:
        z, r = study.layers[part.name]
        ax2.plot(r, z, "-" if part.step_down == 1 else "o", ms=1.5,
                 label=f"{part.wall_angle_deg:g}°, {part.height:g} mm, {part.step_down:g} mm")
    ax2.set(xlabel="contour radius [mm]", ylabel="depth Z [mm]")
    ax2.legend(title="φ, H, Δz", fontsize=9, title_fontsize=9, loc="lower right")
    return fig


def force_bars(fem, model, parts: Sequence) -> plt.Figure:
    """Table 1's FEM axial forces beside a force model's, one pair of bars per part.

    Parameters
    ----------
    fem, model : array_like
        Maximum axial force of each part [N]: the paper's FEM and the model.
    parts : sequence of mechrepro.isf.Frustum
        The parts, in the order of the forces.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    ValueError
        For forces and parts of different lengths.
    """
    fem, model = np.asarray(fem, dtype=float), np.asarray(model, dtype=float)
    if not len(fem) == len(model) == len(parts):
        raise ValueError(f"{len(fem)} FEM forces, {len(model)} model forces and {len(parts)} parts")
    fig, ax = plt.subplots(figsize=(7.0, 3.6))
    pos = np.arange(len(parts))
    ax.bar(pos - 0.2, fem, 0.4, label="FEM, Table 1 (paper)")
    ax.bar(pos + 0.2, model, 0.4, label="Aerens et al. (2010) model")
    ax.set_xticks(pos, [f"{p.wall_angle_deg:g}°/{p.height:g}/{p.step_down:g}" for p in parts])
    ax.set(xlabel="configuration φ / H [mm] / Δz [mm]", ylabel="maximum axial force [N]")
    ax.legend()
    return fig
