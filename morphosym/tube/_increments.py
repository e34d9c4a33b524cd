"""The incremental field equations of a pre-stressed incompressible solid in cylindrical components,
written once for every tube analysis (§1.4.4): Euler buckling in three dimensions (T.8, T.9), the
plane-strain folding of :mod:`._plane`, and the premises of the Stroh record (T.12), which a test
holds to these.

About a base state whose principal axes are (e_r, e_θ, e_z) and whose pressure is p̄, increments
u = (u_r, u_θ, u_z) and ṗ of an incompressible isotropic solid obey

- the incremental nominal stress ṡ_pi = A_piqj ∂u_j/∂x_q + p̄ ∂u_p/∂x_i − ṗ δ_pi, whose moduli in
  principal axes are A_iijj, A_ijij and A_ijji = A_jiij (i ≠ j), the rest zero (Ogden's);
- equilibrium div ṡ = 0 (the divergence on the first index) and incompressibility div u = 0.

A mode is put in by the caller (the displacement's components as expressions in r, θ, z); the
functions here only write the kinematics and the balance in cylindrical components.
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy as sp

__all__ = ["AXES", "MODULI", "divergence", "gradient", "modulus_name", "nominal_stress"]

#: the principal axes (r, θ, z), written r, t, z in the moduli's names
AXES = ("r", "t", "z")

#: the incremental moduli in the principal axes: A_iijj (i <= j), A_ijij (i ≠ j) and A_ijji (i < j,
#: equal to A_jiij)
MODULI = (
    "A_rrrr", "A_tttt", "A_zzzz", "A_rrtt", "A_rrzz", "A_ttzz",
    "A_rtrt", "A_trtr", "A_rzrz", "A_zrzr", "A_tztz", "A_ztzt",
    "A_rttr", "A_rzzr", "A_tzzt",
)  # fmt: skip


def modulus_name(i: str, j: str, q: str, m: str) -> str | None:
    """The name in :data:`MODULI` of A_ijqm in principal axes, or None where it vanishes (§1.4.4)."""
    order = "rtz"
    if i == j and q == m:
        first, second = sorted((i, q), key=order.index)
        return f"A_{first}{first}{second}{second}"
    if i == q and j == m:
        return f"A_{i}{j}{i}{j}"
    if i == m and j == q:
        first, second = sorted((i, j), key=order.index)
        return f"A_{first}{second}{second}{first}"
    return None


def gradient(
    u: Mapping[str, sp.Expr], r: sp.Symbol, theta: sp.Symbol, z: sp.Symbol
) -> dict[tuple[str, str], sp.Expr]:
    """∂u_i/∂x_p in cylindrical components, keyed (i, p) (§1.4.4); ``u`` maps r, t, z to u_r, u_θ, u_z."""
    ur, ut, uz = (u.get(axis, sp.S.Zero) for axis in AXES)
    return {
        ("r", "r"): sp.diff(ur, r),
        ("r", "t"): (sp.diff(ur, theta) - ut) / r,
        ("r", "z"): sp.diff(ur, z),
        ("t", "r"): sp.diff(ut, r),
        ("t", "t"): (sp.diff(ut, theta) + ur) / r,
        ("t", "z"): sp.diff(ut, z),
        ("z", "r"): sp.diff(uz, r),
        ("z", "t"): sp.diff(uz, theta) / r,
        ("z", "z"): sp.diff(uz, z),
    }


def nominal_stress(
    grad: Mapping[tuple[str, str], sp.Expr],
    moduli: Mapping[str, sp.Expr],
    pbar: sp.Expr,
    pdot: sp.Expr,
    components: tuple[tuple[str, str], ...] | None = None,
) -> dict[tuple[str, str], sp.Expr]:
    """The incremental nominal stress ṡ_pi = A_piqj ∂u_j/∂x_q + p̄ ∂u_p/∂x_i − ṗ δ_pi, keyed (p, i) (§1.4.4).

    ``moduli`` maps the names of :data:`MODULI` to their values; a name may be left out only where
    the gradient it multiplies vanishes in the ``components`` asked for (default all nine; a plane
    problem asks for rr, rθ, θr, θθ and needs six moduli), else :class:`ValueError`.
    """
    stress = {}
    wanted = components if components is not None else tuple((p, i) for p in AXES for i in AXES)
    for p, i in wanted:
        total = pbar * grad[(p, i)] - (pdot if p == i else 0)
        for q in AXES:
            for j in AXES:
                name = modulus_name(p, i, q, j)
                if name is None or grad[(j, q)] == 0:
                    continue
                if name not in moduli:
                    raise ValueError(f"the modulus {name} is needed (it multiplies ∂u_{j}/∂x_{q})")
                total += moduli[name] * grad[(j, q)]
        stress[(p, i)] = total
    return stress


def divergence(
    s: Mapping[tuple[str, str], sp.Expr], r: sp.Symbol, theta: sp.Symbol, z: sp.Symbol
) -> dict[str, sp.Expr]:
    """div ṡ on the first index in cylindrical components, keyed by the free index (§1.4.4).

    ``s`` maps (p, i) to ṡ_pi; components left out are zero (a plane problem gives four).
    """

    def at(p: str, i: str) -> sp.Expr:
        return s.get((p, i), sp.S.Zero)

    return {
        "r": sp.diff(at("r", "r"), r)
        + sp.diff(at("t", "r"), theta) / r
        + sp.diff(at("z", "r"), z)
        + (at("r", "r") - at("t", "t")) / r,
        "t": sp.diff(at("r", "t"), r)
        + sp.diff(at("t", "t"), theta) / r
        + sp.diff(at("z", "t"), z)
        + (at("r", "t") + at("t", "r")) / r,
        "z": sp.diff(at("r", "z"), r)
        + sp.diff(at("t", "z"), theta) / r
        + sp.diff(at("z", "z"), z)
        + at("r", "z") / r,
    }
