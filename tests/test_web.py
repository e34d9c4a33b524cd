"""The web book in a real browser (headless Chromium through selenium): typeset maths without a
MathJax error, no broken internal link or anchor, no missing image, a title on every page, no
JavaScript console errors; every registered result has its anchor; screenshots for a reviewer.

The book is built by ``morphosym build --html`` (CI runs it as its main job and points
``MORPHOSYM_HTML`` at ``build/html``); without that variable the test builds it itself.
"""

from __future__ import annotations

import os
import re
import shutil
from html.parser import HTMLParser
from pathlib import Path
from urllib.parse import unquote, urlparse

import pytest

from morphosym import chapter

pytestmark = [pytest.mark.web, pytest.mark.xdist_group("web")]


class _Page(HTMLParser):
    def __init__(self) -> None:
        super().__init__()
        self.ids: set[str] = set()
        self.links: list[str] = []
        self.images: list[str] = []
        self.title = ""
        self._in_title = False

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        values = dict(attrs)
        if values.get("id"):
            self.ids.add(str(values["id"]))
        if tag == "a" and values.get("href"):
            self.links.append(str(values["href"]))
        if tag == "img" and values.get("src"):
            self.images.append(str(values["src"]))
        self._in_title = tag == "title"

    def handle_data(self, data: str) -> None:
        if self._in_title:
            self.title += data

    def handle_endtag(self, tag: str) -> None:
        if tag == "title":
            self._in_title = False


@pytest.fixture(scope="module")
def book(tmp_path_factory, request) -> Path:
    given = os.environ.get("MORPHOSYM_HTML")
    if given:
        return Path(given)
    pytest.importorskip("sphinx")
    from morphosym.web import build_html

    out = tmp_path_factory.mktemp("web") / "html"
    build_html(out, request.getfixturevalue("outcomes"), progress=lambda line: None)
    return out


def _pages(book: Path) -> dict[Path, _Page]:
    pages = {}
    for path in sorted(book.rglob("*.html")):
        if "_static" in path.parts or path.name in ("genindex.html", "search.html"):
            continue
        parser = _Page()
        parser.feed(path.read_text(encoding="utf-8"))
        pages[path] = parser
    return pages


def test_links_anchors_images_and_titles(book: Path) -> None:
    pages = _pages(book)
    assert (book / "index.html") in pages
    broken = []
    for path, page in pages.items():
        assert page.title.strip(), f"{path.name} has no title"
        for src in page.images:
            if not urlparse(src).scheme and not (path.parent / unquote(src)).exists():
                broken.append(f"{path.name}: image {src}")
        for href in page.links:
            parsed = urlparse(href)
            if parsed.scheme or href.startswith("mailto:"):
                continue
            target = (path.parent / unquote(parsed.path)).resolve() if parsed.path else path
            if not target.exists():
                broken.append(f"{path.name}: link {href}")
            elif parsed.fragment and target.suffix == ".html":
                ids = pages[target].ids if target in pages else _Page().ids
                if target in pages and parsed.fragment not in ids:
                    broken.append(f"{path.name}: anchor {href}")
    assert broken == []
    every_id = set().union(*(page.ids for page in pages.values()))
    from morphosym.web import anchor

    missing = [d.label for d in chapter if anchor(d.label) not in every_id]
    assert missing == []


#: TeX a reader should never see as text: a command of the records' mathematics, or a $$ delimiter
_RAW_TEX = re.compile(
    r"\\(?:frac|boxed|begin|end|mathrm|mathbf|mathsf|left|right|sqrt|tag|cdot|partial|operatorname"
    r"|alpha|gamma|sigma|mu|lambda|kappa|theta|rho|times|quad|dot|bar|hat)(?![A-Za-z])|\$\$"
)
#: the page's visible text after typesetting, less the typeset maths and the code (cells, literals)
_VISIBLE_TEXT = (
    "const copy = document.body.cloneNode(true);"
    "copy.querySelectorAll('mjx-container, pre, code, script, style, .highlight, mjx-assistive-mml')"
    ".forEach(e => e.remove());"
    "return copy.innerText || copy.textContent;"
)


def test_raw_tex_is_found_in_visible_text() -> None:
    """The scan itself: raw TeX left as text is caught, typeset prose is not."""
    assert _RAW_TEX.findall(r"the law $$\frac{\kappa \lambda r}{2}$$ and \boxed{x}")
    assert not _RAW_TEX.findall("σ = µ(α² − 1/α), a fraction of the frame")


def test_in_a_real_browser(book: Path) -> None:
    webdriver = pytest.importorskip("selenium.webdriver")
    if shutil.which("chromium") is None or shutil.which("chromedriver") is None:
        pytest.skip("Debian's chromium and chromium-driver are not installed (.ci/install-browser)")
    options = webdriver.ChromeOptions()
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--allow-file-access-from-files"):
        options.add_argument(flag)
    options.add_argument("--window-size=1200,1600")
    options.binary_location = shutil.which("chromium")
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    service = webdriver.ChromeService(executable_path=shutil.which("chromedriver"))
    driver = webdriver.Chrome(options=options, service=service)
    shots = Path("build") / "screenshots"
    shots.mkdir(parents=True, exist_ok=True)
    problems = []
    try:
        driver.set_script_timeout(60)
        for path in sorted(book.glob("*.html")) + sorted((book / "notebooks").glob("*.html")):
            if path.name in ("genindex.html", "search.html"):
                continue
            driver.get(path.resolve().as_uri())
            typeset = driver.execute_async_script(
                "const done = arguments[arguments.length - 1];"
                "if (!window.MathJax || !MathJax.startup) { done('no MathJax'); return; }"
                "MathJax.startup.promise.then(() => done('ok')).catch(e => done('error: ' + e));"
            )
            if typeset != "ok" and driver.find_elements("css selector", ".math"):
                problems.append(f"{path.name}: MathJax {typeset}")
            errors = driver.find_elements("css selector", "mjx-merror")
            if errors or "Math input error" in driver.page_source:
                problems.append(f"{path.name}: {len(errors)} MathJax errors")
            raw = _RAW_TEX.findall(driver.execute_script(_VISIBLE_TEXT))
            if raw:
                problems.append(f"{path.name}: {len(raw)} fragments of raw TeX shown as text: {raw[:5]}")
            broken_images = driver.execute_script(
                "return Array.from(document.images).filter(i => !i.complete || i.naturalWidth === 0).length"
            )
            if broken_images:
                problems.append(f"{path.name}: {broken_images} images did not load")
            for entry in driver.get_log("browser"):
                if entry["level"] == "SEVERE":
                    problems.append(f"{path.name}: console: {entry['message'][:200]}")
            if path.stem in ("index", "growing-rods", "growing-tube", "errata", "07_growing_tube"):
                driver.save_screenshot(str(shots / f"{path.stem}.png"))
        typeset_maths = driver.find_elements("css selector", "mjx-container")
    finally:
        driver.quit()
    assert problems == [], "\n".join(problems)
    assert typeset_maths, "the last page shows typeset mathematics"
    assert len(list(shots.glob("*.png"))) >= 4


def test_the_fe_page_has_the_benchmark_table_and_its_figures(book: Path) -> None:
    page = book / "verifying-fe-codes.html"
    text = page.read_text(encoding="utf-8")
    from morphosym import fe

    if "Not run here" in text:
        pytest.skip("felupe is not installed: the page says so")
    for name in fe.BENCHMARKS:
        assert f'<code class="docutils literal notranslate"><span class="pre">{name}</span></code>' in text
    parser = _Page()
    parser.feed(text)
    assert len([src for src in parser.images if "fig-fe-" in src]) == 2
