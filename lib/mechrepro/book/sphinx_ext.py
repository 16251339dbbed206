"""A small Sphinx extension for the book's site (``sphinx.extra_extensions``).

sphinx-thebe registers its inline configuration script on every
``env-before-read-docs`` event, and that event fires twice in a Jupyter
Book 1 build with sphinxcontrib-bibtex (the citing pages are read again), so
each page declared ``const THEBE_JS_URL`` twice and the browser logged
"Identifier 'THEBE_JS_URL' has already been declared" (sphinx-togglebutton's
inline script is repeated the same way). This extension drops repeated
script entries from each page's context: every script is included
once, in its first position. The site's browser test
(``tests/test_site.py``) fails on any console error, so it keeps this honest.

It also writes numbers in E notation in the prose (``1.520e+07``, as a glued
value formatted with ``:.3e`` comes out) as a reader expects them,
``1.520×10⁷`` (:func:`mechrepro.book.render.times_ten`); code, literals, maths and raw HTML are left
alone.
"""

from __future__ import annotations

import re

from .evidence import GLOSSARY, term_anchor
from .render import times_ten

__all__ = ["dedupe_scripts", "link_terms", "setup", "times_ten_in_prose"]

GLOSSARY_DOC = "book/glossary"


#: terms that are also plain words: where they are not the term (an exhaust passage, shares of a gain)
_NOT_BEFORE = {"passage": r"(?<!exhaust )(?<!intake )(?<!flow )(?<!air )"}
_ONLY_AFTER = {"share": r"(?= of (?:the|its|a) (?:plausible )?box| of the samples)"}


def link_terms(app, doctree, docname) -> None:
    """Link the first use of each glossary term on a page to its definition (the definition as its title).

    A handler of Sphinx's ``doctree-resolved`` event. Titles, code, literals, maths, raw HTML and existing links
    are left alone; the glossary page itself is not linked.

    Parameters
    ----------
    app : sphinx.application.Sphinx or None
        The application (its builder gives the relative URI; None: ``glossary.html``).
    doctree : docutils.nodes.document
        The page, changed in place.
    docname : str
        The page's name.

    Examples
    --------
    >>> from docutils import nodes
    >>> doc = nodes.paragraph("", "", nodes.Text("Its share of the plausible box is 0.8; the share again."))
    >>> link_terms(None, doc, "notebooks/01")
    >>> [n.astext() for n in doc.findall(nodes.reference)]
    ['share', 'plausible box']
    """
    from docutils import nodes

    if docname == GLOSSARY_DOC:
        return
    uri = app.builder.get_relative_uri(docname, GLOSSARY_DOC) if app is not None else "glossary.html"
    skip = (nodes.literal, nodes.literal_block, nodes.raw, nodes.math, nodes.math_block, nodes.comment,
            nodes.FixedTextElement, nodes.reference, nodes.title, nodes.term, nodes.caption)
    todo = sorted(GLOSSARY, key=len, reverse=True)  # "robust disagreement" before shorter terms
    patterns = {t: re.compile(rf"(?<![\w-]){_NOT_BEFORE.get(t, '')}{re.escape(t)}s?(?![\w-]){_ONLY_AFTER.get(t, '')}",
                              0 if t.isupper() else re.IGNORECASE) for t in todo}
    for text in list(doctree.findall(nodes.Text)):
        if not todo:
            break
        parent = text.parent
        if parent is None or isinstance(parent, skip) or any(isinstance(a, skip) for a in _ancestors(parent)):
            continue
        source = str(text)
        hits = [(m.start(), m.end(), t) for t in todo if (m := patterns[t].search(source))]
        if not hits:
            continue
        pieces, at = [], 0
        for start, end, term in sorted(hits):
            if start < at:
                continue
            pieces.append(nodes.Text(source[at:start]))
            ref = nodes.reference("", source[start:end], refuri=f"{uri}#{term_anchor(term)}",
                                  reftitle=GLOSSARY[term], classes=["mr-term"])
            pieces.append(ref)
            at = end
            todo.remove(term)
        pieces.append(nodes.Text(source[at:]))
        index = parent.index(text)
        parent.remove(text)
        for piece in pieces:
            if str(piece) or isinstance(piece, nodes.reference):
                parent.insert(index, piece)
                index += 1


def times_ten_in_prose(app, doctree, docname) -> None:
    """Apply :func:`~mechrepro.book.render.times_ten` to a resolved page, outside code, literals, maths and raw HTML.

    A handler of Sphinx's ``doctree-resolved`` event.

    Parameters
    ----------
    app : sphinx.application.Sphinx or None
        The application (unused).
    doctree : docutils.nodes.document
        The page; its text nodes are replaced in place.
    docname : str
        The page's name (unused).

    Examples
    --------
    >>> from docutils import nodes
    >>> doc = nodes.paragraph("", "", nodes.Text("K_H = 1.5e+07 N/m, "), nodes.literal("", "x = 1e4"))
    >>> times_ten_in_prose(None, doc, "page")
    >>> doc.astext()
    'K_H = 1.5×10⁷ N/m, x = 1e4'
    """
    from docutils import nodes

    skip = (nodes.literal, nodes.literal_block, nodes.raw, nodes.math, nodes.math_block, nodes.comment,
            nodes.FixedTextElement)
    for text in list(doctree.findall(nodes.Text)):
        parent = text.parent
        if parent is None or isinstance(parent, skip) or any(isinstance(a, skip) for a in _ancestors(parent)):
            continue
        new = times_ten(str(text))
        if new != str(text):
            parent.replace(text, nodes.Text(new))


def _ancestors(node):
    while node.parent is not None:
        node = node.parent
        yield node


def _key(script) -> tuple:
    # an inline script is registered with filename None by one extension and '' by another
    filename = str(getattr(script, "filename", script) or "")
    attributes = tuple(sorted((k, str(v)) for k, v in getattr(script, "attributes", {}).items()))
    return filename, attributes


def dedupe_scripts(app, pagename, templatename, context, doctree) -> None:
    """Keep the first of identical script entries of a page.

    A handler of Sphinx's ``html-page-context`` event: it edits ``context["script_files"]`` in place.

    Parameters
    ----------
    app : sphinx.application.Sphinx or None
        The application (unused).
    pagename : str
        The page's name (unused).
    templatename : str
        The page's template (unused).
    context : dict
        The page's template context; its ``script_files`` list is deduplicated in place.
    doctree : docutils.nodes.document or None
        The page's doctree (unused).

    Examples
    --------
    >>> from types import SimpleNamespace as Script
    >>> context = {"script_files": [Script(filename="a.js", attributes={}), Script(filename=None, attributes={}),
    ...                             Script(filename="a.js", attributes={}), Script(filename="", attributes={})]}
    >>> dedupe_scripts(None, "index", "page.html", context, None)
    >>> [s.filename for s in context["script_files"]]
    ['a.js', None]
    """
    scripts = context.get("script_files")
    if not scripts:
        return
    seen, unique = set(), []
    for script in scripts:
        key = _key(script)
        if key not in seen:
            seen.add(key)
            unique.append(script)
    scripts[:] = unique


def setup(app):
    """Register the extension with Sphinx (its entry point).

    Parameters
    ----------
    app : sphinx.application.Sphinx
        The application; :func:`dedupe_scripts` is connected to its ``html-page-context`` event and
        :func:`times_ten_in_prose` to its ``doctree-resolved`` event.

    Returns
    -------
    dict
        The extension's metadata: safe for parallel reading and writing.
    """
    app.connect("html-page-context", dedupe_scripts, priority=900)
    app.connect("doctree-resolved", times_ten_in_prose)
    app.connect("doctree-resolved", link_terms)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
