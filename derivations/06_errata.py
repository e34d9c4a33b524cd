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
# # The errata: how morphosym decides that the chapter is wrong
#
# **The question.** A printed equation disagrees with what you derive. Is the book wrong, did the
# text extraction scramble it, or did you make a mistake? This lesson shows how morphosym tells the
# three apart, and lets you try to fool its checks.
#
# **The method.** Every record is derived with SymPy from the chapter's stated assumptions, one
# step at a time, and each step is checked (the difference simplifies to zero, or a numeric spot
# check where SymPy cannot decide). The derived result is then compared with the chapter's printed
# form, rebuilt from the extraction (fractions, indices and primes come out scrambled, so the
# printed form is reconstructed from its context). Finally an independent computation from the
# model's primitive statement (the ODE, PDE, boundary-value problem or integral) checks the result
# numerically. The verdict is one of:
#
# - **agrees**: the printed form is the derived one (scrambling by the extraction is noted, never
#   counted as an erratum);
# - **erratum**: the printed form is mathematically wrong; the record reports the correct form;
# - **ambiguous**: the printed form is right under one reading of the extraction, wrong under another;
# - **derived**: the chapter prints no formula; morphosym derives one;
# - **definition**: the chapter states it and nothing derives it.

# %%
from morphosym import chapter
from morphosym.exercises import check, exercise, solution
from morphosym.teaching import plot_printed_against_derived, show, slider, try_to_fool

# %% [markdown]
# ## 1. The verdicts, counted

# %%
verdicts = {}
for record in chapter:
    verdicts[record.verdict] = verdicts.get(record.verdict, 0) + 1
for verdict, count in sorted(verdicts.items()):
    print(f"{verdict:>10}: {count:3d} records")

# %% [markdown]
# ## 2. An erratum, step by step
#
# The sentence before (1.19) gives the neo-Hookean law with a plus sign. The derivation from
# $W = \mu/2\,(I_1 - 3)$ gives a minus; the plot shows why it matters: the printed law is not
# stress-free at $\alpha = 1$.

# %%
show("1.18b")

# %% [markdown]
# **Parameter study.** The printed form against the derived one, over a range of stretches the
# slider sets.

# %%
plot_printed_against_derived("1.18b", "alpha", 0.5, 2.0)

# %%
slider(lambda high: plot_printed_against_derived("1.18b", "alpha", 0.5, high), high=(1.2, 4.0, 0.2))

# %% [markdown]
# ## 3. Scrambled, not wrong
#
# The extraction scrambles (1.5)'s subscripts, so that it reads $\partial s \partial s_{i+1}$ for
# $\partial s_{i+1}/\partial s_i$. Rebuilt from its context it agrees with the derivation: the note
# says so, and the verdict is *agrees*.

# %%
show("1.5")

# %% [markdown]
# ## 4. Every erratum, with its correction
#
# The derivations document (`morphosym build`) ends with a section listing every erratum with its
# correction and links both ways; `build/errata.md` and `build/errata.json` hold the same list for
# other tools. (Not shown here: exercises 06.2 to 06.4 ask you to find some of them.)

# %% [markdown]
# ## 5. Try to fool the checks
#
# A check that cannot fail proves nothing. morphosym mutates each result (negates a side, scales it
# by 1.1 or by a relative $10^{-25}$, the precision of the mpmath checks, doubles the left side,
# swaps two symbols of the same kind) and runs the record's checks on the mutant: each must be caught.

# %%
try_to_fool("1.18b")

# %%
try_to_fool("1.21d")

# %% [markdown]
# ## Exercises
#
# Put your answer in the variable and run the cell; `check` grades it without showing the answer.
# The solutions are folded away.

# %%
exercise("06.1")

# %%
my_excess = None  # a number
check("06.1", my_excess)

# %%
solution("06.1")

# %%
exercise("06.2")

# %%
my_errata = None  # a list of labels, possibly []
check("06.2", my_errata)

# %%
solution("06.2")

# %%
exercise("06.3")

# %%
symbols = exercise("06.3").symbols
my_law = None  # a SymPy expression in symbols["mu"], symbols["alpha"]
check("06.3", my_law)

# %%
solution("06.3")

# %%
exercise("06.4")

# %%
symbols = exercise("06.4").symbols
my_energy_rate = None  # a SymPy expression in the named terms of symbols
check("06.4", my_energy_rate)

# %%
solution("06.4")
