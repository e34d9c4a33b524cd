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
# How does growth respond to stress? The chapter reviews three laws: growth driven by the Cauchy
# stress (1.50), Taber's law with an evolving target stress, and growth driven by the Eshelby
# stress (1.51). On a single growing material point their behaviour is explicit: which reach
# homeostasis, which grow without bound, and which remember their initial condition.

# %%
from morphosym.growth import material_point
from morphosym.teaching import check_answer, plot_eshelby_sign, plot_material_point, plot_taber, show, slider

# %% [markdown]
# ## The Cauchy law: displacement against load
#
# With the total stretch held, growth unloads the material and the stress settles at the target
# (1.50a, 1.50b). With the load held, nothing changes the stress, so growth never stops (1.50c).

# %%
plot_material_point(k=1.0, target=-0.3)

# %%
show("1.50b")

# %% [markdown]
# ## The Eshelby law: the sign matters
#
# For small strains the Eshelby stress is minus the Cauchy stress (1.51c), so (1.51) coincides with
# (1.50) only with $K$ of the opposite sign. With the wrong sign, homeostasis repels (1.51d):

# %%
show("1.51c")

# %%
plot_eshelby_sign(-1.0)

# %%
slider(plot_eshelby_sign, k_E=(-2.0, -0.25, 0.25))

# %% [markdown]
# ## Taber's law remembers its start
#
# $b\ln g - a\ln t^*$ is conserved (1.50e), so the equilibrium depends on the initial target:

# %%
plot_taber(1.0)

# %%
show("1.50e")

# %% [markdown]
# ## Thermodynamic restrictions
#
# The Coleman–Noll procedure gives the Piola stress and the entropy from the free energy (1.60),
# and reduces the second law to a statement about growth alone. The printed (1.61) has the
# heat-conduction term with the wrong sign; the dissipation (1.64) of $\dot{\mathbf{G}} =
# (\mathbf{T} - \mathbf{T}^*)\mathbf{G}$ has its cross terms with the wrong sign, but the chapter's
# conclusion survives: the dissipation is negative exactly inside a ball (1.64a).

# %%
show("1.60")

# %%
show("1.61")

# %%
show("1.64a")

# %% [markdown]
# ## Exercise
#
# Under load control with the Cauchy law, $g(t) = g_0 e^{k(\sigma - t^*)t}$ (1.50c). With $g_0 = 1$,
# $k = 1$, $\sigma = 0.2$ and $t^* = 0.1$, what is $g(5)$? Compute it by hand, then compare with the
# simulation.

# %%
run = material_point("cauchy", "load", target=0.1, load=0.2, k=1.0, times=[5.0])
my_g = None  # your answer
check_answer("g(5)", my_g, float(run.growth[-1]))
