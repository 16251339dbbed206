"""The reader's text, before any build: lines MyST would swallow, verdict history on paper pages, and the words
the verdict box uses (singular and plural, one vocabulary)."""

import json
import re
from pathlib import Path

import pytest
from mechrepro.book.evidence import EVIDENCE, EVIDENCE_SHORT, GLOSSARY, evidence_label
from mechrepro.book.render import verdict_html

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
PAGES = sorted((ROOT / "book").glob("*.md"))
HISTORY = re.compile(r"(?i)\b(?:what changed|previous version|earlier version|verdicts changed|an earlier note|"
                     r"this version)\b")


def _markdown(path: Path) -> list[str]:
    if path.suffix == ".md":
        return [path.read_text(encoding="utf-8")]
    nb = json.loads(path.read_text(encoding="utf-8"))
    return ["".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown"]


@pytest.mark.parametrize("path", NOTEBOOKS + PAGES, ids=lambda p: p.name)
def test_no_prose_line_is_lost_to_a_leading_percent(path):
    """A Markdown line that starts with '%' is a MyST comment: the sentence it ends vanishes from the page."""
    for text in _markdown(path):
        in_code = False
        for line in text.splitlines():
            if line.lstrip().startswith(("```", "~~~")):
                in_code = not in_code
            assert in_code or not line.startswith("%"), f"{path.name}: a line starts with '%': {line[:60]!r}"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_paper_pages_state_current_verdicts_only(path):
    """The history of verdicts lives in the changelog; a first-time reader sees the current verdicts."""
    for text in _markdown(path):
        hit = HISTORY.search(text)
        assert hit is None, f"{path.name}: verdict history on the page: {text[max(0, hit.start() - 40):hit.end() + 40]!r}"


def test_counts_take_the_singular_for_one():
    one = [{"id": f"r{k}", "status": "discrepancy", "basis": b, "published": "1", "reproduced": 2.0, "quantity": "q",
            "source": "T", "note": "why."} for k, b in enumerate(("printed", "reconstruction"))]
    box = verdict_html(one, "99-demo", "Verdict")
    assert "1</strong> <a" in box and "contradiction in the paper" in box and "robust disagreement of our" in box
    assert not re.search(r"<strong>1</strong>\s*(?:<a[^>]*>)?(?:contradictions|robust disagreements)", box)
    assert evidence_label("calibration", 2) == "calibration targets" and evidence_label("calibration", 1) == (
        "calibration target")


def test_one_vocabulary():
    """Every evidence class has a short name in the glossary (table heads, chips and the glossary agree)."""
    for k in EVIDENCE:
        one, _ = EVIDENCE_SHORT[k]
        assert one in GLOSSARY or one == "FAILED" or one in ("reproduced",), f"{one!r} is not in the glossary"


def test_a_calibration_targets_finding_names_its_fit_not_a_sweep_of_itself():
    """A target the fit is made to match has a degenerate swept range; its verdict rests on the fit's plausibility."""
    rec = {"id": "t", "status": "discrepancy", "basis": "reconstruction", "published": "3.6", "reproduced": 3.6,
           "quantity": "peak power", "unit": "kW", "source": "Sec. 3", "note": "Calibration target.", "share": 0.0,
           "robustness": {"central": 3.6, "range": [3.6, 3.6]},
           "calibration": {"name": "f", "quantity": "friction", "unit": "kPa", "low": 50.0, "high": 200.0,
                           "fits": [260.0, 700.0], "share": 0.0, "samples": 3}}
    box = verdict_html([rec], "99-demo", "Verdict")
    assert "swept 3.6 to 3.6" not in box and "260 to 700 kPa" in box, box


def test_a_findings_more_holds_only_what_its_line_does_not_say():
    rec = {"id": "t", "status": "discrepancy", "basis": "printed", "published": "1.0", "reproduced": 2.0,
           "quantity": "q", "unit": "m", "source": "Table 1", "note": "Eq. 3 gives 2.0. The input is rounded."}
    box = verdict_html([rec], "99-demo", "Verdict")
    line = box[box.index('<ul class="mr-findings">'):]
    assert line.count("Eq. 3 gives 2.0.") == 1 and "<p>The input is rounded.</p>" in line, line
    assert "of 1 checkable claim, 1 rests on" in box


@pytest.mark.parametrize("folder", sorted(p.parent for p in (ROOT / "data").glob("*/conclusions.csv")),
                         ids=lambda p: p.name)
def test_every_conclusion_names_rows_of_its_paper(folder):
    """A verdict's first sentence is computed from the rows a conclusion names: a misspelt id would drop one."""
    import csv

    with (folder / "claims.csv").open(encoding="utf-8", newline="") as fh:
        ids = {row["id"] for row in csv.DictReader(fh)}
    with (folder / "conclusions.csv").open(encoding="utf-8", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert rows, f"{folder.name}: no conclusion"
    for row in rows:
        named = [i.strip() for col in ("claims", "caveats") for i in (row.get(col) or "").split(";") if i.strip()]
        assert row["claims"].strip(), f"{folder.name}: {row['conclusion']!r} names no claim"
        assert set(named) <= ids, f"{folder.name}: {row['conclusion']!r} names {sorted(set(named) - ids)}"


def test_a_caveat_qualifies_a_conclusion_in_words():
    recs = [{"id": "a", "status": "reproduced", "basis": "printed", "published": "2", "quantity": "q"},
            {"id": "b", "status": "discrepancy", "basis": "equations", "published": "3", "reproduced": 4.0,
             "quantity": "the settling time", "source": "Sec. 5", "note": "Eq. 5 gives 4."}]
    from mechrepro.book.render import bottom_line

    first = bottom_line(recs, [{"conclusion": "it works", "claims": "a", "caveats": "b"}])[0]
    assert first.endswith("qualified by a contradiction: the settling time (Sec. 5)."), first
