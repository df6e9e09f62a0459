"""adhroll.si: the asperity and the rough cylinder in SI units (metres, newtons, pascals, joules).

Sphere(radius, elastic_modulus, work_of_adhesion, cohesive_stress) is a Maugis-Dugdale sphere with the
parameters named as ContactEngineering/Adhesion's MaugisDugdale names them; the model's
gamma/(p0 rho) = work_of_adhesion / (cohesive_stress * radius) and p0/E* = cohesive_stress / elastic_modulus.
Cylinder(sphere, radius, N) is a rough cylinder with N such asperities per cross-section.
maugis_parameter(radius, elastic_modulus, work_of_adhesion, cohesive_stress) gives the sphere's lambda and
cohesive_stress(maugis_parameter, radius, elastic_modulus, work_of_adhesion) inverts it.
"""
from ._core import si as _si

Cylinder = _si.Cylinder
Sphere = _si.Sphere
cohesive_stress = _si.cohesive_stress
maugis_parameter = _si.maugis_parameter

# The classes print and pickle as adhroll.si.Sphere (adhroll._core.si is not importable by that name).
for _obj in (Cylinder, Sphere, cohesive_stress, maugis_parameter):
    _obj.__module__ = __name__
del _obj

__all__ = ["Cylinder", "Sphere", "cohesive_stress", "maugis_parameter"]
