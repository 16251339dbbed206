"""Spectral analysis of vibration signals in physical units.

- :func:`amplitude_spectrum`: single-sided amplitude spectrum (the peak
  amplitude of each sinusoid, in the signal's unit) with the window's
  amplitude correction (its coherent gain), so a bin-centred tone of
  amplitude A reads A whatever the window; :func:`largest_peak` in a band.
- :func:`spectrogram`: short-time amplitude spectra (scipy.signal.ShortTimeFFT)
  in the same units, as a :class:`Spectrogram` with the band level per frame
  and the "time presence" of a band: the fraction of frames in which it
  exceeds a threshold, the "present in about 62 % of the time" of
  gear-vibration papers (SV-JME 64 (2018) 10, Sec. 3.2).
- :func:`identify_harmonics`: which multiple of a fundamental each spectral
  peak is.
- :func:`frequency_resolution`, :func:`required_sample_rate`: what a record
  length and an analysis band imply.

The sample rate is ``fs`` [Hz] everywhere (scipy.signal's name). Windows and
FFTs come from scipy (scipy.signal.get_window, scipy.fft,
scipy.signal.ShortTimeFFT); only the amplitude bookkeeping is written here.
Inputs are checked with :mod:`mechrepro.validation`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import fft as sfft
from scipy import signal as ss

from ..validation import finite, positive

__all__ = ["Spectrogram", "amplitude_spectrum", "band_amplitude", "frequency_resolution", "identify_harmonics",
           "largest_peak", "required_sample_rate", "spectrogram", "time_presence"]


def _samples(x) -> np.ndarray:
    x = np.asarray(x, dtype=float)
    if x.ndim != 1 or x.size < 2:
        raise ValueError(f"the signal must be one-dimensional with at least two samples, got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ValueError("the signal contains NaN or infinite samples")
    return x


def _fs(fs) -> float:
    return float(positive("the sample rate fs", fs))


def frequency_resolution(record_length: float) -> float:
    """Bin spacing of the DFT of a record.

    Parameters
    ----------
    record_length : float
        Length of the record ``T`` [s].

    Returns
    -------
    float
        ``1 / T`` [Hz].

    Raises
    ------
    ValueError
        Unless the record length is positive and finite.

    Examples
    --------
    >>> frequency_resolution(0.5)
    2.0
    """
    return 1.0 / float(positive("the record length", record_length))


def required_sample_rate(max_frequency: float) -> float:
    """Smallest sample rate that represents a frequency (Nyquist).

    Parameters
    ----------
    max_frequency : float
        Highest frequency to analyse [Hz].

    Returns
    -------
    float
        Twice it [Hz].

    Raises
    ------
    ValueError
        Unless the frequency is positive and finite.

    Examples
    --------
    >>> required_sample_rate(3000.0)
    6000.0
    """
    return 2.0 * float(positive("the frequency", max_frequency))


def amplitude_spectrum(x, fs: float, *, window: str = "hann", detrend: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Single-sided amplitude spectrum.

    Parameters
    ----------
    x : array_like
        Samples (any unit, e.g. g or m/s^2).
    fs : float
        Sample rate [Hz].
    window : str
        A scipy window name (``"hann"``, ``"flattop"``, ``"boxcar"``...).
        Flat-top reads the amplitude of an off-bin tone within 0.1 %.
    detrend : bool
        Remove the mean first.

    Returns
    -------
    f, amplitude : numpy.ndarray
        Frequencies [Hz] (0 to fs/2 in steps of fs/N) and the peak amplitude
        of the sinusoid at each (unit of ``x``): ``2 |X_k| / sum(w)``, the DC
        and Nyquist bins not doubled.

    Raises
    ------
    ValueError
        For a signal that is not 1-D with at least two finite samples, or a sample rate that is not positive
        and finite.

    References
    ----------
    Eq. (2) of the gear paper (the DFT), evaluated by the FFT.

    Examples
    --------
    >>> t = np.arange(5120) / 25600.0
    >>> f, a = amplitude_spectrum(0.3 * np.sin(2 * np.pi * 1000.0 * t), 25600.0)
    >>> float(f[np.argmax(a)]), round(float(a.max()), 9)
    (1000.0, 0.3)
    """
    x = _samples(x)
    fs = _fs(fs)
    if detrend:
        x = x - x.mean()
    w = ss.get_window(window, x.size, fftbins=True)
    spec = np.abs(sfft.rfft(x * w)) / w.sum()
    spec[1:] *= 2.0
    if x.size % 2 == 0:
        spec[-1] /= 2.0
    return sfft.rfftfreq(x.size, 1.0 / fs), spec


def largest_peak(x, fs: float, *, band: tuple[float, float], window: str = "hann") -> tuple[float, float]:
    """The largest line of the amplitude spectrum inside a frequency band.

    Parameters
    ----------
    x : array_like
        Samples.
    fs : float
        Sample rate [Hz].
    band : (float, float)
        Open band ``(f_low, f_high)`` searched [Hz].
    window : str
        Window of :func:`amplitude_spectrum`.

    Returns
    -------
    amplitude, frequency : float
        Its amplitude (unit of ``x``) and frequency [Hz].

    Raises
    ------
    ValueError
        For a band that is not ``0 <= low < high`` or holds no frequency bin, and for a bad signal or sample
        rate (see :func:`amplitude_spectrum`).

    Examples
    --------
    >>> t = np.arange(5120) / 25600.0
    >>> x = np.sin(2 * np.pi * 100.0 * t) + 0.5 * np.sin(2 * np.pi * 880.0 * t)
    >>> [round(v, 6) for v in largest_peak(x, 25600.0, band=(500.0, 5000.0))]
    [0.5, 880.0]
    """
    lo, hi = (float(v) for v in finite("band", band))
    if not 0 <= lo < hi:
        raise ValueError(f"the band must be (low, high) with 0 <= low < high, got {band!r}")
    f, a = amplitude_spectrum(x, fs, window=window)
    inside = np.flatnonzero((f > lo) & (f < hi))
    if inside.size == 0:
        raise ValueError(f"no frequency bin inside the band {band!r} Hz")
    k = inside[np.argmax(a[inside])]
    return float(a[k]), float(f[k])


def band_amplitude(f, amp, centre_hz: float, half_width_hz: float) -> np.ndarray:
    """Largest amplitude within ``centre ± half_width`` along the frequency axis (per frame if 2-D).

    Parameters
    ----------
    f : array_like
        Frequencies [Hz], the first axis of ``amp``.
    amp : array_like
        Amplitudes (frequencies, or frequencies x frames).
    centre_hz, half_width_hz : float
        The band [Hz].

    Returns
    -------
    numpy.ndarray
        The band's level (one per frame for a spectrogram).

    Raises
    ------
    ValueError
        When no frequency bin lies within the band.

    Examples
    --------
    >>> float(band_amplitude([0.0, 5.0, 10.0], [1.0, 3.0, 2.0], 8.0, 3.0))
    3.0
    """
    band = np.abs(np.asarray(f, dtype=float) - float(centre_hz)) <= float(half_width_hz)
    if not band.any():
        raise ValueError(f"no frequency bin within {half_width_hz} Hz of {centre_hz} Hz")
    return np.asarray(amp, dtype=float)[band].max(axis=0)


@dataclass(frozen=True)
class Spectrogram:
    """Short-time amplitude spectra (:func:`spectrogram`).

    Parameters
    ----------
    t : numpy.ndarray
        Frame centre times [s].
    f : numpy.ndarray
        Frequencies [Hz].
    amplitude : numpy.ndarray
        Amplitudes, frequencies x frames (unit of the signal).
    """

    t: np.ndarray
    f: np.ndarray
    amplitude: np.ndarray

    def band_amplitude(self, centre_hz: float, half_width_hz: float) -> np.ndarray:
        """Level of the band ``centre ± half_width`` [Hz] in each frame (see :func:`band_amplitude`).

        Parameters
        ----------
        centre_hz, half_width_hz : float
            The band [Hz].

        Returns
        -------
        numpy.ndarray
            The largest amplitude inside the band, one per frame (unit of the signal).

        Raises
        ------
        ValueError
            When no frequency bin lies within the band.
        """
        return band_amplitude(self.f, self.amplitude, centre_hz, half_width_hz)

    def time_presence(self, centre_hz: float, half_width_hz: float, threshold: float) -> float:
        """Fraction of frames in which the band ``centre ± half_width`` [Hz] exceeds ``threshold``.

        Parameters
        ----------
        centre_hz, half_width_hz : float
            The band [Hz].
        threshold : float
            Level above which the band counts as present (unit of the amplitudes).

        Returns
        -------
        float
            The share of frames [-] (see :func:`time_presence`).

        Raises
        ------
        ValueError
            When no frequency bin lies within the band, or the threshold is not finite.

        Examples
        --------
        >>> s = Spectrogram(np.arange(2.0), np.array([0.0, 10.0]), np.array([[0.0, 0.0], [2.0, 0.0]]))
        >>> s.time_presence(10.0, 1.0, 1.0)
        0.5
        """
        return time_presence(self, centre_hz, half_width_hz, threshold)


def spectrogram(x, fs: float, segment: float, *, overlap: float = 0.5, window: str = "hann") -> Spectrogram:
    """Short-time amplitude spectra.

    Parameters
    ----------
    x : array_like
        Samples.
    fs : float
        Sample rate [Hz].
    segment : float
        Window length [s].
    overlap : float
        Fraction of a window shared by consecutive frames, in [0, 1).
    window : str
        A scipy window name.

    Returns
    -------
    Spectrogram
        Frame times [s], frequencies [Hz] and amplitudes (unit of ``x``,
        amplitude-corrected as in :func:`amplitude_spectrum`). Only frames that
        lie entirely inside the record are kept.

    Raises
    ------
    ValueError
        For a bad signal or sample rate, a segment that holds fewer than 2 samples or more than the record, or
        an overlap outside [0, 1).

    References
    ----------
    Eq. (3) of the gear paper (the STFT), by scipy.signal.ShortTimeFFT.

    Examples
    --------
    >>> t = np.arange(25600) / 25600.0
    >>> s = spectrogram(0.5 * np.sin(2 * np.pi * 1000.0 * t), 25600.0, 0.02)
    >>> bool(np.allclose(s.band_amplitude(1000.0, 1.0), 0.5))
    True
    """
    x = _samples(x)
    fs = _fs(fs)
    n = int(round(float(positive("the segment", segment)) * fs))
    if not 2 <= n <= x.size:
        raise ValueError(f"the segment ({segment!r} s) must hold 2 to {x.size} samples")
    if not 0 <= overlap < 1:
        raise ValueError(f"overlap must lie in [0, 1), got {overlap!r}")
    hop = max(1, int(round(n * (1 - overlap))))
    w = ss.get_window(window, n, fftbins=True)
    stft = ss.ShortTimeFFT(w, hop=hop, fs=fs, scale_to=None, fft_mode="onesided")
    z = stft.stft(x - x.mean())
    lo, hi = stft.lower_border_end[1], stft.upper_border_begin(x.size)[1]
    amp = np.abs(z[:, lo:hi]) / w.sum()
    amp[1:] *= 2.0
    if n % 2 == 0:
        amp[-1] /= 2.0
    return Spectrogram(stft.t(x.size)[lo:hi], stft.f, amp)


def identify_harmonics(peaks_hz, fundamental_hz: float, tolerance_hz: float) -> list[int | None]:
    """For each peak frequency, the order k of the harmonic ``k f`` it is within ``tolerance_hz`` of.

    Parameters
    ----------
    peaks_hz : array_like
        Peak frequencies [Hz].
    fundamental_hz : float
        The fundamental [Hz].
    tolerance_hz : float
        How far a peak may lie from ``k f`` [Hz].

    Returns
    -------
    list of int or None
        The order of each peak, or None when it is no harmonic.

    Raises
    ------
    ValueError
        Unless the fundamental is positive and the tolerance and the peaks are finite.

    Examples
    --------
    >>> identify_harmonics([200.0, 1000.0, 1330.0], 200.4, 2.5)
    [1, 5, None]
    """
    f = float(positive("the fundamental", fundamental_hz))
    tol = float(finite("the tolerance", tolerance_hz))
    out = []
    for p in np.atleast_1d(finite("peak frequencies", peaks_hz)):
        k = int(round(p / f))
        out.append(k if k >= 1 and abs(p - k * f) <= tol else None)
    return out


def time_presence(spec: Spectrogram, centre_hz: float, half_width_hz: float, threshold: float) -> float:
    """Fraction of spectrogram frames in which a band exceeds a threshold.

    Parameters
    ----------
    spec : Spectrogram
        The short-time spectra.
    centre_hz, half_width_hz : float
        The band [Hz].
    threshold : float
        Level (unit of the amplitudes) above which the band counts as present.

    Returns
    -------
    float
        The share of frames [-].

    Raises
    ------
    ValueError
        When no frequency bin lies within the band, the amplitudes do not have one column per frame time, or
        the threshold is not finite.

    Examples
    --------
    >>> s = Spectrogram(np.arange(4.0), np.array([0.0, 10.0]), np.array([[0.0] * 4, [1.0, 0.0, 1.0, 1.0]]))
    >>> time_presence(s, 10.0, 1.0, 0.5)
    0.75
    """
    per_frame = band_amplitude(spec.f, spec.amplitude, centre_hz, half_width_hz)
    if per_frame.size != np.asarray(spec.t).size:
        raise ValueError("the amplitudes must have one column per frame time")
    return float(np.mean(per_frame > float(finite("threshold", threshold))))
