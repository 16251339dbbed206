"""The parameters of a notebook, read from its ``parameters`` cell, and checked values for them.

A notebook's code cell tagged ``parameters`` (papermill's convention) holds
plain assignments, one per line, each with a comment saying what it is::

    alpha = 0.05  # significance level of the hypothesis tests (the paper states none)

:func:`notebook_parameters` reads that cell with :mod:`ast` (nothing is
executed) and :func:`coerce` turns a command-line text into a value of the
default's type, so that ``python -m mechrepro.reproduce 05 -p alpah 0.01``
is an error naming ``alpha`` instead of a run with the default.

Type rules (the default's type decides):

========================  ==========================================================
default                   accepted text
========================  ==========================================================
``bool``                  ``true`` / ``false`` (any case)
``int``                   an integer (``3``, ``-2``, ``1_000``); ``3.5`` is refused
``float``                 an integer or a float (``2``, ``0.01``, ``1e-3``), finite;
                          the value passed is a float
``str``                   any text, verbatim (``-p window 1`` passes ``"1"``)
``tuple`` / ``list``      a Python literal sequence (``"(18, 32)"``); numbers where
                          the default has numbers
``dict``                  a Python literal dict
``None``                  anything: a Python literal (``0.5``, ``"(1, 2)"``,
                          ``None``, ``True``) is passed as that value, ``true`` /
                          ``false`` / ``none`` in any case as bool / None, other text
                          as text; ``None`` means "unset" in these notebooks, which
                          check the value themselves
an expression             as for ``None`` (a default the cell computes, not a literal)
========================  ==========================================================
"""

from __future__ import annotations

import ast
import difflib
import io
import json
import math
import tokenize
from dataclasses import dataclass
from pathlib import Path

__all__ = ["RUNNER_PARAMETERS", "Parameter", "ParameterError", "check_parameters", "coerce", "describe",
           "notebook_parameters", "parse_parameters_source"]

RUNNER_PARAMETERS = ("root", "claims_dir")
"""Parameters that the runner (or the notebook's own location) sets; a user cannot override them."""

_MISSING = object()


class ParameterError(ValueError):
    """A parameter name or value that the notebook's ``parameters`` cell does not admit."""


@dataclass(frozen=True)
class Parameter:
    """One assignment of a ``parameters`` cell.

    Parameters
    ----------
    name : str
        The variable name.
    default : object
        Its value when it is a Python literal; the source text otherwise (``literal`` False).
    literal : bool
        Whether ``default`` is a literal value (``ast.literal_eval`` of the right-hand side).
    help : str
        The line's comment, without ``#``.
    source : str
        The right-hand side as written (``2e7``); empty if unknown.
    """

    name: str
    default: object
    literal: bool = True
    help: str = ""
    source: str = ""

    @property
    def type_name(self) -> str:
        """``bool``, ``int``, ``float``, ``str``, ``tuple``, ``list``, ``dict``, ``None`` or ``expression``."""
        if not self.literal:
            return "expression"
        if self.default is None:
            return "None"
        return type(self.default).__name__

    @property
    def default_text(self) -> str:
        """The default as written in the cell (``2e7``), or its repr."""
        if self.source:
            return self.source
        return repr(self.default) if self.literal else str(self.default)


def _comments(source: str) -> dict[int, str]:
    """Comment text by line number (1-based)."""
    out = {}
    try:
        for tok in tokenize.generate_tokens(io.StringIO(source).readline):
            if tok.type == tokenize.COMMENT:
                out[tok.start[0]] = tok.string.lstrip("#").strip()
    except (tokenize.TokenError, IndentationError):
        pass
    return out


def parse_parameters_source(source: str, where: str = "parameters cell") -> dict[str, Parameter]:
    """The assignments of a ``parameters`` cell's source, in order.

    Parameters
    ----------
    source : str
        The cell's Python source.
    where : str
        Named in the error when the source does not parse.

    Returns
    -------
    dict of str to Parameter
        Variable name -> its :class:`Parameter`, in the order of the cell.

    Raises
    ------
    ParameterError
        When the source is not valid Python.

    Examples
    --------
    >>> p = parse_parameters_source("alpha = 0.05  # level\\nn = 3\\nlabel = 'TSS'\\nx = 2 * alpha")
    >>> [(v.name, v.type_name, v.default) for v in p.values()]
    [('alpha', 'float', 0.05), ('n', 'int', 3), ('label', 'str', 'TSS'), ('x', 'expression', '2 * alpha')]
    >>> p["alpha"].help
    'level'
    """
    try:
        tree = ast.parse(source)
    except SyntaxError as exc:
        raise ParameterError(f"{where}: not valid Python (line {exc.lineno}: {exc.msg})") from None
    comments = _comments(source)
    params: dict[str, Parameter] = {}
    for node in tree.body:
        if isinstance(node, ast.Assign):
            targets, value = node.targets, node.value
        elif isinstance(node, ast.AnnAssign) and node.value is not None:
            targets, value = [node.target], node.value
        else:
            continue
        text = ast.get_source_segment(source, value) or ast.unparse(value)
        try:
            default, literal = ast.literal_eval(value), True
        except (ValueError, TypeError, SyntaxError, MemoryError, RecursionError):
            default, literal = text, False
        help_text = comments.get(node.end_lineno or node.lineno, comments.get(node.lineno, ""))
        for target in targets:
            if isinstance(target, ast.Name):
                params[target.id] = Parameter(target.id, default, literal, help_text, text)
    return params


def notebook_parameters(path: str | Path) -> dict[str, Parameter]:
    """The parameters of a notebook: the assignments of its cell tagged ``parameters``.

    Parameters
    ----------
    path : path
        The ``.ipynb`` file.

    Returns
    -------
    dict of str to Parameter
        Empty when the notebook has no ``parameters`` cell.

    Raises
    ------
    ParameterError
        When the notebook cannot be read or its parameters cell is not valid Python.
    """
    path = Path(path)
    try:  # plain JSON (nbformat 4): importing nbformat costs a second of start-up
        cells = json.loads(path.read_text(encoding="utf-8"))["cells"]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise ParameterError(f"{path}: cannot read the notebook ({type(exc).__name__}: {exc})") from None
    for cell in cells:
        if cell.get("cell_type") == "code" and "parameters" in cell.get("metadata", {}).get("tags", []):
            source = cell.get("source", "")
            return parse_parameters_source("".join(source) if isinstance(source, list) else source,
                                           f"{path.name}: parameters cell")
    return {}


def _literal(text: str):
    try:
        return ast.literal_eval(text.strip())
    except (ValueError, TypeError, SyntaxError, MemoryError, RecursionError):
        return _MISSING


def _loose(text: str):
    """A value for a parameter of no fixed type: a Python literal, true/false/none, or the text."""
    low = text.strip().lower()
    if low in ("true", "false"):
        return low == "true"
    if low in ("none", "null"):
        return None
    value = _literal(text)
    return text if value is _MISSING else value


def _is_number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def coerce(param: Parameter, text: str):
    """The value of ``text`` for ``param``, by the type of its default (module docstring).

    Parameters
    ----------
    param : Parameter
        The parameter, as read from the notebook.
    text : str
        The value as typed on the command line.

    Returns
    -------
    object
        The value to pass to papermill.

    Raises
    ------
    ParameterError
        When ``text`` does not parse to the default's type; the message names
        the parameter, its type and its default.

    Examples
    --------
    >>> coerce(Parameter("alpha", 0.05), "1")
    1.0
    >>> coerce(Parameter("teeth", 34), "35")
    35
    >>> coerce(Parameter("gauge", True), "False")
    False
    >>> coerce(Parameter("c_w", None), "4.18")
    4.18
    >>> coerce(Parameter("teeth", 34), "34.5")
    Traceback (most recent call last):
    ...
    mechrepro.book.parameters.ParameterError: parameter 'teeth' takes an int (default 34), not '34.5'
    """
    kind = param.type_name

    def bad(expected: str):
        return ParameterError(f"parameter {param.name!r} takes {expected} (default {param.default_text}), not {text!r}")

    if kind == "bool":
        low = text.strip().lower()
        if low not in ("true", "false"):
            raise bad("a bool (true or false)")
        return low == "true"
    if kind == "int":
        try:
            return int(text.strip())
        except ValueError:
            raise bad("an int") from None
    if kind == "float":
        try:
            value = float(text.strip())
        except ValueError:
            raise bad("a float") from None
        if not math.isfinite(value):
            raise bad("a finite float")
        return value
    if kind == "str":
        return text
    if kind in ("tuple", "list"):
        value = _literal(text)
        if not isinstance(value, (tuple, list)):
            raise bad(f"a {kind} written as a Python literal, e.g. {param.default_text!r},")
        if param.default and all(_is_number(v) for v in param.default):
            if not all(_is_number(v) for v in value):
                raise bad(f"a {kind} of numbers")
            if any(isinstance(d, float) for d in param.default):
                value = [float(v) for v in value]
        return type(param.default)(value)
    if kind == "dict":
        value = _literal(text)
        if not isinstance(value, dict):
            raise bad("a dict written as a Python literal")
        return value
    return _loose(text)  # None or an expression: anything


def describe(params: dict[str, Parameter], indent: str = "  ") -> str:
    """A table of parameters: name, type, default and the cell's comment, one a line.

    Parameters
    ----------
    params : dict of str to Parameter
        The notebook's parameters (:func:`notebook_parameters`).
    indent : str
        Prefix of every line.

    Returns
    -------
    str
        The aligned table; the runner's own parameters (``root``, ``claims_dir``) are named on a last line
        instead, and ``(none)`` stands for an empty cell.

    Examples
    --------
    >>> print(describe(parse_parameters_source("n = 3  # repeats\\nroot = '.'")))
      name  type  default  meaning
      n     int   3        repeats
      (root: set by the runner)
    """
    if not params:
        return f"{indent}(none)"
    shown = [p for p in params.values() if p.name not in RUNNER_PARAMETERS]
    kinds = {p.name: {"None": "any", "expression": "any"}.get(p.type_name, p.type_name) for p in shown}
    w_name = max([len(p.name) for p in shown] + [4])
    w_type = max([len(k) for k in kinds.values()] + [4])
    w_def = min(max([len(p.default_text) for p in shown] + [7]), 24)
    lines = [f"{indent}{'name':{w_name}}  {'type':{w_type}}  {'default':{w_def}}  meaning"]
    for p in shown:
        lines.append(f"{indent}{p.name:{w_name}}  {kinds[p.name]:{w_type}}  {p.default_text:{w_def}}  {p.help}".rstrip())
    runner = [n for n in RUNNER_PARAMETERS if n in params]
    if runner:
        lines.append(f"{indent}({', '.join(runner)}: set by the runner)")
    return "\n".join(lines)


def check_parameters(params: dict[str, Parameter], given: list[tuple[str, str]], notebook: str) -> dict[str, object]:
    """Checked values of ``-p NAME VALUE`` pairs for one notebook.

    Parameters
    ----------
    params : dict of str to Parameter
        The notebook's parameters (:func:`notebook_parameters`).
    given : list of (str, str)
        Names and values as typed.
    notebook : str
        The notebook's name, for the messages.

    Returns
    -------
    dict of str to object
        The values to pass to papermill.

    Raises
    ------
    ParameterError
        Naming every unknown name (with the closest valid one) or bad value,
        followed by the table of valid parameters.
    """
    values, problems = {}, []
    for name, text in given:
        if name in RUNNER_PARAMETERS:
            problems.append(f"parameter {name!r} is set by the runner (use --build to choose the output folder)")
        elif name not in params:
            close = difflib.get_close_matches(name, [n for n in params if n not in RUNNER_PARAMETERS], n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            problems.append(f"{notebook} has no parameter {name!r}{hint}")
        else:
            try:
                values[name] = coerce(params[name], text)
            except ParameterError as exc:
                problems.append(str(exc))
    if problems:
        raise ParameterError("\n".join(problems) + f"\nparameters of {notebook}:\n" + describe(params))
    return values
