"""The grown bilayer tube for any isotropic incompressible energy W(I1, I2) of
:mod:`morphosym.constitutive`: its base state by quadrature and its plane-strain incremental moduli
(§1.4, the tube's ``W=`` keyword; morphosym's addition).

For a neo-Hookean tube the records T.1–T.7 give the stress in closed form; for any other W it has
none, and the same equilibrium is solved numerically from its primitive statement. The kinematics
are the chapter's (independent of W): in each layer r² = r₀² + J_G (R² − R₀²)/(κ λ), with the elastic
stretches α_θ = κ r/(γ_θ R), α_z = λ/γ_z, α_r = 1/(α_θ α_z). With W_i = ∂W/∂α_i the principal Cauchy
stresses are σ_i = α_i W_i − p̄, and the radial equilibrium dσ_rr/dr = (σ_θθ − σ_rr)/r, integrated
by Gauss–Legendre quadrature from the inner face (σ_rr(a) = −P), gives σ_rr; the inner radius a
makes σ_rr(b) = 0 (or r(B) = B for a tube held at its outer face). The resultant axial force is
2π ∫ σ_zz r dr and the cut ring's moment ∫ σ_θθ r dr, each reduced by one integration by parts to a
single quadrature of the stress differences.

The incremental moduli of an incompressible isotropic solid in its principal axes (Ogden's): A_iijj
= α_i α_j W_ij and, for i ≠ j, A_ijij = (α_i W_i − α_j W_j) α_i²/(α_i² − α_j²), which for W(I1, I2)
is 2 α_i² (W₁ + α_k² W₂) (k the third axis: no division, so equal stretches need no limit), and
A_ijji = A_ijij − α_i W_i. A neo-Hookean W gives µ δ_ij B_pq, the map of :func:`._plane.neo_hookean`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cache
from typing import Any

import numpy as np
import sympy as sp
from numpy.typing import ArrayLike
from scipy.optimize import brentq

from .._numeric import lambdified
from ..symbols import I1, I2
from . import _plane, incremental
from ._common import StateEnds, in_wall

__all__ = [
    "GeneralBilayer",
    "Material",
    "general_bilayer",
    "incremental_layers",
    "material",
    "moduli_3d",
    "plane_layers",
]

_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(64)

#: the stretches' symbols of the material functions (α_θ and α_z; α_r = 1/(α_θ α_z))
_AT, _AZ = sp.symbols("alpha_theta alpha_z", positive=True)


@dataclass(frozen=True)
class Material:
    """The material functions of one energy W(I1, I2), in the stretches (α_θ, α_z), α_r = 1/(α_θ α_z).

    ``value(at, az)`` is W itself, ``hoop(at, az)`` σ_θθ − σ_rr, ``axial(at, az)`` σ_zz − σ_rr,
    ``radial(at, az)`` α_r W_r (so p̄ = α_r W_r − σ_rr), ``moduli(at, az)`` the six plane moduli of
    :data:`._plane.MODULI` and ``rates(at, az)`` the α_θ-derivatives of A_rrrr, A_rrθθ, A_rθrθ, A_rθθr
    and α_r W_r.
    """

    energy: sp.Expr
    shear_modulus: float
    value: Any
    hoop: Any
    axial: Any
    radial: Any
    moduli: Any
    rates: Any


def _energy_of(W: Any, name: str = "W") -> sp.Expr:
    """W validated by :mod:`morphosym.constitutive` and with numbers for all its constants."""
    from ..theory.constitutive import _energy

    if isinstance(W, sp.Expr):
        strangers = sorted(str(x) for x in W.free_symbols if str(x) in ("I1", "I2") and x not in (I1, I2))
        if strangers:
            raise ValueError(
                f"parameter {name!r} uses symbols named {', '.join(strangers)} that are not morphosym's "
                "invariants: build it from morphosym.symbols.I1 and I2 (or with constitutive.parse_energy)"
            )
        unknown = sorted(str(f.func) for f in W.atoms(sp.core.function.AppliedUndef))
        if unknown:
            raise ValueError(f"parameter {name!r} contains undefined functions: {', '.join(unknown)}")
    try:
        expr = _energy(W)
    except ValueError as error:
        raise ValueError(str(error).replace("parameter 'W'", f"parameter {name!r}")) from None
    constants = sorted(str(x) for x in expr.free_symbols - {I1, I2})
    if constants:
        raise ValueError(
            f"parameter {name!r} must have numbers for its constants to solve the tube; it contains "
            f"{', '.join(constants)} (give them as numbers, e.g. constitutive.gent(1.0, 20.0))"
        )
    return expr


@cache
def _principal(energy: sp.Expr) -> tuple[sp.Expr, dict[str, sp.Expr], tuple[sp.Symbol, sp.Symbol, sp.Symbol]]:
    """W in the principal stretches (α_r, α_θ, α_z) and its fifteen incremental moduli of
    :data:`.incremental.MODULI`, written once for the plane and the 3D problems (Ogden's principal
    formulas): A_iijj = α_i α_j W_ij, A_ijij = 2α_i²(W₁ + α_k²W₂), A_ijji = −2α_i²α_j²W₂ (equal to
    A_ijij − α_i W_i)."""
    ar, at, az = sp.symbols("alpha_r alpha_theta alpha_z", positive=True)
    i1 = ar**2 + at**2 + az**2
    i2 = ar**2 * at**2 + at**2 * az**2 + az**2 * ar**2
    w = energy.subs({I1: i1, I2: i2}, simultaneous=True)
    w1 = sp.diff(energy, I1).subs({I1: i1, I2: i2}, simultaneous=True)
    w2 = sp.diff(energy, I2).subs({I1: i1, I2: i2}, simultaneous=True)
    alpha = {"r": ar, "t": at, "z": az}
    values = {}
    for name in incremental.MODULI:
        i, j, q, m = name[2:]
        if i == j and q == m:  # A_iiqq
            values[name] = alpha[i] * alpha[q] * sp.diff(w, alpha[i], alpha[q])
        elif i == q and j == m:  # A_ijij, k the third axis
            (third,) = set("rtz") - {i, j}
            values[name] = 2 * alpha[i] ** 2 * (w1 + alpha[third] ** 2 * w2)
        else:  # A_ijji
            values[name] = -2 * alpha[i] ** 2 * alpha[j] ** 2 * w2
    return w, values, (ar, at, az)


@cache
def _material(energy: sp.Expr) -> Material:
    w, values, (ar, at, az) = _principal(energy)
    first = [sp.diff(w, x) for x in (ar, at, az)]
    plane = {ar: 1 / (at * az)}
    hoop = (at * first[1] - ar * first[0]).subs(plane)
    axial = (az * first[2] - ar * first[0]).subs(plane)
    radial = (ar * first[0]).subs(plane)
    # the plane problem's moduli (:data:`._plane.MODULI`) picked from the fifteen by name
    moduli = [values[name].subs(plane) for name in _plane.MODULI]
    rates = [sp.diff(values[name].subs(plane), at) for name in _plane.RATES] + [sp.diff(radial, at)]
    at_rest = {I1: 3, I2: 3}
    shear = complex(sp.N(2 * (sp.diff(energy, I1) + sp.diff(energy, I2)).subs(at_rest)))
    if shear.imag or not math.isfinite(shear.real):
        raise ValueError(f"a real, finite shear modulus 2(W₁ + W₂) at rest (I1 = I2 = 3); it gives {shear}")
    args = (_AT, _AZ)
    rename = {at: _AT, az: _AZ}
    return Material(
        energy,
        shear.real,
        lambdified(args, w.subs(plane).subs(rename), "numpy"),
        lambdified(args, hoop.subs(rename), "numpy"),
        lambdified(args, axial.subs(rename), "numpy"),
        lambdified(args, radial.subs(rename), "numpy"),
        lambdified(args, [m.subs(rename) for m in moduli], "numpy"),
        lambdified(args, [m.subs(rename) for m in rates], "numpy"),
    )


@cache
def moduli_3d(energy: sp.Expr) -> tuple[Any, Any]:
    """The fifteen incremental moduli of :data:`.incremental.MODULI` of W in the stretches (α_θ, α_z),
    α_r = 1/(α_θ α_z), and the α_θ-derivatives of those of :data:`.incremental.RATES` followed by
    that of α_r W_r (T.8's equations for any W), from :func:`_principal`, each lambdified for numpy."""
    w, values, (ar, at, az) = _principal(energy)
    radial = ar * sp.diff(w, ar)
    plane = {ar: 1 / (at * az)}
    moduli = [values[name].subs(plane) for name in incremental.MODULI]
    rates = [sp.diff(values[name].subs(plane), at) for name in incremental.RATES]
    rates.append(sp.diff(radial.subs(plane), at))
    rename = {at: _AT, az: _AZ}
    args = (_AT, _AZ)
    return (
        lambdified(args, [m.subs(rename) for m in moduli], "numpy"),
        lambdified(args, [m.subs(rename) for m in rates], "numpy"),
    )


def material(W: Any, name: str = "W") -> Material:
    """The material functions of the energy W(I1, I2) (numeric constants), or a ValueError naming ``name``."""
    energy = _energy_of(W, name)
    try:
        made = _material(energy)
        with np.errstate(all="ignore"):  # the state at rest: α = 1, where every W is defined
            at_rest = [
                made.value(1.0, 1.0),
                made.hoop(1.0, 1.0),
                *made.moduli(1.0, 1.0),
                *made.rates(1.0, 1.0),
            ]
        finite = all(np.isfinite(complex(v)) and complex(v).imag == 0 for v in at_rest)
    except ValueError as error:
        raise ValueError(f"parameter {name!r} must give {error}") from None
    except (TypeError, ArithmeticError, AttributeError) as error:  # not differentiable, or not numeric
        raise ValueError(
            f"parameter {name!r} must be a differentiable function of I1, I2 with real values at rest: "
            f"{type(error).__name__}: {str(error)[:80]}"
        ) from None
    if not finite:
        raise ValueError(f"parameter {name!r} must have finite real stresses and moduli at rest (α = 1)")
    if not made.shear_modulus > 0:
        raise ValueError(
            f"parameter {name!r} must give a positive shear modulus 2(W₁ + W₂) at rest; it gives "
            f"{made.shear_modulus:g}"
        )
    return made


def _broadcast(value: Any, shape: tuple[int, ...]) -> np.ndarray:
    return np.broadcast_to(np.asarray(value, dtype=float), shape)


# --------------------------------------------------------------------------------- the base state
#: the quadrature's pieces are at most this wide in log r (a layer spanning decades of radius is
#: integrated piece by piece, each with the 64 Gauss–Legendre nodes)
_PIECE = 0.2


def _log_nodes(low: Any, high: Any) -> tuple[np.ndarray, np.ndarray]:
    """Nodes s and weights w of ∫_low^high f(s) ds/s = Σ w f(s), composite Gauss–Legendre in log s,
    for a float or an array of upper ends (the last axis runs over the nodes)."""
    top = np.log(np.asarray(high, dtype=float)) - math.log(low)
    pieces = max(1, math.ceil(float(np.max(np.abs(top), initial=0.0)) / _PIECE))
    width = top[..., None] / pieces
    starts = math.log(low) + width * np.arange(pieces)
    t = starts[..., None] + 0.5 * width[..., None] * (_NODES + 1.0)
    weights = np.broadcast_to(0.5 * width[..., None] * _WEIGHTS, t.shape)
    shape = (*np.shape(top), pieces * _NODES.size)
    return np.exp(t).reshape(shape), weights.reshape(shape)


@dataclass(frozen=True)
class _Layer:
    """One layer's kinematics: reference radii [R0, R1], current inner radius r0, growth, energy
    µ·W (a material and its factor µ), with the tube's λ and κ."""

    R0: float
    R1: float
    r0: float
    growth: tuple[float, float, float]
    mu: float
    material: Material
    lam: float
    kappa: float

    @property
    def jacobian(self) -> float:
        return math.prod(self.growth)

    @property
    def r1(self) -> float:
        return math.sqrt(self.r0**2 + self.jacobian * (self.R1**2 - self.R0**2) / (self.kappa * self.lam))

    def reference(self, r: Any) -> Any:
        return np.sqrt(self.R0**2 + self.kappa * self.lam * (r**2 - self.r0**2) / self.jacobian)

    def stretches(self, r: Any) -> tuple[Any, float]:
        return self.kappa * r / (self.growth[1] * self.reference(r)), self.lam / self.growth[2]

    def hoop(self, r: Any) -> Any:
        """σ_θθ − σ_rr at r."""
        at, az = self.stretches(r)
        return self.mu * np.asarray(self.material.hoop(at, az), dtype=float)

    def radial_rise(self, r: Any) -> Any:
        """∫_{r0}^{r} (σ_θθ − σ_rr)/s ds, by composite Gauss–Legendre quadrature in log s."""
        s, w = _log_nodes(self.r0, r)
        return np.sum(w * self.hoop(s), axis=-1)

    def integral(self, values: Any) -> float:
        """∫_{r0}^{r1} f(s) s ds of a function of the stretches, composite Gauss–Legendre in log s."""
        s, w = _log_nodes(self.r0, self.r1)
        return float(np.sum(w * values(s) * s * s))

    def admissible(self) -> bool:
        """Whether W, its stresses and its moduli are finite and real through the layer: the state
        lies in the energy's domain (Gent's I1 < 3 + J_m, no overflow of Fung's exponential)."""
        s, _ = _log_nodes(self.r0, self.r1)
        s = np.concatenate(([self.r0, self.r1], s))
        at, az = self.stretches(s)
        with np.errstate(all="ignore"):
            parts = [self.material.value(at, az), self.material.hoop(at, az), self.material.axial(at, az)]
            parts += [*self.material.moduli(at, az), *self.material.rates(at, az)]
        return all(np.all(np.isfinite(np.asarray(p, dtype=complex))) for p in parts) and all(
            not np.any(np.iscomplex(np.asarray(p))) for p in parts
        )


def _layers(spec: dict[str, Any], a: float, lam: float, kappa: float) -> list[_Layer]:
    inner = _Layer(spec["A"], spec["H"], a, spec["inner"], spec["mu_inner"], spec["W_inner"], lam, kappa)
    outer = _Layer(
        spec["H"], spec["B"], inner.r1, spec["outer"], spec["mu_outer"], spec["W_outer"], lam, kappa
    )
    return [inner, outer]


def _outer_radial(a: float, spec: dict[str, Any], lam: float, kappa: float) -> float:
    """σ_rr(b) for the inner radius a (σ_rr(a) = −P); NaN where the state leaves W's domain."""
    layers = _layers(spec, a, lam, kappa)
    if not all(layer.admissible() for layer in layers):
        return math.nan
    with np.errstate(all="ignore"):
        return -spec["pressure"] + sum(float(layer.radial_rise(layer.r1)) for layer in layers)


def _domain_error(spec: dict[str, Any]) -> StateEnds:
    return StateEnds(
        "no equilibrium inside the energy's domain: W, its stresses or its moduli are not finite at the "
        f"stretches the growth asks for (W_inner = {spec['W_inner'].energy}, W_outer = "
        f"{spec['W_outer'].energy}: past Gent's I1 = 3 + J_m, or an exponential beyond float64); reduce "
        "the growth"
    )


def _inner_radius(spec: dict[str, Any], lam: float, kappa: float, guess: float) -> float:
    """a from σ_rr(b) = 0. σ_rr(b) rises with a: from the guess, steps that grow geometrically down
    (σ_rr(b) > 0) or up (< 0) to a bracket; a step that leaves W's domain is halved (in log a) back
    towards the last admissible radius until the bracket closes or the domain is shown to end first."""

    def f(a: float) -> float:
        return _outer_radial(a, spec, lam, kappa)

    floor = 1e-12 * spec["A"]
    here, value = guess, f(guess)
    for k in range(1, 60):  # a start inside W's domain: radii ever further below and above the guess
        if math.isfinite(value):
            break
        here = guess * 1.05 ** ((k // 2 + 1) ** 1.5 * (1 if k % 2 else -1))
        value = f(here)
    else:
        raise _domain_error(spec)
    factor = 1.05
    for _ in range(400):
        if value == 0:
            return here
        step = here / factor if value > 0 else here * factor
        if step < floor:
            raise StateEnds(
                "no equilibrium with an open bore: the growth closes the inner face (a → 0); reduce the "
                "inner layer's growth or the pressure"
            )
        other = f(step)
        if not math.isfinite(other):  # out of W's domain: back towards the admissible side
            if factor < 1 + 1e-12:
                raise _domain_error(spec)
            factor = math.sqrt(factor)
            continue
        if (other > 0) != (value > 0) or other == 0:
            low, high = sorted((here, step))
            return float(brentq(f, low, high, xtol=1e-15 * spec["B"], rtol=1e-15, maxiter=500))
        here, value = step, other
        factor = min(factor**1.5, 10.0)
    raise StateEnds("no equilibrium: no inner radius makes the outer face traction-free")


def _fixed_radius(spec: dict[str, Any]) -> float:
    """a of the tube held at r(B) = B in plane strain (incompressibility alone)."""
    h2 = spec["B"] ** 2 - math.prod(spec["outer"]) * (spec["B"] ** 2 - spec["H"] ** 2)
    a2 = h2 - math.prod(spec["inner"]) * (spec["H"] ** 2 - spec["A"] ** 2)
    if not (h2 > 0 and a2 > 0):
        raise StateEnds("the growth closes the bore of the tube held at its outer radius")
    return math.sqrt(a2)


@dataclass(frozen=True)
class GeneralBilayer:
    """The grown bilayer tube of any energy W(I1, I2) in equilibrium (the ``W=`` path of
    :func:`~morphosym.tube.bilayer`): radii, axial stretch, opening factor κ and the stress by
    quadrature of the radial equilibrium.

    Attributes
    ----------
    A, H, B, inner, outer, mu_inner, mu_outer, axial, pressure
        As given to :func:`~morphosym.tube.bilayer`.
    W_inner, W_outer : sympy.Expr
        The layers' energies per unit modulus (layer i stores µ_i·W_i).
    a, h, b : float
        Current radii of the inner face, the interface and the outer face.
    axial_stretch : float
        λ (1 in plane strain).
    kappa : float
        The opening factor θ = κΘ (1 for the closed tube).
    """

    A: float
    H: float
    B: float
    inner: tuple[float, float, float]
    outer: tuple[float, float, float]
    mu_inner: float
    mu_outer: float
    axial: str
    pressure: float
    W_inner: sp.Expr
    W_outer: sp.Expr
    a: float
    h: float
    b: float
    axial_stretch: float
    kappa: float = 1.0
    _cache: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)

    @property
    def spec(self) -> dict[str, Any]:
        names = ("A", "H", "B", "inner", "outer", "mu_inner", "mu_outer", "axial", "pressure")
        spec = {name: getattr(self, name) for name in names}
        return {**spec, "W_inner": _material(self.W_inner), "W_outer": _material(self.W_outer)}

    @property
    def hoop_jump(self) -> float:
        """The jump of σ_θθ across the interface, outer minus inner side (σ_rr is continuous there)."""
        inner, outer = self.layers
        return float(outer.hoop(self.h) - inner.hoop(self.h))

    @property
    def layers(self) -> list[_Layer]:
        return _layers(self.spec, self.a, self.axial_stretch, self.kappa)

    def stress(self, radius: ArrayLike) -> tuple[Any, Any, Any]:
        """(σ_rr, σ_θθ, σ_zz) at current radius r in [a, b], by quadrature; at r = h the inner layer's.

        Parameters
        ----------
        radius : float or array
            Current radius, a <= r <= b.

        Returns
        -------
        tuple
            Floats for a float, arrays for an array.
        """
        where = in_wall(radius, self.a, self.b)
        inner, outer = self.layers
        out = [np.empty_like(where) for _ in range(3)]
        start = -self.pressure
        interface = start + float(inner.radial_rise(inner.r1))
        for layer, base, mask in ((inner, start, where <= self.h), (outer, interface, where > self.h)):
            if not np.any(mask):
                continue
            r = where[mask]
            radial = base + layer.radial_rise(r)
            at, az = layer.stretches(r)
            out[0][mask] = radial
            out[1][mask] = radial + layer.hoop(r)
            out[2][mask] = radial + layer.mu * np.asarray(layer.material.axial(at, az), dtype=float)
        if np.ndim(radius) == 0:
            return float(out[0]), float(out[1]), float(out[2])
        return out[0], out[1], out[2]

    def axial_force(self) -> float:
        """The resultant axial force 2π ∫ σ_zz r dr over the wall: zero for the free tube.

        By parts, ∫ σ_rr r dr = [σ_rr r²/2] − ½ ∫ (σ_θθ − σ_rr) r dr, so with σ_rr(a) = −P, σ_rr(b) = 0
        the force is 2π (P a²/2 + Σ ∫ (σ_zz − σ_rr − (σ_θθ − σ_rr)/2) r dr).
        """
        return _axial_force(self.spec, self.a, self.axial_stretch, self.kappa)

    def opened(self) -> GeneralBilayer:
        """The ring cut along a radius, opened into a sector θ = κΘ in plane strain with no pressure
        (as :meth:`Bilayer.opened <morphosym.tube.Bilayer.opened>`, whatever the tube's own axial
        condition): σ_rr = 0 on both faces and no moment on the cut, ∫ σ_θθ r dr =
        ½ ∫ (σ_θθ − σ_rr) r dr = 0."""
        if "opened" not in self._cache:
            self._cache["opened"] = _open(self)
        return self._cache["opened"]

    def opening_angle(self) -> float:
        """The opening angle Φ = 2π(1 − κ) of the cut ring, in radians, plane strain."""
        return 2 * math.pi * (1 - self.opened().kappa)


def _axial_force(spec: dict[str, Any], a: float, lam: float, kappa: float) -> float:
    total = spec["pressure"] * a * a / 2
    with np.errstate(all="ignore"):
        for layer in _layers(spec, a, lam, kappa):

            def part(s: Any, layer: _Layer = layer) -> Any:
                at, az = layer.stretches(s)
                axial = layer.mu * np.asarray(layer.material.axial(at, az), dtype=float)
                return axial - 0.5 * layer.hoop(s)

            total += layer.integral(part)
    return 2 * math.pi * total


def _moment(spec: dict[str, Any], a: float, kappa: float) -> float:
    with np.errstate(all="ignore"):
        return sum(0.5 * layer.integral(layer.hoop) for layer in _layers(spec, a, 1.0, kappa))


def _state(spec: dict[str, Any], a: float, lam: float, kappa: float) -> GeneralBilayer:
    layers = _layers(spec, a, lam, kappa)
    if not all(layer.admissible() for layer in layers):
        raise _domain_error(spec)
    names = ("A", "H", "B", "inner", "outer", "mu_inner", "mu_outer", "axial", "pressure")
    given = {name: spec[name] for name in names}
    energies = {"W_inner": spec["W_inner"].energy, "W_outer": spec["W_outer"].energy}
    return GeneralBilayer(
        **given, **energies, a=a, h=layers[0].r1, b=layers[1].r1, axial_stretch=lam, kappa=kappa
    )


def _open(t: GeneralBilayer) -> GeneralBilayer:
    """κ from the cut ring's moment, a(κ) from σ_rr(b) = 0 at each κ: a bracket grown around κ = 1."""
    spec = {**t.spec, "axial": "plane-strain", "pressure": 0.0}
    start = _inner_radius(spec, 1.0, 1.0, _first_guess(spec))

    def moment(kappa: float) -> float:
        return _moment(spec, _inner_radius(spec, 1.0, kappa, start), kappa)

    low, high = 0.95, 1.05
    for _ in range(40):
        if moment(low) * moment(high) < 0:
            break
        low, high = max(low / 1.2, 0.02), min(high * 1.2, 50.0)
    else:
        raise ValueError("no opened configuration: the cut ring's moment does not vanish for κ in [0.02, 50]")
    kappa = float(brentq(moment, low, high, xtol=1e-15, rtol=1e-15, maxiter=500))
    return _state(spec, _inner_radius(spec, 1.0, kappa, start), 1.0, kappa)


def _first_guess(spec: dict[str, Any]) -> float:
    """A start for the inner radius: the bore of the inner layer grown free of the outer one."""
    return spec["A"] * math.sqrt(spec["inner"][0] * spec["inner"][1])


def general_bilayer(spec: dict[str, Any], W: Any, outer_face: str = "free") -> GeneralBilayer:
    """The bilayer of ``spec`` (validated radii, growth, moduli, axial, pressure) with energy µ·W in
    each layer; ``W`` one energy or a pair (inner, outer). ``outer_face="fixed"`` holds r(B) = B."""
    if isinstance(W, tuple | list):
        if len(W) != 2:
            raise ValueError(f"W must be one energy or a pair (W_inner, W_outer), got {len(W)} entries")
        W_inner, W_outer = material(W[0], "W_inner"), material(W[1], "W_outer")
    else:
        W_inner = W_outer = material(W)
    spec = {**spec, "W_inner": W_inner, "W_outer": W_outer}
    if outer_face == "fixed":
        if spec["axial"] != "plane-strain" or spec["pressure"] != 0:
            raise ValueError("the tube held at its outer radius is solved in plane strain with no pressure")
        return _state(spec, _fixed_radius(spec), 1.0, 1.0)
    if spec["axial"] == "plane-strain":
        return _state(spec, _inner_radius(spec, 1.0, 1.0, _first_guess(spec)), 1.0, 1.0)
    guess = _first_guess(spec)

    def force(lam_: float) -> float:
        return _axial_force(spec, _inner_radius(spec, lam_, 1.0, guess), lam_, 1.0)

    low, high = 1.0 / 1.02, 1.02
    for _ in range(60):
        if force(low) * force(high) < 0:
            break
        low, high = low / 1.1, high * 1.1
    else:
        raise StateEnds("no axial stretch makes the resultant axial force vanish")
    lam = float(brentq(force, low, high, xtol=1e-15, rtol=1e-15, maxiter=500))
    return _state(spec, _inner_radius(spec, lam, 1.0, guess), lam, 1.0)


# ------------------------------------------------------------------------- the incremental moduli
def plane_layers(state: GeneralBilayer) -> list[_plane.PlaneLayer]:
    """The plane-strain incremental coefficients of :data:`._plane.Coefficients` in each layer (§1.4.4)."""
    out = []
    start = -state.spec["pressure"]
    for layer in state.layers:

        def coefficients(r: Any, layer: _Layer = layer, start: float = start) -> tuple[Any, ...]:
            with np.errstate(all="ignore"):
                values = _coefficients(layer, start, np.asarray(r, dtype=float))
            if not all(np.all(np.isfinite(v)) for v in values):
                raise StateEnds(
                    "the incremental moduli are not finite in the base state: it leaves the energy's domain"
                )
            return values

        nodes, _ = _log_nodes(layer.r0, layer.r1)
        shear = np.abs(np.asarray(coefficients(np.concatenate(([layer.r0, layer.r1], nodes)))[3]))
        spread = shear.max() / shear.min() if shear.min() > 0 else math.inf
        if not spread <= _plane.MODULI_RANGE:
            raise _plane.Unresolved(
                f"the base state's shear modulus A_rθrθ varies across a layer by {spread:.1e} (> "
                f"{_plane.MODULI_RANGE:.0e}): beyond what the folding solvers resolve in float64 (an "
                "energy that stiffens this steeply: reduce its exponent, or the growth)"
            )
        out.append(_plane.PlaneLayer(layer.r0, layer.r1, coefficients))
        start = start + float(layer.radial_rise(layer.r1))
    return out


def _coefficients(
    layer: _Layer, start: float, r: np.ndarray, moduli_of: Any = None, rates_of: Any = None
) -> tuple[Any, ...]:
    """The incremental coefficients of one layer at r (σ_rr(r0) = ``start``): the moduli, p̄, the
    r-derivatives of the moduli ``rates_of`` lists, p̄'. ``moduli_of`` and ``rates_of`` are functions
    of (α_θ, α_z), the rates' last entry that of α_r W_r: by default the plane moduli of
    :data:`._plane.Coefficients`, or those of :func:`moduli_3d` for T.8's equations."""
    moduli_of = layer.material.moduli if moduli_of is None else moduli_of
    rates_of = layer.material.rates if rates_of is None else rates_of
    at, az = layer.stretches(r)
    big = layer.reference(r)
    d_big = layer.kappa * layer.lam * r / (layer.jacobian * big)
    d_at = layer.kappa / (layer.growth[1] * big) * (1.0 - r * d_big / big)
    mu = layer.mu
    moduli = [mu * _broadcast(m, r.shape) for m in moduli_of(at, az)]
    rates = [mu * _broadcast(m, r.shape) * d_at for m in rates_of(at, az)]
    sigma_r = start + layer.radial_rise(r)
    pbar = mu * _broadcast(layer.material.radial(at, az), r.shape) - sigma_r
    d_pbar = rates[-1] - layer.hoop(r) / r
    values = (*moduli, pbar, *rates[:-1], d_pbar)
    return tuple(float(v) for v in values) if r.ndim == 0 else values


def incremental_layers(state: GeneralBilayer) -> list[incremental.Layer]:
    """The three-dimensional incremental coefficients of :data:`.incremental.COEFFICIENTS` in each
    layer of the base state, for T.8's Euler mode (the tube's ``W=`` in buckling)."""
    out = []
    start = -state.spec["pressure"]
    for layer in state.layers:
        moduli, rates = moduli_3d(layer.material.energy)

        def coefficients(
            r: Any, layer: _Layer = layer, start: float = start, moduli: Any = moduli, rates: Any = rates
        ) -> tuple[float, ...]:
            with np.errstate(all="ignore"):
                out = _coefficients(layer, start, np.asarray(float(r)), moduli, rates)
            if not all(math.isfinite(v) for v in out):
                raise StateEnds(
                    "the incremental moduli are not finite in the base state: it leaves the energy's domain"
                )
            return out

        out.append(incremental.Layer(layer.r0, layer.r1, layer.mu, coefficients))
        start = start + float(layer.radial_rise(layer.r1))
    return out
