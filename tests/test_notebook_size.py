"""The notebooks orchestrate and present (issue 15): under 200 code lines each, and no function or class defined.

Code lines are the non-blank lines of code cells that are not comments only. Model code, loops over model runs
and calibrations belong in the tested library; a notebook that grows past the limit has logic to move there.
"""

import ast
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
LIMIT = 200


def code_cells(path: Path) -> list[str]:
    return ["".join(c["source"]) for c in json.loads(path.read_text(encoding="utf-8"))["cells"]
            if c["cell_type"] == "code"]


def code_lines(path: Path) -> int:
    return sum(1 for src in code_cells(path) for line in src.splitlines()
               if line.strip() and not line.strip().startswith("#"))


def test_every_paper_has_a_notebook():
    assert len(NOTEBOOKS) == 7


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem[:2])
def test_notebook_is_under_the_code_line_limit(path):
    n = code_lines(path)
    assert n < LIMIT, f"{path.name}: {n} code lines (limit {LIMIT}): move orchestration into the library"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem[:2])
def test_notebook_defines_no_function_or_class(path):
    for n, src in enumerate(code_cells(path)):
        for node in ast.walk(ast.parse(src)):
            assert not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)), (
                f"{path.name}, code cell {n}: defines {node.name!r}; model code belongs in lib/mechrepro")


def test_the_counter_skips_blank_and_comment_lines(tmp_path):
    nb = {"cells": [{"cell_type": "code", "source": ["x = 1\n", "\n", "# a comment\n", "y = x  # trailing\n"]},
                    {"cell_type": "markdown", "source": ["text\n"]}]}
    path = tmp_path / "n.ipynb"
    path.write_text(json.dumps(nb), encoding="utf-8")
    assert code_lines(path) == 2
