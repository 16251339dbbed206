"""Hilbert-Huang transform: EMD, Hilbert spectrum, marginal spectrum; and a wavelet spectrum.

The method of the cracked-rotor paper of SV-JME 64 (2018) 10 (Sec. 2):

- empirical mode decomposition into intrinsic mode functions (IMFs), with
  PyEMD's ``EMD`` (Huang et al., Proc. R. Soc. Lond. A 454 (1998) 903-995),
  with its stopping rule as an option (:func:`emd`);
- the Hilbert transform of each IMF (Eq. 7), its analytic signal
  ``z = c + j y = a e^{j theta}`` (Eq. 8), instantaneous amplitude ``a_i(t)``
  and frequency ``f_i(t) = (d theta_i / dt) / 2 pi`` (Eq. 9), with
  :func:`scipy.signal.hilbert` (:func:`instantaneous`);
- the Hilbert spectrum ``H(f, t)``: the amplitudes placed on a time-frequency
  grid (Eq. 10, :func:`hilbert_spectrum`);
- the marginal spectrum ``h(f) = integral of H(f, t) dt`` (Eq. 11,
  :func:`marginal_spectrum`), here also divided by the record length
  (``normalize="time"``) so that a steady tone of amplitude A reads A in its
  frequency bin; on an axis of orders (multiples of the running speed) for a
  run-up (:func:`order_spectrum`); the whole chain in one call: :func:`hhms`;
- for comparison, a wavelet spectrum: the modulus of the continuous wavelet
  transform (PyWavelets, complex Morlet; :func:`cwt_amplitude`) averaged
  over time, scaled so that a steady tone of amplitude A reads about A, at
  fixed frequencies (:func:`wavelet_spectrum`) or read at orders of a
  varying running speed (:func:`wavelet_order_spectrum`);
- order tracking by complex demodulation (:func:`order_track`), a
  cross-check that is not the paper's method.

Units: ``fs`` [Hz] and frequencies [Hz] in any consistent time unit (the
rotor's dimensionless time gives "Hz" in cycles per unit time); amplitudes in
the signal's unit.

Only the bookkeeping (binning, normalisation, demodulation) is written here;
EMD, the Hilbert transform, the CWT and the filters come from PyEMD, SciPy
and PyWavelets.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from scipy import signal as ss

from .validation import finite, positive

__all__ = ["HilbertSpectrum", "MarginalSpectrum", "cwt_amplitude", "emd", "hhms", "hilbert_spectrum",
           "instantaneous", "marginal_spectrum", "order_spectrum", "order_track", "read_at", "wavelet_order_spectrum",
           "wavelet_spectrum"]


def _signal(x) -> np.ndarray:
    x = finite("the signal", x)
    if x.ndim != 1 or x.size < 16:
        raise ValueError(f"the signal must be one-dimensional with at least 16 samples, got shape {x.shape}")
    return x


def _rate(fs) -> float:
    return float(positive("the sample rate fs", fs))


def _edges(edges, name: str) -> np.ndarray:
    e = finite(name, edges)
    if e.ndim != 1 or e.size < 2 or np.any(np.diff(e) <= 0):
        raise ValueError(f"{name} must increase strictly (at least two edges)")
    return e


def emd(x, fs: float, *, max_imf: int = -1, fixe: int = 0, fixe_h: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Empirical mode decomposition by PyEMD's ``EMD`` (deterministic).

    Parameters
    ----------
    x : array_like
        The signal (1-D, finite, at least 16 samples).
    fs : float
        Sample rate [Hz].
    max_imf : int, keyword-only
        Largest number of IMFs (-1: as many as the sifting finds).
    fixe : int, keyword-only
        Stopping rule: exactly ``fixe`` sifting iterations per IMF (PyEMD's ``FIXE``;
        0: not used).
    fixe_h : int, keyword-only
        Stopping rule: stop when the numbers of extrema and zero crossings have
        stayed the same for ``fixe_h`` consecutive siftings, Huang's S-number
        (PyEMD's ``FIXE_H``; 0: not used). With both 0, PyEMD's default Cauchy-type
        thresholds decide.

    Returns
    -------
    imfs : ndarray, shape (n_imf, n)
        The IMFs, highest frequency first.
    residue : ndarray, shape (n,)
        What is left (``x = imfs.sum(0) + residue``).

    Raises
    ------
    ValueError
        If ``x`` is not finite, not 1-D or shorter than 16 samples; if ``fs`` is not positive;
        if ``fixe`` or ``fixe_h`` is negative, or both are given.

    References
    ----------
    Sec. 2.1 of the paper; Huang et al. (1998); Huang, Wu, Long et al., Proc. R. Soc. A
    459 (2003) 2317-2345 (S-number).

    Examples
    --------
    >>> t = np.arange(2000) / 100.0
    >>> x = np.sin(2 * np.pi * 5 * t) + 0.5 * np.sin(2 * np.pi * 0.7 * t)
    >>> imfs, residue = emd(x, 100.0)
    >>> bool(np.allclose(imfs.sum(axis=0) + residue, x))
    True
    """
    from PyEMD import EMD

    x = _signal(x)
    if fixe < 0 or fixe_h < 0 or (fixe and fixe_h):
        raise ValueError(f"give at most one stopping rule, fixe or fixe_h (non-negative), got {fixe}, {fixe_h}")
    t = np.arange(x.size) / _rate(fs)
    decomposer = EMD(FIXE=int(fixe), FIXE_H=int(fixe_h))
    decomposer.emd(x, t, max_imf=max_imf)
    imfs, residue = decomposer.get_imfs_and_residue()
    return np.atleast_2d(imfs), residue


@dataclass(frozen=True)
class HilbertSpectrum:
    """Instantaneous amplitude and frequency of each IMF (rows), at the sample times.

    Made by :func:`instantaneous`; the fields are stored as given, not checked.

    Parameters
    ----------
    t : ndarray, shape (n,)
        Sample times [s] (or the unit of ``1 / fs``).
    amplitude : ndarray, shape (n_imf, n)
        Instantaneous amplitude ``a_i(t)`` (signal unit), Eq. (8).
    frequency : ndarray, shape (n_imf, n)
        Instantaneous frequency ``f_i(t)`` [Hz], Eq. (9).

    References
    ----------
    Eqs. (7)-(9) of the paper.

    Examples
    --------
    >>> hs = HilbertSpectrum(np.arange(4.0), np.ones((1, 4)), np.full((1, 4), 2.0))
    >>> hs.window(hs.t >= 2).t.tolist()
    [2.0, 3.0]
    """

    t: np.ndarray
    amplitude: np.ndarray
    frequency: np.ndarray

    def window(self, keep) -> HilbertSpectrum:
        """The spectrum at the samples where the boolean mask ``keep`` holds.

        Parameters
        ----------
        keep : array_like of bool, shape (n,)
            Which samples to keep (the shape of ``t``).

        Returns
        -------
        HilbertSpectrum
            ``t``, ``amplitude`` and ``frequency`` restricted to those samples.

        Raises
        ------
        ValueError
            If ``keep`` does not have the shape of ``t``.
        """
        keep = np.asarray(keep, dtype=bool)
        if keep.shape != self.t.shape:
            raise ValueError(f"keep must have the shape of t {self.t.shape}, got {keep.shape}")
        return HilbertSpectrum(self.t[keep], self.amplitude[:, keep], self.frequency[:, keep])


def instantaneous(imfs, fs: float, *, trim: int = 0) -> HilbertSpectrum:
    """Instantaneous amplitude and frequency of each IMF from its analytic signal (Eqs. 7-9).

    The analytic signal ``z = c + j H[c]`` (:func:`scipy.signal.hilbert`) gives the amplitude
    ``a = |z|`` (Eq. 8) and the frequency ``f = d(unwrapped phase)/dt / 2 pi`` (Eq. 9, by
    :func:`numpy.gradient`).

    Parameters
    ----------
    imfs : array_like, shape (n_imf, n) or (n,)
        The IMFs.
    fs : float
        Sample rate [Hz].
    trim : int, keyword-only
        Samples dropped at each end, where the Hilbert transform of a finite record is
        unreliable.

    Returns
    -------
    HilbertSpectrum
        Times [s] from 0 at ``fs`` (after the trim), amplitudes (signal unit) and frequencies [Hz].

    Raises
    ------
    ValueError
        If ``imfs`` is not finite, ``fs`` is not positive, or ``trim`` is negative or removes
        the whole record.

    Examples
    --------
    >>> t = np.arange(1000) / 100.0
    >>> hs = instantaneous(2.0 * np.cos(2 * np.pi * 5.0 * t), 100.0, trim=100)
    >>> round(float(np.median(hs.frequency)), 3), round(float(np.median(hs.amplitude)), 3)
    (5.0, 2.0)
    """
    c = np.atleast_2d(finite("imfs", imfs))
    fs = _rate(fs)
    z = ss.hilbert(c, axis=1)
    amp = np.abs(z)
    phase = np.unwrap(np.angle(z), axis=1)
    freq = np.gradient(phase, 1.0 / fs, axis=1) / (2 * np.pi)
    t = np.arange(c.shape[1]) / fs
    if trim:
        if not 0 <= 2 * trim < c.shape[1]:
            raise ValueError(f"trim {trim} removes the whole record of {c.shape[1]} samples")
        sl = slice(trim, c.shape[1] - trim)
        t, amp, freq = t[sl], amp[:, sl], freq[:, sl]
    return HilbertSpectrum(t, amp, freq)


def hilbert_spectrum(hs: HilbertSpectrum, freq_edges) -> np.ndarray:
    """Eq. (10) on a grid: the summed IMF amplitudes in each frequency bin at each time.

    Parameters
    ----------
    hs : HilbertSpectrum
        Instantaneous amplitudes and frequencies (:func:`instantaneous`).
    freq_edges : array_like
        Bin edges [Hz], strictly increasing.

    Returns
    -------
    ndarray, shape (bins, times)
        The amplitude (signal unit) in each bin (half-open ``[low, high)``) at each sample;
        negative or out-of-range instantaneous frequencies are left out.

    Raises
    ------
    ValueError
        If ``freq_edges`` is not finite, has fewer than two edges or does not increase strictly.

    Examples
    --------
    >>> hs = HilbertSpectrum(np.arange(3.0), np.ones((1, 3)), np.array([[0.5, 1.5, 9.0]]))
    >>> hilbert_spectrum(hs, [0.0, 1.0, 2.0]).tolist()
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
    """
    edges = _edges(freq_edges, "freq_edges")
    out = np.zeros((edges.size - 1, hs.t.size))
    idx = np.searchsorted(edges, hs.frequency, side="right") - 1
    valid = (idx >= 0) & (idx < edges.size - 1)
    cols = np.broadcast_to(np.arange(hs.t.size), idx.shape)
    np.add.at(out, (idx[valid], cols[valid]), hs.amplitude[valid])
    return out


def marginal_spectrum(hs: HilbertSpectrum, freq_edges, *, normalize: str = "time") -> tuple[np.ndarray, np.ndarray]:
    """Eq. (11): the Hilbert spectrum integrated over time, on the bins ``freq_edges``.

    Parameters
    ----------
    hs : HilbertSpectrum
        Instantaneous amplitudes and frequencies (:func:`instantaneous`).
    freq_edges : array_like
        Bin edges [Hz], strictly increasing.
    normalize : {"time", "none"}, keyword-only
        ``"time"`` divides by the record length, so a steady tone of amplitude A puts A
        into its bin; ``"none"`` returns the integral itself (amplitude times seconds).

    Returns
    -------
    centres : ndarray
        Bin centres [Hz].
    spectrum : ndarray
        The marginal spectrum per bin (signal unit, or signal unit times seconds).

    Raises
    ------
    ValueError
        If ``normalize`` is neither ``"time"`` nor ``"none"``, or the edges are invalid
        (:func:`hilbert_spectrum`).

    References
    ----------
    Eq. (11) of the paper; Huang et al. (1998), Sec. 7.

    Examples
    --------
    >>> t = np.arange(2000) / 100.0
    >>> hs = instantaneous(0.7 * np.cos(2 * np.pi * 5.0 * t), 100.0, trim=100)
    >>> centres, h = marginal_spectrum(hs, np.arange(0.5, 10.0, 1.0))
    >>> float(centres[np.argmax(h)]), round(float(h.max()), 2)
    (5.0, 0.7)
    """
    if normalize not in ("time", "none"):
        raise ValueError(f"normalize must be 'time' or 'none', got {normalize!r}")
    h = hilbert_spectrum(hs, freq_edges)
    dt = hs.t[1] - hs.t[0] if hs.t.size > 1 else 1.0
    spectrum = h.sum(axis=1) * dt
    if normalize == "time":
        spectrum = spectrum / (hs.t.size * dt)
    edges = np.asarray(freq_edges, dtype=float)
    return (edges[:-1] + edges[1:]) / 2, spectrum


def order_spectrum(hs: HilbertSpectrum, rotation_hz, order_edges, *, normalize: str = "time"
                   ) -> tuple[np.ndarray, np.ndarray]:
    """Marginal spectrum over orders (Eq. 11 in the order domain, for run-ups).

    Each instantaneous frequency is divided by the rotation frequency at that time before
    the time integral, so a component at twice the running speed lands at order 2 whatever
    the speed.

    Parameters
    ----------
    hs : HilbertSpectrum
        Instantaneous amplitudes and frequencies (:func:`instantaneous`).
    rotation_hz : float or array_like
        Rotation frequency [Hz], a constant or one value per sample of ``hs.t``.
    order_edges : array_like
        Bin edges on the order axis [-].
    normalize : {"time", "none"}, keyword-only
        As in :func:`marginal_spectrum`.

    Returns
    -------
    centres, spectrum : ndarray
        Order-bin centres [-] and the spectrum per bin (as in :func:`marginal_spectrum`).

    Raises
    ------
    ValueError
        If ``rotation_hz`` is not finite or not positive, does not broadcast to ``hs.t``, or the
        edges or ``normalize`` are invalid (:func:`marginal_spectrum`).

    References
    ----------
    Eq. (11) of the paper, on the order axis of a run-up (Sec. 3.1).

    Examples
    --------
    >>> t = np.arange(2000) / 100.0
    >>> hs = instantaneous(np.cos(2 * np.pi * 6.0 * t), 100.0, trim=100)
    >>> centres, h = order_spectrum(hs, 3.0, np.arange(0.25, 3.0, 0.5))
    >>> float(centres[np.argmax(h)])
    2.0
    """
    rot = np.broadcast_to(finite("rotation_hz", rotation_hz), hs.t.shape)
    if np.any(rot <= 0):
        raise ValueError("the rotation frequency must be positive")
    orders = HilbertSpectrum(hs.t, hs.amplitude, hs.frequency / rot[None, :])
    return marginal_spectrum(orders, order_edges, normalize=normalize)


@dataclass(frozen=True)
class MarginalSpectrum:
    """A Hilbert-Huang marginal spectrum (HHMS) on a frequency or order axis.

    Made by :func:`hhms`; the fields are stored as given, not checked.

    Parameters
    ----------
    centres : ndarray
        Bin centres: [Hz] on a frequency axis, [-] on an order axis.
    amplitude : ndarray
        Time-averaged amplitude per bin (signal unit).
    n_imf : int
        Number of IMFs the EMD found.
    axis : str
        ``"frequency"`` or ``"order"``.

    References
    ----------
    Eq. (11) and Sec. 3.1 of the paper.

    Examples
    --------
    >>> s = MarginalSpectrum(np.array([0.5, 1.0, 1.5]), np.array([0.1, 1.0, 0.2]), 2, "order")
    >>> s.band(0.9, 1.1), s.band(0.4, 1.6, how="peak"), list(s.to_frame().columns)
    (1.0, 1.0, ['order', 'amplitude'])
    """

    centres: np.ndarray
    amplitude: np.ndarray
    n_imf: int
    axis: str

    def band(self, low: float, high: float, *, how: str = "sum") -> float:
        """The spectrum over the bins whose centres lie strictly between ``low`` and ``high``.

        Parameters
        ----------
        low, high : float
            The band's limits, in the unit of ``centres`` ([Hz] or orders [-]).
        how : {"sum", "peak"}, keyword-only
            ``"sum"``: the sum of the bins' amplitudes; ``"peak"``: the largest one.

        Returns
        -------
        float
            The band's amplitude (signal unit).

        Raises
        ------
        ValueError
            If no bin centre lies in ``(low, high)``, or ``how`` is neither ``"sum"`` nor ``"peak"``.
        """
        inside = (self.centres > low) & (self.centres < high)
        if not inside.any():
            raise ValueError(f"no bin centre lies in ({low}, {high})")
        if how not in ("sum", "peak"):
            raise ValueError(f"how must be 'sum' or 'peak', got {how!r}")
        values = self.amplitude[inside]
        return float(values.sum() if how == "sum" else values.max())

    def to_frame(self):
        """The spectrum as a pandas DataFrame.

        Returns
        -------
        pandas.DataFrame
            Two columns: the bin centres, named after ``axis`` (``"frequency"`` or ``"order"``),
            and ``amplitude``.
        """
        import pandas as pd

        return pd.DataFrame({self.axis: self.centres, "amplitude": self.amplitude})


def hhms(x, fs: float, edges, *, rotation_hz=None, keep=None, fixe: int = 0, fixe_h: int = 0) -> MarginalSpectrum:
    """The Hilbert-Huang marginal spectrum of a signal: EMD, Hilbert transform, Eq. (11).

    Parameters
    ----------
    x : array_like
        The signal.
    fs : float
        Sample rate [Hz].
    edges : array_like
        Bin edges: frequencies [Hz], or orders [-] when ``rotation_hz`` is given.
    rotation_hz : float or array_like, optional, keyword-only
        Rotation frequency [Hz] per sample: read the spectrum on an order axis
        (:func:`order_spectrum`) instead of a frequency axis (:func:`marginal_spectrum`).
    keep : array_like of bool, optional, keyword-only
        Samples that enter the time integral (the EMD sees the whole record).
    fixe, fixe_h : int, keyword-only
        The EMD stopping rule (:func:`emd`).

    Returns
    -------
    MarginalSpectrum
        Time-averaged amplitude per bin (``normalize="time"`` of :func:`marginal_spectrum`).

    Raises
    ------
    ValueError
        From :func:`emd`, :func:`instantaneous`, :func:`marginal_spectrum` or
        :func:`order_spectrum` on invalid inputs, or if ``keep`` does not have the signal's shape.

    References
    ----------
    Sec. 2 and Eqs. (7)-(11) of the paper.

    Examples
    --------
    >>> t = np.arange(4000) / 100.0
    >>> x = np.cos(2 * np.pi * 4.0 * t) + 0.5 * np.cos(2 * np.pi * 12.0 * t)
    >>> s = hhms(x, 100.0, np.arange(0.25, 3.6, 0.5), rotation_hz=4.0)
    >>> s.axis, round(s.band(0.9, 1.1), 1), round(s.band(2.9, 3.1), 1)
    ('order', 1.0, 0.5)
    """
    imfs, _ = emd(x, fs, fixe=fixe, fixe_h=fixe_h)
    hs = instantaneous(imfs, fs)
    rot = None if rotation_hz is None else np.broadcast_to(np.asarray(rotation_hz, dtype=float), hs.t.shape)
    if keep is not None:
        keep = np.asarray(keep, dtype=bool)
        hs = hs.window(keep)
        rot = None if rot is None else rot[keep]
    if rot is None:
        centres, amp = marginal_spectrum(hs, edges)
        return MarginalSpectrum(centres, amp, imfs.shape[0], "frequency")
    centres, amp = order_spectrum(hs, rot, edges)
    return MarginalSpectrum(centres, amp, imfs.shape[0], "order")


def _cmor_bandwidth(wavelet: str) -> float | None:
    """B of a complex Morlet ``"cmorB-C"`` (None for any other wavelet)."""
    if not wavelet.startswith("cmor"):
        return None
    try:
        return float(wavelet[4:].split("-")[0])
    except ValueError:
        return None


def _unit_tone_gain(n: int, fs: float, freqs: np.ndarray, scales: np.ndarray, wavelet: str) -> np.ndarray:
    """:func:`_tone_gain`, kept for the last four grids (a rotor and its healthy twin share one)."""
    freqs, scales = np.asarray(freqs, dtype=float), np.asarray(scales, dtype=float)
    return _tone_gain(int(n), float(fs), freqs.tobytes(), scales.tobytes(), wavelet)


@lru_cache(maxsize=4)
def _tone_gain(n: int, fs: float, freqs: bytes, scales: bytes, wavelet: str) -> np.ndarray:
    """Time-averaged modulus of the CWT of a unit cosine at each frequency over a record of n samples.

    For a complex Morlet of bandwidth B the matched response inside a long record is
    ``sqrt(s) / 2`` (s: the scale in samples) and near the ends it falls with the share of
    the Gaussian envelope (width ``s sqrt(B)``) inside the record; at scales of a few samples
    the centre value is measured on a short tone (PyWavelets' discretisation). Any other
    wavelet: measured on a full-length tone at each frequency.
    """
    import pywt
    from scipy.special import erf

    freqs, scales = np.frombuffer(freqs), np.frombuffer(scales)
    b = _cmor_bandwidth(wavelet)
    if b is None:
        t = np.arange(n) / fs
        gain = np.empty(freqs.size)
        for i, (f, s) in enumerate(zip(freqs, scales, strict=True)):
            unit, _ = pywt.cwt(np.cos(2 * np.pi * f * t), [s], wavelet, sampling_period=1.0 / fs, method="fft")
            gain[i] = np.abs(unit[0]).mean()
        gain.flags.writeable = False
        return gain
    tau = np.arange(n, dtype=float)
    gain = np.empty(freqs.size)
    for i, (f, s) in enumerate(zip(freqs, scales, strict=True)):
        width = s * np.sqrt(b)
        inside = 0.5 * (erf(tau / width) + erf((n - 1 - tau) / width)).mean()
        centre = 0.5 * np.sqrt(s)
        if s < 64:  # small scales: PyWavelets' sampled wavelet reads a little less than sqrt(s) / 2
            centre = _short_tone_centre(float(f), float(fs), float(s), wavelet, int(2 * np.ceil(8 * width) + 1))
        gain[i] = centre * inside
    gain.flags.writeable = False
    return gain


@lru_cache(maxsize=4096)
def _short_tone_centre(f: float, fs: float, s: float, wavelet: str, m: int) -> float:
    """Modulus of the CWT at scale ``s`` of a unit cosine of ``f`` Hz (``m`` samples at ``fs`` Hz), at its centre.

    It depends on nothing but its arguments, and run-ups analysed on the same frequency grid at the same rate
    (a healthy rotor and its cracked twin) ask for the same values: computed once each.
    """
    import pywt

    unit, _ = pywt.cwt(np.cos(2 * np.pi * f * np.arange(m) / fs), [s], wavelet, sampling_period=1.0 / fs,
                       method="fft")
    return np.abs(unit[0, m // 2])


def cwt_amplitude(x, fs: float, freqs, *, wavelet: str = "cmor1.5-1.0") -> np.ndarray:
    """Modulus of the continuous wavelet transform, normalised so that a steady tone reads its amplitude.

    The CWT (PyWavelets, FFT method) of ``x`` at the scales of ``freqs`` is divided, scale
    by scale, by the time-averaged modulus of the CWT of a unit cosine at that frequency
    over a record of the same length (which also evens out the end effects on average;
    computed in closed form for the complex Morlet).

    Parameters
    ----------
    x : array_like
        The signal.
    fs : float
        Sample rate [Hz].
    freqs : array_like
        Analysis frequencies [Hz], in (0, fs/2).
    wavelet : str, keyword-only
        A PyWavelets continuous wavelet (complex Morlet ``"cmorB-C"``: bandwidth B, centre C).

    Returns
    -------
    ndarray, shape (len(freqs), len(x))
        Amplitude (signal unit) at each frequency and sample.

    Raises
    ------
    ValueError
        If ``x`` is not finite, not 1-D or shorter than 16 samples, ``fs`` is not positive, or a
        frequency is not finite or lies outside (0, fs/2).

    References
    ----------
    The wavelet comparison of Sec. 3.1.1 and Figs. 4a, b of the paper.

    Examples
    --------
    >>> t = np.arange(3000) / 100.0
    >>> a = cwt_amplitude(0.5 * np.cos(2 * np.pi * 5.0 * t), 100.0, [5.0])
    >>> round(float(a[0].mean()), 3)
    0.5
    """
    import pywt

    x = _signal(x)
    fs = _rate(fs)
    freqs = np.atleast_1d(finite("freqs", freqs))
    if np.any(freqs <= 0) or np.any(freqs >= fs / 2):
        raise ValueError(f"wavelet frequencies must lie in (0, fs/2) = (0, {fs / 2:g}), got {freqs.min():g}"
                         f" to {freqs.max():g}")
    scales = _central_frequency(wavelet) * fs / freqs
    modulus = _cwt_modulus(x, scales, wavelet)
    if modulus is None:  # a wavelet too short at some scale for the batched form: PyWavelets itself
        modulus = np.abs(pywt.cwt(x, scales, wavelet, sampling_period=1.0 / fs, method="fft")[0])
    return modulus / _unit_tone_gain(x.size, fs, freqs, scales, wavelet)[:, None]


@lru_cache(maxsize=16)
def _central_frequency(wavelet: str) -> float:
    """PyWavelets' central frequency of a wavelet [cycles per unit of its support], computed once per name."""
    import pywt

    return float(pywt.central_frequency(wavelet))


@lru_cache(maxsize=16)
def _integrated_wavelet(wavelet: str) -> tuple[np.ndarray, np.ndarray]:
    """The integrated wavelet and its grid as ``pywt.cwt`` builds them (precision 12, conjugated if complex)."""
    import pywt

    w = pywt.DiscreteContinuousWavelet(wavelet)
    int_psi, grid = pywt.integrate_wavelet(w, precision=12)
    complex_cwt = bool(getattr(w, "complex_cwt", False))
    int_psi = np.asarray(np.conj(int_psi) if complex_cwt else int_psi, dtype=complex if complex_cwt else float)
    return int_psi, np.asarray(grid, dtype=float)


def _cwt_modulus(x: np.ndarray, scales: np.ndarray, wavelet: str) -> np.ndarray | None:
    """``abs(pywt.cwt(x, scales, wavelet, method="fft")[0])``, all scales in one batched FFT convolution.

    The same sampled, integrated wavelet and the same differenced convolution as PyWavelets (equal to
    rounding); only the part of each scaled wavelet that meets the record enters, and one FFT length
    (scipy's fast length, not the next power of two) serves every scale. None when a scale's wavelet has
    fewer than three samples (PyWavelets' own trimming then applies).
    """
    from scipy import fft as sf

    kernels = _cwt_kernels(wavelet, np.asarray(scales, dtype=float).tobytes(), x.size)
    if kernels is None:
        return None
    spectra, offsets = kernels
    conv = sf.ifft(spectra * sf.fft(x, spectra.shape[1])[None, :], axis=1)
    window = conv[np.arange(offsets.size)[:, None], offsets[:, None] + np.arange(x.size + 1)[None, :]]
    return np.sqrt(np.asarray(scales, dtype=float))[:, None] * np.abs(np.diff(window, axis=1))


@lru_cache(maxsize=2)
def _cwt_kernels(wavelet: str, scales: bytes, n: int) -> tuple[np.ndarray, np.ndarray] | None:
    """The FFTs of the scaled wavelets of :func:`_cwt_modulus` for records of ``n`` samples, and where each
    one's output starts; None for a wavelet of fewer than three samples. Kept for the last two grids: a rotor
    and its healthy twin are analysed on the same grid at the same rate."""
    from scipy import fft as sf

    int_psi, grid = _integrated_wavelet(wavelet)
    step, span = grid[1] - grid[0], grid[-1] - grid[0]
    segments, offsets = [], []
    for scale in np.frombuffer(scales):
        j = (np.arange(scale * span + 1) / (scale * step)).astype(int)
        w = int_psi[j[j < int_psi.size]][::-1]
        if w.size < 3:
            return None
        f = (w.size - 2) // 2  # the differenced full convolution is trimmed by floor((L - 2) / 2) at the start
        lo, hi = max(0, f - n + 1), min(w.size, f + n + 1)  # the wavelet samples that reach outputs f .. f + n
        segments.append(w[lo:hi])
        offsets.append(f - lo)
    size = sf.next_fast_len(n + max(s.size for s in segments) - 1)
    kernels = np.zeros((len(segments), size), dtype=int_psi.dtype)
    for row, seg in zip(kernels, segments, strict=True):
        row[:seg.size] = seg
    spectra = sf.fft(kernels, axis=1)
    spectra.flags.writeable = False
    return spectra, np.asarray(offsets)


def wavelet_spectrum(x, fs: float, freqs, *, wavelet: str = "cmor1.5-1.0", trim: float = 0.1) -> np.ndarray:
    """Time-averaged wavelet amplitude (:func:`cwt_amplitude`) at fixed frequencies.

    Parameters
    ----------
    x : array_like
        The signal.
    fs : float
        Sample rate [Hz].
    freqs : array_like
        Frequencies [Hz], in (0, fs/2).
    wavelet : str, keyword-only
        PyWavelets continuous wavelet.
    trim : float, keyword-only
        Share of the record dropped at each end (end effects), in [0, 0.5).

    Returns
    -------
    ndarray
        Amplitude at each frequency (signal unit): a steady tone of amplitude A reads about A.

    Raises
    ------
    ValueError
        If ``trim`` lies outside [0, 0.5), or the signal, ``fs`` or ``freqs`` are invalid
        (:func:`cwt_amplitude`).

    Examples
    --------
    >>> t = np.arange(4000) / 100.0
    >>> w = wavelet_spectrum(np.cos(2 * np.pi * 5.0 * t), 100.0, [2.0, 5.0])
    >>> bool(w[1] > 0.95 and w[0] < 0.1)
    True
    """
    if not 0 <= trim < 0.5:
        raise ValueError(f"trim must lie in [0, 0.5), got {trim!r}")
    a = cwt_amplitude(x, fs, freqs, wavelet=wavelet)
    k = int(trim * a.shape[1])
    return a[:, k:a.shape[1] - k].mean(axis=1)


def read_at(amplitude, freqs, targets) -> np.ndarray:
    """A time-frequency amplitude read at given frequencies, sample by sample.

    Parameters
    ----------
    amplitude : array_like, shape (n_freqs, n)
        Amplitude on the log-spaced frequency grid ``freqs`` at each of n samples (e.g.
        :func:`cwt_amplitude`).
    freqs : array_like, shape (n_freqs,)
        The grid [Hz], geometric (``np.geomspace``).
    targets : array_like, shape (m, n) or (m, 1)
        The frequency to read at each sample [Hz] (a row per curve: an order times the
        running speed), or one per row for all samples (a constant frequency).

    Returns
    -------
    ndarray, shape (m, n)
        Linear interpolation in log frequency (clamped at the ends of the grid), in the unit of
        ``amplitude``.

    Raises
    ------
    ValueError
        If ``targets`` is not finite and positive, ``freqs`` is not an increasing geometric grid of at least two
        positive frequencies, ``amplitude`` has not one row per frequency, or ``targets`` has neither one
        column per sample nor one.

    Examples
    --------
    >>> grid = np.geomspace(1.0, 4.0, 3)  # 1, 2, 4 Hz
    >>> read_at(np.array([[1.0], [2.0], [3.0]]), grid, [[2.0], [np.sqrt(8.0)]]).round(6).tolist()
    [[2.0], [2.5]]
    """
    amp = np.asarray(amplitude, dtype=float)
    freqs = np.asarray(positive("freqs", freqs), dtype=float)
    targets = np.atleast_2d(positive("targets", targets))
    n_f = freqs.size
    ratios = freqs[1:] / freqs[:-1] if n_f >= 2 else np.array([])
    if freqs.ndim != 1 or n_f < 2 or np.any(ratios <= 1.0) or not np.allclose(ratios, ratios[0], rtol=1e-9):
        raise ValueError("freqs must be an increasing geometric grid (np.geomspace) of at least two frequencies")
    if amp.ndim != 2 or amp.shape[0] != n_f:
        raise ValueError(f"amplitude must have one row per frequency ({n_f}), got shape {amp.shape}")
    n = amp.shape[1]
    if targets.ndim != 2 or targets.shape[1] not in (1, n):
        raise ValueError(f"targets must have one column per sample ({n}) or a single column, got shape"
                         f" {targets.shape}")
    pos = np.log(targets / freqs[0]) / np.log(freqs[-1] / freqs[0]) * (n_f - 1)
    i0 = np.clip(np.floor(pos).astype(int), 0, n_f - 2)
    w = np.clip(pos - i0, 0.0, 1.0)
    flat, at = np.ascontiguousarray(amp).ravel(), i0 * n + np.arange(n)[None, :]  # amp[i0, sample], flat
    return (1 - w) * flat[at] + w * flat[at + n]


def wavelet_order_spectrum(x, fs: float, rotation_hz, orders, *, wavelet: str = "cmor1.5-1.0", trim: float = 0.1,
                           n_freqs: int = 64, keep=None) -> np.ndarray:
    """The wavelet spectrum on an order axis, the counterpart of :func:`order_spectrum`.

    The normalised CWT amplitude (:func:`cwt_amplitude`, so a steady tone of amplitude A
    reads about A) is computed on ``n_freqs`` log-spaced frequencies covering every order
    at every speed, read at ``order * rotation_hz(t)`` at every time (interpolated in log
    frequency) and averaged over the record.

    Parameters
    ----------
    x : array_like
        The signal.
    fs : float
        Sample rate [Hz].
    rotation_hz : float or array_like
        Running speed [Hz] at each sample.
    orders : array_like
        Orders [-] at which to read the spectrum.
    wavelet : str, keyword-only
        PyWavelets continuous wavelet.
    trim : float, keyword-only
        Share of the record dropped at each end, in [0, 0.5) (ignored when ``keep`` is given).
    n_freqs : int, keyword-only
        Size of the log-frequency grid of the CWT.
    keep : array_like of bool, optional, keyword-only
        The samples averaged (the CWT sees the whole record).

    Returns
    -------
    ndarray
        Amplitude at each order (signal unit).

    Raises
    ------
    ValueError
        If the signal or ``fs`` is invalid, the running speed or an order is not finite or not
        positive, ``trim`` lies outside [0, 0.5), ``keep`` is empty or not of the signal's shape,
        or the highest order at the highest speed reaches fs/2.

    References
    ----------
    The wavelet comparison of Secs. 3.1.1 and 3.1.3 (Figs. 4a, b and 5a, b) of the paper.

    Examples
    --------
    >>> t = np.arange(6000) / 200.0
    >>> phi = 2 * np.pi * (5.0 * t + 0.25 * t ** 2)  # running speed 5 -> 20 Hz
    >>> w = wavelet_order_spectrum(np.cos(phi) + 0.3 * np.cos(2 * phi), 200.0, 5.0 + 0.5 * t, [1.0, 2.0])
    >>> [round(float(v), 1) for v in w]
    [1.0, 0.3]
    """
    x = _signal(x)
    fs = _rate(fs)
    rot = np.broadcast_to(finite("rotation_hz", rotation_hz), x.shape)
    orders = np.atleast_1d(finite("orders", orders))
    if np.any(rot <= 0):
        raise ValueError("the rotation frequency must be positive")
    if np.any(orders <= 0):
        raise ValueError("orders must be positive")
    if keep is None:
        if not 0 <= trim < 0.5:
            raise ValueError(f"trim must lie in [0, 0.5), got {trim!r}")
        k = int(trim * x.size)
        keep = np.zeros(x.size, dtype=bool)
        keep[k:x.size - k] = True
    keep = np.asarray(keep, dtype=bool)
    if keep.shape != x.shape or not keep.any():
        raise ValueError("keep must be a non-empty mask of the signal's shape")
    f_lo, f_hi = orders.min() * rot[keep].min(), orders.max() * rot[keep].max()
    if f_hi >= fs / 2:
        raise ValueError(f"the highest order at the highest speed ({f_hi:g} Hz) must lie below fs/2 = {fs / 2:g}")
    freqs = np.geomspace(f_lo, f_hi, n_freqs) if f_hi > f_lo else np.array([f_lo, f_lo * 1.0001])
    amp = cwt_amplitude(x, fs, freqs, wavelet=wavelet)[:, keep]
    return read_at(amp, freqs, orders[:, None] * rot[keep][None, :]).mean(axis=1)


def order_track(x, fs: float, rotation_angle, order: float, bandwidth: float) -> np.ndarray:
    """Amplitude of the ``order``-th multiple of the running speed in ``x`` by complex demodulation.

    ``x`` is multiplied by ``exp(-j order Phi(t))`` and low-passed with a zero-phase
    4th-order Butterworth filter; twice the modulus is the amplitude of the component
    ``A(t) cos(order Phi + psi(t))``. The filter must be narrower than the spacing of the
    orders to be separated (half an order times the lowest running speed) and wider than
    the rate at which the amplitude changes: a fast run-up through a sharp resonance cannot
    satisfy both. Written by hand (the demodulation is a one-liner around scipy's filter);
    it is the cross-check of the HHMS order spectrum, not the paper's method.

    Parameters
    ----------
    x : array_like
        The signal.
    fs : float
        Sample rate [Hz].
    rotation_angle : array_like
        Rotation angle Phi [rad] at each sample.
    order : float
        The order to track [-], positive.
    bandwidth : float
        Cut-off of the low-pass [Hz], in (0, fs/2).

    Returns
    -------
    ndarray
        Amplitude of the order at each sample (signal unit).

    Raises
    ------
    ValueError
        If the signal or ``fs`` is invalid, ``rotation_angle`` is not finite or not of the
        signal's shape, ``order`` is not positive, or ``bandwidth`` lies outside (0, fs/2).

    Examples
    --------
    >>> t = np.arange(4000) / 100.0
    >>> phi = 2 * np.pi * 3.0 * t
    >>> a = order_track(np.cos(phi) + 0.2 * np.cos(2 * phi), 100.0, phi, 2.0, 0.5)
    >>> round(float(np.median(a)), 3)
    0.2
    """
    x = _signal(x)
    fs = _rate(fs)
    phi = finite("rotation_angle", rotation_angle)
    if phi.shape != x.shape:
        raise ValueError(f"rotation_angle must have the signal's shape {x.shape}, got {phi.shape}")
    if not order > 0:
        raise ValueError(f"order must be positive, got {order!r}")
    if not 0 < bandwidth < fs / 2:
        raise ValueError(f"bandwidth must lie in (0, fs/2), got {bandwidth!r}")
    sos = ss.butter(4, bandwidth, fs=fs, output="sos")
    d = x * np.exp(-1j * order * phi)
    return 2 * np.abs(ss.sosfiltfilt(sos, d.real) + 1j * ss.sosfiltfilt(sos, d.imag))
