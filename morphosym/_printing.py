"""Printing of derivation records: readable terminal text and LaTeX, from the same objects."""

from __future__ import annotations

import math
import re
import textwrap

import sympy as sp

from ._checks import Verification
from ._derivation import Derivation, StepCheck
from .symbols import LATEX_NAMES, UNICODE_NAMES

_DISPLAY = {symbol: sp.Symbol(name, **symbol.assumptions0) for symbol, name in UNICODE_NAMES.items()}

# The chapter's notation as it appears in prose (assumptions, reasons, notes), as LaTeX; the
# sequences (a combining dot, a superscript −1, a cube root of 4) are matched before single signs.
_PROSE_SEQUENCES = {
    "α̇": r"$\dot{\alpha}$",
    "γ̇": r"$\dot{\gamma}$",
    "l̇": r"$\dot{l}$",
    "l̈": r"$\ddot{l}$",
    "ẇ": r"$\dot{w}$",
    "J̇": r"$\dot{J}$",
    "Ḟ": r"$\dot{F}$",
    "ε̇": r"$\dot{\varepsilon}$",
    "ε̄": r"$\bar{\varepsilon}$",
    "η̇": r"$\dot{\eta}$",
    "η̄": r"$\bar{\eta}$",
    "θ̇": r"$\dot{\theta}$",
    "ψ̇": r"$\dot{\psi}$",
    "Ġ": r"$\dot{G}$",
    "ḃ": r"$\dot{b}$",
    "⁻¹": r"$^{-1}$",
    "⁻²": r"$^{-2}$",
    "⁻ᵀ": r"$^{-\mathsf{T}}$",
    "Ȧ": r"$\dot{A}$",
    "^−½": r"$^{-1/2}$",
    "∛4": r"$\sqrt[3]{4}$",
    "µ": r"$\mu$",
    "p̄": r"$\bar{p}$",
    "φ̇": r"$\dot{\varphi}$",
    "Ṫ": r"$\dot{T}$",
    ")˙": r")$\dot{}$",
    "σ̄": r"$\bar{\sigma}$",
    "ẋ": r"$\dot{x}$",
    "ġ": r"$\dot{g}$",
    "ṫ": r"$\dot{t}$",
    "ḟ": r"$\dot{f}$",
    "v̇": r"$\dot{v}$",
    "ρ̇": r"$\dot{\rho}$",
    "Ψ̂": r"$\hat{\Psi}$",
    "η̂": r"$\hat{\eta}$",
    "T̂": r"$\hat{T}$",
    "q̂": r"$\hat{q}$",
    "𝔸": r"$\mathbb{A}$",
    "𝔹": r"$\mathbb{B}$",
}
_PROSE_LATEX = {
    "σ": r"$\sigma$",
    "α": r"$\alpha$",
    "γ": r"$\gamma$",
    "λ": r"$\lambda$",
    "μ": r"$\mu$",
    "κ": r"$\kappa$",
    "ρ": r"$\rho$",
    "φ": r"$\varphi$",
    "θ": r"$\theta$",
    "Σ": r"$\Sigma$",
    "η": r"$\eta$",
    "ψ": r"$\psi$",
    "Ω": r"$\Omega$",
    "Λ": r"$\Lambda$",
    "Ψ": r"$\Psi$",
    "∮": r"$\oint$",
    "⊗": r"$\otimes$",
    "∇": r"$\nabla$",
    "ξ": r"$\xi$",
    "β": r"$\beta$",
    "ε": r"$\varepsilon$",
    "ℓ": r"$\ell$",
    "≪": r"$\ll$",
    "–": "--",
    "ᵀ": r"$^{\mathsf{T}}$",
    "₁": r"$_1$",
    "₂": r"$_2$",
    "₃": r"$_3$",
    "′": "'",
    "½": r"$\frac{1}{2}$",
    "ω": r"$\omega$",
    "τ": r"$\tau$",
    "ν": r"$\nu$",
    "δ": r"$\delta$",
    "Δ": r"$\Delta$",
    "∂": r"$\partial$",
    "∫": r"$\int$",
    "≥": r"$\geq$",
    "≤": r"$\leq$",
    "≫": r"$\gg$",
    "→": r"$\to$",
    "⇒": r"$\Rightarrow$",
    "⇔": r"$\Leftrightarrow$",
    "∞": r"$\infty$",
    "−": r"$-$",
    "·": r"$\cdot$",
    "≠": r"$\neq$",
    "∈": r"$\in$",
    "²": r"$^2$",
    "³": r"$^3$",
    "¹": r"$^1$",
    "⁻": r"$^{-}$",
    "₀": r"$_0$",
    "ᵢ": r"$_i$",
    "ₐ": r"$_a$",
    "*": r"$^*$",
    "√": r"$\surd$",
    "∛": r"$\sqrt[3]{}$",
    "≈": r"$\approx$",
    "×": r"$\times$",
    "…": r"\ldots{}",
    "§": r"\S{}",
    "’": "'",
    "&": r"\&",
    "%": r"\%",
    "#": r"\#",
    "_": r"\_",
    "$": r"\$",
    "{": r"\{",
    "}": r"\}",
    "^": r"\^{}",
    "~": r"\~{}",
    "\\": r"\textbackslash{}",
}
_PROSE_PATTERN = re.compile(
    "|".join(re.escape(s) for s in sorted([*_PROSE_SEQUENCES, *_PROSE_LATEX], key=len, reverse=True))
)


def latex(expr: sp.Basic) -> str:
    """LaTeX of a SymPy expression in the chapter's notation (σ*, α*, L₀ …)."""
    text = sp.latex(expr, symbol_names=LATEX_NAMES, ln_notation=True, inv_trig_style="full")
    text = text.replace(r"\operatorname{sign}", r"\operatorname{sgn}")
    # an integral over a moving domain: d/dt of ∫ … dV_t (the measure dV_t is the variable, not d dV_t)
    text = re.sub(r"\bd(d[VAM]_\{?[a-z]\}?)", r"\1", text)
    return text.replace(r"\frac{\partial}{\partial t} \int", r"\frac{d}{dt} \int")


_SUPERSCRIPT_DIGITS = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def one_line(expr: sp.Basic) -> str:
    """A relation on one line in the chapter's notation, for a terminal's prose: µα*³ − µ − α*σ* = 0."""
    from .symbols import UNICODE_NAMES

    symbols = sorted((s for s in expr.free_symbols if isinstance(s, sp.Symbol)), key=str)
    placeholders = {s: sp.Symbol(f"Z{i}Z") for i, s in enumerate(symbols)}
    shown = expr.xreplace(placeholders)
    sides = (shown.lhs, shown.rhs) if isinstance(shown, sp.Equality) else (shown,)
    text = " = ".join(sp.sstr(side) for side in sides)
    text = re.sub(r"\*\*\(?(-?\d+)\)?", lambda m: m.group(1).translate(_SUPERSCRIPT_DIGITS), text)
    text = text.replace("sqrt(", "√(").replace("*", " ").replace(" - ", " − ")
    for s, placeholder in placeholders.items():
        text = text.replace(placeholder.name, UNICODE_NAMES.get(s, s.name))
    return text


def pretty(expr: sp.Basic) -> str:
    """Unicode rendering of a SymPy expression for a terminal, in the chapter's notation."""
    shown = expr.xreplace(_DISPLAY)
    if isinstance(shown, sp.logic.boolalg.BooleanAtom) and not isinstance(expr, sp.logic.boolalg.BooleanAtom):
        # an unevaluated step (Gt(..., evaluate=False)) must stay a relation on display
        with sp.evaluate(False):
            shown = expr.xreplace(_DISPLAY)
    return sp.pretty(shown, use_unicode=True, wrap_line=False)


_SUBSCRIPT = re.compile(r"(?<![A-Za-z0-9_.\\])([A-Za-zρσµθηψεγλφΨ])_([A-Za-z0-9]{1,3})(?![A-Za-z0-9_(])")


def _subscripted(base: str, index: str) -> str:
    inner = base[1:-1] if base.startswith("$") else base
    return f"${inner}_{{{index}}}$"


# a word written in TeX's own notation (e^{kt}, ∫_0^l, s_{i+1}) is set as one formula
_TEX_WORD = re.compile(
    r"(?:[^\s,;:(){}]|\{[^{}]*\})*(?:\^\{[^{}]*\}|_\{[^{}]*\}|∫_|\^[A-Za-z0-9])(?:[^\s,;:(){}]|\{[^{}]*\})*"
)
_MATH_ONLY = {"_": "_", "^": "^", "{": "{", "}": "}", "\\": "\\"}


def _tex_word(word: str) -> str:
    """One word of TeX notation as math: its Unicode signs by their commands, braces kept."""
    tail = ""
    while word and word[-1] in ".)":
        if word[-1] == ")" and word.count("(") >= word.count(")"):
            break
        word, tail = word[:-1], word[-1] + tail
    table = {**_PROSE_LATEX, **_PROSE_SEQUENCES, **_MATH_ONLY}

    def command(sign: str) -> str:
        value = table[sign].replace("$", "")
        return value + " " if re.search(r"\\[A-Za-z]+$", value) else value

    inner = _PROSE_PATTERN.sub(lambda m: command(m.group(0)), word)
    return f"${inner}$" + tail


def prose_latex(text: str) -> str:
    """Escape plain text for LaTeX, turning the chapter's Unicode notation into math."""
    pieces, last = [], 0
    for match in _TEX_WORD.finditer(text):
        pieces += [_prose(text[last : match.start()]), _tex_word(match.group(0))]
        last = match.end()
    out = "".join([*pieces, _prose(text[last:])])
    out = re.sub(r"\$\$(?=[A-Za-z])", " ", out).replace("$$", "")
    strange = sorted({c for c in out if ord(c) > 127})
    if strange:
        raise ValueError(f"no LaTeX for {''.join(strange)!r} in: {text}")
    return out


def _prose(text: str) -> str:
    """Plain text (no TeX notation in it) for LaTeX."""
    table = {**_PROSE_LATEX, **_PROSE_SEQUENCES}
    # a one-letter name with a short subscript (J_A, ρ_r, M_r) is math; code names (a_b_c) are not
    text = _SUBSCRIPT.sub(lambda m: f"{m.group(1)}\x00{m.group(2)}\x01", text)
    out = _PROSE_PATTERN.sub(lambda m: table[m.group(0)], text)
    out = re.sub(
        r"(\$[^$]*\$|[A-Za-z])\x00([A-Za-z0-9]+)\x01", lambda m: _subscripted(m.group(1), m.group(2)), out
    )
    # adjacent math ($\\sigma$$^*$) joins into one formula; any other non-ASCII is refused loudly
    out = re.sub(r"\$\$(?=[A-Za-z])", " ", out).replace("$$", "")  # no \partials from \partial + s
    # α*² is one superscript in LaTeX: ^{*2}, not ^*^2
    return re.sub(r"\^\*\^(\{[^}]*\}|\d)", lambda m: "^{*" + m.group(1).strip("{}") + "}", out)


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
    conclusion = d.verify_conclusion()
    lines.append(f"       [the last step is the result: {conclusion.status}]")
    lines += ["", "Result", _indent(pretty(d.result), "  "), ""]
    if d.printed is None:
        lines += ["Printed in the chapter", "  not printed: derived here (verdict derived)"]
    else:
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
                    f"(tolerance {r.tolerance:.0e}, {r.precision}) {status}"
                )
                if r.failure and not r.passed:
                    lines.append(_wrap(r.failure, "      "))
                if r.details:
                    lines.append(_indent(r.details, "      "))
    return "\n".join(lines) + "\n"


def _sci(value: float, digits: int) -> str:
    """A number in scientific notation as LaTeX: 4.1\\times 10^{-16}."""
    if value == 0 or not math.isfinite(value):
        return "0" if value == 0 else r"\infty"
    mantissa, exponent = f"{value:.{digits}e}".split("e")
    return rf"{mantissa}\times 10^{{{int(exponent)}}}"


def to_latex(
    derivation: Derivation,
    step_checks: tuple[StepCheck, ...] | None = None,
    verification: Verification | None = None,
) -> str:
    """The derivation as a LaTeX fragment (amsmath): numbered steps, the result boxed and tagged,
    and, with ``verification``, the checks with their measured errors."""
    from . import _typeset
    from ._prose import prose_latex as _prose_latex

    d = derivation

    def prose_latex(text: str) -> str:
        return _prose_latex(text, d.section, d.label)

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
    out.append("\\begin{enumerate}")
    for i, step in enumerate(d.steps, start=1):
        how = f" \\hfill{{\\small [{checks[i].status}]}}" if i in checks else ""
        out.append(f"  \\item {prose_latex(step.reason)}{how}")
        out.append(f"  \\[ {_typeset.step_math(step)[0]} \\]")
    out.append("\\end{enumerate}")
    out.append("\\paragraph{Result}")
    out.append("\\begin{equation}")
    out.append(f"  \\boxed{{{_typeset.result_math(d)[0]}}} \\tag{{{d.label}}}")
    out.append("\\end{equation}")
    out.append("\\paragraph{Printed in the chapter}")
    if d.printed is None:
        out.append("Not printed: derived here (verdict \\textbf{derived}).")
    else:
        out.append(f"\\[ {(_typeset.printed_math(d) or ('',))[0]} \\]")
    if d.reading is not None:
        out.append("Reading taken:")
        out.append(f"\\[ {latex(d.reading)} \\]")
    if d.note:
        out.append(f"\\paragraph{{Note}} {prose_latex(d.note)}")
    if verification is not None and verification.reports:
        out.append("\\paragraph{Independent checks}")
        out.append("\\begin{itemize}")
        for r in verification.reports:
            status = "passed" if r.passed else "\\textbf{FAILED}"
            out.append(
                f"  \\item {prose_latex(r.method)}: largest relative error ${_sci(r.max_rel_error, 1)}$ "
                f"(tolerance ${_sci(r.tolerance, 0)}$, {r.precision}), {status}."
            )
        out.append("\\end{itemize}")
    return "\n".join(out) + "\n"
