"""§1.3, the three-dimensional theory: kinematics (F = AG), mass and the balance laws, the
constitutive law of a hyperelastic growing body, the growth laws, and the thermodynamic restrictions.

- :mod:`.kinematics` (§1.3.1–2: 1.33–1.39), :mod:`.balance` (§1.3.2: 1.40–1.46, with an independent 1D
  body in :mod:`._body`), :mod:`.constitutive` (§1.3.3: 1.48–1.49a, the energies, safe parsing);
- :mod:`.growth` (§1.3.4: the growth laws of Cauchy, Taber and Eshelby on a material point);
- :mod:`.thermodynamics` (the Clausius–Duhem inequality 1.47 and all of §1.3.5: the Coleman–Noll
  procedure, the Mandel stress, the stress-power split 1.55 and the sign analysis 1.64).

The old names (``morphosym.kinematics``, ``morphosym.growth`` …) stay importable.
"""

from . import balance, constitutive, growth, kinematics, thermodynamics  # noqa: F401  (records register)
