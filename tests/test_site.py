"""The built site in a real browser: headless Debian Chromium, offline.

Run after the book build (``make test`` does): serves ``_build/html`` on
localhost, opens every page at 1280 px and at 390 px, and asserts that each
loads, that every image loads, that the math is typeset by the bundled
MathJax, that the console shows no error, that no request goes to any host
but localhost (Chromium is started with every other host unresolvable, and
each request is checked), and what a reader needs (issue 17): no horizontal
page overflow; every claims table's status column visible without sideways
scrolling at 1280 px; no machine path, object repr or ``nan`` in the text; a
verdict box under 1.5 screens and a page under 30 screens at 1280 px; no
figure number that the paper does not have; every scoreboard link landing on
a claim row. Screenshots of every page at both widths go to
``_build/screenshots/``.
"""

import csv
import functools
import http.server
import re
import threading
from pathlib import Path
from urllib.parse import urlparse

import pytest

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
SHOTS = ROOT / "_build" / "screenshots"
CHROMIUM = Path("/usr/bin/chromium")
PAPER_SLUGS = sorted(p.stem for p in (ROOT / "notebooks").glob("*.ipynb"))
PAGES = ["index.html", "book/intro.html", "book/scoreboard.html", "book/glossary.html", "book/execution.html",
         "book/references.html", "book/cite.html", "book/architecture.html", "book/qft-toolbox.html",
         "book/changelog.html"] + [
    f"notebooks/{p}.html" for p in PAPER_SLUGS] + [f"book/findings/{p}.html" for p in PAPER_SLUGS]
WIDTHS = {"wide": 1280, "phone": 390}
SCREEN = 800  # px: the viewport height of a screen (1280 x 800)
with (ROOT / "book" / "papers.csv").open(encoding="utf-8") as _f:
    FIGURES = {row["slug"]: int(row["figures"]) for row in csv.DictReader(_f)}  # figures of each paper
LEAKS = [
    (re.compile(r"(?<![\w.])/(?:work|home|root|tmp|usr|opt|var)/[\w.-]+"), "an absolute filesystem path"),
    (re.compile(r"object at 0x[0-9a-f]+"), "an object repr"),
    (re.compile(r"<(?:TransferFunction|StateSpace)>|TransferFunction\(|sys\[\d+\]"), "a python-control repr"),
    (re.compile(r"(?<![\w-])(?:nan|NaN|-inf)(?![\w-])"), "a nan/-inf where a dash or word belongs"),
    (re.compile(r"\b(?:Claim|Robustness|Calibration)\((?:id=|inputs=|name=)"), "a raw object repr"),
    (re.compile(r"\d\.0{6}\b"), "a number printed with six trailing zeros"),
    (re.compile(r"(?<![\w.])1 (?:calibration targets|robust disagreements|contradictions|claims|findings|verdicts)\b"),
     "a plural after 1"),
]
SENTENCE_END = re.compile(r"(?<!\bSec)(?<!\bSecs)(?<!\bEq)(?<!\bEqs)(?<!\bFig)(?<!\bFigs)(?<!\bRef)(?<!\be\.g)"
                          r"(?<!\bi\.e)(?<=[.!?])\s+(?=[A-Z])")
#: a number in E notation in the reader's text (the pages write powers of ten)
E_NOTATION = re.compile(r"(?<![\w.])-?\d+(?:\.\d+)?e[+-]?\d+(?![\w]|\.\d)")
FILE_NAME = re.compile(r"^[\w./-]+\.(?:png|svg|jpe?g|gif)$|^_images/")

pytestmark = pytest.mark.browser

try:
    from playwright.sync_api import TimeoutError as PlaywrightTimeout
except ImportError:  # pragma: no cover - playwright is in environment.txt
    PlaywrightTimeout = TimeoutError


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def server():
    if not (HTML / "index.html").is_file():  # pragma: no cover - the build comes first
        pytest.fail(f"{HTML} is not built: run `python -m mechrepro.book` first")
    handler = functools.partial(_QuietHandler, directory=str(HTML))
    srv = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=srv.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{srv.server_address[1]}"
    srv.shutdown()


@pytest.fixture(scope="module")
def browser():
    if not CHROMIUM.is_file():
        pytest.fail(f"{CHROMIUM} is missing: `make test` installs Debian's chromium package")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=str(CHROMIUM), args=[
            "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
            "--disable-component-update", "--disable-sync", "--disable-default-apps",
            "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE 127.0.0.1",  # no other host can be reached
        ])
        yield b
        b.close()


@pytest.mark.parametrize("width", WIDTHS)
@pytest.mark.parametrize("page_path", PAGES)
def test_page_works_offline(server, browser, page_path, width):
    assert (HTML / page_path).is_file(), f"{page_path} was not built"
    px = WIDTHS[width]
    context = browser.new_context(viewport={"width": px, "height": SCREEN})
    page = context.new_page()
    foreign, errors, failed = [], [], []

    def route(r):
        host = urlparse(r.request.url).hostname
        if r.request.url.startswith(("data:", "blob:")) or host == "127.0.0.1":
            r.continue_()
        else:
            foreign.append(r.request.url)
            r.abort()

    page.route("**/*", route)
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.on("requestfailed", lambda r: failed.append(f"{r.url} ({r.failure})"))
    response = page.goto(f"{server}/{page_path}", wait_until="networkidle")
    assert response is not None and response.ok, f"{page_path}: HTTP {response and response.status}"
    # MathJax 3: wait until it has typeset the page (if the page loads it)
    page.evaluate("() => window.MathJax && MathJax.startup ? MathJax.startup.promise.then(() => true) : true")
    try:  # on a loaded machine (tests on every core) the typesetting can outlast the promise: wait for it, then check
        page.wait_for_function("() => Array.from(document.querySelectorAll('.math'))"
                               ".every(e => e.querySelector('mjx-container') !== null)", timeout=60_000)
    except PlaywrightTimeout:
        pass  # the assertion below names what was not typeset
    images = page.evaluate(
        "() => Array.from(document.images).map(i => [i.currentSrc || i.src, i.complete && i.naturalWidth > 0])")
    broken = [src for src, ok in images if not ok]
    maths = page.evaluate(
        "() => Array.from(document.querySelectorAll('.math')).map(e => e.querySelector('mjx-container') !== null)")
    title = page.title()
    # prose outside code cells: a glue role that failed to render shows up as literal "{glue"
    prose = page.evaluate("() => Array.from(document.querySelectorAll('article p, article li, figcaption'))"
                          ".map(e => e.innerText).join('\\n')")
    text = page.evaluate("() => document.querySelector('article') ? document.querySelector('article').innerText : ''")
    # the reader's text without the code cells' inputs (code may say np.nan; its output may not)
    prose_and_output = page.evaluate("""() => { const a = document.querySelector('article'); if (!a) return '';
        const c = a.cloneNode(true); c.querySelectorAll('.cell_input, .highlight').forEach(e => e.remove());
        document.body.appendChild(c); const t = c.innerText; c.remove(); return t; }""")
    overflow = page.evaluate("() => document.documentElement.scrollWidth - window.innerWidth")
    height = page.evaluate("() => document.documentElement.scrollHeight")
    verdict = page.evaluate("() => { const v = document.querySelector('.mr-verdict'); "
                            "return v ? v.getBoundingClientRect().height : 0; }")
    # the status column of every claims table inside its scroll container and the viewport, without scrolling
    hidden_status = page.evaluate("""() => Array.from(document.querySelectorAll('table.mr-claims-table')).map(t => {
        const th = t.querySelector('thead th:nth-child(5)'); const wrap = t.closest('.mr-table-wrap') || t;
        const r = th.getBoundingClientRect(), w = wrap.getBoundingClientRect();
        return r.right <= Math.min(w.right, window.innerWidth) + 1 && r.left >= w.left - 1; }).filter(ok => !ok).length""")
    numbered = page.evaluate("() => document.querySelectorAll('figcaption .caption-number').length")
    verdict_top = page.evaluate("() => { const v = document.querySelector('.mr-verdict'); "
                                "return v ? v.getBoundingClientRect().top + window.scrollY : null; }")
    cut_findings = page.evaluate("""() => Array.from(document.querySelectorAll('ul.mr-findings li')).filter(li =>
        getComputedStyle(li).whiteSpace === 'nowrap' || li.scrollWidth > li.clientWidth + 1).length""")
    # a cell's content inside the cell (a badge spilling over the next column overlaps it)
    overlapping = page.evaluate("""() => { let n = 0; document.querySelectorAll('table.mr-claims-table td').forEach(td => {
        const r = td.getBoundingClientRect(); if (r.width === 0) return;
        td.querySelectorAll('span, a, code').forEach(e => { const q = e.getBoundingClientRect();
            if (q.width > 0 && (q.right > r.right + 1 || q.left < r.left - 1)) n += 1; }); }); return n; }""")
    # every table fits its container, or the container scrolls it sideways
    unfit_tables = page.evaluate("""() => Array.from(document.querySelectorAll('article table')).filter(t => {
        let box = t.parentElement; const scrolls = e => ['auto', 'scroll'].includes(getComputedStyle(e).overflowX);
        for (let e = t; e && e.tagName !== 'ARTICLE'; e = e.parentElement) { if (scrolls(e)) return false; }
        return t.getBoundingClientRect().width > box.getBoundingClientRect().width + 1; }).length""")
    # every image is shown with its own aspect ratio (an inline height must not stretch it)
    stretched = page.evaluate("""() => Array.from(document.querySelectorAll('article img')).filter(i => {
        const r = i.getBoundingClientRect(); if (!i.naturalWidth || !r.width || !r.height) return false;
        return Math.abs((r.width / r.height) / (i.naturalWidth / i.naturalHeight) - 1) > 0.02; }).length""")
    # on a phone a figure keeps a legible width (its box scrolls sideways) instead of shrinking its text to 4 px
    shrunk = page.evaluate("""() => window.innerWidth >= 600 ? 0 : Array.from(document.querySelectorAll(
        'article figure img')).filter(i => i.naturalWidth >= 1000 && i.getBoundingClientRect().width < 540).length""")
    # the scoreboard's table fits its box at 1280 px without scrolling (every column seen at once)
    scoreboard_cut = page.evaluate("""() => { const t = document.querySelector('table.mr-scoreboard-table');
        if (!t || window.innerWidth < 1000) return 0;
        return t.scrollWidth - t.parentElement.clientWidth; }""")
    alts = page.evaluate("() => Array.from(document.querySelectorAll('article img')).map(i => i.getAttribute('alt') || '')")
    archive = page.evaluate("() => { const a = document.querySelector('a.mr-archive'); return a ? a.href : null; }")
    cells = page.evaluate("() => Array.from(document.querySelectorAll('article td, article th')).map(e => e.innerText)"
                          ".join('\\n')")
    captions = page.evaluate("() => Array.from(document.querySelectorAll('figcaption')).map(e => e.innerText)")
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SHOTS / (page_path.replace("/", "__").removesuffix(".html") + f".{px}.png")),
                    full_page=True)
    context.close()
    assert not foreign, f"{page_path}: requests to other hosts: {foreign}"
    assert not failed, f"{page_path}: failed requests: {failed}"
    assert not errors, f"{page_path}: console errors: {errors}"
    assert not broken, f"{page_path}: images that did not load: {broken}"
    assert all(maths), f"{page_path}: {maths.count(False)} of {len(maths)} math elements not typeset"
    at = prose.find("{glue")
    assert at < 0, f"{page_path}: a glued value was not substituted: {prose[max(at - 60, 0):at + 100]!r}"
    assert "reproduced" in title, f"{page_path}: unexpected title {title!r}"
    assert overflow <= 1, f"{page_path} at {px} px: the page scrolls sideways by {overflow} px"
    for pattern, what in LEAKS:
        hit = pattern.search(text if "path" in what else prose_and_output)
        where = text if "path" in what else prose_and_output
        assert hit is None, f"{page_path}: {what} in the text: {where[max(hit.start() - 60, 0):hit.end() + 40]!r}"
    assert archive, f"{page_path}: no link to the source archive"
    bad_alt = [a for a in alts if not a.strip() or FILE_NAME.match(a.strip())]
    assert not bad_alt, f"{page_path}: images whose alt text is empty or a file name: {bad_alt[:3]}"
    assert cut_findings == 0, f"{page_path} at {px} px: {cut_findings} finding lines are cut"
    assert overlapping == 0, f"{page_path} at {px} px: {overlapping} claims-table cells spill into the next"
    assert unfit_tables == 0, f"{page_path} at {px} px: {unfit_tables} tables neither fit nor scroll in their box"
    assert shrunk == 0, f"{page_path} at {px} px: {shrunk} figures shrunk below a legible width"
    assert stretched == 0, f"{page_path} at {px} px: {stretched} images shown out of their aspect ratio"
    assert scoreboard_cut <= 1, f"{page_path} at {px} px: the scoreboard table is {scoreboard_cut} px wider than its box"
    hit = E_NOTATION.search(prose + "\n" + cells)
    assert hit is None, f"{page_path}: a number in E notation beside powers of ten: {hit and hit.group(0)!r}"
    # sentences: a full stop before a capital, not after an abbreviation of the papers (Sec., Eq., Fig., ...)
    sentences = [x.strip() for x in SENTENCE_END.split(prose) if len(x.strip()) >= 40]
    repeated = {x for x in sentences if sentences.count(x) > 3 and page_path != "book/references.html"}
    assert not repeated, f"{page_path}: a sentence repeated more than 3 times: {sorted(repeated)[0][:80]!r}"
    if page_path.startswith("notebooks/"):
        assert images, f"{page_path}: a paper's page shows its figures"
        slug = Path(page_path).stem
        assert numbered == 0, f"{page_path}: the book numbers its figures (numfig), clashing with the paper's numbers"
        for cap in captions:
            for n in re.findall(r"\bFigs?\.\s*(\d+)(?:\s*(?:,|and|-|–)\s*(\d+))*", cap):
                for k in filter(None, n):
                    assert 1 <= int(k) <= FIGURES[slug], (
                        f"{page_path}: caption names Fig. {k}, the paper has {FIGURES[slug]} figures: {cap[:80]!r}")
        if px == WIDTHS["wide"]:
            assert hidden_status == 0, f"{page_path}: {hidden_status} claims table(s) hide the status column"
            assert 0 < verdict < 1.5 * SCREEN, f"{page_path}: the verdict box is {verdict:.0f} px high"
            assert verdict_top is not None and verdict_top < SCREEN, (
                f"{page_path}: the verdict starts at {verdict_top} px, below the first screen")
            assert height <= 30 * SCREEN, f"{page_path}: {height / SCREEN:.1f} screens long (at most 30)"


def test_every_scoreboard_link_lands_on_a_claim_row(server, browser):
    context = browser.new_context(viewport={"width": 1280, "height": SCREEN})
    page = context.new_page()
    page.goto(f"{server}/book/scoreboard.html", wait_until="networkidle")
    hrefs = page.evaluate("() => Array.from(document.querySelectorAll('a.mr-claim-link')).map(a => a.href)")
    assert hrefs, "the scoreboard links no finding"
    by_page = {}
    for href in hrefs:
        url, _, anchor = href.partition("#")
        by_page.setdefault(url, []).append(anchor)
    missing = []
    for url, anchors in by_page.items():
        page.goto(url, wait_until="domcontentloaded")
        found = page.evaluate("(ids) => ids.map(id => { const e = document.getElementById(id); "
                              "return e !== null && e.tagName === 'TR'; })", anchors)
        missing += [f"{url}#{a}" for a, ok in zip(anchors, found, strict=True) if not ok]
    context.close()
    assert not missing, f"scoreboard links that do not land on a claim row: {missing[:5]}"


def test_a_tapped_term_shows_its_definition_on_a_phone(server, browser):
    """A phone has no hover: the first tap on a glossary term shows its definition on the screen."""
    context = browser.new_context(viewport={"width": 390, "height": 844}, is_mobile=True, has_touch=True)
    page = context.new_page()
    page.goto(f"{server}/notebooks/{PAPER_SLUGS[0]}.html", wait_until="networkidle")
    term = page.locator("a.mr-term:visible").first
    definition = term.get_attribute("title")
    assert definition, "the first glossary term of the page has no definition"
    url = page.url
    term.tap()
    box = page.locator(".mr-term-box")
    box.wait_for(state="visible", timeout=5000)
    assert page.url == url, "the first tap left the page instead of showing the definition"
    assert box.locator("p").inner_text() == definition
    rect = box.bounding_box()
    assert rect["x"] >= 0 and rect["x"] + rect["width"] <= 390 and rect["y"] + rect["height"] <= 844, rect
    assert "glossary.html#term-" in box.locator("a").get_attribute("href")
    page.locator("main h1:visible").first.tap()
    assert box.count() == 0, "a tap elsewhere does not close the definition"
    context.close()


def test_the_archive_holds_what_a_rerun_needs():
    import tarfile

    with tarfile.open(HTML / "_static" / "mechrepro-source.tar.gz") as tar:
        names = set(tar.getnames())
    for needed in ("mechrepro/Makefile", "mechrepro/environment.txt", "mechrepro/pyproject.toml",
                   "mechrepro/lib/mechrepro/__init__.py", *(f"mechrepro/notebooks/{p}.ipynb" for p in PAPER_SLUGS),
                   *(f"mechrepro/data/{p}/claims.csv" for p in PAPER_SLUGS)):
        assert needed in names, f"the source archive lacks {needed}"
    assert not any("__pycache__" in n or "/.venv/" in n or "/_build/" in n for n in names)
