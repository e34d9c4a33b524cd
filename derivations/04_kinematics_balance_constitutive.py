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
# **The question.** How do the rod's ideas survive in three dimensions, where growth can be
# different in every direction and need not fit together?
#
# **The physics.** The deformation gradient splits as $\mathbf{F} = \mathbf{A}\mathbf{G}$: growth
# $\mathbf{G}$ maps each small piece to a virtual, stress-free state, and the elastic part
# $\mathbf{A}$ carries the stress. The grown pieces need not fit together (the virtual configuration
# need not exist in Euclidean space), which is where residual stress comes from. Mass enters with
# growth, so momentum, energy and entropy are *balanced*, not conserved: each balance law gains a
# term for what the new mass brings. The chapter states them; this lesson shows them derived, two
# errata among them.

# %%
from morphosym.exercises import check, exercise, solution
from morphosym.teaching import plot_uniaxial_laws, show, slider

# %% [markdown]
# ## 1. Kinematics and mass
#
# $J = J_A J_G$ (1.35a), and with the new mass at the reference density the growth rate is
# $\gamma = \mathrm{tr}(\dot{\mathbf{G}}\mathbf{G}^{-1})$ (1.39), derived through Jacobi's formula and
# checked by integrating $\det\mathbf{G}(t)$ along a random growth history.

# %%
show("1.35a")

# %%
show("1.39", checks=True)

# %% [markdown]
# ## 2. Balance laws
#
# The local forms are derived from the integral statements with Reynolds' transport theorem; the
# checks integrate the integral statements on a material interval moved by the flow. The angular
# momentum balance gives the symmetry of $\mathbf{T}$:

# %%
show("1.42")

# %% [markdown]
# The energy balance in local form (1.44): with an outward normal, heat leaving the body is
# $-\oint \mathbf{q}\cdot\mathbf{n}\,dA$, so the heat flux enters as $-\nabla\cdot\mathbf{q}$.

# %%
show("1.44")

# %%
show("1.47")

# %% [markdown]
# ## 3. Constitutive laws: materials are data
#
# A strain energy is a SymPy expression in the invariants $I_1, I_2$; (1.48) gives the Cauchy
# stress with the pressure $p$, and uniaxial tension with free lateral faces eliminates $p$.

# %%
show("1.48")

# %% [markdown]
# **Parameter study.** The uniaxial laws of four energies, to a largest stretch the slider sets:
# they agree for small strains (the same initial shear modulus) and part ways beyond.

# %%
plot_uniaxial_laws(2.0)

# %%
slider(plot_uniaxial_laws, stretch_max=(1.2, 4.0, 0.2))

# %% [markdown]
# ## Exercises
#
# Put your answer in the variable and run the cell; `check` grades it without showing the answer.
# The solutions are folded away.

# %%
exercise("04.1")

# %%
symbols = exercise("04.1").symbols
my_momentum = None  # a SymPy expression in symbols["b_f"], symbols["div_T"], symbols["p_bar"]
check("04.1", my_momentum)

# %%
solution("04.1")

# %%
exercise("04.2")

# %%
my_sigma = None  # a number
check("04.2", my_sigma)

# %%
solution("04.2")

# %%
exercise("04.3")

# %%
my_rate = None  # a number
check("04.3", my_rate)

# %%
solution("04.3")

# %%
exercise("04.4")

# %%
my_errata = None  # a list of labels
check("04.4", my_errata)

# %%
solution("04.4")
