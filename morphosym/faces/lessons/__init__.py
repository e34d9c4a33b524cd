"""The lessons' exercises as data, one module beside each teaching notebook of ``derivations/``, in the
notebooks' order; :mod:`morphosym.faces.exercises` grades them."""

from . import (
    elastic_response_and_homeostasis,
    errata,
    growing_rods,
    growing_tube,
    growth_laws_thermodynamics,
    kinematics_balance_constitutive,
    tumour_growth,
)

#: the lessons in the order of the notebooks (01 … 07)
LESSONS = (
    growing_rods,
    tumour_growth,
    elastic_response_and_homeostasis,
    kinematics_balance_constitutive,
    growth_laws_thermodynamics,
    errata,
    growing_tube,
)
