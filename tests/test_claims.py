"""The claims contract: parsing, validation, comparison, statuses, report."""

import json

import numpy as np
import pytest
from mechrepro.book.claims import Claims, ClaimsError, load_claims, parse_printed, parse_tolerance

HEADER = "id,quantity,published,unit,source,tolerance,basis,expect,note,passage\n"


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
        ("a,q,1,2,-,T,,printed,reproduce,,,\n", r"claims.csv:2: more fields than columns"),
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
    path.write_text(HEADER + rows)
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
    assert '<a href="#claim-99-test-b">q (Table 2): printed 2.5, ours 2.70</a>: Eq. (3) gives 2.7.<details>' in v
    # the first sentence on the line, the rest of the note one click away; singular for one
    assert "<summary>more</summary><p>Details follow.</p>" in v
    assert "<strong>1</strong> <a class=\"mr-term\"" in v and "contradiction in the paper&#x27;s own numbers" in v
    assert v.rstrip().endswith("</div>")


def test_published_value_is_the_printed_number(tmp_path):
    c = Claims("99-test", write(tmp_path, CSV))
    assert c.published("num") == "29.91" and c.published_value("num") == pytest.approx(29.91)
    assert c.published_value("gone") == 3.0  # an unavailable claim still has its printed number
    with pytest.raises(ValueError):
        c.published_value("flag")  # a predicate is not a number


# --- evidence and robustness (DESIGN.md, *Evidence and robustness*) ---------------------------

from mechrepro.book.claims import Robustness, evidence_counts, record_status, verdict_from_share  # noqa: E402
from mechrepro.sweep import Choice, Uniform, sweep  # noqa: E402

RECON = "r,a reconstruction,0.016,-,Fig. 6,,reconstruction,{expect},run-up speed not printed\n"
LAM = {"lam": [0.05, 0.2, "run-up rates of the paper's other figures"]}


def _rob(values, *, labels=None, extra=(), search=None, readings=None, names=()):
    """A hand-made record of a number over a box (the central point last)."""
    x = [float(v) for v in (*values, *extra)]
    return Robustness(inputs=LAM, readings=readings or {}, samples=len(values), central=values[-1],
                      range=(min(x), max(x)), values=tuple(values), labels=labels, extra=tuple(extra), search=search,
                      reading_names=names)


def _one(tmp_path, expect, row=RECON, files=None):
    path = tmp_path / "claims.csv"
    path.write_text(HEADER + row.format(expect=expect), encoding="utf-8")
    for name, text in (files or {}).items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    return Claims("99-test", path, None)


def test_basis_is_required_and_checked(tmp_path):
    with pytest.raises(ClaimsError, match=r"claims.csv:2: a: basis '' is not one of printed, equations, reconstruction"):
        load_claims(write(tmp_path, "a,q,1,-,T,,,reproduce,\n"))
    with pytest.raises(ClaimsError, match="only a 'reconstruction' can be inconclusive"):
        load_claims(write(tmp_path, "a,q,1,-,T,,printed,inconclusive,why\n"))
    with pytest.raises(ClaimsError, match="missing column\\(s\\) passage"):
        p = tmp_path / "old.csv"
        p.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note\na,q,1,-,T,,printed,reproduce,\n")
        load_claims(p)


def test_the_verdict_follows_the_share_not_the_central_choice(tmp_path):
    # the central value (last) reproduces, but only 1 of 4 points of the box does: inconclusive
    c = _one(tmp_path, "inconclusive")
    c.check("r", 0.0161, robustness=_rob([0.012, 0.014, 0.019, 0.0161]))
    assert c["r"].share == 0.25 and c["r"].status == "inconclusive"
    # the central value misses, but 3 of 4 points reproduce: reproduced
    c = _one(tmp_path, "reproduce")
    c.check("r", 0.019, robustness=_rob([0.0158, 0.0162, 0.0164, 0.019]))
    assert c["r"].share == 0.75 and c["r"].status == "reproduced"
    # no point reaches 0.016 and a targeted search failed: a robust discrepancy
    c = _one(tmp_path, "discrepancy")
    c.check("r", 0.0176, robustness=_rob([0.017, 0.018, 0.0176], extra=(0.0169,), search={"method": "swings"}))
    assert c["r"].share == 0 and c["r"].status == "discrepancy" and c["r"].evidence == "disagreement"
    # the same without the search: not yet a discrepancy
    c = _one(tmp_path, "discrepancy")
    c.check("r", 0.0176, robustness=_rob([0.017, 0.018, 0.0176]))
    assert c["r"].status == "FAILED" and "no targeted search" in c["r"].reason
    # inside the range of the points, matched by none: reachable, so inconclusive
    c = _one(tmp_path, "inconclusive")
    c.check("r", 0.0176, robustness=_rob([0.015, 0.019, 0.0176], search={"method": "swings"}))
    assert c["r"].status == "inconclusive"


def test_a_test_that_edits_the_share_sees_the_status_follow(tmp_path):
    c = _one(tmp_path, "inconclusive")
    c.check("r", 0.0161, robustness=_rob([0.012, 0.014, 0.019, 0.0161]))
    rec = c["r"].to_dict()
    assert record_status(rec) == "inconclusive"
    assert record_status(rec | {"share": 0.6}) == "FAILED"  # now 'reproduced', which the row does not expect
    assert record_status(rec | {"share": 0.6, "expect": "reproduce"}) == "reproduced"
    rob = rec["robustness"] | {"reachable": False, "searched": True}
    assert record_status(rec | {"share": 0.0, "robustness": rob, "expect": "discrepancy"}) == "discrepancy"
    assert [verdict_from_share(s, True, True) for s in (0.49, 0.5)] == ["inconclusive", "reproduced"]


def test_a_reconstruction_is_swept_or_says_why_not(tmp_path):
    c = _one(tmp_path, "reproduce")
    c.check("r", 0.016)
    assert c["r"].status == "FAILED" and "must be swept" in c["r"].reason
    row = "r,q,0.016,-,Fig. 6,,reconstruction,{expect},Not swept: the model has no unprinted input here.\n"
    c = _one(tmp_path, "reproduce", row)
    c.check("r", 0.016)
    assert c["r"].status == "reproduced" and c["r"].share == 1.0
    c = _one(tmp_path, "reproduce")
    c.check("r", 0.016, robustness=Robustness(inputs=LAM, samples=4, central=0.016, range=(0.01, 0.02)))
    assert c["r"].status == "FAILED" and "no per-point values" in c["r"].reason


def test_predicates_share_and_search_from_a_sweep(tmp_path):
    row = ("p,order 2 present,true,-,Sec. 3,,reconstruction,{expect},threshold not stated\n")
    # holds for x > 0.7 of [0, 1]: reachable, under half of the box
    c = _one(tmp_path, "inconclusive", row)
    res = sweep(lambda x: {"p": x > 0.7}, [Uniform("x", 0.0, 1.0, "a unit range")], samples=32, processes=1)
    c.check_swept(res, {"p": "p"})
    assert 0.2 < c["p"].share < 0.4 and c["p"].status == "inconclusive"
    # never holds inside the box: check_swept searches (swings, pushed corner) and it fails: discrepancy
    c = _one(tmp_path, "discrepancy", row)
    res = sweep(lambda x: {"p": x > 2.0}, [Uniform("x", 0.0, 1.0, "a unit range")], samples=16, processes=1)
    c.check_swept(res, {"p": "p"})
    rec = c["p"].to_dict()
    assert c["p"].status == "discrepancy" and rec["robustness"]["searched"] and rec["robustness"]["added_points"] >= 2
    # only reachable at the end of the range: the search finds it, so it is not a discrepancy
    c = _one(tmp_path, "inconclusive", row)
    res = sweep(lambda x: {"p": x > 0.9999}, [Uniform("x", 0.0, 1.0, "a unit range")], samples=16, processes=1)
    c.check_swept(res, {"p": "p"})
    assert c["p"].share == 0 and c["p"].reachable() and c["p"].status == "inconclusive"


def test_one_reading_per_passage(tmp_path):
    rows = ("a,first statement,true,-,Fig. 4,,reconstruction,{expect},the normalisation is not said,fig45\n"
            "b,second statement,true,-,Fig. 5,,reconstruction,{expect},the normalisation is not said,fig45\n")
    ins = [Uniform("x", 0.0, 1.0, "a unit range"), Choice("norm", ("mean", "integral"), "Eq. (11)", reading=True)]

    def f(x, norm):  # a holds under 'mean' only, b under 'integral' only
        return {"a": norm == "mean", "b": norm == "integral" and x >= 0.0}

    res = sweep(f, ins, samples=32, processes=1)
    body = rows.format(expect="inconclusive").replace("inconclusive,the", "reproduce,the", 1)
    c = Claims("99-test", write(tmp_path, body))
    c.check_swept(res, {"a": "a", "b": "b"})
    # one reading for both: 'mean' (the first that reproduces one row); b cannot take its own
    assert c["a"].reading == c["b"].reading == "norm = mean"
    assert c["a"].status == "reproduced" and c["b"].outcome == "discrepancy" and c["b"].share == 0.0
    # checked apart (no passage), each would have taken its own reading
    c2 = Claims("99-test", write(tmp_path, rows.replace(",fig45", ",").format(expect="reproduce")))
    c2.check_swept(res, {"a": "a", "b": "b"})
    assert c2["a"].status == c2["b"].status == "reproduced" and c2["b"].reading == "norm = integral"
    with pytest.raises(ClaimsError, match="must be swept"):
        c2["a"].checked = False
        c2.check("a", True, robustness=res.robustness("a"), readings={"x": True})


def test_printed_rows_take_the_passage_reading(tmp_path):
    rows = ("p,pressure,0.6,MPa,Sec. 3,,equations,reproduce,gauge or absolute is not said,sec3\n"
            "q,pressure,0.5,MPa,Sec. 3,,equations,discrepancy,gauge or absolute is not said,sec3\n")
    c = Claims("99-test", write(tmp_path, rows))
    c.check("p", 0.5, readings={"gauge": 0.5, "absolute": 0.6})
    c.check("q", 0.4, readings={"gauge": 0.4, "absolute": 0.5})
    # 'absolute' reproduces p; q would need 'absolute' too and gets it; one reading for both
    assert c["p"].reading == c["q"].reading == "absolute"
    assert c["p"].status == "reproduced" and c["q"].status == "FAILED" and c["p"].to_dict()["shown"] == 0.6


def test_joint_row_of_one_response(tmp_path):
    rows = ("os,overshoot,4,%,Fig. 8,abs:0.5,reconstruction,inconclusive,stiffness not printed,fig8\n"
            "ts,settling,0.3,s,Fig. 8,abs:0.05,reconstruction,inconclusive,stiffness not printed,fig8\n"
            "both,both at once,true,-,Fig. 8,,reconstruction,discrepancy,one response,fig8\n")
    c = Claims("99-test", write(tmp_path, rows))
    res = sweep(lambda k: {"os": 10 * k, "ts": 0.3 + k}, [Uniform("k", 0.0, 1.0, "a unit range")], samples=32,
                processes=1)
    c.check_swept(res, {"os": "os", "ts": "ts"})
    c.check_joint("both", ["os", "ts"], result=res)  # 4 % needs k = 0.4, 0.3 s needs k = 0: never together
    assert c["os"].status == c["ts"].status == "inconclusive"
    assert c["both"].share == 0 and c["both"].status == "discrepancy"


def test_conventions_apply_to_every_row(tmp_path):
    rows = "k,K_c,6.42,-,Table 2,,printed,reproduce,\nt,time,200,ms,Sec. 4,,printed,reproduce,\n"
    conv = "convention,value,rows,note\nprint,either,k,the paper truncates K_c\ntrailing_zeros,placeholder,t,one figure\n"
    c = _one(tmp_path, "", rows, {"conventions.csv": conv})
    c.check("k", 6.4276)  # truncated to 6.42
    c.check("t", 240.0)  # 200 read to one figure: 150 to 250
    assert c["k"].status == "reproduced" and c["t"].status == "reproduced"
    assert c["k"].tolerance_text() == "±0.005 (printed, either)"
    (tmp_path / "conventions.csv").unlink()
    plain = _one(tmp_path, "", rows)
    plain.check("k", 6.4276)
    plain.check("t", 240.0)
    assert plain["k"].status == plain["t"].status == "FAILED"  # rounding and significant zeros by default
    head = "id,quantity,published,unit,source,tolerance,basis,expect,passage,note,convention\n"
    (tmp_path / "claims.csv").write_text(head + "k,K_c,6.42,-,Table 2,,printed,reproduce,,rounded here,truncation\n")
    with pytest.raises(ClaimsError, match="not stricter than the paper's 'rounding'"):
        Claims("99-test", tmp_path / "claims.csv")


def test_hygiene_is_refused_on_load(tmp_path):
    with pytest.raises(ClaimsError, match="points to another row .* same_as is empty"):
        load_claims(write(tmp_path, "a,q,1,-,T,,printed,unavailable,printed again; counted there\n"))
    with pytest.raises(ClaimsError, match="extraction error is blamed without evidence"):
        load_claims(write(tmp_path, "a,q,1,-,T,,printed,unavailable,the digit is garbled\n"))
    ok = load_claims(write(tmp_path, "a,q,1,-,T,,printed,unavailable,garbled; other copy: Sec. 2 prints 2\n"))
    assert ok[0].expect == "unavailable"
    head = "id,quantity,published,unit,source,tolerance,basis,expect,passage,note,same_as\n"
    (tmp_path / "s.csv").write_text(head + "a,q,1,-,T,,printed,reproduce,,,\nb,q,1,-,T,,printed,unavailable,,again,a\n")
    with pytest.raises(ClaimsError, match="same_as 'a': the two rows expect"):
        load_claims(tmp_path / "s.csv")
    (tmp_path / "s.csv").write_text(head + "a,q,1,-,T,,printed,reproduce,,,z\n")
    with pytest.raises(ClaimsError, match="same_as 'z' is not another claim"):
        load_claims(tmp_path / "s.csv")


def test_same_as_rows_take_the_status_and_count_once(tmp_path):
    head = "id,quantity,published,unit,source,tolerance,basis,expect,passage,note,same_as\n"
    (tmp_path / "claims.csv").write_text(
        head + "a,q,150,Hz,Sec. 4,,printed,discrepancy,,150 Hz is not a running-speed order.,\n"
        "b,q,150,Hz,Abstract,,printed,discrepancy,,the abstract repeats it,a\n")
    c = Claims("99-test", tmp_path / "claims.csv")
    c.check("a", 100.0)
    assert c["b"].status == "discrepancy" and c.evidence_counts()["contradiction"] == 1
    assert c.counts()["discrepancy"] == 1 and c["b"].to_dict()["same_as"] == "a"
    c.check("b", 150.0)  # its own check must agree with the row it repeats
    assert c["b"].status == "FAILED" and "the row it repeats" in c["b"].reason


def test_calibration_outside_its_range_is_a_finding(tmp_path):
    rows = ("peak,peak power,3.6,kW,Fig. 5,,reconstruction,reproduce,Calibration target: the friction is fitted.,,,\n"
            "eff,efficiency,0.2,-,Fig. 6,abs:0.02,reconstruction,reproduce,computed on the fitted engine,,,fric\n")
    head = "id,quantity,published,unit,source,tolerance,basis,expect,note,passage,same_as,rests_on\n"
    cal = ("name,quantity,unit,low,high,source,targets,note\n"
           "fric,friction mean effective pressure,kPa,50,200,Heywood (1988) ch. 13,peak,\n")
    (tmp_path / "claims.csv").write_text(head + rows)
    (tmp_path / "calibrations.csv").write_text(cal)
    box = [0.19, 0.2, 0.21, 0.2]
    c = Claims("99-test", tmp_path / "claims.csv")
    c.calibration("fric", [120.0, 150.0, 480.0])  # plausible in 2 of 3 samples
    c.check("peak", 3.6)
    c.check("eff", 0.2, robustness=_rob(box))
    assert c["peak"].status == "reproduced" and c["peak"].evidence == "calibration" and c["eff"].status == "reproduced"
    c = Claims("99-test", tmp_path / "claims.csv")
    c.calibration("fric", [480.0, 600.0])  # never plausible: the target is a robust disagreement
    c.check("peak", 3.6)
    c.check("eff", 0.2, robustness=_rob(box))
    assert c["peak"].outcome == "discrepancy" and c["peak"].to_dict()["calibration"]["share"] == 0.0
    assert c["eff"].outcome == "inconclusive" and "held=" in c["eff"].reason  # not shown with plausible friction
    c = Claims("99-test", tmp_path / "claims.csv")
    c.calibration("fric", [480.0])
    c.check("peak", 3.6)
    c.check("eff", 0.2, robustness=_rob(box), held=_rob([0.05, 0.06, 0.07, 0.06], search={"method": "s"}))
    assert c["eff"].share == 0.0 and c["eff"].outcome == "discrepancy"
    with pytest.raises(ClaimsError, match="rests_on 'nope' is not a calibration"):
        (tmp_path / "claims.csv").write_text(head + rows.replace(",fric\n", ",nope\n"))
        Claims("99-test", tmp_path / "claims.csv")


def test_robustness_record_is_validated():
    with pytest.raises(ValueError, match="needs \\[low, high, why\\]"):
        Robustness(inputs={"x": [0, 1]}, samples=4, central=0.5, range=(0, 1))
    with pytest.raises(ValueError, match="nothing was varied"):
        Robustness(inputs={}, samples=4, central=0.5, range=(0, 1))
    with pytest.raises(ValueError, match="exactly one of range"):
        Robustness(inputs={"x": [0, 1, "why"]}, samples=4, central=0.5, range=(0, 1), fraction=0.5)
    with pytest.raises(ValueError, match="min <= max"):
        Robustness(inputs={"x": [0, 1, "why"]}, samples=4, central=0.5, range=(1, 0))
    with pytest.raises(ValueError, match="one label per value"):
        Robustness(inputs={"x": [0, 1, "why"]}, samples=2, central=0.5, range=(0, 1), values=(0, 1), labels=("a",))


def test_joint_witnesses_need_every_claim_at_the_same_sample(tmp_path):
    c = Claims("99-test", write(tmp_path, "a,a,1.0,-,T,abs:0.2,reconstruction,reproduce,demo\n"
                                           "b,b,-1.0,-,T,abs:0.2,reconstruction,reproduce,demo\n"))
    res = sweep(lambda x: {"a": x, "b": x}, [Uniform("x", -2, 2, "demo")], samples=64, processes=1)
    assert len(c.joint_witnesses(res, {"a": "a"})) > 0 and len(c.joint_witnesses(res, {"b": "b"})) > 0
    assert c.joint_witnesses(res, {"a": "a", "b": "b"}).empty
    assert evidence_counts([{"status": "discrepancy", "basis": "printed"}])["contradiction"] == 1


def test_the_record_gives_the_range_in_the_reading_that_decides(tmp_path):
    """Where readings split the box, the range a reader sees is the one of the reading the verdict is judged in."""
    c = _one(tmp_path, "reproduce")
    labels = ("g = b", "g = a", "g = b", "g = a", "g = a")
    c.check("r", 0.016, robustness=_rob([0.05, 0.0159, 0.06, 0.0161, 0.016], labels=labels,
                                        readings={"g": [["a", "b"], "two readings"]}, names=("g",)))
    rec = c["r"].to_dict()
    assert c["r"].reading == "g = a" and rec["status"] == "reproduced"
    assert rec["robustness"]["range"] == [0.0159, 0.06] and rec["robustness"]["reading_range"] == [0.0159, 0.0161]
