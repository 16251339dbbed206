"""Tests of mechrepro.hht on signals with known answers."""

import numpy as np
import pytest
from mechrepro import hht

FS = 1000.0


def two_tones(seconds=8.0):
    t = np.arange(int(seconds * FS)) / FS
    return t, 1.0 * np.sin(2 * np.pi * 10.0 * t) + 0.5 * np.sin(2 * np.pi * 37.0 * t + 0.4)


def test_emd_separates_two_tones_and_reconstructs_the_signal():
    _, x = two_tones()
    imfs, residue = hht.emd(x, FS)
    assert np.allclose(imfs.sum(axis=0) + residue, x)  # EMD is complete
    hs = hht.instantaneous(imfs[:2], FS, trim=500)
    med = np.median(hs.frequency, axis=1)
    assert med[0] == pytest.approx(37.0, abs=0.5) and med[1] == pytest.approx(10.0, abs=0.5)


def test_marginal_spectrum_peaks_at_the_true_frequencies_and_amplitudes():
    _, x = two_tones()
    imfs, _ = hht.emd(x, FS)
    hs = hht.instantaneous(imfs, FS, trim=500)
    centres, h = hht.marginal_spectrum(hs, np.arange(-0.5, 60.6, 1.0))  # 1 Hz bins centred on whole hertz
    k10, k37 = np.argmin(abs(centres - 10.0)), np.argmin(abs(centres - 37.0))
    assert np.argmax(h) == k10 and np.argmax(np.where(centres > 20, h, 0)) == k37
    # the two peaks carry the tones' amplitudes (with the neighbouring bins, where EMD mode mixing spreads a little)
    assert h[k10 - 1:k10 + 2].sum() == pytest.approx(1.0, rel=0.05)
    assert h[k37 - 1:k37 + 2].sum() == pytest.approx(0.5, rel=0.08)


def test_instantaneous_frequency_of_a_single_tone_and_a_chirp():
    t = np.arange(int(4 * FS)) / FS
    tone = 2.0 * np.cos(2 * np.pi * 25.0 * t)
    hs = hht.instantaneous(tone, FS, trim=200)
    assert np.allclose(hs.frequency, 25.0, atol=0.05) and np.allclose(hs.amplitude, 2.0, rtol=1e-2)
    f0, f1 = 5.0, 25.0  # linear chirp: f(t) = f0 + (f1 - f0) t / T
    chirp = np.cos(2 * np.pi * (f0 * t + (f1 - f0) / (2 * t[-1]) * t ** 2))
    hc = hht.instantaneous(chirp, FS, trim=400)
    truth = f0 + (f1 - f0) * hc.t / t[-1]
    assert np.max(np.abs(hc.frequency[0] - truth)) < 0.3
    centres, h = hht.marginal_spectrum(hc, np.arange(0.0, 40.0, 2.0))
    inside = (centres > 8) & (centres < 22)
    assert h[~inside & ((centres < 5) | (centres > 26))].sum() < 0.02  # nothing outside the sweep
    assert np.ptp(h[inside]) < 0.3 * h[inside].mean()  # a linear sweep spends equal time in each band


def test_wavelet_spectrum_reads_tone_amplitudes():
    _, x = two_tones()
    freqs = np.array([10.0, 20.0, 37.0])
    w = hht.wavelet_spectrum(x, FS, freqs)
    assert w[0] == pytest.approx(1.0, rel=0.05) and w[2] == pytest.approx(0.5, rel=0.1) and w[1] < 0.2


@pytest.mark.parametrize("call, message", [
    (lambda: hht.emd(np.ones(5), FS), "at least 16"),
    (lambda: hht.instantaneous(np.ones(100), FS, trim=60), "trim"),
    (lambda: hht.wavelet_spectrum(np.ones(100), FS, [600.0]), "fs/2"),
])
def test_bad_input(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_order_spectrum_divides_by_the_running_speed():
    """At a constant 10 Hz running speed, tones at 10 and 37 Hz sit at orders 1 and 3.7."""
    _, x = two_tones()
    imfs, _ = hht.emd(x, FS)
    hs = hht.instantaneous(imfs, FS, trim=500)
    centres, h = hht.order_spectrum(hs, 10.0, np.arange(0.05, 4.5, 0.1))
    near = lambda order: h[np.abs(centres - order) < 0.15].sum()  # noqa: E731
    assert near(1.0) == pytest.approx(1.0, rel=0.05) and near(3.7) == pytest.approx(0.5, rel=0.1)
    with pytest.raises(ValueError, match="rotation frequency"):
        hht.order_spectrum(hs, 0.0, np.arange(0.05, 4.5, 0.1))


def test_order_track_reads_each_order_of_a_run_up():
    """A run-up 2 -> 20 Hz carrying 1.0 at order 1 and 0.2 at order 2: each is recovered, the other is rejected."""
    t = np.arange(int(10 * FS)) / FS
    phi = 2 * np.pi * (2.0 * t + 0.9 * t ** 2)
    x = np.cos(phi) + 0.2 * np.cos(2 * phi + 0.3)
    inner = slice(3000, -3000)  # away from the filter's end transients
    a1 = hht.order_track(x, FS, phi, 1.0, 1.0)
    a2 = hht.order_track(x, FS, phi, 2.0, 1.0)
    a3 = hht.order_track(x, FS, phi, 3.0, 1.0)
    assert np.allclose(a1[inner], 1.0, atol=0.01) and np.allclose(a2[inner], 0.2, atol=0.01)
    assert a3[inner].max() < 0.01
    with pytest.raises(ValueError, match="rotation_angle"):
        hht.order_track(x, FS, phi[:-1], 1.0, 0.5)


def test_wavelet_order_spectrum_reads_order_amplitudes_of_a_run_up():
    t = np.arange(int(10 * FS)) / FS
    f_rot = 5.0 + 1.0 * t
    phi = 2 * np.pi * (5.0 * t + 0.5 * t ** 2)
    x = np.cos(phi) + 0.3 * np.cos(2 * phi)
    w = hht.wavelet_order_spectrum(x, FS, f_rot, [0.5, 1.0, 1.5, 2.0])
    assert w[1] == pytest.approx(1.0, rel=0.05) and w[3] == pytest.approx(0.3, rel=0.1)
    assert w[0] < 0.1 and w[2] < 0.2


def test_hhms_of_a_run_up_reads_each_order_on_the_order_axis_and_smears_it_on_the_frequency_axis():
    """The whole chain of Eqs. (7)-(11): a 2 -> 10 Hz run-up carrying 1.0 at order 1 and 0.5 at order 3."""
    t = np.arange(int(20 * FS)) / FS
    f_rot = 2.0 + 0.4 * t
    phi = 2 * np.pi * (2.0 * t + 0.2 * t ** 2)
    x = np.cos(phi) + 0.5 * np.cos(3 * phi)
    keep = (t > 1.0) & (t < 19.0)  # away from the Hilbert transform's end effects
    orders = hht.hhms(x, FS, np.arange(0.25, 3.6, 0.5), rotation_hz=f_rot, keep=keep)
    assert orders.axis == "order" and orders.n_imf >= 2
    assert orders.band(0.9, 1.1) == pytest.approx(1.0, rel=0.05) and orders.band(2.9, 3.1) == pytest.approx(0.5, rel=0.1)
    freqs = hht.hhms(x, FS, np.arange(0.0, 32.0, 1.0), keep=keep)  # the same record on a frequency axis
    assert freqs.axis == "frequency" and freqs.amplitude.max() < 0.2  # each tone spreads over the band it sweeps


def test_read_at_interpolates_in_log_frequency():
    grid = np.geomspace(1.0, 8.0, 4)  # 1, 2, 4, 8
    amp = np.log2(grid)[:, None] * np.ones((1, 3))  # amplitude = log2(f)
    out = hht.read_at(amp, grid, [[1.0, 3.0, 8.0]])
    assert np.allclose(out, np.log2([1.0, 3.0, 8.0]))  # exact for a quantity linear in log f


def test_read_at_refuses_what_it_cannot_read():
    grid = np.geomspace(1.0, 4.0, 3)
    amp = np.ones((3, 2))
    with pytest.raises(ValueError, match="targets"):
        hht.read_at(amp, grid, [[0.0, 1.0]])  # 0 Hz has no place on a log grid
    with pytest.raises(ValueError, match="geometric"):
        hht.read_at(amp, np.array([1.0, 2.0, 5.0]), [[2.0, 2.0]])
    with pytest.raises(ValueError, match="one row per frequency"):
        hht.read_at(np.ones((2, 2)), grid, [[2.0, 2.0]])
