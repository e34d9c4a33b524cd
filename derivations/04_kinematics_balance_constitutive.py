# ---
# jupyter:
#   jupytext:
#     formats: py:percent,ipynb
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Kinematics, balance laws and constitutive laws (§1.3.1–1.3.3)
#
# In three dimensions the deformation gradient splits as $\mathbf{F} = \mathbf{A}\mathbf{G}$: growth
# $\mathbf{G}$ maps to a virtual, stress-free configuration, and the elastic part $\mathbf{A}$ carries
# the stress. Mass enters with growth, so momentum, energy and entropy are *balanced*, not
# conserved. This notebook walks through the chapter's statements, two errata among them.

# %%
from morphosym import constitutive
from morphosym.teaching import check_answer, plot_uniaxial_laws, show

# %% [markdown]
# ## Kinematics and mass
#
# $J = J_A J_G$ (1.35a), and with the new mass at the reference density the growth rate is
# $\gamma = \mathrm{tr}(\dot{\mathbf{G}}\mathbf{G}^{-1})$ (1.39), derived through Jacobi's formula and
# checked by integrating $\det\mathbf{G}(t)$ along a random growth history.

# %%
show("1.39", checks=True)

# %% [markdown]
# ## Balance laws
#
# The local forms are derived from the integral statements with Reynolds' transport theorem; the
# checks integrate the integral statements on a material interval moved by the flow. The angular
# momentum balance gives the symmetry of $\mathbf{T}$:

# %%
show("1.42")

# %% [markdown]
# The energy balance prints the heat flux with the wrong sign: with an outward normal, heat
# leaving the body is $-\oint \mathbf{q}\cdot\mathbf{n}\,dA$, as its own local form (1.44) and the
# entropy imbalance (1.45) have it.

# %%
show("1.43")

# %%
show("1.47")

# %% [markdown]
# ## Constitutive laws: materials are data
#
# A strain energy is a SymPy expression in the invariants $I_1, I_2$; (1.48) gives the Cauchy
# stress with the pressure $p$, and uniaxial tension with free lateral faces eliminates $p$. The
# chapter's neo-Hookean $W = \mu(I_1 - 3)$ gives $\sigma = 2\mu(\alpha^2 - 1/\alpha)$, twice the law it
# uses in §1.2 (1.49a):

# %%
show("1.49a")

# %%
plot_uniaxial_laws(2.0)

# %% [markdown]
# ## Exercise
#
# For the Mooney–Rivlin energy $W = C_1(I_1 - 3) + C_2(I_2 - 3)$, what is the uniaxial stress at
# $\alpha = 2$ with $C_1 = 0.3$, $C_2 = 0.2$? (Use $\sigma = 2(W_1 + W_2/\alpha)(\alpha^2 - 1/\alpha)$.)

# %%
law = constitutive.uniaxial_stress(constitutive.mooney_rivlin(0.3, 0.2))
my_sigma = None  # your answer
check_answer("sigma(2) for C1 = 0.3, C2 = 0.2", my_sigma, float(law.subs(constitutive.alpha, 2)))
