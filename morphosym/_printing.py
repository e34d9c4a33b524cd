"""Printing of derivation records: readable terminal text and LaTeX, from the same objects."""

from __future__ import annotations

import textwrap

import sympy as sp

from ._derivation import Derivation, StepCheck, Verification
from .symbols import LATEX_NAMES, UNICODE_NAMES

_DISPLAY = {symbol: sp.Symbol(name, **symbol.assumptions0) for symbol, name in UNICODE_NAMES.items()}

# Characters of the chapter's notation used in prose (assumptions, notes), as LaTeX.
_PROSE_LATEX = {
    "σ": r"$\sigma$",
    "α": r"$\alpha$",
    "γ": r"$\gamma$",
    "λ": r"$\lambda$",
    "µ": r"$\mu$",
    "μ": r"$\mu$",
    "κ": r"$\kappa$",
    "ω": r"$\omega$",
    "Δ": r"$\Delta$",
    "∂": r"$\partial$",
    "≥": r"$\geq$",
    "≤": r"$\leq$",
    "→": r"$\to$",
    "⇒": r"$\Rightarrow$",
    "⇔": r"$\Leftrightarrow$",
    "∞": r"$\infty$",
    "−": "-",
    "·": r"$\cdot$",
    "≠": r"$\neq$",
    "∈": r"$\in$",
    "²": r"$^2$",
    "³": r"$^3$",
    "⁻¹": r"$^{-1}$",
    "₀": r"$_0$",
    "ᵢ": r"$_i$",
    "*": r"$^*$",
    "√": r"$\sqrt{}$",
    "≈": r"$\approx$",
    "×": r"$\times$",
    "…": r"\ldots{}",
    "§": r"\S{}",
    "’": "'",
}
_TEX_SPECIAL = {"&": r"\&", "%": r"\%", "#": r"\#", "_": r"\_", "$": r"\$", "{": r"\{", "}": r"\}"}


def latex(expr: sp.Basic) -> str:
    """LaTeX of a SymPy expression in the chapter's notation (σ*, α*, L₀ …)."""
    return sp.latex(expr, symbol_names=LATEX_NAMES)


def pretty(expr: sp.Basic) -> str:
    """Unicode rendering of a SymPy expression for a terminal, in the chapter's notation."""
    shown = expr.xreplace(_DISPLAY)
    if isinstance(shown, sp.logic.boolalg.BooleanAtom) and not isinstance(expr, sp.logic.boolalg.BooleanAtom):
        # an unevaluated step (Gt(..., evaluate=False)) must stay a relation on display
        with sp.evaluate(False):
            shown = expr.xreplace(_DISPLAY)
    return sp.pretty(shown, use_unicode=True, wrap_line=False)


def prose_latex(text: str) -> str:
    """Escape plain text for LaTeX, turning the chapter's Unicode notation into math."""
    out = []
    for char in text:
        out.append(_TEX_SPECIAL.get(char) or _PROSE_LATEX.get(char) or char)
    return "".join(out).replace("$$", "")


def _indent(block: str, prefix: str) -> str:
    return "\n".join(prefix + line if line.strip() else line for line in block.splitlines())


def _wrap(text: str, prefix: str) -> str:
    return "\n".join(
        textwrap.fill(paragraph, width=96, initial_indent=prefix, subsequent_indent=prefix)
        for paragraph in text.split("\n")
    )


def to_text(
    derivation: Derivation,
    step_checks: tuple[StepCheck, ...] | None = None,
    verification: Verification | None = None,
) -> str:
    """The derivation step by step, readable in a terminal."""
    d = derivation
    lines = [f"({d.label}) {d.title}    [§{d.section}]", f"verdict: {d.verdict}", ""]
    if d.assumptions:
        lines.append("Assumptions")
        lines += [_wrap(a, "  - ") for a in d.assumptions]
        lines.append("")
    lines.append("Steps")
    checks = {c.index: c for c in step_checks or ()}
    for i, step in enumerate(d.steps, start=1):
        lines.append(f"  {i}. {step.reason}")
        lines.append(_indent(pretty(step.relation), "       "))
        if i in checks:
            lines.append(f"       [{checks[i].status}: {checks[i].detail}]")
    lines += ["", "Result", _indent(pretty(d.result), "  "), ""]
    lines += ["Printed in the chapter", _indent(pretty(d.printed), "  ")]
    if d.reading is not None:
        lines += ["Reading taken", _indent(pretty(d.reading), "  ")]
    if d.note:
        lines += ["", "Note", _wrap(d.note, "  ")]
    if d.checks:
        lines += ["", "Independent checks"]
        if verification is None:
            lines += [f"  - {c.method} (tolerance {c.tolerance:.0e})" for c in d.checks]
        else:
            for r in verification.reports:
                status = "passed" if r.passed else "FAILED"
                lines.append(
                    f"  - {r.method}: max rel. error {r.max_rel_error:.2e} "
                    f"(tolerance {r.tolerance:.0e}) {status}"
                )
                if r.details:
                    lines.append(_indent(r.details, "      "))
    return "\n".join(lines) + "\n"


def _relation_latex(relation: sp.Basic) -> str:
    if isinstance(relation, sp.Equality):
        return f"{latex(relation.lhs)} &= {latex(relation.rhs)}"
    return f"& {latex(relation)}"


def to_latex(derivation: Derivation, step_checks: tuple[StepCheck, ...] | None = None) -> str:
    """The derivation as a LaTeX fragment (amsmath): steps aligned, the result boxed and tagged."""
    d = derivation
    checks = {c.index: c for c in step_checks or ()}
    out = [
        f"\\subsection*{{({d.label}) {prose_latex(d.title)}}}",
        f"\\label{{eq:{d.label}}}",
        f"Section {d.section}. Verdict: \\textbf{{{d.verdict}}}.",
        "",
    ]
    if d.assumptions:
        out.append("\\paragraph{Assumptions}")
        out.append("\\begin{itemize}")
        out += [f"  \\item {prose_latex(a)}" for a in d.assumptions]
        out.append("\\end{itemize}")
    out.append("\\paragraph{Derivation}")
    out.append("\\begin{align*}")
    rows = []
    for i, step in enumerate(d.steps, start=1):
        how = f" [{checks[i].status}]" if i in checks else ""
        rows.append(f"  {_relation_latex(step.relation)} && \\text{{{prose_latex(step.reason)}{how}}}")
    out.append(" \\\\\n".join(rows))
    out.append("\\end{align*}")
    out.append("\\paragraph{Result}")
    out.append("\\begin{equation}")
    out.append(f"  \\boxed{{{latex(d.result)}}} \\tag{{{d.label}}}")
    out.append("\\end{equation}")
    out.append("\\paragraph{Printed in the chapter}")
    out.append(f"\\[ {latex(d.printed)} \\]")
    if d.reading is not None:
        out.append("Reading taken:")
        out.append(f"\\[ {latex(d.reading)} \\]")
    if d.note:
        out.append(f"\\paragraph{{Note}} {prose_latex(d.note)}")
    return "\n".join(out) + "\n"
