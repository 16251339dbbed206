"""The evidence behind each reconstruction verdict of the four-valve CAE paper.

:func:`robustness_study` sweeps the model claims over every unprinted input
at once (:func:`mechrepro.sweep.sweep`), moves each input alone to the ends
of its range (one-at-a-time swings: the input that decides a verdict), and,
where neither reached the printed value, evaluates the point that pushes
every input toward it. :class:`RobustnessStudy` turns all of it into the
:class:`~mechrepro.book.claims.Robustness` record of each claim.

Written by hand only where it is paper-specific: the sampling, the
one-at-a-time swings, the pushed points, the witness search and the joint
consistency are :mod:`mechrepro.sweep`'s (paper-independent); this module
binds them to the paper's model, its claims and its read-off readings.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

import numpy as np
import pandas as pd

from ..book.evidence import EVIDENCE_SHORT
from ..sweep import Choice, Uniform, moved_inputs, one_at_a_time, pushed_points
from .paper import PaperTables, Reconstruction, _split, claim_outputs

__all__ = ["RobustnessStudy", "box_record", "find_witnesses", "held_record", "held_search", "joint_consistency",
           "robustness_study"]


#: readings that change only how outputs are read from the same runs (evaluated without new runs)
_CHEAP_READINGS = ("fig5_low_rpm", "fig5_high_rpm", "gap", "slightly_points", "significant_share", "optimum",
                   "table6_at", "influence")
#: predicate claim -> (auxiliary output, its threshold input or None for a fixed bound, whether the claim holds
#: when the auxiliary lies "below" or "above" it); the margin is pushed to the side the printed outcome needs
_FLIPS = {"fig5.efficiency_slightly": ("aux.efficiency_gap_max", "slightly_points", "below"),
          "sec6.beats_two_valve": ("aux.power_gain", "significant_share", "above"),
          "fig10.others": ("aux.others_margin", None, "below"),
          "sec2.high_speed": ("aux.high_speed_gain", None, "above"),
          "sec3.6.mach": ("aux.mach_margin", None, "below"),
          "fig10.ivc.eff_falls": ("aux.ivc_eff_rise", None, "below"),
          "fig10.epd.eff_rises": ("aux.epd_eff_fall", None, "below"),
          "fig10.epd.power_rises": ("aux.epd_power_fall", None, "below")}


def _py(v):
    return v.item() if hasattr(v, "item") else v


def _fmt(v) -> str:
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    return f"{float(v):.4g}"


def _pool_map(tables, points, *, processes, steps_per_rev, reuse=None):
    import os
    from concurrent.futures import ProcessPoolExecutor
    from functools import partial

    func = partial(_claim_outputs_kw, tables, steps_per_rev, reuse)
    workers = max(1, min(int(processes or os.cpu_count() or 1), len(points)))
    if workers == 1 or len(points) < 2:
        return [func(p) for p in points]
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(func, points, chunksize=max(1, len(points) // (4 * workers))))


def _claim_outputs_kw(tables, steps_per_rev, reuse, kwargs):
    return claim_outputs(tables, steps_per_rev=steps_per_rev, reuse=reuse, **kwargs)


@dataclass
class RobustnessStudy:
    """The evidence behind each reconstruction verdict: a sweep, one-at-a-time swings, pushed points.

    Parameters
    ----------
    inputs : list
        The declared :class:`~mechrepro.sweep.Uniform` and :class:`~mechrepro.sweep.Choice` inputs.
    central : dict
        Outputs at the central choice.
    sweep : mechrepro.sweep.SweepResult
        The quasi-random sweep over every input at once.
    swings : pandas.DataFrame
        One row per one-at-a-time setting (``input``, ``setting``, then every output): each input moved alone to
        each end of its range (each other option), the others central.
    pushed : dict
        Output -> (the inputs of the point pushed toward its printed value, the outputs there): each input set
        to the one-at-a-time setting that came closest to the printed value.
    witnesses : dict
        Output -> (inputs, outputs) of the evaluated point whose value is nearest its printed value
        (:func:`find_witnesses`; empty until it is called).
    joint : dict
        Label -> (inputs, outputs) of the points that aim at several printed values at once
        (:func:`joint_consistency`).

    Examples
    --------
    A study of a toy function of two inputs, built by hand (:func:`robustness_study` builds it for the paper):

    >>> from mechrepro.sweep import sweep
    >>> def f(a, b):
    ...     return {"y": 2 * a - b, "ok": bool(2 * a > b)}
    >>> ins = [Uniform("a", 0.0, 1.0, "a range"), Uniform("b", 0.0, 1.0, "a range")]
    >>> centre = {"a": 0.5, "b": 0.5}
    >>> swings = pd.DataFrame([{"input": n, "setting": lab, **f(**(centre | {n: v}))}
    ...                        for n, lab, v in one_at_a_time(ins)])
    >>> study = RobustnessStudy(inputs=ins, central=f(**centre), sweep=sweep(f, ins, samples=4, processes=1),
    ...                         swings=swings, pushed={})
    >>> study.centre(), study.bounds("y"), len(study.points())  # central, 4 samples, 4 swings
    ({'a': 0.5, 'b': 0.5}, (-0.5, 1.5), 9)
    >>> study.deciding("y", top=1)["input"].tolist()  # a moves y twice as far as b
    ['a']
    >>> study.robustness("y").range, study.moved({"a": 1.0, "b": 0.5})
    ((-0.5, 1.5), [('a', 1.0)])
    """

    inputs: list
    central: dict
    sweep: object
    swings: pd.DataFrame
    pushed: dict
    witnesses: dict = field(default_factory=dict)
    joint: dict = field(default_factory=dict)

    def centre(self) -> dict:
        """The central value of every input.

        Returns
        -------
        dict
            Input name -> its central value (a number or an option).
        """
        return {i.name: i.central for i in self.inputs}

    def points(self) -> list[tuple[str, dict, dict]]:
        """Every evaluated point as ``(kind, inputs, outputs)``.

        Returns
        -------
        list of tuple
            ``(kind, inputs, outputs)`` for the central point, the sweep samples, the swings, the pushed, witness
            and joint points (in that order), each with the full set of inputs.
        """
        centre = self.centre()
        names = [i.name for i in self.inputs]
        outs = list(self.central)
        pts = [("central", centre, self.central)]
        frame = self.sweep.frame
        kept = [k for k in outs if k in frame]
        for row in frame[names + kept].to_numpy(dtype=object).tolist():  # row by row, as Python objects
            pts.append(("sample", {n: _py(v) for n, v in zip(names, row[:len(names)], strict=True)},
                        dict(zip(kept, row[len(names):], strict=True))))
        settings = {(n, lab): v for n, lab, v in one_at_a_time(self.inputs)}
        kept = [k for k in outs if k in self.swings]
        for row in self.swings[["input", "setting", *kept]].to_numpy(dtype=object).tolist():
            kw = centre | {row[0]: settings[(row[0], row[1])]}
            pts.append((f"swing {row[0]} {row[1]}", kw, dict(zip(kept, row[2:], strict=True))))
        pts += [(f"pushed ({k})", centre | kw, o) for k, (kw, o) in self.pushed.items()]  # kw: what moved
        pts += [(f"witness ({k})", kw, o) for k, (kw, o) in self.witnesses.items()]
        pts += [(f"joint ({k})", kw, o) for k, (kw, o) in self.joint.items()]
        return pts

    def values(self, output: str) -> np.ndarray:
        """Every computed value of an output: central, sweep samples, swings, pushed, witness and joint points.

        Parameters
        ----------
        output : str
            The output (claim id or ``aux.*`` key).

        Returns
        -------
        numpy.ndarray
            The values (object dtype: numbers or bools), the central one first.
        """
        vals = [self.central[output], *self.sweep.frame[output], *self.swings[output]]
        for group in (self.pushed, self.witnesses, self.joint):
            vals += [out[output] for _, out in group.values()]
        return np.asarray(vals, dtype=object)

    def bounds(self, output: str) -> tuple[float, float]:
        """Smallest and largest computed value of a numeric output over every evaluated point.

        Parameters
        ----------
        output : str
            The output (claim id or ``aux.*`` key).

        Returns
        -------
        tuple of float
            ``(lowest, highest)``, the output's unit; NaN values (where it is undefined) are left out, and both
            are NaN when no value is finite.
        """
        x = self.values(output).astype(float)
        x = x[np.isfinite(x)]
        return (float(x.min()), float(x.max())) if len(x) else (float("nan"), float("nan"))

    def robustness(self, output: str):
        """The :class:`~mechrepro.book.claims.Robustness` record of one output: its box and the added points.

        The box is the sweep's samples and the central point (last), each under every combination of the
        readings read off the same runs (:data:`~mechrepro.air_engine.paper.READ_OFF`), so that a passage's
        reading keeps every sample; the swings, pushed, witness and joint points are added points (they can
        make a value reachable, they do not enter the share). Numbers: the range over all points. Predicates:
        the share of the box where it holds, and for a threshold the value at which it flips at the central
        choice of the rest (from the auxiliary margin).

        Parameters
        ----------
        output : str
            The output (a claim id).

        Returns
        -------
        mechrepro.book.claims.Robustness
        """
        from ..sweep import _reading_label

        frame = self.sweep.frame
        names = [i.name for i in self.inputs]
        rows = [({n: _py(r[n]) for n in names}, r) for _, r in frame.iterrows()]
        added = self.points()[1 + len(frame):]  # swings, pushed, witness and joint points
        reading_names = tuple(i.name for i in self.inputs if isinstance(i, Choice) and i.reading)
        extra = tuple(_py(o[output]) for _, _, o in added)
        extra_labels = (tuple(_reading_label({n: kw[n] for n in reading_names}) for _, kw, _ in added)
                        if reading_names else None)
        flips = None
        if output in _FLIPS and _FLIPS[output][1] is not None:
            aux, name, _sense = _FLIPS[output]
            spec = next(i for i in self.inputs if i.name == name)
            at = float(self.central[aux])
            flips = {name: at if spec.low <= at <= spec.high else None}
        return box_record(self.inputs, rows, (self.centre(), self.central), output, extra=extra,
                          extra_labels=extra_labels, flips=flips,
                          search={"method": "one-at-a-time swings, pushed corners and witness search",
                                  "points": len(extra)})

    def check(self, claims, ids, *, held=None, held_points: Sequence | None = None) -> None:
        """Check claims with their central value and their robustness record (and the held one).

        Parameters
        ----------
        claims : mechrepro.book.claims.Claims
            The paper's claims table (checked in place).
        ids : sequence of str
            The claim ids to check (outputs of the study).
        held : mechrepro.sweep.SweepResult, optional
            The same sweep with the calibrated constant held inside its plausible range: passed as ``held=``
            to every row that rests on a calibration.
        held_points : sequence of (dict, dict), optional
            The targeted search of the held sweep (:func:`held_search`).
        """
        for cid in ids:
            value = self.central[cid]
            rob = self.robustness(cid)
            if isinstance(value, float) and not np.isfinite(value):  # undefined at the central choice
                finite = [float(v) for v in rob.values if np.isfinite(float(v))]
                value = float(np.median(finite)) if finite else value
            hold = held_record(held, cid, held_points) if held is not None and claims[cid].rests_on else None
            claims.check(cid, value, robustness=rob, held=hold)

    def table(self, claims, statuses=("discrepancy", "inconclusive")) -> pd.DataFrame:
        """One row per swept claim with one of ``statuses``: what the sweep found and which input decides it.

        Parameters
        ----------
        claims : mechrepro.book.claims.Claims
            The checked claims table.
        statuses : sequence of str
            The statuses of the rows to show.

        Returns
        -------
        pandas.DataFrame
            Per claim: printed and central values, the swept range (or the share of points where a predicate
            holds), the status, the input whose swing decides it and that swing (for a predicate: the swing of
            its margin), and the witness when there are witnesses.
        """
        rows = []
        for c in claims:
            if c.status not in statuses or c.robustness is None or c.id not in self.central:
                continue
            rob = c.robustness
            key = _FLIPS[c.id][0] if c.id in _FLIPS else c.id
            top = self.deciding(key, top=1).iloc[0] if key in self.swings else None
            swept = (f"{rob.range[0]:.4g} to {rob.range[1]:.4g}" if rob.range is not None
                     else f"holds in {100 * rob.fraction:.0f} % of {rob.samples}")
            unit = "" if c.unit in ("", "-") else f" {c.unit}"
            if c.calibration is not None:  # matched by the fit: the finding is the fitted constant
                ours, swept = "matched by the fit", "the fit: see the calibration above"
            else:
                ours = _fmt(c.reproduced) + unit + (" (fitted friction)" if c.rests_on else "")
                swept += "" if rob.range is None else unit
            row = {"quantity": f"{c.quantity} ({c.source.split(';')[0]})", "printed": f"{c.published}{unit}",
                   "ours": ours, "swept": swept,
                   "verdict": EVIDENCE_SHORT[c.evidence][0], "deciding input": None if top is None else top["input"],
                   "its swing": None if top is None else f"{top['lowest']:.4g} to {top['highest']:.4g}"
                   + ("" if key == c.id else f" ({key})")}
            if self.witnesses:
                row["witness"] = self.witness_text(c.id)
            rows.append(row)
        return pd.DataFrame(rows).fillna("–")  # a row without a witness or a deciding input: a dash, not nan

    def moved(self, kwargs: Mapping, top: int = 3) -> list[tuple[str, object]]:
        """The inputs of a point farthest from their central values (:func:`mechrepro.sweep.moved_inputs`).

        Parameters
        ----------
        kwargs : mapping
            The point: input name -> value, for every input.
        top : int
            How many inputs to return at most.

        Returns
        -------
        list of tuple
            ``(name, value)``, the farthest first.
        """
        return moved_inputs(self.inputs, kwargs, top)

    def witness_text(self, output: str, top: int = 3) -> str:
        """The witness point of an output in words: its value there and the inputs it moves most.

        Parameters
        ----------
        output : str
            The output (a claim id).
        top : int
            How many moved inputs to name.

        Returns
        -------
        str
            E.g. ``"0.5 at a = 1"``, or ``"none evaluated"`` when the output has no witness.
        """
        if output not in self.witnesses:
            return "none evaluated"
        kw, out = self.witnesses[output]
        moved = ", ".join(f"{n} = {_fmt(v) if not isinstance(v, str) else v}" for n, v in self.moved(kw, top))
        return f"{_fmt(out[output])} at {moved or 'the central choice'}"

    def deciding(self, output: str, top: int = 2) -> pd.DataFrame:
        """The inputs whose one-at-a-time swing moves an output the most.

        Parameters
        ----------
        output : str
            The output (a numeric claim id or ``aux.*`` margin).
        top : int
            How many inputs to return.

        Returns
        -------
        pandas.DataFrame
            Columns ``input``, ``lowest``, ``highest`` (over its settings and the central value, the output's unit)
            and ``swing`` (their difference), the largest swing first.
        """
        sw = self.swings
        c = float(self.central[output])
        rows = []
        for name, group in sw.groupby("input", sort=False):
            v = np.append(group[output].to_numpy(float), c)
            v = v[np.isfinite(v)]
            if not len(v):
                continue
            rows.append({"input": name, "lowest": v.min(), "highest": v.max(), "swing": v.max() - v.min()})
        return pd.DataFrame(rows).sort_values("swing", ascending=False).head(top).reset_index(drop=True)


def box_record(inputs, rows, central, output: str, *, extra=(), extra_labels=None, flips=None, search=None):
    """The robustness record of one output over a box of evaluated points, each under every read-off reading.

    Parameters
    ----------
    inputs : sequence of Uniform and Choice
        The declared inputs (their reading choices label the points).
    rows : sequence of (mapping, mapping)
        The box's samples: (inputs, outputs), the outputs including the ``"<output> @ <label>"`` values of
        :func:`~mechrepro.air_engine.paper.read_off_outputs`.
    central : (mapping, mapping)
        The central point, placed last (its own reading last of all).
    output : str
        The output (a claim id).
    extra, extra_labels : sequence, optional
        Added points' values and reading labels (not in the share).
    flips : dict, optional
        A predicate's flip point (``flips_at``).
    search : dict, optional
        The targeted search behind the added points.

    Returns
    -------
    mechrepro.book.claims.Robustness
        ``values`` and ``labels`` of the box (one per sample and read-off combination), the range (numbers) or
        the share where it holds (predicates).
    """
    import itertools

    from ..book.claims import Robustness
    from ..sweep import _reading_label
    from .paper import READ_OFF, Readings, read_off_label

    record = {i.name: i.record() for i in inputs if isinstance(i, Uniform)}
    choices = {i.name: i.record() for i in inputs if isinstance(i, Choice)}
    reading_names = tuple(i.name for i in inputs if isinstance(i, Choice) and i.reading)
    cheap = sorted(n for n in reading_names if n in READ_OFF)
    sampled = [n for n in reading_names if n not in cheap]
    values, labels = [], []
    for k, (kw, out) in enumerate([*rows, central]):
        combos = [dict(zip(cheap, c, strict=True)) for c in itertools.product(*(READ_OFF[n] for n in cheap))]
        if k == len(rows):  # the central point: its own reading last (the record's central label)
            own = {n: kw[n] for n in cheap}
            combos = [c for c in combos if c != own] + [own]
        for combo in combos:
            fixed = {n: kw.get(n, getattr(Readings(), n)) for n in READ_OFF if n not in combo}  # undeclared: central
            key = f"{output} @ {read_off_label(fixed | combo)}"
            v = out[key] if cheap and key in out else out[output]
            values.append(_py(v))
            labels.append(_reading_label({**{n: kw[n] for n in sampled}, **combo}))
    central_value = _py(central[1][output])
    common = dict(inputs=record, readings=choices, samples=len(values), values=tuple(values),
                  labels=tuple(labels) if reading_names else None, extra=tuple(extra),
                  extra_labels=extra_labels, reading_names=reading_names, search=search)
    if isinstance(central_value, (bool, np.bool_)):
        return Robustness(central=bool(central_value), fraction=float(np.mean([bool(v) for v in values])),
                          flips_at=flips, **common)
    x = np.array([*values, *extra], dtype=float)
    x = x[np.isfinite(x)]
    rng = (float(x.min()), float(x.max())) if len(x) else (float("nan"), float("nan"))
    return Robustness(central=float(central_value), range=rng, **common)


def held_record(result, output: str, search: Sequence | None = None):
    """The record of one output over a sweep run with a calibrated constant held inside its range (``held=``).

    Parameters
    ----------
    result : mechrepro.sweep.SweepResult
        The sweep of :func:`~mechrepro.air_engine.paper.claim_outputs` with the constant held (same inputs and
        seed as the study's sweep, so the same points).
    output : str
        The output (a claim id).
    search : sequence of (dict, dict), optional
        The points of :func:`held_search` (inputs, outputs): added points, and the record's targeted search.

    Returns
    -------
    mechrepro.book.claims.Robustness
        As :func:`box_record`; without ``search`` the record has no targeted search.
    """
    from ..sweep import _reading_label

    names = [i.name for i in result.inputs]
    rows = [({n: _py(r[n]) for n in names}, r) for _, r in result.frame.iterrows()]
    centre = {i.name: i.central for i in result.inputs}
    reading_names = tuple(i.name for i in result.inputs if isinstance(i, Choice) and i.reading)
    points = list(search or ())
    extra = tuple(_py(o[output]) for _, o in points)
    labels = tuple(_reading_label({n: kw[n] for n in reading_names}) for kw, _ in points) if reading_names else None
    record = None if search is None else {"method": "one-at-a-time swings and pushed corners, the constant held",
                                          "points": len(points)}
    return box_record(result.inputs, rows, (centre, result.central), output, extra=extra, extra_labels=labels,
                      search=record)


def held_search(tables: PaperTables, result, targets: Mapping[str, object], *, processes: int | None = None,
                steps_per_rev: int = 360) -> list[tuple[dict, dict]]:
    """The targeted search of a held sweep: one-at-a-time swings, then the pushed point of each unreached target.

    Parameters
    ----------
    tables : PaperTables
        The printed inputs.
    result : mechrepro.sweep.SweepResult
        The held sweep (its ``fixed`` keywords, e.g. ``friction_range``, are kept in every evaluation).
    targets : mapping
        Output -> printed value (number) or outcome (bool); predicates without a known margin are skipped.
    processes : int, optional
        Workers of the local pool.
    steps_per_rev : int
        RK4 steps per revolution.

    Returns
    -------
    list of (dict, dict)
        The evaluated points (every input's value, the outputs): the swings, then the pushed points.
    """
    from ..sweep import pushed_points
    from .paper import READ_OFF

    inputs = list(result.inputs)
    fixed = dict(getattr(result, "fixed", {}) or {})
    func = getattr(result, "func", None)
    keywords = dict(getattr(func, "keywords", {}) or {})
    fixed |= {k: v for k, v in keywords.items() if k not in ("steps_per_rev", "reuse")}
    centre = {i.name: i.central for i in inputs}
    settings = [(n, lab, v) for n, lab, v in one_at_a_time(inputs) if n not in READ_OFF]  # read off: in the box
    outs = _pool_map(tables, [centre | {n: v} | fixed for n, _, v in settings], processes=processes,
                     steps_per_rev=steps_per_rev)
    swings = pd.DataFrame([{"input": n, "setting": lab, **o} for (n, lab, _), o in zip(settings, outs, strict=True)])
    points = [(centre | {n: v}, o) for (n, _, v), o in zip(settings, outs, strict=True)]
    wanted = {k: v for k, v in targets.items() if not isinstance(v, (bool, np.bool_)) or k in _FLIPS}
    seen = {k: list(result.frame[k]) for k in wanted if k in result.frame}
    pushed = pushed_points(inputs, swings, result.central, wanted, seen=seen,
                           margins={k: v for k, v in _FLIPS.items() if k in wanted})
    corners = list(pushed.values())
    outs = _pool_map(tables, [centre | c | fixed for c in corners], processes=processes, steps_per_rev=steps_per_rev)
    points += [(centre | c, o) for c, o in zip(corners, outs, strict=True)]
    return points


def robustness_study(tables: PaperTables, central: Reconstruction, inputs, targets: Mapping[str, float], *,
                     samples: int = 32, seed: int = 0, processes: int | None = None,
                     steps_per_rev: int = 360, alternatives: Mapping | None = None) -> RobustnessStudy:
    """Sweep the model claims over every unprinted input, then look harder where they disagree.

    1. A scrambled Sobol sweep of ``samples`` points over all ``inputs`` at
       once (:func:`mechrepro.sweep.sweep` on the local pool).
    2. One-at-a-time swings: each input alone at each end of its range (each
       other option); readings that only change how the same runs are read
       are evaluated on ``central`` without new runs. They name the input
       that decides a verdict.
    3. For each output in ``targets`` whose target the sweep and the swings
       have not reached: the point where every input takes the
       one-at-a-time setting that came closest to the target (the printed
       value, or a margin's side), evaluated jointly. A random sample of a
       box in 20 dimensions rarely visits its corners; this point does, so
       the range a verdict rests on does not hinge on the sample count.

    Parameters
    ----------
    tables : PaperTables
        The printed inputs.
    central : Reconstruction
        The reconstruction at the central choice of every input.
    inputs : sequence
        :func:`unprinted_inputs` (their centrals must be ``central``'s assumptions and readings).
    targets : mapping
        Output -> the value to push toward: a number claim's printed value, or a predicate's printed outcome
        (a bool: its margin and threshold are pushed to the side where it takes that outcome).
    samples, seed : int
        Size and seed of the sweep.
    processes : int, optional
        Workers of the local pool (default: every core).
    steps_per_rev : int
        RK4 steps per revolution.
    alternatives : mapping, optional
        ``(input name, option) -> Reconstruction`` already computed (e.g. the other pressure reading): their
        swings are not recomputed. Swings of what concerns only the Fig. 10 engine reuse ``central``'s
        calibration and Figs. 5-6.

    Returns
    -------
    RobustnessStudy

    Raises
    ------
    ValueError
        If a predicate in ``targets`` has no known margin to push.

    Examples
    --------
    A full study takes about 60 model reconstructions (some 20 s on two cores), so this example is not run:

    >>> study = robustness_study(tables, reconstruct(tables), unprinted_inputs(),
    ...                          {"fig5.power_gap": 1.0})  # doctest: +SKIP
    >>> study.robustness("fig5.power_gap").range  # doctest: +SKIP
    (0.69..., 2.9...)
    """
    from functools import partial

    from ..sweep import sweep
    from .paper import read_off_outputs

    inputs = list(inputs)
    base = central.outputs()
    base |= read_off_outputs(central, base)
    centre = {i.name: i.central for i in inputs}  # every call gets every input: the others at their central value
    same = _split(centre) == (central.assumptions, central.readings)  # then the sweep's central run is ``central``
    result = sweep(partial(claim_outputs, tables, steps_per_rev=steps_per_rev), inputs, samples=samples, seed=seed,
                   processes=processes, central=base if same else None)
    settings = one_at_a_time(inputs)
    known = {(n, v): rec.outputs() for (n, v), rec in (alternatives or {}).items()}
    full = [(n, lab, v) for n, lab, v in settings if n not in _CHEAP_READINGS and (n, v) not in known]
    lean = replace(central, fig10={}, design=central.design.iloc[:0])  # what a worker reuses: calibration, Figs. 5-6
    outs = _pool_map(tables, [centre | {n: v} for n, _, v in full], processes=processes, steps_per_rev=steps_per_rev,
                     reuse=lean)
    rows = [{"input": n, "setting": lab, **o} for (n, lab, _), o in zip(full, outs, strict=True)]
    rows += [{"input": n, "setting": lab, **known[(n, v)]} for n, lab, v in settings if (n, v) in known]
    for n, lab, v in settings:
        if n in _CHEAP_READINGS:
            read = replace(central, readings=replace(central.readings, **{n: v}))
            rows.append({"input": n, "setting": lab, **read.outputs()})
    swings = pd.DataFrame(rows)
    for out, target in targets.items():
        if isinstance(target, (bool, np.bool_)) and out not in _FLIPS:
            raise ValueError(f"no margin is known for the predicate {out!r}; known: {sorted(_FLIPS)}")
    seen = {out: result.frame[out].tolist() for out in targets}
    points = pushed_points(inputs, swings, base, targets, seen=seen, margins=_FLIPS)
    pushed_outs = _pool_map(tables, [centre | p for p in points.values()], processes=processes,
                            steps_per_rev=steps_per_rev)
    pushed = {out: (kw, o) for (out, kw), o in zip(points.items(), pushed_outs, strict=True)}
    return RobustnessStudy(inputs=inputs, central=base, sweep=result, swings=swings, pushed=pushed)


def find_witnesses(study: RobustnessStudy, tables: PaperTables, claims, ids, *, iterations: int = 2,
                   search_inputs: int = 10, processes: int | None = 1, steps_per_rev: int = 360) -> RobustnessStudy:
    """For each numeric claim, a witness point: swept inputs at which the model gives the printed value.

    Among every point evaluated so far, the one whose value is nearest the printed value is taken when it
    reproduces it (by the claim's own tolerance). Otherwise, where points lie on both sides of the printed
    value, the nearest pair in input space (readings counting as a full unit apart) brackets it, and the
    point interpolated between them (regula falsi, ``iterations`` rounds, the model evaluated at each) is
    the witness. Where every point lies on one side (a discrepancy candidate), a greedy search starts from
    the nearest point and moves the ``search_inputs`` inputs that swing the row most, one at a time, to
    whichever end (option) comes closer; it stops once the printed value is crossed. The pushed corner of
    :func:`robustness_study` assumes the inputs' effects add up; this search does not, so a verdict of
    discrepancy does not hinge on that assumption. The nearest point found is the witness either way; the
    evaluated points widen the swept ranges.

    Parameters
    ----------
    study : RobustnessStudy
        From :func:`robustness_study`; its ``witnesses`` are filled in (and returned).
    tables : PaperTables
        The printed inputs.
    claims : mechrepro.book.claims.Claims
        For each claim's printed value and tolerance (``claims[cid].matches``).
    ids : sequence of str
        The numeric claims to find witnesses for (predicates are skipped).
    iterations : int
        Rounds of interpolation.
    search_inputs : int
        Inputs moved by the greedy search of a row that no point brackets.
    processes : int, optional
        Workers of the local pool.
    steps_per_rev : int
        RK4 steps per revolution.

    Returns
    -------
    RobustnessStudy
        The same study, with ``witnesses``.

    Raises
    ------
    ValueError
        If ``iterations`` is negative.

    Examples
    --------
    About one model evaluation per row and round, so not run here:

    >>> study = find_witnesses(study, tables, claims, ["fig10.ivc.eff70"])  # doctest: +SKIP
    >>> study.witness_text("fig10.ivc.eff70")  # doctest: +SKIP
    """
    from ..sweep import find_witnesses as witnesses_of

    ids = [cid for cid in ids if claims[cid].kind == "number" and cid in study.central]
    targets = {cid: (float(claims.published_value(cid)), claims[cid].matches) for cid in ids}
    found = witnesses_of([(kw, o) for _, kw, o in study.points()], study.inputs,
                         lambda trial: _pool_map(tables, trial, processes=processes, steps_per_rev=steps_per_rev),
                         targets, deciding=lambda out, top: list(study.deciding(out, top=top)["input"]),
                         iterations=iterations, search_inputs=search_inputs)
    study.witnesses.update(found)
    return study


def joint_consistency(study: RobustnessStudy, tables: PaperTables, claims, ids, *, rounds: int = 2,
                      processes: int | None = 1, steps_per_rev: int = 360) -> pd.DataFrame:
    """Is there one set of the unprinted inputs that reproduces the rows ``ids`` together?

    The one-at-a-time swings give each row's sensitivity to each input (over its range; a reading as the
    step to each other option). A bounded least-squares fit of that linear model
    (:func:`scipy.optimize.lsq_linear`; misses relative to the printed values) gives the single point that
    comes closest to every printed value at once; it is evaluated with the whole model, and refitted
    ``rounds - 1`` times with the misfit of the linear model corrected by what the evaluation gave. The point
    is kept in ``study.joint`` (it also widens the swept ranges, being one more plausible point).

    Parameters
    ----------
    study : RobustnessStudy
        From :func:`robustness_study` (its witnesses, if found, are shown beside).
    tables : PaperTables
        The printed inputs.
    claims : mechrepro.book.claims.Claims
        For each claim's printed value and tolerance.
    ids : sequence of str
        Numeric claims.
    rounds : int
        Evaluations of the joint point (each after a refit).
    processes : int, optional
        Workers of the local pool.
    steps_per_rev : int
        RK4 steps per revolution.

    Returns
    -------
    pandas.DataFrame
        One row per claim: printed, central, its own witness, the value at the joint point, whether that
        reproduces it, and the inputs that pull it against another row (``pulls``: input up/down).
        ``attrs["point"]`` holds the joint point's inputs and ``attrs["conflicts"]`` a frame of the inputs
        that rows pull in opposite directions.

    Raises
    ------
    ValueError
        If no numeric claim (defined at the central choice) is among ``ids``, or ``rounds`` is below 1.

    Examples
    --------
    A few model evaluations, so not run here:

    >>> table = joint_consistency(study, tables, claims, ["fig10.ivc.eff70", "table6.eff"])  # doctest: +SKIP
    >>> int(table["reproduced jointly"].sum())  # doctest: +SKIP
    """
    from ..sweep import joint_consistency as joint_of

    ids = [cid for cid in ids if claims[cid].kind == "number" and cid in study.central
           and np.isfinite(float(study.central[cid]))]  # a row undefined at the central choice has no slope there
    if not ids:
        raise ValueError("joint_consistency: no numeric claim among ids")
    targets = {cid: (float(claims.published_value(cid)), claims[cid].matches) for cid in ids}
    found = joint_of(study.inputs, study.swings, study.central,
                     lambda trial: _pool_map(tables, trial, processes=processes, steps_per_rev=steps_per_rev),
                     targets, rounds=rounds)
    study.joint.update(found.attrs["rounds"])
    table = pd.DataFrame({"claim": ids, "printed": [claims[c].published for c in ids],
                          "central": [_fmt(v) for v in found["central"]],
                          "own witness": [study.witness_text(c) for c in ids],
                          "joint point": [_fmt(v) for v in found["joint point"]],
                          "reproduced jointly": found["reproduced jointly"].tolist(),
                          "pulls": found["pulls"].tolist()})
    conflicts = found.attrs["conflicts"]
    if len(conflicts):
        conflicts = conflicts.assign(**{k: conflicts[k].map(_fmt) for k in ("central", "at the joint point")})
    table.attrs.update(point=found.attrs["point"], moved=found.attrs["moved"], conflicts=conflicts)
    return table
