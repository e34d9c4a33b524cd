"""Shared by the growth-law records: the symbols of the material point and the uniaxial law."""

from __future__ import annotations

import math
from functools import cache

import sympy as sp

from ..._derivation import chapter
from ...symbols import (
    _symbol,
    alpha,
    mu,
    sigma,
)

_INF = math.inf

# --- symbols of the material point -----------------------------------------------------------------
gamma = _symbol("g", r"g", "g", positive=True)  #: growth stretch of the material point, G = diag(g, 1, 1)
g_dot = _symbol("g_dot", r"\dot{g}", "ġ", real=True)  #: its rate
T11 = _symbol("T11", r"T_{11}", "T11", real=True)  #: the axial Cauchy stress
#: initial growth stretch
gamma_0 = _symbol("gamma_0", r"g_0", "g₀", positive=True, meaning="initial growth stretch g0 > 0")
gamma_inf = _symbol("gamma_inf", r"g_{\infty}", "g∞", positive=True)  #: growth stretch at t → ∞
sigma_inf = _symbol("sigma_inf", r"T_{11}(\infty)", "T11(∞)", real=True)  #: axial stress at t → ∞
sigma_star0 = _symbol("sigma_star0", r"t^{*}_0", "t*₀", positive=True)  #: initial target stress (Taber)
k_target = _symbol("k_target", r"b", "b", real=True)  #: rate of the target stress (Taber's 𝔹)
k_E = _symbol("k_E", r"k_E", "k_E", real=True)  #: rate constant of the Eshelby law (any sign)
e_star = _symbol("e_star", r"e^{*}", "e*", real=True)  #: homeostatic Eshelby stress E*11
conserved = _symbol("C_T", r"C_T", "C_T", real=True)  #: Taber's conserved quantity
phi_p = _symbol("phi_p", r"\phi", "φ", positive=True)  #: area fraction of the active layer
mu_p = _symbol("mu_p", r"\mu_p", "µ_p", positive=True)  #: modulus of the passive layer
load_bar = _symbol("sigma_bar", r"\bar{\sigma}", "σ̄", real=True)  #: mean axial stress carried by the layers
e_diff = _symbol("dE11", r"E_{11} - E^{*}_{11}", "E11 − E*11", real=True)
t_1, t_1s = _symbol("t1", "t_1", "t1", real=True), _symbol("t1_star", r"t^{*}_1", "t1*", real=True)
W_, W_s = _symbol("W", "W", "W", real=True), _symbol("W_star", r"W^{*}", "W*", real=True)
remainder = _symbol("R_E", r"R_E", "R", real=True)  #: (E − E*) + (T − T*) per diagonal entry
eps = sp.symbols("epsilon1:3", real=True)
eps_s = sp.symbols("epsilon1_star epsilon2_star", real=True)
_h = sp.Symbol("h", positive=True)
_T_STAR_DOT = _symbol("t_star_dot", r"\dot{t}^{*}", "ṫ*", real=True)  #: rate of the target stress
_F_DOT = _symbol("f_dot", r"\dot{f}", "ḟ", real=True)  #: rate of f = T11 − t*

_NEO = mu * (alpha**2 - 1 / alpha)  # §1.2's uniaxial law, W = µ/2 (I1 − 3)
_NEO_ESHELBY = mu / 2 * (alpha**2 + 2 / alpha - 3) - _NEO  # E11 = W − T11 on the uniaxial path


@cache
def _root(stress: sp.Symbol, modulus: sp.Symbol = mu) -> sp.Basic:
    """The positive root α of µ(α² − 1/α) = stress: the verified closed form of (1.2b)."""
    return chapter["1.2b"].result.rhs.subs({sigma: stress, mu: modulus}, simultaneous=True)
