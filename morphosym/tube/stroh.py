"""The incremental equations of the pre-stressed tube in Stroh form, for a circumferential mode n in
plane strain and any isotropic energy (§1.4.4, record T.12): the equations under the folding analysis.

About a base state with principal axes (e_r, e_θ) and the pressure p̄(r), the increments u = (U(r) cos nθ,
V(r) sin nθ), ṗ = Q(r) cos nθ of an incompressible solid obey div u = 0 and div ṡ = 0, with the
incremental nominal stress ṡ_pi = A_piqj ∂u_j/∂x_q + p̄ ∂u_p/∂x_i − ṗ δ_pi. With the tractions on
r = const as unknowns, ṡ_rr = Σ_r(r) cos nθ and ṡ_rθ = Σ_θ(r) sin nθ, the state η = (U, V, rΣ_r, rΣ_θ)
obeys r η' = G η, with G = [[G1, G2], [G3, −G1ᵀ]] built of four combinations of the moduli; no
derivative of a modulus appears, and η is continuous across an interface of two layers.

The record's checks start from the primitive statement: G substituted into the fields' equations at a
point (at 30 digits), and the folding condition of a grown tube computed from G alone, against the
critical growth that :func:`~morphosym.tube.folding` finds from its own equations of :mod:`._plane`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from functools import cache
from itertools import pairwise
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from .._checks import Residual
from .._checks import sampled_check as _check
from .._derivation import Derivation, Step, chapter
from .._numeric import lambdified
from ..notation import latex
from ..symbols import r
from ._common import (
    A_moduli,
    Q_mode,
    Sigma_r,
    Sigma_t,
    U_mode,
    V_mode,
    alpha_stroh,
    beta_stroh,
    gamma_stroh,
    kappa_stroh,
    n_fold,
    pbar_of,
    pdot_field,
    s_rr_field,
    s_rt_field,
    s_tr_field,
    s_tt_field,
    theta_polar,
    u_r_field,
    u_t_field,
)

__all__ = ["stroh_matrix"]


def _stroh(alpha: Any, beta: Any, gamma: Any, kappa: Any, n: Any) -> sp.Matrix:
    """G of r η' = G η from the four combinations of the moduli (T.12)."""
    return sp.Matrix(
        [
            [-1, -n, 0, 0],
            [n * beta / alpha, beta / alpha, 0, 1 / alpha],
            [kappa + n**2 * gamma, n * (kappa + gamma), 1, -n * beta / alpha],
            [n * (kappa + gamma), n**2 * kappa + gamma, n, -beta / alpha],
        ]
    )


@chapter.register("T.12")
def stroh_equations() -> Derivation:
    """The plane-strain increments of a pre-stressed tube in Stroh form, r η' = G η (T.12)."""
    n, th = n_fold, theta_polar
    U, V, Q, Sr, St = (f(r) for f in (U_mode, V_mode, Q_mode, Sigma_r, Sigma_t))
    a1, a2, a3, a4, a5, a6 = (f(r) for f in A_moduli)
    pb = pbar_of(r)
    ur, ut, pd = (f(r, th) for f in (u_r_field, u_t_field, pdot_field))
    srr, stt, srt, s_tr = (f(r, th) for f in (s_rr_field, s_tt_field, s_rt_field, s_tr_field))
    c, s = sp.cos(n * th), sp.sin(n * th)
    dU, dV, dSr, dSt = (f.diff(r) for f in (U, V, Sr, St))

    divergence = ur.diff(r) + (ut.diff(th) + ur) / r
    radial = srr.diff(r) + s_tr.diff(th) / r + (srr - stt) / r
    hoop = srt.diff(r) + stt.diff(th) / r + (srt + s_tr) / r
    mode = ((ur, U * c), (ut, V * s))
    mode_p = (*mode, (pd, Q * c))

    div_amp = dU + (U + n * V) / r
    u_rate = -(U + n * V) / r
    sr_amp = (a1 + pb) * dU + a3 * (U + n * V) / r - Q
    q_value = (a3 - a1 - pb) * (U + n * V) / r - Sr
    st_amp = a4 * dV - (a6 + pb) * (n * U + V) / r
    v_rate = (St + (a6 + pb) * (n * U + V) / r) / a4
    hoop_amp = a3 * dU + (a2 + pb) * (U + n * V) / r - Q  # ṡ_θθ = Θ cos nθ
    shear_amp = -a5 * (n * U + V) / r + (a6 + pb) * dV  # ṡ_θr = Ξ sin nθ
    radial_amp = dSr + (Sr - hoop_amp + n * shear_amp) / r
    sr_rate = -(Sr - hoop_amp + n * shear_amp) / r
    hoop_eq_amp = dSt + (St - n * hoop_amp + shear_amp) / r
    st_rate = (n * hoop_amp - St - shear_amp) / r

    definitions = (  # γ first: it is written with β and α
        (gamma_stroh, a5 - beta_stroh**2 / alpha_stroh),
        (kappa_stroh, a1 - 2 * a3 + a2 + 2 * pb),
        (beta_stroh, a6 + pb),
        (alpha_stroh, a4),
    )
    eta = sp.ImmutableMatrix([U, V, r * Sr, r * St])
    # the documents' compact forms: Θ and Ξ for the amplitudes of ṡ_θθ and ṡ_θr (never checked)
    Theta, Xi = sp.Symbol("Theta"), sp.Symbol("Xi")
    compact_r = (dSr + (Sr - Theta + n * Xi) / r) * c
    compact_t = (dSt + (St - n * Theta + Xi) / r) * s
    product_r = (sp.Derivative(r * Sr, r), Sr + r * dSr)
    product_t = (sp.Derivative(r * St, r), St + r * dSt)
    lhs = r * sp.ImmutableMatrix([dU, dV, sp.Derivative(r * Sr, r), sp.Derivative(r * St, r)])
    stroh = sp.ImmutableMatrix(_stroh(alpha_stroh, beta_stroh, gamma_stroh, kappa_stroh, n))
    result = sp.Eq(lhs, sp.MatMul(stroh, eta, evaluate=False), evaluate=False)  # shown as G η
    short = r"\left[\begin{matrix}U\\V\\r \Sigma_{r}\\r \Sigma_{\theta}\end{matrix}\right]"
    display = rf"r\,\frac{{d}}{{dr}} {short} = {latex(stroh)} {short}"

    steps = (
        Step(sp.Eq(ur, U * c), "the mode: the radial displacement u_r = U(r) cos nθ", premise=True),  # 1
        Step(sp.Eq(ut, V * s), "the mode: the hoop displacement u_θ = V(r) sin nθ", premise=True),  # 2
        Step(sp.Eq(pd, Q * c), "the mode: the incremental pressure ṗ = Q(r) cos nθ", premise=True),  # 3
        Step(sp.Eq(divergence, 0), "incompressibility of the increments, div u = 0", premise=True),  # 4
        Step(  # 5
            sp.Eq(srr, (a1 + pb) * ur.diff(r) + a3 * (ut.diff(th) + ur) / r - pd),
            "the incremental nominal stress ṡ_pi = A_piqj ∂u_j/∂x_q + p̄ ∂u_p/∂x_i − ṗ δ_pi in the "
            "principal axes of the base state (index 1 = r, 2 = θ): its component rr",
            premise=True,
        ),
        Step(  # 6
            sp.Eq(stt, a3 * ur.diff(r) + (a2 + pb) * (ut.diff(th) + ur) / r - pd),
            "the same law: the component θθ",
            premise=True,
        ),
        Step(  # 7
            sp.Eq(srt, a4 * ut.diff(r) + (a6 + pb) * (ur.diff(th) - ut) / r),
            "the same law: the component rθ (the traction's hoop part on r = const)",
            premise=True,
        ),
        Step(  # 8
            sp.Eq(s_tr, a5 * (ur.diff(th) - ut) / r + (a6 + pb) * ut.diff(r)),
            "the same law: the component θr",
            premise=True,
        ),
        Step(
            sp.Eq(radial, 0), "equilibrium of the increments, div ṡ = 0: its radial part", premise=True
        ),  # 9
        Step(sp.Eq(hoop, 0), "equilibrium of the increments: its hoop part", premise=True),  # 10
        Step(sp.Eq(srr, Sr * c), "notation: the radial traction's amplitude Σ_r(r)", premise=True),  # 11
        Step(sp.Eq(srt, St * s), "notation: the hoop traction's amplitude Σ_θ(r)", premise=True),  # 12
        *(  # 13-16
            Step(sp.Eq(symbol, value), f"notation: {name}", premise=True)
            for (symbol, value), name in zip(
                definitions,
                (
                    "γ = A_2121 − β²/α",
                    "κ = A_1111 − 2A_1122 + A_2222 + 2p̄",
                    "β = A_1221 + p̄",
                    "α = A_1212, the shear modulus across r = const",
                ),
                strict=True,
            )
        ),
        Step(sp.Eq(div_amp * c, divergence), "the mode in div u", using=mode, by=(1, 2)),  # 17
        Step(  # 18
            sp.Eq(div_amp * c, 0),
            "div u = 0 in the mode",
            using=((div_amp * c, divergence), (divergence, 0)),
            by=(17, 4),
        ),
        Step(sp.Eq(dU, u_rate), "its amplitude solved for U'", solves=sp.Eq(div_amp * c, 0), by=(18,)),  # 19
        Step(sp.Eq(srr, sr_amp * c), "the mode in ṡ_rr", using=mode_p, by=(5, 1, 2, 3)),  # 20
        Step(  # 21
            sp.Eq(Sr, sr_amp),
            "the radial traction's amplitude",
            using=((Sr, srr / c), (srr, sr_amp * c)),
            by=(11, 20),
        ),
        Step(  # 22
            sp.Eq(Q, q_value),
            "solved for the pressure's amplitude Q, with U'",
            solves=sp.Eq(Sr, sr_amp),
            using=((dU, u_rate),),
            by=(21, 19),
        ),
        Step(sp.Eq(srt, st_amp * s), "the mode in ṡ_rθ", using=mode, by=(7, 1, 2)),  # 23
        Step(  # 24
            sp.Eq(St, st_amp),
            "the hoop traction's amplitude",
            using=((St, srt / s), (srt, st_amp * s)),
            by=(12, 23),
        ),
        Step(sp.Eq(dV, v_rate), "solved for V'", solves=sp.Eq(St, st_amp), by=(24,)),  # 25
        Step(  # 26
            sp.Eq(stt, hoop_amp * c),
            "the mode in ṡ_θθ (its amplitude is Θ in the documents' compact forms below)",
            using=mode_p,
            by=(6, 1, 2, 3),
        ),
        Step(  # 27
            sp.Eq(s_tr, shear_amp * s),
            "the mode in ṡ_θr (its amplitude is Ξ in the documents' compact forms below)",
            using=mode,
            by=(8, 1, 2),
        ),
        Step(  # 28
            sp.Eq(radial_amp * c, radial),
            "the tractions' amplitudes and the mode in the radial equilibrium",
            using=((srr, Sr * c), (s_tr, shear_amp * s), (stt, hoop_amp * c)),
            by=(11, 27, 26),
            display=sp.Eq(compact_r, radial),
        ),
        Step(  # 29
            sp.Eq(radial_amp * c, 0),
            "radial equilibrium in the mode",
            using=((radial_amp * c, radial), (radial, 0)),
            by=(28, 9),
            display=sp.Eq(compact_r, 0),
        ),
        Step(  # 30
            sp.Eq(dSr, sr_rate),
            "solved for Σ_r'",
            solves=sp.Eq(radial_amp * c, 0),
            by=(29,),
            display=sp.Eq(dSr, -(Sr - Theta + n * Xi) / r),
        ),
        Step(  # 31
            sp.Eq(hoop_eq_amp * s, hoop),
            "the tractions' amplitudes and the mode in the hoop equilibrium",
            using=((srt, St * s), (stt, hoop_amp * c), (s_tr, shear_amp * s)),
            by=(12, 26, 27),
            display=sp.Eq(compact_t, hoop),
        ),
        Step(  # 32
            sp.Eq(hoop_eq_amp * s, 0),
            "hoop equilibrium in the mode",
            using=((hoop_eq_amp * s, hoop), (hoop, 0)),
            by=(31, 10),
            display=sp.Eq(compact_t, 0),
        ),
        Step(  # 33
            sp.Eq(dSt, st_rate),
            "solved for Σ_θ'",
            solves=sp.Eq(hoop_eq_amp * s, 0),
            by=(32,),
            display=sp.Eq(dSt, (n * Theta - St - Xi) / r),
        ),
        Step(sp.Eq(*product_r), "the product rule", op="identity"),  # 34
        Step(sp.Eq(*product_t), "the product rule", op="identity"),  # 35
        Step(  # 36
            result,
            "the four rates, Q, V' and U' in r η' for η = (U, V, rΣ_r, rΣ_θ), with α, β, γ and κ",
            using=(
                product_r,
                product_t,
                (dSr, sr_rate),
                (dSt, st_rate),
                (Q, q_value),
                (dV, v_rate),
                (dU, u_rate),
                *definitions,
            ),
            by=(34, 35, 30, 33, 22, 25, 19, 13, 14, 15, 16),
            display=display,
        ),
    )
    return Derivation(
        title="The incremental equations of the pre-stressed tube in Stroh form",
        section="1.4.4",
        assumptions=(
            "An incompressible base state in plane strain whose principal axes are e_r, e_θ, with its "
            "incremental moduli A_1111, A_2222, A_1122, A_1212, A_2121, A_1221 (index 1 = r, 2 = θ) and "
            "its pressure p̄, functions of r: any isotropic energy, any growth that keeps those axes. The "
            "moduli have the major symmetry of a hyperelastic solid (A_2211 = A_1122, A_2112 = A_1221), "
            "and A_1212 ≠ 0.",
            "Increments of one circumferential mode n: u = (U(r) cos nθ, V(r) sin nθ), ṗ = Q(r) cos nθ.",
        ),
        steps=steps,
        result=result,
        display=display,
        printed=None,
        verdict="derived",
        note="Not in the chapter: the equations of its closing stability analysis (mucosal folding), in "
        "the form of Moulton and Goriely (2011), with the tractions as unknowns. G1 = [[−1, −n], [nβ/α, "
        "β/α]], G2 = diag(0, 1/α), G3 = [[κ + n²γ, n(κ + γ)], [n(κ + γ), n²κ + γ]] is symmetric, and "
        "the fourth block is −G1 transposed. No derivative of a modulus appears, and η is continuous "
        "where two layers meet: a face is free where rΣ_r = rΣ_θ = 0 (a face unloaded in the base "
        "state too; a pressure on it would add terms) and held where U = V = 0. For a "
        "neo-Hookean layer α = µb_r, β = p̄, γ = µb_θ − p̄²/(µb_r) and κ = µ(b_r + b_θ) + 2p̄. The "
        "folding analysis solves the same increments in the state (U, V, V', Q) from its own "
        "derivation; the second check compares the two.",
        checks=(
            _check(
                "the Stroh system substituted into the primitive equations: at a point r₀ the state η, "
                "η' = Gη/r and η'' (from G and its derivative, for moduli drawn as quadratics in r), "
                "the fields u_r, u_θ of its Taylor polynomials, ṗ from the law for ṡ_rr = Σ_r cos nθ, "
                "then div u, the hoop traction against Σ_θ sin nθ and both parts of div ṡ by mpmath's "
                "numerical derivatives in r and θ, at 30 digits: the largest residual, relative to "
                "the terms' size",
                _run_field,
                {"r0": (0.5, 2.0), "n": (2.0, 12.0), "theta": (0.1, 1.4)},
                tolerance=1e-25,
                precision="mpmath",
                draws=2,
            ),
            _check(
                "the critical growth of a grown neo-Hookean bilayer tube (mode n, outer face held) from "
                "the Stroh system alone, η carried through both layers by SciPy's ODE integration of its "
                "2-compound from the bore's free face, the root of the outer face's 2×2 minor of U and V by "
                "Brent's method, against folding's own g_cr, Chebyshev collocation of the "
                "folding analysis' separately derived equations in (U, V, V', Q)",
                _run_folding,
                {"H": (1.1, 1.4), "mu_ratio": (0.5, 4.0), "n": (3.0, 8.0)},
                tolerance=1e-9,
                draws=2,
            ),
        ),
    )


# ------------------------------------------------------------------------------------- the twins
def _compiled(module: str = "numpy", d: Derivation | None = None) -> Callable[..., Any]:
    """G of the record (the registry's, or ``d``: a check's record, a mutant's perhaps) as a function
    of (n, A_1111, …, A_1221, p̄) in ``module`` (numpy or mpmath): read from the result's right side,
    r η' = G η, as its Jacobian in η, with α, β, γ and κ as the record's own steps define them."""
    d = chapter["T.12"] if d is None else d
    combinations = (alpha_stroh, beta_stroh, gamma_stroh, kappa_stroh)
    definitions = tuple(
        (step.relation.lhs, step.relation.rhs)
        for step in d.steps
        if isinstance(step.relation, sp.Equality) and step.relation.lhs in combinations
    )
    return _compile(d.result, definitions, module)


@cache
def _compile(result: sp.Basic, definitions: tuple[tuple[sp.Basic, sp.Basic], ...], module: str) -> Callable:
    placeholders = sp.symbols("e1:5")
    state = {U_mode(r): placeholders[0], V_mode(r): placeholders[1]}
    state |= {Sigma_r(r): placeholders[2] / r, Sigma_t(r): placeholders[3] / r}
    matrix = sp.Matrix(result.rhs.doit()).xreplace(state).jacobian(placeholders)
    moduli = sp.symbols("a1:7")
    pbar = sp.Symbol("p")
    plain = {f(r): x for f, x in zip(A_moduli, moduli, strict=True)} | {pbar_of(r): pbar}
    named = {symbol: value.xreplace(plain) for symbol, value in definitions}
    for _ in range(len(named) + 1):  # γ is written with β and α: until none is left
        matrix = matrix.xreplace(named)
    leftover = matrix.free_symbols & set(named) | (matrix.free_symbols - {n_fold, *moduli, pbar})
    if leftover:
        raise RuntimeError(f"T.12's G has symbols its steps do not define: {sorted(map(str, leftover))}")
    return lambdified((n_fold, *moduli, pbar), sp.simplify(matrix).tolist(), module)


def stroh_matrix(n: float, moduli: Sequence[float], pbar: float) -> np.ndarray:
    """G of the Stroh form r η' = G η, η = (U, V, rΣ_r, rΣ_θ), at one radius (T.12).

    Parameters
    ----------
    n : float
        The mode cos nθ (the number of folds), n > 0.
    moduli : sequence of 6 floats
        The incremental moduli A_1111, A_2222, A_1122, A_1212, A_2121, A_1221 at the radius (index
        1 = r, 2 = θ); A_1212 > 0.
    pbar : float
        The base state's pressure p̄ at the radius.

    Returns
    -------
    numpy.ndarray
        The 4×4 matrix G.
    """
    values = [float(x) for x in moduli]
    if len(values) != 6 or not all(math.isfinite(x) for x in values):
        raise ValueError(f"moduli must be six finite numbers (A_1111 … A_1221), got {moduli!r}")
    if not values[3] > 0:
        raise ValueError(
            f"moduli[3] = A_1212 must be > 0 (the shear modulus across r = const), got {values[3]}"
        )
    if not (math.isfinite(float(n)) and float(n) > 0):
        raise ValueError(f"n must be a number > 0 (the mode cos nθ), got {n!r}")
    if not math.isfinite(float(pbar)):
        raise ValueError(f"pbar must be a finite number, got {pbar!r}")
    return np.array(_compiled()(float(n), *values, float(pbar)), dtype=float)


# ------------------------------------------------------------------------------------- the checks
def _run_field(d: Derivation, p: Mapping[str, float]) -> Residual:
    """The Stroh system's jets at r₀ in the primitive field equations (30 digits): see the check."""
    r0, n, th0 = (mpmath.mpf(p[k]) for k in ("r0", "n", "theta"))
    with mpmath.workdps(30):
        rng = np.random.default_rng(int(1e6 * float(p["r0"])))
        # the six moduli and p̄ as quadratics in r about r₀ (A_1212 kept positive)
        coefficients = [[mpmath.mpf(float(x)) for x in rng.uniform(-1.0, 1.0, 3)] for _ in range(7)]
        coefficients[3][0] = mpmath.mpf(1.5) + abs(coefficients[3][0])

        def field(i: int) -> Callable[[Any], Any]:
            a, b, c = coefficients[i]
            return lambda x: a + b * (x - r0) + c * (x - r0) ** 2

        moduli = [field(i) for i in range(6)]
        pbar = field(6)
        compiled = _compiled("mpmath", d)

        def g_at(x: Any) -> Any:
            return mpmath.matrix(compiled(n, *(m(x) for m in moduli), pbar(x)))

        eta0 = mpmath.matrix([mpmath.mpf(float(x)) for x in rng.uniform(-1.0, 1.0, 4)])
        rate = g_at(r0) * eta0 / r0
        dg = mpmath.matrix(4, 4)
        for i in range(4):
            for j in range(4):
                dg[i, j] = mpmath.diff(lambda x, i=i, j=j: g_at(x)[i, j], r0)
        second = (dg * eta0 + g_at(r0) * rate) / r0 - g_at(r0) * eta0 / r0**2

        def taylor(k: int) -> Callable[[Any], Any]:
            return lambda x: eta0[k] + rate[k] * (x - r0) + second[k] * (x - r0) ** 2 / 2

        U, V, rSr, rSt = (taylor(k) for k in range(4))
        a1, a2, a3, a4, a5, a6 = moduli

        def ur(x: Any, t: Any) -> Any:
            return U(x) * mpmath.cos(n * t)

        def ut(x: Any, t: Any) -> Any:
            return V(x) * mpmath.sin(n * t)

        def d(f: Callable[..., Any], x: Any, t: Any, order: tuple[int, int]) -> Any:
            return mpmath.diff(f, (x, t), order)

        def dilation(x: Any, t: Any) -> Any:  # (∂_θ u_θ + u_r)/r
            return (d(ut, x, t, (0, 1)) + ur(x, t)) / x

        def rotation(x: Any, t: Any) -> Any:  # (∂_θ u_r − u_θ)/r
            return (d(ur, x, t, (0, 1)) - ut(x, t)) / x

        def pdot(x: Any, t: Any) -> Any:  # the law for ṡ_rr with ṡ_rr = Σ_r cos nθ
            law = (a1(x) + pbar(x)) * d(ur, x, t, (1, 0)) + a3(x) * dilation(x, t)
            return law - rSr(x) / x * mpmath.cos(n * t)

        def s11(x: Any, t: Any) -> Any:
            return (a1(x) + pbar(x)) * d(ur, x, t, (1, 0)) + a3(x) * dilation(x, t) - pdot(x, t)

        def s22(x: Any, t: Any) -> Any:
            return a3(x) * d(ur, x, t, (1, 0)) + (a2(x) + pbar(x)) * dilation(x, t) - pdot(x, t)

        def s12(x: Any, t: Any) -> Any:
            return a4(x) * d(ut, x, t, (1, 0)) + (a6(x) + pbar(x)) * rotation(x, t)

        def s21(x: Any, t: Any) -> Any:
            return a5(x) * rotation(x, t) + (a6(x) + pbar(x)) * d(ut, x, t, (1, 0))

        terms = {
            "div u": (d(ur, r0, th0, (1, 0)), dilation(r0, th0)),
            "hoop traction": (s12(r0, th0), -rSt(r0) / r0 * mpmath.sin(n * th0)),
            "radial": (
                mpmath.diff(lambda x: s11(x, th0), r0),
                mpmath.diff(lambda t: s21(r0, t), th0) / r0,
                (s11(r0, th0) - s22(r0, th0)) / r0,
            ),
            "hoop": (
                mpmath.diff(lambda x: s12(x, th0), r0),
                mpmath.diff(lambda t: s22(r0, t), th0) / r0,
                (s12(r0, th0) + s21(r0, th0)) / r0,
            ),
        }
        size = max(abs(sum(parts)) / max(abs(x) for x in parts) for parts in terms.values())
    return Residual(size, mpmath.mpf(0))


def _minor_condition(layers: Sequence[Any], n: int, d: Derivation) -> float:
    """The outer face's minor U ∧ V of the two bore-free solutions of r η' = G η (held outer face),
    carried by the 2-compound through every layer (η continuous at the interfaces), normalised."""
    from scipy.integrate import solve_ivp

    from ._plane import _PAIRS, _compound

    compiled = _compiled("numpy", d)

    def g(x: float, layer: Any) -> np.ndarray:
        values = layer.coefficients(x)
        return np.array(compiled(n, *values[:7]), dtype=float) / x

    phi = np.zeros(6)
    phi[_PAIRS.index((0, 1))] = 1.0  # η = (1, 0, 0, 0) ∧ (0, 1, 0, 0): free tractions at the bore
    for layer in layers:
        for low, high in pairwise(np.linspace(layer.inner, layer.outer, 3)):
            solution = solve_ivp(
                lambda x, v, layer=layer: _compound(g(x, layer)) @ v,
                (low, high),
                phi,
                method="DOP853",
                rtol=1e-11,
                atol=1e-14,
            )
            phi = solution.y[:, -1] / np.linalg.norm(solution.y[:, -1])
    return float(phi[_PAIRS.index((0, 1))])


def _run_folding(d: Derivation, p: Mapping[str, float]) -> tuple[float, float]:
    """g_cr from the Stroh system by shooting, against folding's collocation (see the check)."""
    from scipy.optimize import brentq

    from .wrinkling import _base, folding

    n = round(p["n"])
    tube = folding(1.0, p["H"], 2.0, mu_inner=p["mu_ratio"], outer_face="fixed", modes=[n])
    target = tube.critical(n)

    def condition(g: float) -> float:
        return _minor_condition(_base(tube, g)[0], n, d)

    # a bracket of ±1e-6 about folding's root: a G that puts its own root elsewhere has no sign
    # change there and fails the check
    low, high = target * (1 - 1e-6), target * (1 + 1e-6)
    return float(brentq(condition, low, high, xtol=1e-14, rtol=1e-13)), target
