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
# **The question.** A rod gets longer. How much of that is *growth* (new material, no stress)
# and how much is *elastic stretching* (the same material, pulled)? The chapter answers with one
# multiplicative split, and this lesson follows it from an elastic rod to a rod growing at its tip.
#
# **The physics.** A rod of initial length $L_0$ has material points labelled by $S_0 \in [0, L_0]$;
# at time $t$ the point $S_0$ sits at $s(S_0, t)$. The *geometric stretch*
# $\lambda = \partial s/\partial S_0$ is split as $\lambda = \alpha\gamma$: growth $\gamma$ changes
# the stress-free length of each piece, the *elastic stretch* $\alpha$ alone carries stress. A
# constitutive law $\sigma(\alpha)$ closes the elastic part; a *growth law* for $\partial\gamma/\partial t$
# closes the growing part.
#
# Nothing in this notebook derives anything: it imports the records of `morphosym` and displays
# them. Each step you see was checked by SymPy, each result against an independent computation.

# %%
import numpy as np

from morphosym import rod
from morphosym.exercises import check, exercise, solution
from morphosym.teaching import plot_tip_growth, show, slider

# %% [markdown]
# ## 1. The elastic rod
#
# Without growth, $\gamma = 1$ and $\lambda = \alpha$. A neo-Hookean rod has
# $\sigma = \mu(\alpha^2 - 1/\alpha)$: for a given stress this is a cubic in $\alpha$ with exactly one
# positive root. The derivation picks the right branch of Cardano's formula for every $\sigma/\mu$:

# %%
show("1.2b")

# %% [markdown]
# **Worked example.** The stretch under $\sigma/\mu = -2, 0, 1, 5$: compression shortens the rod
# ($\alpha < 1$), no stress leaves it as it is.

# %%
stresses = np.array([-2.0, 0.0, 1.0, 5.0])
print("sigma/mu:", stresses)
print("alpha:   ", rod.neo_hookean_stretch(stresses, 1.0))

# %% [markdown]
# ## 2. Pure growth
#
# Pure growth has no elastic part: $\alpha = 1$, $\lambda = \gamma$. Under exponential growth,
# $\partial\gamma/\partial t = k\gamma$ from $\gamma(0) = 1$, every piece grows alike and the rod's
# length is $L_0 e^{kt}$ (1.3d). (Uniform growth at a constant rate is exercise 01.1: derive it
# yourself, then compare with what the chapter prints.)

# %%
show("1.3d")

# %% [markdown]
# ## 3. Tip growth
#
# Now only a zone of length $a$ at the tip grows, at the rate $\partial\gamma/\partial t = k\gamma$
# (1.4). The chapter builds the continuum law from a discrete process: in each time step the zone's
# material is stretched by $e^{k\Delta t}$, and the rod extends by what the zone adds (1.5a). While
# the rod is shorter than the zone, all of it grows and its length is exponential; once longer,
# only the zone grows (how fast is exercise 01.5). The line in the plot is the closed form (1.5c),
# the dots an independent Lagrangian simulation of the growth law with a moving zone.

# %%
show("1.5a", checks=True)

# %% [markdown]
# **Parameter study.** The static plot uses $a = 1$, $k = 1$, $L_0 = 0.3$; the slider below changes
# the zone length and the start (it needs `ipywidgets`; the static plot reads without it).

# %%
plot_tip_growth(a=1.0, k=1.0, L0=0.3)

# %%
slider(plot_tip_growth, a=(0.5, 2.0, 0.1), k=(0.5, 2.0, 0.1), L0=(0.1, 0.5, 0.05))

# %% [markdown]
# ## Exercises
#
# Four graded exercises of rising difficulty, and a fifth for the keen. Put your answer in the
# variable and run the cell: `check` says whether it is right (and gives a hint when it is not)
# without ever printing the answer. Each solution is folded away under its exercise.

# %%
exercise("01.1")

# %%
t = exercise("01.1").symbols["t"]
my_gamma = None  # a SymPy expression in t
check("01.1", my_gamma)

# %%
solution("01.1")

# %%
exercise("01.2")

# %%
my_alpha = None  # a number
check("01.2", my_alpha)

# %%
solution("01.2")

# %%
exercise("01.3")

# %%
my_length = None  # a number
check("01.3", my_length)

# %%
solution("01.3")

# %%
exercise("01.4")

# %%
my_errata = None  # a list of labels, e.g. ["1.2a"]
check("01.4", my_errata)

# %%
solution("01.4")

# %%
exercise("01.5")

# %%
symbols = exercise("01.5").symbols
my_speed = None  # a SymPy expression in symbols["a"], symbols["k"]
check("01.5", my_speed)

# %%
solution("01.5")
