"""The LaTeX face: every record's fragment compiles in one amsmath document (where TeX is installed)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from morphosym import chapter, to_latex
from morphosym.contents import FIGURE_AFTER, figures_after
from morphosym.faces._prose import ProseError, prose_latex

#: the document's own preamble (its packages and macros: \verdict, hyperref, graphicx), from the template
TEMPLATE = Path(__file__).resolve().parents[1] / "docs" / "template" / "derivations.tex"
PREAMBLE = TEMPLATE.read_text(encoding="utf-8").split("\\title{")[0] + "\\begin{document}\n"


def test_prose_becomes_latex() -> None:
    assert prose_latex("σ* = µ(α² − α⁻¹)") == r"$\sigma^{*} = \mu(\alpha^{2} - \alpha^{-1})$"
    assert prose_latex("50% of s_i") == r"50\% of $s_i$"
    # one typeset form per symbol, taken from symbols.py: t_cr is t_{cr}, never t\_cr
    assert prose_latex("at t_cr the rim") == r"at $t_{\mathrm{cr}}$ the rim"
    assert prose_latex("log x") == r"$\ln x$"
    assert prose_latex("T >= 0") == r"$T \geq 0$"
    with pytest.raises(ProseError, match="software identifier"):
        prose_latex("rod.uniaxial_stress")
    with pytest.raises(ProseError, match="no LaTeX"):
        prose_latex("a snowman ☃")


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="TeX is not installed")
def test_every_fragment_compiles(tmp_path) -> None:
    """Every record's entry (``show --latex``, the PDF's) compiles in the document's preamble; the
    figures it places are stood in for by a one-page PDF."""
    stand_in = tmp_path / "stand-in"
    stand_in.mkdir()
    (stand_in / "x.tex").write_text("\\documentclass{article}\\begin{document}x\\end{document}\n")
    compile_ = ["pdflatex", "-interaction=nonstopmode", "x.tex"]
    subprocess.run(compile_, cwd=stand_in, capture_output=True, timeout=120, check=True)
    (tmp_path / "figures").mkdir()
    for label in FIGURE_AFTER:
        for name, _ in figures_after(label):
            shutil.copy(stand_in / "x.pdf", tmp_path / "figures" / f"fig-{name}.pdf")
    body = "\n".join(to_latex(d, d.verify_steps()) for d in chapter)
    (tmp_path / "all.tex").write_text(PREAMBLE + body + "\n\\end{document}\n", encoding="utf-8")
    result = subprocess.run(
        ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "all.tex"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert result.returncode == 0, result.stdout[-3000:]
    assert (tmp_path / "all.pdf").stat().st_size > 10_000


def test_every_check_method_is_printable() -> None:
    # the document prints each check's method in prose
    for d in chapter:
        for check in d.checks:
            prose_latex(check.method)
