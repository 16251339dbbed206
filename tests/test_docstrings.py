"""Every public name of mechrepro is in an ``__all__`` and documented with numpydoc sections (architecture issue).

For each module of the package (found with :func:`pkgutil.walk_packages`; ``__main__`` and private modules are not
imported), every name in ``__all__`` that is a function or a class *defined in that module* (re-exports are checked
where they are defined), and every public method and property of those classes, must have:

* a docstring whose summary is one line;
* a ``Parameters`` section listing each parameter besides ``self``/``cls`` as ``name : type`` (for a class: the
  constructor's parameters, in the class docstring or in an explicit ``__init__`` docstring);
* a ``Returns`` (or ``Yields``) section when the code returns (yields) a value (properties are exempt: their
  summary says what they are);
* a ``Raises`` section when its own body raises (a bare re-``raise`` does not count) or calls a check of
  :mod:`mechrepro.validation`.

Whether a function's behaviour is "not trivial" and so needs an ``Examples`` section is a judgement this test does
not make; the doctests of the ``Examples`` sections run in ``make test`` (``--doctest-modules`` over ``lib``).

``python tests/test_docstrings.py [module ...]`` prints the gaps, one a line, for the modules given (default: all).
"""

from __future__ import annotations

import ast
import importlib
import inspect
import pkgutil
import re
import sys
import textwrap
from collections.abc import Iterator

import mechrepro
import pytest

# Modules not yet brought to the standard: the test skips them, saying so. A module that passes must leave it
# (test_pending_modules_still_have_gaps). Every module of the package is documented now; the set is empty and
# may only stay so (a new module comes documented).
PENDING: set[str] = set()

VALIDATION_CHECKS = {"finite", "nonnegative", "positive", "check_fields"}
SECTION = re.compile(r"^(?P<title>[A-Z][A-Za-z ]+)\n-{3,}\s*$", re.M)


def module_names() -> list[str]:
    """Every importable module of mechrepro, without ``__main__`` modules and private modules."""
    names = ["mechrepro"]
    for info in pkgutil.walk_packages(mechrepro.__path__, prefix="mechrepro."):
        parts = info.name.split(".")
        if parts[-1] == "__main__" or any(p.startswith("_") for p in parts[1:]):
            continue
        names.append(info.name)
    return sorted(names)


def sections(doc: str) -> dict[str, str]:
    """The numpydoc sections of a cleaned docstring: title -> body (dedented)."""
    found = list(SECTION.finditer(doc))
    out = {}
    ends = [m.start() for m in found[1:]] + [len(doc)]
    for m, end in zip(found, ends[:len(found)], strict=True):
        body = doc[m.end():end]
        out[m.group("title").strip()] = textwrap.dedent(body.strip("\n"))
    return out


def documented_names(body: str) -> dict[str, str]:
    """The entries of a Parameters-like section: each name -> its type ("" when none is given)."""
    out = {}
    for line in body.splitlines():
        if not line or line[0].isspace():
            continue
        names, _, typ = line.partition(" : ")
        for name in names.split(","):
            out[name.strip().lstrip("*")] = typ.strip()
    return out


def summary_problem(doc: str | None) -> str | None:
    if not doc or not doc.strip():
        return "no docstring"
    first = doc.strip().split("\n\n", 1)[0]
    if "\n" in first:
        return "summary is not one line"
    return None


def _own_nodes(fn: ast.AST) -> Iterator[ast.AST]:
    """The nodes of a function's body, without those of nested functions and classes."""
    stack = list(ast.iter_child_nodes(fn))
    while stack:
        node = stack.pop()
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda, ast.ClassDef)):
            continue
        yield node
        stack.extend(ast.iter_child_nodes(node))


def code_facts(func, _seen: frozenset = frozenset()) -> dict[str, bool]:
    """Whether a function returns a value, yields, or raises (from its source).

    It "raises" when its own body has a ``raise`` with an exception, or it calls a check of
    :mod:`mechrepro.validation`, or a private helper (``_name``) of its module that raises.
    """
    facts = {"returns": False, "yields": False, "raises": False}
    try:
        src = textwrap.dedent(inspect.getsource(func))
        tree = ast.parse(src).body[0]
    except (OSError, TypeError, SyntaxError, IndexError):
        return facts
    validation = importlib.import_module("mechrepro.validation")
    local_checks = {a.asname or a.name for node in _own_nodes(tree) if isinstance(node, ast.ImportFrom)
                    and (node.module or "").endswith("validation") for a in node.names}
    for node in _own_nodes(tree):
        if isinstance(node, ast.Return) and node.value is not None and not (
                isinstance(node.value, ast.Constant) and node.value.value is None):
            facts["returns"] = True
        elif isinstance(node, (ast.Yield, ast.YieldFrom)):
            facts["yields"] = True
        elif isinstance(node, ast.Raise) and node.exc is not None:
            facts["raises"] = True
        elif isinstance(node, ast.Call):
            f = node.func
            name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else ""
            target = func.__globals__.get(name) if isinstance(f, ast.Name) else None
            if name in VALIDATION_CHECKS and (target is getattr(validation, name) or name in local_checks):
                facts["raises"] = True
            elif (name.startswith("_") and not name.startswith("__") and inspect.isfunction(target)
                  and target.__module__ == func.__module__ and target not in _seen
                  and code_facts(target, _seen | {func})["raises"]):
                facts["raises"] = True
    return facts


def check_parameters(where: str, doc: str, params: list[str]) -> Iterator[str]:
    secs = sections(doc)
    if not params:
        return
    if "Parameters" not in secs:
        yield f"{where}: no Parameters section (takes {', '.join(params)})"
        return
    documented = documented_names(secs["Parameters"])
    for p in params:
        if p not in documented:
            yield f"{where}: parameter {p!r} not documented"
        elif not documented[p]:
            yield f"{where}: parameter {p!r} has no type ('name : type')"


def signature_params(obj, skip_first: bool) -> list[str]:
    try:
        sig = inspect.signature(obj)
    except (TypeError, ValueError):
        return []
    names = list(sig.parameters)
    if skip_first and names and names[0] in ("self", "cls"):
        names = names[1:]
    return names


def check_function(where: str, func, *, method: bool = False) -> Iterator[str]:
    doc = inspect.getdoc(func) if not method else func.__doc__ and inspect.cleandoc(func.__doc__)
    problem = summary_problem(doc)
    if problem:
        yield f"{where}: {problem}"
        if problem == "no docstring":
            return
    yield from check_parameters(where, doc, signature_params(func, skip_first=method))
    secs = sections(doc)
    facts = code_facts(func)
    if facts["returns"] and "Returns" not in secs:
        yield f"{where}: no Returns section"
    if facts["yields"] and "Yields" not in secs and "Returns" not in secs:
        yield f"{where}: no Yields section"
    if facts["raises"] and "Raises" not in secs:
        yield f"{where}: no Raises section (it raises or validates its input)"


def check_class(where: str, cls) -> Iterator[str]:
    doc = cls.__doc__ and inspect.cleandoc(cls.__doc__)
    problem = summary_problem(doc)
    if problem:
        yield f"{where}: {problem}"
    if issubclass(cls, BaseException) and "__init__" not in vars(cls):
        params = []
    elif "__init__" in vars(cls) and (vars(cls)["__init__"].__doc__ or "").strip():
        params = []  # an explicit, documented __init__ is checked as a method below
    else:
        params = signature_params(cls, skip_first=False)
    if doc and params:
        yield from check_parameters(where, doc, params)
    if doc:
        post = vars(cls).get("__post_init__")
        if post is not None and code_facts(post)["raises"] and "Raises" not in sections(doc):
            yield f"{where}: no Raises section (__post_init__ validates)"
    for name, attr in vars(cls).items():
        if name.startswith("_") and name != "__init__":
            continue
        if name == "__init__":
            if (attr.__doc__ or "").strip():
                yield from check_function(f"{where}.__init__", attr, method=True)
            continue
        if isinstance(attr, property):
            if summary_problem(attr.fget.__doc__ if attr.fget else None):
                yield f"{where}.{name}: {summary_problem(attr.fget.__doc__ if attr.fget else None)}"
            continue
        if isinstance(attr, (staticmethod, classmethod)):
            yield from check_function(f"{where}.{name}", attr.__func__, method=isinstance(attr, classmethod))
        elif inspect.isfunction(attr):
            yield from check_function(f"{where}.{name}", attr, method=True)


def gaps(modname: str) -> list[str]:
    """The documentation gaps of one module, one sentence each."""
    mod = importlib.import_module(modname)
    defined = [n for n, v in vars(mod).items() if not n.startswith("_")
               and (inspect.isfunction(v) or inspect.isclass(v)) and getattr(v, "__module__", None) == modname]
    names = getattr(mod, "__all__", None)
    out = []
    if names is None:
        if defined:
            out.append(f"{modname}: no __all__")
        names = defined
    else:
        out.extend(f"{modname}.{n}: public but not in __all__" for n in defined if n not in names)
    for name in names:
        if not hasattr(mod, name):
            out.append(f"{modname}.{name}: in __all__ but not defined")
            continue
        obj = getattr(mod, name)
        if getattr(obj, "__module__", None) != modname:
            continue
        if inspect.isclass(obj):
            out.extend(check_class(f"{modname}.{name}", obj))
        elif inspect.isfunction(obj):
            out.extend(check_function(f"{modname}.{name}", obj))
    return out


MODULES = module_names()


@pytest.mark.parametrize("modname", MODULES)
def test_public_names_are_documented(modname):
    if modname in PENDING:
        pytest.skip(f"{modname} is on the PENDING list of undocumented modules")
    found = gaps(modname)
    assert not found, f"{len(found)} documentation gaps:\n" + "\n".join(found)


def test_pending_modules_still_have_gaps():
    """The allowlist only shrinks: a module that has been documented leaves it."""
    unknown = PENDING - set(MODULES)
    assert not unknown, f"PENDING names modules that do not exist: {sorted(unknown)}"
    done = sorted(m for m in PENDING if not gaps(m))
    assert not done, f"these modules pass now; remove them from PENDING: {done}"


def test_the_checker_finds_the_gaps_it_should():
    def undocumented(x, *, y=1.0):
        if x < 0:
            raise ValueError("x")
        return x + y

    def documented(x, *, y=1.0):
        """Add two numbers.

        Parameters
        ----------
        x : float
            A length, m.
        y : float
            Another, m.

        Returns
        -------
        float
            Their sum, m.

        Raises
        ------
        ValueError
            When ``x`` is negative.
        """
        if x < 0:
            raise ValueError("x")
        return x + y

    def half(x, y):
        """Add.

        Parameters
        ----------
        x
            No type.
        """
        return x + y

    def validates(x):
        """Check a length.

        Parameters
        ----------
        x : float
            A length, m.
        """
        from mechrepro.validation import positive

        positive("x", x)

    assert list(check_function("f", undocumented)) == ["f: no docstring"]
    assert list(check_function("f", validates)) == ["f: no Raises section (it raises or validates its input)"]
    assert list(check_function("f", documented)) == []
    assert list(check_function("f", half)) == ["f: parameter 'x' has no type ('name : type')",
                                               "f: parameter 'y' not documented", "f: no Returns section"]


if __name__ == "__main__":
    total = 0
    for m in sys.argv[1:] or MODULES:
        g = gaps(m)
        total += len(g)
        print(f"# {m}: {len(g)} gaps")
        for line in g:
            print("   ", line)
    print(f"# total: {total}")
