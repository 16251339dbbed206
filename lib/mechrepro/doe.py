"""Design of experiments: two-level designs, orthogonal arrays, grey relational analysis.

- Coding of factor levels and the structural checks of a two-level design
  (level balance, orthogonality, whether the runs form a regular fractional
  factorial). Design generation itself is left to pyDOE3 (``ff2n``,
  ``fracfact``), which the tests use as the reference.
- :func:`orthogonal_design`: a Taguchi orthogonal array from pyDOE3
  (``get_orthogonal_array``, e.g. ``L25(5^6)``) mapped to factor levels, and
  :func:`equally_spaced_levels` for ranges such as "2 mm to 4 mm in 5 levels".
- Grey relational analysis (Deng's grey relational grade), written by hand
  because no maintained Python package offers it: :func:`grey_normalise`
  (larger-, smaller- and nominal-the-better), :func:`grey_coefficients`
  (distinguishing coefficient zeta, 0.5 by default),
  :func:`grey_relational_grade`, and :func:`grey_optimum` (the level of each
  factor with the largest mean grade). References: Deng J. (1989),
  "Introduction to grey system theory", J. Grey Syst. 1, 1-24; the form used
  in Taguchi-grey studies, e.g. Lin & Lin (2002), J. Mater. Process.
  Technol. 120, 268-275.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

__all__ = ["code_levels", "equally_spaced_levels", "grey_coefficients", "grey_normalise", "grey_optimum",
           "grey_relational_grade", "is_orthogonal", "is_regular_fraction", "level_balance", "orthogonal_design"]


def code_levels(values: pd.DataFrame, low: pd.Series, high: pd.Series) -> pd.DataFrame:
    """Code a design in natural units to -1/+1.

    Parameters
    ----------
    values : DataFrame
        One column per factor, natural units.
    low, high : Series
        The factor levels coded -1 and +1, indexed by factor (same units).

    Returns
    -------
    DataFrame
        The design coded -1/+1 (same index and columns).

    Raises
    ------
    ValueError
        If a value is neither level of its factor (naming run and factor), or
        a factor has no levels.

    Examples
    --------
    >>> code_levels(pd.DataFrame({"T": [2, 8]}), pd.Series({"T": 2}), pd.Series({"T": 8}))["T"].tolist()
    [-1, 1]
    """
    coded = pd.DataFrame(index=values.index)
    for factor in values.columns:
        if factor not in low.index or factor not in high.index:
            raise ValueError(f"factor {factor!r} has no low/high levels")
        lo, hi = float(low[factor]), float(high[factor])
        if lo == hi:
            raise ValueError(f"factor {factor!r}: low and high levels are equal ({lo})")
        col = values[factor].astype(float)
        bad = ~(np.isclose(col, lo) | np.isclose(col, hi))
        if bad.any():
            run = col.index[bad][0]
            raise ValueError(f"run {run!r}: {factor} = {col[run]:g} is neither level ({lo:g} or {hi:g})")
        coded[factor] = np.where(np.isclose(col, hi), 1, -1)
    return coded


def level_balance(coded: pd.DataFrame) -> pd.Series:
    """Number of runs at the high (+1) level of each factor of a coded design.

    Parameters
    ----------
    coded : DataFrame
        A design coded -1/+1 (:func:`code_levels`).

    Returns
    -------
    Series
        Runs at +1, per factor.

    Examples
    --------
    >>> level_balance(pd.DataFrame({"A": [-1, 1, 1]})).tolist()
    [2]
    """
    return (coded == 1).sum()


def is_orthogonal(coded: pd.DataFrame) -> bool:
    """Whether the main-effect columns of a coded design are mutually orthogonal and balanced.

    Parameters
    ----------
    coded : DataFrame
        A design coded -1/+1.

    Returns
    -------
    bool
        ``X'X = n I`` for the columns and the intercept.

    Examples
    --------
    >>> is_orthogonal(pd.DataFrame({"A": [-1, 1, -1, 1], "B": [-1, -1, 1, 1]}))
    True
    """
    x = np.column_stack([np.ones(len(coded)), coded.to_numpy(dtype=float)])
    xtx = x.T @ x
    return bool(np.allclose(xtx, len(coded) * np.eye(x.shape[1])))


def is_regular_fraction(coded: pd.DataFrame) -> bool:
    """Whether the runs form a regular two-level (fractional) factorial.

    A regular ``2^(k-p)`` fraction is a coset of a subgroup of ``Z_2^k``: it
    has ``2^m`` distinct runs and the elementwise product of any three runs
    (sum mod 2 in 0/1 coding) is again a run. Full factorials are included.

    Parameters
    ----------
    coded : DataFrame
        A design coded -1/+1.

    Returns
    -------
    bool

    Examples
    --------
    >>> half = pd.DataFrame({"A": [-1, 1, -1, 1], "B": [-1, -1, 1, 1], "C": [1, -1, -1, 1]})  # C = -AB
    >>> is_regular_fraction(half), is_regular_fraction(half.iloc[:3])
    (True, False)
    """
    runs = {tuple(r) for r in coded.to_numpy(dtype=int)}
    n = len(runs)
    if n != len(coded) or n & (n - 1):
        return False
    arr = np.array(sorted(runs))
    for a in arr:
        for b in arr:
            for c in arr:
                if tuple(a * b * c) not in runs:
                    return False
    return True


def equally_spaced_levels(low: float, high: float, n: int) -> np.ndarray:
    """``n`` equally spaced levels from ``low`` to ``high``, both included (the factor's unit).

    Parameters
    ----------
    low, high : float
        The first and the last level, in the factor's unit (``high < low`` gives decreasing levels).
    n : int
        The number of levels, at least 2.

    Returns
    -------
    ndarray
        The ``n`` levels, in the factor's unit.

    Raises
    ------
    ValueError
        For fewer than two levels, a non-integer ``n``, a non-finite bound or an empty range (``low == high``).

    Examples
    --------
    >>> equally_spaced_levels(2, 4, 5).tolist()  # five levels over a range in mm
    [2.0, 2.5, 3.0, 3.5, 4.0]
    """
    if not (isinstance(n, (int, np.integer)) and n >= 2):
        raise ValueError(f"need at least two levels, got {n!r}")
    if not (np.isfinite(low) and np.isfinite(high)) or low == high:
        raise ValueError(f"the range must be finite and not empty, got {low!r} to {high!r}")
    return np.linspace(float(low), float(high), int(n))


def orthogonal_design(array: str, levels: dict[str, np.ndarray | list]) -> pd.DataFrame:
    """The runs of a Taguchi orthogonal array mapped to factor levels.

    Parameters
    ----------
    array : str
        A pyDOE3 array name, e.g. ``"L25(5^6)"``.
    levels : dict
        Factor -> its levels (in level order); factor ``j`` takes column ``j`` of the array.

    Returns
    -------
    DataFrame
        One row per run (index ``run`` from 1), one column per factor.

    Raises
    ------
    ValueError
        For an unknown array, more factors than columns, or a factor whose number of levels differs from
        its column's.

    Examples
    --------
    >>> d = orthogonal_design("L9(3^4)", {"A": [1, 2, 3], "B": [10, 20, 30]})
    >>> d.shape, d["A"].value_counts().tolist()
    ((9, 2), [3, 3, 3])
    """
    import pyDOE3

    if array not in pyDOE3.list_orthogonal_arrays():
        raise ValueError(f"unknown orthogonal array {array!r}; pyDOE3 has {pyDOE3.list_orthogonal_arrays()}")
    oa = np.asarray(pyDOE3.get_orthogonal_array(array))
    if len(levels) > oa.shape[1]:
        raise ValueError(f"{array} has {oa.shape[1]} columns, {len(levels)} factors given")
    out = {}
    for j, (name, values) in enumerate(levels.items()):
        values = np.asarray(values)
        n_col = int(oa[:, j].max()) + 1
        if values.size != n_col:
            raise ValueError(f"factor {name!r} has {values.size} levels, column {j + 1} of {array} has {n_col}")
        out[name] = values[oa[:, j]]
    return pd.DataFrame(out, index=pd.RangeIndex(1, oa.shape[0] + 1, name="run"))


def grey_normalise(values, sense: str, target: float | None = None) -> np.ndarray:
    """Grey relational generating: normalisation to [0, 1], 1 = best.

    Parameters
    ----------
    values : array_like
        One response over the runs (any unit).
    sense : {"larger", "smaller", "nominal"}
        ``(x - min)/(max - min)``, ``(max - x)/(max - min)`` or ``1 - |x - target| / max|x - target|``.
    target : float, optional
        The nominal value (``sense="nominal"``; the response's unit).

    Returns
    -------
    numpy.ndarray
        The normalised response in [0, 1], one value per run.

    Raises
    ------
    ValueError
        For fewer than two values, a non-finite value, constant data, an unknown sense or a missing target.

    References
    ----------
    Deng (1989); Lin & Lin (2002).

    Examples
    --------
    >>> grey_normalise([1.0, 2.0, 3.0], "smaller").tolist()
    [1.0, 0.5, 0.0]
    """
    x = np.asarray(values, dtype=float)
    if x.ndim != 1 or x.size < 2 or not np.all(np.isfinite(x)):
        raise ValueError("grey_normalise needs at least two finite values")
    if sense in ("larger", "smaller"):
        span = x.max() - x.min()
        if span == 0:
            raise ValueError("the response is constant: it cannot be normalised")
        return (x - x.min()) / span if sense == "larger" else (x.max() - x) / span
    if sense == "nominal":
        if target is None:
            raise ValueError("nominal-the-better needs a target")
        dev = np.abs(x - target)
        if dev.max() == 0:
            raise ValueError("every value equals the target")
        return 1 - dev / dev.max()
    raise ValueError(f"sense must be 'larger', 'smaller' or 'nominal', got {sense!r}")


def grey_coefficients(normalised: pd.DataFrame, zeta: float = 0.5) -> pd.DataFrame:
    """Grey relational coefficients of normalised responses.

    ``(d_min + zeta d_max) / (d + zeta d_max)`` with ``d = |1 - x*|`` and
    ``d_min``, ``d_max`` taken over all responses and runs.

    Parameters
    ----------
    normalised : DataFrame
        From :func:`grey_normalise`, one column per response.
    zeta : float
        Distinguishing coefficient in (0, 1].

    Returns
    -------
    DataFrame
        The coefficients in (0, 1] (1 where a response equals its ideal), same index and columns.

    Raises
    ------
    ValueError
        When ``zeta`` is outside (0, 1].

    Examples
    --------
    >>> grey_coefficients(pd.DataFrame({"y": [0.0, 1.0]}))["y"].round(4).tolist()
    [0.3333, 1.0]
    """
    if not 0 < zeta <= 1:
        raise ValueError(f"the distinguishing coefficient must lie in (0, 1], got {zeta!r}")
    d = (1.0 - normalised).abs()
    d_min, d_max = float(d.to_numpy().min()), float(d.to_numpy().max())
    return (d_min + zeta * d_max) / (d + zeta * d_max)


def grey_relational_grade(responses: pd.DataFrame, senses: dict[str, str], *, zeta: float = 0.5,
                          weights: dict[str, float] | None = None, targets: dict[str, float] | None = None):
    """Grey relational analysis of several responses (one column each, one row per run).

    Parameters
    ----------
    responses : DataFrame
        The responses (their own units).
    senses : dict
        Response -> ``"larger"``, ``"smaller"`` or ``"nominal"``.
    zeta : float
        Distinguishing coefficient.
    weights : dict, optional
        Response -> weight (equal by default).
    targets : dict, optional
        Response -> nominal value, for ``"nominal"`` responses.

    Returns
    -------
    tuple
        ``(normalised, coefficients, grade)``: two DataFrames and the grade Series (the weighted mean of the
        coefficients).

    Raises
    ------
    ValueError
        When a response has no sense, a sense is unknown, a ``"nominal"`` response has no target, ``zeta`` is
        outside (0, 1], or the weights are negative or all zero.

    Examples
    --------
    >>> r = pd.DataFrame({"power": [1.0, 2.0, 3.0], "temp": [3.0, 2.0, 1.0]})
    >>> grey_relational_grade(r, {"power": "larger", "temp": "smaller"})[2].round(3).tolist()
    [0.333, 0.5, 1.0]
    """
    missing = set(responses.columns) - set(senses)
    if missing:
        raise ValueError(f"no sense (larger/smaller/nominal) given for {sorted(missing)}")
    targets = targets or {}
    normalised = pd.DataFrame({c: grey_normalise(responses[c], senses[c], targets.get(c)) for c in responses.columns},
                              index=responses.index)
    coeff = grey_coefficients(normalised, zeta)
    w = pd.Series(weights if weights else dict.fromkeys(responses.columns, 1.0), dtype=float)[responses.columns]
    if np.any(w < 0) or w.sum() <= 0:
        raise ValueError("weights must be non-negative and not all zero")
    grade = (coeff * w).sum(axis=1) / w.sum()
    return normalised, coeff, grade.rename("grade")


def grey_optimum(design: pd.DataFrame, grade: pd.Series) -> tuple[pd.DataFrame, dict]:
    """The response table of the grade and the optimal combination.

    Parameters
    ----------
    design : DataFrame
        The runs (one column per factor).
    grade : Series
        The grey relational grade of each run (same index).

    Returns
    -------
    tuple
        ``(table, best)``: the mean grade of each level of each factor (rows: level 1, 2, ...), and factor ->
        its level of largest mean grade.

    Raises
    ------
    ValueError
        When ``design`` and ``grade`` do not have the same index (runs).

    Examples
    --------
    >>> design = pd.DataFrame({"A": [1, 1, 2, 2], "B": [1, 2, 1, 2]})
    >>> grey_optimum(design, pd.Series([0.2, 0.4, 0.5, 0.9]))[1]
    {'A': 2, 'B': 2}
    """
    if not design.index.equals(grade.index):
        raise ValueError("design and grade must have the same runs")
    table = {f: grade.groupby(design[f]).mean() for f in design.columns}
    best = {f: getattr(v, "item", lambda v=v: v)() for f, v in ((f, table[f].idxmax()) for f in design.columns)}
    frame = pd.DataFrame({f: table[f].reset_index(drop=True) for f in design.columns})
    frame.index = pd.RangeIndex(1, len(frame) + 1, name="level")
    return frame, best
