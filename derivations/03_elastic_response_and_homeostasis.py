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
# # Elastic response and homeostasis (§1.2.4)
#
# A rod grows between two walls that keep its length fixed, $\lambda = \alpha\gamma = 1$: all the
# growth turns into compression. With a growth law that stops at a target stress,
# $\partial\gamma/\partial t = k\gamma(\sigma - \sigma^*)$ (1.20), the rod settles at a homeostatic
# state. This notebook shows the derivations, the chapter's errata, and what changes when you
# bring your own material.

# %%
import numpy as np

from morphosym import constitutive, rod
from morphosym.teaching import check_answer, plot_homeostasis, show, slider

# %% [markdown]
# ## Growing between walls
#
# With uniform growth $\gamma = 1 + t$ the elastic stretch is $\alpha = 1/(1 + t)$, and the stress
# follows from the material law. The chapter prints the neo-Hookean law with a wrong sign (1.18b):

# %%
show("1.18b")

# %%
times = np.array([0.0, 1.0, 10.0])
print("Hooke:      ", rod.walls_stress(times, "hooke", 1.0))
print("neo-Hookean:", rod.walls_stress(times, "neo-hookean", 1.0))

# %% [markdown]
# ## The homeostatic stretch
#
# Between walls the elastic stretch obeys $\dot\alpha = k[\alpha\sigma^* - \mu(\alpha^3 - 1)]$
# (the chapter drops the $k$: an erratum, 1.21), and settles at the positive root $\alpha^*$ of
# $\alpha\sigma^* = \mu(\alpha^3 - 1)$. A tensile target gives $\alpha^* > 1$, a compressive one
# $\alpha^* < 1$. The line is the closed form; the dots are long-time integrations of (1.20).

# %%
show("1.21")

# %%
plot_homeostasis(1.0)

# %% [markdown]
# Move the slider to mark a value of $\sigma^*/\mu$ (the static plot above reads without it).

# %%
slider(plot_homeostasis, sigma_star_over_mu=(-5.0, 5.0, 0.25))

# %% [markdown]
# ## Your own material
#
# Any strain energy $W(I_1, I_2)$ gives a uniaxial law by (1.48), and the rod between walls
# reaches $\alpha^* = \sigma^{-1}(\sigma^*)$, attracting at the rate $\omega = -k\alpha^*\sigma'(\alpha^*)$
# (1.21e). Here a Mooney–Rivlin solid, written as text and parsed without being executed:

# %%
W = constitutive.parse_energy("0.3*(I1 - 3) + 0.2*(I2 - 3)")
state = rod.homeostasis(W, sigma_star=-0.3, k=2.0)
print(W)
print(state)

# %% [markdown]
# ## Exercise
#
# For a neo-Hookean rod with $\mu = 1$ and $\sigma^* = 2$, the equilibrium stretch solves
# $2\alpha = \alpha^3 - 1$. Find $\alpha^*$ (hint: $\alpha = -1$ is a root of the cubic; the positive
# root is a famous number). Then change the material: what is $\alpha^*$ for $\mu = 2$?

# %%
my_alpha_star = None  # your answer for mu = 1, sigma* = 2
check_answer("alpha* for mu = 1, sigma* = 2", my_alpha_star, rod.homeostatic_stretch(2.0, 1.0))
my_alpha_star_stiffer = None  # your answer for mu = 2, sigma* = 2
check_answer("alpha* for mu = 2, sigma* = 2", my_alpha_star_stiffer, rod.homeostatic_stretch(2.0, 2.0))
