"""Growth material code for FE users, generated from the derivations: a UMAT and UFL (1.48, 1.50, 1.51).

:func:`umat` writes an Abaqus UMAT (Fortran 90) and :func:`ufl` a UFL module for FEniCSx, both for a
strain energy W(I1, I2) of :mod:`morphosym.constitutive` (or the user's own, through
:func:`~morphosym.constitutive.parse_energy`) made nearly incompressible with the split of the
``fe`` benchmarks, and a growth model: ``prescribed`` G, the Cauchy-stress law (1.50) or the
Eshelby-stress law (1.51), integrated by backward Euler with a local Newton solve.
"""

from __future__ import annotations

import sympy as sp

from ._kinematics import LAWS, constants
from ._proof import proof
from ._ufl import APIS, ufl
from ._umat import umat

__all__ = ["APIS", "LAWS", "proof", "props", "ufl", "umat"]


def props(W: sp.Expr, law: str = "cauchy") -> tuple[str, ...]:
    """The names of the PROPS entries of the generated material, in order (1.49, 1.50).

    W's constants in the order :mod:`morphosym.constitutive` names them (its constructor's
    parameters; sorted by name for any other W), then the bulk modulus ``K``, then for a growth law
    its rate ``k`` and homeostatic value ``t*`` (Cauchy) or ``e*`` (Eshelby).
    """
    from ._kinematics import energy, law_name

    names = tuple(s.name for s in constants(energy(W)))
    law = law_name(law)
    if law == "prescribed":
        return (*names, "K")
    return (*names, "K", "k", "t*" if law == "cauchy" else "e*")
