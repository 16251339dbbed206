"""The claims contract: parsing, validation, comparison, statuses, report."""

import json

import numpy as np
import pytest
from mechrepro.book.claims import Claims, ClaimsError, load_claims, parse_printed, parse_tolerance

HEADER = "id,quantity,published,unit,source,tolerance,basis,expect,note\n"


def write(tmp_path, body, name="claims.csv"):
    path = tmp_path / name
    path.write_text(HEADER + body, encoding="utf-8")
    return path


@pytest.mark.parametrize(
    "text, value, half",
    [
        ("29.91", 29.91, 0.005),
        ("0.000", 0.0, 0.0005),
        ("2.24×10^6", 2.24e6, 0.005e6),
        ("2.24x10^6", 2.24e6, 0.005e6),
        ("2.24·10^-3", 2.24e-3, 0.005e-3),
        ("2.24×10⁶", 2.24e6, 0.005e6),
        ("2.24e6", 2.24e6, 0.005e6),
        ("2.24E-3", 2.24e-3, 0.005e-3),
        ("-11.6", -11.6, 0.05),
        ("−11.6", -11.6, 0.05),
        ("1", 1.0, 0.5),
        ("74.1", 74.1, 0.05),
        ("100", 100.0, 0.5),
        ("84784289", 84784289.0, 0.5),
    ],
)
def test_parse_printed(text, value, half):
    p = parse_printed(text)
    assert p.value == pytest.approx(value, rel=1e-12)
    assert p.half_unit == pytest.approx(half, rel=1e-12)


@pytest.mark.parametrize("text", ["", "abc", "1.2.3", "12 %", "1e", "×10^6"])
def test_parse_printed_rejects(text):
    with pytest.raises(ValueError, match="not a printed number"):
        parse_printed(text)


def test_printed_precision_edges():
    p = parse_printed("29.91")
    assert p.contains(29.905) and p.contains(29.915)  # the rounding interval is closed
    assert not p.contains(29.9049) and not p.contains(29.9151)
    assert parse_printed("0.000").contains(4e-4) and not parse_printed("0.000").contains(6e-4)
    big = parse_printed("2.24×10^6")
    assert big.contains(2.2449e6) and not big.contains(2.2451e6)
    # an integer printed "1" is reproduced by anything that rounds to 1
    assert parse_printed("1").contains(1.4) and not parse_printed("1").contains(1.6)


def test_parse_tolerance():
    assert parse_tolerance("") == ("printed", None)
    assert parse_tolerance("rel:0.05") == ("rel", 0.05)
    assert parse_tolerance("abs:0.01") == ("abs", 0.01)
    assert parse_tolerance("inputs") == ("inputs", None)
    for bad in ("0.05", "pct:3", "rel:x", "abs:-1"):
        with pytest.raises(ValueError):
            parse_tolerance(bad)


@pytest.mark.parametrize(
    "body, message",
    [
        ("a,q,1,-,T,,printed,reproduce,\na,q,2,-,T,,printed,reproduce,\n",
         r"claims.csv:3: duplicate id 'a' \(first on line 2\)"),
        (",q,1,-,T,,printed,reproduce,\n", r"claims.csv:2: empty id"),
        ("a,q,1,-,T,rel:0.1,printed,reproduce,\n", r"claims.csv:2: a: a note is required"),
        ("a,q,1,-,T,,printed,discrepancy,\n", r"claims.csv:2: a: a note is required"),
        ("a,q,1,-,T,,printed,unavailable,\n", r"claims.csv:2: a: a note is required"),
        ("a,q,1,-,T,,printed,maybe,\n", r"claims.csv:2: a: expect 'maybe' is not one of"),
        ("a,q,1,-,T,rel:x,printed,reproduce,why\n", r"claims.csv:2: a: tolerance"),
        ("a,q,true,-,T,abs:1,printed,reproduce,why\n", r"claims.csv:2: a: a tolerance is given but 'published'"),
        ("a,q,,-,T,,printed,reproduce,\n", r"claims.csv:2: a: empty 'published'"),
        ("a,q,1,2,-,T,,printed,reproduce,\n", r"claims.csv:2: more fields than columns"),
    ],
)
def test_load_claims_errors_name_file_row_and_problem(tmp_path, body, message):
    with pytest.raises(ClaimsError, match=message):
        load_claims(write(tmp_path, body))


def test_load_claims_missing_column(tmp_path):
    path = tmp_path / "claims.csv"
    path.write_text("id,quantity,published\na,q,1\n", encoding="utf-8")
    with pytest.raises(ClaimsError, match="missing column"):
        load_claims(path)


CSV = (
    "num,a number,29.91,%,Table 7,,printed,reproduce,\n"
    "rel,a number,100,%,Table 7,rel:0.01,printed,reproduce,model vs experiment\n"
    "inp,rounded inputs,1.755,mm,Sec. 3,inputs,printed,reproduce,rounded table\n"
    "flag,a statement,true,-,Sec. 3,,printed,reproduce,\n"
    "cat,a class,marginal,-,Sec. 3,,printed,reproduce,\n"
    "typo,a typo,74.4,%,Sec. 3,,printed,discrepancy,text contradicts the table\n"
    "gone,a figure,3,-,Fig. 4,,printed,unavailable,series only in a figure\n"
)


def test_statuses_and_report(tmp_path):
    out = tmp_path / "out"
    c = Claims("99-test", write(tmp_path, CSV), out)
    c.check("num", 29.9149)
    c.check("rel", 100.9)
    c.check("inp", 1.752, input_bound=0.003)
    c.check("flag", np.True_)
    c.check("cat", "Marginal")
    c.check("typo", 74.71)
    status = {cl.id: cl.status for cl in c}
    assert status == {"num": "reproduced", "rel": "reproduced", "inp": "reproduced", "flag": "reproduced",
                      "cat": "reproduced", "typo": "discrepancy", "gone": "unavailable"}
    table = c.report().data  # an IPython HTML object
    assert ">FAILED<" not in table and "contradiction 1" in table
    assert 'id="claim-99-test-typo"' in table and "<details><summary>a typo</summary>" in table
    records = json.loads((out / "99-test.json").read_text(encoding="utf-8"))
    assert [r["id"] for r in records] == ["num", "rel", "inp", "flag", "cat", "typo", "gone"]
    assert {"id", "quantity", "published", "reproduced", "unit", "tolerance", "expect", "status", "note"} <= set(records[0])
    assert records[3]["reproduced"] is True


def test_failures_are_visible(tmp_path):
    c = Claims("99-test", write(tmp_path, CSV))
    c.check("num", 29.92)  # outside ±0.005
    c.check("inp", 1.752, input_bound=0.0024)  # 0.003 > 0.0005 + 0.0024
    c.check("typo", 74.41)  # a discrepancy that now reproduces must be flipped
    status = {cl.id: cl.status for cl in c}
    assert status["num"] == "FAILED" and c["num"].reason == "does not reproduce"
    assert status["inp"] == "FAILED"
    assert status["typo"] == "FAILED" and "now reproduces" in c["typo"].reason
    # defined but never checked: FAILED, so nothing silently drops out
    assert status["flag"] == "FAILED" and c["flag"].reason == "never checked"
    assert c.counts()["FAILED"] == 6


def test_check_errors(tmp_path):
    c = Claims("99-test", write(tmp_path, CSV))
    with pytest.raises(ClaimsError, match="no claim with id 'nope'"):
        c.check("nope", 1)
    c.check("num", 29.91)
    with pytest.raises(ClaimsError, match="checked twice"):
        c.check("num", 29.91)
    with pytest.raises(ClaimsError, match="marked unavailable"):
        c.check("gone", 3)
    with pytest.raises(ClaimsError, match="qualitative"):
        c.check("flag", 1)
    with pytest.raises(ClaimsError, match="needs a number"):
        c.check("rel", "a lot")
    with pytest.raises(ClaimsError, match="pass input_bound"):
        c.check("inp", 1.755)
    with pytest.raises(ClaimsError, match="got input_bound"):
        c.check("rel", 100, input_bound=1.0)


def test_a_broken_computation_cannot_confirm_a_discrepancy(tmp_path):
    c = Claims("99-test", write(tmp_path, CSV))
    with pytest.raises(ClaimsError, match="recomputed value is nan"):
        c.check("typo", float("nan"))
    with pytest.raises(ClaimsError, match="is a category; check it with text"):
        c.check("cat", 3)
    assert parse_printed("2.24×10^−3").value == pytest.approx(2.24e-3)


def _checked(tmp_path, rows: str, values: dict):
    """A Claims object over the given CSV rows (header added), with ``values`` checked."""
    from mechrepro.book.claims import Claims
    path = tmp_path / "claims.csv"
    path.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note\n" + rows)
    c = Claims("99-test", path, None)
    for cid, value in values.items():
        c.check(cid, value)
    return c


def test_verdict_counts_and_lists_discrepancies(tmp_path):
    c = _checked(tmp_path, "a,q,1.25,-,Table 1,,printed,reproduce,\n"
                           "b,q,2.5,-,Table 2,,printed,discrepancy,Eq. (3) gives 2.7. Details follow.\n"
                           "c,q,3,-,Fig. 1,,printed,unavailable,not printed\n", {"a": 1.251, "b": 2.7})
    v = c.verdict("discrepancies-99-test")
    assert v.startswith('<div class="admonition important mr-verdict"><p class="admonition-title">Verdict: 1 of 2 '
                        "checkable claims reproduced")
    assert '<a href="#discrepancies-99-test">diagnoses</a>' in v
    assert '<a href="#claim-99-test-b"><code>b</code></a> printed 2.5, ours 2.70: Eq. (3) gives 2.7.</li>' in v
    assert "Details" not in v and "<strong>1</strong> contradictions in the paper&#x27;s own numbers" in v
    assert v.rstrip().endswith("</div>")


def test_verdict_counts_calibration_targets_apart(tmp_path):
    c = _checked(tmp_path, "a,q,3.6,kW,Fig. 5,,printed,reproduce,Calibration target: fitted.\n"
                           "b,q,1.25,-,Table 1,,printed,reproduce,\n", {"a": 3.6, "b": 1.25})
    v = c.verdict()
    # a row matched by fitting a constant to it is not evidence: not reproduced, not checkable
    assert "Verdict: 1 of 1 checkable claims reproduced (2 claims in all, 1 used for calibration)" in v
    assert "<strong>1</strong> reproduced" in v and "<strong>1</strong> calibration targets" in v
    assert c.evidence_counts()["calibration"] == 1 and c["a"].evidence == "calibration"
    assert c["a"].status == "reproduced"  # the fit matched: the contract's status is unchanged


def test_published_value_is_the_printed_number(tmp_path):
    c = Claims("99-test", write(tmp_path, CSV))
    assert c.published("num") == "29.91" and c.published_value("num") == pytest.approx(29.91)
    assert c.published_value("gone") == 3.0  # an unavailable claim still has its printed number
    with pytest.raises(ValueError):
        c.published_value("flag")  # a predicate is not a number


# --- evidence and robustness (DESIGN.md, *Evidence and robustness*) ---------------------------

from mechrepro.book.claims import Robustness, evidence_counts  # noqa: E402

RECON = ("r,a reconstruction,0.016,-,Fig. 6,,reconstruction,{expect},run-up speed not printed\n")


def _robust(lo, hi, central):
    return Robustness(inputs={"lam": [0.05, 0.2, "run-up rates of the paper's other figures"]}, samples=64,
                      central=central, range=(lo, hi))


def _one(tmp_path, expect, row=RECON):
    path = tmp_path / "claims.csv"
    path.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note\n" + row.format(expect=expect))
    return Claims("99-test", path, None)


def test_basis_is_required_and_checked(tmp_path):
    with pytest.raises(ClaimsError, match=r"claims.csv:2: a: basis '' is not one of printed, equations, reconstruction"):
        write(tmp_path, "a,q,1,-,T,,,reproduce,\n") and load_claims(tmp_path / "claims.csv")
    with pytest.raises(ClaimsError, match="basis 'model' is not one of"):
        load_claims(write(tmp_path, "a,q,1,-,T,,model,reproduce,\n"))
    with pytest.raises(ClaimsError, match="only a 'reconstruction' can be inconclusive"):
        load_claims(write(tmp_path, "a,q,1,-,T,,printed,inconclusive,why\n"))
    with pytest.raises(ClaimsError, match="a note is required"):
        load_claims(write(tmp_path, "a,q,1,-,T,,reconstruction,inconclusive,\n"))


def test_reconstruction_verdicts_follow_the_swept_range(tmp_path):
    # published 0.016: outside [0.017, 0.019] -> robust discrepancy
    c = _one(tmp_path, "discrepancy")
    c.check("r", 0.0176, robustness=_robust(0.017, 0.019, 0.0176))
    assert c["r"].status == "discrepancy" and c["r"].evidence == "disagreement"
    # inside the range but not at the centre -> inconclusive
    c = _one(tmp_path, "inconclusive")
    c.check("r", 0.0176, robustness=_robust(0.0150, 0.019, 0.0176))
    assert c["r"].status == "inconclusive"
    # reachable only within the printed precision at the edge of the range: still inconclusive
    c = _one(tmp_path, "inconclusive")
    c.check("r", 0.0176, robustness=_robust(0.01649, 0.019, 0.0176))
    assert c["r"].status == "inconclusive"
    # reproduced at the centre: reproduced, whatever the range
    c = _one(tmp_path, "reproduce")
    c.check("r", 0.0161, robustness=_robust(0.012, 0.019, 0.0161))
    assert c["r"].status == "reproduced"


def test_a_reconstruction_cannot_be_a_discrepancy_without_a_sweep(tmp_path):
    c = _one(tmp_path, "discrepancy")
    c.check("r", 0.0176)
    assert c["r"].status == "FAILED" and "robustness sweep" in c["r"].reason


def test_wrong_expectation_fails_with_the_reason(tmp_path):
    c = _one(tmp_path, "discrepancy")
    c.check("r", 0.0176, robustness=_robust(0.015, 0.019, 0.0176))
    assert c["r"].status == "FAILED" and "inside the swept range" in c["r"].reason
    c = _one(tmp_path, "inconclusive")
    c.check("r", 0.0176, robustness=_robust(0.017, 0.019, 0.0176))
    assert c["r"].status == "FAILED" and "robust 'discrepancy'" in c["r"].reason


def test_robustness_only_on_reconstruction_and_of_the_right_kind(tmp_path):
    c = Claims("99-test", write(tmp_path, CSV))
    with pytest.raises(ClaimsError, match="only a 'reconstruction' is judged by a sweep"):
        c.check("num", 29.9, robustness=_robust(29, 30, 29.9))
    c = _one(tmp_path, "reproduce", "p,a predicate,true,-,Sec. 3,,reconstruction,{expect},\n")
    with pytest.raises(ClaimsError, match="needs a robustness record with 'fraction'"):
        c.check("p", True, robustness=_robust(0, 1, 0.5))


def test_predicate_robustness_uses_the_fraction(tmp_path):
    row = "p,order 2 present,true,-,Sec. 3,,reconstruction,{expect},presence threshold not stated\n"
    rob = Robustness(inputs={"thr": [0.01, 0.1, "visibility over the noise floor"]}, samples=32, central=False,
                     fraction=0.25, flips_at={"thr": 0.03})
    c = _one(tmp_path, "inconclusive", row)
    c.check("p", False, robustness=rob)
    assert c["p"].status == "inconclusive"
    rec = c["p"].to_dict()
    assert rec["robustness"]["flips_at"] == {"thr": 0.03} and rec["robustness"]["fraction"] == 0.25
    never = Robustness(inputs={"thr": [0.01, 0.1, "visibility"]}, samples=32, central=False, fraction=0.0)
    c = _one(tmp_path, "discrepancy", row)
    c.check("p", False, robustness=never)
    assert c["p"].status == "discrepancy"


def test_readings_reproduce_when_one_reading_does(tmp_path):
    row = "p,pressure,0.6,MPa,Sec. 3,,equations,{expect},gauge or absolute is not said\n"
    c = _one(tmp_path, "reproduce", row)
    c.check("p", 0.5, readings={"gauge": 0.5, "absolute": 0.6})
    assert c["p"].status == "reproduced" and c["p"].to_dict()["reading"] == "absolute"
    c = _one(tmp_path, "discrepancy", row)
    c.check("p", 0.5, readings={"gauge": 0.5, "absolute": 0.7})
    assert c["p"].status == "discrepancy" and c["p"].to_dict()["reading"] is None


def test_json_carries_basis_evidence_and_robustness(tmp_path):
    c = _one(tmp_path, "discrepancy")
    c.check("r", 0.0176, robustness=_robust(0.017, 0.019, 0.0176))
    rec = c["r"].to_dict()
    assert rec["basis"] == "reconstruction" and rec["evidence"] == "disagreement"
    assert rec["robustness"] == {"inputs": {"lam": [0.05, 0.2, "run-up rates of the paper's other figures"]},
                                 "readings": {}, "samples": 64, "central": 0.0176, "range": [0.017, 0.019]}
    assert evidence_counts([rec, {"status": "discrepancy", "basis": "printed"}])["contradiction"] == 1


def test_robustness_record_is_validated():
    with pytest.raises(ValueError, match="needs \\[low, high, why\\]"):
        Robustness(inputs={"x": [0, 1]}, samples=4, central=0.5, range=(0, 1))
    with pytest.raises(ValueError, match="nothing was varied"):
        Robustness(inputs={}, samples=4, central=0.5, range=(0, 1))
    with pytest.raises(ValueError, match="exactly one of range"):
        Robustness(inputs={"x": [0, 1, "why"]}, samples=4, central=0.5, range=(0, 1), fraction=0.5)
    with pytest.raises(ValueError, match="min <= max"):
        Robustness(inputs={"x": [0, 1, "why"]}, samples=4, central=0.5, range=(1, 0))


def test_one_contradiction_counts_once(tmp_path):
    rows = ("a,q,150,Hz,Sec. 4,,printed,discrepancy,Contradiction: 150 Hz is not a running-speed order.\n"
            "b,q,75,Hz,Sec. 4,,printed,discrepancy,Same finding as a (counted there): 75 Hz is not order 2.\n")
    c = _checked(tmp_path, rows, {"a": 1.0, "b": 1.0})
    assert c.evidence_counts()["contradiction"] == 2
    assert c.evidence_counts(findings=True)["contradiction"] == 1
    assert c["b"].to_dict()["same_as"] == "a"
    assert "<strong>2</strong> contradictions in the paper&#x27;s own numbers (1 distinct finding)" in c.verdict()
    with pytest.raises(ClaimsError, match="'Same finding as z', which is not another claim"):
        load_claims(write(tmp_path, "a,q,1,-,T,,printed,discrepancy,Same finding as z.\n"))


def test_print_readings_truncate_at_any_magnitude(tmp_path):
    c = Claims("99-test", write(tmp_path, "small,a,6.42×10^-13,m,T,,printed,reproduce,\n"
                                           "big,b,2937,N,T,,printed,reproduce,\n"
                                           "neg,c,-11.6,1/s,T,,printed,reproduce,\n"))
    assert c.print_readings("small", 6.4276e-13)["truncated (print convention)"] == pytest.approx(6.42e-13, rel=1e-12)
    assert c.print_readings("big", 2937.9)["truncated (print convention)"] == 2937.0
    assert c.print_readings("neg", -11.68)["truncated (print convention)"] == pytest.approx(-11.6)  # toward zero
    c.check("small", 6.4276e-13, readings=c.print_readings("small", 6.4276e-13))
    assert c["small"].status == "reproduced"
    assert c.printed_interval("small") == pytest.approx([6.415e-13, 6.425e-13])
    assert c.printed_interval("big", 0, 2) == pytest.approx([2937.0, 2938.0])


def test_joint_witnesses_need_every_claim_at_the_same_sample(tmp_path):
    from mechrepro.sweep import Uniform, sweep

    c = Claims("99-test", write(tmp_path, "a,a,1.0,-,T,abs:0.2,reconstruction,reproduce,demo\n"
                                           "b,b,-1.0,-,T,abs:0.2,reconstruction,reproduce,demo\n"))
    # a = x and b = -x: each reachable somewhere in [-2, 2], never both at once
    res = sweep(lambda x: {"a": x, "b": x}, [Uniform("x", -2, 2, "demo")], samples=64, processes=1)
    assert len(c.joint_witnesses(res, {"a": "a"})) > 0 and len(c.joint_witnesses(res, {"b": "b"})) > 0
    assert c.joint_witnesses(res, {"a": "a", "b": "b"}).empty
