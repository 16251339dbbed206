"""Figures of the cracked-rotor paper (matplotlib), from the results of :mod:`mechrepro.cracked_rotor`.

Each function returns a closed :class:`matplotlib.figure.Figure` (for
``myst_nb.glue``), with labelled axes and units. Units are those of Eq. (4):
time in ``1/omega_n``, speeds in ``omega_n``, displacements in the static
deflection ``delta``. Fonts follow the matplotlib rcParams (the book's style).

The figure numbers are the paper's: Eq. (2)'s stiffness (no figure number),
Figs. 4-5 (spectra of a slow and a fast run-up), Fig. 6 (opening degree over
the run-up rate), Figs. 7-8 (over the bearing nonlinearity), and our order
tracks (a cross-check of Figs. 4-5, not the paper's). Given the paper's
claims, Fig. 6 marks the maxima the paper prints for it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np

from . import rotor as rt
from .book.plots import mark_printed
from .cracked_rotor import BAND_CENTRES, OpeningRecord, RunUpSpectra

__all__ = ["bearing_figure", "crack_stiffness_figure", "rate_figure", "spectra_figure", "tracks_figure"]


def crack_stiffness_figure(alpha: float):
    """Eq. (2): the stiffness ``k_zeta / k`` of the breathing crack over the breathing angle.

    Drawn as repaired, and as extracted where the crack closes (the second branch with ``sin 4 pi``,
    a typo of ``sin 4 phi``), over ``-pi/2 <= phi < 3 pi/2``.

    Parameters
    ----------
    alpha : float
        Crack half-angle [rad].

    Returns
    -------
    matplotlib.figure.Figure
        One panel: ``k_zeta / k`` [-] against the breathing angle [deg].

    Raises
    ------
    ValueError
        When ``alpha`` is not a valid crack half-angle (:func:`mechrepro.rotor.crack_stiffness`).

    References
    ----------
    Eq. (2) of the paper.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> crack_stiffness_figure(math.pi / 6).axes[0].get_xlabel()
    'breathing angle $\\\\varphi$ [deg]'
    """
    phi = np.linspace(-math.pi / 2, 3 * math.pi / 2, 2001)
    closing = phi[(phi >= math.pi / 2 - alpha) & (phi < math.pi / 2 + alpha)]
    fig, ax = plt.subplots(figsize=(7.0, 3.4))
    ax.plot(np.degrees(phi), rt.crack_stiffness(alpha, phi), lw=2, label=r"Eq. (2) repaired: $\sin 4\varphi$")
    ax.plot(np.degrees(closing), rt.closing_branch_as_extracted(alpha, closing), "--", color="C3",
            label=r"second branch as extracted: $\sin 4\pi$")
    ax.set(xlabel=r"breathing angle $\varphi$ [deg]", ylabel=r"crack-direction stiffness $k_\zeta / k$ [-]")
    ax.legend(loc="center right")
    plt.close(fig)
    return fig


def spectra_figure(cases: Mapping, lam: float, *, band_halfwidth: float = 0.1):
    """Figs. 4-5: the wavelet spectra and the HHMS of the healthy and the cracked run-up on the order axis.

    Wavelet spectrum on top, HHMS below; healthy rotor left, cracked right; the run-ups at rate
    ``lam``; the bands around orders 1/2, 1 and 2 shaded.

    Parameters
    ----------
    cases : mapping
        ``(lam, "healthy" | "cracked") -> RunUpSpectra`` (:func:`mechrepro.cracked_rotor.detection_spectra`).
    lam : float
        The run-up rate to draw [-].
    band_halfwidth : float, keyword-only
        Half-width of the shaded bands [order].

    Returns
    -------
    matplotlib.figure.Figure
        Four panels, amplitude per bin [delta] against the order [-].

    Raises
    ------
    ValueError
        When ``cases`` holds no healthy or no cracked :class:`~mechrepro.cracked_rotor.RunUpSpectra` at ``lam``.

    References
    ----------
    Figs. 4-5 of the paper; the HHMS of Eq. (11).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> from mechrepro.cracked_rotor import ORDER_EDGES
    >>> c = (ORDER_EDGES[:-1] + ORDER_EDGES[1:]) / 2
    >>> s = RunUpSpectra(c, np.exp(-((c - 1) / 0.04) ** 2), 0 * c, 0.5 + 0 * c, 0 * c, 4, 8.0)
    >>> fig = spectra_figure({(0.03, "healthy"): s, (0.03, "cracked"): s}, 0.03)
    >>> [ax.get_title() for ax in fig.axes]
    ['wavelet, healthy', 'wavelet, cracked', 'HHMS, healthy', 'HHMS, cracked']
    >>> spectra_figure({(0.03, "healthy"): s}, 0.03)
    Traceback (most recent call last):
    ...
    ValueError: spectra_figure: no cracked run-up at lam = 0.03 in the cases
    """
    for name in ("healthy", "cracked"):
        if not isinstance(cases.get((lam, name)), RunUpSpectra):
            raise ValueError(f"spectra_figure: no {name} run-up at lam = {lam!r} in the cases")
    fig, axes = plt.subplots(2, 2, figsize=(7.0, 5.6), sharex=True)
    for row, method in enumerate(("wavelet", "hhms")):
        for col, name in enumerate(("healthy", "cracked")):
            ax, s = axes[row, col], cases[(lam, name)]
            ax.plot(s.centres, s.spectrum(method, "order"), drawstyle="steps-mid", color=f"C{3 * col}")
            for centre in BAND_CENTRES.values():
                ax.axvspan(centre - band_halfwidth, centre + band_halfwidth, color="0.92", lw=0)
            ax.set(title=f"{'HHMS' if row else 'wavelet'}, {name}", xlabel="order [-]" if row else "",
                   ylabel="amplitude per bin [δ]" if col == 0 else "")
    fig.tight_layout()
    plt.close(fig)
    return fig


def tracks_figure(tracks: Mapping, lam: float):
    """Our order tracks (orders 1/2, 1, 2 by complex demodulation) of the healthy and the cracked run-up.

    Parameters
    ----------
    tracks : mapping
        ``"healthy" | "cracked" -> {"omega": speeds, 0.5: ..., 1.0: ..., 2.0: ...}``
        (:func:`mechrepro.cracked_rotor.detection_tracks`).
    lam : float
        The run-up rate, for the titles [-].

    Returns
    -------
    matplotlib.figure.Figure
        One panel per rotor: amplitude [delta] (log scale) against the running speed [omega_n].

    Raises
    ------
    ValueError
        When ``tracks`` does not hold two entries (one a panel).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> w = np.linspace(0.2, 2.5, 50)
    >>> t = {"omega": w, 0.5: w * 0 + 1e-3, 1.0: w * 0 + 1.0, 2.0: w * 0 + 1e-2}
    >>> len(tracks_figure({"healthy": t, "cracked": t}, 0.02).axes)
    2
    """
    fig, axes = plt.subplots(1, 2, figsize=(7.0, 3.4), sharey=True)
    for ax, (name, t) in zip(axes, tracks.items(), strict=True):
        for order, colour in ((0.5, "C2"), (1.0, "C0"), (2.0, "C3")):
            ax.semilogy(t["omega"], t[order], color=colour, label=f"order {order:g}")
        ax.set(title=f"{name}, λ = {lam:g}", xlabel=r"running speed $\omega/\omega_n$ [-]")
    axes[0].set(ylabel="amplitude [δ]")
    fig.legend(*axes[0].get_legend_handles_labels(), loc="upper center", ncols=3)
    fig.tight_layout(rect=(0, 0, 1, 0.9))
    plt.close(fig)
    return fig


#: the maxima Fig. 6 prints, panel by panel ((a) is the calibration target of 4a/l; (b) prints none)
FIG6_PRINTED = ("fig6.pmax.l0001", None, "fig6.pmax.l01")


def _source(claims, cid: str) -> str:
    """Where a claim is printed, for a legend (its first source)."""
    return claims[cid].source.split(";")[0].strip()


def rate_figure(records: Sequence[OpeningRecord], lams: Sequence[float], *, scale: float = 1.0, claims=None,
                printed: Sequence[str | None] = FIG6_PRINTED):
    """Fig. 6 (a)-(c): the largest opening degree ``p`` per revolution over time, one panel per run-up rate.

    Parameters
    ----------
    records : sequence of OpeningRecord
        One per rate (:func:`mechrepro.cracked_rotor.rate_records`).
    lams : sequence of float
        The rates [-], for the titles.
    scale : float, keyword-only
        Factor of ``p`` (the ``4a/l`` fitted on Fig. 6a) [-].
    claims : mechrepro.book.claims.Claims, optional, keyword-only
        The paper's claims: mark on each panel the largest opening it prints (a level: the time of the maximum
        is not printed), with :func:`mechrepro.book.plots.mark_printed`.
    printed : sequence of str or None, keyword-only
        The claim id of each panel's printed maximum (None: none printed).

    Returns
    -------
    matplotlib.figure.Figure
        One panel per rate: the largest p per revolution [-] against the time [1/omega_n].

    Raises
    ------
    ValueError
        When ``records`` and ``lams`` differ in length.

    References
    ----------
    Fig. 6 of the paper; Eqs. (5)-(6).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> t = np.arange(5.0)
    >>> rec = OpeningRecord(t, np.array([0.0, 0.4, 1.0, 0.4, 0.0]), t, t, 1.0, 1.0)
    >>> [ax.get_title() for ax in rate_figure([rec, rec], [0.02, 0.2], scale=0.5).axes]
    ['(a) λ = 0.02', '(b) λ = 0.2']
    """
    if len(records) != len(lams):
        raise ValueError(f"rate_figure: {len(records)} records for {len(lams)} rates")
    fig, axes = plt.subplots(len(lams), 1, figsize=(7.0, 2.0 * len(lams) + 0.4), squeeze=False, layout="constrained")
    ids = [printed[i] if claims is not None and i < len(printed) else None for i in range(len(lams))]
    level = f"printed maximum ({', '.join(_source(claims, c) for c in ids if c is not None)})" if any(ids) else ""
    for ax, lam, rec, panel, cid in zip(axes[:, 0], lams, records, "abcdefgh", ids, strict=False):
        ax.plot(rec.t_rev, scale * rec.envelope, lw=0.8, color="C0", label="model (central choice)")
        ax.set(title=f"({panel}) λ = {lam:g}", ylabel="largest opening p\nper revolution [-]")
        if cid is not None:
            mark_printed(ax, claims, cid, label=level, legend=False)
        ax.margins(y=0.12)
    handles = {h.get_label(): h for ax in axes[:, 0] for h in ax.get_legend_handles_labels()[0]}
    fig.legend(handles.values(), handles.keys(), loc="outside upper center", ncols=2, fontsize=8)
    axes[-1, 0].set(xlabel=r"dimensionless time $\omega_n t$ [-]")
    plt.close(fig)
    return fig


def bearing_figure(records: Mapping[float, OpeningRecord], label: str, *, scale: float = 1.0, mark: float | None = 160.0):
    """Figs. 7-8: the largest opening degree per revolution for several values of a bearing coefficient.

    Parameters
    ----------
    records : mapping
        Coefficient value -> OpeningRecord (:func:`mechrepro.cracked_rotor.bearing_records`).
    label : str
        The coefficient's symbol for the legend (LaTeX allowed).
    scale : float, keyword-only
        Factor of ``p`` (the ``4a/l`` fitted on Fig. 6a) [-].
    mark : float, optional, keyword-only
        A time to mark with a dotted line [1/omega_n] (the paper's statements compare before and after it);
        None: no mark.

    Returns
    -------
    matplotlib.figure.Figure
        One panel: the largest p per revolution [-] against the time [1/omega_n], a line per value.

    References
    ----------
    Figs. 7-8 of the paper; Eqs. (5)-(6).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> t = np.arange(5.0)
    >>> rec = OpeningRecord(t, np.array([0.0, 0.4, 1.0, 0.4, 0.0]), t, t, 1.0, 1.0)
    >>> fig = bearing_figure({0.2: rec, 0.4: rec}, "c", mark=3.0)
    >>> [text.get_text() for text in fig.axes[0].get_legend().get_texts()]
    ['c = 0.2', 'c = 0.4']
    """
    fig, ax = plt.subplots(figsize=(7.0, 3.2))
    for key, rec in records.items():
        ax.plot(rec.t_rev, scale * rec.envelope, lw=1, label=f"{label} = {key:g}")
    if mark is not None:
        ax.axvline(mark, color="0.6", lw=0.8, ls=":")
    ax.set(xlabel=r"dimensionless time $\omega_n t$ [-]", ylabel="largest opening p per revolution [-]")
    ax.legend()
    fig.tight_layout()
    plt.close(fig)
    return fig
