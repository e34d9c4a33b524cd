"""The chapter as a web book (Sphinx, MyST, myst-nb): ``morphosym build --html``.

The HTML face is built from the same objects as the PDF: a page per chapter section generated from
the registry (each result with its assumptions, steps and how each was verified, the boxed result
with its equation number as a MathJax tag and an anchor, the printed form, the verdict and note,
the checks with their measured errors, the figures), an errata page linked both ways, the teaching
notebooks executed at build time (cached) with a download link for each ``.ipynb``, the API
reference (autodoc, numpydoc via napoleon) and a landing page. The Sphinx source tree is generated
under ``build/html-src`` (with ``docs/conf.py``) and built with warnings as errors into
``build/html``.
"""

from __future__ import annotations

import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

from .._derivation import Derivation, chapter
from ..contents import API_MODULES, PARTS, SECTIONS, part_of
from ._prose import prose_markdown
from .myst import anchor, math_block, to_markdown
from .outline import erratum

__all__ = ["anchor", "build_html", "write_sources"]

_ROOT = Path(__file__).resolve().parents[2]
_TITLES = {part.page: part.page_title for part in PARTS} | {"other-results": "Other results"}


def _page_of(d: Derivation) -> str:
    part = part_of(d.section)
    return part.page if part is not None else "other-results"  # a section outside the parts


def write_sources(out: Path, outcomes: dict[str, Any], progress: Callable[[str], None] = print) -> Path:
    """Write the Sphinx source tree of the web book into ``out``.

    Parameters
    ----------
    out : Path
        The folder (replaced).
    outcomes : dict
        The registry's verification outcomes by label (from :func:`morphosym.document.verify_all`).
    progress : callable
        Receives a line per phase.

    Returns
    -------
    Path
        ``out``.
    """
    from .figures import FE_FIGURES, FIGURES, write_figure

    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    shutil.copy(_ROOT / "docs" / "conf.py", out / "conf.py")
    # the notebooks' execution cache beside the book, keyed by morphosym's own source: a notebook's
    # outputs are those of this code (a relative path in conf.py followed the current folder, and a
    # cache keyed by the notebook's text alone kept the outputs of an older morphosym)
    from .. import _cache

    executed = (out.parent / f"html-cache-{_cache.key()}").resolve()
    with open(out / "conf.py", "a", encoding="utf-8") as conf:
        conf.write(f"nb_execution_cache_path = {str(executed)!r}\n")
    figures = out / "figures"
    from .. import fe

    try:
        fe._felupe()
        benchmarks = [fe.run_benchmark(name) for name in fe.BENCHMARKS]
    except ImportError:
        benchmarks = None
    for name in FIGURES:
        if name in FE_FIGURES and benchmarks is None:
            continue
        progress(f"drawing figure {name}")
        write_figure(name, figures)
    pages: dict[str, list[str]] = {part.page: [] for part in PARTS}
    current: dict[str, str] = {}
    for d in chapter:
        page = _page_of(d)
        pages.setdefault(page, [])
        if current.get(page) != d.section:
            current[page] = d.section
            pages[page].append(f"## {d.section} {prose_markdown(SECTIONS.get(d.section, d.section))}\n")
        outcome = outcomes[d.label]
        pages[page].append(to_markdown(d, outcome.steps, outcome.verification, page=True))
    for page, blocks in pages.items():
        progress(f"writing {page}.md")
        (out / f"{page}.md").write_text(f"# {_TITLES[page]}\n\n" + "\n".join(blocks), encoding="utf-8")
    errata = [
        "# Errata of the chapter",
        "",
        "What the chapter prints wrong (erratum) or ambiguously, with the derived form.",
        "",
    ]
    for d in chapter:
        entry = erratum(d)
        if entry is None:
            continue
        errata += [
            f"({anchor('err-' + d.label)})=",
            f"## [({d.label})]({_page_of(d)}.md#{anchor(d.label)}) "
            f"{prose_markdown(d.title, d.section, d.label)}",
            "",
            f"Verdict: **{d.verdict}**.",
            "",
            "Printed:",
            "",
            math_block(entry.printed_tex),
            "",
            f"{entry.corrected_name}:",
            "",
            math_block(entry.corrected_tex),
            "",
            prose_markdown(d.note, d.section, d.label),
            "",
        ]
    (out / "errata.md").write_text("\n".join(errata), encoding="utf-8")
    from . import fe_report as _report

    progress("writing verifying-fe-codes.md")
    (out / "verifying-fe-codes.md").write_text(_report.markdown_page(benchmarks), encoding="utf-8")
    from ..export._proof import recorded
    from . import export_report

    progress("writing taking-the-laws-to-your-fe-code.md (the generated codes on the benchmarks)")
    page = export_report.markdown_page(recorded())
    (out / "taking-the-laws-to-your-fe-code.md").write_text(page, encoding="utf-8")
    notebooks = out / "notebooks"
    notebooks.mkdir()
    entries = []
    import jupytext

    for path in sorted((_ROOT / "derivations").glob("*.py")):
        notebook = jupytext.read(path)
        jupytext.write(notebook, notebooks / f"{path.stem}.ipynb")
        entries.append(f"notebooks/{path.stem}")
    (out / "notebooks.md").write_text(
        "# Teaching notebooks\n\nEach is executed when the book is built; download the `.ipynb` from "
        "its page (the download button at the top) to run it yourself.\n\n```{toctree}\n:maxdepth: 1\n\n"
        + "\n".join(entries)
        + "\n```\n",
        encoding="utf-8",
    )
    api = ["# API reference", "", "Every public module and function, with its parameters' ranges.", ""]
    for module in API_MODULES:
        api += [
            f"## `{module}`",
            "",
            f"```{{eval-rst}}\n.. automodule:: {module}\n   :members:\n   :no-index:\n```",
            "",
        ]
    (out / "api.md").write_text("\n".join(api), encoding="utf-8")
    index = (_ROOT / "docs" / "index.md").read_text(encoding="utf-8")
    if "other-results" in pages:  # a page for sections outside 1.2–1.4, listed with the chapter
        index = index.replace("your-fe-code\n```", "your-fe-code\nother-results\n```", 1)
    (out / "index.md").write_text(index, encoding="utf-8")
    return out


def build_html(out: Path, outcomes: dict[str, Any], progress: Callable[[str], None] = print) -> Path:
    """Build the web book into ``out`` (build/html) with Sphinx, warnings as errors.

    Parameters
    ----------
    out : Path
        The HTML folder.
    outcomes : dict
        The registry's verification outcomes by label.
    progress : callable
        Receives a line per phase.

    Returns
    -------
    Path
        ``out / "index.html"``.
    """
    from sphinx.cmd.build import build_main

    source = write_sources(out.parent / "html-src", outcomes, progress)
    progress("sphinx-build -W (the notebooks are executed, cached)")
    doctrees = out.parent / "html-doctrees"  # Sphinx's pickles hold absolute paths: kept out of the book
    status = build_main(["-W", "-q", "-b", "html", "-d", str(doctrees), str(source), str(out)])
    if status != 0:
        raise RuntimeError(f"sphinx-build failed with status {status}")
    return out / "index.html"
