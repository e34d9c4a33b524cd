"""Every chapter symbol, defined once, with its assumptions and its LaTeX name.

The SymPy names are ASCII (``sigma_star``); the chapter's notation (``\\sigma^{*}``) lives in
:data:`LATEX_NAMES` and the terminal rendering (``σ*``) in :data:`UNICODE_NAMES`. Assumptions follow
the chapter: moduli, stretches and lengths are positive, stresses are real, time is non-negative.
"""

from __future__ import annotations

import sympy as sp

LATEX_NAMES: dict[sp.Symbol, str] = {}
UNICODE_NAMES: dict[sp.Symbol, str] = {}
#: what a symbol means, in a few words, for the error messages of the parameters it becomes
MEANINGS: dict[sp.Symbol, str] = {}


def _symbol(name: str, latex: str, unicode: str, *, meaning: str = "", **assumptions: bool) -> sp.Symbol:
    """A chapter symbol with its assumptions, its typeset names and (optionally) its meaning: the
    assumptions give the admissible range of a parameter made from it (positive: (0, inf),
    nonnegative: [0, inf), real: any), the meaning its words (:meth:`morphosym.Parameter.of`)."""
    symbol = sp.Symbol(name, **assumptions)
    LATEX_NAMES[symbol] = latex
    UNICODE_NAMES[symbol] = unicode
    if meaning:
        MEANINGS[symbol] = meaning
    return symbol


#: a function's terminal rendering where SymPy's own is poor (``Sigma_theta`` as Σ_θ), by its name
FUNCTION_UNICODE: dict[str, str] = {}


def _function(name: str, unicode: str, **assumptions: bool) -> type[sp.Function]:
    """An undefined function of the chapter (``Sigma_theta(r)``) with its terminal rendering (Σ_θ);
    SymPy's LaTeX of the name (``\\Sigma_{\\theta}``) is kept."""
    FUNCTION_UNICODE[name] = unicode
    return sp.Function(name, **assumptions)


def _entries(name: str, latex: str, unicode: str) -> tuple[sp.Symbol, ...]:
    """The nine real entries of a general 3×3 matrix, row by row: ``G11`` … ``G33``, each a parameter
    meaning "entry G11 (any real)"."""
    return tuple(
        _symbol(
            f"{name}{i}{j}",
            f"{latex}_{{{i}{j}}}",
            f"{unicode}{i}{j}",
            real=True,
            meaning=f"entry {name}{i}{j} (any real)",
        )
        for i in range(1, 4)
        for j in range(1, 4)
    )


# --- positions, lengths, time -------------------------------------------------------------------
S0 = _symbol("S0", r"S_0", "S₀", positive=True)  #: initial reference arc length
s = _symbol("s", r"s", "s", positive=True)  #: current arc length
S_a = _symbol("S_a", r"S_{a}", "Sₐ", positive=True)  #: material point at the growth-zone boundary
#: initial length of the rod
L0 = _symbol("L0", r"L_0", "L₀", positive=True, meaning="initial length L0 > 0")
#: current length (the chapter's name)
l = _symbol("l", r"l", "l", positive=True, meaning="front position l > 0")  # noqa: E741
a = _symbol("a", r"a", "a", positive=True)  #: length of the growth zone (tip growth)
t = _symbol("t", r"t", "t", nonnegative=True, meaning="time t >= 0")  #: time
#: time step of the discrete process
dt = _symbol("dt", r"\Delta t", "Δt", positive=True, meaning="time step dt > 0")
t_a = _symbol("t_a", r"t_{a}", "tₐ", real=True)  #: time at which the rod outgrows the growth zone
t_i = _symbol("t_i", r"t_{i}", "tᵢ", nonnegative=True)  #: time of step i
t_prev = _symbol("t_prev", r"t_{i-1}", "tᵢ₋₁", nonnegative=True)  #: time of step i - 1
dl = _symbol("dl", r"\Delta l", "Δl", real=True)  #: extension of the rod in one step

# --- stretches -----------------------------------------------------------------------------------
lambda_ = _symbol("lambda", r"\lambda", "λ", positive=True)  #: geometric stretch (1.1)
#: elastic stretch
alpha = _symbol("alpha", r"\alpha", "α", positive=True, meaning="elastic stretch alpha > 0")
gamma = _symbol("gamma", r"\gamma", "γ", positive=True, meaning="growth stretch gamma > 0")  #: growth stretch
#: equilibrium stretch
alpha_star = _symbol(
    "alpha_star", r"\alpha^{*}", "α*", positive=True, meaning="equilibrium stretch alpha_star > 0"
)
gamma_star = _symbol("gamma_star", r"\gamma^{*}", "γ*", positive=True)  #: equilibrium growth
gamma_i = _symbol("gamma_i", r"\gamma_{i}", "γᵢ", positive=True)  #: growth at step i
gamma_prev = _symbol("gamma_prev", r"\gamma_{i-1}", "γᵢ₋₁", positive=True)  #: growth at step i-1
#: stretch of the growth zone over one step, the chapter's ds_{i+1}/ds_i (1.5)
step_stretch = _symbol("step_stretch", r"\frac{\partial s_{i+1}}{\partial s_{i}}", "∂sᵢ₊₁/∂sᵢ", positive=True)

# --- stresses and material constants -------------------------------------------------------------
sigma = _symbol("sigma", r"\sigma", "σ", real=True)  #: Cauchy stress of the rod
sigma_star = _symbol("sigma_star", r"\sigma^{*}", "σ*", real=True)  #: homeostatic stress (1.20)
E = _symbol("E", r"E", "E", positive=True, meaning="Young's modulus E > 0")  #: Young's modulus
mu = _symbol("mu", r"\mu", "µ", positive=True, meaning="modulus mu > 0")  #: neo-Hookean modulus
k = _symbol("k", r"k", "k", positive=True)  #: growth rate constant
#: the modulus of the walls' public functions: E (Hooke) or µ (neo-Hookean)
walls_modulus = _symbol(
    "modulus", "modulus", "modulus", positive=True, meaning="E for 'hooke', mu for 'neo-hookean', > 0"
)

# --- rates ---------------------------------------------------------------------------------------
alpha_dot = _symbol("alpha_dot", r"\dot{\alpha}", "α̇", real=True)  #: dα/dt
gamma_dot = _symbol("gamma_dot", r"\dot{\gamma}", "γ̇", real=True)  #: dγ/dt
l_dot = _symbol("l_dot", r"\dot{l}", "l̇", real=True)  #: dl/dt
#: slope of the law at α*
sigma_prime = _symbol(
    "sigma_prime", r"\sigma'(\alpha^{*})", "σ'(α*)", positive=True, meaning="slope of the law at α* > 0"
)
#: growth rate of a small perturbation of the equilibrium α* (linear stability of (1.21))
omega = _symbol("omega", r"\omega", "ω", real=True)

# --- tumour growth (§1.2.3, §1.2.5) --------------------------------------------------------------
#: nutrient concentration
u = _symbol("u", r"u", "u", nonnegative=True, meaning="nutrient concentration u >= 0")
#: nutrient concentration of the bath (1D)
u0 = _symbol("u0", r"u_0", "u₀", positive=True, meaning="bath concentration u0 > 0")
#: nutrient concentration of the bath (sphere)
U_b = _symbol("U_b", r"U_b", "U_b", positive=True, meaning="bath concentration U_b > 0")
kappa = _symbol("kappa", r"\kappa", "κ", positive=True)  #: growth per unit nutrient intake (1.6)
#: diffusion coefficient of the nutrient
D = _symbol("D", r"D", "D", positive=True, meaning="diffusion coefficient D > 0")
#: nutrient uptake per unit length or volume
Q = _symbol("Q", r"Q", "Q", positive=True, meaning="nutrient uptake Q > 0")
#: current position (integration variable)
x = _symbol("x", r"x", "x", nonnegative=True, meaning="position x >= 0")
S = _symbol("S", r"S", "S", positive=True)  #: grown (stress-free) reference arc length
#: initial position of the tumour's forefront
l0 = _symbol("l0", r"l_0", "l₀", positive=True, meaning="initial front position l0 > 0")
t_cr = _symbol("t_cr", r"t_{\mathrm{cr}}", "t_cr", real=True)  #: crossover time, l(t_cr) = a
r = _symbol("r", r"r", "r", positive=True)  #: current radius
R0 = _symbol("R0", r"R_0", "R₀", positive=True)  #: initial radius
b = _symbol("b", r"b", "b", positive=True)  #: current radius of the spherical tumour
b_cr = _symbol("b_cr", r"b_{\mathrm{cr}}", "b_cr", positive=True)  #: critical radius, u(0) = 0
rho = _symbol("rho", r"\rho", "ρ", positive=True)  #: radius of the necrotic core, b - a
b_dot = _symbol("b_dot", r"\dot{b}", "ḃ", real=True)  #: db/dt
#: dimensionless stress σ/|σ*| (1.23)
n = _symbol("n", r"n", "n", real=True, meaning="dimensionless stress n = sigma/|sigma*| (any real)")
#: distance from the tumour's centre to the wall
d = _symbol("d", r"d", "d", positive=True, meaning="distance to the wall d > 0")
L = _symbol("L", r"L", "L", positive=True)  #: grown reference length of the tumour (Phase 1)
L_t = _symbol("L_t", r"L_t", "L_t", positive=True)  #: grown reference length of the tumorous layer
#: grown reference length of the necrotic core
L_n = _symbol(
    "L_n", r"L_n", "L_n", nonnegative=True, meaning="reference length of the necrotic core L_n >= 0"
)
#: reference length of the healthy layer
L_h = _symbol("L_h", r"L_h", "L_h", positive=True, meaning="reference length of the healthy layer L_h > 0")
#: elastic stretch, tumorous tissue
alpha_t = _symbol(
    "alpha_t", r"\alpha_t", "αₜ", positive=True, meaning="stretch of the tumorous tissue alpha_t > 0"
)
#: elastic stretch, necrotic tissue
alpha_n = _symbol(
    "alpha_n", r"\alpha_n", "αₙ", positive=True, meaning="stretch of the necrotic tissue alpha_n > 0"
)
#: elastic stretch, healthy tissue
alpha_h = _symbol(
    "alpha_h", r"\alpha_h", "αₕ", positive=True, meaning="stretch of the healthy tissue alpha_h > 0"
)
#: the healthy tissue's stretch at the homeostatic stress, α_h(σ*)
alpha_h_star = _symbol(
    "alpha_h_star",
    r"\alpha_h(\sigma^{*})",
    "αₕ(σ*)",
    positive=True,
    meaning="healthy stretch at the homeostatic stress alpha_h(sigma*) > 0",
)
#: the rim width a = b − ρ of a sphere with a core (1.16c)
_RIM = _symbol("a_rim", "a", "a", positive=True)
#: the rates of regimes (i) (no core) and (iii) (a necrotic core) of Fig 1.3
_RATE_I = _symbol("bdot_i", r"\dot{b}_{\mathrm{i}}", "ḃ_i", real=True)
_RATE_III = _symbol("bdot_iii", r"\dot{b}_{\mathrm{iii}}", "ḃ_iii", real=True)
_MAGNITUDE = _symbol("|sigma*|", r"|\sigma^{*}|", "|σ*|", positive=True)  #: |σ*|, with σ* = −|σ*| < 0 (1.23)
# the dimensional variables that (1.23) scales (their dimensionless counterparts keep the chapter's names)
_RATE_DIM = _symbol("Gamma_dot", r"\partial_{\hat t}\gamma", "∂γ/∂t̂", real=True)  #: ∂γ/∂t, dimensional t
_FRONT_DIM = _symbol("l_hat", r"\hat{l}", "l̂", positive=True)  #: the dimensional front
_X_DIM = _symbol("x_hat", r"\hat{x}", "x̂", nonnegative=True)  #: the dimensional position
#: the current lengths ℓ_n, ℓ_t, ℓ_h of the layers of the layered tumour (§1.2.5)
_LENGTH = {
    name: _symbol(f"ell_{name}", rf"\ell_{name}", f"ℓ_{name}", positive=True) for name in ("n", "t", "h")
}

# --- 3D constitutive laws (§1.3.3) ----------------------------------------------------------------
I1 = _symbol("I1", r"I_1", "I₁", positive=True)  #: first invariant of B = A Aᵀ (or C = Aᵀ A)
I2 = _symbol("I2", r"I_2", "I₂", positive=True)  #: second invariant
p_lagrange = _symbol("p", r"p", "p", real=True)  #: the Lagrange multiplier of incompressibility (1.48)
A11 = _symbol("A11", "A_{11}", "A₁₁", positive=True)  #: the axial entry of a diagonal A
A22 = _symbol("A22", "A_{22}", "A₂₂", positive=True)  #: a lateral entry of a diagonal A
W_1 = _symbol("W_1", "W_1", "W₁", real=True)  #: ∂W/∂I1

# --- 3D kinematics (§1.3.1, §1.3.2) ---------------------------------------------------------------
J = _symbol("J", r"J", "J", positive=True, meaning="J = det F > 0")  #: det F
J_A = _symbol("J_A", r"J_A", "J_A", positive=True, meaning="det A > 0")  #: det A
J_G = _symbol("J_G", r"J_G", "J_G", positive=True, meaning="det G > 0")  #: det G
#: current mass density (ρ in the chapter)
rho_mass = _symbol("rho_t", r"\rho", "ϱ", positive=True, meaning="density rho > 0")
#: virtual reference mass density
rho_r = _symbol("rho_r", r"\rho_r", "ϱ_r", positive=True, meaning="reference density rho_r > 0")
growth_rate = _symbol("gamma_m", r"\gamma", "γ", real=True)  #: volumetric growth rate of (1.37)
#: entries G_ij of the growth deformation gradient and of its rate, for identities on general matrices
G_entries = _entries("G", "G", "G")
G_dot_entries = _entries("Gd", r"\dot{G}", "Ġ")
A_entries = _entries("A", "A", "A")
A_dot_entries = _entries("Ad", r"\dot{A}", "Ȧ")
T_entries = _entries("T", "T", "T")
#: entries of the growth velocity gradient L_G = Ġ G⁻¹
L_entries = _entries("L", "L", "L")
stress_power_J = _symbol("JP", r"J\,\mathbf{T} : \dot{\mathbf{F}}\mathbf{F}^{-1}", "J T:ḞF⁻¹", real=True)

#: principal Cauchy stresses t_i and homeostatic targets t_i* of a diagonal T, T* (1.64)
principal_stresses = tuple(_symbol(f"t{i}", f"t_{i}", f"t{i}", real=True) for i in range(1, 4))
target_stresses = tuple(_symbol(f"t{i}_star", f"t_{i}^{{*}}", f"t{i}*", real=True) for i in range(1, 4))
dissipation = _symbol(
    "D_G", r"\mathbf{M}_r : \dot{\mathbf{G}}\mathbf{G}^{-1} + J_A\bar{\eta}", "M:ĠG⁻¹ + J_A η̄", real=True
)

# --- balance laws and the second law (§1.3.2) -----------------------------------------------------
#: absolute temperature
theta = _symbol("theta", r"\theta", "θ", positive=True, meaning="temperature theta > 0")
#: dθ/dt
theta_dot = _symbol("theta_dot", r"\dot{\theta}", "θ̇", real=True, meaning="temperature rate (any real)")
eta = _symbol("eta", r"\eta", "η", real=True, meaning="entropy density (any real)")  #: entropy density
eta_dot = _symbol("eta_dot", r"\dot{\eta}", "η̇", real=True)  #: dη/dt
eps_dot = _symbol("eps_dot", r"\dot{\varepsilon}", "ε̇", real=True)  #: rate of the internal energy density
psi_dot = _symbol("psi_dot", r"\dot{\psi}", "ψ̇", real=True)  #: rate of the free energy density ψ = ε − θη
stress_power = _symbol(
    "P_T",
    r"\mathbf{T} : \dot{\mathbf{F}}\mathbf{F}^{-1}",
    "T:ḞF⁻¹",
    real=True,
    meaning="stress power T:F'F^-1 (any real)",
)
#: volumetric heat source (radiation)
r_heat = _symbol("r_heat", r"r", "r", real=True, meaning="heat source r (any real)")
#: divergence of the heat flux
div_q = _symbol("div_q", r"\nabla\cdot\mathbf{q}", "∇·q", real=True, meaning="div q (any real)")
q_grad_theta = _symbol(
    "q_grad_theta", r"\mathbf{q}\cdot\nabla_x\theta", "q·∇θ", real=True, meaning="q . grad theta (any real)"
)
#: non-compliant energy source
eps_bar = _symbol(
    "eps_bar", r"\bar{\varepsilon}", "ε̄", real=True, meaning="non-compliant energy source (any real)"
)
#: non-compliant entropy source
eta_bar = _symbol("eta_bar", r"\bar{\eta}", "η̄", real=True, meaning="non-compliant entropy source (any real)")

# --- the local balance laws (§1.3.2): one component of the vector laws --------------------------
velocity = _symbol("v", r"v", "v", real=True)  #: a component of the velocity v
accel = _symbol("v_dot", r"\dot{v}", "v̇", real=True)  #: the material acceleration v̇
rho_dot = _symbol("rho_dot", r"\dot{\rho}", "ρ̇", real=True)  #: material rate of the density
div_v = _symbol("div_v", r"\nabla\cdot\mathbf{v}", "∇·v", real=True)  #: divergence of the velocity
#: body force density (a component)
b_force = _symbol("b_f", r"b", "b", real=True, meaning="body force component (any real)")
#: divergence of T (a component)
div_T = _symbol(
    "div_T", r"(\nabla\cdot\mathbf{T})", "(∇·T)", real=True, meaning="component of div T (any real)"
)
#: non-compliant momentum source (a component)
p_bar = _symbol(
    "p_bar", r"\bar{p}", "p̄", real=True, meaning="non-compliant momentum source component (any real)"
)
angular_residual = _symbol("m_1", r"m_1", "m₁", real=True)  #: first component of the local (1.42) residual
div_q_over_theta = _symbol(
    "div_q_over_theta",
    r"\nabla\cdot(\mathbf{q}/\theta)",
    "∇·(q/θ)",
    real=True,
    meaning="div(q/theta) (any real)",
)

# --- the growing tube (§1.4): Euler's column (T.8) ------------------------------------------------
A_tube = _symbol("A", "A", "A", positive=True, meaning="reference inner radius A > 0")
B_tube = _symbol("B", "B", "B", positive=True, meaning="reference outer radius B > A")
L_tube = _symbol("L", "L", "L", positive=True)  #: reference length of the tube (the same symbol as L)
P_cr = _symbol("P_cr", r"P_{\mathrm{cr}}", "P_cr", positive=True)  #: Euler's critical load
E_young = _symbol("E_young", "E", "E", positive=True)  #: small-strain Young's modulus, E = 3µ
I_area = _symbol("I_area", "I", "I", positive=True)  #: second moment of area of the section
S_area = _symbol("S_area", "S", "S", positive=True)  #: area of the section
epsilon_cr = _symbol("epsilon_cr", r"\varepsilon_{\mathrm{cr}}", "ε_cr", positive=True)  #: critical strain

# --- the growing tube (§1.4): Wilkes' solution of the compressed tube (T.8a) ------------------------
b_lateral = _symbol("b_1", "b_1", "b₁", positive=True)  #: B_rr = B_θθ of the compressed tube, 1/λ
b_axial = _symbol("b_3", "b_3", "b₃", positive=True)  #: B_zz of the compressed tube, λ²
eta_wilkes = _symbol("eta", r"\eta", "η", positive=True)  #: √(b₃/b₁), the shear potentials' scale
k_axial = _symbol("k", "k", "k", positive=True)  #: the axial wavenumber π/(λL) of the Euler mode
C_wilkes = tuple(_symbol(f"C{i}", f"C_{i}", f"C{i}", real=True) for i in range(1, 7))  #: the amplitudes
P_of = sp.Function("P")  #: the radial part of the incremental pressure, ṗ = P(r) cos θ sin kz
Psi_of = sp.Function("Psi")  #: the radial part of the potential ψ = Ψ(r) sin θ sin kz
Omega_of = sp.Function("Omega")  #: the radial part of the potential ω = Ω(r) cos θ cos kz
chi_of = sp.Function("chi")  #: the radial part of the potential χ = X(r) cos θ sin kz
U_of = sp.Function("U")  #: the radial displacement's part, u_r = U(r) cos θ sin kz

# --- the growing tube (§1.4): the two-layer column (T.9) ---------------------------------------------
H_tube = _symbol("H", "H", "H", positive=True, meaning="reference interface radius A < H < B")
mu_in = _symbol("mu_i", r"\mu_i", "µ_i", positive=True, meaning="shear modulus of the inner layer µ_i > 0")
mu_out = _symbol("mu_o", r"\mu_o", "µ_o", positive=True, meaning="shear modulus of the outer layer µ_o > 0")
E_in = _symbol("E_i", "E_i", "E_i", positive=True)  #: the inner layer's Young's modulus, 3µ_i
E_out = _symbol("E_o", "E_o", "E_o", positive=True)  #: the outer layer's Young's modulus, 3µ_o
I_in = _symbol("I_i", "I_i", "I_i", positive=True)  #: the inner annulus' second moment of area
I_out = _symbol("I_o", "I_o", "I_o", positive=True)  #: the outer annulus' second moment of area
S_in = _symbol("S_i", "S_i", "S_i", positive=True)  #: the inner annulus' area
S_out = _symbol("S_o", "S_o", "S_o", positive=True)  #: the outer annulus' area

# --- the growth laws on a material point (§1.3.4) ----------------------------------------------------
g_dot = _symbol("g_dot", r"\dot{g}", "ġ", real=True)  #: its rate
T11 = _symbol("T11", r"T_{11}", "T₁₁", real=True)  #: the axial Cauchy stress (the entry T_entries[0])
T22 = _symbol("T22", r"T_{22}", "T₂₂", real=True)  #: a lateral entry of the Cauchy stress (T_entries[4])
#: initial growth stretch
gamma_0 = _symbol("gamma_0", r"g_0", "g₀", positive=True, meaning="initial growth stretch g0 > 0")
gamma_inf = _symbol("gamma_inf", r"g_{\infty}", "g∞", positive=True)  #: growth stretch at t → ∞
sigma_inf = _symbol("sigma_inf", r"T_{11}(\infty)", "T11(∞)", real=True)  #: axial stress at t → ∞
#: initial target stress (Taber)
sigma_star0 = _symbol(
    "sigma_star0", r"t^{*}_0", "t*₀", positive=True, meaning="initial target stress t*0 > 0"
)
k_target = _symbol("k_target", r"b", "b", real=True)  #: rate of the target stress (Taber's 𝔹)
#: rate constant of the Eshelby law (any sign)
k_E = _symbol("k_E", r"k_E", "k_E", real=True, meaning="Eshelby rate constant k_E (any real)")
#: homeostatic Eshelby stress E*11
e_star = _symbol("e_star", r"e^{*}", "e*", real=True, meaning="homeostatic Eshelby stress e* (any real)")
conserved = _symbol("C_T", r"C_T", "C_T", real=True)  #: Taber's conserved quantity
phi_p = _symbol("phi_p", r"\phi", "φ", positive=True)  #: area fraction of the active layer
#: modulus of the passive layer
mu_p = _symbol("mu_p", r"\mu_p", "µ_p", positive=True, meaning="passive modulus mu_p > 0")
#: mean axial stress carried by the layers
load_bar = _symbol(
    "sigma_bar", r"\bar{\sigma}", "σ̄", real=True, meaning="mean prescribed stress sigma_bar (any real)"
)
e_diff = _symbol("dE11", r"E_{11} - E^{*}_{11}", "E11 − E*11", real=True)
t_1, t_1s = _symbol("t1", "t_1", "t1", real=True), _symbol("t1_star", r"t^{*}_1", "t1*", real=True)
W_ = _symbol("W", "W", "W", real=True, meaning="strain energy W at the state")
W_s = _symbol("W_star", r"W^{*}", "W*", real=True, meaning="strain energy W* at the homeostatic state")
remainder = _symbol("R_E", r"R_E", "R", real=True)  #: (E − E*) + (T − T*) per diagonal entry
_h = sp.Symbol("h", positive=True)
_T_STAR_DOT = _symbol("t_star_dot", r"\dot{t}^{*}", "ṫ*", real=True)  #: rate of the target stress
_F_DOT = _symbol("f_dot", r"\dot{f}", "ḟ", real=True)  #: rate of f = T11 − t*
g_stretch = _symbol("g", r"g", "g", positive=True)  #: growth stretch of the material point, G = diag(g, 1, 1)
#: the total stretch at t → ∞ (1.51f)
lambda_inf = _symbol("lambda_inf", r"\lambda_{\infty}", "λ∞", positive=True)
T_passive = _symbol("T_p", r"T_p", "T_p", real=True)  #: the axial stress of the passive layer (1.51f)
T_active = _symbol("T_a", r"T_a", "T_a", real=True)  #: the axial stress of the active layer (1.51f)
#: the rate and the state of the general growth law (1.65)
G_rate_law = _symbol("G_dot", r"\dot{\mathbf{G}}", "Ġ", commutative=True)
G_state, A_state, T_state, X_point = (
    _symbol(name, latex, text)
    for name, latex, text in (
        ("G_state", r"\mathbf{G}", "G"),
        ("A_state", r"\mathbf{A}", "A"),
        ("T_state", r"\mathbf{T}", "T"),
        ("X_point", r"\mathbf{X}", "X"),
    )
)
t_law = _symbol("t_law", "t", "t", real=True)  #: time as an argument of the general law (1.65)

# --- the growing tube (§1.4) -------------------------------------------------------------------------
R = _symbol("R", "R", "R", positive=True)  #: reference radius
r0 = _symbol("r0", "r_0", "r₀", positive=True)  #: its current inner radius
gamma_r = _symbol("gamma_r", r"\gamma_r", "γ_r", positive=True)
gamma_theta = _symbol("gamma_theta", r"\gamma_\theta", "γ_θ", positive=True)
gamma_z = _symbol("gamma_z", r"\gamma_z", "γ_z", positive=True)
lam = _symbol("lambda", r"\lambda", "λ", positive=True)  #: axial stretch
sigma0 = _symbol("sigma_0", r"\sigma_0", "σ₀", real=True)  #: radial stress at r0
sigma_rr = _symbol("sigma_rr", r"\sigma_{rr}", "σ_rr", real=True)
sigma_tt = _symbol("sigma_thetatheta", r"\sigma_{\theta\theta}", "σ_θθ", real=True)
sigma_zz = _symbol("sigma_zz", r"\sigma_{zz}", "σ_zz", real=True)
c_named = _symbol("c_layer", "c", "c", real=True)
k_named = _symbol("k_layer", "k", "k", positive=True)
az_named = _symbol("alpha_z", r"\alpha_z", "α_z", positive=True)
R_named = _symbol("R_of_r", "R", "R", positive=True)
rho_named = _symbol("rho_layer", r"\rho", "ρ", positive=True)

# --- names inside the derivations: constants, placeholders and values (no typeset name of their own) -----
constant_A, constant_B = sp.symbols("A B", real=True)  #: the constants of a general quasi-static profile
beta_core = sp.Symbol("beta", positive=True)  #: (b_cr/b)², in (0, 1) when a core exists
xi_core = sp.Symbol("xi", positive=True)  #: ρ/b
l_1, l_2 = sp.Symbol("l_1", positive=True), sp.Symbol("l_2", positive=True)  #: the fronts of the two phases
U_dim = sp.Symbol("U", positive=True)  #: the dimensional nutrient concentration
X_pos = sp.Symbol("X", positive=True)  #: a dummy reference position under an integral
q_ratio = sp.Symbol("q", real=True)  #: σ/µ, the stress in units of the modulus
t_switch = sp.Symbol("t_1", nonnegative=True)  #: the time the tip growth turns from exponential to linear
W_value = sp.Symbol("W")  #: the value W(α1, α2, α3) of the energy
x_real = sp.Symbol("x", real=True)  #: a position on the real line
X_real = sp.Symbol("X", real=True)  #: a reference position on the real line
t_real = sp.Symbol("t", real=True)  #: time as any real
L_of = sp.Function("L", positive=True)  #: L(t): the grown reference length of the tumour
W_of = sp.Function("W")  #: the strain energy W(α)
l1_of, l2_of = sp.Function("l_1", positive=True), sp.Function("l_2", positive=True)  #: the two laws' l(t)
eps_strains = sp.symbols("epsilon1:3", real=True)  #: the strains ε1, ε2 of a material point (§1.3.4)
eps_star_strains = sp.symbols("epsilon1_star epsilon2_star", real=True)  #: their homeostatic values ε*1, ε*2
MEANINGS.update({s: f"strain {s.name} (any real)" for s in (*eps_strains, *eps_star_strains)})
f_gap = sp.Symbol("f", real=True)  #: the distance from homeostasis (T11 − t*, or E11 − E*11)
X_coords = sp.symbols("X1:4", real=True)  #: the reference coordinates X1, X2, X3 of the process (1.58)
X0_coords = sp.symbols("X0_1:4", real=True)  #: the reference point X0 of the process (1.58)
x_coords = sp.symbols("x1:4", real=True)  #: the current coordinates x1, x2, x3 of angular momentum (1.42)
p_any = sp.Symbol("p")  #: the pressure of (1.51a) as stated (no assumptions: not p_lagrange, which is real)
calG_of = sp.Function("calG")  #: 𝒢, the function of the general growth law (1.65)

# --- the 3×3 matrices of §1.3 as matrix symbols (no typeset name: SymPy prints their names) ----------
F_mat, F_dot_mat = sp.MatrixSymbol("F", 3, 3), sp.MatrixSymbol("Fdot", 3, 3)  #: F = AG and Ḟ (1.34)
A_mat, A_dot_mat = sp.MatrixSymbol("A", 3, 3), sp.MatrixSymbol("Adot", 3, 3)  #: the elastic A and Ȧ
G_mat, G_dot_mat = sp.MatrixSymbol("G", 3, 3), sp.MatrixSymbol("Gdot", 3, 3)  #: the growth G and Ġ
T_mat, T_star_mat = sp.MatrixSymbol("T", 3, 3), sp.MatrixSymbol("T^*", 3, 3)  #: the Cauchy stress T, T*
E_mat, E_star_mat = sp.MatrixSymbol("E", 3, 3), sp.MatrixSymbol("E^*", 3, 3)  #: the Eshelby stress E, E*
K_mat = sp.MatrixSymbol("K", 3, 3)  #: the coefficients of the growth laws (1.50), (1.51)
P_mat = sp.MatrixSymbol("P_r", 3, 3)  #: the Piola stress of the grown configuration (1.60)
M_mat = sp.MatrixSymbol("M_r", 3, 3)  #: the Mandel stress (1.61)
V_mat = sp.MatrixSymbol("V", 3, 3)  #: the velocity gradient Ḟ F⁻¹ (1.55)
L_G_mat = sp.MatrixSymbol("L_G", 3, 3)  #: the growth velocity gradient L_G = Ġ G⁻¹
W_A_mat = sp.MatrixSymbol("W_A", 3, 3)  #: ∂W/∂A

# --- the Coleman–Noll procedure (§1.3.5) -------------------------------------------------------------
PsiA_entries = _entries("PsiA", r"\Psi^{A}", "Ψ_A")  #: entries of ∂Ψ/∂A
M_entries = _entries("M", "M", "M")  #: entries of the Mandel stress
#: ∂Ψ/∂θ
Psi_theta = _symbol("Psi_theta", r"\Psi_{\theta}", "Ψ_θ", real=True, meaning="dPsi/dtheta (any real)")
left_56 = _symbol("Lambda_56", r"\Lambda", "Λ", real=True)  #: the left side of (1.56)
#: ∂Ψ/∂∇θ, the entries of Ψ's gradient in ∇θ
Psi_g = tuple(
    _symbol(f"Psi_g{i}", rf"\Psi_{{g_{i}}}", f"Ψ_g{i}", real=True, meaning=f"entry Psi_g{i} (any real)")
    for i in range(1, 4)
)
#: ∇θ̇
grad_theta_dot = tuple(
    _symbol(f"gd{i}", rf"\dot{{g}}_{i}", f"ġ{i}", real=True, meaning=f"entry gd{i} (any real)")
    for i in range(1, 4)
)
_tt, _t0 = t_real, sp.Symbol("t_0", real=True)
#: the prescribed (underlined) values of the process (1.58)
_under = {
    "A": _symbol("A_u", r"\underline{A}", "A̲", real=True),
    "A_dot": _symbol("Ad_u", r"\underline{\dot{A}}", "Ȧ̲", real=True),
    "theta": _symbol("theta_u", r"\underline{\theta}", "θ̲", positive=True),
    "theta_dot": _symbol("thetad_u", r"\underline{\dot{\theta}}", "θ̲̇", real=True),
}
#: the first component of ∇θ̇ at (X0, t0), the value (1.59) records
_grad_rate_1 = _symbol("grad_theta_dot_1", r"(\nabla\dot{\theta})_1", "(∇θ̇)₁", real=True)
#: the prescribed ∇θ and ∇θ̇ of the process (1.58)
grad_theta_under = tuple(_symbol(f"g_u{i}", rf"\underline{{g}}_{i}", f"g̲{i}", real=True) for i in range(1, 4))
grad_theta_dot_under = tuple(
    _symbol(
        f"gd_u{i}",
        rf"\underline{{\dot{{g}}}}_{i}",
        f"ġ̲{i}",
        real=True,
        meaning="prescribed rate of the temperature gradient (any real)",
    )
    for i in range(1, 4)
)
_MANDEL_MINUS_T = _symbol("M_r - T", r"\mathbf{M}_r - \mathbf{T}", "M_r − T", real=True)
_T_DISSIPATION = _symbol(
    "T:(T - T^*)", r"\mathbf{T} : (\mathbf{T} - \mathbf{T}^{*})", "T : (T − T*)", real=True
)

# --- the balance laws in integral form (§1.3.2) ------------------------------------------------------
_dV, _dA = sp.Symbol("dV_t", positive=True), sp.Symbol("dA_t", positive=True)
_PHI = _symbol("phi_any", r"\varphi", "φ", real=True)  #: any density per unit current volume
_PHI_DOT = _symbol("phi_any_dot", r"\dot{\varphi}", "φ̇", real=True)
_F_MASS = _symbol("f_mass", "f", "f", real=True)  #: any quantity per unit mass
_F_MASS_DOT = _symbol("f_mass_dot", r"\dot{f}", "ḟ", real=True)
_TRACTION = _symbol("Tn", r"\mathbf{T}\mathbf{n}", "Tn", real=True)
_Q_NORMAL = _symbol("q_n", r"\mathbf{q}\cdot\mathbf{n}", "q·n", real=True)
_GRAD_V = _symbol("grad_v", r"\nabla\mathbf{v}", "∇v", commutative=False)
_F_INV = _symbol("F_inv", r"\mathbf{F}^{-1}", "F⁻¹", commutative=False)
#: the slack of the entropy imbalance, a name for the integrand that (1.45) makes non-negative
_ENTROPY_SLACK = _symbol("s_eta", "s", "s", nonnegative=True)
_ENERGY_RATE = _symbol("dEK", r"\frac{d}{dt}(E + K)", "d(E+K)/dt", real=True)
#: the terms of the energy balance (1.43), integrals over the domain (the parameters of its twin)
_POWER = _symbol(
    "P_mech",
    r"\mathcal{P}",
    "P",
    real=True,
    meaning="P_mech: an integral over the domain at time t (any real)",
)
_HEAT_VOLUME = _symbol(
    "H_r",
    r"\int \rho r\,dV_t",
    "∫ρr dV",
    real=True,
    meaning="H_r: an integral over the domain at time t (any real)",
)
_HEAT_OUT = _symbol(
    "H_q",
    r"\oint \mathbf{q}\cdot\mathbf{n}\,dA_t",
    "∮q·n dA",
    real=True,
    meaning="H_q: an integral over the domain at time t (any real)",
)
_COMPLIANT = _symbol(
    "C_e",
    r"\int \gamma\rho(\varepsilon + \frac{1}{2}|v|^2)dV_t",
    "∫γρ(ε+½|v|²)dV",
    real=True,
    meaning="C_e: an integral over the domain at time t (any real)",
)
_NONCOMPLIANT = _symbol(
    "N_e",
    r"\int (\bar{\varepsilon} + \bar{p}\cdot v) dV_t",
    "∫(ε̄+p̄·v)dV",
    real=True,
    meaning="N_e: an integral over the domain at time t (any real)",
)
#: the heat entering the domain through its boundary (1.43)
_HEAT_IN = _symbol("Q_in", r"\mathcal{Q}_{\partial}", "Q_∂", real=True)
# quantities that premises state in words of vectors and tensors (displayed, never computed with)
#: x × v, x × b, x × Tn, x × p̄ of the angular momentum balance (1.42)
_X_CROSS = {
    name: _symbol(f"x_cross_{name}", rf"\mathbf{{x}}\times{latex}", f"x×{text}", real=True)
    for name, latex, text in (
        ("v", r"\mathbf{v}", "v"),
        ("b", r"\mathbf{b}", "b"),
        ("Tn", r"\mathbf{T}\mathbf{n}", "Tn"),
        ("p", r"\bar{\mathbf{p}}", "p̄"),
    )
}
#: the dot products of the local energy balance (1.44): v·v̇, b·v, (∇·T)·v, p̄·v
_ENERGY_DOTS = (
    _symbol("v_dot_vdot", r"\mathbf{v}\cdot\dot{\mathbf{v}}", "v·v̇", real=True),
    _symbol("b_dot_v", r"\mathbf{b}\cdot\mathbf{v}", "b·v", real=True),
    _symbol("divT_dot_v", r"(\nabla\cdot\mathbf{T})\cdot\mathbf{v}", "(∇·T)·v", real=True),
    _symbol("pbar_dot_v", r"\bar{\mathbf{p}}\cdot\mathbf{v}", "p̄·v", real=True),
)
_EPS = _symbol("epsilon_e", r"\varepsilon", "ε", real=True)  #: the internal energy per unit mass
_KIN = _symbol("kinetic_e", r"\tfrac{1}{2}|\mathbf{v}|^2", "½|v|²", real=True)  #: kinetic energy per mass
_KIN_DOT = _symbol("kinetic_e_dot", r"(\tfrac{1}{2}|\mathbf{v}|^2)\dot{}", "(½|v|²)˙", real=True)
_N_TV = _symbol("n_Tv", r"\mathbf{n}\cdot\mathbf{T}\mathbf{v}", "n·Tv", real=True)
_DIV_TV = _symbol("div_Tv", r"\nabla\cdot(\mathbf{T}\mathbf{v})", "∇·(Tv)", real=True)
_T_GRAD_V = _symbol("T_grad_v", r"\mathbf{T}:\nabla\mathbf{v}", "T : ∇v", real=True)

# --- the tube's layers (§1.4, T.1–T.7) ---------------------------------------------------------------
_ALPHA_R = _symbol("alpha_r", r"\alpha_r", "α_r", positive=True)
_ALPHA_T = _symbol("alpha_theta", r"\alpha_\theta", "α_θ", positive=True)
_a, _b = (_symbol(n, n, n, positive=True) for n in ("a", "b"))
_sa = _symbol(
    "sigma_a", r"\sigma_{rr}(a)", "σ_rr(a)", real=True, meaning="radial stress at the inner face (any real)"
)
_sb = _symbol(
    "sigma_b", r"\sigma_{rr}(b)", "σ_rr(b)", real=True, meaning="radial stress at the outer face (any real)"
)
_HOOP_FORCE = _symbol("hoop_force", r"\int_a^b \sigma_{\theta\theta}\,dr", "∫σ_θθ dr", real=True)
_HOOP_MOMENT = _symbol("hoop_moment", r"\int_a^b \sigma_{\theta\theta}\,r\,dr", "∫σ_θθ r dr", real=True)
_RADIAL_MOMENT = _symbol(
    "radial_moment",
    r"\int_a^b \sigma_{rr}\,r\,dr",
    "∫σ_rr r dr",
    real=True,
    meaning="the integral of σ_rr r over the wall (any real)",
)
_MOMENT = _symbol("layer_moment", r"\int_{r_0}^{r} \sigma_{rr}\,\rho\,d\rho", "∫σ_rr ρ dρ", real=True)
_FORCE = _symbol("layer_force", r"2\pi\int_{r_0}^{r} \sigma_{zz}\,\rho\,d\rho", "2π∫σ_zz ρ dρ", real=True)
_RHO = sp.Symbol("rho", positive=True)

# --- kinematics (§1.3.1) -----------------------------------------------------------------------------
_X, _x = sp.Symbol("X"), sp.Symbol("x_t")

# --- the Eshelby law (§1.3.4) ------------------------------------------------------------------------
_AP11 = _symbol("AP11", r"(\mathbf{A}^{\mathsf{T}}\mathbf{P}_r)_{11}", "(AᵀP_r)11", real=True)
_AP11_STAR = _symbol("AP11_star", r"(\mathbf{A}^{\mathsf{T}}\mathbf{P}_r)^{*}_{11}", "(AᵀP_r)*11", real=True)

# --- unknown functions used inside derivations ---------------------------------------------------
s_of = sp.Function("s", positive=True)  #: s(S0) or s(S0, t)
gamma_of = sp.Function("gamma", positive=True)  #: γ(t)
alpha_of = sp.Function("alpha", positive=True)  #: α(t)
sigma_of = sp.Function("sigma", real=True)  #: σ(t)
l_of = sp.Function("l", positive=True)  #: l(t)
G_of = sp.Function("G")  #: growth function of (1.3)
u_of = sp.Function("u", nonnegative=True)  #: u(s) or u(r): the nutrient profile
S_of = sp.Function("S", positive=True)  #: S(S0, t): the grown reference arc length (1.6)
b_of = sp.Function("b", positive=True)  #: b(t): the radius of the spherical tumour
g_of = sp.Function("g", positive=True)  #: g(t): the growth stretch of a material point along its path
f_of = sp.Function("f", real=True)  #: f(t): the distance from homeostasis along the path
sigma_star_of = sp.Function("sigma_star", positive=True)  #: t*(t): Taber's evolving target stress
varphi_of = sp.Function("varphi")  #: φ(X, t): the deformation map (1.33)
r_of = sp.Function("r", positive=True)  #: r(R): the current radius of a tube layer
sigma_rr_of = sp.Function("sigma_rr")  #: σ_rr(r): the radial stress of a tube layer
sigma_zz_of = sp.Function("sigma_zz")  #: σ_zz(r): the axial stress of a tube layer

__all__ = [name for name, value in dict(globals()).items() if isinstance(value, sp.Symbol)] + [
    "FUNCTION_UNICODE",
    "LATEX_NAMES",
    "UNICODE_NAMES",
    "MEANINGS",
    "shown",
    "s_of",
    "gamma_of",
    "alpha_of",
    "sigma_of",
    "l_of",
    "G_of",
    "u_of",
    "S_of",
    "b_of",
    "L_of",
    "W_of",
    "l1_of",
    "l2_of",
    "g_of",
    "f_of",
    "sigma_star_of",
    "varphi_of",
    "r_of",
    "sigma_rr_of",
    "sigma_zz_of",
    "eps_strains",
    "eps_star_strains",
    "X_coords",
    "X0_coords",
    "x_coords",
    "G_entries",
    "G_dot_entries",
    "A_entries",
    "A_dot_entries",
    "T_entries",
    "L_entries",
    "principal_stresses",
    "target_stresses",
    "Psi_g",
    "grad_theta_dot",
    "grad_theta_under",
    "grad_theta_dot_under",
    "calG_of",
    "F_mat",
    "F_dot_mat",
    "A_mat",
    "A_dot_mat",
    "G_mat",
    "G_dot_mat",
    "T_mat",
    "T_star_mat",
    "E_mat",
    "E_star_mat",
    "K_mat",
    "P_mat",
    "M_mat",
    "V_mat",
    "L_G_mat",
    "W_A_mat",
]


def shown(name: str, latex: str, unicode: str) -> sp.Symbol:
    """A symbol that stands for a typeset formula: the compact, matrix-notation face of a result
    that is checked written out in entries (``Derivation.display``); never used in a check."""
    return _symbol(name, latex, unicode, real=True)
