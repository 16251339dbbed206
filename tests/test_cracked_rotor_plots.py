"""Figures of paper 03: every panel drawn, axes labelled with units, wrong inputs refused."""

import math

import matplotlib

matplotlib.use("Agg")

import pytest
from mechrepro import cracked_rotor as cr
from mechrepro import cracked_rotor_plots as crp
from mechrepro import rotor as rt


@pytest.fixture(scope="module")
def cases():
    return cr.detection_cases(rotor=rt.Rotor(), omega_end=2.2, analysis=cr.SpectrumAnalysis(samples_per_rev=24))


def test_spectra_figure_has_four_labelled_panels(cases):
    fig = crp.spectra_figure(cases, 0.01)
    titles = [ax.get_title() for ax in fig.axes]
    assert titles == ["wavelet, healthy", "wavelet, cracked", "HHMS, healthy", "HHMS, cracked"]
    assert {ax.get_xlabel() for ax in fig.axes[2:]} == {"order [-]"}
    assert "[δ]" in fig.axes[0].get_ylabel()
    with pytest.raises(ValueError, match="lam = 0.5"):
        crp.spectra_figure(cases, 0.5)


def test_rate_and_bearing_figures_scale_the_envelope():
    rec = cr.opening_record(rt.Rotor(), rt.RunUp.to_speed(0.1, 1.5))
    fig = crp.rate_figure([rec, rec], [0.1, 0.1], scale=2.0)
    assert len(fig.axes) == 2 and fig.axes[0].get_title() == "(a) λ = 0.1"
    assert fig.axes[0].lines[0].get_ydata().max() == pytest.approx(2.0 * rec.envelope.max())
    with pytest.raises(ValueError, match="2 records for 1 rates"):
        crp.rate_figure([rec, rec], [0.1])
    fig = crp.bearing_figure({0.1: rec, 0.2: rec}, r"$\beta^{(0)}$", scale=3.0, mark=None)
    assert [t.get_text() for t in fig.axes[0].get_legend().get_texts()] == [r"$\beta^{(0)}$ = 0.1",
                                                                          r"$\beta^{(0)}$ = 0.2"]
    assert fig.axes[0].lines[0].get_ydata().max() == pytest.approx(3.0 * rec.envelope.max())


def test_crack_stiffness_figure_shows_the_extracted_branch_only_where_the_crack_closes():
    alpha = math.pi / 6
    fig = crp.crack_stiffness_figure(alpha)
    repaired, extracted = fig.axes[0].lines
    x = extracted.get_xdata()
    assert x.min() >= math.degrees(math.pi / 2 - alpha) - 1e-9 and x.max() < math.degrees(math.pi / 2 + alpha)
    assert repaired.get_ydata().max() == pytest.approx(1.0)  # the closed crack is the healthy shaft
