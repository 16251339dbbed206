"""The claims contract between a paper and its notebook.

``data/<paper>/claims.csv`` lists every quantitative statement a paper
publishes (see ``DESIGN.md``, section *Claims*). A notebook loads the table,
records each recomputed value with :meth:`Claims.check` and ends with
:meth:`Claims.report`, which shows the comparison and writes
``_build/claims/<paper>.json``.

Comparison rules
----------------
* empty ``tolerance``: *printed precision*. ``12.34`` is reproduced by any
  value that rounds to it, i.e. lies within half a unit of the last printed
  digit (``|x - 12.34| <= 0.005``); ``7.19×10^6`` allows ``±0.005×10^6``.
* ``rel:0.05`` / ``abs:0.01``: an explicit tolerance (a note must say why).
* ``inputs``: printed precision widened by the propagated effect of the
  rounding of the paper's own printed inputs; the notebook computes that bound
  (see :mod:`mechrepro.book.rounding`) and passes it as ``input_bound``.
* ``published`` of ``true``/``false``: a qualitative claim; the recomputed
  value is the predicate (a bool).
* any other non-numeric ``published`` (``marginal``): a category, compared
  case-insensitively.

Evidence (the ``basis`` column, DESIGN.md *Evidence and robustness*)
------------------------------------------------------------------
* ``printed``: only numbers the paper prints and standard definitions;
  a discrepancy means the paper contradicts its own numbers.
* ``equations``: the paper's equations with inputs it prints (plus cited
  physical constants); a discrepancy means the result does not follow.
* ``reconstruction``: anything the paper does not print (an assumed or
  calibrated constant, a model element of ours, a threshold, one reading).
  Such a row is judged with the :class:`Robustness` record of a sweep over
  what the paper leaves open (:mod:`mechrepro.sweep`): ``reproduced`` at the
  central choice, ``inconclusive`` when the published value is reachable
  inside the swept range (or a predicate flips inside it), ``discrepancy``
  only when the whole range excludes it.

Readings: ``check(cid, value, readings={...})`` records the value under each
reasonable reading of an ambiguous statement; the claim is reproduced when
one of them reproduces it, and the JSON names the reading.

Statuses: ``reproduced`` (matches, as expected), ``discrepancy`` (does not
match, as expected), ``inconclusive`` (a reconstruction that neither
reproduces nor robustly excludes the value, as expected), ``unavailable``
(inputs not published, never computed) and ``FAILED`` (the outcome differs
from ``expect``, or the claim was never checked).
"""

from __future__ import annotations

import csv
import json
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from decimal import Decimal, InvalidOperation
from pathlib import Path

import numpy as np

__all__ = [
    "BASES", "CALIBRATION_PREFIX", "EVIDENCE", "EVIDENCE_LABELS", "EXPECTATIONS", "EXPECT_TO_STATUS",
    "REQUIRED_COLUMNS", "STATUSES", "Claim", "Claims", "ClaimsError", "PrintedNumber", "Robustness",
    "SAME_FINDING", "evidence_class", "evidence_counts", "first_sentence", "load_claims", "parse_printed",
    "parse_tolerance", "same_finding_as",
]

REQUIRED_COLUMNS = ("id", "quantity", "published", "unit", "source", "tolerance", "basis", "expect", "note")
BASES = ("printed", "equations", "reconstruction")
EXPECTATIONS = ("reproduce", "discrepancy", "inconclusive", "unavailable")
STATUSES = ("reproduced", "discrepancy", "inconclusive", "unavailable", "FAILED")
#: a claim whose note starts with this was used to fit a model constant (the verdict counts it apart)
CALIBRATION_PREFIX = "Calibration target"
EXPECT_TO_STATUS = {"reproduce": "reproduced", "discrepancy": "discrepancy", "inconclusive": "inconclusive",
                    "unavailable": "unavailable"}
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


def evidence_class(status: str, basis: str, note: str = "") -> str:
    """The evidence class of a claim (a key of :data:`EVIDENCE`) from its status, basis and note.

    A reproduced row whose note starts with :data:`CALIBRATION_PREFIX` is a ``calibration`` target: a
    constant was fitted so that it matches, so the match is not evidence.

    Parameters
    ----------
    status : str
        The claim's status (one of :data:`STATUSES`).
    basis : str
        Its basis (one of :data:`BASES`).
    note : str
        Its note (a calibration target's starts with :data:`CALIBRATION_PREFIX`).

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
    >>> evidence_class("reproduced", "reconstruction", "Calibration target: 4a/l is fitted to it.")
    'calibration'
    """
    if status == "reproduced" and (note or "").startswith(CALIBRATION_PREFIX):
        return "calibration"
    if status == "discrepancy":
        return "disagreement" if basis == "reconstruction" else "contradiction"
    if status not in STATUSES:
        raise ValueError(f"unknown status {status!r}")
    return status


def evidence_counts(records, *, findings: bool = False) -> dict[str, int]:
    """Counts per evidence class of claim records (dicts with ``status`` and ``basis``, as in the JSON report).

    With ``findings``, a row that repeats the finding of another row (its note starts "Same finding as
    <id>", :data:`SAME_FINDING`) is not counted: one contradiction is one finding.

    Parameters
    ----------
    records : iterable of dict
        Claim records with ``status`` and optionally ``basis`` (default ``printed``) and ``note``.
    findings : bool
        Count findings rather than rows.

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
    ...         {"status": "discrepancy", "basis": "printed", "note": "Same finding as a.1: the sum."},
    ...         {"status": "reproduced", "basis": "equations"}]
    >>> c = evidence_counts(rows)
    >>> c["contradiction"], c["reproduced"], evidence_counts(rows, findings=True)["contradiction"]
    (2, 1, 1)
    """
    counts = dict.fromkeys(EVIDENCE, 0)
    for rec in records:
        if findings and same_finding_as(rec.get("note", "")):
            continue
        counts[evidence_class(rec["status"], rec.get("basis", "printed"), rec.get("note", ""))] += 1
    return counts


#: a note that starts "Same finding as <id>" marks a row testing a finding that row <id> counts
SAME_FINDING = re.compile(r"^Same finding as ([A-Za-z0-9_.\-]*[A-Za-z0-9_])")


def same_finding_as(note: str) -> str:
    """The id a row's note names as the row that counts its finding ("Same finding as <id>"), or ''.

    Parameters
    ----------
    note : str
        A claim's note (None counts as empty).

    Returns
    -------
    str
        The id, or ``''`` when the note does not start with "Same finding as".

    Examples
    --------
    >>> same_finding_as("Same finding as sec4.f.main (counted there): 40 Hz ..."), same_finding_as("Typo.")
    ('sec4.f.main', '')
    """
    m = SAME_FINDING.match(note or "")
    return m.group(1) if m else ""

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


class ClaimsError(ValueError):
    """A claims table or a check call breaks the contract."""


@dataclass(frozen=True)
class PrintedNumber:
    """A number as printed: its value and half a unit of its last digit.

    Parameters
    ----------
    value : float
        The number (the claim's unit).
    half_unit : float
        Half a unit of its last printed digit (same unit): the printed-precision tolerance.
    """

    value: float
    half_unit: float

    def contains(self, x: float, extra: float = 0.0) -> bool:
        """True when ``x`` rounds to the printed number (plus ``extra``).

        Parameters
        ----------
        x : float
            A recomputed value (the number's unit).
        extra : float
            A further allowance added to the half unit (same unit), e.g. the propagated input rounding.

        Returns
        -------
        bool
            ``|x - value| <= half_unit + extra`` (up to a relative 1e-9 for binary representation).

        Examples
        --------
        >>> p = parse_printed("12.34")
        >>> p.contains(12.3449), p.contains(12.346), p.contains(12.346, extra=0.001)
        (True, False, True)
        """
        # a relative epsilon absorbs binary representation of e.g. 0.005
        slack = 1e-9 * max(abs(self.value), self.half_unit)
        return abs(x - self.value) <= self.half_unit + extra + slack


@dataclass(frozen=True)
class Robustness:
    """What a ``reconstruction`` verdict rests on: the sweep over what the paper leaves open.

    Built by :meth:`mechrepro.sweep.SweepResult.robustness`; passed to :meth:`Claims.check`.

    Parameters
    ----------
    inputs : dict
        ``name -> [low, high, why]``: each unprinted input or threshold swept, its plausible
        range and the reason or source of that range.
    readings : dict
        ``name -> [options, why]``: each reading of an ambiguous statement evaluated.
    samples : int
        Number of evaluated samples.
    central : object
        The value at the central choice (the value passed to ``check``).
    range : tuple of float, optional
        ``(min, max)`` of a numeric result over the samples.
    fraction : float, optional
        For a predicate: the fraction of samples where it holds.
    flips_at : dict, optional
        For a predicate: ``threshold name -> value`` at which it flips (others central), or
        ``None`` when it does not flip inside the range.
    outcomes : tuple of str, optional
        For a category: the distinct outcomes seen.
    sensitivity : dict, optional
        Sobol total-order indices ``name -> S_T`` (which input decides the verdict).

    Raises
    ------
    ValueError
        For ``samples`` not a positive integer, nothing varied, an input without ``[low, high, why]`` or with
        ``low > high``, a non-finite or inverted range, a fraction outside [0, 1], or not exactly one of
        ``range``, ``fraction`` and ``outcomes``.

    Examples
    --------
    >>> r = Robustness(inputs={"cd": [0.6, 0.9, "typical values"]}, samples=16, central=1.0, range=(0.8, 1.3))
    >>> r.to_dict()["range"]
    [0.8, 1.3]
    """

    inputs: dict
    samples: int
    central: object
    readings: dict = field(default_factory=dict)
    range: tuple | None = None
    fraction: float | None = None
    flips_at: dict | None = None
    outcomes: tuple | None = None
    sensitivity: dict | None = None

    def __post_init__(self):
        if not isinstance(self.samples, (int, np.integer)) or self.samples < 1:
            raise ValueError(f"robustness: samples must be a positive integer, got {self.samples!r}")
        if not self.inputs and not self.readings:
            raise ValueError("robustness: no swept input and no reading (nothing was varied)")
        for name, spec in self.inputs.items():
            if len(spec) != 3 or not str(spec[2]).strip():
                raise ValueError(f"robustness: input {name!r} needs [low, high, why], got {spec!r}")
            if not float(spec[0]) <= float(spec[1]):
                raise ValueError(f"robustness: input {name!r} has low > high: {spec!r}")
        if self.range is not None:
            lo, hi = (float(v) for v in self.range)
            if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
                raise ValueError(f"robustness: range must be finite with min <= max, got {self.range!r}")
        if self.fraction is not None and not 0.0 <= float(self.fraction) <= 1.0:
            raise ValueError(f"robustness: fraction must lie in [0, 1], got {self.fraction!r}")
        if sum(x is not None for x in (self.range, self.fraction, self.outcomes)) != 1:
            raise ValueError("robustness: give exactly one of range (number), fraction (predicate), outcomes (category)")

    def to_dict(self) -> dict:
        """The JSON form (lists and plain numbers).

        Returns
        -------
        dict
            ``inputs``, ``readings``, ``samples``, ``central`` and those of ``range``, ``fraction``,
            ``flips_at``, ``outcomes``, ``sensitivity`` that are set; tuples become lists, numpy scalars
            Python numbers.
        """

        def plain(v):
            if isinstance(v, dict):
                return {str(k): plain(x) for k, x in v.items()}
            if isinstance(v, (list, tuple)):
                return [plain(x) for x in v]
            if hasattr(v, "item"):
                return v.item()
            return v

        out = {"inputs": plain(self.inputs), "readings": plain(self.readings), "samples": int(self.samples),
               "central": plain(self.central)}
        for key in ("range", "fraction", "flips_at", "outcomes", "sensitivity"):
            if getattr(self, key) is not None:
                out[key] = plain(getattr(self, key))
        return out


def parse_printed(text: str) -> PrintedNumber:
    """Parse a number as printed and return its value and printed precision.

    Accepted forms: ``12.34``, ``0.000``, ``-3.58``, ``1``, ``7.19e6``,
    ``7.19E-3``, ``7.19×10^6``, ``7.19x10^6``, ``7.19·10^-3``, ``7.19×10⁶``.

    Parameters
    ----------
    text : str
        The number as printed.

    Returns
    -------
    PrintedNumber
        Its value and half a unit of its last printed digit.

    Raises
    ------
    ValueError
        If ``text`` is not a number in one of those forms.
    TypeError
        If ``text`` is not a string.

    Examples
    --------
    >>> parse_printed("12.34")
    PrintedNumber(value=12.34, half_unit=0.005)
    >>> parse_printed("7.19×10^6").half_unit
    5000.0
    """
    if not isinstance(text, str):
        raise TypeError(f"printed number must be text, got {type(text).__name__}")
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


def _kind_of_published(text: str) -> str:
    if text.strip().lower() in ("true", "false"):
        return "bool"
    try:
        parse_printed(text)
        return "number"
    except ValueError:
        return "category"


@dataclass
class Claim:
    """One row of ``claims.csv`` and, once checked, its recomputed value.

    Parameters
    ----------
    id : str
        The claim's id, unique in its table.
    quantity : str
        What is claimed, in words.
    published : str
        The value as printed (a number, ``true``/``false``, or a category).
    unit : str
        Its unit.
    source : str
        Where the paper states it (table, figure, section).
    tolerance : str
        Empty (printed precision), ``rel:x``, ``abs:x`` or ``inputs`` (:func:`parse_tolerance`).
    basis : str
        ``printed``, ``equations`` or ``reconstruction`` (what the verdict rests on).
    expect : str
        ``reproduce``, ``discrepancy``, ``inconclusive`` or ``unavailable``.
    note : str
        Why the row is what it is (required with a tolerance or an expectation other than ``reproduce``).
    row : int
        Line of ``claims.csv`` (for messages).
    reproduced : object
        The recomputed value, once checked.
    input_bound : float, optional
        The propagated input rounding (tolerance ``inputs``; the claim's unit).
    checked : bool
        Whether :meth:`Claims.check` recorded it.
    robustness : Robustness, optional
        The sweep record of a reconstruction.
    readings : dict, optional
        ``reading -> value`` under each reading of an ambiguous statement.

    Examples
    --------
    >>> c = Claim("a", "demo", "12.34", "mm", "Table 1", "", "printed", "reproduce", "")
    >>> c.kind, c.matches(12.336), c.tolerance_text()
    ('number', True, '±0.005 (printed)')
    """

    id: str
    quantity: str
    published: str
    unit: str
    source: str
    tolerance: str
    basis: str
    expect: str
    note: str
    row: int = 0
    reproduced: object = None
    input_bound: float | None = None
    checked: bool = field(default=False)
    robustness: Robustness | None = None
    readings: dict | None = None

    @property
    def kind(self) -> str:
        """``number``, ``bool`` or ``category``, from the published text."""
        return _kind_of_published(self.published)

    def matches(self, value) -> bool:
        """Whether ``value`` reproduces the published text under the tolerance.

        Parameters
        ----------
        value : float, bool or str
            A recomputed value (the claim's unit), a predicate or a category.

        Returns
        -------
        bool
            For a number: within the tolerance (a non-finite value never matches); for a bool: equal; for a
            category: equal ignoring case and surrounding blanks.

        Raises
        ------
        TypeError, ValueError
            When a number is expected and ``value`` cannot be converted to float.

        Examples
        --------
        >>> c = Claim("a", "demo", "12.34", "mm", "demo", "rel:0.01", "printed", "reproduce", "why")
        >>> c.matches(12.45), c.matches(12.5), c.matches(float("nan"))
        (True, False, False)
        """
        kind = self.kind
        if kind == "bool":
            return bool(value) == (self.published.strip().lower() == "true")
        if kind == "category":
            return str(value).strip().lower() == self.published.strip().lower()
        printed = parse_printed(self.published)
        x = float(value)
        if not math.isfinite(x):
            return False
        tol_kind, amount = parse_tolerance(self.tolerance)
        if tol_kind == "printed":
            return printed.contains(x)
        if tol_kind == "inputs":
            return printed.contains(x, extra=self.input_bound or 0.0)
        if tol_kind == "abs":
            return abs(x - printed.value) <= amount + printed.half_unit * 1e-9
        return abs(x - printed.value) <= amount * abs(printed.value)

    @property
    def reading(self) -> str | None:
        """The reading that reproduces the claim, when readings were recorded (the first that does)."""
        if not self.readings:
            return None
        for name, value in self.readings.items():
            if self.matches(value):
                return name
        return None

    def reachable(self) -> bool:
        """Whether the published value lies inside the swept range of a reconstruction.

        That is, some plausible value of what the paper leaves out could give it: a number inside the
        range (or matching one of its ends), a predicate that holds (or fails) in some samples, a
        category among the outcomes.

        Returns
        -------
        bool
            False when no robustness record was given.

        Examples
        --------
        >>> c = Claim("a", "demo", "12.34", "mm", "demo", "", "reconstruction", "inconclusive", "why")
        >>> c.robustness = Robustness(inputs={"k": [1, 2, "a range"]}, samples=8, central=11.0, range=(10.0, 13.0))
        >>> c.reachable()
        True
        """
        rob = self.robustness
        if rob is None:
            return False
        kind = self.kind
        if kind == "bool":
            target = self.published.strip().lower() == "true"
            holds = float(rob.fraction)
            return holds > 0 if target else holds < 1
        if kind == "category":
            return any(str(o).strip().lower() == self.published.strip().lower() for o in rob.outcomes)
        lo, hi = (float(v) for v in rob.range)
        # the range is the hull of the samples; widen it by the claim's own tolerance
        return any(self.matches(x) for x in (lo, hi)) or lo <= parse_printed(self.published).value <= hi

    @property
    def outcome(self) -> str | None:
        """What the check found, before comparison with ``expect`` (``None`` when not checked).

        ``reproduced``, ``inconclusive`` or ``discrepancy``; ``unswept`` for a reconstruction that does
        not reproduce and has no robustness record.
        """
        if not self.checked:
            return None
        if self.matches(self.reproduced) or self.reading is not None:
            return "reproduced"
        if self.basis == "reconstruction":
            if self.robustness is None:
                return "unswept"
            return "inconclusive" if self.reachable() else "discrepancy"
        return "discrepancy"

    @property
    def status(self) -> str:
        """The outcome, ``FAILED`` wherever it differs from ``expect``."""
        if self.expect == "unavailable":
            return "unavailable"
        outcome = self.outcome
        return outcome if outcome == EXPECT_TO_STATUS[self.expect] else "FAILED"

    @property
    def reason(self) -> str:
        """Why a claim FAILED (empty otherwise)."""
        if self.status != "FAILED":
            return ""
        if not self.checked:
            return "never checked"
        outcome = self.outcome
        if outcome == "unswept":
            return ("a reconstruction that does not reproduce needs a robustness sweep before it can be "
                    "called a discrepancy or inconclusive (pass robustness=)")
        if outcome == "reproduced":
            return "now reproduces: change expect to 'reproduce'"
        if outcome == "inconclusive":
            return "the published value lies inside the swept range: 'inconclusive', not " + repr(self.expect)
        if self.expect == "inconclusive":
            return "the swept range excludes the published value: a robust 'discrepancy'"
        return "does not reproduce"

    @property
    def evidence(self) -> str:
        """The evidence class of the outcome (a key of :data:`EVIDENCE`)."""
        return evidence_class(self.status, self.basis, self.note)

    def tolerance_text(self) -> str:
        """The tolerance in words, for the report.

        Returns
        -------
        str
            ``±h (printed)``, ``±h (printed) ±b (input rounding)``, ``rel:x``/``abs:x``, ``exact`` (a bool)
            or ``same category``.
        """
        kind = self.kind
        if kind != "number":
            return "exact" if kind == "bool" else "same category"
        tol_kind, amount = parse_tolerance(self.tolerance)
        half = parse_printed(self.published).half_unit
        if tol_kind == "printed":
            return f"±{half:g} (printed)"
        if tol_kind == "inputs":
            bound = self.input_bound if self.input_bound is not None else float("nan")
            return f"±{half:g} (printed) ±{bound:.3g} (input rounding)"
        return f"{tol_kind}:{amount:g}"

    def to_dict(self) -> dict:
        """The JSON record of ``report()``.

        Returns
        -------
        dict
            The row's columns with the recomputed value (plain Python; a non-finite float as text), the
            tolerance in words, status, evidence class, reason, ``same_as``, and the readings and the
            robustness record when given.
        """
        value = self.reproduced
        if hasattr(value, "item"):  # numpy scalar
            value = value.item()
        if isinstance(value, float) and not math.isfinite(value):
            value = str(value)
        out = {
            "id": self.id,
            "quantity": self.quantity,
            "published": self.published,
            "reproduced": value,
            "unit": self.unit,
            "source": self.source,
            "tolerance": self.tolerance_text() if self.checked or self.kind != "number" else self.tolerance,
            "basis": self.basis,
            "expect": self.expect,
            "status": self.status,
            "evidence": self.evidence,
            "reason": self.reason,
            "note": self.note,
            "same_as": same_finding_as(self.note),
        }
        if self.readings:
            out["readings"] = {k: _plain(v) for k, v in self.readings.items()}
            out["reading"] = self.reading
        if self.robustness is not None:
            out["robustness"] = self.robustness.to_dict()
        return out


def load_claims(path: str | Path) -> list[Claim]:
    """Read and validate a ``claims.csv``.

    Parameters
    ----------
    path : path
        The claims table (UTF-8 CSV with the :data:`REQUIRED_COLUMNS`).

    Returns
    -------
    list of Claim
        The rows, unchecked, in file order.

    Raises
    ------
    ClaimsError
        Naming the file, the row and the problem: no such file, a missing column, a row with more fields
        than columns, an empty or duplicate id, an empty ``published``, an unknown ``expect`` or ``basis``,
        ``inconclusive`` on a row whose basis is not ``reconstruction``, a malformed tolerance, a tolerance
        on a non-numeric claim, a missing ``note`` where one is required (a non-empty tolerance,
        ``discrepancy``, ``inconclusive`` or ``unavailable``), a "Same finding as" naming no other row, or
        an empty table.

    Examples
    --------
        >>> import pathlib, tempfile
        >>> f = pathlib.Path(tempfile.mkdtemp()) / "claims.csv"
        >>> _ = f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note\\n"
        ...                  "a,demo,1.5,,demo,abs:2,printed,reproduce,\\n")
        >>> load_claims(f)  # doctest: +ELLIPSIS
        Traceback (most recent call last):
        ...
        mechrepro.book.claims.ClaimsError: ...claims.csv:2: a: a note is required with a tolerance or expect='reproduce'
    """
    path = Path(path)
    if not path.is_file():
        raise ClaimsError(f"{path}: no such claims file")
    with path.open(newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        columns = reader.fieldnames or []
        missing = [c for c in REQUIRED_COLUMNS if c not in columns]
        if missing:
            raise ClaimsError(f"{path}: missing column(s) {', '.join(missing)}")
        claims: list[Claim] = []
        seen: dict[str, int] = {}
        for n, raw in enumerate(reader, start=2):
            if None in raw:
                raise ClaimsError(f"{path}:{n}: more fields than columns (an unquoted comma?)")
            row = {k: (raw.get(k) or "").strip() for k in REQUIRED_COLUMNS}
            where = f"{path}:{n}"
            cid = row["id"]
            if not cid:
                raise ClaimsError(f"{where}: empty id")
            if cid in seen:
                raise ClaimsError(f"{where}: duplicate id {cid!r} (first on line {seen[cid]})")
            seen[cid] = n
            if not row["published"]:
                raise ClaimsError(f"{where}: {cid}: empty 'published'")
            if row["expect"] not in EXPECTATIONS:
                raise ClaimsError(
                    f"{where}: {cid}: expect {row['expect']!r} is not one of {', '.join(EXPECTATIONS)}"
                )
            if row["basis"] not in BASES:
                raise ClaimsError(
                    f"{where}: {cid}: basis {row['basis']!r} is not one of {', '.join(BASES)}"
                    + (" (every row states what its verdict rests on)" if not row["basis"] else "")
                )
            if row["expect"] == "inconclusive" and row["basis"] != "reconstruction":
                raise ClaimsError(f"{where}: {cid}: only a 'reconstruction' can be inconclusive, basis is {row['basis']!r}")
            try:
                parse_tolerance(row["tolerance"])
            except ValueError as exc:
                raise ClaimsError(f"{where}: {cid}: {exc}") from None
            if row["tolerance"] and _kind_of_published(row["published"]) != "number":
                raise ClaimsError(f"{where}: {cid}: a tolerance is given but 'published' is not a number")
            needs_note = bool(row["tolerance"]) or row["expect"] != "reproduce"
            if needs_note and not row["note"]:
                raise ClaimsError(
                    f"{where}: {cid}: a note is required with a tolerance or expect={row['expect']!r}"
                )
            claims.append(Claim(**row, row=n))
    if not claims:
        raise ClaimsError(f"{path}: no claims")
    for c in claims:
        target = same_finding_as(c.note)
        if target and (target not in seen or target == c.id):
            raise ClaimsError(f"{path}:{c.row}: {c.id}: the note says 'Same finding as {target}', "
                              "which is not another claim of this table")
    return claims


class Claims:
    """The claims of one paper, checked by its notebook.

    Parameters
    ----------
    paper : str
        The paper's slug, e.g. ``"05-spot-weld-gage-rr"``.
    claims_csv : path
        Its ``claims.csv``.
    output_dir : path, optional
        Where :meth:`report` writes ``<paper>.json``; nothing is written if
        ``None``.

    Raises
    ------
    ClaimsError
        When the table breaks the contract (:func:`load_claims`).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "claims.csv"
    >>> _ = f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note\\n"
    ...                  "t1.a,demo,12.34,mm,Table 1,,printed,reproduce,\\n"
    ...                  "t1.b,demo,7.19×10^6,N/m,Table 1,,equations,discrepancy,Eq. 3 gives less.\\n")
    >>> claims = Claims("demo", f)
    >>> claims.published("t1.b"), claims.published_value("t1.b"), claims.half_unit("t1.a")
    ('7.19×10^6', 7190000.0, 0.005)
    >>> _ = claims.check("t1.a", 12.3361)
    >>> _ = claims.check("t1.b", 5.0e6)
    >>> claims.counts()["reproduced"], claims.evidence_counts()["contradiction"]
    (1, 1)
    """

    def __init__(self, paper: str, claims_csv: str | Path, output_dir: str | Path | None = None):
        self.paper = paper
        self.path = Path(claims_csv)
        self.output_dir = Path(output_dir) if output_dir is not None else None
        self._claims = {c.id: c for c in load_claims(self.path)}

    @classmethod
    def for_paper(cls, paper: str, root: str | Path, write: bool = True) -> Claims:
        """The claims of ``paper`` under the book's ``root`` (``data/<paper>/claims.csv``).

        Parameters
        ----------
        paper : str
            The paper's slug.
        root : path
            The book's root.
        write : bool
            Write the report to ``<root>/_build/claims`` (else nowhere).

        Returns
        -------
        Claims
            The paper's claims, unchecked.

        Raises
        ------
        ClaimsError
            When the table is missing or breaks the contract.
        """
        root = Path(root)
        out = root / "_build" / "claims" if write else None
        return cls(paper, root / "data" / paper / "claims.csv", out)

    def __getitem__(self, cid: str) -> Claim:
        try:
            return self._claims[cid]
        except KeyError:
            raise ClaimsError(f"{self.path}: no claim with id {cid!r}") from None

    def __iter__(self):
        return iter(self._claims.values())

    def __len__(self) -> int:
        return len(self._claims)

    def published(self, cid: str) -> str:
        """The printed text of a claim (for captions that compare, never for computing).

        Parameters
        ----------
        cid : str
            The claim's id.

        Returns
        -------
        str
            The ``published`` column as written.

        Raises
        ------
        ClaimsError
            For an unknown id.
        """
        return self[cid].published

    def published_value(self, cid: str) -> float:
        """The printed number of a claim as a float (``7.19×10^6`` -> 7.19e6).

        An input of a later step, or a reference in prose; never a result to echo back.

        Parameters
        ----------
        cid : str
            The claim's id.

        Returns
        -------
        float
            The printed value (the claim's unit).

        Raises
        ------
        ClaimsError
            For an unknown id.
        ValueError
            When the claim's published text is not a number.
        """
        return parse_printed(self[cid].published).value

    def half_unit(self, cid: str) -> float:
        """Half a unit of the last printed digit of claim ``cid`` (the default tolerance).

        0.005 for ``12.34``, 5000 for ``7.19×10^6``.

        Parameters
        ----------
        cid : str
            The claim's id.

        Returns
        -------
        float
            The half unit (the claim's unit).

        Raises
        ------
        ClaimsError
            For an unknown id.
        ValueError
            When the claim's published text is not a number.
        """
        return parse_printed(self[cid].published).half_unit

    def print_readings(self, cid: str, value: float) -> dict[str, float]:
        """The two common print conventions of a number, as ``readings=`` for :meth:`check`.

        ``value`` rounded, or truncated to the printed digits of claim ``cid`` (DESIGN.md:
        a value that matches only when truncated is reproduced, the note saying so).

        Parameters
        ----------
        cid : str
            The claim whose printed digits are used.
        value : float
            The recomputed value (the claim's unit).

        Returns
        -------
        dict of str to float
            ``{"rounded": value, "truncated (print convention)": truncated}``.

        Raises
        ------
        ClaimsError
            For an unknown id.

        Examples
        --------
        >>> import pathlib, tempfile
        >>> f = pathlib.Path(tempfile.mkdtemp()) / "claims.csv"
        >>> _ = f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note\\n"
        ...                  "a,demo,8.63,,demo,,printed,reproduce,\\n")
        >>> Claims("demo", f).print_readings("a", 8.6376)
        {'rounded': 8.6376, 'truncated (print convention)': 8.63}
        """
        step = 2 * self.half_unit(cid)
        truncated = math.trunc(value / step) * step
        return {"rounded": value, "truncated (print convention)": float(f"{truncated:.12g}")}  # without float noise

    def printed_interval(self, cid: str, low: float = -1.0, high: float = 1.0) -> np.ndarray:
        """The interval ``[value + low h, value + high h]`` a printed number stands for.

        ``h`` is half a unit of the last printed digit of claim ``cid``; ``low=0, high=2`` gives the
        interval of a truncated number.

        Parameters
        ----------
        cid : str
            The claim's id.
        low, high : float
            The ends, in half units.

        Returns
        -------
        numpy.ndarray
            The two ends (the claim's unit).

        Raises
        ------
        ClaimsError
            For an unknown id.

        Examples
        --------
        >>> import pathlib, tempfile
        >>> f = pathlib.Path(tempfile.mkdtemp()) / "claims.csv"
        >>> _ = f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note\\n"
        ...                  "a,demo,8.63,,demo,,printed,reproduce,\\n")
        >>> Claims("demo", f).printed_interval("a").round(6).tolist()
        [8.625, 8.635]
        """
        return self.published_value(cid) + np.array([low, high], dtype=float) * self.half_unit(cid)

    def joint_witnesses(self, result, outputs: Mapping[str, str]):
        """The samples of a sweep at which every named claim matches its printed value at once.

        A joint-consistency check: two inconclusive rows may each be reachable inside the swept
        ranges, yet only at incompatible values of the inputs. An empty frame says no sample
        reproduces them together.

        Parameters
        ----------
        result : mechrepro.sweep.SweepResult
            The sweep.
        outputs : mapping
            Claim id -> the output of ``result`` that tests it.

        Returns
        -------
        pandas.DataFrame
            The rows of ``result.frame`` (inputs and outputs) where all claims match.

        Raises
        ------
        ClaimsError
            For an unknown id.

        Examples
        --------
        >>> import pathlib, tempfile
        >>> from mechrepro.sweep import Uniform, sweep
        >>> f = pathlib.Path(tempfile.mkdtemp()) / "claims.csv"
        >>> _ = f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note\\n"
        ...                  "a,demo,1.0,,demo,abs:0.3,reconstruction,reproduce,demo\\n"
        ...                  "b,demo,3.0,,demo,abs:0.3,reconstruction,reproduce,demo\\n")
        >>> claims = Claims("demo", f)
        >>> res = sweep(lambda x: {"a": x, "b": 3 * x}, [Uniform("x", 0, 2, "demo")], samples=64, processes=1)
        >>> w = claims.joint_witnesses(res, {"a": "a", "b": "b"})
        >>> bool(len(w) > 0 and w["x"].between(0.9, 1.1).all())
        True
        """
        frame = result.frame
        keep = np.ones(len(frame), dtype=bool)
        for cid, out in outputs.items():
            claim = self[cid]
            keep &= np.array([bool(claim.matches(v)) for v in frame[out]], dtype=bool)
        return frame[keep]

    def check_swept(self, result, outputs: Mapping[str, str], *, readings: Mapping | None = None,
                    flip_points: int = 65) -> None:
        """Check claims with a sweep: central value, :class:`Robustness` record and readings of each.

        Each claim gets its output's value at the central choice, the output's robustness record and,
        where the statement has readings, its value under each.

        Parameters
        ----------
        result : mechrepro.sweep.SweepResult
            The sweep over what the paper leaves open.
        outputs : mapping
            Claim id -> the output of ``result`` that tests it.
        readings : mapping, optional
            Output -> ``{reading: value}`` (:func:`mechrepro.sweep.central_readings`); outputs
            without an entry are checked without readings.
        flip_points : int
            Resolution of the threshold scan of each predicate
            (:meth:`mechrepro.sweep.SweepResult.robustness`).

        Raises
        ------
        ClaimsError
            As :meth:`check` does (e.g. an unknown id or a claim checked twice).
        KeyError
            For an output that ``result`` does not have.

        Examples
        --------
        >>> import pathlib, tempfile
        >>> from mechrepro.sweep import Uniform, sweep
        >>> f = pathlib.Path(tempfile.mkdtemp()) / "claims.csv"
        >>> _ = f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note\\n"
        ...                  "pos,demo,true,,demo,,reconstruction,reproduce,\\n")
        >>> claims = Claims("demo", f)
        >>> res = sweep(lambda x: {"pos": x > 0}, [Uniform("x", -1, 3, "demo")], samples=8, processes=1)
        >>> claims.check_swept(res, {"pos": "pos"})
        >>> claims["pos"].status, round(claims["pos"].robustness.fraction, 3)
        ('reproduced', 0.778)
        """
        for cid, out in outputs.items():
            self.check(cid, result.central[out], robustness=result.robustness(out, flip_points=flip_points),
                       readings=(readings or {}).get(out))

    def check(self, cid: str, value, input_bound: float | None = None, *,
              robustness: Robustness | None = None, readings: dict | None = None) -> Claim:
        """Record the recomputed ``value`` of claim ``cid`` and return the claim.

        Parameters
        ----------
        cid : str
            The claim's id.
        value : float, bool or str
            The recomputed value (for a reconstruction: at the central choice of
            what the paper leaves open).
        input_bound : float, optional
            Required exactly for claims whose tolerance is ``inputs``: the
            worst-case change of the value caused by the rounding of the
            paper's printed inputs (same unit as the claim).
        robustness : Robustness, optional
            Only for ``reconstruction`` rows: the sweep over the unprinted
            inputs, thresholds and readings the value depends on. A
            reconstruction that does not reproduce needs one; it decides
            between ``inconclusive`` and ``discrepancy``.
        readings : dict, optional
            ``reading -> value`` under each reasonable reading of an ambiguous
            statement (``value`` is the one we take as central); the claim is
            reproduced when any reading reproduces it.

        Returns
        -------
        Claim
            The claim, now checked (its :attr:`Claim.status` says the verdict).

        Raises
        ------
        ClaimsError
            For an unknown id, a claim checked twice, a claim marked
            ``unavailable``, a value of the wrong kind, a missing or unexpected
            ``input_bound``, or a robustness record on a row whose basis is not
            ``reconstruction`` or whose kind does not match the claim's.
        """
        claim = self[cid]
        if claim.checked:
            raise ClaimsError(f"{self.path}:{claim.row}: claim {cid!r} checked twice")
        if claim.expect == "unavailable":
            raise ClaimsError(f"{self.path}:{claim.row}: claim {cid!r} is marked unavailable; it cannot be checked")
        kind = claim.kind
        if kind == "bool" and not isinstance(value, (bool, np.bool_)):
            raise ClaimsError(f"{self.path}:{claim.row}: claim {cid!r} is qualitative; check it with a bool, got {value!r}")
        if kind == "number":
            try:
                value = float(value)
            except (TypeError, ValueError):
                raise ClaimsError(f"{self.path}:{claim.row}: claim {cid!r} needs a number, got {value!r}") from None
            if not math.isfinite(value):
                raise ClaimsError(f"{self.path}:{claim.row}: claim {cid!r}: the recomputed value is {value}")
        if kind == "category" and not isinstance(value, str):
            raise ClaimsError(f"{self.path}:{claim.row}: claim {cid!r} is a category; check it with text, got {value!r}")
        tol_kind = parse_tolerance(claim.tolerance)[0] if kind == "number" else None
        if tol_kind == "inputs":
            if input_bound is None or not (float(input_bound) >= 0) or not math.isfinite(float(input_bound)):
                raise ClaimsError(
                    f"{self.path}:{claim.row}: claim {cid!r} has tolerance 'inputs': pass input_bound >= 0"
                )
            claim.input_bound = float(input_bound)
        elif input_bound is not None:
            raise ClaimsError(
                f"{self.path}:{claim.row}: claim {cid!r} got input_bound but its tolerance is not 'inputs'"
            )
        where = f"{self.path}:{claim.row}: claim {cid!r}"
        if robustness is not None:
            if not isinstance(robustness, Robustness):
                raise ClaimsError(f"{where}: robustness must be a mechrepro.book.claims.Robustness, "
                                  f"got {type(robustness).__name__}")
            if claim.basis != "reconstruction":
                raise ClaimsError(f"{where}: basis is {claim.basis!r}; only a 'reconstruction' is judged by a sweep")
            needed = {"number": "range", "bool": "fraction", "category": "outcomes"}[kind]
            if getattr(robustness, needed) is None:
                raise ClaimsError(f"{where}: a {kind} claim needs a robustness record with {needed!r}")
        if readings is not None:
            if not isinstance(readings, dict) or not readings:
                raise ClaimsError(f"{where}: readings must be a non-empty dict reading -> value")
            for name, v in readings.items():
                if kind == "number" and not math.isfinite(float(v)):
                    raise ClaimsError(f"{where}: reading {name!r} gave {v}")
        if kind == "bool":
            value = bool(value)
        claim.reproduced = value
        claim.robustness = robustness
        claim.readings = dict(readings) if readings is not None else None
        claim.checked = True
        return claim

    def records(self) -> list[dict]:
        """Every claim as a JSON-ready dict, in the order of ``claims.csv``.

        Returns
        -------
        list of dict
            :meth:`Claim.to_dict` of each claim.
        """
        return [c.to_dict() for c in self]

    def counts(self) -> dict[str, int]:
        """Number of claims per status.

        Returns
        -------
        dict of str to int
            Status -> count, every one of :data:`STATUSES` present.
        """
        counts = dict.fromkeys(STATUSES, 0)
        for c in self:
            counts[c.status] += 1
        return counts

    def evidence_counts(self, *, findings: bool = False) -> dict[str, int]:
        """Number of claims per evidence class (:data:`EVIDENCE`).

        Discrepancies are split into contradictions of the paper's own numbers and robust
        disagreements of our reconstruction.

        Parameters
        ----------
        findings : bool
            Do not count rows that repeat another row's finding (:func:`evidence_counts`).

        Returns
        -------
        dict of str to int
            Evidence class -> count.
        """
        return evidence_counts(self.records(), findings=findings)

    def verdict(self, discrepancies_label: str | None = None) -> str:
        """The verdict box of the paper (HTML, which MyST passes through).

        The counts in the split by evidence (reproduced; contradictions in the paper's own numbers;
        robust disagreements of our reconstruction; inconclusive; unavailable; any FAILED), then one
        line per finding (discrepancy, inconclusive or FAILED: printed against ours and the first
        sentence of its note), each linked to its row of the claims table.

        Parameters
        ----------
        discrepancies_label : str, optional
            A MyST label of the notebook's diagnoses, linked from the list of findings.

        Returns
        -------
        str
            The HTML of the box, ending in a newline.
        """
        from .render import verdict_html

        ev = self.evidence_counts()
        checkable = len(self) - ev["unavailable"] - ev["calibration"]
        fitted = f", {ev['calibration']} used for calibration" if ev["calibration"] else ""
        title = (f"Verdict: {ev['reproduced']} of {checkable} checkable claims reproduced "
                 f"({len(self)} claims in all{fitted})")
        href = f"#{discrepancies_label}" if discrepancies_label else None
        return verdict_html(self.records(), self.paper, title, href) + "\n"

    def table(self):
        """The comparison as a pandas DataFrame.

        Returns
        -------
        pandas.DataFrame
            One row per claim: id, quantity, published, reproduced (as text, empty when unchecked), unit,
            tolerance, source, basis, status, reason, note.
        """
        import pandas as pd

        cols = ["id", "quantity", "published", "reproduced", "unit", "tolerance", "source", "basis", "status", "reason",
                "note"]
        records = self.records()
        df = pd.DataFrame(records, columns=cols)
        # formatted from the records themselves: pandas would turn the None of unchecked claims into NaN
        df["reproduced"] = [_format_value(r["reproduced"]) for r in records]
        return df

    def write_json(self) -> Path | None:
        """Write ``<output_dir>/<paper>.json`` (if an output dir is set).

        Returns
        -------
        pathlib.Path or None
            The file written (atomically, through a temporary file), or None without an output dir.
        """
        if self.output_dir is None:
            return None
        self.output_dir.mkdir(parents=True, exist_ok=True)
        out = self.output_dir / f"{self.paper}.json"
        tmp = out.with_suffix(".json.tmp")
        tmp.write_text(json.dumps(self.records(), indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
        tmp.replace(out)
        return out

    def report(self):
        """Write the JSON report and return the claims table for display.

        The table is compact HTML: id, quantity, printed, ours, status, basis; the note one click
        away; filters by evidence; one anchor per row. Never raises on a failed claim: the reader
        wants to see the table.

        Returns
        -------
        IPython.display.HTML
            The claims table (:func:`mechrepro.book.render.claims_table_html`).
        """
        from IPython.display import HTML

        from .render import claims_table_html

        self.write_json()
        return HTML(claims_table_html(self.records(), self.paper))


# a full stop that ends a sentence: not after an abbreviation of the papers (Eq., Sec., Fig., ...)
_SENTENCE_END = re.compile(r"(?<!\bEq)(?<!\bEqs)(?<!\bSec)(?<!\bSecs)(?<!\bFig)(?<!\bFigs)(?<!\bRef)(?<!\bNo)"
                           r"(?<!\be\.g)(?<!\bi\.e)(?<!\bvs)(?<!\bal)\.\s+(?=[A-Z])")


def first_sentence(text: str) -> str:
    """The first sentence of a note (up to the first '. ' or the end).

    A full stop after an abbreviation of the papers (Eq., Sec., Fig., e.g., ...) does not end it.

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
    text = " ".join(text.split())
    m = _SENTENCE_END.search(text)
    return text if m is None else text[: m.start() + 1]


def _plain(v):
    if hasattr(v, "item"):
        v = v.item()
    if isinstance(v, float) and not math.isfinite(v):
        return str(v)
    return v


def _format_value(v) -> str:
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return f"{v:.6g}"
    return str(v)
