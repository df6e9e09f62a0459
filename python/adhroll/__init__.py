"""adhroll: adhesive rolling resistance of a rough cylinder on an elastic half-space.

Each asperity is a Maugis-Dugdale sphere; the library tabulates the exact model and interpolates it in
nanoseconds. Units: rho units for one asperity (c/rho, q/(E* rho^2), a/rho, dw/(E* rho^3), with
gamma_bar = gamma/(p0 rho) and p0_bar = p0/E*), R units for the cylinder (c/R, P/(E* R^2), S/R^2,
M/(E* R^3), per row of asperities), SI units in adhroll.si. python/README.md describes every call.
"""
from ._core import (
    __version__,
    ArgumentTypeError,
    Asperity,
    Contact,
    Cylinder,
    DomainError,
    ExactAsperity,
    Table,
    TableError,
)
from . import si

# The classes print and pickle under the name users import them by (adhroll.Table, not adhroll._core.Table).
for _cls in (ArgumentTypeError, Asperity, Contact, Cylinder, DomainError, ExactAsperity, Table, TableError):
    _cls.__module__ = __name__
del _cls

__all__ = [
    "__version__",
    "ArgumentTypeError",
    "Asperity",
    "Contact",
    "Cylinder",
    "DomainError",
    "ExactAsperity",
    "Table",
    "TableError",
    "si",
]
