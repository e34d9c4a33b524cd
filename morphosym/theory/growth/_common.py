"""Shared by the growth-law records: the symbols of the material point and the uniaxial law."""

from __future__ import annotations

import math
from functools import cache

import sympy as sp

from ..._derivation import chapter
from ...symbols import _F_DOT as _F_DOT
from ...symbols import _T_STAR_DOT as _T_STAR_DOT
from ...symbols import T11 as T11
from ...symbols import W_ as W_
from ...symbols import W_s as W_s
from ...symbols import _h as _h
from ...symbols import (
    _symbol,
    alpha,
    mu,
    sigma,
)
from ...symbols import conserved as conserved
from ...symbols import e_diff as e_diff
from ...symbols import e_star as e_star
from ...symbols import g_dot as g_dot
from ...symbols import gamma_0 as gamma_0
from ...symbols import gamma_inf as gamma_inf
from ...symbols import k_E as k_E
from ...symbols import k_target as k_target
from ...symbols import load_bar as load_bar
from ...symbols import mu_p as mu_p
from ...symbols import phi_p as phi_p
from ...symbols import remainder as remainder
from ...symbols import sigma_inf as sigma_inf
from ...symbols import sigma_star0 as sigma_star0
from ...symbols import t_1 as t_1
from ...symbols import t_1s as t_1s

_INF = math.inf

# --- symbols of the material point -----------------------------------------------------------------
gamma = _symbol("g", r"g", "g", positive=True)  #: growth stretch of the material point, G = diag(g, 1, 1)
eps = sp.symbols("epsilon1:3", real=True)
eps_s = sp.symbols("epsilon1_star epsilon2_star", real=True)

_NEO = mu * (alpha**2 - 1 / alpha)  # §1.2's uniaxial law, W = µ/2 (I1 − 3)
_NEO_ESHELBY = mu / 2 * (alpha**2 + 2 / alpha - 3) - _NEO  # E11 = W − T11 on the uniaxial path


@cache
def _root(stress: sp.Symbol, modulus: sp.Symbol = mu) -> sp.Basic:
    """The positive root α of µ(α² − 1/α) = stress: the verified closed form of (1.2b)."""
    return chapter["1.2b"].result.rhs.subs({sigma: stress, mu: modulus}, simultaneous=True)
