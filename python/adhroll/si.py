"""adhroll.si: the asperity and the rough cylinder in SI units (metres, newtons, pascals, joules).

Sphere(radius, elastic_modulus, work_of_adhesion, cohesive_stress) is a Maugis-Dugdale sphere with the
parameters named as ContactEngineering/Adhesion's MaugisDugdale names them; the model's
gamma/(p0 rho) = work_of_adhesion / (cohesive_stress * radius) and p0/E* = cohesive_stress / elastic_modulus.
Cylinder(sphere, radius, N) is a rough cylinder with N such asperities per cross-section.
"""
from ._core import si as _si

Cylinder = _si.Cylinder
Sphere = _si.Sphere

__all__ = ["Cylinder", "Sphere"]
