"""The chapter's last numbered equation, the general growth law Ġ = 𝒢(G, A, T, …; X, t) (1.65)."""

from __future__ import annotations

import sympy as sp

from ..._derivation import Derivation, chapter, definition
from ...symbols import _symbol

_G_RATE = _symbol("G_dot", r"\dot{\mathbf{G}}", "Ġ", commutative=True)
_G_, _A_, _T_, _X_ = (
    _symbol(name, latex, text)
    for name, latex, text in (
        ("G_state", r"\mathbf{G}", "G"),
        ("A_state", r"\mathbf{A}", "A"),
        ("T_state", r"\mathbf{T}", "T"),
        ("X_point", r"\mathbf{X}", "X"),
    )
)
_TIME = _symbol("t_law", "t", "t", real=True)


@chapter.register("1.65")
def general_growth_law() -> Derivation:
    """The general growth law Ġ = 𝒢(G, A, T, …; X, t) of the chapter's conclusions (1.65)."""
    law = sp.Function("calG")
    return definition(
        "The general growth law: the rate of growth as a function of the state",
        "1.3.4",
        sp.Eq(_G_RATE, law(_G_, _A_, _T_, _X_, _TIME)),
        "the chapter's conclusions: a continuously growing body satisfies a relation of this form",
        note="Stated in the Conclusions, not derived: the laws (1.50), (1.51) and Taber's are instances of "
        "it (with 𝒢 = K(T − T*)G, K(E − E*)G), and (1.56)–(1.64) restrict which 𝒢 thermodynamics "
        "allows. The chapter names finding biologically derived laws 𝒢 as the open challenge.",
        assumptions=("A continuously growing body; 𝒢 a constitutive function of the state.",),
        display=r"\dot{\mathbf{G}} = \mathcal{G}(\mathbf{G}, \mathbf{A}, \mathbf{T}, \ldots;\ \mathbf{X}, t)",
    )


__all__: list[str] = []
