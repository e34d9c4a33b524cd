"""The shared machinery: step verification, numeric twins, errors, and the registry itself.

A false step of every kind must fail; a twin must validate its inputs and keep Piecewise branches
apart; the registry must refuse malformed labels and name the nearest ones.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import sympy as sp

from morphosym import Chapter, Constraint, Derivation, Parameter, Step, Twin, chapter
from morphosym._checks import relative_error
from morphosym._derivation import verify_step, zero_test

x = sp.Symbol("x", positive=True)
y = sp.Symbol("y", real=True)
f = sp.Function("f")


class TestZeroTest:
    def test_symbolic_identity(self) -> None:
        status, _ = zero_test(sp.exp(x * (y + 1)) / sp.exp(x * y) - sp.exp(x))
        assert status == "symbolic"

    def test_numeric_when_sympy_cannot_decide(self) -> None:
        # the hyperbolic root of r³ + p r − 1 = 0 (p > 0): true, but beyond SymPy's simplifier
        p = sp.Symbol("p", positive=True)
        root = 2 * sp.sqrt(p / 3) * sp.sinh(sp.asinh(3 * sp.sqrt(3) / (2 * p ** sp.Rational(3, 2))) / 3)
        status, how = zero_test(root**3 + p * root - 1, spot={p: (0.5, 40.0)})
        assert status == "numeric" and "random points" in how, how
        assert (
            zero_test(root**3 + p * root - 1 + sp.Rational(1, 10**15), spot={p: (0.5, 40.0)})[0] == "failed"
        )

    def test_a_false_identity_fails(self) -> None:
        assert zero_test(sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1 + sp.Rational(1, 10**12))[0] == "failed"
        assert zero_test(x**2 - x)[0] == "failed"

    def test_large_values_are_judged_relatively(self) -> None:
        status, _ = zero_test(sp.exp(40 * x) * (1 + x) - sp.exp(40 * x) - x * sp.exp(40 * x), {x: (1, 2)})
        assert status == "symbolic"


class TestVerifyStep:
    def test_premise_is_reported_not_checked(self) -> None:
        assert verify_step(1, Step(sp.Eq(x, 2), "given", premise=True)).status == "premise"

    def test_substitutions(self) -> None:
        good = Step(sp.Eq(y, x**2), "square", using=((y, x * x),))
        bad = Step(sp.Eq(y, x**3), "square", using=((y, x * x),))
        assert verify_step(1, good).status == "symbolic"
        assert verify_step(1, bad).status == "failed"

    def test_solves(self) -> None:
        equation = sp.Eq(x**2 - 2, 0)
        assert verify_step(1, Step(sp.Eq(x, sp.sqrt(2)), "root", solves=equation)).passed
        assert not verify_step(1, Step(sp.Eq(x, sp.Integer(2)), "root", solves=equation)).passed

    def test_ode_and_initial_condition(self) -> None:
        t = sp.Symbol("t")
        ode = sp.Eq(f(t).diff(t), 3 * f(t))
        assert verify_step(1, Step(sp.Eq(f(t), 2 * sp.exp(3 * t)), "s", ode=(ode, {f(0): 2}))).passed
        wrong_ic = Step(sp.Eq(f(t), sp.exp(3 * t)), "s", ode=(ode, {f(0): 2}))
        wrong_rate = Step(sp.Eq(f(t), 2 * sp.exp(2 * t)), "s", ode=(ode, {f(0): 2}))
        assert not verify_step(1, wrong_ic).passed and not verify_step(1, wrong_rate).passed

    def test_inequalities_and_limits(self) -> None:
        assert verify_step(1, Step(sp.Gt(x**2 + 1, 0, evaluate=False), "positive")).passed
        assert not verify_step(1, Step(sp.Gt(y, 0, evaluate=False), "unknown sign")).passed
        assert verify_step(1, Step(sp.Eq(sp.Limit(1 / x, x, sp.oo), 0), "limit")).passed
        assert not verify_step(1, Step(sp.Eq(sp.Limit(x, x, sp.oo), -sp.oo), "limit")).passed

    def test_a_relation_evaluated_at_construction_is_refused(self) -> None:
        step = Step(sp.Eq(x, x), "trivially true")
        assert step.relation is sp.true and not verify_step(1, step).passed

    def test_undefined_functions_that_do_not_cancel_fail(self) -> None:
        assert not verify_step(1, Step(sp.Eq(f(x).diff(x), f(x)), "no")).passed


class TestTwin:
    p_x = Parameter(x, 0, math.inf, meaning="a length")
    p_y = Parameter(y, meaning="a stress")

    def test_validation_names_parameter_and_range(self) -> None:
        twin = Twin(x + y, (self.p_x, self.p_y), label="test")
        with pytest.raises(ValueError, match=r"'x' \(a length\) must be finite and in \(0, inf\); got -1"):
            twin(x=-1.0, y=0.0)
        with pytest.raises(ValueError, match="'y'"):
            twin(x=1.0, y=math.nan)
        with pytest.raises(ValueError, match="missing parameter 'y'"):
            twin(x=1.0)
        with pytest.raises(ValueError, match="unknown parameter 'z'"):
            twin(x=1.0, y=1.0, z=2.0)
        with pytest.raises(ValueError, match="'x'"):
            twin(x=[1.0, "a"], y=1.0)

    def test_constraints(self) -> None:
        twin = Twin(x + y, (self.p_x, self.p_y), (Constraint(y > -x, "y must exceed -x"),), label="t")
        assert twin(x=1.0, y=0.5) == 1.5
        with pytest.raises(ValueError, match="y must exceed -x"):
            twin(x=1.0, y=np.array([0.0, -2.0]))

    def test_piecewise_branches_are_evaluated_on_their_own_masks(self) -> None:
        expr = -sp.Piecewise((sp.sqrt(-y), y < 0), (sp.log(y + 1), True))
        twin = Twin(expr, (self.p_y,))
        with np.errstate(all="raise"):
            out = twin(y=np.array([-4.0, 0.0, math.e - 1]))
        assert np.allclose(out, [-2.0, 0.0, -1.0])

    def test_branch_continues_one_phase_past_its_boundary(self) -> None:
        expr = sp.Piecewise((x**2, x <= 1), (2 * x - 1, True))
        twin = Twin(expr, (self.p_x,), (Constraint(x <= 3, "x must be <= 3"),), label="t")
        assert twin(x=2.0) == 3.0 and twin.branch(0, x=2.0) == 4.0 and twin.branch(1, x=0.5) == 0.0
        assert twin.branch(0, x=5.0) == 25.0  # the constraint is not applied, the range still is
        with pytest.raises(ValueError, match="'x'"):
            twin.branch(0, x=-1.0)
        with pytest.raises(ValueError, match="takes exactly the parameters x"):
            twin.branch(0, x=1.0, y=2.0)
        assert Twin(x * y, (self.p_x, self.p_y)).branch(0, x=2.0, y=3.0) == 6.0

    def test_scalars_in_scalars_out_arrays_broadcast(self) -> None:
        twin = Twin(x * y, (self.p_x, self.p_y))
        assert isinstance(twin(x=2.0, y=3.0), float)
        assert twin(x=np.array([1.0, 2.0]), y=np.array([[1.0], [2.0]])).shape == (2, 2)

    def test_undeclared_symbols_are_refused(self) -> None:
        with pytest.raises(ValueError, match="undeclared symbols: y"):
            Twin(x + y, (self.p_x,))


def test_relative_error() -> None:
    assert relative_error([1.0, 2.0], [1.0, 2.0]) == 0.0
    assert relative_error([1.0, math.nan], [1.0, 2.0]) == math.inf
    assert relative_error([1.1], [1.0]) == pytest.approx(0.1)
    assert relative_error([1e-9, 1.0], [0.0, 1.0]) == pytest.approx(1e-3)  # judged on the curve's scale


class TestRegistry:
    def test_labels_and_duplicates(self) -> None:
        registry = Chapter()
        with pytest.raises(ValueError, match="not a chapter label"):
            registry.register("eq14")

        @registry.register("1.2")
        def build() -> Derivation:
            return Derivation(
                title="t",
                section="1.2",
                assumptions=(),
                steps=(Step(sp.Eq(x, 1), "g", premise=True),),
                result=sp.Eq(x, 1),
                printed=sp.Eq(x, 1),
                verdict="definition",
            )

        with pytest.raises(ValueError, match="registered twice"):
            registry.register("1.2")(build)
        assert registry["1.2"] is registry["1.2"]  # cached
        assert registry["1.2"].label == "1.2"  # the label is given once, to the registry

    def test_verdict_and_note_are_enforced(self) -> None:
        step = (Step(sp.Eq(x, 1), "g", premise=True),)
        with pytest.raises(ValueError, match="verdict"):
            Derivation(
                label="1.2",
                title="t",
                section="1.2",
                assumptions=(),
                steps=step,
                result=sp.Eq(x, 1),
                printed=sp.Eq(x, 1),
                verdict="fine",
            )
        with pytest.raises(ValueError, match="needs a note"):
            Derivation(
                label="1.2",
                title="t",
                section="1.2",
                assumptions=(),
                steps=step,
                result=sp.Eq(x, 1),
                printed=sp.Eq(x, 2),
                verdict="erratum",
            )

    def test_nearest_labels(self) -> None:
        assert chapter.nearest("1.21z")[0] == "1.21"
        assert chapter.nearest("1.3e")[0].startswith("1.3")
        assert len(chapter.nearest("growth")) == 3
        with pytest.raises(KeyError, match="nearest registered labels"):
            chapter["1.99"]


def test_large_piecewise_inputs_select_the_same_values_as_masks() -> None:
    # from 4096 points a two-phase result evaluates both branches everywhere and selects
    import numpy as np

    from morphosym import chapter

    rng = np.random.default_rng(1)
    times = rng.uniform(0.0, 8.0, 10_000)
    twin = chapter["1.5c"].twin
    whole = twin(t=times, L0=0.2, a=1.0, k=1.0)
    pieces = np.concatenate([twin(t=chunk, L0=0.2, a=1.0, k=1.0) for chunk in np.array_split(times, 10)])
    assert np.array_equal(whole, pieces) and np.all(np.isfinite(whole))


def _branch_altered(d, index: int):
    folded = sp.piecewise_fold(d.result.rhs)
    pieces = [(2 * e if i == index else e, c) for i, (e, c) in enumerate(folded.args)]
    return dataclasses.replace(d, result=sp.Eq(d.result.lhs, sp.Piecewise(*pieces)))


def test_the_conclusion_sees_every_branch() -> None:
    """(1.14b) with its first branch doubled passed verify_conclusion: the spot check's ranges never
    reached it. The conclusion now compares the last step with the result on every branch."""
    d = chapter["1.14b"]
    assert d.verify_conclusion().passed
    altered = _branch_altered(d, 0).verify_conclusion()
    # caught by the zero test's draws aimed at a missed branch, or by the branch-by-branch comparison
    assert not altered.passed and "branch" in altered.detail, altered.detail


@pytest.mark.slow
@pytest.mark.parametrize("label", ["1.2b", "1.5c", "1.14b", "1.16f", "1.21a", "1.50a"])
def test_the_conclusion_sees_every_branch_everywhere(label: str) -> None:
    d = chapter[label]
    for index in range(len(sp.piecewise_fold(d.result.rhs).args)):
        assert not _branch_altered(d, index).verify_conclusion().passed, (label, index)


def test_a_numeric_zero_test_samples_every_branch() -> None:
    """A difference that is off zero only on a narrow branch (x < 0.3 of x in (0.2, 5)) is found by
    the draws aimed at the branches the first draws missed; one that vanishes on every branch says
    so, and one with a branch out of reach says that too."""
    from morphosym._steps import zero_test

    x = sp.Symbol("x", positive=True)
    narrow = sp.Piecewise((1, x < sp.Rational(3, 10)), (0, True))
    status, how = zero_test(narrow, symbolic=False)
    assert status == "failed", how
    both = sp.Piecewise((sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1, x < 1), (0, True))
    status, how = zero_test(both, symbolic=False)
    assert status == "numeric" and "every branch reached" in how, how
    unreachable = sp.Piecewise((sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1, x < 1), (0, True))
    status, how = zero_test(unreachable, {x: (2.0, 3.0)}, symbolic=False)
    assert status == "numeric" and "not reached within the step's ranges" in how, how
