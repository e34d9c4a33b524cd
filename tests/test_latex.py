"""The LaTeX face: every record's fragment compiles in one amsmath document (where TeX is installed)."""

from __future__ import annotations

import shutil
import subprocess

import pytest

from morphosym import chapter, to_latex
from morphosym.faces._prose import ProseError, prose_latex

PREAMBLE = r"""\documentclass{article}
\usepackage[utf8]{inputenc}\usepackage[T1]{fontenc}\usepackage{amsmath,amssymb}
\usepackage[a4paper,margin=2cm]{geometry}\allowdisplaybreaks
\begin{document}
"""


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
