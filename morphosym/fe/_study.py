"""A benchmark's outcome and its convergence studies: FE error against the bulk modulus and the
mesh size, and the observed orders (fitted, never assumed)."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

__all__ = ["Benchmark", "observed_order", "study"]

#: an error below this is rounding: no order can be observed from it
ROUNDING = 1e-12


@dataclass(frozen=True)
class Benchmark:
    """One FE benchmark's outcome: the FE value, the closed form, and its errors against K and h.

    Attributes
    ----------
    name, label, quantity : str
        The benchmark, the record it verifies, and what is compared.
    fe, closed, error : float
        The FE value on the finest mesh at the largest K, the closed form, and the error
        (relative, or absolute where the closed form is 0).
    study : tuple of (float, float)
        (bulk modulus K/µ, error) on one mesh.
    order : float
        The observed order of the error in 1/K (nan where it is at rounding).
    mesh : tuple of (float, float)
        (element size h, error) at one K.
    mesh_order : float
        The observed order in h; nan where the error does not depend on h (a homogeneous
        solution, which the elements represent exactly: mesh-exact).
    tolerance : float
        The largest error accepted, set from the convergence study (``passed`` compares).
    variable : str
        What ``study`` varies: ``"1/K"``; ``"t"`` for a small-strain limit (error against t); ``"Δt"``
        for a time integration whose error is neither K's nor h's.
    """

    name: str
    label: str
    quantity: str
    fe: float
    closed: float
    error: float
    study: tuple[tuple[float, float], ...]
    order: float
    mesh: tuple[tuple[float, float], ...] = ()
    mesh_order: float = float("nan")
    variable: str = "1/K"
    tolerance: float = float("inf")

    @property
    def passed(self) -> bool:
        """Whether the error is within the tolerance that the convergence study supports."""
        return bool(self.error <= self.tolerance)

    def order_text(self) -> str:
        """The observed orders in words."""
        first = "exact (rounding)" if math.isnan(self.order) else f"{self.order:.2f} in {self.variable}"
        if not self.mesh:
            return first
        second = "mesh-exact" if math.isnan(self.mesh_order) else f"{self.mesh_order:.2f} in h"
        return f"{first}; {second}"

    def row(self) -> tuple[str, ...]:
        """The benchmark as a table row."""
        return (
            self.name,
            f"({self.label})",
            self.quantity,
            f"{self.fe:.10g}",
            f"{self.closed:.10g}",
            f"{self.error:.1e}",
            self.order_text(),
            f"passed (<= {self.tolerance:.0e})" if self.passed else f"FAILED (> {self.tolerance:.0e})",
        )

    def as_dict(self) -> dict[str, object]:
        """The benchmark as plain data (for the cache and JSON)."""
        return {
            "name": self.name,
            "label": self.label,
            "quantity": self.quantity,
            "fe": self.fe,
            "closed": self.closed,
            "error": self.error,
            "study": [list(p) for p in self.study],
            "order": self.order,
            "mesh": [list(p) for p in self.mesh],
            "mesh_order": self.mesh_order,
            "variable": self.variable,
            "tolerance": self.tolerance,
        }

    @classmethod
    def from_dict(cls, data: dict) -> Benchmark:
        """The inverse of :meth:`as_dict`."""
        return cls(
            name=data["name"],
            label=data["label"],
            quantity=data["quantity"],
            fe=float(data["fe"]),
            closed=float(data["closed"]),
            error=float(data["error"]),
            study=tuple((float(a), float(b)) for a, b in data["study"]),
            order=float(data["order"]),
            mesh=tuple((float(a), float(b)) for a, b in data["mesh"]),
            mesh_order=float(data["mesh_order"]),
            variable=data["variable"],
            tolerance=float(data["tolerance"]),
        )


def observed_order(pairs: Sequence[tuple[float, float]], inverse: bool = False) -> float:
    """The least-squares slope of log error against log of the parameter (or of its inverse).

    Parameters
    ----------
    pairs : sequence of (float, float)
        (parameter, error).
    inverse : bool
        Fit against 1/parameter (for K: the error in 1/K).

    Returns
    -------
    float
        The observed order; nan with fewer than two errors above rounding.
    """
    if any(not (math.isfinite(p) and math.isfinite(e)) for p, e in pairs):
        raise ValueError(f"pairs must hold finite (parameter, error) values, got {list(pairs)!r}")
    usable = [(p, e) for p, e in pairs if e > ROUNDING and p > 0]
    if len(usable) < 2:
        return float("nan")
    xs = [math.log(1 / p if inverse else p) for p, _ in usable]
    ys = [math.log(e) for _, e in usable]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    denominator = sum((x - mx) ** 2 for x in xs)
    if denominator == 0:  # one parameter value only: no slope to observe
        return float("nan")
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys, strict=True)) / denominator


def study(
    run: Callable[[float], float], closed: float, parameters: Sequence[float], absolute: bool = False
) -> tuple[float, tuple[tuple[float, float], ...]]:
    """Run ``run(parameter)`` for each parameter; return the last value and the (parameter, error)
    pairs, the error relative to ``closed`` (absolute where ``absolute`` or ``closed`` is 0)."""
    pairs = []
    value = float("nan")
    for parameter in parameters:
        value = float(run(parameter))
        error = abs(value - closed) if absolute or closed == 0 else abs(value / closed - 1)
        pairs.append((float(parameter), error))
    return value, tuple(pairs)


def mesh_exact(pairs: Sequence[tuple[float, float]]) -> bool:
    """Whether the errors do not depend on h: all equal within 10 % or all at rounding."""
    errors = [e for _, e in pairs]
    if max(errors) <= ROUNDING * 1e3:
        return True
    return max(errors) <= 1.1 * min(errors)
