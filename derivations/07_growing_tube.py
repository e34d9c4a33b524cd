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
# # The growing tube (§1.4, morphosym's addition)
#
# **The question.** The chapter's conclusion says it "illustrated the process by considering a
# growing cylindrical tube, demonstrating how growth can alter material properties through a
# stability analysis" — but its text holds no tube. What happens when the two layers of a tube
# (an artery's media and adventitia, a plant stem's tissues) grow by different amounts?
#
# **The physics.** Each layer grows by its own constant $\mathbf{G} = \mathrm{diag}(\gamma_r,
# \gamma_\theta, \gamma_z)$; the grown layers no longer fit, and gluing them back together costs
# elastic deformation $\mathbf{A} = \mathbf{F}\mathbf{G}^{-1}$: a *residual stress* that remains with
# no load at all. Incompressibility fixes the current radius $r(R)$ in each layer (T.1); radial
# equilibrium integrates to the radial stress in closed form (T.2); both faces are free. A ring
# cut along a radius releases the stress and springs open: its *opening angle* is the classic
# measurement of residual stress in arteries (T.6, T.7).

# %%
import numpy as np

from morphosym import constitutive, tube
from morphosym.exercises import check, exercise, solution
from morphosym.teaching import plot_tube_hoop, show, slider
from morphosym.tube.buckling import euler_strain, grown_buckling

# %% [markdown]
# ## 1. One layer, step by step

# %%
show("T.1")

# %%
show("T.2")

# %% [markdown]
# ## 2. A grown bilayer
#
# **Worked example.** An inner layer that grows 20% more in the hoop direction than the outer one,
# in plane strain. Its inner face is in hoop compression, its outer face in tension, and the hoop
# force over the wall vanishes (T.4):

# %%
t = tube.bilayer(1.0, 1.5, 2.0, inner=(1.0, 1.2, 1.0), outer=(1.0, 1.0, 1.0))
print(f"a = {t.a:.6f}, h = {t.h:.6f}, b = {t.b:.6f}")
for radius in (t.a, t.h, t.b):
    rr, tt, zz = t.stress(radius)
    print(f"r = {radius:.4f}: sigma_rr = {rr:+.5f}, sigma_thetatheta = {tt:+.5f}, sigma_zz = {zz:+.5f}")
print("jump of the hoop stress at the interface:", round(t.hoop_jump, 6))

# %% [markdown]
# **Parameter study.** The hoop stress across the wall for a hoop growth of the inner layer that
# the slider sets; lines are the closed forms, circles the radial boundary-value problem shot
# numerically from its primitive statement.

# %%
plot_tube_hoop(1.2)

# %%
slider(plot_tube_hoop, inner_hoop=(0.8, 1.3, 0.05))

# %% [markdown]
# ## 3. The opening angle
#
# Cut the ring: it opens into a sector $\theta = \kappa\Theta$ with free faces and no moment on the
# cut, and $\Phi = 2\pi(1 - \kappa)$. The closed-form conditions (T.6, T.7) agree with a direct
# minimisation of the strain energy to about $10^{-15}$ (the tests hold them to $10^{-10}$).

# %%
show("T.6")

# %%
print("opening angle (degrees):", round(float(np.degrees(t.opening_angle())), 4))

# %% [markdown]
# ## 4. Stability: Euler buckling
#
# Compress the tube axially. The exact three-dimensional incremental problem, solved two ways,
# gives the critical stretch; for a slender tube it tends to Euler's strain (T.8) with an error that
# falls as $(B/L)^2$.

# %%
show("T.8")

# %% [markdown]
# For the growth-free tube the increments have a closed form (Wilkes 1955): modified Bessel functions
# of $kr$ for the pressure and of $\lambda^{3/2} k r$ for the pressure-free potentials. The six
# amplitudes meet the traction-free faces where a $6 \times 6$ determinant vanishes, at the very
# stretches that the two numerical solvers find.

# %%
show("T.8a")

# %%
for slenderness in (10, 40, 100):
    exact = 1 - tube.euler_buckling(0.5, 1.0, slenderness)
    print(f"L/B = {slenderness:3d}: 1 - lambda_cr = {exact:.6e}")

# %% [markdown]
# **Growth alters the stability.** Buckle the grown tube itself: its residual stress is the base
# state of the incremental problem. Against Euler's strain for its grown shape, hoop growth of the
# inner layer (tension outside) lowers the critical strain, that of the outer layer raises it.

# %%
for name, layers in (("inner", ((1, 1.1, 1), (1, 1, 1))), ("outer", ((1, 1, 1), (1, 1.1, 1)))):
    result = grown_buckling(0.5, 0.75, 1.0, *layers, 20.0)
    free = tube.bilayer(0.5, 0.75, 1.0, *layers, axial="free")
    shape = euler_strain(free.a, free.b, free.axial_stretch * 20.0)
    print(f"hoop growth of the {name} layer: critical strain / Euler's = {result.strain / shape:.5f}")

# %% [markdown]
# With layers of unequal moduli the yardstick must weigh them: a slender two-layer tube buckles at
# the composite column's strain (T.9), against which the direction above holds.

# %%
show("T.9")

# %% [markdown]
# **Any energy.** `W=` takes any $W(I_1, I_2)$ of `morphosym.constitutive`: the incremental moduli
# come from Ogden's principal formulas. A Gent tube with short chains is stiffer at finite strain,
# yet meets Euler's strain in the slender limit like every incompressible solid.

# %%
gent = constitutive.gent(1.0, 0.3)
for slenderness in (10, 40):
    neo = 1 - tube.euler_buckling(0.5, 1.0, slenderness)
    short = 1 - tube.euler_buckling(0.5, 1.0, slenderness, W=gent)
    print(f"L/B = {slenderness}: neo-Hookean {neo:.6e}, Gent (J_m = 0.3) {short:.6e}")

# %% [markdown]
# ## 5. Stability: mucosal folding
#
# Grow only the inner layer (the mucosa) of a tube held at its outer face, in plane strain: its
# inner face is compressed along the hoop and, at a critical growth $g_{\mathrm{cr}}(n)$, wrinkles
# into $n$ folds. The pattern is the mode that goes first. Two limits are closed forms: many folds
# live in a boundary layer at the face, which wrinkles like a compressed half-space at Biot's stretch
# (T.10); a thin stiff mucosa wrinkles like a film on a substrate (T.11).
#
# Both rest on the incremental equations of the pre-stressed tube. With the tractions on $r$ =
# const as unknowns beside the displacements, they take Stroh's form $r\,\eta' = G\,\eta$ (T.12):
# $G$ is built of four combinations of the moduli, none of their derivatives, and $\eta$ is continuous
# where the mucosa meets the outer layer.

# %%
show("T.12")

# %% [markdown]
# A neo-Hookean layer at rest ($b_r = b_\theta = 1$, $\bar p = \mu$) gives $\alpha = \beta = \mu$,
# $\gamma = 0$, $\kappa = 4\mu$; the compressed face of a grown mucosa changes all four.

# %%
print(tube.stroh.stroh_matrix(4, moduli=(1, 1, 0, 1, 1, 0), pbar=1))

# %%
show("T.10")

# %%
show("T.11")

# %%
folds = tube.folding(1.0, 1.2, 2.0, outer_face="fixed", modes=range(2, 11))
print({n: round(g, 5) for n, g in folds.curve().items()})
print(f"the pattern: n_cr = {folds.mode} folds at g_cr = {folds.growth:.6f}")
print(f"the inner face's hoop stretch at onset: {folds.surface_stretch(folds.mode):.4f}")

# %% [markdown]
# ## Exercises

# %%
exercise("07.1")

# %%
symbols = exercise("07.1").symbols
my_radius = None  # a SymPy expression in the symbols
check("07.1", my_radius)

# %%
solution("07.1")

# %%
exercise("07.2")

# %%
my_a = None  # a number
check("07.2", my_a)

# %%
solution("07.2")

# %%
exercise("07.3")

# %%
my_angle = None  # a number, in degrees
check("07.3", my_angle)

# %%
solution("07.3")

# %%
exercise("07.4")

# %%
my_errata = None  # a list of labels, possibly []
check("07.4", my_errata)

# %%
solution("07.4")

# %%
exercise("07.5")

# %%
my_growth = None  # a number
check("07.5", my_growth)

# %%
solution("07.5")

# %%
exercise("07.6")

# %%
my_folds = None  # a whole number
check("07.6", my_folds)

# %%
solution("07.6")
