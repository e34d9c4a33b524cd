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
# # Growing rods (§1.2.1–1.2.2)
#
# A rod of initial length $L_0$ is deformed to current length $l$. Its **geometric stretch**
# $\lambda = \partial s/\partial S_0$ is split into growth and elastic parts, $\lambda = \alpha\gamma$:
# growth $\gamma$ adds material (a new, stress-free reference length), the elastic stretch $\alpha$
# alone carries stress. This notebook shows the chapter's first results as morphosym derives them:
# each step checked by SymPy, each result checked against an independent computation.
#
# Nothing here derives anything: the notebook imports the records and displays them.

# %%
import numpy as np

from morphosym import rod
from morphosym.teaching import check_answer, plot_tip_growth, show

# %% [markdown]
# ## Elastic rods
#
# A Hookean rod under a uniform stress $\sigma$ has $\alpha = 1 + \sigma/E$ everywhere; a
# neo-Hookean rod has $\sigma = \mu(\alpha^2 - 1/\alpha)$, a cubic in $\alpha$ with exactly one
# positive root. The derivation below picks the right branch of Cardano's formula for every
# $\sigma/\mu$ and checks each step.

# %%
show("1.2b")

# %%
stresses = np.array([-2.0, 0.0, 1.0, 5.0])
print("sigma/mu:", stresses)
print("alpha:   ", rod.neo_hookean_stretch(stresses, 1.0))

# %% [markdown]
# ## Pure growth, and an erratum
#
# Uniform growth, $\partial\gamma/\partial t = 1$, from $\gamma(0) = 1$: the chapter prints
# $\gamma = t$, which has a rod of zero length at $t = 0$. morphosym reports it as an erratum and
# gives the corrected form.

# %%
show("1.3a")

# %% [markdown]
# ## Tip growth
#
# Growth confined to a zone of length $a$ at the tip: while the rod is shorter than the zone it
# grows exponentially; once longer, its length grows linearly at the rate $ka$ (1.5b). The line is
# the closed form (1.5c), derived here across both phases; the dots are an independent Lagrangian
# simulation of the growth law with a moving zone.

# %%
plot_tip_growth(a=1.0, k=1.0, L0=0.3)

# %%
show("1.5b", checks=True)

# %% [markdown]
# ## Exercise
#
# A rod of length $L_0 = 0.5$ grows in a tip zone of length $a = 2$ at rate $k = 1$. When does it
# outgrow the zone, and how long is it at $t = 3$? Work it out by hand (the rod is first shorter
# than the zone), then put your number in `my_length` and run the cell.

# %%
my_length = None  # your answer for l(3)
check_answer("l(3) for L0 = 0.5, a = 2, k = 1", my_length, rod.tip_length(3.0, 0.5, 2.0, 1.0))
