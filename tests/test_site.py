"""The built site in a real browser: headless Debian Chromium, offline.

Run after the book build (``make test`` does): serves ``_build/html`` on
localhost, opens the landing page, the scoreboard, the references and every
notebook page, and asserts that each loads, that every image loads, that the
math is typeset by the bundled MathJax, that the console shows no error, and
that no request goes to any host but localhost (Chromium is started with
every other host unresolvable, and each request is checked). Screenshots go
to ``_build/screenshots/``.
"""

import functools
import http.server
import threading
from pathlib import Path
from urllib.parse import urlparse

import pytest

ROOT = Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
SHOTS = ROOT / "_build" / "screenshots"
CHROMIUM = Path("/usr/bin/chromium")
PAGES = ["index.html", "book/intro.html", "book/scoreboard.html", "book/references.html"] + sorted(
    f"notebooks/{p.stem}.html" for p in (ROOT / "notebooks").glob("*.ipynb"))

pytestmark = pytest.mark.browser


class _QuietHandler(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def server():
    if not (HTML / "index.html").is_file():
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


@pytest.mark.parametrize("page_path", PAGES)
def test_page_works_offline(server, browser, page_path):
    assert (HTML / page_path).is_file(), f"{page_path} was not built"
    context = browser.new_context(viewport={"width": 1280, "height": 900})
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
    images = page.evaluate(
        "() => Array.from(document.images).map(i => [i.currentSrc || i.src, i.complete && i.naturalWidth > 0])")
    broken = [src for src, ok in images if not ok]
    maths = page.evaluate(
        "() => Array.from(document.querySelectorAll('.math')).map(e => e.querySelector('mjx-container') !== null)")
    title = page.title()
    # prose outside code cells: a glue role that failed to render shows up as literal "{glue"
    prose = page.evaluate("() => Array.from(document.querySelectorAll('article p, article li, figcaption'))"
                          ".map(e => e.innerText).join('\\n')")
    SHOTS.mkdir(parents=True, exist_ok=True)
    page.screenshot(path=str(SHOTS / (page_path.replace("/", "__").removesuffix(".html") + ".png")), full_page=True)
    context.close()
    assert not foreign, f"{page_path}: requests to other hosts: {foreign}"
    assert not failed, f"{page_path}: failed requests: {failed}"
    assert not errors, f"{page_path}: console errors: {errors}"
    assert not broken, f"{page_path}: images that did not load: {broken}"
    assert all(maths), f"{page_path}: {maths.count(False)} of {len(maths)} math elements not typeset"
    at = prose.find("{glue")
    assert at < 0, f"{page_path}: a glued value was not substituted: {prose[max(at - 60, 0):at + 100]!r}"
    assert "reproduced" in title, f"{page_path}: unexpected title {title!r}"
    if page_path.startswith("notebooks/"):
        assert images, f"{page_path}: a paper's page shows its figures"
