"""The section "Verifying a growth FE code", written once for the PDF and the web book.

The prose is kept in a small neutral markup, ``$…$`` for mathematics and backticks for code, which
:func:`latex` and :func:`markdown` turn into LaTeX and MyST Markdown; the table and the figures are
built from the same :class:`~morphosym.fe.Benchmark` objects for both.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence

from ..fe._study import Benchmark

__all__ = ["FIGURES", "PARAGRAPHS", "TITLE", "latex_section", "markdown_page"]

TITLE = "Verifying a growth FE code"

PARAGRAPHS = (
    "The closed forms are reference solutions for finite-element codes of growing tissue. morphosym "
    "proves them on a real FE engine, felupe: growth enters as a user material whose elastic energy is "
    r"evaluated at $\mathbf{A} = \mathbf{F}\mathbf{G}^{-1}$, so that "
    r"$\mathbf{P} = J_G \, \partial W/\partial\mathbf{A} \, \mathbf{G}^{-T}$, with its consistent "
    "tangent. The energy is felupe's neo-Hookean, or any $W(I_1, I_2)$ of the registry (differentiated "
    r"exactly by felupe's automatic differentiation), nearly incompressible with a bulk modulus $K \gg \mu$; "
    "a small-strain Hookean material takes the growth as an eigenstrain. Bodies whose deformation is "
    "not homogeneous (the tube), and growth laws integrated at the quadrature points, use a mixed form "
    "with a pressure constant in each cell, which does not lock.",
    "Each benchmark's error is measured against $K$ (the incompressible limit) and against the element "
    "size $h$. The rod benchmarks are a block of hexahedra whose solution is homogeneous, so the "
    "elements represent it exactly: their error does not change with $h$ (mesh-exact) and falls as "
    "$1/K$. The patch test moves the boundary by $\\mathbf{u} = (\\mathbf{G} - \\mathbf{1})\\mathbf{X}$ with "
    "a $\\mathbf{G}$ that is not symmetric: the FE solution must be $\\mathbf{F} = \\mathbf{G}$ inside, "
    "stress-free, which tells $\\mathbf{F} = \\mathbf{A}\\mathbf{G}$ from $\\mathbf{A}\\mathbf{G}^T$. Under "
    "load control a follower pressure fixes the elastic state, so neither $K$ nor $h$ enters: the law "
    "is integrated by Heun's method, and the block's length converges to (1.50c) at second order in "
    "the time step $\\Delta t$. The tube (two layers grown differently, with moduli $\\mu$ and $2\\mu$) "
    "is a quarter ring in plane strain with "
    r"symmetry conditions (residual stress), or a half ring cut at $\Theta = \pi$ (opening angle, read "
    r"off the material line $\Theta = \pi/2$, where the cut's end effect has decayed); its error falls as "
    "$h^2$, and its $K$ study is the change of the FE value per decade of $K$ on one mesh. "
    "`morphosym fe` runs the benchmarks, `benchmarks/fe-mesh` refines the tube to 64 cells across the "
    "wall, and `morphosym reference LABEL --grid ...` writes any closed form's values for such a test.",
)

#: the section's figures: (name, caption)
FIGURES = (
    ("fe-convergence", r"FE error against the bulk modulus: first order in $1/K$, the incompressible limit."),
    ("fe-mesh", "FE error of the grown tube against the element size: second order in $h$."),
    (
        "tube-folded",
        "Mucosal folding on felupe, past the onset: a thin stiff mucosa ($A = 1$, $H = 1.06$, "
        r"$\mu_i = 10\,\mu_o$) inside a soft outer layer held at $B = 2$, grown isotropically with an "
        r"imperfection of one per cent of $(g - 1)$ in $\cos n\Theta$, $n = 10$ the pattern of the closed "
        "analysis (§1.4.4); the quarter ring is solved and drawn mirrored. Left: the deformed ring at "
        r"$g = 1.2\,g_{\mathrm{cr}}$, coloured by the hoop Cauchy stress. Right: the folds' amplitude, "
        r"small below $g_{\mathrm{cr}}$, rising steeply just before it (the imperfection rounds the "
        "bifurcation), then growing steadily: a stable wrinkle.",
    ),
)

_NOTE = (
    "FE values on the finest mesh at $K = 10^6\\mu$, for the tube their limit $h \\to 0$, $K \\to \\infty$ "
    "(Richardson's extrapolation from the two finest meshes, second order, and from $K = 10^5$ and "
    "$10^6\\mu$); the error is relative (absolute where the closed "
    "form is 0); the orders are observed, *rounding* where the error is at rounding for every $K$. For "
    "`walls-hooke` the error is the difference between the additive small-strain model and the "
    "multiplicative (1.18): it is $t$ itself, first order, as a small-strain code must show."
)

_MISSING = 'felupe is not installed here (`pip install -e ".[fe]"`); `morphosym fe` runs the benchmarks.'


def _width(name: str) -> str:
    """A figure's width in the PDF: the full line for the two-panel figures, else 0.62 of it."""
    from ..contents import FULL_WIDTH

    return r"\linewidth" if name in FULL_WIDTH else r"0.62\linewidth"


_CODE = re.compile(r"`([^`]+)`")
_EMPHASIS = re.compile(r"\*([^*]+)\*")


def _texttt(code: str) -> str:
    escaped = code.replace("\\", r"\textbackslash{}").replace("_", r"\_").replace("#", r"\#")
    return r"\texttt{" + escaped.replace("--", "-{}-") + "}"


def latex(text: str) -> str:
    """The neutral markup as LaTeX: backticks to ``\\texttt`` (``--`` kept as two hyphens)."""
    text = _CODE.sub(lambda m: _texttt(m.group(1)), text)
    return _EMPHASIS.sub(lambda m: r"\emph{" + m.group(1) + "}", text)


def markdown(text: str) -> str:
    """The neutral markup as MyST Markdown (dollar maths and backticks are MyST's own)."""
    return text


def orders(b: Benchmark, math_open: str = "$", math_close: str = "$") -> tuple[str, str]:
    """A benchmark's observed orders as text: against K (or t), and against h."""
    variable = {"1/K": "1/K", "t": "t", "Δt": "\\Delta t"}[b.variable]
    first = "rounding" if math.isnan(b.order) else f"{b.order:.2f} in {math_open}{variable}{math_close}"
    if not b.mesh:
        return first, ""
    return first, ("mesh-exact" if math.isnan(b.mesh_order) else f"{b.mesh_order:.2f}")


def _power(value: float) -> tuple[str, str]:
    """(mantissa, exponent) of a value to show as a power of ten, or (text, "") to show as it is."""
    if value == 0 or (abs(value) >= 1e-3 and math.isfinite(value)):
        return f"{value:.8g}", ""
    mantissa, exponent = f"{value:.7e}".split("e")
    return mantissa, str(int(exponent))


def _error(value: float) -> tuple[str, str]:
    if value == 0:
        return "0", ""
    mantissa, exponent = f"{value:.1e}".split("e")
    return mantissa, str(int(exponent))


def _latex_number(parts: tuple[str, str]) -> str:
    mantissa, exponent = parts
    return f"${mantissa}\\times 10^{{{exponent}}}$" if exponent else f"${mantissa}$"


def _markdown_number(parts: tuple[str, str]) -> str:
    mantissa, exponent = parts
    return f"${mantissa} \\times 10^{{{exponent}}}$" if exponent else mantissa


def _verdicts(benchmarks: Sequence[Benchmark]) -> str:
    """Whether every error is within its tolerance, in the neutral markup (computed, not claimed)."""
    failed = [b.name for b in benchmarks if not b.passed]
    if failed:
        return "Beyond its tolerance: " + ", ".join(f"`{name}`" for name in failed) + "."
    return (
        "Every error is within its tolerance, set from the convergence studies (about ten times the error "
        "observed at the finest mesh and the largest $K$)."
    )


def latex_section(benchmarks: Sequence[Benchmark] | None) -> str:
    """The section for the PDF; ``None`` where felupe is not installed (the text says so)."""
    out = [
        r"\section*{" + TITLE + "}",
        r"\addcontentsline{toc}{section}{" + TITLE + "}",
        *(latex(p) for p in PARAGRAPHS),
    ]
    if benchmarks is None:
        out.append(r"\paragraph{Not run here} " + latex(_MISSING))
        return "\n\n".join(out) + "\n"
    from ._prose import prose_latex

    table = [
        r"\begin{center}\footnotesize\setlength{\tabcolsep}{3.5pt}",
        r"\begin{tabular}{@{}llrrrll@{}}",
        r"benchmark & record & FE & closed form & error & order & in $h$ \\ \hline",
    ]
    for b in benchmarks:
        table.append(
            f"{_texttt(b.name)} & ({b.label}) & {_latex_number(_power(b.fe))} & "
            f"{_latex_number(_power(b.closed))} & {_latex_number(_error(b.error))} & "
            f"{' & '.join(orders(b))} \\\\"
        )
    table += [r"\end{tabular}", r"\end{center}"]
    compared = "; ".join(f"{_texttt(b.name)}, {prose_latex(b.quantity, '', b.label)}" for b in benchmarks)
    out += [
        "\n".join(table),
        latex(_NOTE + " " + _verdicts(benchmarks)) + " What each compares: " + compared + ".",
    ]
    for name, caption in FIGURES:
        out.append(
            "\n".join(
                [
                    r"\begin{figure}[!htb]",
                    r"  \centering",
                    f"  \\includegraphics[width={_width(name)}]{{figures/fig-{name}.pdf}}",
                    f"  \\caption{{{latex(caption)}}}",
                    r"\end{figure}",
                ]
            )
        )
    out.append(r"\clearpage")  # the section's figures before the errata
    return "\n\n".join(out) + "\n"


def _cell(text: str) -> str:
    """Text for a Markdown table cell: a bar in mathematics as \\vert, elsewhere escaped."""
    parts = text.split("$")
    return "$".join(
        part.replace("|", r"\vert ") if i % 2 else part.replace("|", r"\|") for i, part in enumerate(parts)
    )


def markdown_page(benchmarks: Sequence[Benchmark] | None) -> str:
    """The section as a page of the web book; ``None`` where felupe is not installed."""
    out = [f"# {TITLE}", "", *(markdown(p) + "\n" for p in PARAGRAPHS)]
    if benchmarks is None:
        out += ["**Not run here.** " + markdown(_MISSING), ""]
        return "\n".join(out)
    from ._prose import prose_markdown

    out += [
        "| benchmark | record | quantity | FE | closed form | error | order | in $h$ |",
        "|---|---|---|--:|--:|--:|---|---|",
    ]
    for b in benchmarks:
        cells = (
            f"`{b.name}`",
            f"({b.label})",
            _cell(prose_markdown(b.quantity, "", b.label)),
            _markdown_number(_power(b.fe)),
            _markdown_number(_power(b.closed)),
            _markdown_number(_error(b.error)),
            *orders(b),
        )
        out.append("| " + " | ".join(cells) + " |")
    out += ["", markdown(_NOTE + " " + _verdicts(benchmarks)), ""]
    for name, caption in FIGURES:
        out += [f"```{{figure}} figures/fig-{name}.png\n:width: 90%\n\n{markdown(caption)}\n```", ""]
    return "\n".join(out)
