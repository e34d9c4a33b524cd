"""The section "Taking the laws to your FE code", written once for the PDF and the web book (1.48, 1.50).

As :mod:`morphosym.faces.fe_report`: the prose in its neutral markup (``$…$`` mathematics, backticks
for code), the table built from the rows of :func:`morphosym.export.proof` (as recorded once by
:func:`morphosym.export._proof.recorded`); the PDF and the web book call ``latex_section`` and
``markdown_page``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from ..export._proof import Row
from .fe_report import _texttt, latex, markdown

__all__ = ["PARAGRAPHS", "TITLE", "latex_section", "markdown_page"]

TITLE = "Taking the laws to your FE code"

PARAGRAPHS = (
    "`morphosym export` generates the growth material for another FE code from the same SymPy objects "
    "as the derivations: an Abaqus UMAT (Fortran 90) and UFL modules for FEniCSx (dolfinx 0.5 and the "
    r"current basix.ufl generation), for any strain energy $W(I_1, I_2)$ (a user's own as text too) and "
    "a growth model: $\\mathbf{G}$ prescribed, the Cauchy-stress law (1.50) or the Eshelby-stress law "
    r"(1.51), with $\mathbf{K} = k\,\mathrm{diag}(m_1, m_2, m_3)$ in the global axes, integrated by "
    "backward Euler with a local Newton solve and its algorithmic tangent. The elastic part is the "
    r"nearly incompressible split of the FE benchmarks, $\Psi = W(J^{-2/3} I_1, J^{-4/3} I_2) + "
    r"\tfrac{K}{2}(J - 1)^2$ of $\mathbf{A} = \mathbf{F}\mathbf{G}^{-1}$.",
    "The UMAT's stress is the Cauchy stress in Voigt order 11, 22, 33, 12, 13, 23; its DDSDDE is Abaqus' "
    r"Jaumann-rate tangent, $\mathrm{d}\boldsymbol{\tau} = J\,\mathbb{C} : \mathbf{D}$ for "
    r"$\mathrm{d}\mathbf{F} = \mathbf{D}\mathbf{F}$, growth's part included; STATEV(1:9) is "
    r"$\mathbf{G}$ row-major; PROPS are $W$'s constants, then $K$, then $k$ and $t^*$. The tests "
    "compile it with gfortran and call it through ctypes: its stress is the Cauchy stress of "
    "(1.48) to $10^{-12}$, its tangent the central difference of the Kirchhoff stress under Jaumann "
    "perturbations (a UMAT without the Jaumann term, or without growth's algorithmic part, fails), its "
    "growth update the material point of (1.50a) and (1.50c). The table runs the generated codes on "
    "the benchmarks: the UMAT inside felupe, the dolfinx-0.5 module's drivers, the basix.ufl module's "
    "kernels compiled by ffcx on one element, and that module's own driver, which assembles those "
    "kernels in numpy and solves the rod between walls by Newton's method.",
)

_NOTE = (
    "$K = 10^6\\mu$. Load control is the Richardson extrapolation of 32 and 64 backward-Euler steps "
    "(first order, observed). The tube runs the UMAT's isochoric part inside felupe's mixed "
    r"$(u, p, \bar{J})$ form, and the dolfinx-0.5 module's driver in a (u, p) form with a pressure per cell; "
    "both tube rows are, as in `morphosym fe`, the limit $h \\to 0$, $K \\to \\infty$ of the relative "
    "error: Richardson's extrapolation from 16 and 32 cells across the wall (second order) and the "
    "$1/K$ part from $K = 10^5$ and $10^6\\mu$ on 8 cells (first order), subtracted."
)


def _number(value: float) -> str:
    return "–" if math.isnan(value) else f"{value:.10g}"


def _error(value: float) -> str:
    return "–" if math.isnan(value) else f"{value:.1e}"


def latex_section(rows: Sequence[Row]) -> str:
    """The section for the PDF, its table from the proof's rows."""
    out = [
        r"\section*{" + TITLE + "}",
        r"\addcontentsline{toc}{section}{" + TITLE + "}",
        *(latex(p) for p in PARAGRAPHS),
    ]
    table = [
        r"\begin{center}\footnotesize\setlength{\tabcolsep}{3.5pt}",
        r"\begin{tabular}{@{}llrrrrl@{}}",
        r"target & benchmark & value & closed form & error & Newton & verdict \\ \hline",
    ]
    for r in rows:
        table.append(
            f"{_texttt(r.target)} & {_texttt(r.benchmark)} & {_number(r.value)} & {_number(r.closed)} & "
            f"{_error(r.error)} & {r.iterations or '–'} & {r.verdict} \\\\"
        )
    table += [r"\end{tabular}", r"\end{center}"]
    out += ["\n".join(table), latex(_NOTE)]
    return "\n\n".join(out) + "\n"


def markdown_page(rows: Sequence[Row]) -> str:
    """The section as a page of the web book."""
    out = [f"# {TITLE}", "", *(markdown(p) + "\n" for p in PARAGRAPHS)]
    out += [
        "| target | benchmark | value | closed form | error | Newton | residuals | verdict |",
        "|---|---|--:|--:|--:|--:|---|---|",
    ]
    for r in rows:
        residuals = ", ".join(f"{x:.1e}" for x in r.residuals) or "–"
        cells = (
            f"`{r.target}`",
            f"`{r.benchmark}`",
            _number(r.value),
            _number(r.closed),
            _error(r.error),
            str(r.iterations or "–"),
            residuals,
            r.verdict,
        )
        out.append("| " + " | ".join(cells) + " |")
    out += ["", markdown(_NOTE), ""]
    return "\n".join(out)
