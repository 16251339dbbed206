"""Figures of the book's machinery (not of any model).

:func:`robustness_chart` draws, for every swept ``reconstruction`` claim of a
paper, the printed value against the range our reconstruction reaches over
everything the paper leaves open: the picture behind each ``inconclusive``
and each robust disagreement.

:func:`mark_printed` marks on a redrawn figure the values the paper prints
for it (a table entry, a peak or a level stated in the text), taken from the
paper's claims by id, never typed: each as a distinct marker with an error bar
of its printed precision, or as a level with its printed band, and one legend
entry naming where it is printed.
"""

from __future__ import annotations

import math
import re

import numpy as np

from .claims import Claims
from .evidence import EVIDENCE_SHORT

__all__ = ["mark_printed", "printed_label", "robustness_chart"]

#: how a printed value is drawn: distinct from the book's model curves (C0, C1, ...) and markers
PRINTED_STYLE = {"color": "black", "marker": "D", "ms": 6.5, "mfc": "white", "mew": 1.6, "capsize": 3.5}

#: one colour per evidence class (as the verdict box's chips), named as the glossary names them
_COLOURS = {"reproduced": "#2e7d32", "inconclusive": "#1f5fa8", "contradiction": "#b3261e", "disagreement": "#b26a00",
            "calibration": "#6a1b9a", "FAILED": "#c62828"}


def _label(c, width: int = 52, head: int | None = None) -> str:
    """A claim's quantity in words, shortened (keeping its first ``head`` characters and its end), with its source."""
    q = c.quantity
    if len(q) > width:
        q = (q[: width - 1].rstrip() + "…" if head is None else
             q[:head].rstrip() + "…" + q[len(q) - (width - head - 1):].lstrip())
    return f"{q} ({c.source.split(';')[0]})"


def _labels(chosen) -> list[str]:
    """Distinct labels: where two shortened quantities read the same, their ends are shown instead."""
    labels = [_label(c) for c in chosen]
    for k, c in enumerate(chosen):
        if labels.count(labels[k]) > 1:
            labels[k] = _label(c, head=18)
    return labels


def robustness_chart(claims: Claims, ids=None, ax=None):
    """The share of its plausible box in which each swept claim reproduces: the number its verdict follows.

    One bar per swept claim (numbers and predicates alike), coloured by status, labelled with the quantity in
    words; a line at one half (reproduced from there) and a mark at zero for a claim no point reproduces.

    Parameters
    ----------
    claims : Claims
        The paper's claims, after the notebook's checks.
    ids : sequence of str, optional
        The claims to draw (default: every checked claim with a share).
    ax : matplotlib Axes, optional
        Draw here.

    Returns
    -------
    matplotlib.figure.Figure or None
        ``None`` when there is nothing to draw.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> from mechrepro.book.claims import Robustness
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "claims.csv"
    >>> _ = f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note,passage\\n"
    ...                  "a,a gap,12.34,mm,Table 1,,reconstruction,inconclusive,an unprinted gap,\\n")
    >>> claims = Claims("demo", f)
    >>> robustness_chart(claims) is None  # nothing checked yet
    True
    >>> rob = Robustness(inputs={"gap": [0.1, 0.3, "typical gaps"]}, samples=4, central=12.0, range=(10.0, 13.0),
    ...                  values=(10.0, 12.34, 13.0, 12.0))
    >>> _ = claims.check("a", 12.0, robustness=rob)
    >>> fig = robustness_chart(claims)
    >>> fig.axes[0].get_xlabel()[:38], [t.get_text() for t in fig.axes[0].get_yticklabels()]
    ('share of the plausible box reproducing', ['a gap (Table 1)'])
    >>> import matplotlib.pyplot as plt
    >>> plt.close(fig)
    """
    import matplotlib.pyplot as plt

    chosen = [c for c in claims if c.checked and c.share is not None and c.robustness is not None
              and (ids is None or c.id in ids)]
    if not chosen:
        return None
    if ax is None:
        fig, ax = plt.subplots(figsize=(7.0, max(1.6, 0.3 * len(chosen) + 1.1)))
    else:
        fig = ax.figure
    for y, c in enumerate(chosen):
        colour = _COLOURS.get(c.evidence, "grey")
        ax.barh(y, c.share, color=colour, alpha=0.65)
        if c.share == 0.0:  # an empty bar would hide the row: mark the zero
            ax.plot(0.0, y, "|", color=colour, ms=12, mew=3, clip_on=False)
            words = ("no sampled point; the computed values span the printed one" if c.reachable() else
                     "no point of the box, nor the targeted search")
            ax.annotate(words, (0.0, y), xytext=(8, 0), textcoords="offset points", va="center",
                        fontsize=8, color=colour)
    ax.axvline(0.5, color="black", lw=1, ls="--")
    ax.set_xlim(0, 1)
    ax.set_yticks(range(len(chosen)), _labels(chosen), fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("share of the plausible box reproducing the printed value (dashed: one half)")
    handles = [plt.Line2D([], [], color=col, lw=6, alpha=0.65, label=EVIDENCE_SHORT[k][0])
               for k, col in _COLOURS.items() if any(c.evidence == k for c in chosen)]
    ax.legend(handles=handles, fontsize=8, loc="lower right", frameon=False, bbox_to_anchor=(1.0, 1.0),
              ncols=len(handles))
    fig.tight_layout()
    return fig


def _source_words(source: str) -> str:
    """Where a claim is printed, for a legend: ``"Sec. 3.6 text (Fig. 5)"`` -> ``"text, Sec. 3.6"``."""
    parts = [p.strip() for p in re.split(r";|, (?=Fig)", source) if p.strip()]
    parts = [p for p in parts if p.lower() != "abstract"] or parts or [""]
    first = re.sub(r"\s*\(.*?\)", "", parts[0]).strip()
    m = re.fullmatch(r"(Secs?\.\s*[\w.\-–]+)(?:\s+text)?", first)
    return f"text, {m.group(1)}" if m else first


def printed_label(claims: Claims, ids) -> str:
    """The legend entry of printed values: ``"printed (Table 6)"`` or ``"printed (text, Sec. 3.6)"``.

    Parameters
    ----------
    claims : Claims
        The paper's claims.
    ids : str or sequence of str
        The claims marked together.

    Returns
    -------
    str
        ``printed (<where>)``, the distinct places joined by ``"; "`` in the order of ``ids``.

    Raises
    ------
    ClaimsError
        For an unknown id.
    """
    ids = [ids] if isinstance(ids, str) else list(ids)
    where = list(dict.fromkeys(_source_words(claims[cid].source) for cid in ids))
    return f"printed ({'; '.join(w for w in where if w)})" if any(where) else "printed"


def _number(claims: Claims, cid: str, what: str):
    """A claim's printed value and interval ends, refusing a claim that is not a number."""
    claim = claims[cid]  # ClaimsError (a ValueError) naming an unknown id
    if claim.kind != "number":
        raise ValueError(f"mark_printed: {what} claim {cid!r} is printed as {claim.published!r}, not a number; "
                         "it has no place on an axis")
    lo, hi = claims.printed_interval(cid)
    return claim.printed.value, lo, hi


def _refresh_legend(ax, handles) -> None:
    """Add ``handles`` to the axes' legend, keeping its existing entries, place and font size."""
    old = ax.get_legend()
    kw = {}
    if old is not None:
        texts = old.get_texts()
        kw = {"loc": getattr(old, "_loc", "best"), "ncols": getattr(old, "_ncols", 1),
              "frameon": old.get_frame_on(), "fontsize": texts[0].get_fontsize() if texts else None}
        if getattr(old, "_bbox_to_anchor", None) is not None:
            kw["bbox_to_anchor"] = old._bbox_to_anchor
        if old.get_title().get_text():
            kw["title"] = old.get_title().get_text()
        handles = [*old.legend_handles, *handles]
        labels = [t.get_text() for t in texts] + [h.get_label() for h in handles[len(texts):]]
    else:  # every labelled artist of the axes (the model's curves too), ours among them
        handles, labels = ax.get_legend_handles_labels()
    ax.legend(handles, labels, **{k: v for k, v in kw.items() if v is not None})


def mark_printed(ax, claims: Claims, ids, at=None, *, axis: str = "y", scale: float = 1.0, offset: float = 0.0,
                 label: str | None = None, annotate: bool = False, legend: bool = True, **style):
    """Mark the paper's printed values on a redrawn figure, taken from its claims by id.

    Each value is a distinct marker (a white diamond edged black) with an error bar spanning the interval its
    printed digits stand for (:meth:`Claims.printed_interval`: half a unit of the last digit when rounded); a
    value with no printed position (``at=None``) is a level: a dashed line across the axes, a diamond at each end,
    with its printed band.
    One legend entry names where the values are printed (:func:`printed_label`).

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        The figure's axes.
    claims : Claims
        The paper's claims.
    ids : str or sequence of str
        The claims whose printed numbers are marked (values on ``axis``).
    at : float, str, sequence of float or str, or None
        The position of each mark along the other axis, in that axis' unit: a number (where the paper states
        the value: 450 rpm), or a claim id whose printed number is the position (a printed peak speed, drawn
        with its own error bar). One for all ids or one per id. ``None``: the paper prints no position; each
        value is drawn as a level.
    axis : {"y", "x"}
        The axis the values belong to.
    scale, offset : float
        The axis position of a printed value ``v`` is ``offset + scale v`` (``scale`` 1e-3 for W to kW; an
        overshoot in % of a step ``s`` above a final force ``f``: ``scale = s / 100``, ``offset = f``; a settling
        time after a step at ``t0``: ``offset = t0``). They apply to the values only, not to ``at``.
    label : str, optional
        The legend entry (default: :func:`printed_label`).
    annotate : bool
        Also write each printed text (and unit) beside its mark.
    legend : bool
        Add the entry to the axes' legend (keeping its other entries).
    **style : dict
        Matplotlib keywords overriding the marker style (``color``, ``marker``, ``ms``...).

    Returns
    -------
    list of matplotlib artists
        The error-bar container (or the lines and bands of levels), then any annotations.

    Raises
    ------
    ValueError
        For no id, an unknown id (:class:`ClaimsError`), a claim that is not a number, an unknown ``axis``, a
        non-finite or zero ``scale``, a non-finite ``offset``, or a number of positions that is neither one nor
        one per id.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import matplotlib.pyplot as plt
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "claims.csv"
    >>> _ = f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note,passage\\n"
    ...                  "peak,peak power,3.6,kW,Sec. 3.6 text (Fig. 5),,printed,reproduce,,\\n"
    ...                  "speed,peak speed,600,rpm,Sec. 3.6 text (Fig. 5),,printed,reproduce,,\\n")
    >>> claims = Claims("demo", f)
    >>> fig, ax = plt.subplots()
    >>> (bars,) = mark_printed(ax, claims, "peak", at="speed")
    >>> bars.lines[0].get_xydata().tolist(), ax.get_legend().get_texts()[0].get_text()
    ([[600.0, 3.6]], 'printed (text, Sec. 3.6)')
    >>> mark_printed(ax, claims, "nope")
    Traceback (most recent call last):
    ...
    mechrepro.book.claims.ClaimsError: ...claims.csv: no claim with id 'nope'
    >>> plt.close(fig)
    """
    ids = [ids] if isinstance(ids, str) else list(ids)
    if not ids:
        raise ValueError("mark_printed: no claim ids given")
    if axis not in ("x", "y"):
        raise ValueError(f"mark_printed: axis must be 'x' or 'y', not {axis!r}")
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale != 0):
        raise ValueError(f"mark_printed: scale must be a finite non-zero number, not {scale!r}")
    if not (isinstance(offset, (int, float)) and math.isfinite(offset)):
        raise ValueError(f"mark_printed: offset must be a finite number, not {offset!r}")
    values = offset + np.array([_number(claims, cid, "the") for cid in ids], dtype=float) * scale  # value, lo, hi
    if scale < 0:
        values[:, [1, 2]] = values[:, [2, 1]]
    label = printed_label(claims, ids) if label is None else label
    kw = {**PRINTED_STYLE, **style}
    artists = []
    if at is None:
        line, span = (ax.axhline, ax.axhspan) if axis == "y" else (ax.axvline, ax.axvspan)
        for i, (v, lo, hi) in enumerate(values):
            artists.append(line(v, color=kw["color"], lw=1.5, ls=(0, (5, 3)), zorder=6, marker=kw["marker"],
                                ms=kw["ms"], mfc=kw["mfc"], mew=kw["mew"], clip_on=False,
                                label=label if i == 0 else "_nolegend_"))  # a diamond at each end
            artists.append(span(lo, hi, color=kw["color"], alpha=0.15, lw=0, zorder=3))
        handles = artists[:1]
    else:
        at = [at] if isinstance(at, (str, int, float, np.number)) else list(at)
        if len(at) == 1:
            at = at * len(ids)
        if len(at) != len(ids):
            raise ValueError(f"mark_printed: {len(at)} positions for {len(ids)} claims; give one, or one per claim")
        pos = np.array([_number(claims, a, "the position") if isinstance(a, str) else (float(a),) * 3
                        for a in at], dtype=float)
        if not np.isfinite(pos).all():
            raise ValueError(f"mark_printed: positions must be finite, not {at!r}")
        err = np.abs(values[:, [1, 2]].T - values[:, 0])
        pos_err = np.abs(pos[:, [1, 2]].T - pos[:, 0])
        xy = (pos[:, 0], values[:, 0]) if axis == "y" else (values[:, 0], pos[:, 0])
        xerr, yerr = (pos_err, err) if axis == "y" else (err, pos_err)
        bars = ax.errorbar(*xy, xerr=xerr if xerr.any() else None, yerr=yerr if yerr.any() else None,
                           fmt=kw.pop("marker"), ls="none", label="_nolegend_", zorder=6, ecolor=kw["color"],
                           mec=kw.pop("color"), **kw)
        bars.lines[0].set_label(label)  # the legend shows the marker alone (the bars are a hair wide there)
        artists.append(bars)
        handles = [bars.lines[0]]
    if annotate:
        for a, (cid, (v, _, _)) in enumerate(zip(ids, values, strict=True)):
            unit = claims[cid].unit
            text = claims[cid].published + (f" {unit}" if unit and unit != "-" else "")
            if at is None:
                xy, offset = ((1.0, v), (-4, 3)) if axis == "y" else ((v, 1.0), (3, -12))
                coords = ax.get_yaxis_transform() if axis == "y" else ax.get_xaxis_transform()
                artists.append(ax.annotate(text, xy, xytext=offset, textcoords="offset points", xycoords=coords,
                                           ha="right" if axis == "y" else "left", fontsize=9))
            else:
                p = pos[a, 0]
                artists.append(ax.annotate(text, (p, v) if axis == "y" else (v, p), xytext=(6, 6),
                                           textcoords="offset points", fontsize=9))
    if legend:
        _refresh_legend(ax, handles)
    return artists
