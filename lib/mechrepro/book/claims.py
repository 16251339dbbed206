"""The claims contract between a paper and its notebook (DESIGN.md, *Claims* and *Evidence and robustness*).

``data/<paper>/claims.csv`` lists every quantitative statement a paper publishes. A notebook loads it
(:meth:`Claims.for_paper`), records each recomputed value with :meth:`Claims.check` (or a sweep with
:meth:`Claims.check_swept`) and ends with :meth:`Claims.report`, which writes
``_build/claims/<paper>.json``.

The verdict is the machinery's, never the notebook's:

* printed precision under the paper's one print convention (``conventions.csv``: rounding, truncation
  or either; how trailing zeros are read), applied to every row;
* a ``reconstruction`` row is judged by the *share* of its plausible box (the sampled points, in the
  passage's reading) where it reproduces: :func:`~mechrepro.book.evidence.verdict_from_share`;
* one reading per passage (rows that share a ``passage`` key), chosen for the whole passage;
* a calibrated constant (``calibrations.csv``) counts only inside its plausible range; rows that rest on
  an implausible fit must also hold with the constant held inside it;
* a row with ``same_as`` repeats another row's evidence: it takes that row's status and is counted once.
"""

from __future__ import annotations

import csv
import functools
import json
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .evidence import (
    EVIDENCE,
    EVIDENCE_LABELS,
    STATUSES,
    Conventions,
    PrintedNumber,
    evidence_class,
    evidence_counts,
    first_sentence,
    load_conventions,
    parse_printed,
    parse_tolerance,
    verdict_from_share,
)

__all__ = [
    "BASES", "CALIBRATION_PREFIX", "EVIDENCE", "EVIDENCE_LABELS", "EXPECTATIONS", "EXPECT_TO_STATUS", "NOT_SWEPT",
    "OPTIONAL_COLUMNS", "REQUIRED_COLUMNS", "STATUSES", "Calibration", "Claim", "Claims", "ClaimsError",
    "PrintedNumber", "Robustness", "evidence_class", "evidence_counts", "first_sentence", "load_calibrations",
    "load_claims", "parse_printed", "parse_tolerance", "record_status", "verdict_from_share",
]

REQUIRED_COLUMNS = ("id", "quantity", "published", "unit", "source", "tolerance", "basis", "expect", "passage",
                    "note")
#: columns a table may add: the row whose evidence this one repeats, the calibration it rests on, a stricter
#: print convention than the paper's
OPTIONAL_COLUMNS = ("same_as", "rests_on", "convention")
BASES = ("printed", "equations", "reconstruction")
EXPECTATIONS = ("reproduce", "discrepancy", "inconclusive", "unavailable")
EXPECT_TO_STATUS = {"reproduce": "reproduced", "discrepancy": "discrepancy", "inconclusive": "inconclusive",
                    "unavailable": "unavailable"}
#: the note of a calibration target starts with this (and the row is listed in calibrations.csv)
CALIBRATION_PREFIX = "Calibration target"
#: a reconstruction row checked without a sweep says, after this, why nothing unprinted moves it
NOT_SWEPT = "Not swept:"
_POINTER = re.compile(r"counted there|points here|checked on row|tested on row|counted on row|same finding as",
                      re.IGNORECASE)
_EXTRACTION_BLAME = re.compile(r"extraction error|garbled|mangled|scrambled|lost digit", re.IGNORECASE)
_ORDER = {"discrepancy": 0, "inconclusive": 1, "reproduced": 2}


class ClaimsError(ValueError):
    """A claims table or a check call breaks the contract."""


@dataclass(frozen=True)
class Robustness:
    """What a ``reconstruction`` verdict rests on: a sweep over what the paper leaves open.

    Built by :meth:`mechrepro.sweep.SweepResult.robustness` (or a model's own study); passed to
    :meth:`Claims.check`, which computes the share from ``values``.

    Parameters
    ----------
    inputs : dict
        ``name -> [low, high, why]``: each unprinted input or threshold, its plausible range and its source.
    samples : int
        Number of points of the box (``values``).
    central : object
        The value at the central choice (what figures and prose show; it decides nothing).
    readings : dict
        ``name -> [options, why]``: the choices swept (readings of the paper's words and model variants).
    range, fraction, outcomes : optional
        Summary of every evaluated point: ``(min, max)`` of a number, the fraction where a predicate holds,
        or the categories seen; exactly one is given.
    flips_at, sensitivity : dict, optional
        Where a threshold flips a predicate (others central); Sobol total indices.
    values : tuple, optional
        The value at every point of the plausible box (quasi-random samples, then the central point last): what
        the share counts. A record without them cannot decide a verdict.
    labels : tuple of str, optional
        The reading of each point (``"name = option; ..."`` over the reading choices; ``""`` without one).
    extra : tuple
        Values at points added to reach the published value (corners, swings, a targeted search): they make
        it reachable, they do not enter the share.
    search : dict, optional
        The targeted search made toward the published value (``method``, ``points``, ``closest``).
    reading_names : tuple of str
        Which of ``readings`` are readings of the paper's words (the passage chooses among their options).
    extra_labels : tuple of str, optional
        The reading of each added point (as ``labels``).

    Raises
    ------
    ValueError
        For ``samples`` not a positive integer, nothing varied, an input without ``[low, high, why]`` or with
        ``low > high``, a non-finite or inverted range, a fraction outside [0, 1], not exactly one of
        ``range``, ``fraction`` and ``outcomes``, or labels that do not match the values.

    Examples
    --------
    >>> r = Robustness(inputs={"cd": [0.6, 0.9, "typical values"]}, samples=3, central=1.0, range=(0.8, 1.3),
    ...                values=(0.8, 1.0, 1.3))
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
    values: tuple | None = None
    labels: tuple | None = None
    extra: tuple = ()
    search: dict | None = None
    reading_names: tuple = ()
    extra_labels: tuple | None = None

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
        if self.labels is not None and (self.values is None or len(self.labels) != len(self.values)):
            raise ValueError("robustness: labels need values, one label per value")
        if self.extra_labels is not None and len(self.extra_labels) != len(self.extra):
            raise ValueError("robustness: extra_labels need one label per added point")
        unknown = set(self.reading_names) - set(self.readings)
        if unknown:
            raise ValueError(f"robustness: reading_names {sorted(unknown)} are not among the readings")

    def to_dict(self) -> dict:
        """The JSON form.

        Returns
        -------
        dict
            Plain numbers and lists: inputs, readings, samples, central and the summaries given; the per-point values
            are left out (``added_points`` counts the points added by a search).
        """
        out = {"inputs": _plain(self.inputs), "readings": _plain(self.readings), "samples": int(self.samples),
               "central": _plain(self.central)}
        for key in ("range", "fraction", "flips_at", "outcomes", "sensitivity", "search"):
            if getattr(self, key) is not None:
                out[key] = _plain(getattr(self, key))
        if self.reading_names:
            out["reading_names"] = list(self.reading_names)
        out["added_points"] = len(self.extra)
        return out


@dataclass
class Calibration:
    """A model constant fitted to some claims, and its plausible range (``calibrations.csv``).

    Parameters
    ----------
    name, quantity, unit : str
        The constant, in words, and its unit.
    low, high : float
        Its plausible range (the constant's unit).
    source : str
        Where the range comes from (a handbook, a correlation, the paper's own data).
    targets : tuple of str
        The claims it is fitted to.
    note : str
        Anything else a reader needs.
    fits : tuple of float, optional
        The fitted value in every sample of the sweep (or one value), once recorded.

    Examples
    --------
    >>> c = Calibration("f", "friction", "kPa", 50.0, 200.0, "Heywood ch. 13", ("a",), "", fits=(120.0, 480.0))
    >>> c.share, c.plausible
    (0.5, True)
    """

    name: str
    quantity: str
    unit: str
    low: float
    high: float
    source: str
    targets: tuple
    note: str = ""
    fits: tuple | None = None

    @property
    def share(self) -> float | None:
        """Fraction [-] of the recorded fits inside the plausible range (None before any is recorded)."""
        if self.fits is None:
            return None
        return float(np.mean([self.low <= f <= self.high for f in self.fits]))

    @property
    def plausible(self) -> bool | None:
        """Whether the fit is plausible in at least half the samples (None before it is recorded)."""
        return None if self.share is None else self.share >= 0.5

    def to_dict(self) -> dict:
        """The JSON form of the calibration.

        Returns
        -------
        dict
            Name, quantity, unit, range, source, targets and note; the fits' range, share and count once recorded.
        """
        out = {"name": self.name, "quantity": self.quantity, "unit": self.unit, "low": self.low, "high": self.high,
               "source": self.source, "targets": list(self.targets), "note": self.note}
        if self.fits is not None:
            out |= {"fits": [min(self.fits), max(self.fits)], "share": self.share, "samples": len(self.fits)}
        return out


def load_calibrations(path: str | Path) -> dict[str, Calibration]:
    """Read ``calibrations.csv`` (``name,quantity,unit,low,high,source,targets,note``; targets ``;``-separated).

    Parameters
    ----------
    path : path
        The file.

    Returns
    -------
    dict of str to Calibration

    Raises
    ------
    ClaimsError
        Naming file and line: a missing column, a repeated name, a non-numeric or inverted range, no source,
        no target.
    """
    path = Path(path)
    out: dict[str, Calibration] = {}
    with path.open(newline="", encoding="utf-8") as fh:
        reader = csv.DictReader(fh)
        cols = ("name", "quantity", "unit", "low", "high", "source", "targets", "note")
        missing = [c for c in cols if c not in (reader.fieldnames or [])]
        if missing:
            raise ClaimsError(f"{path}: missing column(s) {', '.join(missing)}")
        for n, row in enumerate(reader, start=2):
            row = {k: (row.get(k) or "").strip() for k in cols}
            where = f"{path}:{n}: {row['name'] or '(no name)'}"
            if not row["name"] or row["name"] in out:
                raise ClaimsError(f"{where}: empty or repeated name")
            try:
                low, high = float(row["low"]), float(row["high"])
            except ValueError:
                raise ClaimsError(f"{where}: low and high must be numbers") from None
            if not low <= high:
                raise ClaimsError(f"{where}: low > high")
            if not row["source"]:
                raise ClaimsError(f"{where}: a plausible range needs its source")
            targets = tuple(t.strip() for t in row["targets"].split(";") if t.strip())
            if not targets:
                raise ClaimsError(f"{where}: no target claim")
            out[row["name"]] = Calibration(row["name"], row["quantity"], row["unit"], low, high, row["source"],
                                           targets, row["note"])
    return out


def _kind_of_published(text: str) -> str:
    if text.strip().lower() in ("true", "false"):
        return "bool"
    try:
        parse_printed(text)
        return "number"
    except ValueError:
        return "category"


@functools.lru_cache(maxsize=4096)
def _label_dict(label: str) -> dict:
    """A reading label as an assignment: ``"a = x; b = y"`` -> {a: x, b: y}; an opaque label -> {reading: it}."""
    parts = [p.strip() for p in str(label).split(";") if p.strip()]
    if parts and all(" = " in p for p in parts):
        return dict(p.split(" = ", 1) for p in parts)
    return {"reading": str(label)} if label else {}


@functools.lru_cache(maxsize=65536)
def _compatible(point: str, reading: str | None) -> bool:
    if reading is None or not point:
        return True
    a, b = _label_dict(point), _label_dict(reading)
    return all(a[k] == b[k] for k in a.keys() & b.keys())


@dataclass(eq=False)
class Claim:
    """One row of ``claims.csv`` and, once checked, its recomputed value and its evidence.

    Parameters
    ----------
    id, quantity, published, unit, source, tolerance, basis, expect, passage, note : str
        The row's columns (DESIGN.md, *Claims*).
    same_as, rests_on, convention : str
        The optional columns: the row whose evidence this row repeats, the calibration its value rests on,
        a print convention stricter than the paper's.
    row : int
        Line of ``claims.csv`` (for messages).
    reproduced : object
        The recomputed value, once checked (at the central choice for a reconstruction).
    input_bound : float, optional
        The propagated input rounding (tolerance ``inputs``; the claim's unit).
    checked : bool
        Whether :meth:`Claims.check` recorded it.
    robustness : Robustness, optional
        The sweep record of a reconstruction.
    readings : dict, optional
        ``reading -> value`` of a row judged without a sweep.
    held : Robustness, optional
        The sweep with a calibrated constant held inside its plausible range (rows with ``rests_on``).
    group : Claims, optional
        The table the row belongs to (its conventions, calibrations and passages).

    Examples
    --------
    >>> c = Claim("a", "demo", "12.34", "mm", "Table 1", "", "printed", "reproduce", "", "")
    >>> c.kind, c.matches(12.336), c.tolerance_text()
    ('number', True, '±0.005 (printed, rounding)')
    """

    id: str
    quantity: str
    published: str
    unit: str
    source: str
    tolerance: str
    basis: str
    expect: str
    passage: str
    note: str
    same_as: str = ""
    rests_on: str = ""
    convention: str = ""
    row: int = 0
    reproduced: object = None
    input_bound: float | None = None
    checked: bool = False
    robustness: Robustness | None = None
    readings: dict | None = None
    held: Robustness | None = None
    group: Claims | None = field(default=None, repr=False)
    _memo: dict = field(default_factory=dict, init=False, repr=False)

    @property
    def kind(self) -> str:
        """``number``, ``bool`` or ``category``, from the published text."""
        return _kind_of_published(self.published)

    @property
    def conventions(self) -> Conventions:
        """The paper's print conventions (the default, rounding, outside a :class:`Claims`)."""
        return self.group.conventions if self.group is not None else Conventions()

    @property
    def rule(self) -> str:
        """The print rule this row is judged by: its own stricter one, or the paper's."""
        return self.convention or self.conventions.print

    @property
    def printed(self) -> PrintedNumber:
        """The published number with its precision under the paper's trailing-zeros convention."""
        return parse_printed(self.published, self.conventions.trailing_zeros)

    @property
    def calibration(self) -> Calibration | None:
        """The calibration this row is a target of, if any."""
        if self.group is None:
            return None
        return next((c for c in self.group.calibrations.values() if self.id in c.targets), None)

    def matches(self, value) -> bool:
        """Whether ``value`` reproduces the published text under the row's tolerance and the paper's convention.

        Parameters
        ----------
        value : float, bool or str
            A recomputed value (the claim's unit), a predicate or a category.

        Returns
        -------
        bool
            For a number: within the tolerance (a non-finite value never matches); a bool: equal; a category:
            equal ignoring case and surrounding blanks.

        Examples
        --------
        >>> c = Claim("a", "demo", "12.34", "mm", "demo", "rel:0.01", "printed", "reproduce", "", "why")
        >>> c.matches(12.45), c.matches(12.5), c.matches(float("nan"))
        (True, False, False)
        """
        kind = self.kind
        if kind == "bool":
            return bool(value) == (self.published.strip().lower() == "true")
        if kind == "category":
            return str(value).strip().lower() == self.published.strip().lower()
        x = float(value)
        if not math.isfinite(x):
            return False
        printed = self.printed
        tol_kind, amount = parse_tolerance(self.tolerance)
        if tol_kind == "printed":
            return printed.contains(x, rule=self.rule)
        if tol_kind == "inputs":
            return printed.contains(x, extra=self.input_bound or 0.0, rule=self.rule)
        if tol_kind == "abs":
            return abs(x - printed.value) <= amount + printed.half_unit * 1e-9
        return abs(x - printed.value) <= amount * abs(printed.value)

    # -- readings and shares -------------------------------------------------------------------------------------

    def reading_labels(self) -> list[str]:
        """The readings this row was evaluated under.

        Returns
        -------
        list of str
            The labels of its ``readings``, or of its box's points (the central point's first); empty without any.
        """
        if self.readings:
            return list(self.readings)
        rob = self.robustness
        if rob is not None and rob.labels:  # the central point's reading first (it breaks ties)
            return list(dict.fromkeys(lab for lab in (rob.labels[-1], *rob.labels) if lab))
        return []

    @property
    def reading(self) -> str | None:
        """The reading of the statement this row is judged under: its passage's (None without readings)."""
        if not self.reading_labels():
            return None
        if self.group is not None:
            return self.group.passage_reading(self)
        return max(self.reading_labels(), key=lambda r: self._score(r))

    def _score(self, reading):
        share = self._share(reading)
        return (self._outcome(reading) == "reproduced", -1.0 if share is None else share)

    def _box(self, reading, rob=None) -> list:
        rob = rob or self.robustness
        labels = rob.labels or ("",) * len(rob.values)
        return [v for v, lab in zip(rob.values, labels, strict=True) if _compatible(lab, reading)]

    def _reading_range(self, rob) -> dict:
        """``{"reading_range": [lo, hi]}`` of a number's points in the row's reading where readings split the box."""
        if self.kind != "number" or rob.values is None or not rob.labels or not self.reading:
            return {}
        x = np.array([float(v) for v in self._box(self.reading, rob)], dtype=float)
        x = x[np.isfinite(x)]
        return {"reading_range": [float(x.min()), float(x.max())]} if x.size else {}

    def _share(self, reading) -> float | None:
        """Share of the box reproducing the row under ``reading`` (None where it has no box); memoised per reading."""
        if reading not in self._memo:
            self._memo[reading] = self._compute_share(reading)
        return self._memo[reading]

    def _compute_share(self, reading) -> float | None:
        """Share of the box reproducing the row under ``reading``, computed."""
        if self.calibration is not None:
            cal = self.calibration
            if not self.checked or not self.matches(self.reproduced):
                return 0.0
            return 1.0 if cal.share is None else cal.share
        if self.basis != "reconstruction":
            if self.readings:
                return float(self.matches(self.readings[reading])) if reading in self.readings else None
            return float(self.matches(self.reproduced)) if self.checked else None
        rob = self.robustness
        if rob is None:
            return float(self.matches(self.reproduced)) if self.checked and NOT_SWEPT in self.note else None
        if rob.values is None:
            return None
        box = self._box(reading)
        share = float(np.mean([self.matches(v) for v in box])) if box else None
        if share is not None and self._capped():
            held = self.held
            if held is None or held.values is None:
                return share
            hbox = self._box(reading, held)
            share = min(share, float(np.mean([self.matches(v) for v in hbox])) if hbox else 0.0)
        return share

    def _searched(self) -> bool:
        """Whether a targeted search was made where the verdict looks: on the held box when the fit is implausible."""
        if self._capped() and self.held is not None:
            return self.held.search is not None
        return self.robustness is not None and self.robustness.search is not None

    def _capped(self) -> bool:
        """Whether the row rests on a calibration whose fit is implausible."""
        if not self.rests_on or self.group is None:
            return False
        return self.group.calibrations[self.rests_on].plausible is False

    @property
    def share(self) -> float | None:
        """The share [-] of the plausible box where the row reproduces, in its passage's reading.

        None for rows judged without a box (printed and equations rows, unchecked rows).
        """
        if self.basis != "reconstruction" or not self.checked:
            return None
        return self._share(self.reading)

    def share_under(self, reading: str | None) -> float | None:
        """The share [-] of the plausible box reproducing the row under one reading (None: every point).

        For the page that shows how a passage's readings compare; the verdict uses :attr:`share` (the passage's
        one reading).

        Parameters
        ----------
        reading : str or None
            A label of :meth:`reading_labels`.

        Returns
        -------
        float or None
            The share, or None where the row has no box or no point in that reading.
        """
        return self._share(reading) if self.checked else None

    def reachable(self, reading=None) -> bool:
        """Whether any evaluated point (added ones included) reaches the published value.

        A number inside the range of the computed values (or matching one of them), a predicate that takes
        its printed value somewhere, a category among the outcomes.

        Parameters
        ----------
        reading : str, optional
            Restrict the box's points to this reading (default: the row's reading).

        Returns
        -------
        bool
            False without a robustness record.
        """
        rob = self.robustness
        if rob is None:
            return False
        reading = self.reading if reading is None else reading
        key = ("reachable", reading)
        if key not in self._memo:
            self._memo[key] = self._reaches(reading)
        return self._memo[key]

    def _reaches(self, reading) -> bool:
        """Whether any evaluated point reaches the published value under ``reading`` (computed)."""
        rob = self.robustness
        if self._capped() and self.held is not None and self.held.values is not None:
            rob = self.held  # the fitted constant is implausible: only points with it held inside its range count
        points = list(self._box(reading, rob)) if rob.values is not None else []
        extra_labels = rob.extra_labels or ("",) * len(rob.extra)
        points += [v for v, lab in zip(rob.extra, extra_labels, strict=True) if _compatible(lab, reading)]
        kind = self.kind
        if kind != "number":
            if not points and rob.fraction is not None:  # a record without per-point values
                target = self.published.strip().lower() == "true"
                return rob.fraction > 0 if target else rob.fraction < 1
            if not points and rob.outcomes is not None:
                return any(self.matches(o) for o in rob.outcomes)
            return any(self.matches(v) for v in points)
        x = np.array([float(v) for v in points], dtype=float)
        x = x[np.isfinite(x)]
        lo, hi = (float(x.min()), float(x.max())) if x.size else tuple(float(v) for v in rob.range)
        return any(self.matches(v) for v in (lo, hi)) or lo <= self.printed.value <= hi

    def _outcome(self, reading) -> str | None:
        if not self.checked:
            return None
        if self.calibration is not None:
            share = self._share(reading)
            return verdict_from_share(share, share > 0, True)
        if self.basis != "reconstruction":
            share = self._share(reading)
            return "reproduced" if share else "discrepancy"
        rob = self.robustness
        if rob is None:
            if NOT_SWEPT in self.note:
                return "reproduced" if self.matches(self.reproduced) else "discrepancy"
            return "unswept"
        share = self._share(reading)
        if share is None:
            return "unsampled"
        out = verdict_from_share(share, self.reachable(reading), self._searched())
        if out == "reproduced" and self._capped() and self.held is None:
            out = "inconclusive"
        return out

    @property
    def outcome(self) -> str | None:
        """What the check found, before comparison with ``expect`` (None when not checked).

        ``reproduced``, ``inconclusive`` or ``discrepancy``; ``unswept`` for a reconstruction without a sweep
        or a "Not swept:" note, ``unsampled`` for a record without per-point values.
        """
        return self._outcome(self.reading)

    @property
    def status(self) -> str:
        """The outcome, ``FAILED`` wherever it differs from ``expect``; a ``same_as`` row takes its row's."""
        if self.expect == "unavailable":
            return "unavailable"
        if self.same_as and self.group is not None:
            other = self.group[self.same_as]
            if not self.checked:
                return other.status
            return other.status if self.outcome == other.outcome else "FAILED"
        outcome = self.outcome
        return outcome if outcome == EXPECT_TO_STATUS[self.expect] else "FAILED"

    @property
    def reason(self) -> str:
        """Why a claim FAILED (empty otherwise)."""
        if self.status != "FAILED":
            return ""
        if self.same_as and self.group is not None and self.checked:
            other = self.group[self.same_as]
            if self.outcome != other.outcome:
                return f"its own check gives {self.outcome!r}, the row it repeats ({self.same_as}) {other.outcome!r}"
        if not self.checked:
            return "never checked"
        outcome = self.outcome
        share = self.share
        pct = "" if share is None else f" (share {100 * share:.0f} % of the plausible box)"
        if outcome == "unswept":
            return ("a reconstruction must be swept (pass robustness=) or its note must say after "
                    f"{NOT_SWEPT!r} why nothing unprinted moves it")
        if outcome == "unsampled":
            return "the robustness record has no per-point values: the share cannot be computed"
        if outcome == "reproduced":
            return "now reproduces" + pct + ": change expect to 'reproduce'"
        if outcome == "inconclusive":
            if self.basis == "reconstruction" and share == 0 and not self.reachable() and self.robustness is not None \
                    and self.robustness.search is None:
                return "no point reaches it, but no targeted search was recorded: 'inconclusive' until one fails"
            if self._capped() and self.held is None:
                return (f"rests on the implausible calibration {self.rests_on!r}: it must also hold with the "
                        "constant held inside its range (pass held=)")
            return "reachable, in less than half of the plausible box" + pct + ": 'inconclusive', not " + repr(
                self.expect)
        if self.expect == "inconclusive" or (self.expect == "reproduce" and self.basis == "reconstruction"):
            return "no point of the plausible box reaches it and the targeted search failed: a robust 'discrepancy'"
        return "does not reproduce"

    @property
    def evidence(self) -> str:
        """The evidence class of the status (a key of :data:`EVIDENCE`)."""
        return evidence_class(self.status, self.basis, calibration=self.calibration is not None)

    def shown_value(self):
        """The value the "ours" column shows: the one of the reading that set the status.

        Returns
        -------
        object
            For a row with readings, the value under the passage's reading; for a swept row judged under a reading
            other than the central one, the median (a number) or the majority (a predicate) of the box's points in
            that reading; otherwise the central value.
        """
        reading = self.reading
        if self.readings and reading in self.readings:
            return self.readings[reading]
        rob = self.robustness
        if reading is None or rob is None or rob.values is None or not rob.labels:
            return self.reproduced
        central_label = rob.labels[-1]  # the central point is the last of the box
        if _compatible(central_label, reading):
            return self.reproduced
        box = self._box(reading)
        if self.kind == "number":
            return float(np.median(np.array(box, dtype=float)))
        if self.kind == "bool":
            return bool(np.mean([bool(v) for v in box]) >= 0.5)
        return self.reproduced

    def tolerance_text(self) -> str:
        """The tolerance in words.

        Returns
        -------
        str
            ``±h (printed, rule)``, with ``±b (input rounding)`` for ``inputs``, ``rel:x``/``abs:x``, ``exact`` (a
            predicate) or ``same category``.
        """
        kind = self.kind
        if kind != "number":
            return "exact" if kind == "bool" else "same category"
        tol_kind, amount = parse_tolerance(self.tolerance)
        half = self.printed.half_unit
        if tol_kind == "printed":
            return f"±{half:g} (printed, {self.rule})"
        if tol_kind == "inputs":
            bound = self.input_bound if self.input_bound is not None else float("nan")
            return f"±{half:g} (printed, {self.rule}) ±{bound:.3g} (input rounding)"
        return f"{tol_kind}:{amount:g}"

    def to_dict(self) -> dict:
        """The JSON record of ``report()``.

        Returns
        -------
        dict
            The row's columns, the recomputed and shown values, status, outcome, evidence, reason, reading and share,
            the readings, the robustness record (with share, reachable, searched) and the calibration, as given.
        """
        out = {
            "id": self.id, "quantity": self.quantity, "published": self.published,
            "reproduced": _plain(self.reproduced), "unit": self.unit, "source": self.source,
            "tolerance": self.tolerance_text() if self.checked or self.kind != "number" else self.tolerance,
            "basis": self.basis, "expect": self.expect, "passage": self.passage, "same_as": self.same_as,
            "rests_on": self.rests_on, "status": self.status, "outcome": self.outcome, "evidence": self.evidence,
            "reason": self.reason, "note": self.note, "reading": self.reading, "shown": _plain(self.shown_value()),
        }
        share = self.share
        if share is not None:
            out["share"] = share
        if self.readings:
            out["readings"] = {k: _plain(v) for k, v in self.readings.items()}
        if self.robustness is not None:
            rob = self.robustness.to_dict()
            rob |= {"share": share, "reachable": self.reachable(), "searched": self._searched()}
            rob |= self._reading_range(self.robustness)
            if self._capped():
                rob["capped"] = self.held is None
                if self.held is not None:
                    rob["held"] = self.held.to_dict() | self._reading_range(self.held)
            out["robustness"] = rob
        if self.calibration is not None:
            out["calibration"] = self.calibration.to_dict()
        return out


def record_status(rec: dict, records: Mapping[str, dict] | None = None) -> str:
    """Recompute a record's status from what it carries (the runner's check that no notebook set it by hand).

    A swept reconstruction row's outcome follows from its ``share``, ``reachable`` and ``searched``
    (:func:`verdict_from_share`); a calibration target's from its calibration's share; a ``same_as`` row takes
    the status of the row it repeats; other rows keep their recorded ``outcome``.

    Parameters
    ----------
    rec : dict
        A claim record of the JSON report.
    records : mapping, optional
        Id -> record of the same report (to resolve ``same_as``).

    Returns
    -------
    str
        The status (``FAILED`` where the outcome differs from ``expect``).

    Examples
    --------
    >>> rec = {"id": "a", "expect": "reproduce", "basis": "reconstruction", "outcome": "reproduced",
    ...        "share": 0.3, "robustness": {"reachable": True, "searched": False}}
    >>> record_status(rec), record_status(rec | {"share": 0.8})
    ('FAILED', 'reproduced')
    """
    if rec["expect"] == "unavailable":
        return "unavailable"
    if rec.get("same_as") and records is not None and rec["same_as"] in records:
        other = records[rec["same_as"]]
        own = rec.get("outcome")
        mine = record_status(other, None)
        return mine if own in (None, other.get("outcome")) else "FAILED"
    outcome = rec.get("outcome")
    rob = rec.get("robustness") or {}
    share = rec.get("share")
    if rec.get("calibration") is not None and share is not None:
        outcome = verdict_from_share(share, share > 0, True)
    elif rec.get("basis") == "reconstruction" and share is not None and rob:
        outcome = verdict_from_share(share, bool(rob.get("reachable")), bool(rob.get("searched")))
        if outcome == "reproduced" and rob.get("capped"):
            outcome = "inconclusive"
    return outcome if outcome == EXPECT_TO_STATUS[rec["expect"]] else "FAILED"


def load_claims(path: str | Path) -> list[Claim]:
    """Read and validate a ``claims.csv``, refusing every breach of the contract.

    Parameters
    ----------
    path : path
        The claims table (UTF-8 CSV with the :data:`REQUIRED_COLUMNS`, optionally :data:`OPTIONAL_COLUMNS`).

    Returns
    -------
    list of Claim
        The rows, unchecked, in file order.

    Raises
    ------
    ClaimsError
        Naming the file, the row and the problem: no such file, a missing column, a row with more fields than
        columns, an empty or duplicate id, an empty ``published``, an unknown ``expect`` or ``basis``,
        ``inconclusive`` on a row that is not a reconstruction, a malformed tolerance, a tolerance on a
        non-numeric claim, a missing note where one is required, a ``same_as`` that names no other row (or a
        row that itself repeats one, or one of another expectation), a note that points to another row without
        ``same_as``, an ``unavailable`` row that blames the extraction without the other copy as evidence, an
        unknown ``convention``, or an empty table.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "claims.csv"
    >>> _ = f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,passage,note\\n"
    ...                  "a,demo,1.5,,demo,abs:2,printed,reproduce,,\\n")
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
            row = {k: (raw.get(k) or "").strip() for k in REQUIRED_COLUMNS + OPTIONAL_COLUMNS}
            _check_row(path, n, row, seen)
            seen[row["id"]] = n
            claims.append(Claim(**row, row=n))
    if not claims:
        raise ClaimsError(f"{path}: no claims")
    by_id = {c.id: c for c in claims}
    for c in claims:
        if not c.same_as:
            continue
        where = f"{path}:{c.row}: {c.id}: same_as {c.same_as!r}"
        other = by_id.get(c.same_as)
        if other is None or other is c:
            raise ClaimsError(f"{where} is not another claim of this table")
        if other.same_as:
            raise ClaimsError(f"{where} itself repeats {other.same_as!r}: name that row")
        if other.expect != c.expect:
            raise ClaimsError(f"{where}: the two rows expect {c.expect!r} and {other.expect!r}; a row that repeats "
                              "another's evidence has its status")
    return claims


def _check_row(path: Path, n: int, row: dict, seen: dict) -> None:
    where = f"{path}:{n}"
    cid = row["id"]
    if not cid:
        raise ClaimsError(f"{where}: empty id")
    if cid in seen:
        raise ClaimsError(f"{where}: duplicate id {cid!r} (first on line {seen[cid]})")
    where = f"{where}: {cid}"
    if not row["published"]:
        raise ClaimsError(f"{where}: empty 'published'")
    if row["expect"] not in EXPECTATIONS:
        raise ClaimsError(f"{where}: expect {row['expect']!r} is not one of {', '.join(EXPECTATIONS)}")
    if row["basis"] not in BASES:
        raise ClaimsError(f"{where}: basis {row['basis']!r} is not one of {', '.join(BASES)}"
                          + (" (every row states what its verdict rests on)" if not row["basis"] else ""))
    if row["expect"] == "inconclusive" and row["basis"] != "reconstruction":
        raise ClaimsError(f"{where}: only a 'reconstruction' can be inconclusive, basis is {row['basis']!r}")
    try:
        parse_tolerance(row["tolerance"])
    except ValueError as exc:
        raise ClaimsError(f"{where}: {exc}") from None
    if row["tolerance"] and _kind_of_published(row["published"]) != "number":
        raise ClaimsError(f"{where}: a tolerance is given but 'published' is not a number")
    needs_note = bool(row["tolerance"]) or row["expect"] != "reproduce" or bool(row["convention"])
    if needs_note and not row["note"]:
        raise ClaimsError(f"{where}: a note is required with a tolerance or expect={row['expect']!r}")
    if _POINTER.search(row["note"]) and not row["same_as"]:
        raise ClaimsError(f"{where}: the note points to another row ({_POINTER.search(row['note']).group(0)!r}) "
                          "but same_as is empty")
    if row["expect"] == "unavailable" and _EXTRACTION_BLAME.search(row["note"]) and "other copy" not in row["note"]:
        raise ClaimsError(f"{where}: an extraction error is blamed without evidence: name the other copy of the "
                          "token that disagrees ('other copy: ...')")
    if row["convention"] and row["convention"] not in ("rounding", "truncation"):
        raise ClaimsError(f"{where}: convention {row['convention']!r} must be 'rounding' or 'truncation' (a row may "
                          "only be stricter than the paper's convention)")


class Claims:
    """The claims of one paper, checked by its notebook.

    Parameters
    ----------
    paper : str
        The paper's slug, e.g. ``"05-spot-weld-gage-rr"``.
    claims_csv : path
        Its ``claims.csv``.
    output_dir : path, optional
        Where :meth:`report` writes ``<paper>.json``; nothing is written if None.
    conventions : Conventions or path, optional
        The paper's print conventions (default: ``conventions.csv`` beside ``claims_csv`` if there is one,
        else rounding with significant trailing zeros).
    calibrations : mapping or path, optional
        The calibrated constants (default: ``calibrations.csv`` beside ``claims_csv`` if there is one).

    Raises
    ------
    ClaimsError
        When a table breaks the contract (:func:`load_claims`), a row's ``convention`` is not stricter than the
        paper's, ``rests_on`` names no calibration, a calibration target is not a reconstruction row of the
        table, or a "Calibration target" note and the calibrations disagree.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> f = pathlib.Path(tempfile.mkdtemp()) / "claims.csv"
    >>> _ = f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,passage,note\\n"
    ...                  "t1.a,demo,12.34,mm,Table 1,,printed,reproduce,,\\n"
    ...                  "t1.b,demo,7.19×10^6,N/m,Table 1,,equations,discrepancy,,Eq. 3 gives less.\\n")
    >>> claims = Claims("demo", f)
    >>> _ = claims.check("t1.a", 12.3361)
    >>> _ = claims.check("t1.b", 5.0e6)
    >>> claims.counts()["reproduced"], claims.evidence_counts()["contradiction"]
    (1, 1)
    """

    def __init__(self, paper: str, claims_csv: str | Path, output_dir: str | Path | None = None, *,
                 conventions: Conventions | str | Path | None = None,
                 calibrations: Mapping | str | Path | None = None):
        self.paper = paper
        self.path = Path(claims_csv)
        self.output_dir = Path(output_dir) if output_dir is not None else None
        here = self.path.parent
        if conventions is None and (here / "conventions.csv").is_file():
            conventions = here / "conventions.csv"
        try:
            self.conventions = (conventions if isinstance(conventions, Conventions) else
                                load_conventions(conventions) if conventions is not None else Conventions())
        except ValueError as exc:
            raise ClaimsError(str(exc)) from None
        if calibrations is None and (here / "calibrations.csv").is_file():
            calibrations = here / "calibrations.csv"
        self.calibrations = (dict(calibrations) if isinstance(calibrations, Mapping) else
                             load_calibrations(calibrations) if calibrations is not None else {})
        self._claims = {c.id: c for c in load_claims(self.path)}
        for c in self._claims.values():
            c.group = self
        self._readings: dict | None = None
        self._validate()

    def _validate(self) -> None:
        conv = self.conventions
        for c in self._claims.values():
            where = f"{self.path}:{c.row}: {c.id}"
            if c.convention and conv.print != "either":
                raise ClaimsError(f"{where}: convention {c.convention!r} is not stricter than the paper's "
                                  f"{conv.print!r}")
            if c.rests_on and c.rests_on not in self.calibrations:
                raise ClaimsError(f"{where}: rests_on {c.rests_on!r} is not a calibration of this paper")
            is_target = any(c.id in cal.targets for cal in self.calibrations.values())
            if c.note.startswith(CALIBRATION_PREFIX) and self.calibrations and not is_target:
                raise ClaimsError(f"{where}: the note says {CALIBRATION_PREFIX!r} but no calibration lists it")
        for cal in self.calibrations.values():
            for t in cal.targets:
                if t not in self._claims:
                    raise ClaimsError(f"calibration {cal.name!r}: target {t!r} is not a claim of {self.path}")
                if self._claims[t].basis != "reconstruction":
                    raise ClaimsError(f"calibration {cal.name!r}: target {t!r} must be a reconstruction row")
        for key, ids in (conv.shown_by or {}).items():
            unknown = [i for i in ids if i not in self._claims]
            if unknown:
                raise ClaimsError(f"{conv.source}: {key}: rows {unknown} are not claims of {self.path}")

    @classmethod
    def for_paper(cls, paper: str, root: str | Path, write: bool = True) -> Claims:
        """The claims of ``paper`` under the book's ``root`` (``data/<paper>/``, whose conventions are required).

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

        Raises
        ------
        ClaimsError
            When a table is missing (``conventions.csv`` included) or breaks the contract.
        """
        root = Path(root)
        data = root / "data" / paper
        if not (data / "conventions.csv").is_file():
            raise ClaimsError(f"{data / 'conventions.csv'}: missing; every paper declares its print conventions")
        return cls(paper, data / "claims.csv", root / "_build" / "claims" if write else None)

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
        """The printed number of a claim as a float (``7.19×10^6`` -> 7.19e6): an input of a later step.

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
        return self[cid].printed.value

    def half_unit(self, cid: str) -> float:
        """Half a unit of the last printed digit of claim ``cid`` (under the paper's trailing-zeros rule).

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
        """
        return self[cid].printed.half_unit

    def printed_interval(self, cid: str, low: float | None = None, high: float | None = None) -> np.ndarray:
        """The interval ``[value + low h, value + high h]`` a printed number stands for (``h``: half unit).

        By default the ends follow the row's print rule: ``[-1, 1]`` rounded, ``[0, 2]`` truncated (mirrored for a
        negative number), ``[-1, 2]`` either.

        Parameters
        ----------
        cid : str
            The claim's id.
        low, high : float, optional
            The ends, in half units (both or neither).

        Returns
        -------
        numpy.ndarray
            The two ends (the claim's unit).

        Raises
        ------
        ClaimsError
            For an unknown id, or one end given without the other.

        Examples
        --------
        >>> import pathlib, tempfile
        >>> f = pathlib.Path(tempfile.mkdtemp()) / "claims.csv"
        >>> _ = f.write_text("id,quantity,published,unit,source,tolerance,basis,expect,passage,note\\n"
        ...                  "a,demo,8.63,,demo,,printed,reproduce,,\\n")
        >>> Claims("demo", f).printed_interval("a").round(6).tolist()
        [8.625, 8.635]
        """
        if (low is None) != (high is None):
            raise ClaimsError(f"printed_interval({cid!r}): give both ends or neither")
        if low is None:
            rule, value = self[cid].rule, self.published_value(cid)
            low, high = {"rounding": (-1.0, 1.0), "truncation": (0.0, 2.0), "either": (-1.0, 2.0)}[rule]
            if value < 0 and rule != "rounding":
                low, high = -high, -low
        return self.published_value(cid) + np.array([low, high], dtype=float) * self.half_unit(cid)

    # -- readings per passage --------------------------------------------------------------------------------------

    def passage_rows(self, claim: Claim) -> list[Claim]:
        """The rows stated together with ``claim``.

        Parameters
        ----------
        claim : Claim
            A row of this table.

        Returns
        -------
        list of Claim
            The rows of its passage, in table order; the row alone when its passage is empty.
        """
        if not claim.passage:
            return [claim]
        return [c for c in self._claims.values() if c.passage == claim.passage]

    def passage_reading(self, claim: Claim) -> str | None:
        """The one reading of ``claim``'s passage: the one under which most of its rows reproduce.

        Candidates are the readings its rows were evaluated under; ties are broken by the sum of the rows'
        shares, then by the order the readings were first given (the central point's first). A printed row that
        shares a passage with a swept reading names its readings with the sweep's labels (``"name = option"``).
        A reading under which some row of the passage was not evaluated is not a candidate (unless no reading is
        common to all).

        Parameters
        ----------
        claim : Claim
            A row of this table.

        Returns
        -------
        str or None
            The reading's label, or None when no row of the passage has readings.
        """
        if self._readings is None:
            self._readings = {}
        key = claim.passage or f"\0{claim.id}"
        if key not in self._readings:
            self._readings[key] = self._choose_reading(self.passage_rows(claim))
        return self._readings[key]

    @staticmethod
    def _choose_reading(rows: list[Claim]) -> str | None:
        rows = [r for r in rows if r.checked and r.reading_labels()]
        candidates = list(dict.fromkeys(lab for r in rows for lab in r.reading_labels()))
        if not candidates:
            return None
        common = [c for c in candidates if all(r._share(c) is not None for r in rows)]
        candidates = common or candidates

        def score(c):
            shares = [r._share(c) for r in rows]
            return (sum(r._outcome(c) == "reproduced" for r in rows), sum(s or 0.0 for s in shares))

        return max(candidates, key=score)

    # -- checking ------------------------------------------------------------------------------------------------------

    def calibration(self, name: str, fits) -> Calibration:
        """Record the fitted value of a calibrated constant: one value, or the fit in every sample of a sweep.

        Parameters
        ----------
        name : str
            The calibration (a row of ``calibrations.csv``).
        fits : float or sequence of float
            The fitted value(s), in the calibration's unit (finite).

        Returns
        -------
        Calibration
            With its fits, share and plausibility.

        Raises
        ------
        ClaimsError
            For an unknown name, a second record, no value, or a non-finite one.
        """
        if name not in self.calibrations:
            raise ClaimsError(f"{self.path}: no calibration {name!r} (calibrations: {', '.join(self.calibrations)})")
        cal = self.calibrations[name]
        if cal.fits is not None:
            raise ClaimsError(f"calibration {name!r} recorded twice")
        values = np.atleast_1d(np.asarray(fits, dtype=float))
        if values.size == 0 or not np.all(np.isfinite(values)):
            raise ClaimsError(f"calibration {name!r}: the fits must be finite numbers, got {fits!r}")
        cal.fits = tuple(float(v) for v in values)
        for c in self._claims.values():
            c._memo.clear()
        self._readings = None
        return cal

    def check_swept(self, result, outputs: Mapping[str, str], *, readings: Mapping | None = None,
                    flip_points: int = 65, search: bool = True, in_process: tuple = ()) -> None:
        """Check claims with a sweep: each claim's central value and its output's robustness record.

        Where a claim reproduces at no point of the box and its value lies beyond every point, the targeted
        search of :meth:`mechrepro.sweep.SweepResult.search` is run (one-at-a-time swings and the pushed
        corner), so that a discrepancy rests on it.

        Parameters
        ----------
        result : mechrepro.sweep.SweepResult
            The sweep over what the paper leaves open (readings of the paper's words as reading choices).
        outputs : mapping
            Claim id -> the output of ``result`` that tests it.
        readings : None
            Refused: readings of a swept row are swept (``Choice(..., reading=True)``).
        flip_points : int
            Resolution of the threshold scan of each predicate.
        search : bool
            Run the targeted search where it is needed.
        in_process : tuple of str
            Inputs whose one-at-a-time swings the search evaluates in this process, where the function may
            have cached the central runs (readings, thresholds; :func:`mechrepro.sweep.search_together`).

        Raises
        ------
        ClaimsError
            As :meth:`check` does, and when ``readings`` is given.
        KeyError
            For an output that ``result`` does not have.
        """
        if readings is not None:
            raise ClaimsError("check_swept: readings of a swept row must be swept (declare them as "
                              "Choice(..., reading=True)), not evaluated at the central choice")
        from ..sweep import search_together

        goals = {}
        for cid, out in outputs.items():
            claim = self.check(cid, result.central[out], robustness=result.robustness(out, flip_points=flip_points))
            # the passage's reading may change as its other rows are checked: search if any reading needs it
            needs = [r for r in (claim.reading_labels() or [None]) if claim._share(r) == 0 and not claim.reachable(r)]
            if search and claim.kind != "category" and needs:
                goals[out] = claim.published.strip().lower() == "true" if claim.kind == "bool" else claim.printed.value
        if goals:  # one set of swings for every output that needs a search, on the pool where the function pickles
            import pickle

            try:
                pickle.dumps(result.func)
                processes = None
            except (pickle.PicklingError, AttributeError, TypeError):
                processes = 1
            found = search_together(result, goals, flip_points=flip_points, processes=processes,
                                    in_process=tuple(in_process))
            for cid, out in outputs.items():
                if out in found:
                    self[cid].robustness = found[out]
                    self[cid]._memo.clear()
            self._readings = None

    def check_joint(self, cid: str, ids: Sequence[str], *, result=None, outputs: Mapping[str, str] | None = None,
                    budget: int = 60) -> Claim:
        """Check a joint row: the statements ``ids`` about one response hold together at a point of the box.

        Parameters
        ----------
        cid : str
            The joint row (published ``true``, basis reconstruction).
        ids : sequence of str
            Rows already checked with records of the same sweep (same points, same readings).

        result : mechrepro.sweep.SweepResult, optional
            The sweep the rows were checked with: where no point reproduces them together, a targeted search for
            a point that does (:meth:`mechrepro.sweep.SweepResult.search_joint`) is made with ``budget``
            evaluations, so that the joint row can be a robust disagreement.
        outputs : mapping, optional
            Row id -> its output of ``result`` (default: the id itself).
        budget : int
            Evaluations of the search.

        Returns
        -------
        Claim
            The joint row, checked: its value at each point is whether every row reproduces there.

        Raises
        ------
        ClaimsError
            For fewer than two rows, a row not checked with per-point values, records of different sweeps, or
            a joint row that is not a ``true`` reconstruction.
        """
        joint = self[cid]
        if joint.kind != "bool" or joint.basis != "reconstruction":
            raise ClaimsError(f"{self.path}:{joint.row}: {cid}: a joint row is a reconstruction predicate")
        parts = [self[i] for i in ids]
        if len(parts) < 2:
            raise ClaimsError(f"{cid}: a joint row joins at least two rows")
        recs = [p.robustness for p in parts]
        if any(r is None or r.values is None for r in recs):
            raise ClaimsError(f"{cid}: every joined row must be checked with a sweep's per-point values first")
        n, labels = len(recs[0].values), recs[0].labels
        if any(len(r.values) != n or r.labels != labels or len(r.extra) != len(recs[0].extra) for r in recs):
            raise ClaimsError(f"{cid}: the joined rows come from different sweeps (points or readings differ)")
        values = tuple(all(p.matches(r.values[k]) for p, r in zip(parts, recs, strict=True)) for k in range(n))
        extra = tuple(all(p.matches(r.extra[k]) for p, r in zip(parts, recs, strict=True))
                      for k in range(len(recs[0].extra)))
        inputs = {k: v for r in recs for k, v in r.inputs.items()}
        readings = {k: v for r in recs for k, v in r.readings.items()}
        search = None
        if result is not None and not any(values + extra):
            outputs = dict(outputs or {i: i for i in ids})
            goals = {outputs[p.id]: (p.published.strip().lower() == "true" if p.kind == "bool" else
                                     p.printed.value, p.matches) for p in parts if p.kind != "category"}
            found, points = result.search_joint(goals, budget=budget)
            extra += tuple(found)
            search = {"method": "Nelder-Mead toward every statement at once", "points": points}
        central = all(p.matches(p.reproduced) for p in parts)
        extra_labels = recs[0].extra_labels
        if extra_labels is not None and len(extra) > len(extra_labels):
            extra_labels = extra_labels + ("",) * (len(extra) - len(extra_labels))
        rob = Robustness(inputs=inputs, readings=readings, samples=n, central=central,
                         fraction=float(np.mean(values + extra)), values=values, labels=labels, extra=extra,
                         extra_labels=extra_labels,
                         search=search, reading_names=tuple(dict.fromkeys(x for r in recs for x in r.reading_names)))
        return self.check(cid, central, robustness=rob)

    def check(self, cid: str, value, input_bound: float | None = None, *, robustness: Robustness | None = None,
              readings: dict | None = None, held: Robustness | None = None) -> Claim:
        """Record the recomputed ``value`` of claim ``cid`` and return the claim (its status says the verdict).

        Parameters
        ----------
        cid : str
            The claim's id.
        value : float, bool or str
            The recomputed value (for a reconstruction: at the central choice).
        input_bound : float, optional
            Required exactly for tolerance ``inputs``: the worst-case change of the value from the rounding of
            the paper's printed inputs (the claim's unit).
        robustness : Robustness, optional
            Only for ``reconstruction`` rows: the sweep over what the paper leaves open.
        readings : dict, optional
            Only for rows without a sweep: ``reading -> value`` under each reasonable reading of the statement;
            the passage's reading decides.
        held : Robustness, optional
            For a row that rests on an implausible calibration: the same sweep with the constant held inside
            its plausible range.

        Returns
        -------
        Claim

        Raises
        ------
        ClaimsError
            For an unknown id, a claim checked twice, a claim marked ``unavailable``, a value of the wrong kind,
            a missing or unexpected ``input_bound``, a robustness record on a row that is not a reconstruction
            or of the wrong kind, readings together with a sweep, or ``held`` on a row that rests on no
            calibration.
        """
        claim = self[cid]
        where = f"{self.path}:{claim.row}: claim {cid!r}"
        if claim.checked:
            raise ClaimsError(f"{where} checked twice")
        if claim.expect == "unavailable":
            raise ClaimsError(f"{where} is marked unavailable; it cannot be checked")
        kind = claim.kind
        if kind == "bool" and not isinstance(value, (bool, np.bool_)):
            raise ClaimsError(f"{where} is qualitative; check it with a bool, got {value!r}")
        if kind == "number":
            try:
                value = float(value)
            except (TypeError, ValueError):
                raise ClaimsError(f"{where} needs a number, got {value!r}") from None
            if not math.isfinite(value):
                raise ClaimsError(f"{where}: the recomputed value is {value}")
        if kind == "category" and not isinstance(value, str):
            raise ClaimsError(f"{where} is a category; check it with text, got {value!r}")
        tol_kind = parse_tolerance(claim.tolerance)[0] if kind == "number" else None
        if tol_kind == "inputs":
            if input_bound is None or not (float(input_bound) >= 0) or not math.isfinite(float(input_bound)):
                raise ClaimsError(f"{where} has tolerance 'inputs': pass input_bound >= 0")
            claim.input_bound = float(input_bound)
        elif input_bound is not None:
            raise ClaimsError(f"{where} got input_bound but its tolerance is not 'inputs'")
        for name, rec in (("robustness", robustness), ("held", held)):
            if rec is None:
                continue
            if not isinstance(rec, Robustness):
                raise ClaimsError(f"{where}: {name} must be a mechrepro.book.claims.Robustness, got "
                                  f"{type(rec).__name__}")
            if claim.basis != "reconstruction":
                raise ClaimsError(f"{where}: basis is {claim.basis!r}; only a 'reconstruction' is judged by a sweep")
            needed = {"number": "range", "bool": "fraction", "category": "outcomes"}[kind]
            if getattr(rec, needed) is None:
                raise ClaimsError(f"{where}: a {kind} claim needs a robustness record with {needed!r}")
        if held is not None and not claim.rests_on:
            raise ClaimsError(f"{where}: held= is for a row that rests on a calibration (rests_on is empty)")
        if readings is not None:
            if robustness is not None:
                raise ClaimsError(f"{where}: readings of a swept row must be swept (Choice(..., reading=True)); "
                                  "readings= is for rows without a sweep")
            if not isinstance(readings, dict) or not readings:
                raise ClaimsError(f"{where}: readings must be a non-empty dict reading -> value")
            for name, v in readings.items():
                if kind == "number" and not math.isfinite(float(v)):
                    raise ClaimsError(f"{where}: reading {name!r} gave {v}")
        claim.reproduced = bool(value) if kind == "bool" else value
        claim.robustness = robustness
        claim.held = held
        claim.readings = dict(readings) if readings is not None else None
        claim.checked = True
        claim._memo.clear()
        self._readings = None
        return claim

    def joint_witnesses(self, result, outputs: Mapping[str, str]):
        """The samples of a sweep at which every named claim matches its printed value at once.

        Parameters
        ----------
        result : mechrepro.sweep.SweepResult
            The sweep.
        outputs : mapping
            Claim id -> the output of ``result`` that tests it.

        Returns
        -------
        pandas.DataFrame
            The rows of ``result.frame`` where all claims match (empty: never together).
        """
        frame = result.frame
        keep = np.ones(len(frame), dtype=bool)
        for cid, out in outputs.items():
            claim = self[cid]
            keep &= np.array([bool(claim.matches(v)) for v in frame[out]], dtype=bool)
        return frame[keep]

    # -- reporting -------------------------------------------------------------------------------------------------------

    def records(self) -> list[dict]:
        """Every claim as a JSON-ready dict, in the order of ``claims.csv``.

        Returns
        -------
        list of dict
            :meth:`Claim.to_dict` of each claim.
        """
        return [c.to_dict() for c in self]

    def counts(self) -> dict[str, int]:
        """Number of claims per status (same_as rows counted once, on the row they repeat).

        Returns
        -------
        dict of str to int
            Status -> count, every one of :data:`STATUSES` present.
        """
        counts = dict.fromkeys(STATUSES, 0)
        for c in self:
            if not c.same_as:
                counts[c.status] += 1
        return counts

    def evidence_counts(self, *, findings: bool = False) -> dict[str, int]:
        """Number of claims per evidence class (same_as rows counted once).

        Parameters
        ----------
        findings : bool
            Accepted for earlier callers (rows and findings are counted alike).

        Returns
        -------
        dict of str to int
            Evidence class -> count (:data:`EVIDENCE`).
        """
        return evidence_counts(self.records(), findings=findings)

    def verdict(self, discrepancies_label: str | None = None) -> str:
        """The verdict box of the paper (HTML, which MyST passes through).

        Parameters
        ----------
        discrepancies_label : str, optional
            A MyST label of the notebook's diagnoses, linked from the list of findings.

        Returns
        -------
        str
            The HTML of the box (:func:`mechrepro.book.render.verdict_html`), ending in a newline.
        """
        from .render import verdict_html, verdict_title

        href = f"#{discrepancies_label}" if discrepancies_label else None
        records = self.records()
        conclusions = None
        path = self.path.parent / "conclusions.csv"
        if path.is_file():
            with path.open(newline="", encoding="utf-8") as fh:
                conclusions = list(csv.DictReader(fh))
        return verdict_html(records, self.paper, verdict_title(records), href, conclusions) + "\n"

    def table(self):
        """The comparison as a pandas DataFrame.

        Returns
        -------
        pandas.DataFrame
            One row per claim: id, quantity, published, reproduced, unit, tolerance, source, basis, passage, share,
            status, reason, note.
        """
        import pandas as pd

        cols = ["id", "quantity", "published", "reproduced", "unit", "tolerance", "source", "basis", "passage",
                "share", "status", "reason", "note"]
        records = self.records()
        df = pd.DataFrame(records, columns=cols)
        df["reproduced"] = [_format_value(r["reproduced"]) for r in records]
        return df

    def write_json(self) -> Path | None:
        """Write ``<output_dir>/<paper>.json`` atomically (if an output dir is set).

        Returns
        -------
        pathlib.Path or None
            The file written, or None without an output dir.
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
        """Write the JSON report and return the claims table for display (never raises on a failed claim).

        Returns
        -------
        IPython.display.HTML
            The claims table (:func:`mechrepro.book.render.claims_table_html`).
        """
        from IPython.display import HTML

        from .render import claims_table_html

        self.write_json()
        return HTML(claims_table_html(self.records(), self.paper))


def _plain(v):
    if isinstance(v, dict):
        return {str(k): _plain(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_plain(x) for x in v]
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

