"""The chapter's last numbered equation, the general growth law Ġ = 𝒢(G, A, T, …; X, t) (1.65)."""

from __future__ import annotations

import sympy as sp

from ..._derivation import Derivation, chapter, definition
from ...symbols import A_state as _A_
from ...symbols import G_rate_law as _G_RATE
from ...symbols import G_state as _G_
from ...symbols import T_state as _T_
from ...symbols import X_point as _X_
from ...symbols import calG_of as _CAL_G
from ...symbols import t_law as _TIME


@chapter.register("1.65")
def general_growth_law() -> Derivation:
    """The general growth law Ġ = 𝒢(G, A, T, …; X, t) of the chapter's conclusions (1.65)."""
    return definition(
        "The general growth law: the rate of growth as a function of the state",
        "1.3.4",
        sp.Eq(_G_RATE, _CAL_G(_G_, _A_, _T_, _X_, _TIME)),
        "the chapter's conclusions: a continuously growing body satisfies a relation of this form",
        note="Stated in the Conclusions, not derived: the laws (1.50), (1.51) and Taber's are instances of "
        "it (with 𝒢 = K(T − T*)G, K(E − E*)G), and (1.56)–(1.64) restrict which 𝒢 thermodynamics "
        "allows. The chapter names finding biologically derived laws 𝒢 as the open challenge.",
        assumptions=("A continuously growing body; 𝒢 a constitutive function of the state.",),
        display=r"\dot{\mathbf{G}} = \mathcal{G}(\mathbf{G}, \mathbf{A}, \mathbf{T}, \ldots;\ \mathbf{X}, t)",
    )


__all__: list[str] = []
