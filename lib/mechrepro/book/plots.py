"""Figures of the book's machinery (not of any model).

:func:`robustness_chart` draws, for every swept ``reconstruction`` claim of a
paper, the printed value against the range our reconstruction reaches over
everything the paper leaves open: the picture behind each ``inconclusive``
and each robust disagreement.
"""

from __future__ import annotations

from .claims import Claims
from .evidence import EVIDENCE_SHORT

__all__ = ["robustness_chart"]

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
