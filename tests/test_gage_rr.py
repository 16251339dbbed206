"""Gage R&R against published worked examples, properties, validation, R charts."""

import numpy as np
import pandas as pd
import pytest
from conftest import assert_printed, load_reference
from mechrepro import gage_rr
from scipy import integrate, special, stats


def assert_anova_rows(table, rows, names):
    """Every printed DF, SS, MS, F, P of ``rows`` (source -> our row name via ``names``) reproduces."""
    for row in rows:
        for col in ("DF", "SS", "MS", "F", "P"):
            if col in row:
                assert_printed(table.loc[names[row["source"]], col], row[col], f"{row['source']} {col}")


# ---------------------------------------------------------------- nested


@pytest.fixture(scope="module")
def purity():
    """Montgomery, Design and Analysis of Experiments, Example 14.1 (nested)."""
    data, meta = load_reference("montgomery_dae_ex14_1_purity_nested")
    data["batch"] = data["operator"].astype(str) + "-" + data["part"].astype(str)  # batches nested in suppliers
    return gage_rr.nested_gage_rr(data, part="batch", operator="operator", response="value"), meta


def test_nested_anova_matches_montgomery_minitab_table(purity):
    res, meta = purity
    names = {"Supplier": "Operators", "Batch(Supplier)": "Part (Operators)", "Error": "Repeatability", "Total": "Total"}
    assert_anova_rows(res.anova, meta["published"]["table_14_6_minitab_balanced_anova"]["rows"], names)


def test_nested_variance_components_match_montgomery(purity):
    res, meta = purity
    vc = {r["source"]: r["variance_component"] for r in meta["published"]["table_14_6_minitab_balanced_anova"]
          ["variance_components"]}
    assert_printed(res.components.loc["Part-to-Part", "VarComp"], vc["2 Batch(Supplier)"], "batch variance")
    assert_printed(res.components.loc["Repeatability", "VarComp"], vc["3 Error"], "error variance")
    jmp = {r["random_effect"]: r for r in meta["published"]["table_14_7_jmp_reml"]["reml_variance_components"]}
    assert_printed(res.components.loc["Part-to-Part", "VarComp"], jmp["Supplier [Batches]"]["var_component"], "REML")


def test_nested_requires_unique_part_labels():
    data, _ = load_reference("montgomery_dae_ex14_1_purity_nested")
    # the book's batch labels 1-4 repeat under each supplier: as a nested design that is an error
    with pytest.raises(ValueError, match="part '1' is measured by operators 1, 2, 3"):
        gage_rr.nested_gage_rr(data, part="part", operator="operator", response="value")


# ---------------------------------------------------------------- crossed


@pytest.fixture(scope="module")
def montgomery_crossed():
    data, meta = load_reference("montgomery_dae_ex13_1_gauge_crossed")
    return data, meta


def test_crossed_with_interaction_matches_montgomery_table_13_2(montgomery_crossed):
    data, meta = montgomery_crossed
    res = gage_rr.crossed_gage_rr(data, alpha_interaction=None)  # keep the interaction
    assert res.interaction_removed is False
    pub = meta["published"]["table_13_2_minitab_anova_with_interaction"]
    names = {"part": "Part", "operator": "Operator", "part*operator": "Part * Operator", "Error": "Repeatability",
             "Total": "Total"}
    assert_anova_rows(res.anova_full, pub["rows"], names)
    vc = {r["source"]: r["variance_component"] for r in pub["variance_components"]}
    assert_printed(res.components.loc["Part-to-Part", "VarComp"], vc["1 part"], "part variance")
    assert_printed(res.components.loc["Operator", "VarComp"], vc["2 operator"], "operator variance")
    # the interaction estimate is negative in the book (-0.1399); a variance component is clamped at zero
    assert float(vc["3 part*operator"]) < 0
    assert res.components.loc["Part * Operator", "VarComp"] == 0.0


def test_crossed_interaction_removed_matches_montgomery_table_13_3(montgomery_crossed):
    data, meta = montgomery_crossed
    res = gage_rr.crossed_gage_rr(data, alpha_interaction=0.05)  # interaction p = 0.861 > 0.05
    assert res.interaction_removed is True
    pub = meta["published"]["table_13_3_minitab_anova_without_interaction"]
    names = {"part": "Part", "operator": "Operator", "Error": "Repeatability", "Total": "Total"}
    assert_anova_rows(res.anova, pub["rows"], names)
    vc = {r["source"]: r["variance_component"] for r in pub["variance_components"]}
    assert_printed(res.components.loc["Part-to-Part", "VarComp"], vc["1 part"], "part")
    assert_printed(res.components.loc["Operator", "VarComp"], vc["2 operator"], "operator")
    assert_printed(res.components.loc["Repeatability", "VarComp"], vc["3 error"], "error")


def test_crossed_aiag_example_matches_minitab_summary():
    data, meta = load_reference("aiag_msa4_gageaiag_crossed")
    pub = meta["published"]["minitab_19_example_page_text"]
    res = gage_rr.crossed_gage_rr(data, tolerance=float(pub["process_tolerance"]))
    assert_printed(res.anova_full.loc["Part * Operator", "P"], pub["interaction_p_value"], "interaction p")
    assert res.interaction_removed
    assert_printed(res.components.loc["Part-to-Part", "%Contribution"], pub["pct_contribution_part_to_part"], "part")
    assert_printed(res.components.loc["Total Gage R&R", "%Contribution"], pub["pct_contribution_total_gage_rr"], "grr")
    assert_printed(res.pct_grr, pub["pct_study_var_total_gage_rr"], "%SV")
    assert res.ndc == int(pub["number_of_distinct_categories"])
    assert res.classification == "marginal"
    assert "%Tolerance" in res.components


def test_sums_of_squares_agree_with_statsmodels(montgomery_crossed):
    """The hand-written sums of squares against statsmodels' OLS ANOVA (Type I, balanced)."""
    smf = pytest.importorskip("statsmodels.formula.api")
    from statsmodels.stats.anova import anova_lm

    data, _ = montgomery_crossed
    table = anova_lm(smf.ols("value ~ C(part) * C(operator)", data=data).fit())
    res = gage_rr.crossed_gage_rr(data, alpha_interaction=None)
    assert res.anova_full.loc["Part", "SS"] == pytest.approx(table.loc["C(part)", "sum_sq"], rel=1e-10)
    assert res.anova_full.loc["Operator", "SS"] == pytest.approx(table.loc["C(operator)", "sum_sq"], rel=1e-10)
    assert res.anova_full.loc["Part * Operator", "SS"] == pytest.approx(
        table.loc["C(part):C(operator)", "sum_sq"], rel=1e-10)
    assert res.anova_full.loc["Repeatability", "SS"] == pytest.approx(table.loc["Residual", "sum_sq"], rel=1e-10)

    nested, _ = load_reference("montgomery_dae_ex14_1_purity_nested")
    t2 = anova_lm(smf.ols("value ~ C(operator) + C(operator):C(part)", data=nested).fit())
    nested["batch"] = nested["operator"].astype(str) + "-" + nested["part"].astype(str)
    r2 = gage_rr.nested_gage_rr(nested, part="batch", operator="operator", response="value")
    assert r2.anova.loc["Operators", "SS"] == pytest.approx(t2.loc["C(operator)", "sum_sq"], rel=1e-10)
    assert r2.anova.loc["Part (Operators)", "SS"] == pytest.approx(t2.loc["C(operator):C(part)", "sum_sq"], rel=1e-10)


# ---------------------------------------------------------------- properties


def synthetic_nested(seed=0, o=3, p=5, r=4, sd_part=2.0, sd_op=0.5, sd_rep=0.3):
    rng = np.random.default_rng(seed)
    y = (10 + rng.normal(0, sd_op, (o, 1, 1)) + rng.normal(0, sd_part, (o, p, 1)) + rng.normal(0, sd_rep, (o, p, r)))
    rows = [(f"O{j}", f"O{j}-P{i}", k, y[j, i, k]) for j in range(o) for i in range(p) for k in range(r)]
    return pd.DataFrame(rows, columns=["operator", "part", "replicate", "value"])


def test_shift_and_scale_invariance():
    data = synthetic_nested()
    base = gage_rr.nested_gage_rr(data)
    shifted = gage_rr.nested_gage_rr(data.assign(value=data.value + 1e3))
    scaled = gage_rr.nested_gage_rr(data.assign(value=data.value * 25.4))  # inch -> mm
    pd.testing.assert_frame_equal(base.anova[["DF", "F", "P"]], shifted.anova[["DF", "F", "P"]], rtol=1e-6)
    assert scaled.sd_grr == pytest.approx(25.4 * base.sd_grr, rel=1e-10)
    assert scaled.pct_grr == pytest.approx(base.pct_grr, rel=1e-10)
    assert scaled.ndc == base.ndc


def test_sums_of_squares_add_up_and_components_are_consistent():
    res = gage_rr.nested_gage_rr(synthetic_nested(seed=3))
    a = res.anova
    assert a.loc[["Operators", "Part (Operators)", "Repeatability"], "SS"].sum() == pytest.approx(a.loc["Total", "SS"])
    c = res.components
    assert c.loc["Total Gage R&R", "VarComp"] == pytest.approx(c.loc[["Repeatability", "Reproducibility"], "VarComp"].sum())
    assert c.loc["Total Variation", "VarComp"] == pytest.approx(c.loc[["Total Gage R&R", "Part-to-Part"], "VarComp"].sum())
    # % study variation adds up in squares: 100^2 = %GRR^2 + %part^2
    assert c.loc["Total Gage R&R", "%StudyVar"] ** 2 + c.loc["Part-to-Part", "%StudyVar"] ** 2 == pytest.approx(1e4)
    assert c.loc["Total Variation", "%Contribution"] == pytest.approx(100.0)


def test_variance_components_are_unbiased_on_average():
    """Averaged over many simulated studies, the ANOVA estimators recover the true variances."""
    est = np.array([gage_rr.nested_gage_rr_array(
        synthetic_nested(seed=s, o=4, p=6, r=3).value.to_numpy().reshape(4, 6, 3)).components["VarComp"]
        .reindex(["Repeatability", "Part-to-Part"]).to_numpy() for s in range(400)])
    assert est[:, 0].mean() == pytest.approx(0.3**2, rel=0.05)
    assert est[:, 1].mean() == pytest.approx(2.0**2, rel=0.1)


def test_perfect_repeatability_and_no_operator_effect():
    # every replicate identical, operators identical on average: the system has no variation at all
    y = np.repeat(np.array([[1.0, 2.0, 3.0], [1.5, 2.5, 2.0]])[:, :, None], 3, axis=2)
    with pytest.raises(ValueError, match="zero variation"):
        gage_rr.nested_gage_rr_array(y)


def test_classification_boundaries():
    assert gage_rr.classify_grr(9.99) == "acceptable"
    assert gage_rr.classify_grr(10.0) == "marginal"
    assert gage_rr.classify_grr(30.0) == "marginal"
    assert gage_rr.classify_grr(30.01) == "unacceptable"
    with pytest.raises(ValueError):
        gage_rr.classify_grr(-1)


def test_ndc_truncates():
    assert gage_rr.number_of_distinct_categories(4.875 / 1.41, 1.0) == 4
    assert gage_rr.number_of_distinct_categories(0.1, 1.0) == 1  # at least one category


# ---------------------------------------------------------------- validation


def test_validation_messages():
    data = synthetic_nested()
    with pytest.raises(ValueError, match="part 'O1-P2' has 3 replicates, expected 4"):
        gage_rr.nested_gage_rr(data.drop(index=data[(data.part == "O1-P2")].index[0]))
    with pytest.raises(ValueError, match="response column 'TSS' not in data"):
        gage_rr.nested_gage_rr(data, response="TSS")
    bad = data.astype({"value": object})
    bad.loc[7, "value"] = "12,5"
    with pytest.raises(ValueError, match=r"row 7: response 'value' is '12,5', not a finite number"):
        gage_rr.nested_gage_rr(bad)
    with pytest.raises(ValueError, match="unbalanced nested design"):
        gage_rr.nested_gage_rr(data[data.part != "O2-P4"])
    one = data[data.replicate == 0]
    with pytest.raises(ValueError, match="at least 2 replicates"):
        gage_rr.nested_gage_rr(one)
    with pytest.raises(ValueError, match="at least 2 operators"):
        gage_rr.nested_gage_rr(data[data.operator == "O0"])


def test_crossed_validation_messages(montgomery_crossed):
    data, _ = montgomery_crossed
    with pytest.raises(ValueError, match="part '3' has no measurements by operator '2'"):
        gage_rr.crossed_gage_rr(data[~((data.part == 3) & (data.operator == 2))])
    with pytest.raises(ValueError, match=r"part, operator '5, 1' has 1 replicates, expected 2"):
        gage_rr.crossed_gage_rr(data.drop(index=data[(data.part == 5) & (data.operator == 1)].index[0]))
    with pytest.raises(ValueError, match="alpha_interaction"):
        gage_rr.crossed_gage_rr(data, alpha_interaction=2)


# ---------------------------------------------------------------- R chart


def range_constants(n):
    """d2 and d3 of the range of n standard normal values, by numerical integration."""
    cdf = special.ndtr  # the standard normal CDF (what stats.norm.cdf evaluates), without its per-call overhead
    d2 = integrate.quad(lambda x: 1 - cdf(x) ** n - (1 - cdf(x)) ** n, -np.inf, np.inf)[0]
    # E[R^2] = 2 * int int_{x<y} [1 - F(y)^n - (1-F(x))^n + (F(y)-F(x))^n] dx dy
    er2 = 2 * integrate.dblquad(lambda x, y: 1 - cdf(y) ** n - (1 - cdf(x)) ** n + (cdf(y) - cdf(x)) ** n,
                                -8, 8, lambda y: -8, lambda y: y, epsabs=1e-10)[0]
    return d2, np.sqrt(er2 - d2**2)


@pytest.mark.parametrize("n", [2, 3, 5, 7, 10])
def test_range_chart_constants_from_the_distribution_of_the_range(n):
    d2, d3 = range_constants(n)
    d3_tab, d4_tab = gage_rr.RANGE_CHART_CONSTANTS[n]
    assert d4_tab == pytest.approx(1 + 3 * d3 / d2, abs=0.0015)
    assert d3_tab == pytest.approx(max(0.0, 1 - 3 * d3 / d2), abs=0.0015)
    assert gage_rr.RANGE_D2[n] == pytest.approx(d2, abs=0.0006)


def test_range_chart_limits_and_points():
    data = pd.DataFrame({"g": np.repeat([1, 2, 3, 4], 3), "y": [0, 1, 2, 0, 1, 1, 0, 0, 9, 5, 5, 6]})
    chart = gage_rr.range_chart(data, subgroup="g", response="y")
    assert chart.n == 3
    assert chart.rbar == pytest.approx((2 + 1 + 9 + 1) / 4)
    assert chart.ucl == pytest.approx(2.574 * chart.rbar)
    assert list(chart.out_of_control.index) == [3]
    with pytest.raises(ValueError, match="subgroup '4' has 2 replicates"):
        gage_rr.range_chart(data.iloc[:-1], subgroup="g", response="y")
    with pytest.raises(ValueError, match="row 2: subgroup 'g' column 'g' is missing"):
        gage_rr.range_chart(data.assign(g=data.g.where(data.index != 2)), subgroup="g", response="y")


def test_repeatability_by_operator_and_iqr_outliers():
    data = synthetic_nested(sd_rep=0.3)
    rep = gage_rr.repeatability_by_operator(data, part="part", operator="operator", response="value")
    assert list(rep.index) == ["O0", "O1", "O2"]
    assert np.all((rep > 0.1) & (rep < 0.6))
    mask = gage_rr.iqr_outliers([1, 2, 3, 4, 5, 100])
    assert mask.tolist() == [False] * 5 + [True]


def test_range_method_estimates_sigma():
    """R-bar/d2 and the pooled standard deviation both recover the true repeatability on average."""
    data = synthetic_nested(seed=5, o=2, p=200, r=3, sd_rep=0.3)
    pooled = gage_rr.repeatability_by_operator(data, part="part", operator="operator", response="value")
    ranged = gage_rr.repeatability_by_operator(data, part="part", operator="operator", response="value",
                                               method="range")
    assert np.allclose(pooled, 0.3, rtol=0.08)
    assert np.allclose(ranged, 0.3, rtol=0.08)
    with pytest.raises(ValueError, match="method must be"):
        gage_rr.repeatability_by_operator(data, part="part", operator="operator", response="value", method="x")


# ---------------------------------------------------------------- results object


def test_every_number_is_an_attribute_and_a_statistic(purity):
    res, _ = purity
    s = res.statistics()
    assert s["anova.operator.p"] == pytest.approx(res.p_operator)
    assert s["anova.part.f"] == pytest.approx(res.f_part)
    assert s["grr.sd"] == pytest.approx(res.sd_grr)
    assert s["grr.pct_study_var"] == pytest.approx(res.pct_grr)
    assert s["grr.pct_contribution"] == pytest.approx(res.pct_contribution_grr)
    assert s["part.var"] == pytest.approx(res.var_part)
    assert res.var_grr == pytest.approx(res.var_repeatability + res.var_reproducibility)
    assert s["ndc"] == res.ndc and s["ndc_raw"] == pytest.approx(res.ndc_raw)
    assert not s.isna().any()  # empty ANOVA cells are left out, not NaN
    assert res.p_interaction is None and res.pct_tolerance_grr is None
    with pytest.raises(AttributeError):
        res.ndc = 3  # results are frozen


def test_summary_is_readable_text_and_html(montgomery_crossed):
    data, _ = montgomery_crossed
    summary = gage_rr.crossed_gage_rr(data).summary()
    text, page = summary.as_text(), summary._repr_html_()
    assert "ANOVA with interaction" in text and "ANOVA without interaction" in text
    assert "Number of distinct categories" in text and "nan" not in text.lower()
    assert "<table" in page and "nan" not in page.lower()
    assert str(summary) == text


@pytest.mark.parametrize("alpha_interaction", [None, 0.05])
def test_rounding_bounds_agree_with_the_books_propagation(montgomery_crossed, alpha_interaction):
    """The vectorised bound equals mechrepro.book.rounding.rounding_bound on the same statistics."""
    from mechrepro.book.rounding import rounding_bound

    data, _ = montgomery_crossed
    data = data[data.part <= 5]  # 30 measurements keep the loop of the reference short
    res = gage_rr.crossed_gage_rr(data, alpha_interaction=alpha_interaction)
    half = pd.Series(0.5, index=data.index).where(data.operator != 2, 0.25)  # per-row half units

    def statistics(values):
        again = gage_rr.crossed_gage_rr(data.assign(value=values), alpha_interaction=alpha_interaction)
        return again.statistics().drop("ndc").to_numpy()

    expected = rounding_bound(statistics, data["value"].to_numpy(), half.to_numpy())
    got = res.rounding_bounds(half).drop("ndc")
    assert np.allclose(got.to_numpy(), expected, rtol=1e-9, atol=1e-12)


def test_rounding_bounds_of_linear_statistics_are_exact():
    """SS_total = sum (y - mean)^2 has gradient 2 (y - mean): its bound is 2 h sum |y - mean|."""
    data = synthetic_nested(seed=2)
    res = gage_rr.nested_gage_rr(data)
    y = data["value"].to_numpy()
    assert res.rounding_bounds(0.01)["anova.total.ss"] == pytest.approx(2 * 0.01 * np.abs(y - y.mean()).sum())
    assert res.rounding_bounds(0.0).abs().max() == 0.0
    with pytest.raises(ValueError, match="has no value for row"):
        res.rounding_bounds(pd.Series(0.01, index=data.index[1:]))
    with pytest.raises(ValueError, match="non-negative"):
        res.rounding_bounds(-0.01)


def test_significance_decisions():
    res = gage_rr.nested_gage_rr(synthetic_nested(seed=1, sd_op=0.0))
    out = gage_rr.significance({"s": res}, alpha=0.05)
    assert out["s.part.reject"] and not out["s.part.retain"]
    assert out["s.operator.retain"] == (res.p_operator >= 0.05)
    assert all(out[f"s.{t}.reject"] != out[f"s.{t}.retain"] for t in ("operator", "part"))
    with pytest.raises(ValueError, match="alpha"):
        gage_rr.significance({"s": res}, alpha=0.0)


def test_unchanged_after_under_each_reading():
    before = gage_rr.nested_gage_rr(synthetic_nested(seed=1, sd_op=0.0))
    shifted = synthetic_nested(seed=1, sd_op=0.0)
    shifted.loc[shifted.operator == shifted.operator.iloc[0], "value"] += 100.0  # a large operator effect
    after = gage_rr.nested_gage_rr(shifted)
    first, every = gage_rr.RERUN_READINGS
    assert before.p_operator >= 0.05 > after.p_operator  # the re-run makes the operators significant
    assert gage_rr.unchanged_after(before, before, reading=every, alpha=0.05)
    assert gage_rr.unchanged_after(before, before, reading=first, alpha=0.05)
    assert not gage_rr.unchanged_after(before, after, reading=first, alpha=0.05)
    assert not gage_rr.unchanged_after(before, after, reading=every, alpha=0.05)
    with pytest.raises(ValueError, match="unknown reading"):
        gage_rr.unchanged_after(before, after, reading="other", alpha=0.05)
    with pytest.raises(ValueError, match="alpha"):
        gage_rr.unchanged_after(before, after, reading=first, alpha=1.0)


def test_aiag_minimum_ndc():
    assert gage_rr.AIAG_MIN_NDC == 5  # AIAG MSA (2010): at least five distinct categories


def test_range_chart_rounding_bound_is_the_exact_worst_case():
    """Brute force over every corner of the +-h box of a subgroup."""
    import itertools

    data = pd.DataFrame({"g": [1, 1, 1, 2, 2, 2], "y": [0.10, 0.10, 0.12, 1.00, 1.02, 1.07]})
    chart = gage_rr.range_chart(data, subgroup="g", response="y")
    h = 0.005
    worst = []
    for _, sub in data.groupby("g"):
        r0 = np.ptp(sub.y)
        worst.append(max(abs(np.ptp(sub.y.to_numpy() + h * np.array(s)) - r0)
                         for s in itertools.product([-1, 1], repeat=3)))
    b = chart.rounding_bounds(h)
    assert b["rbar"] == pytest.approx(np.mean(worst))
    assert b["ucl"] == pytest.approx(2.574 * np.mean(worst))


def test_describe_out_of_control():
    data = pd.DataFrame({"g": np.repeat([1, 2, 3, 4], 3), "y": [0, 1, 2, 0, 1, 1, 0, 0, 9, 5, 5, 6]})
    assert gage_rr.range_chart(data, subgroup="g", response="y").describe_out_of_control() == "g 3"
    calm = pd.DataFrame({"g": np.repeat([1, 2], 3), "y": [0, 1, 2, 0, 1, 2]})
    assert gage_rr.range_chart(calm, subgroup="g", response="y").describe_out_of_control() == "none"


def test_compare_repeatability_f_test():
    """With two operators the two one-sided tests are complementary; a noisier operator is found."""
    rng = np.random.default_rng(4)
    rows = [(op, f"{op}{i}", rng.normal(0, sd)) for op, sd in (("A", 0.1), ("B", 0.3))
            for i in range(10) for _ in range(3)]
    data = pd.DataFrame(rows, columns=["operator", "part", "value"])
    table = gage_rr.compare_repeatability(data, part="part", operator="operator", response="value")
    assert table["dof"].tolist() == [20, 20]
    assert table["p_worse"].sum() == pytest.approx(1.0)
    assert table.loc["A", "variance_ratio"] == pytest.approx(1 / table.loc["B", "variance_ratio"])
    assert table.loc["B", "p_worse"] < 0.01
    assert table.loc["B", "range_sd"] == pytest.approx(0.3, rel=0.3)


def test_summary_cells_are_formatted_and_escaped():
    res = gage_rr.nested_gage_rr(synthetic_nested(seed=3).assign(value=lambda d: d.value * 1e6))
    anova = dict(res.summary().tables)["ANOVA"]
    assert anova.loc["Part (Operators)", "P"] == "< 0.001"
    assert "e+" not in anova.loc["Total", "SS"] and "," in anova.loc["Total", "SS"]
    assert "&lt; 0.001" in res.summary().as_html()
    assert repr(res.summary()) == res.summary().as_text()


def _two_operator_study(rng, scale_b=1.0, part_sd=3.0, n_parts=8, n_rep=3):
    """Parts with different true values, each operator measuring its own specimens; operator B's
    measurement noise scaled by ``scale_b``."""
    rows = []
    for op, scale in (("A", 1.0), ("B", scale_b)):
        for p in range(n_parts):
            true = 10.0 + part_sd * p
            rows += [(op, p, true + scale * e) for e in rng.standard_normal(n_rep)]
    return pd.DataFrame(rows, columns=["op", "part", "y"])


def test_mean_difference_pvalues_are_one_way_anovas():
    data = _two_operator_study(np.random.default_rng(3))
    p = gage_rr.mean_difference_pvalues(data, part="part", operator="op", response="y")
    for op, group in data.groupby("op"):  # the same as scipy's one-way ANOVA of each operator's parts
        assert p[op] == pytest.approx(stats.f_oneway(*[g.y for _, g in group.groupby("part")]).pvalue)
    assert (p < 1e-6).all()  # parts 3 units apart with unit noise: unmistakable
    across = gage_rr.mean_difference_pvalues(data, part="part", operator="op", response="y", within="part")
    assert len(across) == 8 and (across > 1e-3).all()  # no operator effect was put in
    assert gage_rr.all_rejected({"parts": p, "ops": across}, reading="parts", alpha=0.01)
    assert not gage_rr.all_rejected({"parts": p, "ops": across}, reading="ops", alpha=0.10)
    with pytest.raises(ValueError, match="within must be"):
        gage_rr.mean_difference_pvalues(data, part="part", operator="op", response="y", within="x")


def test_spread_comparison_finds_the_noisier_operator():
    rng = np.random.default_rng(5)
    data = _two_operator_study(rng, scale_b=4.0, n_rep=5)
    within = gage_rr.spread_comparison(data, part="part", operator="op", response="y")
    # the pooled within-part SD is the repeatability of repeatability_by_operator
    pooled = gage_rr.repeatability_by_operator(data, part="part", operator="op", response="y")
    assert np.allclose(within["sd"].to_numpy(), pooled.to_numpy())
    assert within["sd"]["B"] / within["sd"]["A"] == pytest.approx(4.0, rel=0.4) and within["p"] < 0.01
    comps = {"within-part deviations": within,
             "all outcomes": gage_rr.spread_comparison(data, part="part", operator="op", response="y",
                                                       spread="all outcomes")}
    assert gage_rr.more_homogeneous(comps, spread="within-part deviations", alpha=0.05, operator="A")
    assert not gage_rr.more_homogeneous(comps, spread="within-part deviations", alpha=0.05, operator="B")
    # the outcomes as a whole are dominated by the parts (range 21 units), which hides the noise
    assert comps["all outcomes"]["p"] > within["p"]
    # equal noise: a shift or scale of the whole study changes nothing
    same = _two_operator_study(np.random.default_rng(6))
    p1 = gage_rr.spread_comparison(same, part="part", operator="op", response="y")["p"]
    p2 = gage_rr.spread_comparison(same.assign(y=3.0 * same.y + 7.0), part="part", operator="op", response="y")["p"]
    assert p1 == pytest.approx(p2)
    with pytest.raises(ValueError, match="unknown spread"):
        gage_rr.spread_comparison(data, part="part", operator="op", response="y", spread="x")
