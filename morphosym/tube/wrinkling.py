"""Mucosal folding: circumferential wrinkling of a growing bilayer tube in plane strain, the
stability analysis the chapter's conclusion names (§1.4.4, morphosym's addition).

The tube of :func:`~morphosym.tube.bilayer` in plane strain: the inner layer A <= R <= H (the
mucosa) grows by G = diag(γ_r, γ_θ, 1) along a path set by one growth factor g, ``"isotropic"``
(γ_r = γ_θ = g) or ``"hoop"`` (γ_r = 1, γ_θ = g); the outer layer H <= R <= B (the submucosa) does
not grow, or grows by a fixed G of its own. Neo-Hookean layers with moduli µ_inner, µ_outer. The
inner face is traction-free; the outer face is traction-free (``"free"``) or held at its reference
radius (``"fixed"``, r(B) = B). The base state is the bilayer's residual stress (records T.1–T.3);
on it, the incremental displacement (U(r) cos nθ, V(r) sin nθ) with the incremental pressure
Q(r) cos nθ satisfies the plane-strain incremental equations of :mod:`._plane` (derived with
SymPy), with continuous displacement and traction at the interface and the face conditions above.

For each mode n >= 2 the critical growth g_cr(n) is the first g > 1 at which a non-trivial
increment exists; the selected pattern is n_cr = argmin g_cr(n). Two independent solvers find it
(the compound matrix method and Chebyshev collocation); they share only the derived system.

For many folds the mode lives in a boundary layer at the inner face, whose local state is a
half-space compressed along the face: the critical hoop stretch of the face then tends to Biot's
surface-instability stretch, the real root of λ³ + λ² + λ − 1 = 0 (:func:`biot_stretch`, the
record T.10, derived from the half-space's own incremental problem).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp
from scipy.optimize import brentq

from .._numeric import number_triple, positive_number
from . import _plane
from ._common import StateEnds

__all__ = ["Folding", "biot_condition", "biot_stretch", "folding"]

GROWTH = ("isotropic", "hoop")
OUTER_FACES = _plane.FACES
METHODS = ("collocation", "compound")
#: the most folds solved: the two solvers agree to 4e-12 at n = 200 (collocation with its 90
#: points per layer resolves the face's boundary layer of width about r/n); beyond, it is untested
MAX_FOLDS = 200

#: the growth factors scanned for the first root: from 1 to this bound
_G_MAX = 8.0
#: the scan's step in g (each bracket is then refined to float64 by Brent's method; a local minimum
#: of the condition's size between steps is searched for a close pair of roots)
_G_STEP = 0.05


def biot_condition() -> sp.Expr:
    """Biot's surface-instability condition of a neo-Hookean half-space in plane strain (T.10).

    Read from the record T.10, which derives it from the half-space's two decaying modes: its
    factored condition (λ − 1)(λ³ + λ² + λ − 1) = 0 without the factor λ − 1 (no compression).

    Returns
    -------
    sympy.Expr
        The polynomial in λ whose root in (0, 1) is Biot's critical stretch: λ³ + λ² + λ − 1.
    """
    from .._derivation import chapter

    factored = next(
        step.relation.lhs
        for step in chapter["T.10"].steps
        if isinstance(step.relation, sp.Equality)
        and step.relation.rhs == 0
        and isinstance(step.relation.lhs, sp.Mul)
        and len(step.relation.lhs.args) == 2
    )
    (cubic,) = [f for f in factored.args if sp.degree(f, *f.free_symbols) == 3]
    return sp.expand(cubic)


def biot_stretch() -> float:
    """Biot's critical stretch of a compressed neo-Hookean half-space, λ³ + λ² + λ − 1 = 0 (T.10).

    Returns
    -------
    float
        λ_B ≈ 0.543689 (a compressive strain of about 46 %): the result of the record T.10.
    """
    from .._derivation import chapter

    return float(sp.N(chapter["T.10"].result.rhs, 30))


@dataclass(frozen=True)
class Folding:
    """The circumferential wrinkling of a growing bilayer tube: g_cr(n) for each mode, and the pattern.

    Attributes
    ----------
    A, H, B : float
        Reference radii of the inner face, the interface and the outer face.
    growth : str
        ``"isotropic"`` or ``"hoop"``: the inner layer's growth path.
    mu_inner, mu_outer : float
        The layers' shear moduli.
    outer_face : str
        ``"free"`` or ``"fixed"``.
    modes : tuple of int
        The modes n compared.
    method : str
        ``"collocation"`` or ``"compound"``: the solver of the incremental problem.
    """

    A: float
    H: float
    B: float
    path: str
    mu_inner: float
    mu_outer: float
    outer_face: str
    modes: tuple[int, ...]
    method: str
    outer_growth: tuple[float, float, float] = (1.0, 1.0, 1.0)
    W: Any = None
    _cache: dict[Any, Any] = field(default_factory=dict, repr=False, compare=False)

    def critical(self, n: int) -> float:
        """The critical growth g_cr(n) of mode n: the first g > 1 with a non-trivial increment.

        Parameters
        ----------
        n : int
            The number of folds, 2 <= n <= 200.

        Returns
        -------
        float
            g_cr(n); ``math.inf`` where no g up to 8 makes mode n unstable (the base state stays
            stable, or it ends first: the bore closes, or the stretches leave W's domain, such as
            Gent's I1 < 3 + J_m).
        """
        if isinstance(n, bool) or not isinstance(n, int | np.integer) or not 2 <= n <= MAX_FOLDS:
            raise ValueError(f"n must be an integer >= 2 and <= {MAX_FOLDS} (the number of folds), got {n!r}")
        n = int(n)
        if n not in self._cache:
            from .._threads import one_blas_thread

            with one_blas_thread():  # small dense factorisations: threads cost more than they give
                self._cache[n] = _critical(self, n)
        return self._cache[n]

    def curve(self) -> dict[int, float]:
        """g_cr(n) for every mode of :attr:`modes`, by mode."""
        from .._threads import one_blas_thread

        with one_blas_thread():
            return {n: self.critical(n) for n in self.modes}

    @property
    def mode(self) -> int:
        """The selected pattern n_cr = argmin g_cr(n) over :attr:`modes` (the smallest n on a tie)."""
        curve = self.curve()
        best = min(curve.values())
        if not math.isfinite(best):
            raise ValueError(
                f"no mode in {self.modes[0]}..{self.modes[-1]} becomes unstable for growth up to {_G_MAX}"
            )
        return min(n for n, g in curve.items() if g == best)

    def descend(self, start: int) -> int:
        """The n of a local minimum of g_cr(n) over :attr:`modes`, reached from ``start`` by steps to
        the lower neighbour: n_cr at a few modes' cost where the curve has one minimum (as every
        curve drawn here has), for the phase diagram; :attr:`mode` compares every mode."""
        modes = self.modes
        if start not in modes:
            raise ValueError(f"start must be one of the modes {modes[0]}..{modes[-1]}, got {start!r}")
        index = modes.index(start)
        while True:
            here = self.critical(modes[index])
            left = self.critical(modes[index - 1]) if index > 0 else math.inf
            right = self.critical(modes[index + 1]) if index + 1 < len(modes) else math.inf
            if left < here and left <= right:
                index -= 1
            elif right < here:
                index += 1
            else:
                if not math.isfinite(here):
                    raise ValueError(f"mode n = {modes[index]} and its neighbours never become unstable")
                return modes[index]

    @property
    def growth(self) -> float:
        """The critical growth of the selected pattern, g_cr(n_cr)."""
        return self.critical(self.mode)

    def base(self, g: float) -> Any:
        """The base state at growth g: the :class:`~morphosym.tube.Bilayer` in plane strain."""
        return _base(self, g)[1]

    def surface_stretch(self, n: int) -> float:
        """The inner face's elastic hoop stretch α_θ(a) = a/(A γ_θ) at the onset of mode n."""
        g = self.critical(n)
        if not math.isfinite(g):
            raise ValueError(f"mode n = {n} does not become unstable for growth up to {_G_MAX}")
        state = self.base(g)
        return state.a / (self.A * state.inner[1])


def _inner_growth(path: str, g: float) -> tuple[float, float, float]:
    return (g, g, 1.0) if path == "isotropic" else (1.0, g, 1.0)


def _base(f: Folding, g: float) -> tuple[list[_plane.PlaneLayer], Any]:
    """The base state at g and its layers' incremental coefficients (neo-Hookean moduli)."""
    key = ("base", g)
    if key in f._cache:
        return f._cache[key]
    from .bilayer import _solve_inner_radius, _state
    from .buckling import _grown_layers

    inner = _inner_growth(f.path, g)
    spec = {
        "A": f.A,
        "H": f.H,
        "B": f.B,
        "inner": inner,
        "outer": f.outer_growth,
        "mu_inner": f.mu_inner,
        "mu_outer": f.mu_outer,
        "axial": "plane-strain",
        "pressure": 0.0,
    }
    if f.W is not None:
        from . import _general

        general = _general.general_bilayer(spec, f.W, f.outer_face)
        f._cache[key] = (_general.plane_layers(general), general)
        return f._cache[key]
    if f.outer_face == "free":
        a = _solve_inner_radius(spec, 1.0, 1.0)
    else:  # r(B) = B: the radii follow from incompressibility alone
        h2 = f.B**2 - math.prod(f.outer_growth) * (f.B**2 - f.H**2)
        a2 = h2 - math.prod(inner) * (f.H**2 - f.A**2)
        if not (h2 > 0 and a2 > 0):
            raise StateEnds("the growth closes the bore of the tube held at its outer radius")
        a = math.sqrt(a2)
    state = _state(a, spec, 1.0, 1.0)
    from .incremental import COEFFICIENTS

    # the plane problem's coefficients are the 3D ones of the in-plane components, by name
    pick = [
        COEFFICIENTS.index(name)
        for name in (*_plane.MODULI, "pbar", *(f"d{n}" for n in _plane.RATES), "dpbar")
    ]
    layers = []
    for layer in _grown_layers(state):

        def coefficients(r: float, layer: Any = layer) -> tuple[float, ...]:
            values = layer.coefficients(r)
            return tuple(values[i] for i in pick)

        layers.append(_plane.PlaneLayer(layer.inner, layer.outer, coefficients))
    f._cache[key] = (layers, state)
    return layers, state


def _condition(f: Folding, g: float, n: int) -> float:
    layers, _ = _base(f, g)
    if f.method == "compound":
        return _plane.compound_condition(layers, n, f.outer_face)
    return _plane.collocation_condition(layers, n, f.outer_face, points=_points(n))


def _parts(f: Folding, g: float, n: int, points: int | None = None) -> tuple[float, float]:
    """The condition at g as (sign, log of its size): the collocation's log|det| (``points`` per layer,
    default :func:`_points`), the compound's log|minor|."""
    points = _points(n) if points is None else points
    key = ("parts", g, n, points)  # the scan's last point is Brent's first: computed once
    if key not in f._cache:
        layers, _ = _base(f, g)
        if f.method == "compound":
            value = _plane.compound_condition(layers, n, f.outer_face)
            f._cache[key] = (float(np.sign(value)), math.log(abs(value)) if value else -math.inf, 1)
        else:
            f._cache[key] = _plane.collocation_determinant(layers, n, f.outer_face, points)
    sign, size, _ = f._cache[key]
    return sign, size


def _points(n: int) -> int:
    """Collocation points per layer: enough for the boundary layer of mode n (width about r/n); the
    Chebyshev points crowd at the faces, where it lies. 24 + n/2, from 40 to 90: g_cr agrees with the
    compound matrix method to 1.5e-12 at n = 40, 70, 120, 200 on four neo-Hookean tubes (free and
    fixed, soft and stiff mucosa, both growth paths), with collocation on 1.6 times the points to
    8e-13 at n = 2..200 on six, and with the compound matrix method to 1e-12 on a Gent tube (J_m = 2)
    at n = 6, where 24 points per layer were 2e-7 off. (24 + n, the rule before, was no closer.)"""
    return max(40, min(90, 24 + n // 2))


def _scan_points(n: int) -> int:
    """Collocation points per layer of the scan for the first root, 16 + n/3 (from 16 to 82): under
    two thirds of :func:`_points` at n = 60, under a quarter of its cost, and its root within 1e-5 of
    the fine one on the tubes of :func:`_points` (1e-7 on most); the fine level then refines the root
    in a bracket of its own, so that the answer is always the fine condition's."""
    return 16 + n // 3


def _root(f: Folding, n: int, low: float, high: float, points: int | None = None) -> float:
    """The root of the condition in [low, high], where its sign changes: Brent's method on a function
    analytic through the root (the collocation's determinant relative to its value at ``low``)."""
    if f.method == "compound":
        return float(brentq(lambda x: _condition(f, x, n), low, high, xtol=1e-13, rtol=1e-14))
    tolerance = 1e-13 if points is None else 1e-7  # the scan's root only seeds the fine bracket
    return _plane.collocation_root(lambda x: (*_parts(f, x, n, points), 0), low, high, tolerance)


#: the half-widths of the fine level's brackets about the scan's root, tried in turn
_BRACKETS = (1e-7, 1e-5, 1e-3)


def _critical(f: Folding, n: int) -> float:
    """The first root of the condition in g > 1, in two levels for the collocation: the scan of
    :func:`_first_root` on the coarse collocation of :func:`_scan_points`, then the fine collocation
    of :func:`_points` in a bracket about the coarse root, where its own sign changes and its sign at
    g = 1 is that of the bracket's low end (no fine root below it). Where either fails (or the scan
    met the end of the base state), the fine level scans from g = 1 itself."""
    if f.method == "compound":
        return _first_root(f, n)
    rough = _first_root(f, n, _scan_points(n))
    if f._cache.pop(("end", n), False):
        return _first_root(f, n)
    start = _parts(f, _G_START, n)[0]
    if not math.isfinite(rough):  # the fine sign at the scan's end too: a change means a root missed
        return rough if _parts(f, _G_END, n)[0] == start else _first_root(f, n)
    for width in _BRACKETS:
        low, high = rough * (1.0 - width), rough * (1.0 + width)
        try:
            below, above = _parts(f, low, n)[0], _parts(f, high, n)[0]
        except StateEnds:  # the bracket leaves the base state: scan at the fine level
            break
        if below == start and above != below:
            return _root(f, n, low, high)
    return _first_root(f, n)


#: the scan's points: from just above g = 1 (where the tube is stress-free) to :data:`_G_MAX`
_SCAN = tuple(float(g) for g in (1.0 + 1e-6, *np.arange(1.0 + _G_STEP, _G_MAX + _G_STEP / 2, _G_STEP)))
_G_START, _G_END = _SCAN[0], _SCAN[-1]


def _first_root(f: Folding, n: int, points: int | None = None) -> float:
    """The first root of the condition in g > 1: a scan in steps of 0.05, a search at every local
    minimum of the condition's size that the scan meets (where two roots closer than the step would
    hide, the condition dipping through zero and back between two steps), then Brent's method; with
    ``points`` per layer of the collocation (default :func:`_points`)."""
    scanned: list[tuple[float, float, float]] = []  # (g, sign, log size)
    for g in _SCAN:
        try:
            sign, size = _parts(f, float(g), n, points)
        except StateEnds:  # the base state ends (the bore closes, or W's domain ends) before g
            if points is not None:
                f._cache[("end", n)] = True  # the fine level redoes this case from the start
            return _at_the_end(f, n, scanned[-1], float(g), points) if scanned else math.inf
        if sign == 0.0:
            return float(g)
        if scanned and sign != scanned[-1][1]:
            return _root(f, n, scanned[-1][0], float(g), points)
        if len(scanned) >= 2 and scanned[-1][2] < min(scanned[-2][2], size):
            hidden = _hidden_pair(f, n, scanned[-2][0], float(g), sign, points)
            if hidden is not None:
                return _root(f, n, scanned[-2][0], hidden, points)
        scanned.append((float(g), sign, size))
    return math.inf


def _at_the_end(
    f: Folding, n: int, last: tuple[float, float, float], beyond: float, points: int | None = None
) -> float:
    """A root between the last scan point and the growth where the base state ends (bisected to
    1e-12): the condition's sign at the end, against the last point's; else ``inf``."""
    low, high = last[0], beyond
    while high - low > 1e-12 * high:
        middle = 0.5 * (low + high)
        try:
            _base(f, middle)
            low = middle
        except StateEnds:
            high = middle
    try:
        sign, _ = _parts(f, low, n, points)
    except StateEnds:  # the moduli end with the state
        return math.inf
    return _root(f, n, last[0], low, points) if sign != last[1] else math.inf


def _hidden_pair(
    f: Folding, n: int, low: float, high: float, sign: float, points: int | None = None
) -> float | None:
    """Where the condition's size is least in [low, high], if its sign is changed there (two roots
    between two steps of the scan, the first of them then in [low, that point]); else None."""
    from scipy.optimize import minimize_scalar

    def size(x: float) -> float:
        return _parts(f, x, n, points)[1]

    least = minimize_scalar(size, bounds=(low, high), method="bounded", options={"xatol": 1e-7})
    point = float(least.x)
    return point if _parts(f, point, n, points)[0] != sign else None


def _validated(
    A: Any, H: Any, B: Any, growth: Any, outer_face: Any, mu_inner: Any, mu_outer: Any
) -> tuple[float, float, float, float, float]:
    """The folding problem's radii and moduli as floats, or a ValueError naming the bad input (§1.4.4);
    shared by :func:`folding` and the FE onset :func:`morphosym.fe.folding_onset`."""
    A_, H_, B_ = (positive_number(name, value) for name, value in (("A", A), ("H", H), ("B", B)))
    if not A_ < H_ < B_:
        raise ValueError(f"the radii must satisfy 0 < A < H < B, got A={A!r}, H={H!r}, B={B!r}")
    if growth not in GROWTH:
        raise ValueError(f"growth must be one of {', '.join(GROWTH)}, got {growth!r}")
    if outer_face not in OUTER_FACES:
        raise ValueError(f"outer_face must be one of {', '.join(OUTER_FACES)}, got {outer_face!r}")
    return A_, H_, B_, positive_number("mu_inner", mu_inner), positive_number("mu_outer", mu_outer)


def folding(
    A: float,
    H: float,
    B: float,
    growth: str = "isotropic",
    mu_inner: float = 1.0,
    mu_outer: float = 1.0,
    outer_face: str = "free",
    modes: Iterable[int] = range(2, 31),
    method: str = "collocation",
    outer_growth: Any = (1.0, 1.0, 1.0),
    W: Any = None,
) -> Folding:
    """The circumferential wrinkling (mucosal folding) of a growing bilayer tube in plane strain (§1.4.4).

    Parameters
    ----------
    A, H, B : float
        Reference radii, 0 < A < H < B: the inner face, the interface, the outer face.
    growth : str
        The inner layer's growth path: ``"isotropic"`` (γ_r = γ_θ = g) or ``"hoop"`` (γ_r = 1, γ_θ = g).
    mu_inner, mu_outer : float
        Shear moduli of the inner (mucosa) and outer (submucosa) layers, > 0.
    outer_face : str
        ``"free"`` (traction-free) or ``"fixed"`` (held at its reference radius, r(B) = B).
    modes : iterable of int
        The modes n compared for the pattern, 2 <= n <= 200 (default 2 to 30).
    method : str
        ``"collocation"`` (Chebyshev, default) or ``"compound"`` (the compound matrix method).
    outer_growth : sequence of 3 floats
        The outer layer's own growth (γ_r, γ_θ, γ_z), held fixed (default none: 1, 1, 1).
    W : sympy expression in I1, I2, or a pair of them, optional
        The layers' strain energy per unit modulus (numeric constants), from
        :mod:`morphosym.constitutive` or :func:`~morphosym.constitutive.parse_energy`: layer i stores
        µ_i·W (µ_i·W_i for a pair (W_inner, W_outer)). Default neo-Hookean, µ_i (I1 − 3)/2, solved
        from the closed forms T.1–T.3; any other W by quadrature of the radial equilibrium.

    Returns
    -------
    Folding
        With ``critical(n)`` (g_cr of mode n), ``curve()``, ``mode`` (n_cr) and ``growth`` (g_cr(n_cr)).
    """
    A_, H_, B_, *moduli = _validated(A, H, B, growth, outer_face, mu_inner, mu_outer)
    if method not in METHODS:
        raise ValueError(f"method must be one of {', '.join(METHODS)}, got {method!r}")
    chosen = tuple(modes)
    if not chosen or any(
        isinstance(n, bool) or not isinstance(n, int | np.integer) or not 2 <= n <= MAX_FOLDS for n in chosen
    ):
        raise ValueError(
            f"modes must be integers from 2 to {MAX_FOLDS} (the numbers of folds), got {modes!r}"
        )
    outer = number_triple("outer_growth", outer_growth)
    if any(not 0 < x for x in outer):
        raise ValueError(f"outer_growth must be three positive growth factors, got {outer_growth!r}")
    energy = None
    if W is not None:
        from . import _general

        pair = isinstance(W, tuple | list)
        if pair and len(W) != 2:
            raise ValueError(f"W must be one energy or a pair (W_inner, W_outer), got {len(W)} entries")
        names = ("W_inner", "W_outer") if pair else ("W",)
        for name, each in zip(names, W if pair else (W,), strict=True):
            _general.material(each, name)  # validated now, not at the first g of the scan
        energy = tuple(W) if pair else W
    return Folding(
        A_,
        H_,
        B_,
        growth,
        *moduli,
        outer_face,
        tuple(sorted({int(n) for n in chosen})),
        method,
        outer,
        energy,
    )
