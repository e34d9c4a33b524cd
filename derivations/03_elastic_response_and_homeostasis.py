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
# **The question.** A rod grows between two fixed walls. It cannot get longer, so what happens to
# the material it adds? And if growth responds to stress, where does it stop?
#
# **The physics.** Between walls the geometric stretch stays $\lambda = 1$, so any growth $\gamma$
# is compensated by compression, $\alpha = 1/\gamma$: the rod builds up stress, and the material law
# says how much. If instead growth is *driven* by the stress, $\dot\gamma = k(\sigma - \sigma^*)\gamma$,
# it stops where the stress reaches the homeostatic value $\sigma^*$: a tissue grows until it
# "feels right". Whether that equilibrium attracts is a question of stability, and the chapter's
# answer is yes, for every material whose stress increases with stretch.

# %%
import numpy as np

from morphosym import constitutive, rod
from morphosym.exercises import check, exercise, solution
from morphosym.teaching import plot_homeostasis, show, slider

# %% [markdown]
# ## 1. Growing between walls
#
# With uniform growth $\gamma = 1 + t$ the elastic stretch is $\alpha = 1/(1 + t)$, and the stress
# follows from the material law: Hooke's law first (1.18).

# %%
show("1.18")

# %% [markdown]
# **Worked example.** The stress at $t = 0, 1, 10$ for a Hookean and a neo-Hookean rod with unit
# modulus: Hooke's stress saturates at $-E$, the neo-Hookean one grows without bound (1.19a).

# %%
times = np.array([0.0, 1.0, 10.0])
print("Hooke:      ", rod.walls_stress(times, "hooke", 1.0))
print("neo-Hookean:", rod.walls_stress(times, "neo-hookean", 1.0))

# %% [markdown]
# ## 2. The homeostatic stretch
#
# Between walls the elastic stretch obeys $\dot\alpha = k[\alpha\sigma^* - \mu(\alpha^3 - 1)]$
# (1.21), and settles at the positive root $\alpha^*$ of $\alpha\sigma^* = \mu(\alpha^3 - 1)$. A
# tensile target gives $\alpha^* > 1$, a compressive one $\alpha^* < 1$; so the rod grows for
# $\sigma^* < 0$ and contracts for $\sigma^* > 0$ (1.21c):

# %%
show("1.21c")

# %% [markdown]
# **Parameter study.** The line is the closed form (1.21a); the circles are long-time integrations
# of (1.20) itself. The slider marks a value of $\sigma^*/\mu$ (the static plot reads without it).

# %%
plot_homeostasis(1.0)

# %%
slider(plot_homeostasis, sigma_star_over_mu=(-5.0, 5.0, 0.25))

# %% [markdown]
# ## 3. Your own material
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
# ## Exercises
#
# Put your answer in the variable and run the cell; `check` grades it without showing the answer.
# The solutions are folded away.

# %%
exercise("03.1")

# %%
my_alpha_star = None  # a number
check("03.1", my_alpha_star)

# %%
solution("03.1")

# %%
exercise("03.2")

# %%
symbols = exercise("03.2").symbols
my_omega = None  # a SymPy expression in symbols["k"], symbols["mu"], symbols["alpha_star"]
check("03.2", my_omega)

# %%
solution("03.2")

# %%
exercise("03.3")

# %%
my_alpha_star_stiffer = None  # a number
check("03.3", my_alpha_star_stiffer)

# %%
solution("03.3")

# %%
exercise("03.4")

# %%
my_errata = None  # a list of labels
check("03.4", my_errata)

# %%
solution("03.4")
