"""How claims look on the page: the claims table, the verdict box, numbers in the printed notation.

Everything here turns claim records (the dicts of the JSON report, see
:meth:`mechrepro.book.claims.Claim.to_dict`) into HTML or MyST for the site;
nothing computes or judges a claim.

* :func:`claims_table_html`: the compact claims table of a paper (id,
  quantity, printed, ours, status, basis), status as a coloured badge, the
  note, tolerance, source and any robustness record one click away (a
  ``<details>`` element), filter buttons by evidence class (pure CSS), one
  anchor per row (:func:`claim_anchor`) that the verdict box and the
  scoreboard link to.
* :func:`verdict_html`: the verdict box: the counts in the split by evidence,
  then one line per finding (printed against ours, the note's first
  sentence), each linked to its row.
* :func:`format_like`: a recomputed value in the notation of the printed one.
"""

from __future__ import annotations

import html
import math
import re

from .evidence import (
    EVIDENCE,
    EVIDENCE_LABELS,
    GLOSSARY,
    evidence_class,
    evidence_counts,
    evidence_label,
    first_sentence,
    parse_printed,
    term_anchor,
)

__all__ = ["BADGE_COLOURS", "bottom_line", "box_phrase", "claim_anchor", "claims_table_html", "finding_comparison",
           "format_like", "glossary_link", "pretty_printed", "pretty_unit", "record_evidence", "share_text",
           "shown_value", "symbols_html", "times_ten", "verdict_html", "verdict_title"]

#: colours of the evidence classes (badges, scoreboard chart)
BADGE_COLOURS = {
    "reproduced": "#2e7d32",
    "calibration": "#5f8f62",
    "contradiction": "#b3261e",
    "disagreement": "#b26a00",
    "inconclusive": "#1f5fa8",
    "unavailable": "#6b6b6b",
    "FAILED": "#7b1fa2",
}
_SHORT = {
    "reproduced": "reproduced",
    "calibration": "calibration",
    "contradiction": "contradiction",
    "disagreement": "disagreement",
    "inconclusive": "inconclusive",
    "unavailable": "unavailable",
    "FAILED": "FAILED",
}


#: findings shown open in a verdict box; the others are one click away (contradictions and disagreements first)
FINDINGS_SHOWN = 3

_BASIS_SHORT = {"printed": "printed", "equations": "eqs.", "reconstruction": "recon."}


def record_evidence(rec: dict) -> str:
    """The evidence class of a claim record (its ``evidence`` field, or derived from status and basis).

    Parameters
    ----------
    rec : dict
        A claim record of the JSON report (``status``, and ``evidence``, ``basis``, ``note`` when present).

    Returns
    -------
    str
        A key of :data:`mechrepro.book.claims.EVIDENCE`.

    Raises
    ------
    ValueError
        For a record without ``evidence`` whose status is unknown.

    Examples
    --------
    >>> record_evidence({"status": "discrepancy", "basis": "reconstruction"}), record_evidence({"evidence": "FAILED"})
    ('disagreement', 'FAILED')
    """
    return rec.get("evidence") or evidence_class(rec["status"], rec.get("basis", "printed"))


def claim_anchor(paper: str, cid: str) -> str:
    """The HTML id of a claim's row: ``claim-<paper>-<id>`` with characters outside ``[A-Za-z0-9._-]`` as ``-``.

    Parameters
    ----------
    paper : str
        The paper's slug.
    cid : str
        The claim's id.

    Returns
    -------
    str
        The anchor (without ``#``).

    Examples
    --------
    >>> claim_anchor("01-demo", "table 2/row a")
    'claim-01-demo-table-2-row-a'
    >>> claim_anchor("05-spot-weld-gage-rr", "table6.operators.F")
    'claim-05-spot-weld-gage-rr-table6.operators.F'
    """
    return "claim-" + re.sub(r"[^A-Za-z0-9._-]", "-", f"{paper}-{cid}")


_SUP = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")
_FROM_SUP = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-")


_E_NUMBER = re.compile(r"(?<![\w.])(-?\d+(?:\.\d+)?)[eE]([+-]?)0*(\d+)(?![\w]|\.\d)")


#: a one-letter symbol with an ASCII subscript (K_Hn, A_u, L_C), then an optional power (A_u^2)
_SUBSCRIPT = re.compile(r"(?<![\w.])([A-Za-z])_(\{[^{}]+\}|[A-Za-z0-9]+)(?:\^(-?\d+))?(?![\w])")


#: a number to a power (2^4, 2^(4-1)): the power as a superscript
_POWER = re.compile(r"(?<![\w.])(\d+)\^\(?([-\d]+)\)?")


def symbols_html(text: str) -> str:
    """``text`` HTML-escaped, with the ASCII symbols of the notes typeset: ``K_Hn`` as K<sub>Hn</sub>.

    Only a single letter takes a subscript (identifiers such as ``peak_power`` are left alone), and a power
    after it a superscript.

    Parameters
    ----------
    text : str
        Prose with ASCII symbols.

    Returns
    -------
    str
        HTML.

    Examples
    --------
    >>> symbols_html("K_H = K_Hn; -K_c0 K_eq/A_u^2 < 1, not peak_power")
    'K<sub>H</sub> = K<sub>Hn</sub>; -K<sub>c0</sub> K<sub>eq</sub>/A<sub>u</sub><sup>2</sup> &lt; 1, not peak_power'
    >>> symbols_html("a 2^4 cube, a 2^(4-1) fraction")
    'a 2<sup>4</sup> cube, a 2<sup>4-1</sup> fraction'
    """
    def sub(m: re.Match) -> str:
        power = f"<sup>{m.group(3)}</sup>" if m.group(3) else ""
        return f"{m.group(1)}<sub>{m.group(2).strip('{}')}</sub>{power}"

    return _POWER.sub(r"\1<sup>\2</sup>", _SUBSCRIPT.sub(sub, html.escape(text)))


def times_ten(text: str) -> str:
    """``text`` with each number in E notation written as a power of ten.

    Parameters
    ----------
    text : str
        Prose.

    Returns
    -------
    str
        The same text, ``1.520e+07`` as ``1.520×10⁷`` and ``2.5e-4`` as ``2.5×10⁻⁴``; a mantissa of exactly 1
        written ``1e4`` becomes ``10⁴``; words such as ``e5`` or ``x1e5y`` are left alone.

    Examples
    --------
    >>> times_ten("K_H = 1.520e+07 N/m, Kp = 2.729e-04 V/N, up to 1e4 rad/s")
    'K_H = 1.520×10⁷ N/m, Kp = 2.729×10⁻⁴ V/N, up to 10⁴ rad/s'
    >>> times_ten("a 3e0 gain, item e5, version 1.2")
    'a 3×10⁰ gain, item e5, version 1.2'
    >>> times_ten("not K_eq = 2.0e6. Next")  # a sentence's full stop ends the number
    'not K_eq = 2.0×10⁶. Next'
    """
    def power(m: re.Match) -> str:
        mantissa, sign, exponent = m.group(1), m.group(2), m.group(3)
        sup = ((sign if sign == "-" else "") + exponent).translate(_SUP)
        return f"10{sup}" if mantissa == "1" else f"{mantissa}×10{sup}"

    return _E_NUMBER.sub(power, text)


def format_like(published: str, value) -> str:
    """``value`` written in the notation of the printed text, one digit finer than printed.

    A bool prints as ``true``/``false``, a category as itself, a missing value as an en dash.

    Parameters
    ----------
    published : str
        The printed text whose notation (decimals, exponent style) is followed.
    value : float, bool, str or None
        The recomputed value.

    Returns
    -------
    str
        The value as text (``.4g`` when the printed text is not a number).

    Examples
    --------
    >>> format_like("12.34", 12.34437), format_like("7.19×10^6", 7185123.0), format_like("8.63e-13", 8.6376e-13)
    ('12.344', '7.185×10⁶', '8.638e-13')
    >>> format_like("100", 99.96), format_like("true", False), format_like("1.5", None), format_like("206000", 114e3)
    ('100.0', 'false', '–', '114000')
    """
    if value is None or value == "":
        return "–"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        try:
            value = float(value)
        except ValueError:
            return value
    x = float(value)
    if not math.isfinite(x):
        return "–"
    try:
        parse_printed(published)
    except (ValueError, TypeError):
        return f"{x:.4g}"
    text = published.strip()
    m = re.search(r"(?:[eE]|×\s*10\s*\^?|x\s*10\s*\^?|·\s*10\s*\^?)\s*([-+−⁻]?[\d⁰¹²³⁴⁵⁶⁷⁸⁹]+)\s*$", text)
    mantissa_text = text[: m.start()] if m else text
    decimals = len(mantissa_text.split(".")[1]) if "." in mantissa_text else 0
    if m:
        exp = int(m.group(1).translate(_FROM_SUP).replace("−", "-"))
        body = f"{x / 10 ** exp:.{decimals + 1}f}"
        if text[m.start()] in "eE":
            return f"{body}e{exp}"
        return f"{body}×10{str(exp).translate(_SUP)}"
    if decimals == 0 and mantissa_text.rstrip().endswith("000"):  # 206000: its zeros place digits, no decimal
        return f"{x:.0f}"
    return f"{x:.{decimals + 1}f}"


def pretty_printed(published: str) -> str:
    """The printed text with a caret exponent written as superscripts (``7.19×10^6`` -> ``7.19×10⁶``).

    Parameters
    ----------
    published : str
        The number as printed in ``claims.csv``.

    Returns
    -------
    str
        The same text, any ``×10^n`` written ``×10ⁿ``.

    Examples
    --------
    >>> pretty_printed("9.41×10^-5"), pretty_printed("12.34")
    ('9.41×10⁻⁵', '12.34')
    """
    return re.sub(r"(×\s*10)\s*\^\s*([-+−]?\d+)", lambda m: m.group(1) + m.group(2).replace("−", "-").replace(
        "+", "").translate(_SUP), published)


def _robustness_text(rob: dict) -> str:
    parts = []
    for name, (lo, hi, why) in rob.get("inputs", {}).items():
        parts.append(f"<code>{html.escape(name)}</code> ∈ [{lo:g}, {hi:g}] ({html.escape(str(why))})")
    for name, (options, why) in rob.get("readings", {}).items():
        opts = ", ".join(html.escape(str(o)) for o in options)
        parts.append(f"<code>{html.escape(name)}</code> ∈ {{{opts}}} ({html.escape(str(why))})")
    found = []
    if rob.get("share") is not None:
        found.append(f"reproduced {box_phrase(rob['share'])}")
    if rob.get("search"):
        found.append(f"targeted search: {html.escape(str(rob['search'].get('method', '')))}, "
                     f"{rob['search'].get('points', 0)} points")
    if "range" in rob:
        lo, hi = rob["range"]
        found.append(f"range [{lo:.4g}, {hi:.4g}] over every reading")
        if "reading_range" in rob:
            lo, hi = rob["reading_range"]
            found.append(f"[{lo:.4g}, {hi:.4g}] in the reading that decides")
    if "fraction" in rob and rob.get("share") is None:
        found.append(f"holds in {100 * rob['fraction']:.0f} % of the samples")
    if rob.get("flips_at"):
        flips = ", ".join(f"{k} = {v:.4g}" if v is not None else f"{k}: no flip in range"
                          for k, v in rob["flips_at"].items())
        found.append(f"flips at {flips}")
    if "outcomes" in rob:
        found.append("outcomes " + ", ".join(html.escape(str(o)) for o in rob["outcomes"]))
    if rob.get("sensitivity"):
        top = max(rob["sensitivity"].items(), key=lambda kv: kv[1])
        found.append(f"decided mostly by <code>{html.escape(top[0])}</code> (Sobol S<sub>T</sub> = {top[1]:.2f})")
    return (f"Swept over {rob.get('samples', 0)} samples: " + "; ".join(parts) + ". Found: " + "; ".join(found) + ".")


def _badge(evidence: str) -> str:
    colour = BADGE_COLOURS.get(evidence, "#444")
    what = html.escape(EVIDENCE_LABELS.get(evidence, evidence))
    return (f'<span class="mr-badge" style="background:{colour}" title="{what}">'
            f"{html.escape(_SHORT.get(evidence, evidence))}</span>")


def claims_table_html(records: list[dict], paper: str) -> str:
    """The claims table of one paper as a self-contained HTML fragment (styles from the site's CSS).

    Parameters
    ----------
    records : list of dict
        The claims report (``Claims.records()``).
    paper : str
        The paper's slug (for the row anchors and the filter ids).

    Returns
    -------
    str
        The HTML: filter buttons by evidence class, a legend, and the table with one anchored row per claim.

    Raises
    ------
    ValueError
        For a record of unknown status.
    """
    counts = dict.fromkeys(EVIDENCE, 0)
    for rec in records:
        counts[record_evidence(rec)] = counts.get(record_evidence(rec), 0) + 1
    key = re.sub(r"[^A-Za-z0-9]", "", paper)
    filters = [("all", f"all {len(records)}")] + [(k, f"{_SHORT[k]} {counts[k]}") for k in EVIDENCE if counts[k]]
    out = [f'<div class="mr-claims" id="mr-claims-{key}">']
    for n, (k, label) in enumerate(filters):
        checked = " checked" if n == 0 else ""
        out.append(f'<input type="radio" class="mr-filter" name="mr-f-{key}" id="mr-f-{key}-{k}" value="{k}"{checked}>'
                   f'<label for="mr-f-{key}-{k}" class="mr-filter-label">{html.escape(label)}</label>')
    out.append('<p class="mr-legend">' + html.escape(
               f"Contradiction: {GLOSSARY['contradiction']} Robust disagreement: {GLOSSARY['robust disagreement']} "
               f"Inconclusive: {GLOSSARY['inconclusive']} ") +
               "The share under a status is the fraction of the plausible box that reproduces the claim. Click a "
               "quantity for the note, the tolerance and the sweep.</p>")
    out.append(f'<details class="mr-claims-all"><summary>The claims table: all {len(records)} claims, each with '
               "its note, tolerance and sweep (filters above; a link to a claim opens it)</summary>")
    out.append('<div class="mr-table-wrap"><table class="mr-claims-table"><colgroup><col style="width:16%">'
               '<col style="width:32%"><col style="width:13%"><col style="width:14%"><col style="width:16%">'
               '<col style="width:9%"></colgroup>')
    out.append("<thead><tr><th>id</th><th>quantity</th><th>printed</th><th>ours</th>"
               "<th>status</th><th>basis</th></tr></thead><tbody>")
    for rec in records:
        ev = record_evidence(rec)
        unit = rec.get("unit", "")
        unit_txt = f" {html.escape(pretty_unit(unit))}" if unit and unit not in ("-", "") else ""
        details = [f"<p>{html.escape(rec.get('note') or 'No note.')}</p>",
                   f"<p class='mr-meta'>Source: {html.escape(rec.get('source', ''))}; tolerance: "
                   f"{html.escape(str(rec.get('tolerance') or 'printed precision'))}"
                   + (f"; reading of its passage: {html.escape(str(rec['reading']))}" if rec.get("reading") else "")
                   + (f"; passage: {html.escape(rec['passage'])}" if rec.get("passage") else "")
                   + (f"; repeats the evidence of {html.escape(rec['same_as'])}" if rec.get("same_as") else "")
                   + "</p>"]
        if rec.get("reason"):
            details.append(f"<p class='mr-meta'><strong>{html.escape(rec['reason'])}</strong></p>")
        if rec.get("robustness"):
            details.append(f"<p class='mr-meta'>{_robustness_text(rec['robustness'])}</p>")
        value = shown_value(rec)
        ours = format_like(rec["published"], value) + (unit_txt if value is not None and value != "" else "")
        share = (f"<br><span class='mr-share'>{share_text(rec['share'])} of box</span>"
                 if rec.get("share") is not None else "")
        rob = rec.get("robustness") or {}
        box = ""
        if "range" in rob and not rec.get("calibration") and not _is_predicate(rec):  # the box, not one point
            lo, hi = (format_like(rec["published"], v) for v in rob.get("reading_range", rob["range"]))
            box = f"<br>(box: {html.escape(lo)} to {html.escape(hi)})"
        out.append(
            f'<tr id="{claim_anchor(paper, rec["id"])}" class="mr-row mr-ev-{ev}">'
            f'<td class="mr-id" data-label="id"><a href="#{claim_anchor(paper, rec["id"])}">'
            f'{html.escape(rec["id"]).replace(".", ".<wbr>")}</a></td>'
            f'<td class="mr-q" data-label="quantity"><details><summary>{symbols_html(rec["quantity"])}'
            f'</summary>{"".join(details)}</details></td>'
            f'<td class="mr-num" data-label="printed">{html.escape(pretty_printed(rec["published"]))}{unit_txt}</td>'
            f'<td class="mr-num" data-label="ours">{html.escape(ours)}{box}</td>'
            f'<td data-label="status">{_badge(ev)}{share}</td>'
            f"<td class='mr-basis' data-label='basis'>{_BASIS_SHORT.get(rec.get('basis', ''), '')}</td></tr>"
        )
    out.append("</tbody></table></div></details></div>")
    return "".join(out)


def share_text(share: float) -> str:
    """A share of the plausible box as a percentage: ``"87 %"``, ``"under 1 %"`` for a sliver (not ``0 %``).

    Parameters
    ----------
    share : float
        The share [-].

    Returns
    -------
    str

    Examples
    --------
    >>> share_text(0.874), share_text(0.0), share_text(1.0), share_text(0.004)
    ('87 %', '0 %', '100 %', 'under 1 %')
    """
    share = float(share)
    if 0 < share < 0.01:
        return "under 1 %"
    if 0.99 < share < 1:
        return "over 99 %"
    return f"{100 * share:.0f} %"


def shown_value(rec: dict):
    """The value a claim's "ours" column shows: the value of the reading that set its status.

    Parameters
    ----------
    rec : dict
        A claim record of the JSON report.

    Returns
    -------
    object
        ``rec["shown"]`` (the machinery's choice) when present, else the value under ``rec["reading"]``, else
        ``rec["reproduced"]``.

    Examples
    --------
    >>> shown_value({"reproduced": 1.37, "readings": {"a": 1.37, "b": 1.52}, "reading": "b"})
    1.52
    >>> shown_value({"reproduced": 2.0})
    2.0
    """
    if "shown" in rec:
        return rec["shown"]
    readings, reading = rec.get("readings") or {}, rec.get("reading")
    return readings[reading] if reading and reading in readings else rec.get("reproduced")


def verdict_title(records: list[dict]) -> str:
    """The verdict box's title: reproduced of checkable claims (calibration targets and repeats apart).

    Parameters
    ----------
    records : list of dict
        The claims report.

    Returns
    -------
    str

    Examples
    --------
    >>> verdict_title([{"status": "reproduced"}, {"status": "unavailable"}])
    'Verdict: 1 of 1 checkable claim reproduced (2 claims: 1 checkable, 1 unavailable)'
    """
    ev = evidence_counts(records)
    counted = sum(1 for r in records if not r.get("same_as"))
    checkable = counted - ev["unavailable"] - ev["calibration"]
    parts = [f"{checkable} checkable"] + [f"{ev[k]} {evidence_label(k, ev[k])}" for k in ("calibration", "unavailable")
                                          if ev[k]]
    repeats = len(records) - counted
    again = (f"; {repeats} further table row{'s' if repeats > 1 else ''} repeat{'' if repeats > 1 else 's'} a "
             "claim and count with it") if repeats else ""
    noun = "claim" if checkable == 1 else "claims"
    whole = ((f"all {counted} claims checkable" if counted > 1 else "1 claim") if len(parts) == 1 else
             f"{counted} claim{'' if counted == 1 else 's'}: {', '.join(parts)}")
    return f"Verdict: {ev['reproduced']} of {checkable} checkable {noun} reproduced ({whole}{again})"


_TERM_OF = {"robust disagreement": "robust disagreement", "contradiction": "contradiction",
            "calibration target": "calibration target", "inconclusive": "inconclusive", "unavailable": "unavailable",
            "reproduced": "reproduced", "FAILED": "FAILED"}


def glossary_link(text: str, page: str = "../book/glossary.html") -> str:
    """``text`` (HTML-escaped) linked to the glossary entry of the term it starts with, definition as its title.

    For raw HTML on the paper pages (``notebooks/*.html``); text that starts with no term is only escaped.

    Parameters
    ----------
    text : str
        The words shown.
    page : str
        The glossary's URL relative to the page.

    Returns
    -------
    str
        HTML.

    Examples
    --------
    >>> glossary_link("contradictions in the paper's own numbers")[:65]
    '<a class="mr-term" href="../book/glossary.html#term-contradiction'
    >>> glossary_link("odd words")
    'odd words'
    """
    for word, term in _TERM_OF.items():
        if text.lower().startswith(word.lower()):
            return (f'<a class="mr-term" href="{page}#{term_anchor(term)}" title="{html.escape(GLOSSARY[term])}">'
                    f"{html.escape(text)}</a>")
    return html.escape(text)


def pretty_unit(unit: str) -> str:
    """A unit with its powers as superscripts: ``m^3/(s V)`` -> ``m³/(s V)``.

    Parameters
    ----------
    unit : str
        The unit as written in ``claims.csv``.

    Returns
    -------
    str

    Examples
    --------
    >>> pretty_unit("m^3/(s V)"), pretty_unit("m^-1"), pretty_unit("kW")
    ('m³/(s V)', 'm⁻¹', 'kW')
    """
    return re.sub(r"\^\s*\(?(-?\d+)\)?", lambda m: m.group(1).translate(_SUP), unit or "")


def _unit_text(rec: dict) -> str:
    unit = rec.get("unit", "")
    return f" {pretty_unit(unit)}" if unit and unit not in ("-", "") else ""


def _is_predicate(rec: dict) -> bool:
    return str(rec.get("published", "")).strip().lower() in ("true", "false")


def _value_text(rec: dict, value) -> str:
    """A value in the printed notation with the claim's unit; a predicate as ``holds``/``does not hold``."""
    if _is_predicate(rec):
        return "holds" if value is True or str(value).lower() == "true" else (
            "–" if value is None else "does not hold")
    return f"{format_like(rec['published'], value)}{_unit_text(rec)}"


def _printed_text(rec: dict) -> str:
    """The printed value as printed, with the claim's unit; a predicate as ``holds``/``does not hold``."""
    if _is_predicate(rec):
        return _value_text(rec, rec["published"].strip().lower() == "true")
    return f"{pretty_printed(rec['published'])}{_unit_text(rec)}"


def box_phrase(share: float) -> str:
    """Where in the plausible box a claim is reproduced, in words.

    Parameters
    ----------
    share : float
        The share [-].

    Returns
    -------
    str

    Examples
    --------
    >>> box_phrase(0.0), box_phrase(1.0), box_phrase(0.31)
    ('at no sampled point of the plausible box', 'at every point of the plausible box', 'in 31 % of the plausible box')
    """
    if share == 0:
        return "at no sampled point of the plausible box"
    if share == 1:
        return "at every point of the plausible box"
    return f"in {share_text(share)} of the plausible box"


def finding_comparison(rec: dict) -> str:
    """The "printed X, ours Y" of a finding, in words; for an implausible calibration target, what the fit needed.

    Parameters
    ----------
    rec : dict
        A claim record of the JSON report.

    Returns
    -------
    str
        ``printed X unit, ours Y unit``; ``the paper: it holds; ours: it does not hold`` for a predicate; ``matched
        only with a fitted ... outside its plausible ...`` for a calibration target whose fit is implausible.
    """
    cal = rec.get("calibration")
    if cal and cal.get("fits") and cal.get("share") is not None and cal["share"] < 0.5:
        lo, hi = cal["fits"]
        return (f"matched only with a fitted {cal['quantity']} of {lo:.3g} to {hi:.3g} {cal['unit']}, outside its "
                f"plausible {cal['low']:g}-{cal['high']:g} {cal['unit']}")
    held = (rec.get("robustness") or {}).get("held") or {}
    fitted = " with the fitted constant" if rec.get("rests_on") and held else ""
    if _is_predicate(rec):
        out = f"the paper: it {_printed_text(rec)}; ours{fitted}: it {_value_text(rec, shown_value(rec))}"
        if fitted and "fraction" in held:
            out += f"; held inside its plausible range, it holds in {share_text(held['fraction'])} of the box"
        return out
    out = f"printed {_printed_text(rec)}, ours{fitted} {_value_text(rec, shown_value(rec))}"
    if fitted and "range" in held:  # the verdict rests on both boxes: show the one a reader may trust more
        lo, hi = (format_like(rec["published"], v) for v in held.get("reading_range", held["range"]))
        out += f"; held inside its plausible range, {lo} to {hi}{_unit_text(rec)}"
    return out


#: a finding that qualifies a conclusion without deciding it (``caveats`` of conclusions.csv), with its article
_A_FINDING = {"contradiction": "a contradiction", "disagreement": "a robust disagreement",
              "inconclusive": "an inconclusive row", "FAILED": "a FAILED row"}


def _conclusion_phrase(recs: list[dict]) -> str:
    """What became of one of a paper's main conclusions, from the records of the rows that state it."""
    checkable = [r for r in recs if r["status"] != "unavailable"]
    if not checkable:
        why = first_sentence(recs[0].get("note", "")) if recs else "its rows are missing"
        return f"cannot be checked here ({why.rstrip('.')})"
    classes = [record_evidence(r) for r in checkable]
    shares = [r["share"] for r in checkable if r.get("share") is not None]
    if "contradiction" in classes:
        return "contradicted by the paper's own numbers"
    if "disagreement" in classes:
        return "not reproduced anywhere in the plausible box of our reconstruction"
    if "FAILED" in classes or "inconclusive" in classes:
        if not shares:
            return "inconclusive"
        low = min(shares)
        edge = ", though the computed values span the printed value" if low == 0 and any(
            (r.get("robustness") or {}).get("reachable") for r in checkable) else ""
        return f"inconclusive (reproduced {box_phrase(low)}{edge})"
    if "calibration" in classes and set(classes) == {"calibration"}:
        return "matched only because a model constant was fitted to it"
    part = " in part" if len(checkable) < len(recs) else ""
    bases = {r.get("basis", "printed") for r in checkable}
    if "reconstruction" in bases and shares:
        return f"stands{part} ({box_phrase(min(shares))}{'' if min(shares) == 1 else ' at least'})"
    if bases == {"printed"}:
        return f"stands{part}, on the paper's own printed numbers (compared, not recomputed)"
    return f"stands{part} (recomputed from its equations)"


def bottom_line(records: list[dict], conclusions: list[dict] | None = None) -> list[str]:
    """The three sentences a reader acts on: the main conclusions, the strongest finding, how sure the book is.

    Parameters
    ----------
    records : list of dict
        The claims report.
    conclusions : list of dict, optional
        ``data/<paper>/conclusions.csv``: ``conclusion`` (in words), ``claims`` (the ids that state it,
        separated by ``;``) and, optionally, ``caveats`` (ids of findings that qualify it without deciding it).

    Returns
    -------
    list of str
        Three sentences of plain text (HTML-escaped by the caller); the first is left out without conclusions.

    Examples
    --------
    >>> recs = [{"id": "a", "status": "reproduced", "basis": "printed", "published": "2", "quantity": "q"},
    ...         {"id": "b", "status": "discrepancy", "basis": "printed", "published": "3", "reproduced": 4.0,
    ...          "quantity": "the sum", "source": "Table 1", "note": "Table 1 adds up to 4. More."}]
    >>> s = bottom_line(recs, [{"conclusion": "it works", "claims": "a"}])
    >>> s[0]
    "Main conclusions: it works: stands, on the paper's own printed numbers (compared, not recomputed)."
    >>> s[1]
    'Strongest finding: the sum (Table 1): printed 3, ours 4.0; Table 1 adds up to 4.'
    """
    by_id = {r["id"]: r for r in records}
    out = []
    if conclusions:
        parts = []
        for c in conclusions:
            ids = [i.strip() for i in str(c.get("claims", "")).split(";") if i.strip()]
            recs = [by_id[by_id[i].get("same_as") or i] if by_id[i].get("same_as") in by_id else by_id[i]
                    for i in ids if i in by_id]
            caveats = [by_id[i.strip()] for i in str(c.get("caveats") or "").split(";") if i.strip() in by_id]
            but = "".join(f", qualified by {_A_FINDING[record_evidence(r)]}: {r['quantity']} ({r.get('source', '')})"
                          for r in caveats if record_evidence(r) in _A_FINDING)
            parts.append(f"{c['conclusion']}: {_conclusion_phrase(recs)}{but}")
        out.append("Main conclusions: " + "; ".join(parts) + ".")
    counted = [r for r in records if not r.get("same_as")]
    rank = {("contradiction", "printed"): 0, ("contradiction", "equations"): 1, ("disagreement", "reconstruction"): 2}
    strongest = sorted((r for r in counted if (record_evidence(r), r.get("basis", "printed")) in rank),
                       key=lambda r: rank[(record_evidence(r), r.get("basis", "printed"))])
    if strongest:
        r = strongest[0]
        kind = "" if record_evidence(r) == "contradiction" else " (our reconstruction, robustly)"
        why = "" if r.get("calibration") else f"; {first_sentence(r.get('note', ''))}"
        out.append(f"Strongest finding{kind}: {r['quantity']} ({r.get('source', '')}): {finding_comparison(r)}{why}")
    else:
        out.append("Strongest finding: none of the paper's numbers contradicts another, and our reconstruction "
                   "disagrees robustly with none.")
    ev = evidence_counts(records)
    checkable = [r for r in counted if r["status"] != "unavailable" and record_evidence(r) != "calibration"]
    exact = sum(r.get("basis") in ("printed", "equations") for r in checkable)
    shares = sorted(r["share"] for r in checkable if r.get("share") is not None)
    n = len(checkable)
    sure = (f"How sure: of {n} checkable claim{'' if n == 1 else 's'}, {exact} rest{'s' if exact == 1 else ''} on "
            f"the paper's printed numbers or its equations alone and {n - exact} on a reconstruction of what it "
            "leaves out")
    if shares:
        median = shares[len(shares) // 2] if len(shares) % 2 else 0.5 * (shares[len(shares) // 2 - 1]
                                                                         + shares[len(shares) // 2])
        rows = "the one swept claim reproduces" if len(shares) == 1 else (
            f"of the {len(shares)} swept claims the median one reproduces")
        sure += f"; {rows} {box_phrase(median)}"
    implausible = [r["calibration"] for r in records if r.get("calibration") and
                   r["calibration"].get("share") is not None and r["calibration"]["share"] < 0.5]
    seen = set()
    for cal in implausible:
        if cal["name"] in seen:
            continue
        seen.add(cal["name"])
        where = "in none of the samples" if cal["share"] == 0 else f"in only {share_text(cal['share'])} of the samples"
        sure += (f"; the fitted {cal['quantity']} is plausible {where}, so the rows computed with it are also "
                 "judged with it inside that range")
    if ev["unavailable"]:
        noun = "claim cannot" if ev["unavailable"] == 1 else "claims cannot"
        sure += f"; {ev['unavailable']} {noun} be checked (their inputs are not published)"
    out.append(sure + ".")
    return out


def verdict_html(records: list[dict], paper: str, title: str, diagnoses_href: str | None = None,
                 conclusions: list[dict] | None = None) -> str:
    """The verdict box: the bottom line, the counts in the split by evidence, then one line per finding.

    A finding is a claim whose status is ``discrepancy``, ``inconclusive`` or ``FAILED``; its line reads
    "quantity (source): printed X, ours Y unit: <first sentence of the note>", wrapped, with the whole note
    behind a ``<details>``, and links to its row of the claims table.

    Parameters
    ----------
    records : list of dict
        The claims report (``Claims.records()``).
    paper : str
        The paper's slug (for the links to the rows).
    title : str
        The box's title.
    diagnoses_href : str, optional
        A link to the notebook's diagnoses, shown next to the findings.
    conclusions : list of dict, optional
        The paper's main conclusions (:func:`bottom_line`).

    Returns
    -------
    str
        The HTML of an admonition: ``tip`` without discrepancies, ``important`` with some, ``danger`` when a
        claim FAILED.

    Raises
    ------
    ValueError
        For a record of unknown status.

    Examples
    --------
    >>> box = verdict_html([{"id": "a", "status": "reproduced", "published": "1.5", "reproduced": 1.5}],
    ...                    "01-demo", "Verdict: 1 of 1")
    >>> box.startswith('<div class="admonition tip mr-verdict">'), "Findings" in box
    (True, False)
    """
    counts = evidence_counts(records)  # a row that repeats another's evidence is counted once, there
    kind = "danger" if counts["FAILED"] else ("tip" if counts["contradiction"] + counts["disagreement"] == 0
                                              else "important")
    chips = []
    for k in EVIDENCE:
        if counts[k] or k not in ("FAILED", "inconclusive", "calibration"):
            chips.append(f'<span class="mr-chip" style="border-color:{BADGE_COLOURS[k]}">'
                         f'<strong>{counts[k]}</strong> {glossary_link(evidence_label(k, counts[k], long=True))}'
                         "</span>")
    body = [f'<div class="admonition {kind} mr-verdict"><p class="admonition-title">{html.escape(title)}</p>']
    body += [f'<p class="mr-bottom-line">{symbols_html(s)}</p>' for s in bottom_line(records, conclusions)]
    body.append(f'<p class="mr-chips">{" ".join(chips)}</p>')
    findings = [r for r in records if r["status"] in ("discrepancy", "inconclusive", "FAILED")
                and not (r.get("same_as") and r["status"] != "FAILED")]
    order = {"FAILED": 0, "contradiction": 1, "disagreement": 2, "inconclusive": 3}
    findings.sort(key=lambda r: order.get(record_evidence(r), 9))
    if findings:
        link = f' (<a href="{html.escape(diagnoses_href)}">diagnoses</a>' if diagnoses_href else " ("
        link += (f'{"; " if diagnoses_href else ""}<a class="mr-findings-report" '
                 f'href="../book/findings/{html.escape(paper)}.html">findings report</a>)')
        body.append(f"<p class='mr-findings-head'>Findings{link}, each linked to its claims row:</p>")
        body.append('<ul class="mr-findings">')
        for n, r in enumerate(findings):
            if n == FINDINGS_SHOWN and len(findings) > FINDINGS_SHOWN + 1:
                body.append(f'</ul><details class="mr-more-findings"><summary>{len(findings) - n} more findings'
                            '</summary><ul class="mr-findings">')
            ev = record_evidence(r)
            why = f"FAILED: {r.get('reason', '')}" if ev == "FAILED" else first_sentence(r.get("note", ""))
            extra = ""
            rob = r.get("robustness") or {}
            # a calibration target's comparison names the fit and its plausible range (the verdict's basis)
            if "range" in rob and not r.get("calibration"):  # in the reading that decides, where readings split
                lo, hi = (format_like(r["published"], v) for v in rob.get("reading_range", rob["range"]))
                extra = f" (swept {lo} to {hi}{_unit_text(r)})"
            if r.get("share") is not None and not r.get("calibration"):
                extra += f", reproduced {box_phrase(r['share'])}"
                if r["share"] == 0 and rob.get("reachable"):  # why such a row is inconclusive, not a disagreement
                    extra += ", though the computed values span the printed value"
            head = f"{r['quantity']} ({r.get('source', '')}): {finding_comparison(r)}{extra}"
            note = " ".join(r.get("note", "").split())
            rest = note[len(why):].strip() if note.startswith(why) else note  # only what the line does not say
            more = (f"<details><summary>more</summary><p>{html.escape(rest)}</p></details>"
                    if rest and note != why.strip() else "")
            body.append(f'<li>{_badge(ev)} <a href="#{claim_anchor(paper, r["id"])}">{symbols_html(head)}</a>: '
                        f"{symbols_html(why)}{more}</li>")
        body.append("</ul></details>" if len(findings) > FINDINGS_SHOWN + 1 else "</ul>")
    body.append("</div>")
    return "".join(body)
