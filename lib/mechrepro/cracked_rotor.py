"""Run-up analyses of the cracked rotor, and the statements of the cracked-rotor paper as functions.

The paper (SV-JME 64 (2018) 10, Secs. 3-4) makes qualitative statements about
run-ups of the rotor of :mod:`mechrepro.rotor`: which vibration components its
Hilbert-Huang marginal spectrum (HHMS) and a wavelet spectrum show with and
without a crack (Figs. 4-5), and how the crack opening/closing degree
(Eqs. 5-6) changes with the run-up rate, the crack angle beta and the bearing
nonlinearity (Figs. 6-8). It prints neither its time series nor several
inputs those statements depend on (run-up start and end speeds, the spans of
the figures, the EMD settings and sampling, the form of the bearing forces).
This module turns each group of statements into one function of everything
the paper leaves open, for :func:`mechrepro.sweep.sweep`:

- :func:`crack_detection` (Figs. 4-5, Sec. 3.1.3) over :func:`detection_cases`,
  the four run-ups (healthy and cracked, slow and fast) analysed by
  :func:`run_up_spectra` (HHMS and wavelet spectra on an order axis and on a
  frequency axis from one run-up);
- :func:`run_up_rate_effect` (Fig. 6), :func:`crack_angle_effect`
  (Sec. 3.2.2), :func:`bearing_nonlinearity_effect` (Figs. 7-8), over
  :func:`opening_record` (the envelope and the openings of one run-up);
- :func:`rig_covers_critical` (Sec. 4: does the test range pass the rig's first
  critical speed?);
- :func:`order_tracks`: the orders 1/2, 1 and 2 of a run-up by complex
  demodulation, a cross-check that is not the paper's method.

Each function returns a dict: one bool per statement (the predicate) and the
numbers behind it. Thresholds that turn words into predicates ("present",
"grows remarkably", "look alike") are arguments like any other unprinted
input. :func:`mechrepro.sweep.sweep_plans` reads the declared ranges (and the
reason for each) from a table; :func:`mechrepro.sweep.central_readings`
evaluates a function under each reading of an ambiguous statement at the
central choice of everything else.

Run-ups and spectra are cached in memory (:func:`functools.lru_cache`, keyed on
the frozen parameter objects), so that a sweep of a threshold or a reading
reuses them; nothing is written to disk.

Units: the dimensionless ones of Eq. (4) (time in ``1/omega_n``, speeds and
angular frequencies in ``omega_n``, displacements in the static deflection
``delta``); the rig in SI units.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np

from . import hht
from . import rotor as rt
from .sweep import crossed_sweep, search_together, under_readings  # generic: they live in mechrepro.sweep
from .validation import nonnegative, positive

__all__ = ["BAND_CENTRES", "BETA_READINGS", "NORMALISATIONS", "ORDER_EDGES", "SIFTING", "WAVELET_GRID",
           "OpeningRecord", "RunUpSpectra",
           "SMALL_CRACK_OUTPUTS", "SpectrumAnalysis", "bearing_nonlinearity_effect", "bearing_records",
           "crack_angle_effect", "crack_angle_profile", "crack_detection", "crossed_sweep",
           "detection_cases", "detection_spectra", "detection_tracks", "longest_stretch_above", "opening_record",
           "order_tracks", "rate_records", "rig_covers_critical", "run_down_rate_effect", "run_down_record",
           "run_up_rate_effect", "run_up_spectra", "search_together", "small_crack_detection", "softest_rig_rate",
           "track_summary",
           "under_readings"]

#: bin edges of the spectra: orders 0.3 to 2.5 in bins of 0.05 (and the same numbers as angular frequencies
#: in omega_n on the frequency axis)
ORDER_EDGES = np.round(np.arange(0.275, 2.526, 0.05), 6)
#: size of the log-frequency grid of the wavelet transform (about 8 % steps over the run-ups' range; the complex
#: Morlet's relative bandwidth is about 18 % at B = 1.5)
WAVELET_GRID = 64
#: the components the paper names: the 1/2 sub-harmonic, the main (1x) and the super-harmonic (2x)
BAND_CENTRES = {"1/2": 0.5, "1": 1.0, "2": 2.0}
#: EMD stopping rules (PyEMD options ``FIXE``, ``FIXE_H``): PyEMD's default thresholds; 10 siftings per IMF
#: (Wu & Huang 2009); Huang's S-number 4 (Huang et al. 2003)
SIFTING = {"PyEMD default": (0, 0), "10 siftings": (10, 0), "S-number 4": (0, 4)}
#: how the HHMS of a record is normalised: averaged over the record, or Eq. (11)'s time integral itself
NORMALISATIONS = ("record average", "time integral")


@dataclass(frozen=True)
class SpectrumAnalysis:
    """How a run-up is turned into spectra (what the paper does not print).

    Parameters
    ----------
    signal : {"x", "y", "R"}
        ``"x"`` (vertical), ``"y"`` (horizontal) or ``"R"`` (the whirl radius ``sqrt(x^2 + y^2)``
        of Eq. 5), each less its static value.
    samples_per_rev : float
        Sampling of the analysed signal in samples per revolution at the top speed [-].
    sifting : str
        EMD stopping rule, a key of :data:`SIFTING`.
    wavelet : str
        PyWavelets continuous wavelet of the wavelet spectra (``"cmorB-C"``: complex Morlet of
        bandwidth B and centre frequency C).
    record_from : float
        Speed [omega_n] from which the run-up is recorded and analysed (an order axis needs a
        running speed well above 0).
    dt : float
        Integration step [1/omega_n]; the signal is every k-th step.

    Raises
    ------
    ValueError
        When ``signal`` or ``sifting`` is not one of the choices above, or ``record_from``,
        ``samples_per_rev`` or ``dt`` is not positive.

    References
    ----------
    Eq. (5) of the paper for the whirl radius ``R``; the sampling and the EMD settings are not printed.

    Examples
    --------
    >>> SpectrumAnalysis().decimation(2.5), SpectrumAnalysis(samples_per_rev=16).decimation(2.5)
    (5, 16)
    >>> SpectrumAnalysis(signal="z")
    Traceback (most recent call last):
    ...
    ValueError: signal must be 'x', 'y' or 'R', got 'z'
    """

    signal: str = "x"
    samples_per_rev: float = 50.0
    sifting: str = "PyEMD default"
    wavelet: str = "cmor1.5-1.0"
    record_from: float = 0.2
    dt: float = 0.01

    def __post_init__(self):
        positive("record_from", self.record_from)
        if self.signal not in ("x", "y", "R"):
            raise ValueError(f"signal must be 'x', 'y' or 'R', got {self.signal!r}")
        if self.sifting not in SIFTING:
            raise ValueError(f"sifting must be one of {tuple(SIFTING)}, got {self.sifting!r}")
        positive("samples_per_rev", self.samples_per_rev)
        positive("dt", self.dt)

    def decimation(self, omega_end: float) -> int:
        """Integration steps per analysed sample for a run-up ending at ``omega_end``.

        Parameters
        ----------
        omega_end : float
            Top speed of the run-up [omega_n]; ``samples_per_rev`` holds at that speed.

        Returns
        -------
        int
            Every how many RK4 steps of ``dt`` a sample is kept (at least 1).
        """
        fs = self.samples_per_rev * omega_end / (2 * math.pi)
        return max(1, int(round(1.0 / (self.dt * fs))))


@dataclass(frozen=True)
class RunUpSpectra:
    """HHMS and wavelet spectra of one run-up, on an order axis and on a frequency axis.

    Parameters
    ----------
    centres : ndarray
        Bin centres: orders [-] on the order axis, angular frequencies [omega_n] on the
        frequency axis (the same numbers, :data:`ORDER_EDGES`).
    hhms_order, hhms_frequency : ndarray
        HHMS (Eq. 11, time-averaged) per bin [delta].
    wavelet_order, wavelet_frequency : ndarray
        Time-averaged wavelet amplitude at each bin centre [delta].
    n_imf : int
        Number of IMFs of the EMD [-].
    fs : float
        Sample rate of the analysed signal [samples per 1/omega_n].
    duration : float, optional
        Length T of the analysed record [1/omega_n]; the time integral of Eq. (11) is ``T`` times the
        time-averaged spectrum (``normalisation="time integral"`` of :meth:`band`). Default NaN (unknown).

    References
    ----------
    Eq. (11) of the paper (the marginal spectrum).

    Examples
    --------
    Built by :func:`run_up_spectra`; a component is read with :meth:`band`:

    >>> s = run_up_spectra(rt.Rotor(), rt.RunUp.to_speed(0.08, 2.2))
    >>> s.band("hhms", "order", 1.0, 0.1) > 0, s.spectrum("wavelet", "frequency").shape == s.centres.shape
    (True, True)
    """

    centres: np.ndarray
    hhms_order: np.ndarray
    hhms_frequency: np.ndarray
    wavelet_order: np.ndarray
    wavelet_frequency: np.ndarray
    n_imf: int
    fs: float
    duration: float = math.nan

    def spectrum(self, method: str, axis: str) -> np.ndarray:
        """One of the four spectra: ``method`` ``"hhms"`` or ``"wavelet"``, ``axis`` ``"order"`` or ``"frequency"``.

        Parameters
        ----------
        method : {"hhms", "wavelet"}
            The HHMS (Eq. 11) or the time-averaged wavelet amplitude.
        axis : {"order", "frequency"}
            Bins of orders [-] or of angular frequencies [omega_n].

        Returns
        -------
        ndarray
            Amplitude per bin [delta], one value per entry of :attr:`centres`.

        Raises
        ------
        ValueError
            When ``method`` or ``axis`` is not one of the choices.

        Examples
        --------
        >>> s = RunUpSpectra(np.array([0.5, 1.0]), np.array([0.0, 2.0]), np.zeros(2), np.ones(2), np.zeros(2), 3, 8.0)
        >>> s.spectrum("hhms", "order").tolist()
        [0.0, 2.0]
        """
        if method not in ("hhms", "wavelet") or axis not in ("order", "frequency"):
            raise ValueError(f"method must be 'hhms' or 'wavelet' and axis 'order' or 'frequency', got {method!r},"
                             f" {axis!r}")
        return getattr(self, f"{method}_{axis}")

    def band(self, method: str, axis: str, centre: float, halfwidth: float, *, how: str = "sum",
             normalisation: str = "record average") -> float:
        """The spectrum over the bins within ``halfwidth`` of ``centre``: sum or peak (``how``).

        Parameters
        ----------
        method : {"hhms", "wavelet"}
            As in :meth:`spectrum`.
        axis : {"order", "frequency"}
            As in :meth:`spectrum`.
        centre : float
            Centre of the band: an order [-] or an angular frequency [omega_n].
        halfwidth : float
            Half-width of the band, in the unit of ``centre`` (a bin counts when its centre lies within).
        how : {"sum", "peak"}, keyword-only
            Sum of the bins in the band or their largest value.
        normalisation : {"record average", "time integral"}, keyword-only
            The HHMS averaged over the record (a steady component of amplitude A reads A) or
            Eq. (11)'s time integral itself (``duration`` times the average, [delta / omega_n]).
            The wavelet spectrum is always the time average (the global wavelet spectrum).

        Returns
        -------
        float
            The band's size [delta, or delta / omega_n for the time integral].

        Raises
        ------
        ValueError
            When no bin lies in the band, ``how`` or ``normalisation`` is not one of the choices, or
            ``method`` or ``axis`` is unknown.

        Examples
        --------
        >>> s = RunUpSpectra(np.array([0.9, 1.0, 1.1]), np.array([1.0, 3.0, 2.0]), np.zeros(3), np.zeros(3),
        ...                  np.zeros(3), 3, 8.0)
        >>> s.band("hhms", "order", 1.0, 0.1), s.band("hhms", "order", 1.0, 0.1, how="peak")
        (6.0, 3.0)
        >>> replace(s, duration=10.0).band("hhms", "order", 1.0, 0.1, normalisation="time integral")
        60.0
        """
        s = self.spectrum(method, axis)
        inside = np.abs(self.centres - centre) < halfwidth + 1e-9
        if not inside.any():
            raise ValueError(f"no bin within {halfwidth} of {centre}")
        if how not in ("sum", "peak"):
            raise ValueError(f"how must be 'sum' or 'peak', got {how!r}")
        if normalisation not in NORMALISATIONS:
            raise ValueError(f"normalisation must be one of {NORMALISATIONS}, got {normalisation!r}")
        size = float(s[inside].sum() if how == "sum" else s[inside].max())
        return size * self.duration if method == "hhms" and normalisation == "time integral" else size

    def to_frame(self):
        """The four spectra as a pandas DataFrame, one row per bin.

        Returns
        -------
        pandas.DataFrame
            Columns ``bin`` (order [-] or angular frequency [omega_n]), ``hhms_order``,
            ``hhms_frequency``, ``wavelet_order`` and ``wavelet_frequency`` [delta].

        Examples
        --------
        >>> s = RunUpSpectra(np.array([0.5, 1.0]), np.zeros(2), np.zeros(2), np.zeros(2), np.zeros(2), 3, 8.0)
        >>> list(s.to_frame().columns)
        ['bin', 'hhms_order', 'hhms_frequency', 'wavelet_order', 'wavelet_frequency']
        """
        import pandas as pd

        return pd.DataFrame({"bin": self.centres, "hhms_order": self.hhms_order, "hhms_frequency": self.hhms_frequency,
                             "wavelet_order": self.wavelet_order, "wavelet_frequency": self.wavelet_frequency})


def _signal(rotor: rt.Rotor, run: rt.RunUp, analysis: SpectrumAnalysis):
    """The analysed record of a run-up from the static equilibrium (speeds from ``analysis.record_from``):
    time, displacement less its static value, speed and rotation angle at the analysis rate, and that rate."""
    if not run.omega_end > analysis.record_from:
        raise ValueError(f"the run-up ends at {run.omega_end:g}, below the record's start {analysis.record_from:g}")
    x0, y0 = rt.static_deflection(rotor)
    every = analysis.decimation(run.omega_end)
    resp = rt.simulate(rotor, run, dt=analysis.dt, sample_every=every, state0=[x0, y0, 0.0, 0.0])
    keep = resp.omega >= analysis.record_from
    sig = {"x": resp.x - x0, "y": resp.y - y0, "R": resp.radius - math.hypot(x0, y0)}[analysis.signal][keep]
    return resp.t[keep], sig, resp.omega[keep], resp.rotation[keep], 1.0 / (analysis.dt * every)


@lru_cache(maxsize=64)
def run_up_spectra(rotor: rt.Rotor, run: rt.RunUp, analysis: SpectrumAnalysis = SpectrumAnalysis()) -> RunUpSpectra:
    """HHMS and wavelet spectra of one run-up, on orders and on frequencies.

    The run-up starts at the static equilibrium, at rest; the record analysed begins at the
    speed ``analysis.record_from`` (or at the start of the run, if later). The HHMS is the marginal spectrum
    of the EMD of the signal (Eqs. 7-11, :mod:`mechrepro.hht`) with each instantaneous
    frequency divided by the running speed (order axis) or not (frequency axis, in
    omega_n); the wavelet spectra read the normalised CWT amplitude at the same orders or
    frequencies. Both are averaged over the whole record (a steady component of amplitude A
    reads A); the record's length is kept, for the time integral of Eq. (11) itself.

    Parameters
    ----------
    rotor : Rotor
        The rotor of Eq. (4) (:class:`mechrepro.rotor.Rotor`).
    run : RunUp
        The run-up: start speed [omega_n], rate [-] and span [1/omega_n].
    analysis : SpectrumAnalysis
        Signal, sampling, EMD stopping rule and wavelet.

    Returns
    -------
    RunUpSpectra
        The four spectra [delta] on the bins of :data:`ORDER_EDGES`.

    Raises
    ------
    ValueError
        When the run-up ends below ``analysis.record_from``.

    References
    ----------
    Eqs. (4) and (7)-(11) of the paper.

    Examples
    --------
    >>> s = run_up_spectra(rt.Rotor(alpha=0.0), rt.RunUp.to_speed(0.02, 2.5))
    >>> main, super_ = s.band("hhms", "order", 1.0, 0.1), s.band("hhms", "order", 2.0, 0.1)
    >>> bool(super_ < 0.01 * main)  # the healthy rotor: the main order only
    True
    """
    t, sig, omega, rot, fs = _signal(rotor, run, analysis)
    fixe, fixe_h = SIFTING[analysis.sifting]
    imfs, _ = hht.emd(sig, fs, fixe=fixe, fixe_h=fixe_h)
    hs = hht.instantaneous(imfs, fs)
    rot_hz = omega / (2 * math.pi)
    centres, h_order = hht.order_spectrum(hs, rot_hz, ORDER_EDGES)
    _, h_freq = hht.marginal_spectrum(hs, ORDER_EDGES / (2 * math.pi))
    # one CWT on a log grid covering every order at every speed and the frequency bins, read both ways
    f_lo = min(centres[0] * rot_hz.min(), centres[0] / (2 * math.pi))
    f_hi = max(centres[-1] * rot_hz.max(), centres[-1] / (2 * math.pi))
    freqs = np.geomspace(f_lo, f_hi, WAVELET_GRID)
    amp = hht.cwt_amplitude(sig, fs, freqs, wavelet=analysis.wavelet)
    w_order = hht.read_at(amp, freqs, centres[:, None] * rot_hz[None, :]).mean(axis=1)
    w_freq = hht.read_at(amp, freqs, centres[:, None] / (2 * math.pi)).mean(axis=1)  # a fixed frequency per row
    return RunUpSpectra(centres, h_order, h_freq, w_order, w_freq, imfs.shape[0], fs, duration=sig.size / fs)


def _modified(rotor: rt.Rotor, beta0_factor: float, eps_factor: float, k_eta: str, tangential: str) -> rt.Rotor:
    """The rotor with its bearing coefficients scaled (their normalisation is not printed) and the model
    variants set."""
    positive("beta0_factor", beta0_factor)
    positive("eps_factor", eps_factor)
    return replace(rotor, beta0=rotor.beta0 * beta0_factor, eps_c=rotor.eps_c * eps_factor,
                   eps_s=rotor.eps_s * eps_factor, k_eta=k_eta, tangential=tangential)


def detection_cases(*, rotor: rt.Rotor, lam_slow: float = 0.01, lam_fast: float = 0.1, omega_start: float = 0.0,
                    omega_end: float = 2.5, analysis: SpectrumAnalysis = SpectrumAnalysis()) -> dict:
    """The spectra of the four run-ups of Figs. 4-5: healthy and cracked rotor, slow and fast rate.

    Parameters
    ----------
    rotor : Rotor
        The cracked rotor (its healthy twin has ``alpha = 0``).
    lam_slow, lam_fast : float
        Run-up rates of Fig. 4 and Fig. 5 [-] (the paper: 0.01 and 0.1).
    omega_start, omega_end : float
        Run-up start and end speed [omega_n] (not printed).
    analysis : SpectrumAnalysis
        Signal, sampling, EMD stopping rule and wavelet.

    Returns
    -------
    dict
        ``(lam, "healthy" | "cracked") -> RunUpSpectra``.

    Raises
    ------
    ValueError
        When the run-ups end below ``analysis.record_from`` (or a rate or speed is invalid for
        :class:`mechrepro.rotor.RunUp`).

    References
    ----------
    Figs. 4-5 and Secs. 3.1.1-3.1.3 of the paper.

    Examples
    --------
    >>> cases = detection_cases(rotor=rt.Rotor(), lam_slow=0.02, lam_fast=0.08, omega_end=2.2,
    ...                         analysis=SpectrumAnalysis(samples_per_rev=24))
    >>> sorted(cases)
    [(0.02, 'cracked'), (0.02, 'healthy'), (0.08, 'cracked'), (0.08, 'healthy')]
    """
    out = {}
    for lam in (lam_slow, lam_fast):
        run = rt.RunUp.to_speed(lam, omega_end, omega0=omega_start)
        for name, r in (("healthy", replace(rotor, alpha=0.0)), ("cracked", rotor)):
            out[(lam, name)] = run_up_spectra(r, run, analysis)
    return out


def detection_spectra(*, rotor: rt.Rotor, lam_slow: float = 0.01, lam_fast: float = 0.1, omega_start: float = 0.0,
                      omega_end: float = 2.5, record_from: float = 0.2, samples_per_rev: float = 50.0,
                      sifting: str = "PyEMD default", wavelet_bandwidth: float = 1.5, signal: str = "x",
                      beta0_factor: float = 1.0, eps_factor: float = 1.0, k_eta: str = "section",
                      tangential: str = "derived", **statement_options) -> dict:
    """The four run-ups of Figs. 4-5 (:func:`detection_cases`) under the settings of :func:`crack_detection`.

    Takes the same keyword arguments as :func:`crack_detection`; those that only shape the
    statements (``axis``, ``measure``, ``normalisation``, ``band_halfwidth``, the thresholds, ``contrast``) are
    accepted in ``statement_options`` and ignored, so the central choice of a sweep plan can
    be passed whole.

    Parameters
    ----------
    rotor : Rotor
        The cracked rotor (its healthy twin has ``alpha = 0``).
    lam_slow, lam_fast : float
        Run-up rates of Figs. 4 and 5 [-].
    omega_start, omega_end : float
        Run-up start and end speeds [omega_n].
    record_from : float
        Speed from which the run-up is recorded and analysed [omega_n].
    samples_per_rev : float
        Sampling at the top speed [samples per revolution].
    sifting : str
        EMD stopping rule (key of :data:`SIFTING`).
    wavelet_bandwidth : float
        Bandwidth B of the complex Morlet ``cmorB-1.0`` [-].
    signal : {"x", "y", "R"}
        The displacement analysed (:class:`SpectrumAnalysis`).
    beta0_factor, eps_factor : float
        Factors on the rotor's bearing coefficients [-].
    k_eta, tangential : str
        Model variants of :class:`mechrepro.rotor.Rotor`.
    **statement_options : keyword arguments
        The other arguments of :func:`crack_detection` (ignored here).

    Returns
    -------
    dict
        ``(lam, "healthy" | "cracked") -> RunUpSpectra``.

    Raises
    ------
    TypeError
        When ``statement_options`` holds a name that is not an argument of :func:`crack_detection`.
    ValueError
        When a factor, ``samples_per_rev`` or ``record_from`` is not positive, ``signal`` or
        ``sifting`` is unknown, or the run-ups end below ``record_from``.

    References
    ----------
    Figs. 4-5 and Secs. 3.1.1-3.1.3 of the paper.

    Examples
    --------
    >>> cases = detection_spectra(rotor=rt.Rotor(), lam_slow=0.02, lam_fast=0.08, omega_end=2.2, samples_per_rev=24,
    ...                           presence=0.07)
    >>> len(cases)
    4
    >>> detection_spectra(rotor=rt.Rotor(), presense=0.07)
    Traceback (most recent call last):
    ...
    TypeError: detection_spectra got unexpected arguments ['presense']
    """
    unknown = set(statement_options) - {"axis", "measure", "normalisation", "band_halfwidth", "presence", "growth",
                                        "alike", "contrast"}
    if unknown:
        raise TypeError(f"detection_spectra got unexpected arguments {sorted(unknown)}")
    analysis = SpectrumAnalysis(signal=signal, samples_per_rev=samples_per_rev, sifting=sifting,
                                wavelet=f"cmor{wavelet_bandwidth:.3g}-1.0", record_from=record_from)
    return detection_cases(rotor=_modified(rotor, beta0_factor, eps_factor, k_eta, tangential), lam_slow=lam_slow,
                           lam_fast=lam_fast, omega_start=omega_start, omega_end=omega_end, analysis=analysis)


def crack_detection(*, rotor: rt.Rotor, lam_slow: float = 0.01, lam_fast: float = 0.1, omega_start: float = 0.0,
                    omega_end: float = 2.5, record_from: float = 0.2, samples_per_rev: float = 50.0,
                    sifting: str = "PyEMD default", wavelet_bandwidth: float = 1.5, axis: str = "order",
                    signal: str = "x", measure: str = "band sum", normalisation: str = "record average",
                    band_halfwidth: float = 0.1, beta0_factor: float = 1.0, eps_factor: float = 1.0,
                    k_eta: str = "section", tangential: str = "derived", presence: float = 0.05,
                    growth: float = 2.0, alike: float = 0.25, contrast: str = "share difference") -> dict:
    """The statements of Figs. 4-5 and Sec. 3.1.3 about the HHMS and wavelet spectra, as predicates.

    A component (order or frequency band 1/2, 1 or 2 of half-width ``band_halfwidth``) is
    measured by the sum of its bins or by its largest bin (``measure``). It is *present*
    when it reaches ``presence`` times the main (1) component, *almost vanishes* below
    that, and is *caused by the crack* (Fig. 4d) when present with the crack and not
    without; it *grows remarkably* when it grows by at least ``growth``; two spectra *look
    alike* when they differ nowhere by more than ``alike`` times the healthy main peak.

    Parameters
    ----------
    rotor : Rotor
        The cracked rotor as printed (c, e, alpha, beta, beta0, eps).
    lam_slow, lam_fast : float
        Rates of Figs. 4 and 5 [-].
    omega_start, omega_end : float
        Run-up start and end speeds [omega_n].
    record_from : float
        Speed from which the run-up is recorded and analysed [omega_n].
    samples_per_rev : float
        Sampling at the top speed [-].
    sifting : str
        EMD stopping rule (key of :data:`SIFTING`).
    wavelet_bandwidth : float
        Bandwidth B of the complex Morlet ``cmorB-1.0`` [-].
    axis : {"order", "frequency"}
        Reading of the figures' abscissa.
    signal : {"x", "y", "R"}
        The displacement analysed (:class:`SpectrumAnalysis`).
    measure : {"band sum", "band peak"}
        How a component's size is read.
    normalisation : {"record average", "time integral"}
        The HHMS averaged over the record, or Eq. (11)'s time integral (:meth:`RunUpSpectra.band`);
        it decides only the comparisons between the two rates (a fast run-up's record is shorter).
    band_halfwidth : float
        Half-width of each component's band [order or omega_n].
    beta0_factor, eps_factor : float
        Factors on the printed bearing coefficients (their normalisation is not printed).
    k_eta, tangential : str
        Model variants of :class:`mechrepro.rotor.Rotor`.
    presence, growth, alike : float
        The thresholds above [-].
    contrast : {"share difference", "band ratio"}
        The crack signature of Sec. 3.1.3: the order-2 share of the cracked rotor less that of
        the healthy one, or the ratio of their order-2 components.

    Returns
    -------
    dict
        One bool per statement (keys in the order of the paper) and the numbers behind them:
        ``share_<method>_<rotor>_<slow|fast>_<1/2|2>`` (a component over the main one),
        ``alike_slow``, ``alike_fast`` (largest wavelet difference over the healthy main peak),
        ``contrast_slow``, ``contrast_fast``.

    Raises
    ------
    ValueError
        When a threshold or ``band_halfwidth`` is not positive, ``axis``, ``measure`` or
        ``contrast`` is not one of the choices, or the settings of the run-ups are invalid
        (:func:`detection_spectra`).

    References
    ----------
    Secs. 3.1.1-3.1.3 and Figs. 4-5 of the paper; the HHMS of Eqs. (7)-(11).

    Examples
    --------
    >>> out = crack_detection(rotor=rt.Rotor(), lam_slow=0.02, lam_fast=0.08, omega_end=2.2, samples_per_rev=24)
    >>> out["crack_main_reduced"], out["wavelet_alike_slow"]  # the faster run-up passes the resonance quicker
    (True, True)
    """
    return dict(_crack_detection(rotor, lam_slow, lam_fast, omega_start, omega_end, record_from, samples_per_rev,
                                 sifting, wavelet_bandwidth, axis, signal, measure, normalisation, band_halfwidth,
                                 beta0_factor, eps_factor, k_eta, tangential, presence, growth, alike, contrast))


@lru_cache(maxsize=512)
def _crack_detection(rotor, lam_slow, lam_fast, omega_start, omega_end, record_from, samples_per_rev, sifting,
                     wavelet_bandwidth, axis, signal, measure, normalisation, band_halfwidth, beta0_factor, eps_factor,
                     k_eta, tangential, presence, growth, alike, contrast) -> dict:
    """:func:`crack_detection`, cached (a threshold scan evaluates the same settings once per statement)."""
    for name, v in (("presence", presence), ("growth", growth), ("alike", alike), ("band_halfwidth", band_halfwidth)):
        positive(name, v)
    if axis not in ("order", "frequency") or measure not in ("band sum", "band peak"):
        raise ValueError(f"axis must be 'order' or 'frequency', measure 'band sum' or 'band peak'; got {axis!r},"
                         f" {measure!r}")
    if contrast not in ("share difference", "band ratio"):
        raise ValueError(f"contrast must be 'share difference' or 'band ratio', got {contrast!r}")
    if normalisation not in NORMALISATIONS:
        raise ValueError(f"normalisation must be one of {NORMALISATIONS}, got {normalisation!r}")
    cases = detection_spectra(rotor=rotor, lam_slow=lam_slow, lam_fast=lam_fast, omega_start=omega_start,
                              omega_end=omega_end, record_from=record_from, samples_per_rev=samples_per_rev,
                              sifting=sifting, wavelet_bandwidth=wavelet_bandwidth, signal=signal,
                              beta0_factor=beta0_factor, eps_factor=eps_factor, k_eta=k_eta, tangential=tangential)
    bands = _Bands.of(cases, axis=axis, how="sum" if measure == "band sum" else "peak", halfwidth=band_halfwidth,
                      rates={"slow": lam_slow, "fast": lam_fast}, contrast=contrast, normalisation=normalisation)
    alike_of = {}
    for rate, lam in (("slow", lam_slow), ("fast", lam_fast)):
        h, c = (cases[(lam, name)].spectrum("wavelet", axis) for name in ("healthy", "cracked"))
        alike_of[rate] = float(np.max(np.abs(c - h)) / h.max())
    out = _detection_statements(bands, alike_of, presence=presence, growth=growth, alike=alike)
    for method in ("hhms", "wavelet"):
        for name in ("healthy", "cracked"):
            for rate in ("slow", "fast"):
                for order in ("1/2", "2"):
                    out[f"share_{method}_{name}_{rate}_{order}"] = bands.share(method, name, rate, order)
    out.update(alike_slow=alike_of["slow"], alike_fast=alike_of["fast"], contrast_slow=bands.signature("slow"),
               contrast_fast=bands.signature("fast"))
    return out


@dataclass(frozen=True)
class _Bands:
    """The components (bands 1/2, 1, 2) of the four spectra of :func:`detection_cases`, and their ratios."""

    values: dict  # (method, rotor, rate, order) -> band
    contrast: str

    @classmethod
    def of(cls, cases: dict, *, axis: str, how: str, halfwidth: float, rates: dict, contrast: str,
           normalisation: str = "record average") -> _Bands:
        values = {(method, name, rate, order): cases[(lam, name)].band(method, axis, centre, halfwidth, how=how,
                                                                          normalisation=normalisation)
                  for method in ("hhms", "wavelet") for name in ("healthy", "cracked") for rate, lam in rates.items()
                  for order, centre in BAND_CENTRES.items()}
        return cls(values, contrast)

    def comp(self, method: str, name: str, rate: str, order: str) -> float:
        return self.values[(method, name, rate, order)]

    @staticmethod
    def ratio(num: float, den: float) -> float:
        """``num / den``; an empty band (possible on a coarse grid) makes a non-empty one infinitely larger."""
        return num / den if den > 0 else (math.inf if num > 0 else 1.0)

    def share(self, method: str, name: str, rate: str, order: str) -> float:
        return self.ratio(self.comp(method, name, rate, order), self.comp(method, name, rate, "1"))

    def signature(self, rate: str) -> float:
        """The crack signature of Sec. 3.1.3 at one rate (``contrast``: share difference or band ratio)."""
        if self.contrast == "share difference":
            return self.share("hhms", "cracked", rate, "2") - self.share("hhms", "healthy", rate, "2")
        return self.ratio(self.comp("hhms", "cracked", rate, "2"), self.comp("hhms", "healthy", rate, "2"))


def _detection_statements(b: _Bands, alike_of: dict, *, presence: float, growth: float, alike: float) -> dict:
    """The predicates of Figs. 4-5 and Sec. 3.1.3, in the order of the paper (see :func:`crack_detection`)."""
    comp, share = b.comp, b.share
    out = {
        "healthy_only_main": share("hhms", "healthy", "slow", "1/2") < presence
        and share("hhms", "healthy", "slow", "2") < presence,
        "crack_sub_appears": share("hhms", "cracked", "slow", "1/2") >= presence > share("hhms", "healthy", "slow", "1/2"),
        "crack_super_appears": share("hhms", "cracked", "slow", "2") >= presence > share("hhms", "healthy", "slow", "2"),
        "wavelet_healthy_components": share("wavelet", "healthy", "slow", "1/2") >= presence
        and share("wavelet", "healthy", "slow", "2") >= presence,
        "wavelet_alike_slow": alike_of["slow"] <= alike,
        "healthy_main_reduced": comp("hhms", "healthy", "fast", "1") < comp("hhms", "healthy", "slow", "1"),
        "healthy_sub_fast": share("hhms", "healthy", "fast", "1/2") >= presence,
        "crack_main_reduced": comp("hhms", "cracked", "fast", "1") < comp("hhms", "cracked", "slow", "1"),
        "crack_sub_vanishes": share("hhms", "cracked", "fast", "1/2") < presence,
        "crack_super_grows": comp("hhms", "cracked", "fast", "2") >= growth * comp("hhms", "cracked", "slow", "2"),
        "wavelet_healthy_reduced": all(comp("wavelet", "healthy", "fast", o) < comp("wavelet", "healthy", "slow", o)
                                       for o in BAND_CENTRES),
        "wavelet_crack_main_up": comp("wavelet", "cracked", "fast", "1") > comp("wavelet", "cracked", "slow", "1"),
        "wavelet_crack_others_down": all(comp("wavelet", "cracked", "fast", o) < comp("wavelet", "cracked", "slow", o)
                                         for o in ("1/2", "2")),
        "wavelet_alike_fast": alike_of["fast"] <= alike,
        "hhms_rate_helps": b.signature("fast") > b.signature("slow"),
        "wavelet_rate_no_help": alike_of["slow"] <= alike and alike_of["fast"] <= alike,
        # Fig. 4d read as a detection: the 1/2 or the 2 component of the slow run-up's HHMS is present with
        # the crack and absent without (the fast run-up's order-2 band is no signature: its healthy share is
        # the spill-over of the ringing, and it varies erratically with the crack depth)
        "crack_detected": any(share("hhms", "cracked", "slow", o) >= presence > share("hhms", "healthy", "slow", o)
                              for o in ("1/2", "2")),
    }
    return {k: bool(v) for k, v in out.items()}


#: the outputs of :func:`crack_detection` that :func:`small_crack_detection` also reports for the smaller crack
SMALL_CRACK_OUTPUTS = ("crack_detected", "crack_sub_appears", "crack_super_appears", "share_hhms_cracked_slow_1/2",
                       "share_hhms_cracked_slow_2")


def small_crack_detection(*, rotor: rt.Rotor, small_alpha: float, **options) -> dict:
    """:func:`crack_detection` for the rotor's crack and, from the same healthy run-ups, for a smaller crack.

    The abstract's headline, "the HHMS method can detect a crack early at about five per cent of the
    depth", concerns a crack shallower than the simulated ``alpha = pi/6``. The healthy twin is the same
    rotor, so its run-ups are computed once (cached); only the two cracked run-ups are added.

    Parameters
    ----------
    rotor : Rotor
        The cracked rotor of Figs. 4-5.
    small_alpha : float
        Half-angle of the smaller crack [rad] (:func:`mechrepro.rotor.crack_half_angle` of its depth).
    **options : keyword arguments
        The other arguments of :func:`crack_detection`.

    Returns
    -------
    dict
        The outputs of :func:`crack_detection`, then ``small_<name>`` for each name of
        :data:`SMALL_CRACK_OUTPUTS`, at the smaller crack.

    Raises
    ------
    ValueError
        As :func:`crack_detection`, and when ``small_alpha`` is not a valid crack half-angle.

    References
    ----------
    Abstract and Sec. 3.1 of the paper.

    Examples
    --------
    >>> out = small_crack_detection(rotor=rt.Rotor(), small_alpha=0.0, lam_slow=0.02, lam_fast=0.08, omega_end=2.2,
    ...                             samples_per_rev=24)
    >>> # a crack of depth 0 is the healthy rotor: never detected
    >>> out["small_crack_detected"], out["small_share_hhms_cracked_slow_2"] == out["share_hhms_healthy_slow_2"]
    (False, True)
    """
    main = crack_detection(rotor=rotor, **options)
    small = crack_detection(rotor=replace(rotor, alpha=small_alpha), **options)
    return main | {f"small_{k}": small[k] for k in SMALL_CRACK_OUTPUTS}


@dataclass(frozen=True)
class OpeningRecord:
    """The crack opening of one run-up, for a unit ``4 a / l`` (``p = R cos phi``, Eqs. 5-6 with ``R << l``).

    Parameters
    ----------
    t_rev : ndarray
        Start of each complete revolution [1/omega_n].
    envelope : ndarray
        Largest p within each revolution [delta].
    t_open : ndarray
        Times at which the crack starts to open [1/omega_n].
    open_peak : ndarray
        Largest p of each opening [delta].
    p_max : float
        Largest p of the run-up [delta].
    omega_at_max : float
        Speed where it occurs [omega_n].
    r_max : float
        Largest whirl radius ``R = sqrt(x^2 + y^2)`` of the run-up [delta] (the vibration amplitude of
        Sec. 3.2.2; it includes the static deflection).
    r_static : float
        Whirl radius at the static equilibrium [delta] (``r_max - r_static``: the largest dynamic excursion
        of the radius).

    References
    ----------
    Eqs. (5)-(6) of the paper.

    Examples
    --------
    Built by :func:`opening_record`:

    >>> rec = opening_record(rt.Rotor(), rt.RunUp.to_speed(0.04, 2.0))
    >>> rec.openings() >= rec.openings(level=0.9), rec.peak() == rec.p_max
    (True, True)
    """

    t_rev: np.ndarray
    envelope: np.ndarray
    t_open: np.ndarray
    open_peak: np.ndarray
    p_max: float
    omega_at_max: float
    r_max: float = math.nan
    r_static: float = math.nan

    def openings(self, *, level: float = 0.0, t_from: float = -math.inf, t_to: float = math.inf) -> int:
        """Number of openings in ``[t_from, t_to)`` whose peak exceeds ``level`` times ``p_max``.

        Parameters
        ----------
        level : float, keyword-only
            Visibility threshold, a fraction of :attr:`p_max` [-] (0: every opening).
        t_from, t_to : float, keyword-only
            Window of the openings' start times [1/omega_n].

        Returns
        -------
        int
            The number of openings.

        Examples
        --------
        >>> t = np.arange(4.0)
        >>> rec = OpeningRecord(t, np.ones(4), t, np.array([0.2, 1.0, 0.6, 0.9]), 1.0, 1.0)
        >>> rec.openings(), rec.openings(level=0.5), rec.openings(level=0.5, t_from=2.0)
        (4, 3, 2)
        """
        keep = (self.t_open >= t_from) & (self.t_open < t_to) & (self.open_peak > level * self.p_max)
        return int(np.count_nonzero(keep))

    def mean_envelope(self, *, t_from: float = -math.inf, t_to: float = math.inf) -> float:
        """Mean of the per-revolution maximum over the revolutions starting in ``[t_from, t_to)``.

        Parameters
        ----------
        t_from, t_to : float, keyword-only
            Window of the revolutions' start times [1/omega_n].

        Returns
        -------
        float
            Mean of :attr:`envelope` over the window [delta].

        Raises
        ------
        ValueError
            When no complete revolution starts in the window.

        Examples
        --------
        >>> t = np.arange(4.0)
        >>> rec = OpeningRecord(t, np.array([1.0, 3.0, 2.0, 4.0]), t, t, 4.0, 1.0)
        >>> rec.mean_envelope(), rec.mean_envelope(t_from=1.0, t_to=3.0)
        (2.5, 2.5)
        >>> rec.mean_envelope(t_from=7.0)
        Traceback (most recent call last):
        ...
        ValueError: no complete revolution starts in [7.0, inf)
        """
        keep = (self.t_rev >= t_from) & (self.t_rev < t_to)
        if not keep.any():
            raise ValueError(f"no complete revolution starts in [{t_from}, {t_to})")
        return float(self.envelope[keep].mean())

    def peak(self, *, t_from: float = -math.inf, t_to: float = math.inf) -> float:
        """Largest per-revolution maximum over the revolutions starting in ``[t_from, t_to)``.

        Parameters
        ----------
        t_from, t_to : float, keyword-only
            Window of the revolutions' start times [1/omega_n].

        Returns
        -------
        float
            Largest value of :attr:`envelope` in the window [delta].

        Raises
        ------
        ValueError
            When no complete revolution starts in the window.

        Examples
        --------
        >>> t = np.arange(4.0)
        >>> rec = OpeningRecord(t, np.array([1.0, 3.0, 2.0, 4.0]), t, t, 4.0, 1.0)
        >>> rec.peak(), rec.peak(t_to=3.0)
        (4.0, 3.0)
        """
        keep = (self.t_rev >= t_from) & (self.t_rev < t_to)
        if not keep.any():
            raise ValueError(f"no complete revolution starts in [{t_from}, {t_to})")
        return float(self.envelope[keep].max())


@lru_cache(maxsize=128)
def opening_record(rotor: rt.Rotor, run: rt.RunUp, *, dt: float = 0.02) -> OpeningRecord:
    """The crack opening of a run-up from rest at the static equilibrium.

    Parameters
    ----------
    rotor : Rotor
        The rotor of Eq. (4).
    run : RunUp
        The run-up: start speed [omega_n], rate [-] and span [1/omega_n].
    dt : float, keyword-only
        RK4 step [1/omega_n] (0.02: halving it moves p by less than 1e-5 of its value).

    Returns
    -------
    OpeningRecord
        For ``4 a / l = 1``: multiply p by the paper's ``4 a / l`` (Eq. 5 for ``R << l``).

    Raises
    ------
    ValueError
        When ``dt`` is not positive (:func:`mechrepro.rotor.simulate`).

    References
    ----------
    Eqs. (4)-(6) of the paper.

    Examples
    --------
    >>> rec = opening_record(rt.Rotor(), rt.RunUp.to_speed(0.02, 2.5))
    >>> 1.0 < rec.omega_at_max < 1.6, rec.openings() > 0
    (True, True)
    """
    return _opening_record_of(rotor, rt.simulate(rotor, run, dt=dt, state0="static"))


def _opening_record_of(rotor: rt.Rotor, resp: rt.Response) -> OpeningRecord:
    """The :class:`OpeningRecord` of a simulated response."""
    p = rt.opening_degree(resp, 1.0, 1e9) * 1e9 / 4  # = R cos(phi) on the opening half
    t_rev, env = rt.revolution_envelope(resp, p)
    starts = rt.opening_events(p)
    peaks = np.maximum.reduceat(p, starts) if starts.size else np.zeros(0)
    i = int(np.argmax(p))
    return OpeningRecord(t_rev, env, resp.t[starts], peaks, float(p[i]), float(resp.omega[i]),
                         float(resp.radius.max()), math.hypot(*rt.static_deflection(rotor)))


@lru_cache(maxsize=32)
def run_down_record(rotor: rt.Rotor, run: rt.RunUp, *, settle: float = 200.0, dt: float = 0.02) -> OpeningRecord:
    """The crack opening of a run-down (``run.lam < 0``) from the steady whirl at its start speed.

    A run-down starts at speed, so the rotor is first run at the constant speed ``run.omega0`` for
    the whole revolutions that last at least ``settle`` (from rest at the static equilibrium; the free
    vibration decays as ``exp(-c settle / 2)``), then decelerated from the rotation angle ``run.phi0``;
    only the run-down is recorded.

    Parameters
    ----------
    rotor : Rotor
        The rotor of Eq. (4).
    run : RunUp
        The run-down: negative rate [-], start speed ``omega0`` [omega_n] and span [1/omega_n].
    settle : float, keyword-only
        Least time at constant speed before it [1/omega_n].
    dt : float, keyword-only
        RK4 step [1/omega_n], as in :func:`opening_record`.

    Returns
    -------
    OpeningRecord
        Times from the start of the run-down; for ``4 a / l = 1``.

    Raises
    ------
    ValueError
        When the rate is not negative, or ``settle`` or the start speed is not positive.

    References
    ----------
    Eqs. (4)-(6) of the paper with a negative rate.

    Examples
    --------
    >>> rec = run_down_record(rt.Rotor(), rt.RunUp.to_speed(-0.02, 0.2, omega0=2.5))
    >>> 0.9 < rec.omega_at_max < 1.3, rec.openings() > 0  # the main resonance, passed on the way down
    (True, True)
    """
    if not run.lam < 0:
        raise ValueError(f"a run-down needs a negative rate lam, got {run.lam!r} (use opening_record for a run-up)")
    positive("settle", settle)
    positive("the run-down's start speed omega0", run.omega0)
    turns = math.ceil(settle * run.omega0 / (2 * math.pi))  # whole revolutions: the run-down starts at phi0
    steady = rt.simulate(rotor, rt.RunUp(lam=0.0, t_end=2 * math.pi * turns / run.omega0, omega0=run.omega0,
                                         phi0=run.phi0), dt=dt, state0="static")
    h = float(steady.t[-1] - steady.t[-2])
    # the simulator returns positions: the end velocity by the fourth-order backward difference
    back = np.array([25.0, -48.0, 36.0, -16.0, 3.0]) / (12 * h)
    state = [steady.x[-1], steady.y[-1], float(back @ steady.x[:-6:-1]), float(back @ steady.y[:-6:-1])]
    return _opening_record_of(rotor, rt.simulate(rotor, run, dt=dt, state0=state))


def rate_records(*, rotor: rt.Rotor, spans: tuple = (1600.0, 160.0, 100.0), lams: tuple = (0.001, 0.01, 0.1),
                 omega_start: float = 0.0) -> list[OpeningRecord]:
    """The opening records of the three run-ups of Fig. 6.

    Parameters
    ----------
    rotor : Rotor
        The rotor of Eq. (4).
    spans : tuple of 3 floats
        Simulated time of Figs. 6a-c [1/omega_n].
    lams : tuple of 3 floats
        Their run-up rates [-].
    omega_start : float
        Start speed [omega_n].

    Returns
    -------
    list of OpeningRecord
        One per rate, in the order of ``lams``.

    Raises
    ------
    ValueError
        When ``spans`` and ``lams`` differ in length.

    References
    ----------
    Fig. 6 and Sec. 3.2.1 of the paper; Eqs. (4)-(6).

    Examples
    --------
    >>> recs = rate_records(rotor=rt.Rotor(), spans=(1000.0, 120.0, 80.0), lams=(0.002, 0.02, 0.06))
    >>> [round(r.omega_at_max, 1) for r in recs]  # near the main resonance, passed later by a fast run-up
    [1.1, 1.1, 1.2]
    """
    return [opening_record(rotor, rt.RunUp(lam=lam, t_end=span, omega0=omega_start))
            for lam, span in zip(lams, spans, strict=True)]


def run_up_rate_effect(*, rotor: rt.Rotor, pmax_a: float, span_a: float = 1600.0, span_b: float = 160.0,
                       span_c: float = 100.0, lams: tuple = (0.001, 0.01, 0.1), omega_start: float = 0.0,
                       level: float = 0.0, beta0_factor: float = 1.0, eps_factor: float = 1.0, k_eta: str = "section",
                       tangential: str = "derived", scale_range: tuple | None = None) -> dict:
    """The statements of Fig. 6 (Sec. 3.2.1): the opening degree against the run-up rate.

    Three run-ups (rates ``lams``) over the spans of Figs. 6a-c. ``4 a / l`` of Eq. (5) is not
    printed: it is fitted on the printed maximum ``pmax_a`` of Fig. 6a (a calibration) and
    then predicts the others. An opening counts when its peak exceeds ``level`` times the
    panel's maximum (0: every time the crack opens).

    Parameters
    ----------
    rotor : Rotor
        The cracked rotor of Eq. (4).
    pmax_a : float
        The printed maximum of Fig. 6a [-] (the calibration target).
    span_a, span_b, span_c : float
        Simulated time of Figs. 6a-c [1/omega_n] (a and c: the text's opening/closing times).
    lams : tuple of 3 floats
        Run-up rates of Figs. 6a-c [-].
    omega_start : float
        Start speed [omega_n].
    level : float
        Visibility threshold of an opening, a fraction of the panel's maximum [-].
    beta0_factor, eps_factor : float
        Factors on the rotor's bearing coefficients [-], as in :func:`crack_detection`.
    k_eta, tangential : str
        Model variants of :class:`mechrepro.rotor.Rotor`, as in :func:`crack_detection`.
    scale_range : tuple of 2 floats, optional
        Plausible range of ``4 a / l`` [-]; when given, the maxima are also reported with the
        fitted scale clamped into it (``*_held``; the same run-ups).

    Returns
    -------
    dict
        ``pmax_a`` (the calibration target, reproduced by construction), ``pmax_b``, ``pmax_c``
        (predicted maxima), ``scale`` (the fitted ``4 a / l``),
        ``pmax_decreases`` (a > b > c), ``openings_a/b/c`` and ``openings_decrease``; with
        ``scale_range`` also ``scale_held``, ``pmax_a_held``, ``pmax_b_held`` and ``pmax_c_held``.

    Raises
    ------
    ValueError
        When ``pmax_a`` or a factor is not positive, ``level`` is negative, or ``scale_range`` is
        not an increasing pair of positive numbers.

    References
    ----------
    Sec. 3.2.1 and Fig. 6 of the paper; Eqs. (5)-(6).

    Examples
    --------
    >>> out = run_up_rate_effect(rotor=rt.Rotor(), pmax_a=0.02, span_a=1000.0, span_b=120.0, span_c=80.0,
    ...                          lams=(0.002, 0.02, 0.06))
    >>> round(out["pmax_a"], 6), out["pmax_decreases"], out["openings_a"] > out["openings_c"]
    (0.02, True, True)
    >>> held = run_up_rate_effect(rotor=rt.Rotor(), pmax_a=0.02, span_a=1000.0, span_b=120.0, span_c=80.0,
    ...                           lams=(0.002, 0.02, 0.06), scale_range=(0.001, 0.002))
    >>> held["scale_held"], round(held["pmax_c_held"] / held["pmax_c"], 6) == round(0.002 / held["scale"], 6)
    (0.002, True)
    """
    positive("pmax_a", pmax_a)
    nonnegative("level", level)
    if scale_range is not None and not 0 < scale_range[0] <= scale_range[1]:
        raise ValueError(f"scale_range must be an increasing pair of positive numbers, got {scale_range!r}")
    recs = rate_records(rotor=_modified(rotor, beta0_factor, eps_factor, k_eta, tangential),
                        spans=(span_a, span_b, span_c), lams=lams, omega_start=omega_start)
    scale = pmax_a / recs[0].p_max
    pmax = [scale * rec.p_max for rec in recs]
    counts = [rec.openings(level=level) for rec in recs]
    out = {"pmax_a": pmax[0], "pmax_b": pmax[1], "pmax_c": pmax[2], "scale": scale,
           "pmax_decreases": bool(pmax[0] > pmax[1] > pmax[2]),
           "openings_a": counts[0], "openings_b": counts[1], "openings_c": counts[2],
           "openings_decrease": bool(counts[0] > counts[1] > counts[2])}
    if scale_range is not None:
        held = min(max(scale, scale_range[0]), scale_range[1])
        out |= {"scale_held": held} | {f"pmax_{k}_held": held * rec.p_max for k, rec in zip("abc", recs, strict=True)}
    return out


def run_down_rate_effect(*, rotor: rt.Rotor, lams: tuple = (0.001, 0.01, 0.1), omega_start: float = 2.0,
                         omega_end: float = 0.0, phi0: float = 0.0, reading: str = "falls at every step",
                         beta0_factor: float = 1.0, eps_factor: float = 1.0, k_eta: str = "section",
                         tangential: str = "derived") -> dict:
    """Conclusion 2 for the deceleration: the opening degree of run-downs at the rates of Fig. 6.

    "The delay crack propagation can be achieved by increasing the rotational acceleration and
    deceleration": the paper simulates run-ups only (Fig. 6). Here the rotor is run down from the
    steady whirl at ``omega_start`` to ``omega_end`` (:func:`run_down_record`) at each rate of ``lams``
    (their magnitudes), and the largest opening is compared as in Fig. 6 (it needs no ``4 a / l``: a
    common factor does not change the order).

    Parameters
    ----------
    rotor : Rotor
        The cracked rotor of Eq. (4).
    lams : tuple of 3 floats
        Magnitudes of the deceleration [-], increasing (those of Fig. 6).
    omega_start, omega_end : float
        Run-down speeds [omega_n] (not printed: above the main resonance, down to rest or a low speed).
    phi0 : float
        Rotation angle at the start of the run-down [rad] (Eq. 1's phi_0, not printed).
    reading : {"falls at every step", "fastest below slowest"}
        The largest opening falls at each step of the rate, as Fig. 6 is read, or is only lower at the
        fastest rate than at the slowest.
    beta0_factor, eps_factor : float
        Factors on the rotor's bearing coefficients [-], as in :func:`crack_detection`.
    k_eta, tangential : str
        Model variants of :class:`mechrepro.rotor.Rotor`, as in :func:`crack_detection`.

    Returns
    -------
    dict
        ``reduces`` (the predicate), ``p_max`` of each rate (``p_slow``, ``p_mid``, ``p_fast``, for
        ``4 a / l = 1``) and the openings ``openings_slow``, ``openings_mid``, ``openings_fast``.

    Raises
    ------
    ValueError
        When ``reading`` is unknown, ``lams`` is not 3 positive magnitudes, a factor is not
        positive, or ``omega_start`` is not positive.

    References
    ----------
    Conclusion 2 and Sec. 3.2.1 of the paper; Eqs. (4)-(6) with a negative rate.

    Examples
    --------
    >>> out = run_down_rate_effect(rotor=rt.Rotor(), lams=(0.02, 0.04, 0.08), omega_start=1.8)
    >>> out["p_fast"] < out["p_slow"], out["openings_fast"] < out["openings_slow"]
    (True, True)
    """
    if reading not in ("falls at every step", "fastest below slowest"):
        raise ValueError(f"reading must be 'falls at every step' or 'fastest below slowest', got {reading!r}")
    if len(lams) != 3 or not all(v > 0 for v in lams):
        raise ValueError(f"lams must be 3 positive rate magnitudes, got {lams!r}")
    r = _modified(rotor, beta0_factor, eps_factor, k_eta, tangential)
    recs = [run_down_record(r, rt.RunUp.to_speed(-float(v), omega_end, omega0=omega_start, phi0=phi0)) for v in lams]
    p = [rec.p_max for rec in recs]
    reduces = p[0] > p[1] > p[2] if reading == "falls at every step" else p[2] < p[0]
    return {"reduces": bool(reduces), "p_slow": p[0], "p_mid": p[1], "p_fast": p[2],
            **{f"openings_{k}": rec.openings() for k, rec in zip(("slow", "mid", "fast"), recs, strict=True)}}


#: readings of Sec. 3.2.2 "the opening degree is reduced with the increase of beta" (no figure, no range):
#: the angles compared and whether it must fall at every step or only be lower at the end
BETA_READINGS = {
    "falls at every step, 0 to pi": (tuple(np.linspace(0.0, math.pi, 5)), "every step"),
    "falls at every step, 0 to pi/2": (tuple(np.linspace(0.0, math.pi / 2, 5)), "every step"),
    "lower at pi/2 than at 0": ((0.0, math.pi / 2), "end below start"),
}


def crack_angle_effect(*, rotor: rt.Rotor, lam: float = 0.01, omega_start: float = 0.0, omega_end: float = 2.5,
                       reading: str = "falls at every step, 0 to pi", beta0_factor: float = 1.0,
                       eps_factor: float = 1.0, k_eta: str = "section", tangential: str = "derived") -> dict:
    """The statements of Sec. 3.2.2: the largest opening degree and vibration amplitude fall as beta grows.

    The largest opening degree p (Eqs. 5-6) and the largest whirl radius R of a run-up are computed
    at the angles beta of ``reading`` (:func:`crack_angle_profile`, the same run-ups for both).

    Parameters
    ----------
    rotor : Rotor
        The cracked rotor of Eq. (4) (its ``beta`` is replaced).
    lam : float
        Run-up rate [-] (not restated in Sec. 3.2.2).
    omega_start, omega_end : float
        Run-up speeds [omega_n].
    reading : str
        Which angles are compared and how, a key of :data:`BETA_READINGS`.
    beta0_factor, eps_factor : float
        Factors on the rotor's bearing coefficients [-], as in :func:`crack_detection`.
    k_eta, tangential : str
        Model variants of :class:`mechrepro.rotor.Rotor`, as in :func:`crack_detection`.

    Returns
    -------
    dict
        ``reduces`` (the predicate) and ``p_ratio_end`` (largest p at the last angle compared over
        that at 0); ``amplitude_reduces`` and ``r_ratio_end``, the same for the largest whirl radius R
        ("when the angle beta changes to a small angle ... the vibration amplitude of the rotor appears
        a large amplitude"); :func:`crack_angle_profile` gives the whole profile.

    Raises
    ------
    ValueError
        When ``reading`` is not a key of :data:`BETA_READINGS` or a factor is not positive.

    References
    ----------
    Sec. 3.2.2 of the paper; Eqs. (5)-(6).

    Examples
    --------
    >>> out = crack_angle_effect(rotor=rt.Rotor(), lam=0.04, reading="lower at pi/2 than at 0")
    >>> out["reduces"], out["amplitude_reduces"]
    (False, True)
    """
    if reading not in BETA_READINGS:
        raise ValueError(f"reading must be one of {tuple(BETA_READINGS)}, got {reading!r}")
    r = _modified(rotor, beta0_factor, eps_factor, k_eta, tangential)
    betas, test = BETA_READINGS[reading]
    kw = dict(rotor=r, lam=lam, omega_start=omega_start, omega_end=omega_end, betas=betas)
    p, big_r = crack_angle_profile(**kw), crack_angle_profile(**kw, quantity="r_max")  # the same run-ups

    def falls(v):
        return bool(np.all(np.diff(v) < 0)) if test == "every step" else bool(v[-1] < v[0])

    return {"reduces": falls(p), "p_ratio_end": float(p[-1] / p[0]), "amplitude_reduces": falls(big_r),
            "r_ratio_end": float(big_r[-1] / big_r[0])}


def crack_angle_profile(*, rotor: rt.Rotor, lam: float = 0.01, omega_start: float = 0.0, omega_end: float = 2.5,
                        betas=BETA_READINGS["falls at every step, 0 to pi"][0], quantity: str = "p_max") -> np.ndarray:
    """The largest opening degree (or whirl radius) of a run-up at each angle between crack and unbalance.

    Parameters
    ----------
    rotor : Rotor
        The cracked rotor of Eq. (4) (its ``beta`` is replaced by each angle).
    lam : float
        Run-up rate [-].
    omega_start, omega_end : float
        Run-up speeds [omega_n].
    betas : sequence of float
        Angles beta [rad].
    quantity : {"p_max", "r_max"}
        The largest opening ``R cos phi`` or the largest whirl radius ``R`` (the vibration amplitude).

    Returns
    -------
    ndarray
        Largest ``R cos phi`` [delta] at each angle (multiply by ``4 a / l`` for p), or largest R [delta].

    Raises
    ------
    ValueError
        When ``quantity`` is not ``"p_max"`` or ``"r_max"``.

    References
    ----------
    Sec. 3.2.2 of the paper; Eqs. (5)-(6).

    Examples
    --------
    >>> crack_angle_profile(rotor=rt.Rotor(), lam=0.04, betas=(0.0, math.pi)).round(3).tolist()
    [1.034, 1.387]
    >>> r = crack_angle_profile(rotor=rt.Rotor(), lam=0.04, betas=(0.0, math.pi), quantity="r_max")
    >>> bool(r[0] > r[1])  # the whirl is larger with the crack on the side of the unbalance
    True
    """
    if quantity not in ("p_max", "r_max"):
        raise ValueError(f"quantity must be 'p_max' or 'r_max', got {quantity!r}")
    run = rt.RunUp.to_speed(lam, omega_end, omega0=omega_start)
    return np.array([getattr(opening_record(replace(rotor, beta=float(b)), run), quantity) for b in betas])


def _lower(a: OpeningRecord, b: OpeningRecord, same_time: str, t_from: float, t_to: float) -> bool:
    """Whether the opening degree of ``a`` is lower than that of ``b`` "at the same time" over a part of the run."""
    if same_time == "mean envelope":
        return a.mean_envelope(t_from=t_from, t_to=t_to) < b.mean_envelope(t_from=t_from, t_to=t_to)
    if same_time == "peak":
        return a.peak(t_from=t_from, t_to=t_to) < b.peak(t_from=t_from, t_to=t_to)
    n = min(a.t_rev.size, b.t_rev.size)  # same rate and start: the revolutions start at the same times
    keep = (a.t_rev[:n] >= t_from) & (a.t_rev[:n] < t_to)
    if not keep.any():
        raise ValueError(f"no complete revolution starts in [{t_from}, {t_to})")
    return bool(np.mean(a.envelope[:n][keep] < b.envelope[:n][keep]) > 0.5)


def bearing_nonlinearity_effect(*, rotor: rt.Rotor, lam: float = 0.01, omega_start: float = 0.0, t_end: float = 250.0,
                                t_split: float = 160.0, window: tuple = (140.0, 160.0),
                                beta0_values: tuple = (0.05, 0.15, 0.25), eps_values: tuple = (0.1, 0.2, 0.3),
                                same_time: str = "mean envelope", level: float = 0.0, beta0_factor: float = 1.0,
                                eps_factor: float = 1.0, k_eta: str = "section", tangential: str = "derived") -> dict:
    """The statements of Figs. 7-8 (Sec. 3.2.3): the opening degree against the bearing nonlinearity.

    Parameters
    ----------
    rotor : Rotor
        The cracked rotor of Eq. (4) (its bearing coefficients are replaced).
    lam : float
        Run-up rate [-] (not restated for Figs. 7-8).
    omega_start : float
        Start speed [omega_n].
    t_end : float
        Span of the figures [1/omega_n].
    t_split : float
        The time of the text's fore/rear part [1/omega_n] (printed: 160).
    window : (float, float)
        The text's window of more openings [1/omega_n] (printed: 140 to 160).
    beta0_values, eps_values : tuple of 3 floats
        The printed coefficients of Figs. 7 and 8 (``eps_c = eps_s``).
    same_time : {"mean envelope", "most revolutions", "peak"}
        Reading of "the opening degree at the same time is lower": the mean of the
        per-revolution maximum, the maximum lower in most revolutions, or the largest value.
    level : float
        Visibility threshold of an opening [-] (as in :func:`run_up_rate_effect`).
    beta0_factor, eps_factor : float
        Factors on the bearing coefficients [-], applied to ``beta0_values`` and ``eps_values`` too,
        as in :func:`crack_detection`.
    k_eta, tangential : str
        Model variants of :class:`mechrepro.rotor.Rotor`, as in :func:`crack_detection`.

    Returns
    -------
    dict
        ``b0_low_mid`` (0.15 below 0.05), ``b0_fore`` (0.25 below 0.15 before ``t_split``),
        ``b0_rear`` (0.25 above 0.15 after), ``b0_events`` (0.25 opens more in ``window``),
        ``eps_reduced`` and ``eps_events`` (lower and fewer at each step of eps), and the rear
        means ``rear_mid``, ``rear_high``.

    Raises
    ------
    ValueError
        When ``same_time`` is not one of the readings, a factor is not positive, or a part of the
        run (before or after ``t_split``) holds no complete revolution.

    References
    ----------
    Sec. 3.2.3 and Figs. 7-8 of the paper; Eqs. (5)-(6).

    Examples
    --------
    >>> out = bearing_nonlinearity_effect(rotor=rt.Rotor(), t_end=200.0, t_split=120.0, window=(100.0, 120.0),
    ...                                   beta0_values=(0.04, 0.12, 0.2), eps_values=(0.08, 0.16, 0.24))
    >>> out["b0_low_mid"], out["eps_reduced"]
    (True, True)
    """
    if same_time not in ("mean envelope", "most revolutions", "peak"):
        raise ValueError(f"same_time must be 'mean envelope', 'most revolutions' or 'peak', got {same_time!r}")
    b0, ep = bearing_records(rotor=_modified(rotor, beta0_factor, eps_factor, k_eta, tangential), lam=lam,
                             omega_start=omega_start, t_end=t_end,
                             beta0_values=tuple(v * beta0_factor for v in beta0_values),
                             eps_values=tuple(v * eps_factor for v in eps_values))
    b0, ep = list(b0.values()), list(ep.values())
    inf = math.inf
    lo, hi = window
    return {
        "b0_low_mid": _lower(b0[1], b0[0], same_time, -inf, inf),
        "b0_fore": _lower(b0[2], b0[1], same_time, -inf, t_split),
        "b0_rear": _lower(b0[1], b0[2], same_time, t_split, inf),
        "b0_events": b0[2].openings(level=level, t_from=lo, t_to=hi) > b0[1].openings(level=level, t_from=lo, t_to=hi),
        "eps_reduced": _lower(ep[1], ep[0], same_time, -inf, inf) and _lower(ep[2], ep[1], same_time, -inf, inf),
        "eps_events": ep[0].openings(level=level) > ep[1].openings(level=level) > ep[2].openings(level=level),
        "rear_mid": b0[1].mean_envelope(t_from=t_split), "rear_high": b0[2].mean_envelope(t_from=t_split),
    }


def bearing_records(*, rotor: rt.Rotor, lam: float = 0.01, omega_start: float = 0.0, t_end: float = 250.0,
                    beta0_values: tuple = (0.05, 0.15, 0.25), eps_values: tuple = (0.1, 0.2, 0.3)
                    ) -> tuple[dict, dict]:
    """The opening records of Figs. 7 and 8.

    Parameters
    ----------
    rotor : Rotor
        The cracked rotor of Eq. (4).
    lam : float
        Run-up rate [-].
    omega_start : float
        Start speed [omega_n].
    t_end : float
        Span [1/omega_n].
    beta0_values : tuple of float
        Symmetric coefficients of Fig. 7 (with the rotor's eps).
    eps_values : tuple of float
        Asymmetric coefficients ``eps_c = eps_s`` of Fig. 8 (with the rotor's beta0).

    Returns
    -------
    (dict, dict)
        Coefficient -> :class:`OpeningRecord`, for Fig. 7 and for Fig. 8.

    References
    ----------
    Figs. 7-8 and Sec. 3.2.3 of the paper.

    Examples
    --------
    >>> b0, eps = bearing_records(rotor=rt.Rotor(), t_end=120.0, beta0_values=(0.04, 0.2), eps_values=(0.12,))
    >>> sorted(b0), sorted(eps)
    ([0.04, 0.2], [0.12])
    """
    run = rt.RunUp(lam=lam, t_end=t_end, omega0=omega_start)
    b0 = {v: opening_record(replace(rotor, beta0=float(v)), run) for v in beta0_values}
    ep = {v: opening_record(replace(rotor, eps_c=float(v), eps_s=float(v)), run) for v in eps_values}
    return b0, ep


def longest_stretch_above(a: OpeningRecord, b: OpeningRecord) -> tuple[float, float]:
    """The longest run of consecutive revolutions in which the envelope of ``a`` lies above that of ``b``.

    Parameters
    ----------
    a, b : OpeningRecord
        Of run-ups at the same rate and start (their revolutions start at the same times).

    Returns
    -------
    (float, float)
        First and last start time of that run [1/omega_n]; ``(nan, nan)`` if there is none.

    Examples
    --------
    >>> t = np.arange(6.0)
    >>> up = OpeningRecord(t, np.array([0, 1, 1, 0, 1, 0.0]), t, t, 1.0, 1.0)
    >>> flat = OpeningRecord(t, np.full(6, 0.5), t, t, 1.0, 1.0)
    >>> longest_stretch_above(up, flat)
    (1.0, 2.0)
    """
    n = min(a.t_rev.size, b.t_rev.size)
    above = np.concatenate([[False], a.envelope[:n] > b.envelope[:n], [False]])
    edges = np.flatnonzero(np.diff(above.astype(int)))
    if edges.size == 0:
        return math.nan, math.nan
    starts, ends = edges[::2], edges[1::2] - 1
    k = int(np.argmax(ends - starts))
    return float(a.t_rev[starts[k]]), float(a.t_rev[ends[k]])


def rig_covers_critical(*, rig: rt.Rig | None = None, rpm_low: float = 300.0, rpm_high: float = 2000.0,
                        stiffness_coefficient: float = 48.0, shaft_mass_share: float = 0.0,
                        modulus: float | None = None, rpm_per_min: float = 500.0,
                        simulated_rates: tuple = (0.001, 0.1)) -> dict:
    """Sec. 4: does the test range pass the rig's first critical speed (:func:`mechrepro.rotor.critical_speed`)?

    Parameters
    ----------
    rig : Rig, optional
        Default: the rig of Sec. 4.1 (:class:`mechrepro.rotor.Rig`).
    rpm_low, rpm_high : float
        The test range [rpm] (the paper: 300 to 2000).
    stiffness_coefficient, shaft_mass_share : float
        As in :func:`mechrepro.rotor.critical_speed` (the bearings' tilt restraint and the
        shaft's mass are not printed).
    modulus : float, optional
        Young's modulus [Pa] (steel, not printed); default the rig's.
    rpm_per_min : float
        The rig's run-up rate [rpm/min] (the paper: 500).
    simulated_rates : tuple of 2 floats
        Lowest and highest simulated rate ``lambda / omega_n^2`` [-] (the paper: 0.001 and 0.1).

    Returns
    -------
    dict
        ``f_crit`` [Hz], ``rpm_crit`` [rpm], ``covers`` (the range contains it), ``lam`` (the
        rig's run-up rate over the square of its critical speed, the ``lambda`` of Eq. 4 [-]) and
        ``rate_simulated`` (``lam`` lies within ``simulated_rates``).

    Raises
    ------
    ValueError
        When ``rpm_per_min`` is not positive or ``simulated_rates`` is not an increasing pair of
        positive rates.

    References
    ----------
    Secs. 4.1-4.2 of the paper (the rig, the test range and the run-up rate); the dimensionless
    rate of Eq. (4), ``lambda / omega_n^2``.

    Examples
    --------
    >>> out = rig_covers_critical(rpm_low=100.0, rpm_high=1000.0)
    >>> out["covers"], out["rpm_crit"] == 60 * out["f_crit"]
    (False, True)
    >>> bool(out["lam"] < 1e-4), out["rate_simulated"]  # 500 rpm/min: far slower than the simulated rates
    (True, False)
    """
    positive("rpm_per_min", rpm_per_min)
    lo, hi = simulated_rates
    if not 0 < lo <= hi:
        raise ValueError(f"simulated_rates must be an increasing pair of positive rates, got {simulated_rates!r}")
    rig = rt.Rig() if rig is None else rig
    if modulus is not None:
        rig = replace(rig, modulus=modulus)
    f = rt.critical_speed(rig, stiffness_coefficient=stiffness_coefficient, shaft_mass_share=shaft_mass_share)
    lam = (rpm_per_min * 2 * math.pi / 3600) / (2 * math.pi * f) ** 2  # rad/s^2 over omega_n^2
    return {"f_crit": f, "rpm_crit": 60 * f, "covers": bool(rpm_low / 60 < f < rpm_high / 60), "lam": lam,
            "rate_simulated": bool(lo <= lam <= hi)}


def order_tracks(rotor: rt.Rotor, run: rt.RunUp, *, orders: tuple = (0.5, 1.0, 2.0), bandwidth: float = 0.02,
                 omega_min: float = 0.3, analysis: SpectrumAnalysis = SpectrumAnalysis()) -> dict:
    """Amplitude of each order of a run-up against the running speed, by complex demodulation.

    Parameters
    ----------
    rotor : Rotor
        The rotor of Eq. (4).
    run : RunUp
        The run-up: start speed [omega_n], rate [-] and span [1/omega_n].
    orders : tuple of float, keyword-only
        Orders to track [-].
    bandwidth : float, keyword-only
        Low-pass cut-off [cycles per unit time] (about the rate at which a resonance is passed).
    omega_min : float, keyword-only
        Lowest speed kept [omega_n] (below, orders 1/2 apart are closer than the filter's band).
    analysis : SpectrumAnalysis, keyword-only
        Signal and sampling.

    Returns
    -------
    dict
        ``"omega"`` -> speeds [omega_n] and each order -> amplitude [delta] at those speeds.

    Raises
    ------
    ValueError
        When the run-up ends below ``analysis.record_from``.

    Examples
    --------
    >>> tr = order_tracks(rt.Rotor(alpha=0.0), rt.RunUp.to_speed(0.02, 2.5, omega0=0.2))
    >>> 0.9 < float(tr["omega"][np.argmax(tr[1.0])]) < 1.6
    True
    """
    _, sig, omega, rot, fs = _signal(rotor, run, analysis)
    keep = omega >= omega_min
    out = {"omega": omega[keep]}
    for order in orders:
        out[order] = hht.order_track(sig, fs, rot, order, bandwidth)[keep]
    return out


def detection_tracks(*, rotor: rt.Rotor, lam: float = 0.01, omega_start: float = 0.0, omega_end: float = 2.5,
                     **options) -> dict:
    """:func:`order_tracks` of the healthy and the cracked rotor over one run-up.

    Parameters
    ----------
    rotor : Rotor
        The cracked rotor (the healthy one has ``alpha = 0``).
    lam : float
        Run-up rate [-].
    omega_start, omega_end : float
        Run-up speeds [omega_n].
    **options : keyword arguments
        Passed to :func:`order_tracks`.

    Returns
    -------
    dict
        ``"healthy"`` and ``"cracked"`` -> the tracks.

    Raises
    ------
    ValueError
        As :func:`order_tracks`.

    Examples
    --------
    >>> sorted(detection_tracks(rotor=rt.Rotor(), lam=0.04))
    ['cracked', 'healthy']
    """
    run = rt.RunUp.to_speed(lam, omega_end, omega0=omega_start)
    return {name: order_tracks(r, run, **options) for name, r in (("healthy", replace(rotor, alpha=0.0)),
                                                                   ("cracked", rotor))}


def track_summary(tracks: dict, *, window: tuple = (0.3, 0.8)) -> dict:
    """The super-harmonic resonance in the order tracks of a run-up (:func:`order_tracks`).

    Parameters
    ----------
    tracks : dict
        From :func:`order_tracks` (orders 1 and 2 at least).
    window : (float, float), keyword-only
        Speeds [omega_n] searched for the super-harmonic resonance (about half the natural frequency).

    Returns
    -------
    dict
        ``super_peak``: the largest order-2 amplitude in the window over the largest order-1
        amplitude (the main resonance); ``super_omega``: where it occurs; ``main_over_super``: order 1
        over order 2 at that speed (the ``a`` of Rilling and Flandrin's EMD separation criterion
        ``a f^2 < 1`` with ``f = 1/2``); ``mean_ratio``: time-averaged order 2 over order 1.

    Raises
    ------
    ValueError
        When no speed of the tracks lies inside ``window``.

    Examples
    --------
    >>> w = np.linspace(0.2, 2.5, 500)
    >>> tracks = {"omega": w, 1.0: 1 / np.hypot(1 - w ** 2, 0.2 * w), 2.0: 0.2 * np.exp(-((w - 0.55) / 0.03) ** 2)}
    >>> round(track_summary(tracks)["super_omega"], 2)
    0.55
    """
    w, one, two = tracks["omega"], tracks[1.0], tracks[2.0]
    inside = (w > window[0]) & (w < window[1])
    if not inside.any():
        raise ValueError(f"no speed of the tracks lies in {window}")
    i = np.flatnonzero(inside)[np.argmax(two[inside])]
    return {"super_peak": float(two[i] / one.max()), "super_omega": float(w[i]),
            "main_over_super": float(one[i] / two[i]), "mean_ratio": float(two.mean() / one.mean())}


def softest_rig_rate(inputs, **rig_options) -> float:
    """The rig's dimensionless run-up rate at the softest rig of a box: the largest ``lam`` of :func:`rig_covers_critical`.

    The lowest bending-stiffness coefficient and modulus and the largest share of the shaft's mass give the
    lowest critical speed, hence the largest ``lambda / omega_n^2``.

    Parameters
    ----------
    inputs : sequence of mechrepro.sweep.Uniform
        The rig's declared inputs (``stiffness_coefficient``, ``shaft_mass_share``, ``modulus``).
    **rig_options : keyword arguments
        The other arguments of :func:`rig_covers_critical` (test range, run-up rate, simulated rates).

    Returns
    -------
    float
        The largest dimensionless run-up rate over the box [-].

    Raises
    ------
    KeyError
        When one of the three inputs is not declared.

    Examples
    --------
    >>> from mechrepro.sweep import Uniform
    >>> box = [Uniform("stiffness_coefficient", 48, 109.7, "demo"), Uniform("shaft_mass_share", 0, 0.486, "demo"),
    ...        Uniform("modulus", 190e9, 215e9, "demo")]
    >>> bool(softest_rig_rate(box) > rig_covers_critical()["lam"])
    True
    """
    box = {i.name: i for i in inputs}
    return rig_covers_critical(**rig_options, stiffness_coefficient=box["stiffness_coefficient"].low,
                               shaft_mass_share=box["shaft_mass_share"].high, modulus=box["modulus"].low)["lam"]
