"""The chapter's notation for SymPy expressions: LaTeX, Unicode for a terminal, and one line of prose.

The ground floor beside :mod:`morphosym.symbols`: it knows symbols and expressions, nothing about
records. Every face (the terminal, the PDF, the web book, the notebooks) writes mathematics through it,
so a symbol looks the same everywhere.
"""

from __future__ import annotations

import re

import sympy as sp

from .symbols import FUNCTION_UNICODE, LATEX_NAMES, UNICODE_NAMES

__all__ = ["TOO_LONG", "latex", "one_line", "pretty"]

#: LaTeX characters above which a relation is too long to display without a compact form
TOO_LONG = 1200

#: each symbol's stand-in for the terminal, kept up to date with UNICODE_NAMES (a module's symbols are
#: made when it is first imported, after this one)
_DISPLAY: dict[sp.Symbol, sp.Symbol] = {}


def _display_names() -> dict[sp.Symbol, sp.Symbol]:
    if len(_DISPLAY) != len(UNICODE_NAMES):
        _DISPLAY.update({s: sp.Symbol(name, **s.assumptions0) for s, name in UNICODE_NAMES.items()})
    return _DISPLAY


_SUPERSCRIPT_DIGITS = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


def latex(expr: sp.Basic) -> str:
    """LaTeX of a SymPy expression in the chapter's notation (σ*, α*, L₀ …)."""
    text = sp.latex(expr, symbol_names=LATEX_NAMES, ln_notation=True, inv_trig_style="full")
    text = text.replace(r"\operatorname{sign}", r"\operatorname{sgn}")
    # an integral over a moving domain: d/dt of ∫ … dV_t (the measure dV_t is the variable, not d dV_t)
    text = re.sub(r"\bd(d[VAM]_\{?[a-z]\}?)", r"\1", text)
    return text.replace(r"\frac{\partial}{\partial t} \int", r"\frac{d}{dt} \int")


def one_line(expr: sp.Basic) -> str:
    """A relation on one line in the chapter's notation, for a terminal's prose: µα*³ − µ − α*σ* = 0."""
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
    shown = _displayed(expr)
    if isinstance(shown, sp.logic.boolalg.BooleanAtom) and not isinstance(expr, sp.logic.boolalg.BooleanAtom):
        # an unevaluated step (Gt(..., evaluate=False)) must stay a relation on display
        with sp.evaluate(False):
            shown = _displayed(expr)
    return sp.pretty(shown, use_unicode=True, wrap_line=False)


def _displayed(expr: sp.Basic) -> sp.Basic:
    """The expression with the terminal's names: symbols (σ*), and functions of FUNCTION_UNICODE (Σ_θ)."""
    shown = expr.xreplace(_display_names())
    applied = sp.core.function.AppliedUndef
    named = {
        e: sp.Function(FUNCTION_UNICODE[e.func.__name__])(*e.args)
        for e in shown.atoms(applied)
        if e.func.__name__ in FUNCTION_UNICODE
    }
    return shown.xreplace(named) if named else shown
