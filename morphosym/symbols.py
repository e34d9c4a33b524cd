"""Every chapter symbol, defined once, with its assumptions and its LaTeX name.

The SymPy names are ASCII (``sigma_star``); the chapter's notation (``\\sigma^{*}``) lives in
:data:`LATEX_NAMES` and the terminal rendering (``σ*``) in :data:`UNICODE_NAMES`. Assumptions follow
the chapter: moduli, stretches and lengths are positive, stresses are real, time is non-negative.
"""

from __future__ import annotations

import sympy as sp

LATEX_NAMES: dict[sp.Symbol, str] = {}
UNICODE_NAMES: dict[sp.Symbol, str] = {}


def _symbol(name: str, latex: str, unicode: str, **assumptions: bool) -> sp.Symbol:
    symbol = sp.Symbol(name, **assumptions)
    LATEX_NAMES[symbol] = latex
    UNICODE_NAMES[symbol] = unicode
    return symbol


# --- positions, lengths, time -------------------------------------------------------------------
S0 = _symbol("S0", r"S_0", "S₀", positive=True)  #: initial reference arc length
s = _symbol("s", r"s", "s", positive=True)  #: current arc length
S_a = _symbol("S_a", r"S_{a}", "Sₐ", positive=True)  #: material point at the growth-zone boundary
L0 = _symbol("L0", r"L_0", "L₀", positive=True)  #: initial length of the rod
l = _symbol("l", r"l", "l", positive=True)  # noqa: E741 (the chapter's name) current length
a = _symbol("a", r"a", "a", positive=True)  #: length of the growth zone (tip growth)
t = _symbol("t", r"t", "t", nonnegative=True)  #: time
dt = _symbol("dt", r"\Delta t", "Δt", positive=True)  #: time step of the discrete process
t_a = _symbol("t_a", r"t_{a}", "tₐ", real=True)  #: time at which the rod outgrows the growth zone
t_i = _symbol("t_i", r"t_{i}", "tᵢ", nonnegative=True)  #: time of step i
t_prev = _symbol("t_prev", r"t_{i-1}", "tᵢ₋₁", nonnegative=True)  #: time of step i - 1
dl = _symbol("dl", r"\Delta l", "Δl", real=True)  #: extension of the rod in one step

# --- stretches -----------------------------------------------------------------------------------
lambda_ = _symbol("lambda", r"\lambda", "λ", positive=True)  #: geometric stretch (1.1)
alpha = _symbol("alpha", r"\alpha", "α", positive=True)  #: elastic stretch
gamma = _symbol("gamma", r"\gamma", "γ", positive=True)  #: growth stretch
alpha_star = _symbol("alpha_star", r"\alpha^{*}", "α*", positive=True)  #: equilibrium stretch
gamma_star = _symbol("gamma_star", r"\gamma^{*}", "γ*", positive=True)  #: equilibrium growth
gamma_i = _symbol("gamma_i", r"\gamma_{i}", "γᵢ", positive=True)  #: growth at step i
gamma_prev = _symbol("gamma_prev", r"\gamma_{i-1}", "γᵢ₋₁", positive=True)  #: growth at step i-1
#: stretch of the growth zone over one step, the chapter's ds_{i+1}/ds_i (1.5)
step_stretch = _symbol("step_stretch", r"\frac{\partial s_{i+1}}{\partial s_{i}}", "∂sᵢ₊₁/∂sᵢ", positive=True)

# --- stresses and material constants -------------------------------------------------------------
sigma = _symbol("sigma", r"\sigma", "σ", real=True)  #: Cauchy stress of the rod
sigma_star = _symbol("sigma_star", r"\sigma^{*}", "σ*", real=True)  #: homeostatic stress (1.20)
E = _symbol("E", r"E", "E", positive=True)  #: Young's modulus
mu = _symbol("mu", r"\mu", "µ", positive=True)  #: neo-Hookean modulus
k = _symbol("k", r"k", "k", positive=True)  #: growth rate constant

# --- rates ---------------------------------------------------------------------------------------
alpha_dot = _symbol("alpha_dot", r"\dot{\alpha}", "α̇", real=True)  #: dα/dt
gamma_dot = _symbol("gamma_dot", r"\dot{\gamma}", "γ̇", real=True)  #: dγ/dt
l_dot = _symbol("l_dot", r"\dot{l}", "l̇", real=True)  #: dl/dt
#: growth rate of a small perturbation of the equilibrium α* (linear stability of (1.21))
omega = _symbol("omega", r"\omega", "ω", real=True)

# --- unknown functions used inside derivations ---------------------------------------------------
s_of = sp.Function("s", positive=True)  #: s(S0) or s(S0, t)
gamma_of = sp.Function("gamma", positive=True)  #: γ(t)
alpha_of = sp.Function("alpha", positive=True)  #: α(t)
sigma_of = sp.Function("sigma", real=True)  #: σ(t)
l_of = sp.Function("l", positive=True)  #: l(t)
G_of = sp.Function("G")  #: growth function of (1.3)

__all__ = [name for name, value in dict(globals()).items() if isinstance(value, sp.Symbol)] + [
    "LATEX_NAMES",
    "UNICODE_NAMES",
    "s_of",
    "gamma_of",
    "alpha_of",
    "sigma_of",
    "l_of",
    "G_of",
]
