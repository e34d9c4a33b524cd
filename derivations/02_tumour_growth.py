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
# # Tumour growth driven by nutrient diffusion (§1.2.3, §1.2.5)
#
# **The question.** Why does a tumour grow exponentially at first and then only linearly, and why
# does its centre die? The chapter's answer is a race between diffusion and consumption.
#
# **The physics.** Nutrient diffuses in from the boundary with diffusivity $D$ and is consumed at
# the rate $Q$ (or $\kappa u$) as it goes. It therefore only reaches a rim whose thickness, the
# *permeation length* $a$, is set by the ratio of the two; deeper tissue starves and becomes a
# necrotic core. Growth happens where there is nutrient, $\partial\gamma/\partial t = k\gamma u$.
# While the tumour is thinner than the rim, all of it grows and the growth is exponential; once
# thicker, only the rim grows and the front moves at a constant speed.

# %%
from morphosym import figures, tumour
from morphosym.exercises import check, exercise, solution
from morphosym.teaching import plot_layered, show, slider

# %% [markdown]
# ## 1. The 1D tumour: two phases
#
# In Phase 1 ($l < a$) the front follows a closed form (1.11a); at $l = a$ it switches to the
# linear Phase 2 (1.13). The crossover time is derived here (1.14a), step by step:

# %%
show("1.14a")

# %% [markdown]
# **Worked example.** A tumour that starts at $l_0 = 0.2a$ with $\kappa u_0 = 1$: its crossover
# time, and its front at three times. Phase 2 is linear, so the front gains $\kappa u_0 a/3$ per
# unit time once $t > t_{\mathrm{cr}}$.

# %%
print("t_cr for l0 = 0.2 a:", tumour.crossover_time(0.2, 1.0, 1.0))
print("front at t = 0, 1, 5:", tumour.front_1d([0.0, 1.0, 5.0], 0.2, 1.0, 1.0))

# %% [markdown]
# The closed form (line) against two independent computations: the quasi-static model solved
# numerically with an event at $l = a$ (circles), and the full diffusion problem (1.8) with a small
# but finite time-scale ratio (crosses).

# %%
figures.figure_front_1d()

# %% [markdown]
# ## 2. The spherical tumour (Fig 1.3)
#
# A sphere of radius $b$ in a bath of concentration $U_b$ has no necrotic core below the critical
# radius $b_{\mathrm{cr}} = \sqrt{6 D U_b / Q}$ (1.16b); above it, the core radius is the root of a
# cubic (1.16d). The lines are the closed forms, the markers the independent numerical solution of
# the boundary-value problem.

# %%
show("1.16b")

# %%
figures.figure_1_3()

# %% [markdown]
# ## 3. A tumour between walls (Fig 1.5)
#
# Growth now pushes against a healthy layer and a wall; the stress slows growth until it reaches
# the homeostatic stress, and the front tends to the asymptote (1.32). The static plot uses the
# defaults ($d = 3a$, $L_h = 2.5a$); the slider changes them (a start outside Phase 1 is refused,
# and the plot says so).

# %%
show("1.32")

# %%
plot_layered(3.0, 2.5)

# %%
slider(plot_layered, d=(2.6, 3.4, 0.1), Lh=(2.2, 3.0, 0.1))

# %% [markdown]
# ## Exercises
#
# Put your answer in the variable and run the cell; `check` grades it without showing the answer,
# and gives a hint when it is wrong. The solutions are folded away.

# %%
exercise("02.1")

# %%
symbols = exercise("02.1").symbols
my_speed = None  # a SymPy expression in symbols["kappa"], symbols["u0"], symbols["a"]
check("02.1", my_speed)

# %%
solution("02.1")

# %%
exercise("02.2")

# %%
my_b_cr = None  # a number
check("02.2", my_b_cr)

# %%
solution("02.2")

# %%
exercise("02.3")

# %%
my_t_cr = None  # a number
check("02.3", my_t_cr)

# %%
solution("02.3")

# %%
exercise("02.4")

# %%
my_l_inf = None  # a number, in units of a
check("02.4", my_l_inf)

# %%
solution("02.4")

# %%
exercise("02.5")

# %%
my_errata = None  # a list of labels, possibly []
check("02.5", my_errata)

# %%
solution("02.5")
