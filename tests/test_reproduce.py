"""The notebook runner and the site builder: arguments, parameter checks, the cache, robustness
reruns, claims comparison and real runs of tiny synthetic notebooks (a few seconds each)."""

import json
import os
import sys

import nbformat
import pytest
from mechrepro.book import cache as nbcache
from mechrepro.book import parameters as prm
from mechrepro.book import reproduce
from mechrepro.book import site as book

HEADER = "id,quantity,published,unit,source,tolerance,basis,expect,note,passage\n"
CLAIMS_CSV = "a,q,29.91,%,T,,printed,reproduce,\nb,q,1,-,T,,printed,discrepancy,typo\n"


def make_root(tmp_path, cells, claims=CLAIMS_CSV, parameters="claims_dir = None"):
    """A minimal book: _config.yml, one notebook, its claims."""
    tmp_path.mkdir(parents=True, exist_ok=True)
    (tmp_path / "_config.yml").write_text("title: t\n")
    (tmp_path / "notebooks").mkdir(exist_ok=True)
    (tmp_path / "data" / "99-test").mkdir(parents=True, exist_ok=True)
    (tmp_path / "data" / "99-test" / "claims.csv").write_text(HEADER + claims)
    (tmp_path / "environment.txt").write_text("numpy==1\n")
    nb = nbformat.v4.new_notebook()
    param = nbformat.v4.new_code_cell(parameters)
    param.metadata["tags"] = ["parameters"]
    nb.cells = [param] + [nbformat.v4.new_code_cell(c) for c in cells]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    nbformat.write(nb, tmp_path / "notebooks" / "99-test.ipynb")
    return tmp_path


CHECKS = [
    "from mechrepro.book.claims import Claims\n"
    "c = Claims('99-test', '../data/99-test/claims.csv', claims_dir)\n"
    "c.check('a', 29.914)\nc.check('b', 2)\nc.report()"
]


def test_select_papers(tmp_path):
    root = make_root(tmp_path, [])
    assert reproduce.select_papers(root, []) == ["99-test"]
    assert reproduce.select_papers(root, ["99"]) == ["99-test"]
    assert reproduce.select_papers(root, ["notebooks/99-test.ipynb"]) == ["99-test"]
    with pytest.raises(ValueError, match="paper '42' has no notebook; available: 99-test"):
        reproduce.select_papers(root, ["42"])
    assert reproduce.find_root(root / "notebooks") == root.resolve()


def test_parse_value():
    assert reproduce.parse_value("0.1") == 0.1
    assert reproduce.parse_value("3") == 3
    assert reproduce.parse_value("true") is True
    assert reproduce.parse_value("none") is None
    assert reproduce.parse_value("TSS") == "TSS"


def test_compare_claims(tmp_path):
    csv = tmp_path / "claims.csv"
    csv.write_text(HEADER + "a,q,1,-,T,,printed,reproduce,\nb,q,2,-,T,,printed,reproduce,\n")
    report = tmp_path / "r.json"
    report.write_text(json.dumps([{"id": "a", "status": "reproduced"},
                                  {"id": "x", "status": "reproduced"}]))
    problems, counts = reproduce.compare_claims(csv, report)
    assert "b: missing from the report" in problems
    assert any(p.startswith("x: in the report but not in") for p in problems)
    assert counts == {"reproduced": 1}
    problems, _ = reproduce.compare_claims(csv, tmp_path / "none.json")
    assert "no claims report written" in problems[0]


# ---- parameters -------------------------------------------------------------------------------

CELL = """\
alpha = 0.05  # significance level
teeth = 34  # number of teeth
window = "hann"  # window of the spectra
gauge = True  # pressures are gauge pressures
c_w = None  # specific heat; None: from the table
ambient = (20.0, 30.0)  # range, degrees C
scale = 2 * alpha
root = ".."  # the book's root
claims_dir = None  # where the claims go
"""


def test_parameters_cell_is_read_without_running_it():
    params = prm.parse_parameters_source(CELL)
    assert list(params) == ["alpha", "teeth", "window", "gauge", "c_w", "ambient", "scale", "root", "claims_dir"]
    assert params["alpha"].type_name == "float" and params["alpha"].help == "significance level"
    assert params["teeth"].type_name == "int" and params["gauge"].type_name == "bool"
    assert params["scale"].type_name == "expression" and params["scale"].default == "2 * alpha"
    table = prm.describe(params)
    assert "  teeth    int    34            number of teeth" in table and "(root, claims_dir: set by the runner)" in table
    with pytest.raises(prm.ParameterError, match="not valid Python"):
        prm.parse_parameters_source("alpha = = 1")


@pytest.mark.parametrize("name, text, value", [
    ("alpha", "0.01", 0.01), ("alpha", "1", 1.0), ("alpha", "1e-3", 1e-3), ("teeth", "35", 35),
    ("teeth", "-2", -2), ("window", "1", "1"), ("window", "flattop", "flattop"), ("gauge", "FALSE", False),
    ("c_w", "4.18", 4.18), ("c_w", "none", None), ("c_w", "TSS", "TSS"), ("c_w", "(1, 2)", (1, 2)),
    ("ambient", "(18, 32)", (18.0, 32.0)), ("ambient", "[18, 32]", (18.0, 32.0)), ("scale", "0.2", 0.2),
])
def test_values_take_the_type_of_the_default(name, text, value):
    got = prm.coerce(prm.parse_parameters_source(CELL)[name], text)
    assert got == value and type(got) is type(value)


@pytest.mark.parametrize("name, text, message", [
    ("alpha", "abc", "'alpha' takes a float (default 0.05), not 'abc'"),
    ("alpha", "nan", "takes a finite float"), ("teeth", "34.5", "'teeth' takes an int (default 34)"),
    ("gauge", "yes", "takes a bool (true or false)"), ("ambient", "20", "takes a tuple"),
    ("ambient", "('a', 'b')", "a tuple of numbers"),
])
def test_a_value_of_the_wrong_type_is_refused(name, text, message):
    with pytest.raises(prm.ParameterError, match=message.replace("(", r"\(").replace(")", r"\)")):
        prm.coerce(prm.parse_parameters_source(CELL)[name], text)


def test_check_parameters_names_the_valid_ones():
    params = prm.parse_parameters_source(CELL)
    assert prm.check_parameters(params, [("alpha", "0.1"), ("teeth", "20")], "nb") == {"alpha": 0.1, "teeth": 20}
    with pytest.raises(prm.ParameterError) as err:
        prm.check_parameters(params, [("alpah", "0.01"), ("claims_dir", "/tmp")], "nb")
    text = str(err.value)
    assert "nb has no parameter 'alpah' (did you mean 'alpha'?)" in text
    assert "'claims_dir' is set by the runner" in text
    assert "alpha" in text and "0.05" in text and "significance level" in text


def test_a_mistyped_parameter_exits_2_before_anything_runs(tmp_path, capsys):
    root = make_root(tmp_path, CHECKS, parameters="alpha = 0.05  # level\nclaims_dir = None")
    assert reproduce.main(["--root", str(root), "99", "-p", "alpah", "0.01"]) == 2
    err = capsys.readouterr().err
    assert "99-test has no parameter 'alpah' (did you mean 'alpha'?)" in err and "alpha  float  0.05" in err
    assert reproduce.main(["--root", str(root), "99", "-p", "alpha", "0,01"]) == 2
    assert "'alpha' takes a float (default 0.05), not '0,01'" in capsys.readouterr().err
    assert not (root / "_build" / "executed").exists(), "nothing may run before the parameters are checked"
    with pytest.raises(prm.ParameterError, match="no parameter 'beta'"):  # the API checks names too
        reproduce.run(root, ["99-test"], root / "_build", {"beta": 1}, jobs=1, progress=False)
    assert reproduce.main(["--root", str(root), "--list-parameters", "99"]) == 0
    out = capsys.readouterr().out
    assert "parameters of 99-test" in out and "alpha  float  0.05     level" in out


# ---- running ----------------------------------------------------------------------------------

def test_run_a_notebook_and_detect_failures(tmp_path, capsys):
    root = make_root(tmp_path, CHECKS)
    assert reproduce.main(["--root", str(root)]) == 0
    out = capsys.readouterr().out
    assert "99-test" in out and "ran" in out and "1 reproduced, 1 discrepancy" in out
    executed = nbformat.read(root / "_build" / "executed" / "99-test.ipynb", as_version=4)
    assert any(c.get("outputs") for c in executed.cells)

    # a parameter that changes a claim's outcome makes the run fail, naming the claim
    (tmp_path / "second").mkdir()
    make_root(tmp_path / "second", [CHECKS[0].replace("c.check('a', 29.914)", "c.check('a', 29.93)")])
    assert reproduce.main(["--root", str(tmp_path / "second"), "--no-progress"]) == 1
    out = capsys.readouterr().out
    assert "a: status FAILED, expected reproduced (does not reproduce)" in out


def test_a_raising_notebook_fails_with_its_cell(tmp_path, capsys):
    root = make_root(tmp_path, ["raise ValueError('part P7 has 2 replicates')"])
    assert reproduce.main(["--root", str(root), "--no-progress"]) == 1
    assert "raised ValueError: part P7 has 2 replicates" in capsys.readouterr().out
    assert not (root / "_build" / "cache" / "99-test").exists(), "a raising notebook is not cached"


def test_no_machine_path_in_the_executed_notebook_and_quiet_output(tmp_path, capfd):
    root = make_root(tmp_path, CHECKS + ["import os\nprint(os.environ['PYTHONHASHSEED'], os.environ['OMP_NUM_THREADS'])"])
    assert reproduce.main(["--root", str(root)]) == 0
    out, err = capfd.readouterr()
    assert "TCP without encryption" not in out + err and "Passed unknown parameter" not in out + err
    assert [line for line in out.splitlines() if line.startswith("99-test")] == [
        line for line in out.splitlines() if "99-test" in line and "ran" in line]
    text = (root / "_build" / "executed" / "99-test.ipynb").read_text()
    assert str(tmp_path) not in text, "no absolute path of this machine in the executed notebook"
    nb = nbformat.read(root / "_build" / "executed" / "99-test.ipynb", as_version=4)
    injected = [c for c in nb.cells if "injected-parameters" in c.metadata.get("tags", [])]
    assert 'claims_dir = "../_build/claims"' in injected[0].source
    assert nb.cells[-1].outputs[0]["text"].split() == ["0", os.environ.get("OMP_NUM_THREADS", "1")]


def test_claims_folder_from_the_environment(tmp_path):
    """A notebook without a claims_dir parameter finds the folder in MECHREPRO_CLAIMS_DIR."""
    cells = ["import os\n" + CHECKS[0].replace("claims_dir)", "os.environ['MECHREPRO_CLAIMS_DIR'])")]
    root = make_root(tmp_path, cells, parameters="x = 1")
    assert reproduce.main(["--root", str(root), "--no-progress"]) == 0
    assert (root / "_build" / "claims" / "99-test.json").is_file()


def test_a_second_run_into_the_same_build_waits_for_the_first(tmp_path):
    """Two runs into one build folder (two `make test` in one clone) take turns instead of mixing files."""
    import threading

    said, waiting, done = [], threading.Event(), threading.Event()

    def say(line):
        said.append(line)
        waiting.set()

    def second():
        with reproduce._BuildLock(tmp_path, say):
            done.set()

    with reproduce._BuildLock(tmp_path, print):
        t = threading.Thread(target=second)
        t.start()
        assert waiting.wait(60) and not done.is_set()
    t.join(60)
    assert done.is_set() and said == [f"waiting for another run that is using {tmp_path} ..."]


# ---- the cache --------------------------------------------------------------------------------

def _parts(root, params=None, library=None):
    return nbcache.key_parts(root, "99-test", params or {"claims_dir": "../_build/claims"}, library=library)


def test_each_part_of_the_key_changes_it(tmp_path, monkeypatch):
    root = make_root(tmp_path / "book", CHECKS)
    lib = tmp_path / "lib" / "mechrepro"
    lib.mkdir(parents=True)
    (lib / "model.py").write_text("x = 1\n")
    base = _parts(root, library=lib)
    assert _parts(root, library=lib) == base, "the key is a function of the content"
    (lib / "__pycache__").mkdir()
    (lib / "__pycache__" / "model.cpython-311.pyc").write_bytes(b"\0")
    assert _parts(root, library=lib) == base, "byte-compiled files are not source"

    (lib / "model.py").write_text("x = 2\n")
    assert _parts(root, library=lib).changed(base.as_dict()) == ["library"]
    (lib / "model.py").write_text("x = 1\n")
    (root / "data" / "99-test" / "table1.csv").write_text("a\n1\n")
    assert _parts(root, library=lib).changed(base.as_dict()) == ["data"]
    (root / "data" / "99-test" / "table1.csv").unlink()
    (root / "environment.txt").write_text("numpy==2\n")
    assert _parts(root, library=lib).changed(base.as_dict()) == ["environment"]
    (root / "environment.txt").write_text("numpy==1\n")
    assert _parts(root, {"claims_dir": "../_build/claims", "alpha": 0.1}, library=lib).changed(
        base.as_dict()) == ["parameters"]
    assert _parts(root, {"claims_dir": "../_build/claims", "alpha": 1}, library=lib) != _parts(
        root, {"claims_dir": "../_build/claims", "alpha": 1.0}, library=lib), "1 and 1.0 are different runs"
    monkeypatch.setattr(sys, "version", sys.version + " (another build)")
    assert _parts(root, library=lib).changed(base.as_dict()) == ["python"]
    monkeypatch.undo()
    nb = root / "notebooks" / "99-test.ipynb"
    nb.write_text(nb.read_text().replace("29.914", "29.912"))
    assert _parts(root, library=lib).changed(base.as_dict()) == ["notebook"]


def test_cache_entry_round_trip_and_corruption(tmp_path):
    root = make_root(tmp_path, [])
    store = nbcache.NotebookCache(tmp_path / "cache")
    parts = _parts(root)
    assert store.lookup("99-test", parts) == (None, "not cached yet")
    executed, claims = tmp_path / "e.ipynb", tmp_path / "c.json"
    executed.write_text("{}")
    claims.write_text("[]")
    entry = store.store("99-test", parts, executed, claims=claims, artifacts=None, seconds=1.5)
    found, why = store.lookup("99-test", parts)
    assert found is not None and found.seconds == 1.5 and why == ""
    other = _parts(root, {"claims_dir": "x"})
    assert store.lookup("99-test", other) == (None, "parameters changed")
    (entry.path / "executed.ipynb").write_text('{"cells": [')  # truncated by a crash
    found, why = store.lookup("99-test", parts)
    assert found is None and "executed.ipynb missing or altered" in why and not entry.path.exists()
    entry = store.store("99-test", parts, executed, claims=claims, artifacts=None, seconds=1.5)
    (entry.path / "entry.json").write_text("not json")
    found, why = store.lookup("99-test", parts)
    assert found is None and "entry.json unreadable" in why
    for i in range(nbcache.KEEP + 3):  # old entries are pruned
        store.store("99-test", _parts(root, {"i": i}), executed, claims=claims, artifacts=None, seconds=1.0)
    assert len(list((tmp_path / "cache" / "99-test").iterdir())) == nbcache.KEEP


def _state(out):
    return [line.split()[1] for line in out.splitlines() if line.startswith("99-test")]


def test_unchanged_notebooks_come_from_the_cache(tmp_path, capsys):
    root = make_root(tmp_path, CHECKS)
    args = ["--root", str(root)]
    assert reproduce.main(args) == 0
    assert _state(capsys.readouterr().out) == ["ran"]
    for leftover in ("executed", "claims"):  # restored, not merely left in place
        for f in (root / "_build" / leftover).iterdir():
            f.unlink()
    assert reproduce.main(args) == 0
    out = capsys.readouterr().out
    assert _state(out) == ["cached"] and "0 ran, 1 from the cache" in out and "1 reproduced, 1 discrepancy" in out
    assert (root / "_build" / "executed" / "99-test.ipynb").is_file()
    assert (root / "_build" / "claims" / "99-test.json").is_file()

    assert reproduce.main(args + ["--force"]) == 0
    out = capsys.readouterr().out
    assert _state(out) == ["ran"] and "(forced)" in out

    nb = root / "notebooks" / "99-test.ipynb"  # an edited notebook reruns
    nb.write_text(nb.read_text().replace("29.914", "29.912"))
    assert reproduce.main(args) == 0
    out = capsys.readouterr().out
    assert _state(out) == ["ran"] and "(notebook changed)" in out

    (root / "data" / "99-test" / "claims.csv").write_text(HEADER + CLAIMS_CSV + "c,q,1,-,T,,printed,unavailable,n\n")
    assert reproduce.main(args) == 0  # so does one whose data changed
    assert "(data changed)" in capsys.readouterr().out

    for entry in (root / "_build" / "cache" / "99-test").iterdir():  # a corrupted entry reruns
        (entry / "claims.json").write_text("[]")
    assert reproduce.main(args) == 0
    out = capsys.readouterr().out
    assert _state(out) == ["ran"] and "cache entry unusable (claims.json missing or altered)" in out

    assert reproduce.main(args + ["--no-cache"]) == 0
    assert _state(capsys.readouterr().out) == ["ran"]


# ---- robustness ------------------------------------------------------------------------------

SAMPLED = [
    "from mechrepro.book.claims import Claims\n"
    "c = Claims('99-test', '../data/99-test/claims.csv', claims_dir)\n"
    "c.check('a', 29.914 if robustness_samples < LIMIT else 29.93)\nc.check('b', 2)\nc.report()"
]


def test_robustness_reports_a_verdict_that_changes(tmp_path, capsys):
    params = "robustness_samples = 8  # samples of the sweep\nclaims_dir = None"
    stable = make_root(tmp_path / "stable", [SAMPLED[0].replace("LIMIT", "1000")], parameters=params)
    assert reproduce.main(["--root", str(stable), "--robustness"]) == 0
    out = capsys.readouterr().out
    assert "0 verdicts changed" in out
    executed = nbformat.read(stable / "_build" / "robustness" / "executed" / "99-test.ipynb", as_version=4)
    assert "robustness_samples = 32" in executed.cells[1].source

    fragile = make_root(tmp_path / "fragile", [SAMPLED[0].replace("LIMIT", "20")], parameters=params)
    assert reproduce.main(["--root", str(fragile), "--robustness", "--no-progress"]) == 1
    out = capsys.readouterr().out
    assert "CHANGED 99-test: a: reproduced -> discrepancy" in out and "1 verdicts changed" in out
    # the default run is left as it was, in the normal build
    assert json.loads((fragile / "_build" / "claims" / "99-test.json").read_text())[0]["status"] == "reproduced"

    # -p robustness_samples sets the base of the factor
    assert reproduce.main(["--root", str(fragile), "--robustness", "-p", "robustness_samples", "2",
                           "--factor", "2"]) == 0

    plain = make_root(tmp_path / "plain", CHECKS)
    assert reproduce.main(["--root", str(plain), "--robustness"]) == 0
    assert "no selected notebook has a robustness_samples parameter" in capsys.readouterr().out


def test_other_parameters_list_the_verdicts_that_change_and_exit_0(tmp_path, capsys):
    """A rerun with other parameters is a question, not a failure: it names the verdicts that move."""
    params = "robustness_samples = 8  # samples of the sweep\nclaims_dir = None"
    root = make_root(tmp_path, [SAMPLED[0].replace("LIMIT", "20")], parameters=params)
    assert reproduce.main(["--root", str(root), "-p", "robustness_samples", "64", "--no-progress"]) == 0
    out = capsys.readouterr().out
    assert "CHANGED 99-test: a: reproduced -> discrepancy" in out and "1 verdicts change with" in out
    # the default run, which the site shows, is untouched; the other one is kept apart
    assert json.loads((root / "_build" / "claims" / "99-test.json").read_text())[0]["status"] == "reproduced"
    assert (root / "_build" / "parameters" / "claims" / "99-test.json").is_file()
    # a default run that fails its expectations still fails
    broken = make_root(tmp_path / "broken", [SAMPLED[0].replace("LIMIT", "2")], parameters=params)
    assert reproduce.main(["--root", str(broken), "-p", "robustness_samples", "1", "--no-progress"]) == 1
    assert "FAILED: 99-test" in capsys.readouterr().err


def test_a_status_set_by_hand_is_caught(tmp_path):
    """The runner recomputes each status from its record: a notebook cannot set one the record does not give."""
    root = make_root(tmp_path, [])
    rec = {"id": "a", "expect": "reproduce", "status": "reproduced", "outcome": "reproduced", "basis": "reconstruction",
           "share": 0.2, "robustness": {"reachable": True, "searched": False}}
    other = {"id": "b", "expect": "discrepancy", "status": "discrepancy", "outcome": "discrepancy", "basis": "printed"}
    (tmp_path / "report.json").write_text(json.dumps([rec, other]))
    problems, _ = reproduce.compare_claims(root / "data" / "99-test" / "claims.csv", tmp_path / "report.json")
    assert any("its record gives FAILED" in p for p in problems)


# ---- the site builder -------------------------------------------------------------------------

def test_scoreboard_markdown(tmp_path):
    (tmp_path / "99-test.json").write_text(json.dumps([
        {"id": "a", "status": "reproduced", "basis": "printed", "quantity": "q", "source": "T", "note": "",
         "published": "1", "reproduced": 1.0},
        {"id": "b", "status": "discrepancy", "basis": "printed", "quantity": "q", "source": "Table 2",
         "note": "A typo. More.", "published": "2.5", "reproduced": 2.7},
        {"id": "c", "status": "discrepancy", "basis": "reconstruction", "quantity": "q", "source": "Fig. 6",
         "note": "Run-up not printed.", "published": "0.016", "reproduced": 0.0176},
    ]))
    md = book.scoreboard_markdown(tmp_path, ["99-test"], {"99-test": "Test paper"})
    # columns: the classes that occur (reproduced, contradictions and disagreements always), then the total
    assert ("<th>paper</th><th>repro&shy;duced</th><th>contra&shy;dictions</th><th>robust disagree&shy;ments</th>"
            "<th>total</th>") in md
    assert ('<a href="../notebooks/99-test.html#claims-99-test">99 test</a></td><td class="mr-num" '
            'data-label="reproduced">1</td>') in md and 'data-label="total">3</td>' in md
    assert ('- 99: <a class="mr-claim-link" href="../notebooks/99-test.html#claim-99-test-b">q</a> '
            "(Table 2): printed 2.5, ours 2.70. A typo.") in md
    assert "{doc}`findings report <findings/99-test>`" in md
    assert "### Contradictions in the paper's own numbers (1)" in md
    assert "### Robust disagreements of our reconstruction (1)" in md
    with pytest.raises(FileNotFoundError, match="no claims report"):
        book.scoreboard_markdown(tmp_path, ["98-none"], {})


def _report(tmp_path, paper, statuses):
    recs = [{"id": f"c{i}", "status": s, "quantity": "q", "source": "T", "note": "First. Second.", "published": "1.25",
             "reproduced": 1.2504, "tolerance": "±0.005 (printed, rounding)", "basis": "equations"}
            for i, s in enumerate(statuses)]
    (tmp_path / f"{paper}.json").write_text(json.dumps(recs))


def test_headline_and_papers_are_computed(tmp_path):
    _report(tmp_path, "02-x", ["reproduced", "reproduced", "discrepancy", "unavailable"])
    _report(tmp_path, "05-y", ["reproduced", "FAILED"])
    reports = book.load_reports(tmp_path, ["02-x", "05-y"])
    head = book.headline_markdown(reports)
    assert "2 of the seven papers" in head and "6 published claims" in head
    assert "Of the 5 that can be recomputed, **3 are reproduced**" in head and "**1 FAILED**" in head
    assert "**1 contradiction** of the papers' own numbers or equations" in head  # singular for one
    assert "**0 robust disagreements** of our reconstruction" in head and "**0 inconclusive**" in head
    csv = tmp_path / "papers.csv"
    csv.write_text("slug,title,bibkey\n02-x,Paper X,key-x\n03-z,Paper Z,\n")
    (tmp_path / "references.bib").write_text("@article{key-x,\n  author = {A. Author},\n  title = {Paper X}\n}\n")
    table = book.papers_markdown(csv, reports)
    assert "| 02 | Paper X {cite:p}`key-x` | {doc}`Page <../notebooks/02-x>`: 2 of 3 checkable" in table
    (tmp_path / "references.bib").write_text("@misc{key-x,\n  title = {Paper X}\n}\n")  # no author: no cite
    assert "| 02 | Paper X | {doc}" in book.papers_markdown(csv, reports)
    assert "| 03 | Paper Z | not reproduced yet |" in table


def test_worked_example_comes_from_a_report(tmp_path):
    _report(tmp_path, "02-x", ["reproduced"])
    text = book.example_markdown(book.load_reports(tmp_path, ["02-x"]))
    assert "`1.25`" in text and "1.2504" in text and "±0.005" in text and "1.26 would not be" in text


def test_scoreboard_chart_is_deterministic(tmp_path):
    _report(tmp_path, "02-x", ["reproduced", "discrepancy"])
    reports = book.load_reports(tmp_path, ["02-x"])
    a = book.scoreboard_chart(reports, tmp_path / "a.svg").read_bytes()
    b = book.scoreboard_chart(reports, tmp_path / "b.svg").read_bytes()
    assert a == b and b"<svg" in a
