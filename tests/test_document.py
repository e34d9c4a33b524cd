"""The derivations document (`morphosym build`): every result in the PDF, errata files, determinism."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from morphosym import chapter
from morphosym.cli import main
from morphosym.document import build, errata_markdown, errata_records
from morphosym.faces import _typeset

# one worker builds the document once for the whole module
pytestmark = pytest.mark.xdist_group("document")


@pytest.fixture(scope="module")
def built(tmp_path_factory, outcomes):
    out = tmp_path_factory.mktemp("build")
    return build(out, pdf=shutil.which("pdflatex") is not None, progress=lambda line: None, outcomes=outcomes)


def test_build_writes_every_file(built) -> None:
    names = {p.relative_to(built.out).as_posix() for p in built.files}
    assert {"derivations.tex", "verification.json", "errata.json", "errata.md"} <= names
    assert {f"figures/fig-{n}.{ext}" for n in ("1.3", "1.5", "front-1d") for ext in ("png", "pdf")} <= names
    assert built.failures == 0


def test_every_result_is_in_the_document(built) -> None:
    tex = (built.out / "derivations.tex").read_text()
    for d in chapter:
        assert f"\\label{{eq:{d.label}}}" in tex and f"\\tag{{{d.label}}}" in tex, d.label
    assert "%%" not in tex.replace("\\%", "")  # every marker of the template is filled


def test_the_generated_codes_section_has_a_row_per_target_and_benchmark(built) -> None:
    """Taking the laws to your FE code (issue 23): the proof table, every generated target on every
    benchmark, each with a verdict (a target whose tools are missing says 'not run')."""
    from morphosym.export._proof import recorded

    tex = (built.out / "derivations.tex").read_text()
    assert "Taking the laws to your FE code" in tex
    rows = recorded()
    assert {row.target for row in rows} == {"umat", "dolfinx-0.5", "basix"}
    assert all(row.verdict in ("pass", "not run") for row in rows), [r for r in rows if r.verdict == "FAIL"]
    assert tex.count(" & pass \\\\") + tex.count(" & not run \\\\") >= len(rows)


def test_errata_link_both_ways(built) -> None:
    tex = (built.out / "derivations.tex").read_text()
    errata = [d.label for d in chapter if d.verdict in ("erratum", "ambiguous")]
    assert errata
    for label in errata:
        assert f"\\label{{err:{label}}}" in tex and f"\\hyperref[err:{label}]" in tex
        assert f"\\hyperref[eq:{label}]" in tex
    records = json.loads((built.out / "errata.json").read_text())
    assert [r["label"] for r in records] == errata
    markdown = (built.out / "errata.md").read_text()
    assert all(f"({label})" in markdown for label in errata)
    assert errata_markdown(errata_records()) == markdown


def test_verification_json_matches_the_registry(built) -> None:
    records = json.loads((built.out / "verification.json").read_text())
    assert [r["label"] for r in records] == list(chapter.labels())
    assert all(all(c["passed"] for c in r["checks"]) for r in records)


@pytest.mark.skipif(shutil.which("pdftotext") is None or shutil.which("pdflatex") is None, reason="no TeX")
def test_the_pdf_has_pages_and_every_label(built) -> None:
    assert built.pdf is not None and built.pdf.stat().st_size > 100_000
    text = subprocess.run(
        ["pdftotext", str(built.pdf), "-"], capture_output=True, text=True, check=True
    ).stdout
    info = subprocess.run(["pdfinfo", str(built.pdf)], capture_output=True, text=True, check=True).stdout
    assert int(info.split("Pages:")[1].split()[0]) > 20
    missing = [d.label for d in chapter if f"({d.label})" not in text]
    assert not missing


def test_two_builds_give_the_same_bytes(built, tmp_path) -> None:
    # the same verification rendered again: the document and the JSON byte for byte (the figures
    # come from the cache the first build filled; the next test draws them afresh)
    again = build(tmp_path, pdf=False, progress=lambda line: None, outcomes=built.outcomes)
    for name in ("derivations.tex", "verification.json", "errata.json", "errata.md"):
        assert (again.out / name).read_bytes() == (built.out / name).read_bytes(), name


@pytest.mark.parametrize("label", ["1.3", "1.5"])
def test_a_figure_drawn_afresh_is_the_built_one(built, tmp_path, label) -> None:
    # drawn again without the cache: the build's figure (drawn by it, or copied from the cache by
    # it) byte for byte, so a figure is deterministic and a kept one is what the code draws now
    from morphosym.faces.figures import write_figure

    for path in write_figure(label, tmp_path, cached=False):
        assert path.read_bytes() == (built.out / "figures" / path.name).read_bytes(), path.name


@pytest.mark.slow
def test_a_sequential_build_gives_the_same_bytes_as_a_parallel_one(outcomes, tmp_path) -> None:
    # the verification done again in one process: the same document and JSON as the parallel one
    # of this run (the figures do not depend on it, and neither build compiles the PDF)
    parallel = build(tmp_path / "parallel", pdf=False, progress=lambda line: None, outcomes=outcomes)
    again = build(tmp_path / "sequential", pdf=False, progress=lambda line: None, jobs=1)
    for name in ("derivations.tex", "verification.json", "errata.json", "errata.md"):
        assert (again.out / name).read_bytes() == (parallel.out / name).read_bytes(), name


def test_long_sums_are_broken_over_lines_and_nothing_is_left_out() -> None:
    broken = _typeset.broken(chapter["1.35a"].steps[0].relation)
    assert broken is not None and broken.count("\\\\") >= 2
    # every step, result and printed form has a display a textbook would print: none is "too long"
    assert [d.label for d in chapter if _typeset.undisplayable(d)] == []
    tex, _ = _typeset.result_math(chapter["1.55"])
    assert len(tex) < _typeset.TOO_LONG and "\\mathbf{T}" in tex  # tensor notation, not 3×3 entries


def test_build_is_a_command(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["build", "--help"]) == 0
    assert "--no-pdf" in capsys.readouterr().out


def test_without_tex_the_tex_is_written_and_the_reason_given(tmp_path, monkeypatch) -> None:
    from morphosym import document

    monkeypatch.setattr(document.shutil, "which", lambda name: None)
    pdf, message = document._compile(tmp_path, lambda line: None)
    assert pdf is None and "apt-get install" in message and "texlive-latex-base" in message


needs_tex = pytest.mark.skipif(
    shutil.which("pdftotext") is None or shutil.which("pdflatex") is None, reason="TeX is not installed"
)
#: what a reader must never meet in the PDF: software names, raw operators, placeholders
_FORBIDDEN = (
    "too long",
    ">=",
    "<=",
    "a_prime",
    "psi_dot",
    "dotv",
    "thetad_u",
    "Ad_u",
    "gd_u",
    "theta(X",
    "L42",
    "RTT",
    "solve_ivp",
    "solve_bvp",
    "sympy",
    "Eq(",
)


@needs_tex
def test_the_pdf_reads_as_mathematics(built) -> None:
    text = subprocess.run(
        ["pdftotext", str(built.pdf), "-"], capture_output=True, text=True, check=True
    ).stdout
    for word in _FORBIDDEN:
        assert word not in text, word
    # typeset math has no underscores: one in the text is an identifier printed raw
    assert "_" not in text, text[max(0, text.find("_") - 80) : text.find("_") + 80]
    # no placeholder display "X = X": a line whose two sides are the same
    same = [line for line in text.splitlines() if re.fullmatch(r"\s*(\S.*?)\s+=\s+\1\s*", line)]
    assert same == []


def test_prose_outside_math_has_no_raw_symbols(built) -> None:
    # text mode of the LaTeX (all math removed) holds no S0, L0, U_b, log: each symbol has one typeset form
    tex = (built.out / "derivations.tex").read_text()
    body = tex[tex.index("\\begin{document}") :]
    body = re.sub(r"\\begin\{(equation|aligned)\*?\}.*?\\end\{\1\*?\}", "", body, flags=re.S)
    body = re.sub(r"\\\[.*?\\\]", "", body, flags=re.S)
    body = re.sub(r"\$[^$]*\$", "", body)
    body = re.sub(r"\\[A-Za-z]+", "", body)
    raw = re.findall(r"\b(?:[A-Za-z]{1,2}[0-9]+|log|Ub|[A-Za-z]+_[A-Za-z0-9]+)\b", body)
    assert raw == []


@needs_tex
def test_the_log_is_clean_and_the_toc_lists_every_result(built) -> None:
    log = (built.out / "derivations.log").read_text(errors="replace")
    assert "Overfull" not in log
    assert "destination with the same identifier" not in log
    toc = (built.out / "derivations.toc").read_text()
    missing = [d.label for d in chapter if f"({d.label})" not in toc]
    assert missing == []
    assert "\\S" not in toc  # no double numbering "1.1 §1.2.1"


@needs_tex
def test_pages_are_rendered_for_a_reviewer(built) -> None:
    if shutil.which("pdftoppm") is None:
        pytest.skip("poppler's pdftoppm is not installed")
    pages = Path("build") / "pages"
    pages.mkdir(parents=True, exist_ok=True)
    for page in (1, 3, 30, 60, 85):
        subprocess.run(
            [
                "pdftoppm",
                "-r",
                "60",
                "-f",
                str(page),
                "-l",
                str(page),
                "-png",
                str(built.pdf),
                str(pages / "page"),
            ],
            check=True,
        )
    rendered = sorted(pages.glob("page-*.png"))
    assert len(rendered) >= 5 and all(p.stat().st_size > 5000 for p in rendered)


def test_no_step_shows_a_name_equal_to_itself() -> None:
    import sympy as sp

    same = []
    for d in chapter:
        for i, step in enumerate(d.steps, 1):
            relation = step.relation
            if isinstance(relation, sp.Equality) and relation.lhs == relation.rhs:
                same.append(f"{d.label} step {i}")
            tex, _ = _typeset.step_math(step)
            sides = tex.split("=")
            if len(sides) == 2 and sides[0].strip() == sides[1].strip():
                same.append(f"{d.label} step {i}: {tex}")
    assert same == []
