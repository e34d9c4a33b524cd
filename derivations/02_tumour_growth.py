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
# A tumour grows where it takes up nutrient. The nutrient diffuses in from the boundary and is
# consumed on the way, so it only reaches a rim of thickness $a$ (the permeation length); deeper
# tissue starves and becomes a necrotic core. The growth is first exponential, then, once the
# tumour is thicker than $a$, only the rim grows and the front moves at a constant speed.

# %%
import tempfile

from IPython.display import Image

from morphosym import figures, tumour
from morphosym.teaching import check_answer, plot_layered, show, slider

# %% [markdown]
# ## The 1D tumour: two phases
#
# While $l < a$ the nutrient reaches everywhere and the front follows a closed form (1.11a); at
# $l = a$ it switches to the linear Phase 2. The crossover time is derived here (1.14a):

# %%
show("1.14a")

# %%
print("t_cr for l0 = 0.2 a:", tumour.crossover_time(0.2, 1.0, 1.0))
print("front at t = 0, 1, 5:", tumour.front_1d([0.0, 1.0, 5.0], 0.2, 1.0, 1.0))

# %%
folder = tempfile.mkdtemp()
Image(filename=str(figures.write_figure("front-1d", folder)[0]))

# %% [markdown]
# ## The spherical tumour (Fig 1.3)
#
# A sphere of radius $b$ has no necrotic core below the critical radius
# $b_{cr} = \sqrt{6 D U_b / Q}$ (1.16b); above it the core radius is the root of a cubic (1.16d).
# The lines are the closed forms, the markers the independent numerical solution of the
# boundary-value problem.

# %%
show("1.16b")

# %%
Image(filename=str(figures.write_figure("1.3", folder)[0]))

# %% [markdown]
# ## A tumour between walls (Fig 1.5)
#
# Growth now pushes against a healthy layer and a wall; stress slows growth until the
# homeostatic stress is reached, and the front tends to the asymptote (1.32). The static plot
# uses the defaults ($d = 3a$, $L_h = 2.5a$); the slider changes them.

# %%
plot_layered(3.0, 2.5)

# %%
slider(plot_layered, d=(2.6, 3.4, 0.1), Lh=(2.2, 3.0, 0.1))

# %%
show("1.32")

# %% [markdown]
# ## Exercise
#
# Predict the asymptotic size of the tumour for $d = 3.5$, $L_h = 2.8$ from (1.32): the front tends to
# $d - \alpha_h(\sigma^*) L_h$, with the healthy layer compressed to the homeostatic stress. Then
# compare with the solution. (For $d = 3.5$, $L_h = 2.8$: the tumour starts at $0.7a$, in Phase 1.)

# %%
my_l_inf = None  # your prediction
check_answer("l_inf for d = 3.5, Lh = 2.8", my_l_inf, tumour.layered(d=3.5, Lh=2.8).l_inf)
