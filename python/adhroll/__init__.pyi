# Type stubs of the package adhroll (the extension adhroll._core re-exported); python/tests/test_stubs.py keeps
# them equal to the module: every name, parameter, default and property.
from typing import Literal, TypedDict, overload

import numpy as np
import numpy.typing as npt

from . import si as si

__version__: str

_Branch = Literal["approach", "withdrawal"]
_Heights = Literal["single", "gaussian"]
_Motion = Literal["rolling", "approach", "withdrawal"]
_FloatArray = npt.NDArray[np.float64]

class DomainError(ValueError): ...
class TableError(RuntimeError): ...
class ArgumentTypeError(TypeError, ValueError): ...

class _Domain(TypedDict):
    gamma_bar: tuple[float, float]
    p0_bar: tuple[float, float]
    # also "lambda": tuple[float, float] (a keyword, so not spelled here)
    c_max: float

class Table:
    def __init__(self, path: str | None = None) -> None: ...
    def asperity(
        self,
        gamma_bar: float,
        p0_bar: float,
        fallback: Literal["none", "exact"] = "none",
        law: Literal["md", "lj"] = "md",
    ) -> Asperity: ...
    @property
    def domain(self) -> _Domain: ...
    @property
    def source(self) -> str: ...

class Asperity:
    @property
    def lam(self) -> float: ...
    @property
    def c_r(self) -> float | None: ...
    @property
    def c_l(self) -> float | None: ...
    @property
    def law(self) -> Literal["md", "lj"]: ...
    @property
    def mu(self) -> float: ...
    @property
    def dw(self) -> float: ...
    @property
    def pull_off(self) -> float: ...
    @property
    def jump_out_state(self) -> tuple[float, float, float]: ...
    @property
    def jump_in_state(self) -> tuple[float, float, float]: ...
    @property
    def gamma_bar(self) -> float: ...
    @property
    def p0_bar(self) -> float: ...
    @property
    def exact(self) -> bool: ...
    @overload
    def q(self, c: float, branch: _Branch = "approach") -> float: ...
    @overload
    def q(self, c: npt.ArrayLike, branch: _Branch = "approach") -> _FloatArray: ...
    @overload
    def a(self, c: float, branch: _Branch = "approach") -> float: ...
    @overload
    def a(self, c: npt.ArrayLike, branch: _Branch = "approach") -> _FloatArray: ...
    @overload
    def at_contact_radius(self, a: float) -> tuple[float, float, float]: ...
    @overload
    def at_contact_radius(self, a: npt.ArrayLike) -> tuple[_FloatArray, _FloatArray, _FloatArray]: ...

class ExactAsperity(Asperity):
    def __init__(self, gamma_bar: float, p0_bar: float, law: Literal["md", "lj"] = "md") -> None: ...

class Contact:
    def __init__(self, asperity: Asperity) -> None: ...
    @overload
    def step(self, c: float) -> tuple[float, float]: ...
    @overload
    def step(self, c: npt.ArrayLike) -> tuple[_FloatArray, _FloatArray]: ...
    @property
    def attached(self) -> bool: ...
    @property
    def detachments(self) -> int: ...
    @property
    def asperity(self) -> Asperity: ...
    def reset(self) -> None: ...

class _State(TypedDict):
    c: float
    P: float
    N_r: int | float
    N_l: int | float
    S_r: float
    S_n: float
    M: float

class _Gap(TypedDict):
    c: float
    P_below: float
    P_above: float

class _PhaseRange(TypedDict):
    P: float
    reached: bool
    c_min: float | None
    c_max: float | None
    phase_at_min: float | None
    phase_at_max: float | None

class Cylinder:
    def __init__(self, asperity: Asperity, rho_over_R: float, N: int | float, phase: float = 0.0) -> None: ...
    @property
    def rho_over_R(self) -> float: ...
    @property
    def N(self) -> int: ...
    @property
    def phase(self) -> float: ...
    @property
    def asperity(self) -> Asperity: ...
    @property
    def c_r(self) -> float: ...
    @property
    def c_l(self) -> float: ...
    @property
    def max_c(self) -> float: ...
    @property
    def dw(self) -> float: ...
    @property
    def scene_warnings(self) -> list[str]: ...
    @overload
    def load(
        self, c_over_R: float, *, heights: _Heights = "single", sigma_over_R: float = 0.0, phase_average: bool = False
    ) -> float: ...
    @overload
    def load(
        self,
        c_over_R: npt.ArrayLike,
        *,
        heights: _Heights = "single",
        sigma_over_R: float = 0.0,
        phase_average: bool = False,
    ) -> _FloatArray: ...
    @overload
    def moment(self, c_over_R: float, sigma_over_R: float = 0.0) -> float: ...
    @overload
    def moment(self, c_over_R: npt.ArrayLike, sigma_over_R: float = 0.0) -> _FloatArray: ...
    def state(
        self, c_over_R: float, sigma_over_R: float = 0.0, *, heights: _Heights = "single", phase_average: bool = False
    ) -> _State: ...
    def solve_load(
        self, P: float, sigma_over_R: float = 0.0, *, heights: _Heights = "single", phase_average: bool = False
    ) -> list[_State]: ...
    def load_gaps(
        self, P: float, *, heights: _Heights = "single", sigma_over_R: float = 0.0, phase_average: bool = False
    ) -> list[_Gap]: ...
    def warnings(
        self, c_over_R: float, sigma_over_R: float = 0.0, *, heights: _Heights = "single", phase_average: bool = False
    ) -> list[str]: ...
    def phase_range(self, P: float) -> _PhaseRange: ...

class _SphereState(TypedDict):
    c: float
    P: float
    M: float
    S_r: float
    N: float
    mu_r: float | None

class RoughSphere:
    def __init__(self, asperity: Asperity, rho_over_R: float, density: float) -> None: ...
    @property
    def rho_over_R(self) -> float: ...
    @property
    def density(self) -> float: ...
    @property
    def asperity(self) -> Asperity: ...
    @property
    def c_r(self) -> float: ...
    @property
    def c_l(self) -> float: ...
    @property
    def max_c(self) -> float: ...
    @property
    def dw(self) -> float: ...
    @property
    def scene_warnings(self) -> list[str]: ...
    @overload
    def load(
        self,
        c_over_R: float,
        motion: _Motion = "rolling",
        c_max_over_R: float | None = None,
        *,
        heights: _Heights = "single",
        sigma_over_R: float = 0.0,
    ) -> float: ...
    @overload
    def load(
        self,
        c_over_R: npt.ArrayLike,
        motion: _Motion = "rolling",
        c_max_over_R: float | None = None,
        *,
        heights: _Heights = "single",
        sigma_over_R: float = 0.0,
    ) -> _FloatArray: ...
    @overload
    def moment(
        self,
        c_over_R: float,
        motion: _Motion = "rolling",
        c_max_over_R: float | None = None,
        *,
        heights: _Heights = "single",
        sigma_over_R: float = 0.0,
    ) -> float: ...
    @overload
    def moment(
        self,
        c_over_R: npt.ArrayLike,
        motion: _Motion = "rolling",
        c_max_over_R: float | None = None,
        *,
        heights: _Heights = "single",
        sigma_over_R: float = 0.0,
    ) -> _FloatArray: ...
    def state(
        self,
        c_over_R: float,
        motion: _Motion = "rolling",
        c_max_over_R: float | None = None,
        *,
        heights: _Heights = "single",
        sigma_over_R: float = 0.0,
    ) -> _SphereState: ...
    def solve_load(
        self,
        P: float,
        motion: _Motion = "rolling",
        c_max_over_R: float | None = None,
        *,
        heights: _Heights = "single",
        sigma_over_R: float = 0.0,
    ) -> list[_SphereState]: ...
    def warnings(
        self,
        c_over_R: float,
        motion: _Motion = "rolling",
        c_max_over_R: float | None = None,
        *,
        heights: _Heights = "single",
        sigma_over_R: float = 0.0,
    ) -> list[str]: ...
