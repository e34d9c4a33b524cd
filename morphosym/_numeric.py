"""Numeric machinery shared by every derivation: admissible parameters and the numeric twin.

A :class:`Parameter` is a named, validated input with its admissible range. A :class:`Twin` is the
lambdified right-hand side of a derivation's result: called with parameters by name, it accepts
floats or numpy arrays (broadcast together), rejects inadmissible values with a ``ValueError`` that
names the parameter and its range, and evaluates a ``Piecewise`` branch by branch on masks, so that a
branch is never evaluated outside its own phase (numpy would otherwise evaluate every branch
everywhere and warn about, or propagate, NaNs: sympy issues #15014, #28585).
"""

from __future__ import annotations

import contextlib
import contextvars
import math
import re
import sys
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import mpmath
import numpy as np
import sympy as sp

ArrayLike = float | int | np.ndarray | Sequence[float]


@dataclass(frozen=True)
class Parameter:
    """An admissible input of a numeric twin: a symbol with its range and meaning.

    Parameters
    ----------
    symbol
        The chapter symbol (its ``name`` is the keyword the twin takes).
    lower, upper
        Bounds of the admissible range (``-inf``/``inf`` for none).
    lower_open, upper_open
        Whether the bound itself is excluded.
    meaning
        A few words for error messages and documentation.
    """

    symbol: sp.Symbol
    lower: float = -math.inf
    upper: float = math.inf
    lower_open: bool = True
    upper_open: bool = True
    meaning: str = ""

    @classmethod
    def of(cls, symbol: sp.Symbol) -> Parameter:
        """The parameter a chapter symbol declares: its range from its assumptions (positive: (0, inf),
        nonnegative: [0, inf), otherwise any real), its meaning from :data:`morphosym.symbols.MEANINGS`.

        Raises
        ------
        ValueError
            The symbol declares no meaning (give it one in ``symbols.py``, or build the Parameter).
        """
        from .symbols import MEANINGS

        meaning = MEANINGS.get(symbol)
        if meaning is None:
            raise ValueError(f"the symbol {symbol.name} declares no meaning in morphosym.symbols")
        if symbol.is_positive:
            return cls(symbol, 0, math.inf, meaning=meaning)
        if symbol.is_nonnegative:
            return cls(symbol, 0, math.inf, lower_open=False, meaning=meaning)
        return cls(symbol, meaning=meaning)

    @property
    def name(self) -> str:
        """The keyword under which the twin takes this parameter."""
        return self.symbol.name

    def describe(self) -> str:
        """The admissible range in interval notation, e.g. ``(0, inf)``."""
        left = "(" if self.lower_open or math.isinf(self.lower) else "["
        right = ")" if self.upper_open or math.isinf(self.upper) else "]"
        return f"{left}{_fmt(self.lower)}, {_fmt(self.upper)}{right}"

    def _inside(self, low: float, high: float) -> bool:
        """Whether the whole range [low, high] of an array is finite and admissible (NaN: no)."""
        if not (math.isfinite(low) and math.isfinite(high)):
            return False
        above = low > self.lower if self.lower_open else low >= self.lower
        below = high < self.upper if self.upper_open else high <= self.upper
        return above and below

    def validate(self, value: Any) -> np.ndarray:
        """Return ``value`` as a float array, or raise ``ValueError`` naming this parameter."""
        try:
            array = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise ValueError(
                f"parameter {self.name!r} ({self.meaning}) must be a real number or an array of "
                f"real numbers in {self.describe()}; got {value!r}"
            ) from None
        if np.iscomplexobj(np.asarray(value)):
            raise ValueError(f"parameter {self.name!r} must be real; got {value!r}")
        if array.size and self._inside(float(array.min()), float(array.max())):
            return array  # two reductions, no temporaries: the fast path for large arrays
        bad = ~np.isfinite(array)
        if self.lower_open:
            bad |= array <= self.lower
        else:
            bad |= array < self.lower
        if self.upper_open:
            bad |= array >= self.upper
        else:
            bad |= array > self.upper
        # A NaN fails every comparison, so it is caught by isfinite above.
        if np.any(bad):
            offender = array[bad].flat[0] if array.ndim else float(array)
            raise ValueError(
                f"parameter {self.name!r} ({self.meaning}) must be finite and in "
                f"{self.describe()}; got {offender!r}"
            )
        return array


def _fmt(x: float) -> str:
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return repr(float(x)) if x != int(x) else str(int(x))


@dataclass(frozen=True)
class Constraint:
    """A condition joining several parameters, e.g. ``sigma > -E`` (the stretch stays positive)."""

    condition: sp.Basic
    message: str


def real_number(name: str, value: Any, what: str = "a finite number") -> float:
    """``value`` as a finite float, or a ValueError naming ``name``. A number is a number: ``True``, a
    string such as ``"2"``, a complex value or a container is refused, never coerced."""
    if isinstance(value, bool | str | bytes | complex) or not isinstance(
        value, int | float | np.integer | np.floating | sp.Number
    ):
        raise ValueError(f"{name} must be {what}, got {value!r} ({type(value).__name__})")
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"{name} must be {what}, got {value!r}")
    return number


def positive_number(name: str, value: Any) -> float:
    """``value`` as a finite float > 0, or a ValueError naming ``name``: the public functions' guard."""
    number = real_number(name, value, "a positive number")
    if not number > 0:
        raise ValueError(f"{name} must be a positive number, got {value!r}")
    return number


def number_triple(name: str, value: Any, meaning: str = "(γ_r, γ_θ, γ_z)") -> tuple[float, float, float]:
    """Three positive numbers in order, or a ValueError naming ``name``: a set or a mapping has no
    order and is refused (a set would be silently reordered)."""
    if not isinstance(value, tuple | list | np.ndarray) or len(value) != 3:
        raise ValueError(f"{name} must be a triple of positive numbers {meaning} in order, got {value!r}")
    try:
        return tuple(positive_number(name, v) for v in value)  # type: ignore[return-value]
    except ValueError:
        raise ValueError(f"{name} must be a triple of positive numbers {meaning}, got {value!r}") from None


def lambdified(args: Any, expr: Any, module: Any = "numpy") -> Callable[..., Any]:
    """The one place that compiles a SymPy expression (or a whole Matrix, at once) into a function:
    ``sympy.lambdify`` with common subexpressions eliminated, ``module`` ``"numpy"``, ``"math"``,
    ``"mpmath"`` or a list of namespaces. ``args`` is a symbol or a sequence of them.

    A ``Piecewise`` outside numpy is left without elimination: there it compiles to a conditional
    that evaluates one branch only, and hoisting the branches' common parts would evaluate them all
    (a square root of a negative number in the branch not taken, say)."""
    arguments = list(args) if isinstance(args, list | tuple) else args
    parts = expr if isinstance(expr, list | tuple) else [expr]
    lazy = module != "numpy" and any(isinstance(e, sp.Basic) and e.has(sp.Piecewise) for e in parts)
    return sp.lambdify(arguments, expr, modules=module, cse=not lazy)


_lambdify = lambdified


def _cancellation_free(expr: sp.Basic) -> sp.Basic:
    """``exp(x) − 1`` as ``expm1(x)``, ``log(1 + x)`` as ``log1p(x)`` (sympy.codegen's C99 rewrites):
    the float64 twin keeps its digits where x is small."""
    from sympy.codegen.rewriting import optimize, optims_c99

    if not expr.has(sp.exp, sp.log) or sp.count_ops(expr) > 300:
        return expr  # nothing to rewrite, or too large for the rewriter to be quick
    try:
        return optimize(expr, optims_c99)
    except Exception:  # a rewrite SymPy cannot carry out leaves the expression as it is
        return expr


#: branch hits of the Piecewise twins evaluated in the current check (see :func:`branch_coverage`)
_HITS: contextvars.ContextVar[dict[int, set[int]] | None] = contextvars.ContextVar("hits", default=None)


@contextlib.contextmanager
def branch_coverage() -> Iterator[dict[int, set[int]]]:
    """Record which branches of each Piecewise twin are evaluated inside the ``with`` block.

    Yields ``{id(twin): {branch indices}}``; a check's default run uses it to prove that its samples
    reach every branch of the result.
    """
    hits: dict[int, set[int]] = {}
    token = _HITS.set(hits)
    try:
        yield hits
    finally:
        _HITS.reset(token)


def _hit(twin: Twin, index: int) -> None:
    hits = _HITS.get()
    if hits is not None:
        hits.setdefault(id(twin), set()).add(index)


#: the scalar types that take the twin's fast path (see :meth:`Twin._scalar`)
_SCALARS = (float, int, np.float64)

#: decimal digits tried in turn by the high-precision evaluation until two agree
_DIGITS_LADDER = (40, 80, 160, 320, 640)
_HUGE, _SMALL = mpmath.mpf(10) ** 400, mpmath.mpf(10) ** -400  # far beyond float64 either way
_TINY = sys.float_info.min  # the smallest normal float64


class Twin:
    """The numeric twin of a result: the result's right-hand side, lambdified once.

    Called with the parameters by name (floats or arrays, broadcast together); returns a float when
    every input is a scalar, else an array. The float64 evaluation uses cancellation-free forms
    (expm1, log1p). Where it overflows, divides by zero, produces a NaN, or underflows to zero, the
    affected points are evaluated again in mpmath at rising precision until two precisions agree;
    a value beyond the range of float64 raises ``OverflowError`` naming the parameters, never a
    silent inf or NaN.
    """

    def __init__(
        self,
        expr: sp.Basic,
        parameters: Sequence[Parameter],
        constraints: Sequence[Constraint] = (),
        label: str = "",
        forms: Sequence[tuple[sp.Basic, sp.Basic | None]] = (),
    ) -> None:
        # A Piecewise inside an expression (−Piecewise(...), say) is folded to the top, so that
        # its branches are always evaluated on their own masks.
        self.expr = sp.sympify(expr)
        if not isinstance(self.expr, sp.MatrixBase):
            self.expr = sp.piecewise_fold(self.expr)
        self.parameters = tuple(parameters)
        self.constraints = tuple(constraints)
        self.label = label
        symbols = [p.symbol for p in self.parameters]
        self._symbols = symbols
        unknown = self.expr.free_symbols - set(symbols)
        if unknown:
            names = ", ".join(sorted(str(u) for u in unknown))
            raise ValueError(f"result of {label or 'derivation'} has undeclared symbols: {names}")
        if isinstance(self.expr, sp.Piecewise):
            self._branches = [
                (_lambdify(symbols, _cancellation_free(e), "numpy"), _lambdify(symbols, c, "numpy"))
                for e, c in self.expr.args
            ]
            self._whole = None
        else:
            self._branches = []
            self._whole = _lambdify(symbols, _cancellation_free(self.expr), "numpy")
        self._constraints = [(_lambdify(symbols, c.condition, "numpy"), c.message) for c in self.constraints]
        # evaluation forms: where a condition holds, a cancellation-free equal expression (proved
        # equal to the result below, to 20 digits), or None for the high-precision path
        self.forms = tuple(forms)
        for condition, alternative in self.forms:
            if alternative is not None:
                _validate_form(self.expr, alternative, condition, self.parameters, label)
        self._forms = [
            (
                _lambdify(symbols, condition, "numpy"),
                None if alternative is None else _lambdify(symbols, alternative, "numpy"),
            )
            for condition, alternative in self.forms
        ]
        if (
            len(self.forms) == 1
            and self.forms[0][0] is sp.true
            and self.forms[0][1] is not None
            and not isinstance(self.expr, sp.Piecewise)
        ):
            # a form that holds everywhere is the float64 twin itself: no second evaluation
            self._whole = _lambdify(symbols, _cancellation_free(self.forms[0][1]), "numpy")
            self._forms = []

    @property
    def names(self) -> tuple[str, ...]:
        """Parameter names, in the order of :attr:`parameters`."""
        return tuple(p.name for p in self.parameters)

    @property
    def branches(self) -> int:
        """The number of branches of a ``Piecewise`` result (0 for a plain one)."""
        return len(self._branches)

    def _product_alias(self, kwargs: Mapping[str, Any]) -> Mapping[str, Any]:
        """``kappa_u0`` for a result that depends on κ and u0 through their product only: one
        vocabulary with the public functions (``tumour.front_1d(t, l0, a, kappa_u0)``)."""
        if "kappa_u0" not in kwargs or "kappa_u0" in self.names:
            return kwargs
        if not {"kappa", "u0"} <= set(self.names) or {"kappa", "u0"} & set(kwargs):
            return kwargs
        symbols = {p.name: p.symbol for p in self.parameters}
        product = sp.Symbol("product", positive=True)
        expr = self.expr.rhs if isinstance(self.expr, sp.Equality) else self.expr
        if symbols["u0"] in sp.simplify(expr.subs(symbols["kappa"], product / symbols["u0"])).free_symbols:
            raise ValueError(f"{self.label} depends on kappa and u0 separately: give both, not kappa_u0")
        rest = {name: value for name, value in kwargs.items() if name != "kappa_u0"}
        return {**rest, "kappa": kwargs["kappa_u0"], "u0": 1.0}

    def _arrays(self, kwargs: Mapping[str, Any]) -> list[np.ndarray]:
        kwargs = self._product_alias(kwargs)
        unknown = sorted(set(kwargs) - set(self.names))
        if unknown:
            raise ValueError(
                f"unknown parameter {unknown[0]!r} for {self.label}; expected {', '.join(self.names)}"
            )
        missing = [n for n in self.names if n not in kwargs]
        if missing:
            raise ValueError(
                f"missing parameter {missing[0]!r} for {self.label}; expected {', '.join(self.names)}"
            )
        arrays = [p.validate(kwargs[p.name]) for p in self.parameters]
        for check, message in self._constraints:
            shape = np.broadcast_shapes(*(a.shape for a in arrays))
            with np.errstate(all="ignore"):  # a constraint is a comparison: its overflow decides nothing
                ok = np.broadcast_to(np.asarray(check(*arrays), dtype=bool), shape)
            if not np.all(ok):
                first = np.unravel_index(np.argmin(ok), shape) if shape else ()
                got = ", ".join(
                    f"{p.name}={float(np.broadcast_to(a, shape)[first])!r}"
                    for p, a in zip(self.parameters, arrays, strict=True)
                )
                raise ValueError(f"{self.label}: {message}; got {got}")
        return arrays

    def _scalar(self, kwargs: Mapping[str, Any]) -> float | None:
        """The twin at scalar parameters, where nothing needs the general path: every parameter a
        number inside its range, every constraint met, no Piecewise, no evaluation forms, and no
        floating-point event. The arithmetic is the general path's (the same lambdified function on
        the same 0-d arrays, −0.0 read as 0.0); None sends the call down the general path, which then
        raises the same errors and refines the same points."""
        if self._whole is None or self._forms or len(kwargs) != len(self.parameters):
            return None
        arrays = []
        for p in self.parameters:
            value = kwargs.get(p.name)
            if type(value) not in _SCALARS or not p._inside(float(value), float(value)):
                return None
            arrays.append(np.asarray(value, dtype=float))
        for check, _ in self._constraints:
            with np.errstate(all="ignore"):
                if not np.all(np.asarray(check(*arrays), dtype=bool)):
                    return None
        trouble = _Trouble()
        with np.errstate(over="call", invalid="call", divide="call", under="call", call=trouble):
            value = np.asarray(self._whole(*arrays), dtype=float)
        if value.shape != () or trouble.any:
            return None
        out = value + 0.0
        return float(out) if np.isfinite(out) else None

    def __call__(self, **kwargs: Any) -> Any:
        """Evaluate the twin; see the class docstring."""
        if not isinstance(self.expr, sp.MatrixBase):
            fast = self._scalar(kwargs)
            if fast is not None:
                return fast
        arrays = self._arrays(kwargs)
        scalar = all(a.ndim == 0 for a in arrays)
        if isinstance(self.expr, sp.MatrixBase):  # a matrix result: scalar inputs, a matrix out
            if not scalar:
                raise ValueError(f"{self.label}: a matrix result takes scalar parameters only")
            with np.errstate(all="ignore"):
                matrix = np.asarray(self._whole(*arrays), dtype=float) + 0.0
            if not np.all(np.isfinite(matrix)):
                matrix = self._precise_matrix([float(a) for a in arrays])
            return matrix
        shape = np.broadcast_shapes(*(a.shape for a in arrays)) if arrays else ()
        full = [np.broadcast_to(a, shape) for a in arrays]
        trouble = _Trouble()
        with np.errstate(over="call", invalid="call", divide="call", under="call", call=trouble):
            if self._whole is not None:
                value = np.asarray(self._whole(*full), dtype=float)
                fresh = value.shape == shape and value.flags.writeable
                if fresh and not any(np.may_share_memory(value, a) for a in full):
                    out = value  # the lambdified result is already a new array of the right shape
                else:
                    out = np.broadcast_to(value, shape).copy()
            else:
                out = self._piecewise(full, shape, trouble)
            precise = np.zeros(shape, dtype=bool)
            covered = np.zeros(shape, dtype=bool)
            for condition, alternative in self._forms:
                with np.errstate(all="ignore"):
                    mask = np.broadcast_to(np.asarray(condition(*full), dtype=bool), shape)
                if alternative is None:
                    precise |= mask
                elif np.any(mask):
                    covered |= mask
                    values = alternative(*(f[mask] for f in full))
                    out[mask] = np.broadcast_to(np.asarray(values, dtype=float), out[mask].shape)
        out += 0.0  # −0.0 (σ = −E t/(1 + t) at t = 0, say) reads as 0.0 (in place)
        if np.any(precise):
            for index in zip(*np.nonzero(precise), strict=True) if out.ndim else [()]:
                out[index] = self._precise([float(f[index]) for f in full])
        if trouble.any or not np.all(np.isfinite(out)):
            self._refine(out, full, trouble, settled=covered if self._forms else None)
        return float(out) if scalar else out

    def _piecewise(self, full: list[np.ndarray], shape: tuple[int, ...], trouble: _Trouble) -> np.ndarray:
        """A ``Piecewise`` result: each branch where it is the first whose condition holds.

        Small inputs, and results of more than two branches, evaluate each branch on its own points
        only (boolean masks), so that no branch is ever computed outside its phase. Two-phase
        results on large inputs (from 4096 points) evaluate both branches on every point, with
        floating-point warnings off, and select: the values outside a branch's phase are computed
        and discarded, about twice as fast as gathering the masks (benchmarks/run).
        """
        size = int(np.prod(shape)) if shape else 1
        if size >= 4096 and len(self._branches) <= 2:
            with np.errstate(all="ignore"):
                conditions = [
                    np.broadcast_to(np.asarray(c(*full), dtype=bool), shape) for _, c in self._branches
                ]
                values = [
                    np.broadcast_to(np.asarray(v(*full), dtype=float), shape) for v, _ in self._branches
                ]
            taken = np.zeros(shape, dtype=bool)
            for index, condition in enumerate(conditions):
                if np.any(condition & ~taken):
                    _hit(self, index)
                taken |= condition
            trouble.blind = True  # warnings were off: only a non-finite value tells
            return np.select(conditions, values, default=np.nan)
        out = np.full(shape, np.nan)
        todo = np.ones(shape, dtype=bool)
        for index, (value, condition) in enumerate(self._branches):
            with np.errstate(all="ignore"):
                selected = np.broadcast_to(np.asarray(condition(*full), dtype=bool), shape)
            mask = todo & selected
            if np.any(mask):
                _hit(self, index)
                out[mask] = value(*(f[mask] for f in full))
            todo &= ~mask
        return out

    # -- the high-precision fallback --------------------------------------------------------------
    def _refine(
        self, out: np.ndarray, full: list[np.ndarray], trouble: _Trouble, settled: np.ndarray | None = None
    ) -> None:
        """Evaluate again, in mpmath, the points where float64 failed (in place).

        ``settled`` marks finite points an evaluation form took care of: an underflow there is a
        negligible term of the form's series, not a lost value.
        """
        bad = ~np.isfinite(out)
        if trouble.under or trouble.blind:
            bad |= np.abs(out) < _TINY  # an underflow may have zeroed a value that is representable
        if trouble.over or trouble.invalid or trouble.divide or trouble.under:
            if out.ndim == 0 or out.size <= 64:
                redo = np.ones(out.shape, dtype=bool)
                if settled is not None and not (trouble.over or trouble.invalid or trouble.divide):
                    redo &= ~settled
                bad |= redo  # few points: the flag cannot say which, so all are redone
        if out.ndim == 0:
            if bad:
                out[()] = self._precise([float(f) for f in full])
            return
        for index in zip(*np.nonzero(bad), strict=True):
            out[index] = self._precise([float(f[index]) for f in full])

    def _mp_forms(self) -> list[tuple[Callable[..., Any], Callable[..., Any] | None]]:
        if not hasattr(self, "_mp_form_functions"):
            self._mp_form_functions = [
                (
                    _lambdify(self._symbols, condition, "mpmath"),
                    None if alternative is None else _lambdify(self._symbols, alternative, "mpmath"),
                )
                for condition, alternative in self.forms
            ]
        return self._mp_form_functions

    def _mp_functions(self) -> list[tuple[Callable[..., Any], Callable[..., Any] | None]]:
        if not hasattr(self, "_mp_pieces"):
            if isinstance(self.expr, sp.Piecewise):
                self._mp_pieces = [
                    (_lambdify(self._symbols, e, "mpmath"), _lambdify(self._symbols, c, "mpmath"))
                    for e, c in self.expr.args
                ]
            else:
                self._mp_pieces = [(_lambdify(self._symbols, self.expr, "mpmath"), None)]
        return self._mp_pieces

    def _mp_value(self, args: Sequence[Any], record: bool = False) -> Any:
        """The twin in mpmath at the current precision (the first branch whose condition holds).

        Where an evaluation form applies, the form: it exists because the result cancels there.
        """
        for condition, alternative in self._mp_forms():
            if alternative is not None and bool(condition(*args)):
                return alternative(*args)
        for index, (value, condition) in enumerate(self._mp_functions()):
            if condition is None or bool(condition(*args)):
                if record and condition is not None:
                    _hit(self, index)
                return value(*args)
        raise ValueError(f"{self.label}: no branch of the result holds at {self._point(args)}")

    def _point(self, args: Sequence[Any]) -> str:
        return ", ".join(f"{n}={float(v):.6g}" for n, v in zip(self.names, args, strict=True))

    def _precise(self, args: Sequence[float]) -> float:
        """One point in mpmath, at rising precision until two agree; then as a float64, or an error."""
        previous = None
        for digits in _DIGITS_LADDER:
            with mpmath.workdps(digits):
                try:
                    value = mpmath.mpmathify(self._mp_value([mpmath.mpf(x) for x in args]))
                except ZeroDivisionError:
                    raise ValueError(f"{self.label}: the result is singular at {self._point(args)}") from None
                if previous is not None and (
                    value == previous or abs(value - previous) <= mpmath.mpf(10) ** -17 * abs(value)
                ):
                    break
                if (
                    previous is not None
                    and isinstance(value, mpmath.mpf)
                    and isinstance(previous, mpmath.mpf)
                ):
                    # beyond float64 on the same side at two precisions: its size is settled
                    if 0 < abs(value) < _SMALL and 0 < abs(previous) < _SMALL:
                        return 0.0
                    if abs(value) > _HUGE and abs(previous) > _HUGE and (value > 0) == (previous > 0):
                        break
                previous = value
        else:
            raise ValueError(
                f"{self.label}: no stable value at {self._point(args)} (the result cancels beyond "
                f"{_DIGITS_LADDER[-1]} digits there)"
            )
        if isinstance(value, mpmath.mpc):
            if value.imag != 0 and abs(value.imag) > mpmath.mpf(10) ** -25 * abs(value):
                raise ValueError(f"{self.label}: the result is not real at {self._point(args)}")
            value = value.real
        if not mpmath.isfinite(value):
            raise ValueError(f"{self.label}: the result is not finite at {self._point(args)}")
        if abs(value) > sys.float_info.max:
            exponent = int(mpmath.floor(mpmath.log10(abs(value))))
            size = f"about {'-' if value < 0 else ''}1e{exponent}" if exponent < 10**6 else "beyond 1e1000000"
            raise OverflowError(
                f"{self.label}: the result, {size}, is beyond the range of double precision (1.8e308) at "
                f"{self._point(args)}"
            )
        return float(value)

    def _precise_matrix(self, args: Sequence[float]) -> np.ndarray:
        entries = [Twin(entry, self.parameters, label=self.label) for entry in self.expr]
        values = [e._precise(args) for e in entries]
        return np.array(values, dtype=float).reshape(self.expr.shape)

    def branch(self, index: int, **kwargs: Any) -> Any:
        """Evaluate branch ``index`` of a ``Piecewise`` result (0 for a plain one), ignoring the
        branch conditions and the constraints: the analytic continuation of one phase.

        For integrators that locate a phase boundary by an event: their stages may overshoot the
        boundary, and must see the smooth law of the phase they are in, not the kink. Parameters
        are still validated against their ranges.
        """
        if not hasattr(self, "_continued"):
            pieces = [e for e, _ in self.expr.args] if isinstance(self.expr, sp.Piecewise) else [self.expr]
            self._continued = [_lambdify(self._symbols, piece, "numpy") for piece in pieces]
        unknown = sorted(set(kwargs) - set(self.names))
        if unknown or len(kwargs) != len(self.names):
            raise ValueError(f"{self.label}: branch() takes exactly the parameters {', '.join(self.names)}")
        arrays = [p.validate(kwargs[p.name]) for p in self.parameters]
        out = np.asarray(self._continued[index](*arrays), dtype=float) + 0.0
        return float(out) if out.ndim == 0 else out

    def mp(self, **kwargs: Any) -> Any:
        """Evaluate the twin in mpmath at the current ``mpmath.mp.dps`` (scalars only)."""
        self._arrays({n: float(v) for n, v in kwargs.items()})
        missing = [n for n in self.names if n not in kwargs]
        if missing:
            raise ValueError(f"missing parameter {missing[0]!r} for {self.label}")
        if isinstance(self.expr, sp.MatrixBase):
            if not hasattr(self, "_mp_matrix"):
                self._mp_matrix = _lambdify(self._symbols, self.expr, "mpmath")
            return self._mp_matrix(*(kwargs[n] for n in self.names))
        return self._mp_value([kwargs[n] for n in self.names], record=True)


def _validate_form(
    expr: sp.Basic, alternative: sp.Basic, condition: sp.Basic, parameters: Sequence[Parameter], label: str
) -> None:
    """Prove, to 20 digits (at 90) at random admissible points where ``condition`` holds, that an
    evaluation form equals the result; a form that does not (a mutated result, say) is refused."""
    import random

    symbols = [p.symbol for p in parameters]
    value, other = (_lambdify(symbols, e, "mpmath") for e in (expr, alternative))
    holds = _lambdify(symbols, condition, "math")
    rng = random.Random(20261215)
    checked = 0
    for _ in range(2000):
        point = []
        for p in parameters:
            low = p.lower if math.isfinite(p.lower) else -1e3
            high = p.upper if math.isfinite(p.upper) else 1e3
            if low >= 0:
                point.append(10 ** rng.uniform(math.log10(max(low, 1e-3)), math.log10(max(high, 1e-2))))
            else:
                point.append(rng.uniform(max(low, -1e3), min(high, 1e3)))
        try:
            if not holds(*point):
                continue
        except (ValueError, ZeroDivisionError, OverflowError):
            continue
        # at 90 digits, so that the result's own cancellation (the reason for the form) is resolved
        with mpmath.workdps(90):
            args = [mpmath.mpf(x) for x in point]
            first, second = mpmath.mpmathify(value(*args)), mpmath.mpmathify(other(*args))
            if abs(first - second) > mpmath.mpf(10) ** -20 * max(abs(first), mpmath.mpf(10) ** -300):
                raise ValueError(
                    f"{label}: the evaluation form for {condition} does not equal the result "
                    f"(at {dict(zip((p.name for p in parameters), point, strict=True))})"
                )
        checked += 1
        if checked == 12:
            return
    raise ValueError(f"{label}: too few admissible points where {condition} holds to prove the form")


class _Trouble:
    """The floating-point events of one evaluation (numpy's error callback)."""

    def __init__(self) -> None:
        self.over = self.invalid = self.divide = self.under = self.blind = False

    @property
    def any(self) -> bool:
        return self.over or self.invalid or self.divide or self.under or self.blind

    def __call__(self, kind: str, flag: int) -> None:
        kind = kind.lower()
        if "overflow" in kind:
            self.over = True
        elif "underflow" in kind:
            self.under = True
        elif "divide" in kind:
            self.divide = True
        else:
            self.invalid = True


def call_as(
    twin: Twin,
    names: Mapping[str, str],
    fixed: Mapping[str, Any] | None = None,
    meanings: Mapping[str, str] | None = None,
    **values: Any,
) -> Any:
    """Call ``twin`` for a public function whose arguments have other names (``{public: twin}``).

    The arguments are validated under their public names first, so that an error names what the
    caller passed (``kappa_u0``, ``Ub``), never an internal symbol; the twin's own messages are
    rewritten the same way.
    """
    by_name = {p.name: p for p in twin.parameters}
    inverse = {inner: public for public, inner in names.items()}
    arguments = dict(fixed or {})
    for public, value in values.items():
        inner = names.get(public, public)
        parameter = by_name[inner]
        renamed = Parameter(
            sp.Symbol(public),
            parameter.lower,
            parameter.upper,
            parameter.lower_open,
            parameter.upper_open,
            (meanings or {}).get(public, parameter.meaning.replace(inner, public)),
        )
        renamed.validate(value)
        arguments[inner] = value
    try:
        return twin(**arguments)
    except (ValueError, OverflowError) as error:
        message = str(error)
        for inner, public in inverse.items():
            message = re.sub(rf"\b{re.escape(inner)}\b(?==)", public, message)
        raise type(error)(message) from None


def solve_ivp_strict(rhs: Callable[..., Any], span: tuple[float, float], y0: Any, **kwargs: Any) -> Any:
    """``scipy.integrate.solve_ivp`` (DOP853, rtol 1e-12 unless overridden) that raises when it fails."""
    from scipy.integrate import solve_ivp

    options = {"method": "DOP853", "rtol": 1e-12, "atol": 1e-14}
    options.update(kwargs)
    solution = solve_ivp(rhs, span, np.atleast_1d(np.asarray(y0, dtype=float)), **options)
    if not solution.success:
        raise RuntimeError(f"solve_ivp failed: {solution.message}")
    return solution


def invert_increasing(law: Callable[[float], float], stress: float, hint: float | None = None) -> float:
    """The stretch α > 0 at which the (increasing) law gives ``stress``: bracketed brentq.

    ``hint``, a stretch near the answer (the last one, inside an ODE's right-hand side), starts the
    bracket there, widened from 1e-6 of it by factors of 16 up to 6.6 %; without it, or where that
    finds no sign change, or the law cannot be evaluated there (it raises, or is not finite), the
    bracket is grown from α = 1 by halving and doubling, as without a hint. Either way brentq then
    solves to the same relative tolerance (8.9e-16)."""
    from scipy.optimize import brentq

    known: dict[float, float] = {}
    given = law

    def law(x: float) -> float:  # each stretch evaluated once (the bracket's ends are asked again)
        if x not in known:
            known[x] = given(x)
        return known[x]

    bracket = _near(law, stress, hint) if hint is not None and hint > 0 and math.isfinite(hint) else None
    if bracket is None:
        low, high = 1.0, 1.0
        for _ in range(2000):
            if law(low) <= stress:
                break
            low /= 2.0
        for _ in range(2000):
            if law(high) >= stress:
                break
            high *= 2.0
        if not law(low) <= stress <= law(high):
            raise ValueError(f"no positive stretch carries the stress {stress!r}")
    else:
        low, high = bracket
    if low == high:
        return low
    return brentq(lambda x: law(x) - stress, low, high, xtol=1e-300, rtol=8.9e-16, maxiter=500)


def _near(law: Callable[[float], float], stress: float, hint: float) -> tuple[float, float] | None:
    """A bracket [low, high] of ``stress`` around ``hint`` (see :func:`invert_increasing`), or None
    where there is none within 6.6 % of it or the law fails there (the caller then starts at 1)."""
    try:
        at = law(hint)
        if not math.isfinite(at):
            return None
        if at == stress:
            return hint, hint
        width = 1e-6
        while width <= 1.0:
            other = hint * (1 + width) if at < stress else hint / (1 + width)
            value = law(other)
            if not math.isfinite(value):
                return None
            if (value >= stress) if at < stress else (value <= stress):
                return (hint, other) if at < stress else (other, hint)
            width *= 16
    except (ArithmeticError, ValueError):  # outside the law's domain (a math domain error, overflow)
        return None
    return None
