"""Growth laws of §1.3.4 on a material point: the Cauchy-stress law (1.50), Taber's law with an
evolving target stress, and the Eshelby-stress law (1.51).

The material point: an incompressible isotropic solid (neo-Hookean W = µ/2 (I1 − 3) unless a user
passes their own W), growth along one axis only, G = diag(g, 1, 1) (K = k e1⊗e1, the diagonal
and single-component case of Ambrosi and Guana), free lateral faces, so that A = diag(α, α^−½,
α^−½) with α = λ/g. Either the total stretch λ is prescribed (displacement control) or the axial
Cauchy stress T11 = σ (load control); optionally a passive layer (no growth) is glued in parallel,
sharing λ, and the load is carried by both.

The Eshelby stress is E := W 1 − Aᵀ P_r with the Piola stress P_r = ∂W/∂A − p A⁻ᵀ of the grown,
stress-free configuration (ρ_r = 1): Eshelby's energy-momentum tensor in the sign convention in
which E ≈ −T for small strains. For diagonal incompressible A, Aᵀ P_r = T, so E = W 1 − T exactly.

The independent checks simulate the growth ODE with scipy, the stresses evaluated from W by
complex-step derivatives of W(A) on 3×3 matrices, p from the lateral traction-free condition,
and the elastic stretch under load found by a bracketed root finder: never from the closed forms.

One module per law: :mod:`~morphosym.growth.cauchy` (1.50), :mod:`~morphosym.growth.taber` (Taber's
law) and :mod:`~morphosym.growth.eshelby` (1.51); the material point's numerics and the public
:func:`material_point` in ``_point``.
"""

from __future__ import annotations

from . import cauchy, eshelby, general, taber  # noqa: F401  (the records register on import)
from ._point import MaterialPoint, material_point

__all__ = ["MaterialPoint", "material_point"]
