"""Independent numeric checks: what a check returns, how it is judged, and its report.

A :class:`Check` runs an independent computation that starts from the model's primitive statement
(an ODE, a boundary-value problem, an integral law) and returns, at each parameter set, one of

- ``(closed, reference)``: the record's right-hand side through its numeric twin, and independent
  values of the *measured quantity* (the result's left side as the chapter names it: α*, ∂S/∂t,
  lim σ(t)/t …). The machinery maps the reference through the record's own left side before the
  comparison, so that a left side scaled or replaced is judged too;
- :class:`Residual`: the record's ``lhs − rhs`` (both sides through its twins, an integral of it,
  say) against the same quantity computed independently;
- :class:`Slack`: for an inequality, the record's slack (``d.slack(lhs, rhs)``: rhs − lhs for ≤,
  lhs − rhs for ≥) against the independent slack at admissible states, which must be ≥ 0 (> 0 for a
  strict inequality): a reversed inequality gives the opposite sign and fails.

Values are compared at the precision the check declares: ``"mpmath"`` checks must return mpmath
numbers, and their error is measured in mpmath at the working precision, never through float64.
"""

from __future__ import annotations

import math
import random
import zlib
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from typing import Any

import mpmath
import numpy as np

#: a record (:class:`morphosym.Derivation`): a check is below the record it checks, so it names it only
#: in words (importing it would make the two modules a circle)
Derivation = Any

#: working precision of the ``"mpmath"`` checks, in decimal digits
MPMATH_DIGITS = 30


class CheckError(Exception):
    """A check that cannot judge the record (a wrong kind of evidence, a left side it cannot
    evaluate, a declared precision not kept): the check fails with this message."""


@dataclass(frozen=True)
class Slack:
    """An inequality's evidence: the record's slack and the independent slack (≥ 0 when admissible).

    ``closed`` is computed from the record's own relation, ``d.slack(lhs, rhs)``; ``reference`` from
    the independent computation at admissible states.
    """

    closed: Any
    reference: Any


@dataclass(frozen=True)
class Residual:
    """An equality's evidence as a residual: the record's ``lhs − rhs`` (both sides through the
    record's twins, ``d.lhs_twin`` and ``d.twin``) against the independent residual."""

    closed: Any
    reference: Any


@dataclass(frozen=True, eq=False)
class Check:
    """An independent numeric check of a result.

    Parameters
    ----------
    method
        What the independent computation is (solver, primitive statement it starts from).
    run
        ``run(derivation, params)``: ``(closed, reference)``, a :class:`Residual` or a
        :class:`Slack` (see the module docstring), at one parameter set.
    space
        ``{name: (low, high)}``: the admissible sample space of ``params`` (hypothesis draws here).
    samples
        Parameter sets for the default run of :meth:`Derivation.check`; together they must reach
        every branch of a ``Piecewise`` result.
    tolerance
        Largest admissible relative error.
    precision
        ``"float64"`` (scipy) or ``"mpmath"`` (:data:`MPMATH_DIGITS` digits, kept end to end).
    details
        Optional ``details(derivation, params) -> str``: a table (a convergence study, say) shown
        with the report.
    atol
        Optional ``atol(params) -> float``: the reference's own absolute accuracy, in the result's
        units (an ODE's absolute tolerance times the stress scale, say). A point passes where
        ``|closed − reference| <= tolerance·|reference|`` or the difference is within ``atol``
        (numpy's ``isclose``), so that a state whose values vanish (a stress-free tube) is judged
        by the reference's accuracy, not by its rounding noise.
    """

    method: str
    run: Callable[[Derivation, Mapping[str, float]], Any]
    space: Mapping[str, tuple[float, float]]
    samples: tuple[Mapping[str, float], ...]
    tolerance: float = 1e-8
    precision: str = "float64"
    details: Callable[[Derivation, Mapping[str, float]], str] | None = None
    atol: Callable[[Mapping[str, float]], float] | None = None

    def __post_init__(self) -> None:
        if self.precision not in ("float64", "mpmath"):
            raise ValueError(f"precision must be 'float64' or 'mpmath': {self.precision!r}")

    @property
    def digits(self) -> int:
        """Decimal digits of the working precision (15 for float64)."""
        return MPMATH_DIGITS if self.precision == "mpmath" else 15

    @property
    def precision_text(self) -> str:
        """The precision in words, as reports print it."""
        return f"mpmath, {MPMATH_DIGITS} digits" if self.precision == "mpmath" else "float64"


def sampled_check(
    method: str,
    run: Callable[[Derivation, Mapping[str, float]], Any],
    space: Mapping[str, tuple[float, float]],
    *,
    tolerance: float = 1e-8,
    precision: str = "float64",
    extra: tuple[Mapping[str, float], ...] = (),
    draws: int = 3,
    details: Callable[[Derivation, Mapping[str, float]], str] | None = None,
    atol: Callable[[Mapping[str, float]], float] | None = None,
) -> Check:
    """A :class:`Check` whose default samples are ``extra`` plus seeded draws from ``space``."""
    rng = random.Random(zlib.crc32(method.encode()))
    drawn = tuple({name: rng.uniform(low, high) for name, (low, high) in space.items()} for _ in range(draws))
    return Check(method, run, dict(space), tuple(extra) + drawn, tolerance, precision, details, atol)


@dataclass(frozen=True)
class CheckReport:
    """The outcome of one :class:`Check` over its parameter sets."""

    method: str
    parameters: tuple[Mapping[str, float], ...]
    max_rel_error: float
    tolerance: float
    passed: bool
    details: str = ""
    precision: str = "float64"
    failure: str = ""

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready form: method, precision, max_rel_error, tolerance, passed (and the parameters)."""
        out = {
            "method": self.method,
            "precision": self.precision,
            "max_rel_error": float(f"{self.max_rel_error:.6e}"),
            "tolerance": self.tolerance,
            "passed": self.passed,
            "parameters": [{k: float(f"{v:.12g}") for k, v in sorted(p.items())} for p in self.parameters],
        }
        if self.failure:
            out["failure"] = self.failure
        return out


@dataclass(frozen=True)
class Verification:
    """Every check report of one derivation."""

    label: str
    reports: tuple[CheckReport, ...]

    @property
    def passed(self) -> bool:
        """True when every check passed (vacuously for a definition without checks)."""
        return all(r.passed for r in self.reports)

    @property
    def max_rel_error(self) -> float:
        """The worst relative error over all checks (0 when there are none)."""
        return max((r.max_rel_error for r in self.reports), default=0.0)

    def __iter__(self) -> Iterator[CheckReport]:
        return iter(self.reports)

    def __len__(self) -> int:
        return len(self.reports)


# ---------------------------------------------------------------------------------- comparing
_MP_TYPES = (mpmath.mpf, mpmath.mpc, mpmath.matrix)


def _has_mp(value: Any) -> bool:
    if isinstance(value, _MP_TYPES):
        return True
    if isinstance(value, list | tuple):
        return any(_has_mp(v) for v in value)
    if isinstance(value, np.ndarray) and value.dtype == object:
        return any(_has_mp(v) for v in value.flat)
    return False


def _all_mp(value: Any) -> bool:
    """Whether every number in ``value`` is an mpmath number (a float64 in it would cap the precision)."""
    if isinstance(value, _MP_TYPES):
        return True
    if isinstance(value, list | tuple):
        return all(_all_mp(v) for v in value)
    if isinstance(value, np.ndarray) and value.dtype == object:
        return all(_all_mp(v) for v in value.flat)
    return isinstance(value, int) and not isinstance(value, bool)  # an exact integer loses nothing


def _flat_mp(value: Any) -> list[Any]:
    if isinstance(value, mpmath.matrix):
        return [value[i, j] for i in range(value.rows) for j in range(value.cols)]
    if isinstance(value, list | tuple):
        return [x for v in value for x in _flat_mp(v)]
    if isinstance(value, np.ndarray):
        return [x for v in value.ravel().tolist() for x in _flat_mp(v)]
    return [mpmath.mpmathify(value)]


def relative_error(closed: Any, reference: Any, floor: float = 0.0) -> float:
    """Largest pointwise relative error of ``closed`` against ``reference``.

    Each point is measured against ``max(|reference_i|, 1e-6 max|reference|, floor)`` so that a
    curve passing through zero is judged against its own scale (and a vanishing one against
    ``floor``, a check's ``atol`` over its tolerance); a NaN anywhere counts as an infinite
    error. Where either side holds mpmath numbers the error is computed in mpmath at the working
    precision (``mpmath.mp.dps``), so that a difference of 1e-18 is not lost to float64 rounding.
    """
    if _has_mp(closed) or _has_mp(reference):
        ref, val = _flat_mp(reference), _flat_mp(closed)
        if len(val) == 1 and len(ref) > 1:
            val = val * len(ref)
        if len(val) != len(ref):
            raise CheckError(f"closed form and reference differ in size: {len(val)} != {len(ref)}")
        if not all(mpmath.isfinite(x) for x in ref + val):
            return math.inf
        scale = max(abs(r) for r in ref)
        if scale == 0 and not floor:
            return float(max(abs(v) for v in val))
        least = max(scale * mpmath.mpf("1e-6"), mpmath.mpf(floor))
        return float(max(abs(v - r) / max(abs(r), least) for v, r in zip(val, ref, strict=True)))
    ref = np.atleast_1d(np.asarray(reference, dtype=float))
    val = np.atleast_1d(np.asarray(closed, dtype=float))
    if ref.shape != val.shape:
        val = np.broadcast_to(val, ref.shape)
    if not (np.all(np.isfinite(ref)) and np.all(np.isfinite(val))):
        return math.inf
    scale = float(np.max(np.abs(ref)))
    if scale == 0.0 and not floor:
        return float(np.max(np.abs(val)))
    return float(np.max(np.abs(val - ref) / np.maximum(np.abs(ref), max(1e-6 * scale, floor))))


def smallest(values: Any) -> float:
    """The smallest number in ``values`` (floats, arrays, mpmath numbers), as a float."""
    if _has_mp(values):
        return float(min(mpmath.re(x) for x in _flat_mp(values)))
    return float(np.min(np.asarray(values, dtype=float)))


def scale_of(values: Any) -> float:
    """The largest magnitude in ``values``, as a float."""
    if _has_mp(values):
        return float(max(abs(x) for x in _flat_mp(values)))
    return float(np.max(np.abs(np.asarray(values, dtype=float))))
