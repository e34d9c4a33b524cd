"""The chapter as a web book (Sphinx, MyST, myst-nb): ``morphosym build --html`` (1.1–1.65, T.1–T.8).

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

import re
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

from ._derivation import Derivation, chapter
from ._prose import prose_markdown
from ._typeset import printed_math, result_math, step_math

__all__ = ["anchor", "build_html", "write_sources"]

_ROOT = Path(__file__).resolve().parents[1]
_PAGES = {
    "1.2": "growing-rods",
    "1.3": "three-dimensional-theory",
    "1.4": "growing-tube",
}
_API_MODULES = (
    "morphosym",
    "morphosym.rod",
    "morphosym.tumour",
    "morphosym.constitutive",
    "morphosym.growth",
    "morphosym.tube",
    "morphosym.tube.buckling",
    "morphosym.teaching",
    "morphosym.exercises",
    "morphosym.figures",
    "morphosym.style",
    "morphosym.fe",
    "morphosym.document",
)


def anchor(label: str) -> str:
    """The HTML anchor of a result: ``eq-1-21a`` for (1.21a), ``eq-t-3`` for (T.3)."""
    return "eq-" + re.sub(r"[^a-z0-9]+", "-", label.lower())


def _page_of(d: Derivation) -> str:
    top = ".".join(d.section.split(".")[:2])
    return _PAGES.get(top, "other-results")


def _math(tex: str) -> str:
    return f"$$\n{tex}\n$$"


def _record(d: Derivation, outcome: Any) -> str:
    def prose(text: str) -> str:
        return prose_markdown(text, d.section, d.label)

    lines = [f"({anchor(d.label)})=", f"### ({d.label}) {prose(d.title)}", ""]
    lines += [f"§{d.section} · verdict: **{d.verdict}**", ""]
    if d.verdict in ("erratum", "ambiguous"):
        lines += [f"See the [errata](errata.md#{anchor('err-' + d.label)}).", ""]
    if d.assumptions:
        lines += ["**Assumptions**", ""] + [f"- {prose(a)}" for a in d.assumptions] + [""]
    lines += ["**Derivation**", ""]
    statuses = {c.index: c.status for c in outcome.steps}
    for i, step in enumerate(d.steps, start=1):
        lines += [f"{i}. {prose(step.reason)} *[{statuses.get(i, '')}]*", ""]
        if i == len(d.steps):
            tex, _ = result_math(d)
            # an amsmath environment MyST passes to MathJax as it is (a $$ block with line breaks is
            # wrapped in split, where a tag is not allowed)
            block = f"\\begin{{equation*}}\n\\boxed{{{tex}}} \\tag{{{d.label}}}\n\\end{{equation*}}"
            lines += ["   " + block.replace("\n", "\n   "), ""]
        else:
            tex, _ = step_math(step)
            lines += ["   " + _math(tex).replace("\n", "\n   "), ""]
    printed = printed_math(d)
    if printed is None:
        lines += ["**Printed in the chapter:** not printed; derived here.", ""]
    elif d.printed == d.result:
        lines += ["**Printed in the chapter:** as derived, the same relation.", ""]
    else:
        lines += ["**Printed in the chapter:**", "", _math(printed[0]), ""]
    if d.note:
        lines += [f"**Note.** {prose(d.note)}", ""]
    reports = outcome.verification.reports
    if reports:
        lines += [
            "**Independent checks**",
            "",
            "| method | largest relative error | tolerance | status |",
            "|---|---|---|---|",
        ]
        for r in reports:
            status = "passed" if r.passed else "**FAILED**"
            lines.append(
                f"| {prose(r.method)} | {r.max_rel_error:.1e} | {r.tolerance:.0e} ({r.precision}) "
                f"| {status} |"
            )
        lines.append("")
    return "\n".join(lines)


def write_sources(out: Path, outcomes: dict[str, Any], progress: Callable[[str], None] = print) -> Path:
    """Write the Sphinx source tree of the web book into ``out`` (1.1–1.65, T.1–T.8).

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
    from .document import SECTIONS, figures_after
    from .figures import FE_FIGURES, FIGURES, write_figure

    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    shutil.copy(_ROOT / "docs" / "conf.py", out / "conf.py")
    figures = out / "figures"
    from . import fe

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
    pages: dict[str, list[str]] = {name: [] for name in _PAGES.values()}
    titles = {
        "growing-rods": "Growing rods (§1.2)",
        "three-dimensional-theory": "The three-dimensional theory (§1.3)",
        "growing-tube": "The growing tube (§1.4, morphosym's addition)",
        "other-results": "Other results",  # a section outside 1.2–1.4, should the registry grow one
    }
    current: dict[str, str] = {}
    for d in chapter:
        page = _page_of(d)
        pages.setdefault(page, [])
        if current.get(page) != d.section:
            current[page] = d.section
            pages[page].append(f"## {d.section} {prose_markdown(SECTIONS.get(d.section, d.section))}\n")
        pages[page].append(_record(d, outcomes[d.label]))
        for name, caption in figures_after(d.label):
            pages[page].append(
                f"```{{figure}} figures/fig-{name}.png\n:width: 90%\n\n{prose_markdown(caption)}.\n```\n"
            )
    for page, blocks in pages.items():
        progress(f"writing {page}.md")
        (out / f"{page}.md").write_text(f"# {titles[page]}\n\n" + "\n".join(blocks), encoding="utf-8")
    errata = [
        "# Errata of the chapter",
        "",
        "What the chapter prints wrong (erratum) or ambiguously, with the derived form.",
        "",
    ]
    for d in chapter:
        if d.verdict not in ("erratum", "ambiguous"):
            continue
        printed = printed_math(d)
        errata += [
            f"({anchor('err-' + d.label)})=",
            f"## [({d.label})]({_page_of(d)}.md#{anchor(d.label)}) "
            f"{prose_markdown(d.title, d.section, d.label)}",
            "",
            f"Verdict: **{d.verdict}**.",
            "",
            "Printed:",
            "",
            _math(printed[0] if printed else ""),
            "",
            "Derived:",
            "",
            _math(result_math(d)[0]),
            "",
            prose_markdown(d.note, d.section, d.label),
            "",
        ]
    (out / "errata.md").write_text("\n".join(errata), encoding="utf-8")
    from .fe import _report

    progress("writing verifying-fe-codes.md")
    (out / "verifying-fe-codes.md").write_text(_report.markdown_page(benchmarks), encoding="utf-8")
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
    for module in _API_MODULES:
        api += [
            f"## `{module}`",
            "",
            f"```{{eval-rst}}\n.. automodule:: {module}\n   :members:\n   :no-index:\n```",
            "",
        ]
    (out / "api.md").write_text("\n".join(api), encoding="utf-8")
    index = (_ROOT / "docs" / "index.md").read_text(encoding="utf-8")
    if "other-results" in pages:  # a page for sections outside 1.2–1.4, listed with the chapter
        index = index.replace("verifying-fe-codes\n```", "verifying-fe-codes\nother-results\n```", 1)
    (out / "index.md").write_text(index, encoding="utf-8")
    return out


def build_html(out: Path, outcomes: dict[str, Any], progress: Callable[[str], None] = print) -> Path:
    """Build the web book into ``out`` (build/html) with Sphinx, warnings as errors (1.1–1.65).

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
