"""Plots of a QFT design: the Nichols chart, bounds per frequency with the forbidden side shaded,
and worst case against specification.

- :func:`plot_nichols`: templates, bounds (solid where the loop must lie above,
  dashed where it must lie below, the toolbox's convention), the nominal loop
  and constant closed-loop magnitude contours (M-circles, drawn by
  ``control.nichols_grid``).
- :func:`plot_bounds`: one panel per frequency, the forbidden magnitude
  intervals shaded, the nominal loop's point marked; the parts of an
  intersection in their own colours.
- :func:`plot_worst_case`: per specification, the worst closed-loop magnitude
  over all plants against frequency and the limit (the toolbox's ``chksiso``),
  with the region beyond the limit shaded.

The functions draw on a given matplotlib Axes or create a
``matplotlib.figure.Figure`` (never ``pyplot``; no ``show()``).

References
----------
C. Borghesani, Y. Chait, O. Yaniv (2003), *QFT Frequency Domain Control Design
Toolbox, User's Guide*, ch. 3 (Figs. 15-20 bounds, 27-29 analysis) and ch. 6
(``plotbnds``, ``chksiso``).
"""

from __future__ import annotations

import control
import numpy as np

from .bounds import Bounds
from .design import nominal_loop
from .frequency import check_omega, db, freqresp, nichols_coordinates
from .plants import Templates
from .verification import Verification

__all__ = ["plot_bounds", "plot_nichols", "plot_worst_case"]


def _figure(figsize):
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained")


def _colours(n: int):
    import matplotlib

    cmap = matplotlib.colormaps["tab10" if n <= 10 else "viridis"]
    return [cmap(i % 10) if n <= 10 else cmap(i / max(1, n - 1)) for i in range(n)]


def _runs(mask: np.ndarray):
    edges = np.flatnonzero(np.diff(np.r_[0, mask.astype(int), 0]))
    return list(zip(edges[::2], edges[1::2], strict=True))


def _draw_bound(ax, phase, f, colour, label, *, shade: bool, ylim=(-1e3, 1e3), alpha=0.15):
    """Edges (solid: allowed above; dashed: allowed below) and optional shading of one frequency's intervals."""
    lo_lim, hi_lim = ylim
    for k in range(f.shape[1]):
        lo, hi = f[:, k, 0], f[:, k, 1]
        for a, b in _runs(~np.isnan(lo)):
            x = phase[a:b]
            top, bot = np.clip(hi[a:b], lo_lim, hi_lim), np.clip(lo[a:b], lo_lim, hi_lim)
            if shade:
                ax.fill_between(x, bot, top, color=colour, alpha=alpha, lw=0, step=None)
            if np.any(np.isfinite(hi[a:b])):
                ax.plot(x, np.where(np.isfinite(hi[a:b]), hi[a:b], np.nan), color=colour, lw=1.3, label=label)
                label = None
            if np.any(np.isfinite(lo[a:b])):
                ax.plot(x, np.where(np.isfinite(lo[a:b]), lo[a:b], np.nan), color=colour, lw=1.3, ls="--",
                        label=label)
                label = None
    return label


def _loop_function(tpl, loop, controller):
    if loop is not None:
        return lambda w: freqresp(loop, w)
    if controller is not None and tpl is not None:
        return lambda w: nominal_loop(tpl, controller, w)
    return None


def _sheet(phase_deg):
    """Phases [deg] taken modulo 360 into [-360, 0) (0 deg itself stays 0)."""
    p = np.asarray(phase_deg, float)
    return np.where(np.isclose(p % 360.0, 0.0) & (p >= 0), 0.0, (p % 360.0) - 360.0)


# Where a frequency label may go around its mark: offset [points] and alignment, tried in this order.
_LABEL_SPOTS = ((4, 4, "left", "bottom"), (4, -4, "left", "top"), (-4, 4, "right", "bottom"),
                (-4, -4, "right", "top"), (0, 7, "center", "bottom"), (0, -7, "center", "top"))


def _renderer(fig):
    """A renderer of the figure after its layout has run (an Agg canvas is attached to a bare Figure)."""
    if not hasattr(fig.canvas, "get_renderer"):
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        FigureCanvasAgg(fig)
    engine = fig.get_layout_engine()
    if engine is not None:  # settle the axes' size first: labels are placed in display coordinates
        engine.execute(fig)
    return fig.canvas.get_renderer()


def _place_labels(ax, x, y, texts, fontsize: float = 7.0) -> list:
    """Label points with texts that neither overlap one another nor leave the axes: each label tries the spots of
    ``_LABEL_SPOTS`` around its point and is left out (the point stays marked) when none is free."""
    renderer = _renderer(ax.figure)
    frame = ax.get_window_extent(renderer)
    placed, boxes = [], []
    for xi, yi, text in zip(x, y, texts, strict=True):
        if not (np.isfinite(xi) and np.isfinite(yi)):
            continue
        for dx, dy, ha, va in _LABEL_SPOTS:
            a = ax.annotate(text, (xi, yi), textcoords="offset points", xytext=(dx, dy), ha=ha, va=va,
                            fontsize=fontsize, annotation_clip=True)
            box = a.get_window_extent(renderer)
            inside = (box.x0 >= frame.x0 and box.x1 <= frame.x1 and box.y0 >= frame.y0 and box.y1 <= frame.y1)
            if inside and not any(box.overlaps(b) for b in boxes):
                placed.append(a)
                boxes.append(box)
                break
            a.remove()
    return placed


def plot_nichols(tpl: Templates | None = None, bounds: Bounds | None = None, loop=None, *, controller=None,
                 omega=None, omega_marks=None, mcircles=(-12.0, -6.0, -3.0, 0.0, 1.0, 2.0, 3.0, 6.0, 12.0),
                 shade: bool = False, wrap: bool | None = None, ax=None):
    """Nichols chart (open-loop phase in deg against gain in dB) of templates, bounds, the nominal loop, M-circles.

    Parameters
    ----------
    tpl : Templates, optional
        Templates, drawn at the nominal loop points ``L0(jω_k) P_i/P0`` when the loop
        is known, else the raw plant points.
    bounds : Bounds, optional
        One colour per frequency, labelled ``ω = … rad/s``; solid edges where the loop
        must lie above, dashed where it must lie below.
    loop : control LTI, optional
        The nominal loop ``L0``; or give ``controller`` with ``tpl`` (``L0 = P0 G``).
    controller : control LTI, optional
        The controller G.
    omega : array_like, optional
        Frequencies of the loop curve [rad/s] (default 500 log-spaced points from a decade below the lowest
        template/bound frequency to a decade above the highest).
    omega_marks : array_like, optional
        Frequencies marked on the loop [rad/s] (default the template and bound frequencies). Each mark is
        labelled with its frequency where a label fits: labels are placed around their marks so that no two
        overlap and none leaves the axes, and a label with no free place is left out.
    mcircles : sequence of float
        Closed-loop magnitudes of the M-circles [dB] (``control.nichols_grid``); empty for none.
    shade : bool
        Shade the forbidden regions.
    wrap : bool, optional
        Draw the loop and the templates on one sheet: phases taken modulo 360 deg into [-360, 0), the loop
        curve broken where it crosses an edge of the sheet (the toolbox's single-sheeted chart, manual ch. 7).
        Default: only when the loop's unwrapped phase leaves [-360, 0] (a loop reaching -1248 deg, say).
    ax : matplotlib Axes, optional
        Where to draw (default a new Figure).

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on: x the open-loop phase [deg] over [-360, 0], y the open-loop gain [dB].

    Raises
    ------
    ValueError
        If ``omega`` or ``omega_marks`` is not a non-empty 1-D array of positive finite frequencies.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 3 ("Design (Loop Shaping)" on the
    Nichols chart) and ch. 6 (``plotbnds``, ``lpshape``); I. Horowitz (1993), *Quantitative Feedback Design
    Theory (QFT)*, QFT Publications, ch. 2 (templates).

    Examples
    --------
    >>> from mechrepro.qft import templates, stability_bound
    >>> tpl = templates(lambda s, k: k / (s * (s + 1)), {"k": [1.0, 4.0]}, [1.0])
    >>> ax = plot_nichols(tpl, stability_bound(tpl, 1.3), controller=control.tf([1.0], [1.0]))
    >>> ax.get_xlabel()
    'open-loop phase (deg)'
    """
    if ax is None:
        ax = _figure((8, 6)).add_subplot()
    if len(mcircles):
        mags = np.asarray(mcircles, float)
        _, phase_lines, mag_labels, _ = control.nichols_grid(cl_mags=mags, cl_phases=np.array([-359.75, -0.25]),
                                                             ax=ax, label_cl_phases=False)
        for line in phase_lines:
            line.remove()
        for text, m in zip(mag_labels, mags, strict=False):  # control labels with the full repr of each value
            text.set_text(f"{m:.3g} dB")
    freqs = []
    if bounds is not None:
        freqs += bounds.omega.tolist()
    if tpl is not None:
        freqs += tpl.omega.tolist()
    freqs = np.unique(np.asarray(freqs, float))
    cols = dict(zip(freqs.tolist(), _colours(freqs.size), strict=True))
    Lfun = _loop_function(tpl, loop, controller)
    if Lfun is not None:
        if omega is None:
            omega = np.geomspace(freqs.min() / 10 if freqs.size else 1e-2, freqs.max() * 10 if freqs.size else 1e3,
                                 500)
        w_line = check_omega(omega)
        ph, mag = nichols_coordinates(Lfun(w_line))
        if wrap is None:
            wrap = bool(np.min(ph) < -360.0 - 1e-9 or np.max(ph) > 1e-9)
    sheet = _sheet if wrap else (lambda x: x)
    labelled = set()
    if bounds is not None:
        for i, w in enumerate(bounds.omega):
            lab = None if w in labelled else f"ω = {w:g} rad/s"
            labelled.add(w)
            _draw_bound(ax, bounds.phase, bounds.forbidden[i], cols[w], lab, shade=shade)
    if tpl is not None:
        L0k = Lfun(tpl.omega) if Lfun is not None else tpl.nominal
        ph0, m0 = nichols_coordinates(L0k)
        rel = tpl.ratio()
        for k, w in enumerate(tpl.omega):
            lab = None if w in labelled else f"ω = {w:g} rad/s"
            labelled.add(w)
            ax.plot(sheet(ph0[k] + np.degrees(np.angle(rel[k]))), m0[k] + db(rel[k]), ".", ms=3, color=cols[w],
                    alpha=0.6, label=lab)
    if Lfun is not None:
        if wrap:
            ph_w = sheet(ph)
            jump = np.r_[False, np.abs(np.diff(ph_w)) > 180.0]  # break the curve at the sheet's edges
            ph_w, mag_w = np.insert(ph_w, np.flatnonzero(jump), np.nan), np.insert(mag, np.flatnonzero(jump), np.nan)
            ax.plot(ph_w, mag_w, color="k", lw=1.6, label="nominal loop $L_0(j\\omega)$")
        else:
            ax.plot(ph, mag, color="k", lw=1.6, label="nominal loop $L_0(j\\omega)$")
        marks = freqs if omega_marks is None else check_omega(omega_marks, "omega_marks")
        if marks.size:
            pm, mm = nichols_coordinates(Lfun(marks), unwrap=False)
            ph_ref = np.interp(np.log(marks), np.log(w_line), ph)
            pm = sheet(pm + 360.0 * np.round((ph_ref - pm) / 360.0))
            ax.plot(pm, mm, "o", color="k", ms=4)
            mark_labels = (pm, mm, [f"{wv:g}" for wv in marks])
    ax.set_xlabel("open-loop phase (deg)")
    ax.set_ylabel("open-loop gain (dB)")
    ax.set_xlim(-360, 0)
    ax.set_xticks(np.arange(-360, 1, 45))
    ax.relim()
    ax.autoscale(axis="y")
    ax.grid(True, lw=0.3, alpha=0.5)
    if Lfun is not None and marks.size:
        _place_labels(ax, *mark_labels)
    if labelled or Lfun is not None:
        ax.legend(fontsize=7, loc="best")
    return ax


def plot_bounds(bounds: Bounds, omega=None, *, tpl: Templates | None = None, controller=None, loop=None,
                ncols: int = 4, ylim=None, figure=None):
    """Bounds one frequency per panel, forbidden magnitudes shaded, the nominal loop's point marked.

    Parameters
    ----------
    bounds : Bounds
        Bounds; an intersection is drawn part by part (one colour per specification).
    omega : array_like, optional
        Which bound frequencies to draw [rad/s] (default all of ``bounds.omega``).
    tpl : Templates, optional
        The templates, whose nominal plant ``P0`` with ``controller`` gives the loop ``L0 = P0 G`` to mark.
    controller : control LTI, optional
        The controller G (used with ``tpl``).
    loop : control LTI, optional
        The nominal loop ``L0`` itself (takes precedence over ``tpl`` and ``controller``).
    ncols : int
        Panels per row.
    ylim : tuple of float, optional
        ``(lo, hi)`` of the gain axis [dB] (default the range of the finite bound edges, padded by 10 % of it,
        at least 1 dB).
    figure : matplotlib Figure, optional
        Where to draw (default a new Figure).

    Returns
    -------
    matplotlib.figure.Figure
        One panel per frequency (phase [deg] against gain [dB]); unused panels hidden.

    Raises
    ------
    ValueError
        If ``bounds`` is not a :class:`~mechrepro.qft.bounds.Bounds`, or ``omega`` is not a non-empty 1-D array
        of positive finite frequencies.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 3 (Figs. 15-20) and ch. 6 (``plotbnds``).

    Examples
    --------
    >>> from mechrepro.qft import templates, stability_bound
    >>> tpl = templates(lambda s, k: k / (s * (s + 1)), {"k": [1.0, 4.0]}, [1.0, 5.0])
    >>> fig = plot_bounds(stability_bound(tpl, 1.3))
    >>> [ax.get_title() for ax in fig.axes]
    ['ω = 1 rad/s', 'ω = 5 rad/s']
    """
    if not isinstance(bounds, Bounds):
        raise ValueError(f"bounds must be a Bounds, got {type(bounds).__name__}")
    ws = bounds.omega if omega is None else check_omega(omega)
    parts = list(bounds.parts or (bounds,))
    cols = _colours(len(parts))
    Lfun = _loop_function(tpl, loop, controller)
    n = ws.size
    nc = max(1, min(int(ncols), n))
    nr = int(np.ceil(n / nc))
    fig = figure if figure is not None else _figure((3.2 * nc, 2.6 * nr))
    axes = fig.subplots(nr, nc, squeeze=False, sharex=True)
    finite = bounds.forbidden[np.isfinite(bounds.forbidden)]
    if ylim is None:
        lo, hi = (np.min(finite), np.max(finite)) if finite.size else (-20.0, 20.0)
        pad = 0.1 * max(hi - lo, 10.0)
        ylim = (lo - pad, hi + pad)
    for i, ax in enumerate(axes.ravel()):
        if i >= n:
            ax.set_visible(False)
            continue
        w = float(ws[i])
        for c, p in zip(cols, parts, strict=True):
            hit = np.flatnonzero(np.isclose(p.omega, w, rtol=1e-9, atol=0))
            if hit.size:
                label = (p.spec.describe() if p.spec is not None else p.name) if i == 0 else None
                _draw_bound(ax, p.phase, p.forbidden[hit[0]], c, label, shade=True, ylim=ylim, alpha=0.25)
        if Lfun is not None:
            ph, mag = nichols_coordinates(Lfun(np.array([w])), unwrap=False)
            ax.plot(ph, mag, "k*", ms=9, label="$L_0(j\\omega)$" if i == 0 else None)
        ax.set_title(f"ω = {w:g} rad/s", fontsize=9)
        ax.set_xlim(-360, 0)
        ax.set_ylim(*ylim)
        ax.set_xticks(np.arange(-360, 1, 90))
        ax.grid(True, lw=0.3, alpha=0.5)
        if i % nc == 0:
            ax.set_ylabel("open-loop gain (dB)")
        if i >= n - nc:
            ax.set_xlabel("open-loop phase (deg)")
    handles, labels = axes.ravel()[0].get_legend_handles_labels()
    if labels:
        fig.legend(handles, labels, loc="outside upper center", ncols=min(len(labels), 2), fontsize=7)
    return fig


def plot_worst_case(verification: Verification, names=None, *, ncols: int = 2, figure=None):
    """Worst closed-loop magnitude over all plants against the specification, per spec (like ``chksiso``).

    Parameters
    ----------
    verification : Verification
        A result of :func:`~mechrepro.qft.verification.verify`.
    names : sequence of str, optional
        Which frequency-domain specifications to draw (default all).
    ncols : int
        Panels per row.
    figure : matplotlib Figure, optional
        Where to draw (default a new Figure).

    Returns
    -------
    matplotlib.figure.Figure
        Per spec: the worst (for tracking also the best) magnitude over the plants, solid;
        the limit, dashed, with the violating side shaded; the worst frequency of the
        worst plant marked. Frequencies in rad/s, magnitudes in dB.

    Raises
    ------
    ValueError
        If ``verification`` is not a :class:`~mechrepro.qft.verification.Verification`, a name in ``names`` has
        no frequency-domain curves, or there is nothing to plot.

    References
    ----------
    Borghesani, Chait and Yaniv (2003), *QFT Toolbox User's Guide*, ch. 3 (Figs. 27-29) and ch. 6 (``chksiso``).

    Examples
    --------
    >>> from mechrepro.qft import verify
    >>> s = control.tf("s")
    >>> v = verify([1 / (s * (s + 1)), 2 / (s * (s + 1))], 0.5 * (s + 0.5) / (s / 5 + 1), stability=1.3)
    >>> fig = plot_worst_case(v)
    >>> fig.axes[0].get_xlabel()
    'frequency (rad/s)'
    """
    if not isinstance(verification, Verification):
        raise ValueError(f"verification must be a Verification, got {type(verification).__name__}")
    names = list(verification.curves) if names is None else list(names)
    missing = [n for n in names if n not in verification.curves]
    if missing:
        raise ValueError(f"no frequency-domain curves for {missing}; have {sorted(verification.curves)}")
    if not names:
        raise ValueError("the verification has no frequency-domain specification to plot")
    nc = max(1, min(int(ncols), len(names)))
    nr = int(np.ceil(len(names) / nc))
    fig = figure if figure is not None else _figure((5.0 * nc, 3.4 * nr))
    axes = fig.subplots(nr, nc, squeeze=False)
    for i, ax in enumerate(axes.ravel()):
        if i >= len(names):
            ax.set_visible(False)
            continue
        name = names[i]
        w, worst, hi, lo, best = verification.curves[name]
        ax.semilogx(w, worst, "b-", lw=1.3, label="worst over plants")
        top = np.nanmax(np.r_[worst[np.isfinite(worst)], hi[np.isfinite(hi)]]) + 6.0
        ax.semilogx(w, hi, "k--", lw=1.0, label="specification")
        ax.fill_between(w, hi, np.maximum(top, hi), color="r", alpha=0.08, lw=0)
        if np.any(np.isfinite(lo)):
            ax.semilogx(w, best, "b:", lw=1.0, label="best over plants")
            ax.semilogx(w, lo, "k--", lw=1.0)
            bottom = np.nanmin(np.r_[best[np.isfinite(best)], lo[np.isfinite(lo)]]) - 6.0
            ax.fill_between(w, np.minimum(bottom, lo), lo, color="r", alpha=0.08, lw=0)
        v, plant, at = verification.worst(name)
        ax.axvline(at, color="r", lw=0.6, alpha=0.6)
        ax.set_title(f"{name}: worst {v:+.2f} dB (plant {plant}, {at:.3g} rad/s)", fontsize=8)
        ax.set_xlabel("frequency (rad/s)")
        ax.set_ylabel("magnitude (dB)")
        ax.grid(True, which="both", lw=0.3, alpha=0.5)
        ax.legend(fontsize=7)
    return fig
