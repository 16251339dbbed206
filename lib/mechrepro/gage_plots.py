"""Charts of a gage study (matplotlib): measurements by part, R chart,
boxplots by operator and gage run charts.

Each function draws on the axes it is given and returns them; the axis label
of the response (with its unit) comes from the caller. Fonts follow the
matplotlib rcParams (the book's style sets 10-point text); annotations are
never smaller than 9 points.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from .gage_rr import RangeChart

__all__ = ["OPERATOR_MARKERS", "boxplot_by", "by_part", "operator_figures", "r_chart", "run_chart"]

#: marker of each operator, in order of appearance
OPERATOR_MARKERS = ("o", "s", "^", "D", "v", "P")

_SMALL = 9  # points: the smallest text on a chart


def by_part(ax: plt.Axes | None, data: pd.DataFrame, *, part: str, operator: str, response: str,
            ylabel: str) -> plt.Axes:
    """Every measurement by part, one marker per operator, with the part means joined.

    Parameters
    ----------
    ax : matplotlib.axes.Axes or None
        Where to draw (``None``: on a new figure, ``ax.figure``).
    data : pandas.DataFrame
        One row per measurement.
    part, operator, response : str
        Column names (parts of a nested study may repeat their labels under
        each operator: the part axis shows the labels).
    ylabel : str
        Label of the response axis, with its unit.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> import pandas as pd
    >>> data = pd.DataFrame({"part": [1, 1, 2, 2] * 2, "machine": [1] * 4 + [2] * 4,
    ...                      "US": [1.0, 1.2, 3.0, 3.1, 2.0, 2.2, 4.0, 3.8]})
    >>> ax = by_part(plt.figure().gca(), data, part="part", operator="machine", response="US", ylabel="US [mm]")
    >>> [t.get_text() for t in ax.get_legend().get_texts()]
    ['machine 1', 'machine 2']
    """
    ax = plt.figure().gca() if ax is None else ax
    parts = sorted(data[part].unique())
    ops = list(dict.fromkeys(data[operator]))
    width = 0.25
    for j, op in enumerate(ops):
        sub = data[data[operator] == op]
        offset = (j - (len(ops) - 1) / 2) * width
        x = sub[part].map({p: i for i, p in enumerate(parts)}) + offset
        (points,) = ax.plot(x, sub[response], OPERATOR_MARKERS[j % len(OPERATOR_MARKERS)], alpha=0.7,
                            label=f"{operator} {op}")
        means = sub.groupby(part)[response].mean().reindex(parts)
        ax.plot(np.arange(len(parts)) + offset, means, "-", color=points.get_color(), lw=1)
    ax.set_xticks(range(len(parts)), [str(p) for p in parts])
    ax.set_xlabel(part)
    ax.set_ylabel(ylabel)
    ax.legend()
    ax.grid(alpha=0.3)
    return ax


def r_chart(ax: plt.Axes, chart: RangeChart, *, ylabel: str, group_level: int = 0) -> plt.Axes:
    """Subgroup ranges in order with R-bar, UCL and LCL; out-of-control points ringed.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    chart : mechrepro.gage_rr.RangeChart
        The chart (ranges and limits).
    ylabel : str
        Label of the range axis, with its unit.
    group_level : int
        For subgroups indexed by several levels: the level (operator) whose
        groups are separated by vertical lines and named above the chart.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> import pandas as pd
    >>> from mechrepro.gage_rr import range_chart
    >>> data = pd.DataFrame({"g": [1, 1, 2, 2, 3, 3], "y": [0.1, 0.2, 0.5, 0.5, 0.2, 0.2]})
    >>> ax = r_chart(plt.figure().gca(), range_chart(data, subgroup="g", response="y"), ylabel="range [mm]")
    >>> ax.get_ylabel()
    'range [mm]'
    """
    r = chart.ranges
    x = np.arange(len(r))
    ax.plot(x, r.to_numpy(), "o-", ms=4, lw=1, label="subgroup range")
    out = r.index.isin(chart.out_of_control.index)
    ax.plot(x[out], r.to_numpy()[out], "o", ms=11, mfc="none", mec="red", mew=1.5, label="out of control")
    for y, name, style in ((chart.ucl, "UCL", "--"), (chart.rbar, "R̄", "-"), (chart.lcl, "LCL", "--")):
        ax.axhline(y, color="k", ls=style, lw=0.8)
        ax.annotate(f"{name} = {y:.3f}", (len(r) - 0.5, y), ha="right", va="bottom", fontsize=_SMALL)
    if isinstance(r.index, pd.MultiIndex):
        groups = r.index.get_level_values(group_level)
        labels = [str(i[-1]) for i in r.index]
        for g in pd.unique(groups)[1:]:
            ax.axvline(np.argmax(groups == g) - 0.5, color="grey", lw=0.8)
        for g in pd.unique(groups):
            idx = np.nonzero(groups == g)[0]
            ax.text(idx.mean(), 1.02, f"{r.index.names[group_level]} {g}", transform=ax.get_xaxis_transform(),
                    ha="center", fontsize=_SMALL)
        ax.set_xticks(x, labels)
        ax.set_xlabel(r.index.names[-1])
    else:
        ax.set_xticks(x, [str(i) for i in r.index])
        ax.set_xlabel(r.index.name or "subgroup")
    ax.set_ylabel(ylabel)
    ax.legend(loc="upper right", fontsize=_SMALL)  # the first operator's out-of-control points are often on the left
    ax.grid(alpha=0.3)
    return ax


def boxplot_by(ax: plt.Axes, data: pd.DataFrame, *, by: str, response: str, ylabel: str) -> plt.Axes:
    """Boxplot of a response per operator (whiskers at 1.5 IQR, outliers shown).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    data : pandas.DataFrame
        One row per measurement.
    by, response : str
        The grouping column (operator) and the response column.
    ylabel : str
        Label of the response axis, with its unit.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> import pandas as pd
    >>> data = pd.DataFrame({"machine": [1] * 6 + [2] * 6, "US": [1, 2, 3, 4, 5, 100] + [1, 2, 3, 4, 5, 6]})
    >>> ax = boxplot_by(plt.figure().gca(), data, by="machine", response="US", ylabel="US [mm]")
    >>> [t.get_text() for t in ax.get_xticklabels()]
    ['machine 1', 'machine 2']
    """
    groups = list(dict.fromkeys(data[by]))
    ax.boxplot([data.loc[data[by] == g, response].to_numpy() for g in groups], whis=1.5)
    ax.set_xticks(range(1, len(groups) + 1), [f"{by} {g}" for g in groups])
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3, axis="y")
    return ax


def run_chart(ax: plt.Axes, data: pd.DataFrame, *, part: str, operator: str, replicate: str, response: str,
              ylabel: str) -> plt.Axes:
    """Gage run chart: each part's replicates in order, per operator, with the grand mean.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Where to draw.
    data : pandas.DataFrame
        One row per measurement.
    part, operator, replicate, response : str
        Column names.
    ylabel : str
        Label of the response axis, with its unit.

    Returns
    -------
    matplotlib.axes.Axes

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> import pandas as pd
    >>> data = pd.DataFrame({"part": [1, 1, 2, 2] * 2, "machine": [1] * 4 + [2] * 4, "rep": [1, 2] * 4,
    ...                      "US": [1.0, 1.2, 3.0, 3.1, 2.0, 2.2, 4.0, 3.8]})
    >>> ax = run_chart(plt.figure().gca(), data, part="part", operator="machine", replicate="rep",
    ...                response="US", ylabel="US [mm]")
    >>> ax.get_xlabel()
    'part (replicates in order)'
    """
    parts = sorted(data[part].unique())
    ops = list(dict.fromkeys(data[operator]))
    n_rep = data[replicate].nunique()
    for j, op in enumerate(ops):
        sub = data[data[operator] == op].sort_values([part, replicate])
        x = sub[part].map({p: i for i, p in enumerate(parts)}) * (n_rep + 1) + sub[replicate].rank(method="dense")
        for p in parts:
            sel = sub[part] == p
            ax.plot(x[sel], sub.loc[sel, response], OPERATOR_MARKERS[j % len(OPERATOR_MARKERS)] + "-",
                    color=f"C{j}", ms=4, lw=0.8, label=f"{operator} {op}" if p == parts[0] else None)
    ax.axhline(data[response].mean(), color="k", lw=0.8, ls=":", label="grand mean")
    ax.set_xticks([i * (n_rep + 1) + (n_rep + 1) / 2 for i in range(len(parts))], [str(p) for p in parts])
    ax.set_xlabel(f"{part} (replicates in order)")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=_SMALL)
    ax.grid(alpha=0.3)
    return ax


def operator_figures(data: pd.DataFrame, *, part: str, operator: str, replicate: str,
                     labels: dict[str, str]) -> tuple[plt.Figure, plt.Figure]:
    """Boxplots per operator and gage run charts, one panel per response (the paper's Figs. 11 and 12).

    Parameters
    ----------
    data : pandas.DataFrame
        One row per measurement.
    part, operator, replicate : str
        Column names.
    labels : dict of str to str
        Response column -> axis label with its unit, in panel order.

    Returns
    -------
    (matplotlib.figure.Figure, matplotlib.figure.Figure)
        The boxplots (panels side by side) and the run charts (panels stacked).

    Raises
    ------
    ValueError
        If ``labels`` is empty.
    KeyError
        If a column named in ``part``, ``operator``, ``replicate`` or ``labels`` is missing from ``data``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import pandas as pd
    >>> data = pd.DataFrame({"part": [1, 1, 2, 2] * 2, "machine": [1] * 4 + [2] * 4, "rep": [1, 2] * 4,
    ...                      "US": [1.0, 1.2, 3.0, 3.1, 2.0, 2.2, 4.0, 3.8]})
    >>> boxes, runs = operator_figures(data, part="part", operator="machine", replicate="rep",
    ...                                labels={"US": "US [mm]"})
    >>> [ax.get_ylabel() for ax in boxes.axes + runs.axes]
    ['US [mm]', 'US [mm]']
    """
    if not labels:
        raise ValueError("labels: give at least one response column and its axis label")
    n = len(labels)
    boxes, axes = plt.subplots(1, n, figsize=(7.0, 3.4), layout="constrained", squeeze=False)
    for ax, (y, label) in zip(axes[0], labels.items(), strict=True):
        boxplot_by(ax, data, by=operator, response=y, ylabel=label)
    runs, axes = plt.subplots(n, 1, figsize=(7.0, 3.2 * n), layout="constrained", squeeze=False)
    for ax, (y, label) in zip(axes[:, 0], labels.items(), strict=True):
        run_chart(ax, data, part=part, operator=operator, replicate=replicate, response=y, ylabel=label)
    return boxes, runs
