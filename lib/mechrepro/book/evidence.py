"""The vocabulary of verdicts, shared by the claims machinery and the pages that show it.

Printed numbers and tolerances (:func:`parse_printed`, :func:`parse_tolerance`), a paper's print
convention (:class:`Conventions`), the evidence classes (:data:`EVIDENCE`) and the one rule that turns
a sweep into a verdict (:func:`verdict_from_share`). :mod:`mechrepro.book.claims` judges claims with
them; :mod:`mechrepro.book.render` and :mod:`mechrepro.book.site` only display; neither of those two
imports the other's internals.
"""

from __future__ import annotations

import csv
import math
import re
from dataclasses import dataclass
from decimal import Decimal, InvalidOperation
from pathlib import Path

__all__ = ["CONVENTION_KEYS", "Conventions", "EVIDENCE", "EVIDENCE_LABELS", "EVIDENCE_SHORT", "GLOSSARY",
    "PRINT_RULES", "PrintedNumber", "STATUSES", "TRAILING_ZEROS", "evidence_class", "evidence_counts",
    "evidence_label", "first_sentence", "glossary_markdown", "load_conventions", "parse_printed", "parse_tolerance",
    "term_anchor", "verdict_from_share"]

STATUSES = ("reproduced", "discrepancy", "inconclusive", "unavailable", "FAILED")
#: the split of the verdict by evidence (DESIGN.md, *Evidence and robustness*), in reading order; a
#: ``calibration`` row matched because a model constant was fitted to it, so it is not counted as reproduced
EVIDENCE = ("reproduced", "calibration", "contradiction", "disagreement", "inconclusive", "unavailable", "FAILED")
EVIDENCE_LABELS = {
    "reproduced": "reproduced",
    "calibration": "calibration targets (fitted here, not evidence)",
    "contradiction": "contradictions in the paper's own numbers",
    "disagreement": "robust disagreements of our reconstruction",
    "inconclusive": "inconclusive",
    "unavailable": "unavailable",
    "FAILED": "FAILED",
}
#: the same classes in a word or two (table heads, chips), one vocabulary with :data:`EVIDENCE_LABELS` and the glossary
EVIDENCE_SHORT = {
    "reproduced": ("reproduced", "reproduced"),
    "calibration": ("calibration target", "calibration targets"),
    "contradiction": ("contradiction", "contradictions"),
    "disagreement": ("robust disagreement", "robust disagreements"),
    "inconclusive": ("inconclusive", "inconclusive"),
    "unavailable": ("unavailable", "unavailable"),
    "FAILED": ("FAILED", "FAILED"),
}


def evidence_label(evidence: str, n: int, *, long: bool = False) -> str:
    """The name of an evidence class for ``n`` claims: singular for one (``1 contradiction``), plural otherwise.

    Parameters
    ----------
    evidence : str
        A key of :data:`EVIDENCE`.
    n : int
        How many claims it names.
    long : bool
        The long form of the verdict box (``contradictions in the paper's own numbers``).

    Returns
    -------
    str

    Examples
    --------
    >>> evidence_label("contradiction", 1), evidence_label("disagreement", 3, long=True)
    ('contradiction', 'robust disagreements of our reconstruction')
    """
    one, many = EVIDENCE_SHORT[evidence]
    word = one if n == 1 else many
    if long and evidence == "contradiction":
        return f"{word} in the paper's own numbers"
    if long and evidence == "disagreement":
        return f"{word} of our reconstruction"
    if long and evidence == "calibration":
        return f"{word} (fitted here, not evidence)"
    return word


#: how a paper prints a computed number: rounded, truncated to the printed digits, or either
PRINT_RULES = ("rounding", "truncation", "either")
#: how an integer with trailing zeros is read: every digit significant (200 = 200 ± 0.5) or the zeros only
#: placeholders (200 = 2×10², ± 50)
TRAILING_ZEROS = ("significant", "placeholder")
CONVENTION_KEYS = {"print": PRINT_RULES, "trailing_zeros": TRAILING_ZEROS}


def verdict_from_share(share: float, reachable: bool, searched: bool) -> str:
    """The status a swept reconstruction row gets: the rule of DESIGN.md, *Evidence and robustness*.

    Parameters
    ----------
    share : float
        Fraction [-] of the plausible box (its sampled points, in the passage's reading) where the
        published value is reproduced within the row's tolerance, or the predicate holds.
    reachable : bool
        Whether any evaluated point (added corners and search points included) reaches the published
        value: a number inside the range of the computed values, a predicate that holds somewhere.
    searched : bool
        Whether a targeted search toward the published value was made (and is recorded).

    Returns
    -------
    str
        ``reproduced`` when ``share >= 0.5``; ``discrepancy`` when ``share == 0``, nothing reaches the value
        and a search failed; ``inconclusive`` otherwise.

    Raises
    ------
    ValueError
        For a share outside [0, 1].

    Examples
    --------
    >>> verdict_from_share(0.6, True, False), verdict_from_share(0.12, True, False)
    ('reproduced', 'inconclusive')
    >>> verdict_from_share(0.0, False, True), verdict_from_share(0.0, False, False)
    ('discrepancy', 'inconclusive')
    """
    share = float(share)
    if not 0.0 <= share <= 1.0:
        raise ValueError(f"share must lie in [0, 1], got {share!r}")
    if share >= 0.5:
        return "reproduced"
    if share == 0.0 and not reachable and searched:
        return "discrepancy"
    return "inconclusive"


def evidence_class(status: str, basis: str, calibration: bool = False) -> str:
    """The evidence class of a claim (a key of :data:`EVIDENCE`) from its status and basis.

    Parameters
    ----------
    status : str
        The claim's status (one of :data:`STATUSES`).
    basis : str
        Its basis (``printed``, ``equations`` or ``reconstruction``).
    calibration : bool
        Whether the row is the target of a calibration (a reproduced target is not evidence).

    Returns
    -------
    str
        ``calibration``, ``contradiction`` (a discrepancy of a printed or equations row), ``disagreement`` (of a
        reconstruction) or the status itself.

    Raises
    ------
    ValueError
        For an unknown status.

    Examples
    --------
    >>> evidence_class("discrepancy", "printed"), evidence_class("discrepancy", "reconstruction")
    ('contradiction', 'disagreement')
    >>> evidence_class("reproduced", "reconstruction", calibration=True)
    'calibration'
    """
    if status not in STATUSES:
        raise ValueError(f"unknown status {status!r}")
    if status == "reproduced" and calibration:
        return "calibration"
    if status == "discrepancy":
        return "disagreement" if basis == "reconstruction" else "contradiction"
    return status


def evidence_counts(records, *, findings: bool = False) -> dict[str, int]:
    """Counts per evidence class of claim records (dicts as in the JSON report).

    A row with ``same_as`` repeats the evidence of another row and is never counted: one piece of
    evidence counts once. ``findings`` is kept for callers that count findings; it counts the same.

    Parameters
    ----------
    records : iterable of dict
        Claim records with ``status`` and optionally ``evidence``, ``basis`` and ``same_as``.
    findings : bool
        Accepted for symmetry with earlier callers (rows and findings are counted alike now).

    Returns
    -------
    dict of str to int
        Evidence class -> count, every class of :data:`EVIDENCE` present, in its order.

    Raises
    ------
    ValueError
        For a record of unknown status.

    Examples
    --------
    >>> rows = [{"status": "discrepancy", "basis": "printed"},
    ...         {"status": "discrepancy", "basis": "printed", "same_as": "a.1"},
    ...         {"status": "reproduced", "basis": "equations"}]
    >>> c = evidence_counts(rows)
    >>> c["contradiction"], c["reproduced"]
    (1, 1)
    """
    del findings
    counts = dict.fromkeys(EVIDENCE, 0)
    for rec in records:
        if rec.get("same_as"):
            continue
        ev = rec.get("evidence") or evidence_class(rec["status"], rec.get("basis", "printed"))
        counts[ev] += 1
    return counts


# a full stop that ends a sentence: not after an abbreviation of the papers (Eq., Sec., Fig., ...)
_SENTENCE_END = re.compile(r"(?<!\bEq)(?<!\bEqs)(?<!\bSec)(?<!\bSecs)(?<!\bFig)(?<!\bFigs)(?<!\bRef)(?<!\bNo)"
                           r"(?<!\be\.g)(?<!\bi\.e)(?<!\bvs)(?<!\bal)\.\s+(?=[A-Z0-9(])")


def first_sentence(text: str) -> str:
    """The first sentence of a note (a full stop after Eq., Sec., Fig., e.g., ... does not end it).

    Parameters
    ----------
    text : str
        The note.

    Returns
    -------
    str
        Its first sentence, whitespace collapsed.

    Examples
    --------
    >>> first_sentence("Eq. 3 gives a smaller value. The input is printed rounded.")
    'Eq. 3 gives a smaller value.'
    """
    text = " ".join((text or "").split())
    m = _SENTENCE_END.search(text)
    return text if m is None else text[: m.start() + 1]


# -- printed numbers --------------------------------------------------------------------------------------------------

_SUPERSCRIPTS = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺", "0123456789-+")
_NUMBER = re.compile(
    r"""^\s*
    (?P<mantissa>[-+−]?(?:\d+(?:\.\d*)?|\.\d+))
    (?:
        \s*(?:[eE](?P<e>[-+−]?\d+))
      | \s*(?:×|x|\*|·)\s*10\s*(?:\^\s*)?(?P<pow>[-+−]?\d+)
    )?\s*$""",
    re.VERBOSE,
)


@dataclass(frozen=True)
class PrintedNumber:
    """A number as printed: its value and half a unit of its last significant digit.

    Parameters
    ----------
    value : float
        The number (the claim's unit).
    half_unit : float
        Half a unit of its last significant printed digit (same unit).
    """

    value: float
    half_unit: float

    def contains(self, x: float, extra: float = 0.0, rule: str = "rounding") -> bool:
        """Whether ``x`` prints as this number under a print rule (plus an allowance ``extra``).

        Parameters
        ----------
        x : float
            A recomputed value (the number's unit); a non-finite one never matches.
        extra : float
            A further allowance on each side (same unit), e.g. the propagated input rounding.
        rule : {"rounding", "truncation", "either"}
            Rounded: ``|x - value| <= half_unit``. Truncated toward zero to the printed digits: ``x`` lies in
            ``[value, value + 2 half_unit)`` (mirrored for negative numbers). Either: one of the two.

        Returns
        -------
        bool

        Raises
        ------
        ValueError
            For an unknown rule.

        Examples
        --------
        >>> p = parse_printed("6.42")
        >>> p.contains(6.4276), p.contains(6.4276, rule="truncation"), p.contains(6.4149, rule="either")
        (False, True, False)
        """
        if rule not in PRINT_RULES:
            raise ValueError(f"unknown print rule {rule!r}; rules are {', '.join(PRINT_RULES)}")
        x = float(x)
        if not math.isfinite(x):
            return False
        slack = 1e-9 * max(abs(self.value), self.half_unit)  # binary representation of e.g. 0.005
        rounded = abs(x - self.value) <= self.half_unit + extra + slack
        if rule == "rounding":
            return rounded
        step = 2 * self.half_unit
        d = x - self.value if self.value > 0 or (self.value == 0 and x >= 0) else self.value - x
        truncated = -extra - slack <= d < step + extra - slack
        return truncated if rule == "truncation" else (rounded or truncated)


def parse_printed(text: str, trailing_zeros: str = "significant") -> PrintedNumber:
    """Parse a number as printed: its value and half a unit of its last significant digit.

    Accepted forms: ``12.34``, ``0.000``, ``-3.58``, ``1``, ``7.19e6``, ``7.19E-3``, ``7.19×10^6``,
    ``7.19x10^6``, ``7.19·10^-3``, ``7.19×10⁶``.

    Parameters
    ----------
    text : str
        The number as printed.
    trailing_zeros : {"significant", "placeholder"}
        How the trailing zeros of an integer are read (a paper's convention): ``200`` is ``200 ± 0.5`` or
        ``2×10² ± 50``. Numbers with a decimal point are unaffected.

    Returns
    -------
    PrintedNumber

    Raises
    ------
    ValueError
        If ``text`` is not a number in one of those forms, or for an unknown ``trailing_zeros``.
    TypeError
        If ``text`` is not a string.

    Examples
    --------
    >>> parse_printed("12.34")
    PrintedNumber(value=12.34, half_unit=0.005)
    >>> parse_printed("7.19×10^6").half_unit, parse_printed("200", "placeholder").half_unit
    (5000.0, 50.0)
    """
    if not isinstance(text, str):
        raise TypeError(f"printed number must be text, got {type(text).__name__}")
    if trailing_zeros not in TRAILING_ZEROS:
        raise ValueError(f"trailing_zeros must be one of {', '.join(TRAILING_ZEROS)}, got {trailing_zeros!r}")
    m = _NUMBER.match(text.translate(_SUPERSCRIPTS))
    if not m:
        raise ValueError(f"not a printed number: {text!r}")
    mantissa = m["mantissa"].replace("−", "-")
    exponent = int((m["e"] or m["pow"] or "0").replace("−", "-"))
    try:
        dec = Decimal(mantissa)
    except InvalidOperation as exc:  # pragma: no cover - the regex guards this
        raise ValueError(f"not a printed number: {text!r}") from exc
    last_digit = dec.as_tuple().exponent  # -2 for 12.34, 0 for 1
    if trailing_zeros == "placeholder" and last_digit == 0 and "." not in mantissa and dec != 0:
        digits = mantissa.lstrip("+-")
        last_digit = len(digits) - len(digits.rstrip("0"))
    value = float(dec.scaleb(exponent))
    half_unit = float(Decimal(5).scaleb(last_digit - 1 + exponent))
    return PrintedNumber(value, half_unit)


def parse_tolerance(text: str) -> tuple[str, float | None]:
    """Parse the ``tolerance`` column: ``''``, ``rel:x``, ``abs:x`` or ``inputs``.

    Parameters
    ----------
    text : str
        The column's text (None and blanks count as empty).

    Returns
    -------
    tuple
        ``(kind, amount)``: kind ``printed``, ``rel``, ``abs`` or ``inputs``; the amount (a fraction for
        ``rel``, the claim's unit for ``abs``) or None.

    Raises
    ------
    ValueError
        For any other form, an amount that is not a number, or a negative or infinite amount.

    Examples
    --------
    >>> parse_tolerance(""), parse_tolerance("rel:0.05"), parse_tolerance("inputs")
    (('printed', None), ('rel', 0.05), ('inputs', None))
    """
    text = (text or "").strip()
    if not text:
        return "printed", None
    if text == "inputs":
        return "inputs", None
    kind, sep, amount = text.partition(":")
    if not sep or kind not in ("rel", "abs"):
        raise ValueError(f"tolerance {text!r} is not empty, 'inputs', 'rel:x' or 'abs:x'")
    try:
        value = float(amount)
    except ValueError:
        raise ValueError(f"tolerance {text!r}: {amount!r} is not a number") from None
    if not value >= 0 or math.isinf(value):
        raise ValueError(f"tolerance {text!r} must be a finite non-negative number")
    return kind, value


@dataclass(frozen=True)
class Conventions:
    """A paper's print conventions (``data/<paper>/conventions.csv``), applied to every row of the paper.

    Parameters
    ----------
    print : str
        ``rounding``, ``truncation`` or ``either`` (:data:`PRINT_RULES`).
    trailing_zeros : str
        ``significant`` or ``placeholder`` (:data:`TRAILING_ZEROS`).
    shown_by : dict
        Convention -> the claim ids that show it.
    notes : dict
        Convention -> why the paper is read so.
    source : str
        The file (for messages; empty for the default).

    Raises
    ------
    ValueError
        For an unknown print rule or trailing-zeros reading.
    """

    print: str = "rounding"
    trailing_zeros: str = "significant"
    shown_by: dict | None = None
    notes: dict | None = None
    source: str = ""

    def __post_init__(self):
        if self.print not in PRINT_RULES:
            raise ValueError(f"{self.source or 'conventions'}: print must be one of {', '.join(PRINT_RULES)}, "
                             f"got {self.print!r}")
        if self.trailing_zeros not in TRAILING_ZEROS:
            raise ValueError(f"{self.source or 'conventions'}: trailing_zeros must be one of "
                             f"{', '.join(TRAILING_ZEROS)}, got {self.trailing_zeros!r}")

    def to_dict(self) -> dict:
        """The JSON form.

        Returns
        -------
        dict
            Convention -> its value, the rows that show it and the note.
        """
        return {k: {"value": getattr(self, k), "rows": list((self.shown_by or {}).get(k, [])),
                    "note": (self.notes or {}).get(k, "")} for k in CONVENTION_KEYS}


def load_conventions(path: str | Path) -> Conventions:
    """Read ``conventions.csv`` (columns ``convention,value,rows,note``; ``rows`` separated by ``;``).

    Parameters
    ----------
    path : path
        The file.

    Returns
    -------
    Conventions

    Raises
    ------
    ValueError
        Naming the file and line: no such file, a missing column, an unknown or repeated convention, an
        unknown value, or an empty note (every convention says why the paper is read so).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "conventions.csv"
    >>> _ = f.write_text("convention,value,rows,note\\nprint,either,a;b,the paper truncates K_c\\n")
    >>> c = load_conventions(f)
    >>> c.print, c.trailing_zeros, c.shown_by["print"]
    ('either', 'significant', ['a', 'b'])
    """
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"{path}: no such conventions file")
    values, shown, notes = {}, {}, {}
    with path.open(newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        missing = [c for c in ("convention", "value", "rows", "note") if c not in (reader.fieldnames or [])]
        if missing:
            raise ValueError(f"{path}: missing column(s) {', '.join(missing)}")
        for n, row in enumerate(reader, start=2):
            key, value = (row["convention"] or "").strip(), (row["value"] or "").strip()
            if key not in CONVENTION_KEYS:
                raise ValueError(f"{path}:{n}: unknown convention {key!r}; conventions are "
                                 f"{', '.join(CONVENTION_KEYS)}")
            if key in values:
                raise ValueError(f"{path}:{n}: convention {key!r} given twice")
            if value not in CONVENTION_KEYS[key]:
                raise ValueError(f"{path}:{n}: {key} must be one of {', '.join(CONVENTION_KEYS[key])}, got {value!r}")
            if not (row["note"] or "").strip():
                raise ValueError(f"{path}:{n}: {key}: a note must say why the paper is read so")
            values[key] = value
            shown[key] = [r.strip() for r in (row["rows"] or "").split(";") if r.strip()]
            notes[key] = row["note"].strip()
    return Conventions(**values, shown_by=shown, notes=notes, source=str(path))


# -- the book's vocabulary ---------------------------------------------------------------------------------------------

#: every term the pages use, defined once: the glossary page is made from it and each page links a term's first use
GLOSSARY = {
    "claim": "One number or statement the paper publishes, one row of the paper's claims table.",
    "printed precision": "A printed value stands for every value that prints as it: 29.91 for 29.905 to 29.915 "
                         "when the paper rounds (the paper's print convention says how it prints).",
    "print convention": "How a paper prints computed numbers, declared once per paper and applied to every row: "
                        "rounded, truncated to the printed digits, or either; and whether the zeros of 200 are "
                        "significant.",
    "basis": "What a verdict rests on: the paper's printed numbers, its equations with printed inputs, or a "
             "reconstruction of something it does not print.",
    "reconstruction": "A check that needs something the paper does not print (a constant, a model element, a "
                      "threshold, one reading of its words); it is judged over the plausible box of that input.",
    "plausible box": "Every combination of the plausible values of what a paper leaves out (each with its source), "
                     "sampled evenly; the central choice is one point of it.",
    "share": "The fraction of the plausible box where a claim is reproduced: at least one half makes it "
             "reproduced, none (after a targeted search) a robust disagreement.",
    "central choice": "Our single best guess of every input the paper does not print; it draws the figures and "
                      "decides no verdict.",
    "reading": "One reasonable interpretation of an ambiguous statement; one reading is chosen for a whole passage, "
               "the one under which most of its rows reproduce.",
    "passage": "Rows the paper states together (one paragraph, one figure's panels, one response): they share one "
               "reading.",
    "targeted search": "Points evaluated on purpose toward the printed value (each input alone at its ends, then "
                       "all pushed together) before a claim may be called a robust disagreement.",
    "reproduced": "The recomputed value agrees with the printed one at printed precision (or the stated tolerance); "
                  "for a reconstruction, in at least half of the plausible box.",
    "contradiction": "The paper's own printed numbers or equations do not give the printed value: a finding about "
                     "the paper, whatever our model.",
    "robust disagreement": "Our reconstruction misses the printed value at every point of the plausible box, and a "
                           "targeted search failed too: a finding about our model of what the paper leaves out.",
    "inconclusive": "Less than half of the plausible box reproduces the printed value, but some point does (a "
                    "sampled point, or only one the targeted search or the box's edges reach), or no targeted "
                    "search was made.",
    "unavailable": "The inputs are not published (a figure's curve, a measured series), so nothing is computed.",
    "calibration target": "A printed value a model constant was fitted to: matching it is no evidence, and a fit "
                          "outside the constant's plausible range is itself a finding.",
    "FAILED": "A claim whose outcome differs from what the claims table expects: the tests fail on it.",
    "discrepancy": "The status of a claim that is not reproduced: a contradiction (the paper's own numbers) or a "
                   "robust disagreement (our reconstruction).",
    "swept": "Evaluated over the plausible box of what the paper leaves out (a seeded quasi-random sample).",
    "witness": "A point of the plausible box at which a printed value is reproduced (or several at once).",
    "half unit": "Half a unit of the last printed digit: 29.91 stands for 29.905 to 29.915.",
}


def term_anchor(term: str) -> str:
    """The HTML id of a glossary term (``term-plausible-box``).

    Parameters
    ----------
    term : str
        A key of :data:`GLOSSARY`.

    Returns
    -------
    str

    Examples
    --------
    >>> term_anchor("plausible box"), term_anchor("FAILED")
    ('term-plausible-box', 'term-failed')
    """
    return "term-" + re.sub(r"[^a-z0-9]+", "-", term.lower()).strip("-")


def glossary_markdown() -> str:
    """The glossary page's body.

    Returns
    -------
    str
        HTML: every term of :data:`GLOSSARY`, alphabetically, with its definition and anchor.
    """
    import html

    items = "".join(f'<dt id="{term_anchor(t)}">{html.escape(t)}</dt><dd>{html.escape(d)}</dd>'
                    for t, d in sorted(GLOSSARY.items(), key=lambda kv: kv[0].lower()))
    return f'<dl class="mr-glossary">{items}</dl>\n'
