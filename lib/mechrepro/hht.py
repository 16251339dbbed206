"""Hilbert-Huang transform: EMD, Hilbert spectrum, marginal spectrum; and a wavelet spectrum.

The method of the cracked-rotor paper of SV-JME 64 (2018) 10 (Sec. 2):

- empirical mode decomposition into intrinsic mode functions (IMFs), with
  PyEMD's ``EMD`` (Huang et al., Proc. R. Soc. Lond. A 454 (1998) 903-995);
- the Hilbert transform of each IMF (Eq. 7), its analytic signal
  ``z = c + j y = a e^{j theta}`` (Eq. 8), instantaneous amplitude ``a_i(t)``
  and frequency ``f_i(t) = (d theta_i / dt) / 2 pi`` (Eq. 9), with
  :func:`scipy.signal.hilbert`;
- the Hilbert spectrum ``H(f, t)``: the amplitudes placed on a time-frequency
  grid (Eq. 10);
- the marginal spectrum ``h(f) = integral of H(f, t) dt`` (Eq. 11), here also
  divided by the record length (``normalize="time"``) so that a steady tone
  of amplitude A reads A in its frequency bin;
- for comparison, a wavelet spectrum: the modulus of the continuous wavelet
  transform (PyWavelets, complex Morlet) integrated over time, scaled so
  that a steady tone of amplitude A reads about A at its frequency.

Only the bookkeeping (binning, normalisation) is written here; EMD, the
Hilbert transform and the CWT come from PyEMD, SciPy and PyWavelets.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import signal as ss


def _signal(x):
    x = np.asarray(x, dtype=float)
    if x.ndim != 1 or x.size < 16 or not np.all(np.isfinite(x)):
        raise ValueError("the signal must be one-dimensional, finite, with at least 16 samples")
    return x


def _rate(fs):
    fs = float(fs)
    if not (np.isfinite(fs) and fs > 0):
        raise ValueError(f"the sample rate must be positive, got {fs!r}")
    return fs


def emd(x, fs: float, max_imf: int = -1) -> tuple[np.ndarray, np.ndarray]:
    """IMFs (rows) and residue of ``x`` sampled at ``fs`` [Hz], by PyEMD's EMD (deterministic)."""
    from PyEMD import EMD

    x = _signal(x)
    t = np.arange(x.size) / _rate(fs)
    decomposer = EMD()
    decomposer.emd(x, t, max_imf=max_imf)
    imfs, residue = decomposer.get_imfs_and_residue()
    return np.atleast_2d(imfs), residue


@dataclass(frozen=True)
class HilbertSpectrum:
    """Instantaneous amplitude and frequency [Hz] of each IMF (rows), at the sample times [s]."""

    t: np.ndarray
    amplitude: np.ndarray
    frequency: np.ndarray


def instantaneous(imfs, fs: float, trim: int = 0) -> HilbertSpectrum:
    """Analytic signal of each IMF (Eqs. 7-9): amplitude ``|z|`` and frequency
    ``d(unwrapped phase)/dt / 2 pi`` [Hz]. ``trim`` samples are dropped at each
    end, where the Hilbert transform of a finite record is unreliable."""
    c = np.atleast_2d(np.asarray(imfs, dtype=float))
    fs = _rate(fs)
    z = ss.hilbert(c, axis=1)
    amp = np.abs(z)
    phase = np.unwrap(np.angle(z), axis=1)
    freq = np.gradient(phase, 1.0 / fs, axis=1) / (2 * np.pi)
    t = np.arange(c.shape[1]) / fs
    if trim:
        if not 0 <= 2 * trim < c.shape[1]:
            raise ValueError("trim removes the whole record")
        sl = slice(trim, c.shape[1] - trim)
        t, amp, freq = t[sl], amp[:, sl], freq[:, sl]
    return HilbertSpectrum(t, amp, freq)


def hilbert_spectrum(hs: HilbertSpectrum, freq_edges) -> np.ndarray:
    """Eq. (10) on a grid: the summed IMF amplitudes in each frequency bin at each time,
    shape (bins, times). Negative or out-of-range instantaneous frequencies are left out."""
    edges = np.asarray(freq_edges, dtype=float)
    if edges.ndim != 1 or edges.size < 2 or np.any(np.diff(edges) <= 0):
        raise ValueError("freq_edges must increase strictly")
    out = np.zeros((edges.size - 1, hs.t.size))
    idx = np.searchsorted(edges, hs.frequency, side="right") - 1
    valid = (idx >= 0) & (idx < edges.size - 1)
    cols = np.broadcast_to(np.arange(hs.t.size), idx.shape)
    np.add.at(out, (idx[valid], cols[valid]), hs.amplitude[valid])
    return out


def marginal_spectrum(hs: HilbertSpectrum, freq_edges, normalize: str = "time") -> tuple[np.ndarray, np.ndarray]:
    """Eq. (11): the Hilbert spectrum integrated over time, on the bins ``freq_edges`` [Hz].

    ``normalize="time"`` divides by the record length, so a steady tone of
    amplitude A puts A into its bin; ``"none"`` returns the integral itself
    (amplitude times seconds). Returns the bin centres and the spectrum.
    """
    if normalize not in ("time", "none"):
        raise ValueError("normalize must be 'time' or 'none'")
    h = hilbert_spectrum(hs, freq_edges)
    dt = hs.t[1] - hs.t[0] if hs.t.size > 1 else 1.0
    spectrum = h.sum(axis=1) * dt
    if normalize == "time":
        spectrum = spectrum / (hs.t.size * dt)
    edges = np.asarray(freq_edges, dtype=float)
    return (edges[:-1] + edges[1:]) / 2, spectrum


def wavelet_spectrum(x, fs: float, freqs, wavelet: str = "cmor1.5-1.0", trim: float = 0.1) -> np.ndarray:
    """Time-integrated modulus of the continuous wavelet transform at ``freqs`` [Hz],
    normalised by the response to a unit tone at each frequency (a steady tone of
    amplitude A reads about A). ``trim`` is the share of the record dropped at
    each end (edge effects)."""
    import pywt

    x = _signal(x)
    fs = _rate(fs)
    freqs = np.asarray(freqs, dtype=float)
    if np.any(freqs <= 0) or np.any(freqs >= fs / 2):
        raise ValueError("wavelet frequencies must lie in (0, fs/2)")
    if not 0 <= trim < 0.5:
        raise ValueError("trim must lie in [0, 0.5)")
    scales = pywt.central_frequency(wavelet) * fs / freqs
    coef, _ = pywt.cwt(x, scales, wavelet, sampling_period=1.0 / fs)
    n = x.size
    k = int(trim * n)
    t = np.arange(n) / fs
    gain = np.empty(freqs.size)
    for i, (f, s) in enumerate(zip(freqs, scales, strict=True)):
        unit, _ = pywt.cwt(np.cos(2 * np.pi * f * t), [s], wavelet, sampling_period=1.0 / fs)
        gain[i] = np.abs(unit[0, k:n - k]).mean()
    return np.abs(coef[:, k:n - k]).mean(axis=1) / gain


def order_spectrum(hs: HilbertSpectrum, rotation_hz, order_edges, normalize: str = "time") -> tuple[np.ndarray, np.ndarray]:
    """Marginal spectrum over orders: each instantaneous frequency divided by the
    rotation frequency at that time (``rotation_hz``, an array on ``hs.t`` or a
    constant) before integrating over time (Eq. 11 in the order domain, for run-ups).
    A component at twice the running speed lands at order 2 whatever the speed."""
    rot = np.broadcast_to(np.asarray(rotation_hz, dtype=float), hs.t.shape)
    if np.any(rot <= 0):
        raise ValueError("the rotation frequency must be positive")
    orders = HilbertSpectrum(hs.t, hs.amplitude, hs.frequency / rot[None, :])
    return marginal_spectrum(orders, order_edges, normalize)


def order_track(x, fs: float, rotation_angle, order: float, bandwidth: float) -> np.ndarray:
    """Amplitude of the ``order``-th multiple of the running speed in ``x`` by complex demodulation.

    ``x`` is multiplied by ``exp(-j order Phi(t))`` (``rotation_angle`` = Phi [rad] at each
    sample) and low-passed with a zero-phase 4th-order Butterworth filter of cut-off
    ``bandwidth`` [Hz]; twice the modulus is the amplitude of the component
    ``A(t) cos(order Phi + psi(t))``. The filter must be narrower than the spacing of the
    orders to be separated (half an order times the lowest running speed) and wider than
    the rate at which the amplitude changes: a fast run-up through a sharp resonance cannot
    satisfy both. Written by hand (the demodulation is a one-liner around scipy's filter);
    it is the cross-check of the HHMS order spectrum, not the paper's method.
    """
    x = _signal(x)
    fs = _rate(fs)
    phi = np.asarray(rotation_angle, dtype=float)
    if phi.shape != x.shape:
        raise ValueError(f"rotation_angle must have the signal's shape {x.shape}, got {phi.shape}")
    if not order > 0:
        raise ValueError(f"order must be positive, got {order!r}")
    if not 0 < bandwidth < fs / 2:
        raise ValueError(f"bandwidth must lie in (0, fs/2), got {bandwidth!r}")
    sos = ss.butter(4, bandwidth, fs=fs, output="sos")
    d = x * np.exp(-1j * order * phi)
    return 2 * np.abs(ss.sosfiltfilt(sos, d.real) + 1j * ss.sosfiltfilt(sos, d.imag))


def wavelet_order_spectrum(x, fs: float, rotation_hz, orders, wavelet: str = "cmor1.5-1.0", trim: float = 0.1,
                           n_freqs: int = 160) -> np.ndarray:
    """The wavelet spectrum on an order axis, the counterpart of :func:`order_spectrum`:
    the CWT modulus (normalised as in :func:`wavelet_spectrum`, so a steady tone of
    amplitude A reads about A) is read at ``order * rotation_hz(t)`` at every time and
    averaged over the record (``trim`` share dropped at each end). ``rotation_hz`` is the
    running speed [Hz] at each sample; the CWT is computed on ``n_freqs`` log-spaced
    frequencies covering every order at every speed and interpolated in log frequency."""
    import pywt

    x = _signal(x)
    fs = _rate(fs)
    rot = np.broadcast_to(np.asarray(rotation_hz, dtype=float), x.shape)
    orders = np.atleast_1d(np.asarray(orders, dtype=float))
    if np.any(rot <= 0):
        raise ValueError("the rotation frequency must be positive")
    if np.any(orders <= 0):
        raise ValueError("orders must be positive")
    if not 0 <= trim < 0.5:
        raise ValueError("trim must lie in [0, 0.5)")
    n = x.size
    k = int(trim * n)
    keep = slice(k, n - k)
    f_lo, f_hi = orders.min() * rot[keep].min(), orders.max() * rot[keep].max()
    if f_hi >= fs / 2:
        raise ValueError("the highest order at the highest speed must lie below fs/2")
    freqs = np.geomspace(f_lo, f_hi, n_freqs)
    scales = pywt.central_frequency(wavelet) * fs / freqs
    coef, _ = pywt.cwt(x, scales, wavelet, sampling_period=1.0 / fs)
    t = np.arange(n) / fs
    gain = np.empty(freqs.size)
    for i, (f, s) in enumerate(zip(freqs, scales, strict=True)):
        unit, _ = pywt.cwt(np.cos(2 * np.pi * f * t), [s], wavelet, sampling_period=1.0 / fs)
        gain[i] = np.abs(unit[0, keep]).mean()
    mod = np.abs(coef[:, keep]) / gain[:, None]
    # fractional index of order * speed in the log-frequency grid, then linear interpolation
    pos = np.log(orders[:, None] * rot[None, keep] / f_lo) / np.log(f_hi / f_lo) * (n_freqs - 1)
    i0 = np.clip(np.floor(pos).astype(int), 0, n_freqs - 2)
    w = np.clip(pos - i0, 0.0, 1.0)
    cols = np.arange(mod.shape[1])[None, :]
    values = (1 - w) * mod[i0, cols] + w * mod[i0 + 1, cols]
    return values.mean(axis=1)
