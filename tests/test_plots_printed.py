"""Tests of mechrepro.book.plots.mark_printed: the paper's printed values drawn from its claims, never typed."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from mechrepro.book.claims import Claims, ClaimsError  # noqa: E402
from mechrepro.book.plots import mark_printed, printed_label  # noqa: E402

ROWS = """id,quantity,published,unit,source,tolerance,basis,expect,note,passage
peak,peak power,3.6,kW,Sec. 3.6 text (Fig. 5),,printed,reproduce,,
speed,peak speed,600,rpm,Sec. 3.6 text (Fig. 5),,printed,reproduce,,
ucl,upper control limit,1.755,mm,Sec. 3.2 text,,printed,reproduce,,
sd,a standard deviation,0.7917,mm,Table 9,,printed,reproduce,,
ratio,a torque ratio,2.7,-,Abstract; Sec. 3.7 text (Fig. 9),,printed,reproduce,,
flag,a statement,true,-,Sec. 4,,printed,reproduce,,
"""


@pytest.fixture
def claims(tmp_path):
    f = tmp_path / "claims.csv"
    f.write_text(ROWS, encoding="utf-8")
    return Claims("demo", f)


@pytest.fixture
def ax():
    fig, ax = plt.subplots()
    yield ax
    plt.close(fig)


def test_a_point_with_a_printed_position_carries_both_printed_precisions(claims, ax):
    (bars,) = mark_printed(ax, claims, "peak", at="speed")
    assert bars.lines[0].get_xydata().tolist() == [[600.0, 3.6]]
    # error bars: the printed intervals, +-0.05 kW and +-0.5 rpm
    segments = [c.get_segments()[0] for c in bars.lines[2]]
    spans = sorted(float(np.ptp(np.asarray(s), axis=0).max()) for s in segments)
    assert spans == pytest.approx([0.1, 1.0])
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["printed (text, Sec. 3.6)"]


def test_several_values_at_numeric_positions_and_a_scale(claims, ax):
    (bars,) = mark_printed(ax, claims, ["peak", "ratio"], at=[1.0, 2.0], scale=1000.0, label="printed")
    assert bars.lines[0].get_xydata().tolist() == [[1.0, 3600.0], [2.0, 2700.0]]
    assert bars.lines[0].get_label() == "printed"  # the marker carries the legend entry


def test_an_offset_places_an_overshoot_above_the_final_value(claims, ax):
    line, band = mark_printed(ax, claims, "peak", scale=4.0 / 100, offset=4.0)  # 3.6 % of a 4 kN step, in kN
    assert line.get_ydata()[0] == pytest.approx(4.144)
    assert (band.get_bbox().y0, band.get_bbox().y1) == pytest.approx((4.142, 4.146))


def test_a_level_without_printed_position_is_a_line_with_its_band(claims, ax):
    line, band = mark_printed(ax, claims, "ucl")
    assert line.get_ydata()[0] == pytest.approx(1.755)
    lo, hi = band.get_bbox().y0, band.get_bbox().y1  # a Rectangle in data units along y
    assert (lo, hi) == pytest.approx((1.7545, 1.7555))
    line, _ = mark_printed(ax, claims, "sd", axis="x", legend=False)
    assert line.get_xdata()[0] == pytest.approx(0.7917)


def test_the_existing_legend_keeps_its_entries(claims, ax):
    ax.plot([0, 1], [0, 1], label="ours")
    ax.legend(loc="upper left", fontsize=8)
    mark_printed(ax, claims, "ucl")
    legend = ax.get_legend()
    assert [t.get_text() for t in legend.get_texts()] == ["ours", "printed (text, Sec. 3.2)"]
    assert legend.get_texts()[0].get_fontsize() == 8


def test_annotations_write_the_printed_text_and_unit(claims, ax):
    artists = mark_printed(ax, claims, ["peak", "ratio"], at=[1.0, 2.0], annotate=True, legend=False)
    assert [a.get_text() for a in artists[1:]] == ["3.6 kW", "2.7"]
    artists = mark_printed(ax, claims, "ucl", annotate=True, legend=False)
    assert artists[-1].get_text() == "1.755 mm"


def test_labels_name_where_the_values_are_printed(claims):
    assert printed_label(claims, "sd") == "printed (Table 9)"
    assert printed_label(claims, "ratio") == "printed (text, Sec. 3.7)"
    assert printed_label(claims, ["sd", "ucl", "sd"]) == "printed (Table 9; text, Sec. 3.2)"


@pytest.mark.parametrize(("kwargs", "match"), [
    (dict(ids="nope"), "no claim with id 'nope'"),
    (dict(ids=[]), "no claim ids"),
    (dict(ids="flag", at=1.0), "'flag' is printed as 'true', not a number"),
    (dict(ids="peak", at="flag"), "position claim 'flag'"),
    (dict(ids="peak", at="nope"), "no claim with id 'nope'"),
    (dict(ids=["peak", "sd"], at=[1.0, 2.0, 3.0]), "3 positions for 2 claims"),
    (dict(ids="peak", at=float("nan")), "positions must be finite"),
    (dict(ids="peak", axis="z"), "axis must be 'x' or 'y'"),
    (dict(ids="peak", scale=0.0), "scale must be a finite non-zero number"),
    (dict(ids="peak", offset=float("inf")), "offset must be a finite number"),
])
def test_bad_input_is_refused_naming_the_problem(claims, ax, kwargs, match):
    with pytest.raises(ValueError, match=match):
        mark_printed(ax, claims, **kwargs)


def test_an_unknown_id_is_a_claims_error(claims, ax):
    with pytest.raises(ClaimsError):
        mark_printed(ax, claims, ["peak", "nope"])


def test_a_legend_outside_the_axes_stays_there(claims, ax):
    ax.plot([0, 1], [0, 1], label="ours")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0))
    mark_printed(ax, claims, "peak", at=0.5)
    ax.figure.canvas.draw()
    box = ax.get_legend().get_window_extent()
    assert box.x0 > ax.get_window_extent().x1


def test_a_new_legend_lists_the_other_labelled_artists_too(claims, ax):
    ax.plot([0, 1], [0, 1], label="model")
    mark_printed(ax, claims, "peak", at=0.5)
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["model", "printed (text, Sec. 3.6)"]


def test_the_step_figure_marks_a_runs_printed_overshoot_and_settling_time_on_a_zoom(tmp_path):
    from types import SimpleNamespace

    from mechrepro import hydraulics as h

    f = tmp_path / "claims.csv"
    f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note,passage\n"
                 "fig8.pipes.overshoot,overshoot,3.87,%,Sec. 5,,printed,reproduce,,\n"
                 "fig8.pipes.settling,settling time,0.33,s,Sec. 5,,printed,reproduce,,\n", encoding="utf-8")
    t = np.linspace(0.0, 1.0, 501)
    ref = np.where(t > 0.2, 4e3, 0.0)
    run = SimpleNamespace(t=t, F_e=ref * (1 - np.exp(-np.clip(t - 0.2, 0, None) / 0.02)), p_A=ref, p_B=0 * t,
                          U_C=ref / 1e3, F_ref=ref)
    scenario = SimpleNamespace(step_time=0.2, disturbance_time=0.8)
    fig = h.scenario_figure({"pipes": run, "hoses": run}, scenario=scenario, claims=Claims("demo", f))
    zoom = fig.axes[0].child_axes[0]
    levels = [line for line in zoom.get_lines() if line.get_label().startswith("printed")]
    assert levels[0].get_ydata()[0] == pytest.approx(4.0 * 1.0387)  # kN: 3.87 % above the 4 kN step
    assert levels[1].get_xdata()[0] == pytest.approx(0.53)  # s: 0.33 s after the step
    texts = [t.get_text() for t in fig.legends[0].get_texts()]
    assert texts[-2:] == ["printed overshoot, pipes", "printed settling time, pipes"]  # none printed for hoses
    plt.close(fig)
    with pytest.raises(ValueError, match="needs the scenario"):
        h.scenario_figure({"pipes": run}, claims=Claims("demo", f))


def test_fig6_of_paper_03_marks_the_printed_maxima_of_panels_a_and_c(tmp_path):
    from mechrepro import cracked_rotor_plots as crp
    from mechrepro.cracked_rotor import OpeningRecord

    f = tmp_path / "claims.csv"
    f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note,passage\n"
                 "fig6.pmax.l0001,largest opening,0.027,-,Fig. 6a; Sec. 3.2.1,,printed,reproduce,,\n"
                 "fig6.pmax.l01,largest opening,0.016,-,Fig. 6c; Sec. 3.2.1,,printed,reproduce,,\n", encoding="utf-8")
    t = np.arange(5.0)
    rec = OpeningRecord(t, np.array([0.0, 0.4, 1.0, 0.4, 0.0]), t, t, 1.0, 1.0)
    fig = crp.rate_figure([rec] * 3, [0.001, 0.01, 0.1], scale=0.03, claims=Claims("demo", f))
    assert [t.get_text() for t in fig.legends[0].get_texts()] == ["model (central choice)",
                                                                  "printed maximum (Fig. 6a, Fig. 6c)"]
    assert [len(ax.lines) for ax in fig.axes] == [2, 1, 2]  # (b): no maximum printed
    assert fig.axes[2].lines[1].get_ydata()[0] == pytest.approx(0.016)


def test_fig3_of_paper_07_takes_the_printed_times_from_the_claims(tmp_path):
    import pandas as pd
    from mechrepro import isf, isf_plots

    f = tmp_path / "claims.csv"
    f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note,passage\n"
                 "fig3.t.406,time,59.366,s,Fig. 3,,printed,reproduce,,\n"
                 "fig3.t.407,time,59.577,s,Fig. 3,,printed,unavailable,copies disagree,\n", encoding="utf-8")
    a = np.radians(np.linspace(200.0, 300.0, 4))
    pts = pd.DataFrame({"x": 4.8 * np.cos(a), "y": 4.8 * np.sin(a)}, index=range(405, 409))
    times = isf.chained_times(pts, {405: 59.0}, feed=1000.0)
    fig = isf_plots.fig3_times(pts, times, {406: (0.0, "reproduced"), 407: (0.0, "unavailable")},
                               claims=Claims("demo", f))
    ax = fig.axes[1]
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "Eq. (1) from 405", "printed, reproduced", "printed, the two copies disagree"]
    assert ax.containers[0].lines[0].get_xydata().tolist() == [[406.0, 59.366]]  # the claim's value, not the 0.0
    plt.close(fig)


def test_the_figures_of_paper_06_mark_what_the_paper_prints_for_them(tmp_path):
    from types import SimpleNamespace

    import pandas as pd
    from mechrepro.air_engine import plots as aep

    f = tmp_path / "claims.csv"
    rows = [("fig5.peak_power", "3.6", "kW"), ("fig5.peak_speed", "600", "rpm"), ("fig6.efficiency_peak", "1.8", "MPa"),
            ("fig10.ivc.eff70", "28", "%"), ("fig10.ivc.eff130", "20", "%"), ("fig10.ivc.power_peak", "110", "deg"),
            ("fig10.epd.eff10", "18.2", "%"), ("fig10.epd.eff16", "25", "%"), ("fig10.epd.power10", "4", "kW"),
            ("fig10.epd.power16", "6.7", "kW")]
    f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note,passage\n"
                 + "".join(f"{i},q,{v},{u},Sec. 4 text,,printed,reproduce,,\n" for i, v, u in rows), encoding="utf-8")
    claims = Claims("demo", f)
    curve = lambda x: pd.DataFrame({"efficiency [%]": np.linspace(20, 30, len(x)),  # noqa: E731
                                    "power [kW]": np.linspace(3, 6, len(x))}, index=x)
    rec = SimpleNamespace(fig5={"four-valve": curve([300.0, 600.0, 900.0]), "two-valve": curve([300.0, 600.0, 900.0])},
                          readings=SimpleNamespace(fig5_low_rpm=300.0, fig5_high_rpm=900.0),
                          fig6=curve([1.0, 2.0, 3.0]),
                          fig10={"IVC": curve(np.arange(70.0, 131.0, 10.0)), "EPD": curve(np.arange(10.0, 17.0))})
    fig = aep.fig5_figure(rec, claims=claims)
    assert fig.axes[1].containers[0].lines[0].get_xydata().tolist() == [[600.0, 3.6]]
    fig = aep.fig6_figure(rec, claims=claims)
    assert any(line.get_xdata()[0] == pytest.approx(1.8) for line in fig.axes[1].lines)
    fig = aep.fig10_figure(rec, claims=claims)
    eff_ivc, eff_epd, power_ivc, power_epd = fig.axes
    assert eff_ivc.containers[0].lines[0].get_xydata().tolist() == [[70.0, 28.0], [130.0, 20.0]]
    assert power_epd.containers[0].lines[0].get_xydata().tolist() == [[10.0, 4.0], [16.0, 6.7]]
    assert [t.get_text() for t in power_ivc.get_legend().get_texts()] == ["model", "printed: power falls beyond"]
    assert power_ivc.get_xlabel() == "intake valve close angle IVC [deg]"
    plt.close("all")
