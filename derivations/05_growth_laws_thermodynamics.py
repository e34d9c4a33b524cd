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
# # Growth laws and thermodynamics (§1.3.4–1.3.5)
#
# **The question.** What law should growth obey, and which laws does thermodynamics allow?
#
# **The physics.** A growth law gives $\dot{\mathbf{G}}$ from the state. The chapter compares three:
# the Cauchy law $\dot{\mathbf{G}} = \mathbf{K}(\mathbf{T} - \mathbf{T}^*)\mathbf{G}$, driven by the
# Cauchy stress; the Eshelby law, driven by the Eshelby stress, which is the natural driving force
# of a changing reference configuration; and Taber's law, whose target stress itself evolves. A
# material point (one piece of tissue, held at a fixed stretch or under a fixed load) shows which
# laws reach a homeostasis, which grow without bound, and which remember their initial condition.
# The Clausius–Duhem inequality then restricts what the free energy may depend on
# (Coleman–Noll), and reduces the second law to a statement about growth alone.

# %%
from morphosym.exercises import check, exercise, solution
from morphosym.growth import material_point  # noqa: F401  (exercise 05.3 uses it)
from morphosym.teaching import plot_eshelby_sign, plot_material_point, plot_taber, show, slider

# %% [markdown]
# ## 1. The Cauchy law: displacement against load
#
# With the total stretch held, growth unloads the material and the stress settles at the target
# (1.50a, 1.50b). With the load held, nothing changes the stress, so growth never stops (1.50c).

# %%
plot_material_point(k=1.0, target=-0.3)

# %%
show("1.50b")

# %% [markdown]
# ## 2. The Eshelby law: the sign matters
#
# For small strains the Eshelby stress is minus the Cauchy stress (1.51c), so (1.51) coincides with
# (1.50) only with $K$ of the opposite sign. With the wrong sign, homeostasis repels (1.51d).

# %%
show("1.51c")

# %% [markdown]
# **Parameter study.** The distance to homeostasis under the Eshelby law for a rate $k_E$ that the
# slider sets: it decays for every $k_E < 0$, faster for larger $|k_E|$.

# %%
plot_eshelby_sign(-1.0)

# %%
slider(plot_eshelby_sign, k_E=(-2.0, -0.25, 0.25))

# %% [markdown]
# ## 3. Taber's law remembers its start
#
# $b\ln g - a\ln t^*$ is conserved (1.50e), so the equilibrium depends on the initial target:

# %%
plot_taber(1.0)

# %%
show("1.50e")

# %% [markdown]
# ## 4. Thermodynamic restrictions
#
# The Coleman–Noll procedure gives the Piola stress and the entropy from the free energy (1.60),
# and reduces the second law to a statement about growth alone: at uniform temperature, growth
# must dissipate (1.62).

# %%
show("1.60")

# %%
show("1.62")

# %% [markdown]
# ## Exercises
#
# Put your answer in the variable and run the cell; `check` grades it without showing the answer.
# The solutions are folded away.

# %%
exercise("05.1")

# %%
symbols = exercise("05.1").symbols
my_dissipation = None  # a SymPy expression in the principal stresses t1 ... t3_star and eta_bar
check("05.1", my_dissipation)

# %%
solution("05.1")

# %%
exercise("05.2")

# %%
my_g_inf = None  # a number
check("05.2", my_g_inf)

# %%
solution("05.2")

# %%
exercise("05.3")

# %%
my_g5 = None  # a number
check("05.3", my_g5)

# %%
solution("05.3")

# %%
exercise("05.4")

# %%
my_errata = None  # a list of labels
check("05.4", my_errata)

# %%
solution("05.4")
