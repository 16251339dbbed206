"""Time the notebooks and run the benchmarks (``make bench``): a table, and ``_build/bench.json``.

    .venv/bin/python benchmarks/run.py [--only NAME ...] [--papers PAPER ...] [--no-notebooks]
                                       [--no-benchmarks] [--jobs 1] [--out _build/bench.json] [--strict]

(``make bench ARGS="--papers 01 --no-benchmarks"``: paper 01 alone against the reference.)

What is measured, all in this one run (a shared machine's speed changes by the minute, so a
figure is best read as a ratio to a reference measured beside it):

* ``reference``: a trivial notebook (a parameters cell and ``pass``) executed through the
  same papermill path as the book's notebooks, best of two: kernel start-up and papermill's
  overhead on this machine, now.
* ``notebooks``: each notebook of the book, executed (never from the cache), one at a time by
  default (``--jobs``) so that they do not compete for the cores, into ``_build/bench/``:
  wall time in s and its ratio to the reference, against its limit (below).
* ``benchmarks``: every ``benchmarks/<name>_benchmark.py``. A file that defines ``run()``
  (the contract below) has it called in a fresh process; any other is run as a script
  and its wall time and exit status are recorded.

The benchmark contract: ``run(**options) -> dict``, its defaults the benchmark's standard size,
returning

* ``"figures"``: ``{label: number}``, measured values, the unit in the label (``"convert [s]"``);
* ``"ratios"``: ``{label: number}``, dimensionless, each against a reference measured in the
  same call (scipy's ``solve_ivp`` on the same problem, a peer parser on the same input);
* ``"target"`` (optional): what it aims at, in words (``"speed-up at least 20"``);
* ``"ok"`` (optional): whether this run met the target;
* ``"note"`` (optional): one line on the set-up.

``_build/bench.json`` keeps the history: ``{"runs": [record, ...]}``, one record appended per
run (oldest first; a file in the older one-record format becomes the first record). A record:
``created`` (UTC date and time), ``machine`` (cores, load average before and after, Python,
platform, git commit, ``numba_cache``: compiled functions cached on disk at the start, 0 on a
fresh clone, whose first run includes the compilation), ``reference``, ``notebooks`` (per paper: ``seconds``,
``ratio_to_reference``, ``limit`` (the ratio it may reach), ``ok`` (it ran), ``within``
(ratio at most the limit), ``counts``), ``benchmarks`` (per name: ``seconds``, ``figures``,
``ratios``, ``target``, ``ok``, ``note``, or ``error``) and ``missed`` (the names of missed
targets).

Targets (issue 25, DESIGN.md "Execution"): paper 01 at most 27 times the reference notebook,
every other notebook at most 18 times; every benchmark its own ``target``.

Exit status 1 when a notebook or a benchmark fails to run (its row says ERROR or FAILED, by
name); a missed target is reported in its row and makes the status 1 only with ``--strict``
(``make bench STRICT=1``).
"""

from __future__ import annotations

import argparse
import datetime as dt
import importlib.util
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
LIMITS = {"01-hydraulic-force-control": 27.0}  # notebook -> its largest ratio to the reference notebook
LIMIT = 18.0  # every other notebook


def discover(only: list[str] | None = None) -> dict[str, Path]:
    """``benchmarks/<name>_benchmark.py`` files by name, sorted."""
    found = {p.name.removesuffix("_benchmark.py"): p for p in sorted(HERE.glob("*_benchmark.py"))}
    if only:
        unknown = sorted(set(only) - set(found))
        if unknown:
            raise SystemExit(f"error: no benchmark {', '.join(unknown)}; available: {', '.join(found)}")
        found = {k: v for k, v in found.items() if k in only}
    return found


def has_run(path: Path) -> bool:
    """Whether the file defines a top-level ``run`` function (read, not imported)."""
    import ast

    tree = ast.parse(path.read_text(encoding="utf-8"))
    return any(isinstance(n, ast.FunctionDef) and n.name == "run" for n in tree.body)


def _child(path: Path, out: Path) -> int:
    """In a fresh process: import the benchmark, call ``run()``, write its dict as JSON."""
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    result = module.run()
    out.write_text(json.dumps(result, default=float), encoding="utf-8")
    return 0


def run_benchmark(name: str, path: Path) -> dict:
    """Run one benchmark file in a fresh process; its record for ``bench.json``."""
    t0 = time.perf_counter()
    if has_run(path):
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "result.json"
            proc = subprocess.run([sys.executable, str(Path(__file__).resolve()), "--child", str(path), str(out)],
                                  cwd=ROOT, capture_output=True, text=True)
            seconds = time.perf_counter() - t0
            if proc.returncode != 0 or not out.is_file():
                tail = (proc.stderr or proc.stdout).strip().splitlines()[-3:]
                return {"seconds": seconds, "error": f"run() failed (exit {proc.returncode}): " + " | ".join(tail)}
            result = json.loads(out.read_text(encoding="utf-8"))
        record = {"seconds": seconds, "figures": result.get("figures", {}), "ratios": result.get("ratios", {})}
        for key in ("target", "ok", "note"):
            if key in result:
                record[key] = result[key]
        return record
    proc = subprocess.run([sys.executable, str(path)], cwd=ROOT, capture_output=True, text=True)
    seconds = time.perf_counter() - t0
    lines = proc.stdout.strip().splitlines()
    record = {"seconds": seconds, "figures": {"wall time of the script [s]": seconds}, "ratios": {},
              "ok": proc.returncode == 0, "note": (lines[-1] if lines else "") + " (no run(): timed as a script)"}
    if proc.returncode not in (0, 1):  # the scripts exit 1 for a missed target, anything else is a failure
        record["error"] = f"exit {proc.returncode}: " + " | ".join(proc.stderr.strip().splitlines()[-3:])
    return record


def reference_seconds(repeats: int = 2) -> float:
    """Best wall time of a trivial notebook through the runner (kernel start-up, papermill)."""
    import nbformat
    from mechrepro.book import reproduce

    times = []
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        (root / "_config.yml").write_text("title: reference\n", encoding="utf-8")
        (root / "notebooks").mkdir()
        (root / "data" / "00-trivial").mkdir(parents=True)
        nb = nbformat.v4.new_notebook()
        cell = nbformat.v4.new_code_cell("claims_dir = None")
        cell.metadata["tags"] = ["parameters"]
        nb.cells = [cell, nbformat.v4.new_code_cell("pass")]
        nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
        nbformat.write(nb, root / "notebooks" / "00-trivial.ipynb")
        for _ in range(repeats):
            res = reproduce.run_notebook(root, "00-trivial", root / "_build", {})
            if res.error:
                raise RuntimeError(f"the reference notebook failed: {res.error}")
            times.append(res.seconds)
    return min(times)


def _commit() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return ""


def _numba_cache() -> int:
    """How many compiled numba functions the library's on-disk cache holds (0: a fresh clone compiles them)."""
    return sum(1 for _ in (ROOT / "lib").rglob("__pycache__/*.nbi"))


def _cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def _num(x: float) -> str:
    if x == 0 or 1e-3 <= abs(x) < 1e5:
        return f"{x:.4g}"
    return f"{x:.3g}"


def table(report: dict) -> str:
    """The printed summary of a bench report."""
    m, lines = report["machine"], []
    ref = report.get("reference", {}).get("seconds")
    lines.append(f"{m['cores']} cores, load average {m['load_before']:.1f} before / {m['load_after']:.1f} after; "
                 f"Python {m['python']}; commit {m['commit'] or '?'}")
    if m.get("numba_cache") == 0:
        lines.append("numba cache empty at the start: the first run of each kernel includes its compilation")
    if ref is not None:
        lines.append(f"reference: trivial notebook {ref:.2f} s (kernel start-up and papermill, best of 2)")
    if report.get("notebooks"):
        lines += ["", f"{'notebook':32s} {'wall [s]':>9s} {'x reference':>12s} {'limit':>6s}  state"]
        for paper, r in report["notebooks"].items():
            x = r.get("ratio_to_reference")
            limit = r.get("limit", LIMITS.get(paper, LIMIT))
            within = r.get("within", x is not None and x <= limit)
            state = ("FAILED: " + str(r.get("error", ""))[:80]) if not r["ok"] else (
                "ok" if within else "MISSED (over its limit)")
            ratio = "-" if x is None else f"{x:.1f}"
            lines.append(f"{paper:32s} {r['seconds']:9.1f} {ratio:>12s} {limit:6.0f}  {state}")
    if report.get("benchmarks"):
        lines += ["", f"{'benchmark':12s} {'measure':44s} {'value':>10s}"]
        for name, r in report["benchmarks"].items():
            first = name
            if "error" in r:
                lines.append(f"{first:12s} ERROR ({name} crashed): {r['error']}")
                continue
            for label, value in r.get("figures", {}).items():
                lines.append(f"{first:12s} {label:44s} {_num(value):>10s}")
                first = ""
            for label, value in r.get("ratios", {}).items():
                lines.append(f"{first:12s} {label:44s} {_num(value) + 'x':>10s}")
                first = ""
            if r.get("target"):
                lines.append(f"{'':12s} target: {r['target']}: {'met' if r.get('ok') else 'MISSED'}")
            if r.get("note"):
                lines.append(f"{'':12s} {r['note']}")
    if report.get("missed"):
        lines += ["", f"missed targets: {', '.join(report['missed'])}"]
    return "\n".join(lines)


def append_history(path: Path, record: dict) -> list:
    """Append one run's record to the history in ``path`` (created if missing); the list of runs."""
    runs = []
    if path.is_file():
        try:
            old = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            old = None
        if isinstance(old, dict) and isinstance(old.get("runs"), list):
            runs = old["runs"]
        elif isinstance(old, dict) and "created" in old:  # the older format: one record
            runs = [old]
    runs.append(record)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"runs": runs}, indent=1) + "\n", encoding="utf-8")
    return runs


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["--child"]:
        return _child(Path(argv[1]), Path(argv[2]))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--only", nargs="+", metavar="NAME", help="only these benchmarks (rotor, toolpath, ...)")
    ap.add_argument("--papers", nargs="+", metavar="PAPER", help="only these notebooks (slugs or numbers: 01 ...)")
    ap.add_argument("--no-notebooks", action="store_true", help="do not time the notebooks")
    ap.add_argument("--no-benchmarks", action="store_true", help="only time the notebooks")
    ap.add_argument("--jobs", type=int, default=1, help="notebooks at once (default 1: timings do not compete)")
    ap.add_argument("--out", type=Path, default=ROOT / "_build" / "bench.json")
    ap.add_argument("--strict", action="store_true", help="exit 1 when a target is missed")
    args = ap.parse_args(argv)
    benchmarks = {} if args.no_benchmarks else discover(args.only)

    from mechrepro.book import reproduce

    papers = reproduce.list_papers(ROOT)
    if args.papers:
        def named(p, q):
            return p == q or p.split("-", 1)[0] == q.zfill(2)

        unknown = [q for q in args.papers if not any(named(p, q) for p in papers)]
        if unknown:
            raise SystemExit(f"error: no notebook {', '.join(unknown)}; available: {', '.join(papers)}")
        papers = [p for p in papers if any(named(p, q) for q in args.papers)]
    report = {"created": dt.datetime.now(dt.UTC).isoformat(timespec="seconds"),
              "machine": {"cores": _cores(), "load_before": os.getloadavg()[0], "python": platform.python_version(),
                          "platform": platform.platform(), "commit": _commit(),
                          "numba_cache": _numba_cache()},
              "reference": {}, "notebooks": {}, "benchmarks": {}}
    failed, missed = False, []
    if not args.no_notebooks:
        ref = reference_seconds()
        report["reference"] = {"what": "trivial notebook through the runner, best of 2", "seconds": ref}
        print(f"reference: trivial notebook {ref:.2f} s", flush=True)
        results = reproduce.run(ROOT, papers, ROOT / "_build" / "bench", {}, jobs=args.jobs, force=True, cache=False)
        for r in results:
            limit = LIMITS.get(r.paper, LIMIT)
            within = bool(r.ok and r.seconds / ref <= limit)
            report["notebooks"][r.paper] = {"seconds": r.seconds, "ratio_to_reference": r.seconds / ref,
                                            "limit": limit, "ok": r.ok, "within": within, "counts": r.counts,
                                            **({"error": r.error} if r.error else {})}
            failed |= bool(r.error)
            if r.ok and not within:
                missed.append(r.paper)
    for name, path in benchmarks.items():
        print(f"benchmark {name} ...", flush=True)
        rec = report["benchmarks"][name] = run_benchmark(name, path)
        failed |= "error" in rec
        if "error" not in rec and rec.get("ok") is False:
            missed.append(name)
    report["machine"]["load_after"] = os.getloadavg()[0]
    report["missed"] = missed
    runs = append_history(args.out, report)
    print()
    print(table(report))
    print(f"\nwritten: {args.out} (run {len(runs)} of its history)")
    if missed and not args.strict:
        print("(missed targets change the exit status only with --strict: make bench STRICT=1)")
    return 1 if failed or (args.strict and missed) else 0


if __name__ == "__main__":
    sys.exit(main())
