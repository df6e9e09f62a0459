"""adhroll.RoughSphere and adhroll.si.RoughSphere: the rough sphere's Python surface against the command line
(the C++ results, printed in shortest round-trip form, so equality is to the bit), its vectorised calls against
its scalar ones, its SI scaling against the dimensionless model, and every refusal named with its value.
Run by ctest (python_pytest), which sets ADHROLL_CLI."""
import json
import math
import os
import pickle
import subprocess

import numpy as np
import pytest

import adhroll
from adhroll import si

G, P0 = 0.01, 0.1
RHO, ETA = 1e-3, 1e5  # rho/R and eta R^2
C = [-1e-3, -1e-5, 2e-4, 5e-4, 1e-3]
MOTIONS = [("rolling", None), ("approach", None), ("withdrawal", 1.2e-3)]


@pytest.fixture(scope="module")
def sphere():
    return adhroll.RoughSphere(adhroll.Table().asperity(G, P0), rho_over_R=RHO, density=ETA)


def cli(*args):
    exe = os.environ.get("ADHROLL_CLI")
    if not exe:
        pytest.skip("ADHROLL_CLI not set (ctest sets it)")
    base = [exe, "sphere", "--gamma", str(G), "--p0", str(P0), "--rho-over-R", str(RHO), "--density", str(ETA)]
    return json.loads(subprocess.run(base + list(args), check=True, capture_output=True, text=True).stdout)


def motion_flags(motion, c_max):
    return ["--motion", motion] + (["--c-max", repr(c_max)] if c_max is not None else [])


@pytest.mark.parametrize("motion, c_max", MOTIONS)
@pytest.mark.parametrize("heights", [None, 1e-5])
def test_states_equal_the_command_lines_to_the_bit(sphere, motion, c_max, heights):
    # The CLI prints every double in shortest round-trip form: parsing it back gives the same double, so the
    # Python state (the same C++ call) must be equal, not close.
    extra = ["--heights", "gaussian", "--sigma-over-R", repr(heights)] if heights else []
    kw = dict(heights="gaussian", sigma_over_R=heights) if heights else {}
    out = cli("--c", ",".join(repr(c) for c in C), *motion_flags(motion, c_max), *extra)
    assert [p["c"] for p in out["points"]] == C
    for point in out["points"]:
        assert sphere.state(point["c"], motion, c_max, **kw) == point
    assert out["warnings"]  # a/rho > 0.2 at c/R = 1e-3 (a ~ rho): the list is not empty here


@pytest.mark.parametrize("motion, c_max", MOTIONS)
def test_solve_load_equals_the_command_lines_solutions(sphere, motion, c_max):
    for P in (-1e-6, 1e-5, 1e-4):
        out = cli("--load", repr(P), *motion_flags(motion, c_max))
        assert out["gaps"] == [] and out["load"] == P
        assert sphere.solve_load(P, motion, c_max) == out["solutions"]


def test_mu_r_is_none_where_nothing_carries_load(sphere):
    s = sphere.state(-1e-3)
    assert s["P"] == 0.0 and s["mu_r"] is None
    assert cli("--c=-1e-3")["points"][0]["mu_r"] is None
    s = sphere.state(5e-4)
    assert s["P"] > 0 and s["mu_r"] == pytest.approx(s["M"] / s["P"], rel=1e-15)  # M/(P R), R units


@pytest.mark.parametrize("motion, c_max", MOTIONS)
def test_arrays_give_the_scalar_calls_bit_for_bit_in_their_shape(sphere, motion, c_max):
    c = np.array(C[1:]).reshape(2, 2)
    P, M = sphere.load(c, motion, c_max), sphere.moment(c, motion, c_max)
    assert P.shape == M.shape == (2, 2) and P.dtype == np.float64
    for idx in np.ndindex(c.shape):
        s = sphere.state(float(c[idx]), motion, c_max)
        assert P[idx] == s["P"] and M[idx] == s["M"]
    assert isinstance(sphere.load(5e-4, motion, c_max), float)
    if motion != "rolling":
        assert np.all(M == 0.0)  # no rolling, no moment


def test_repr_and_pickle_make_the_same_sphere(sphere):
    text = repr(sphere)
    assert text.startswith("adhroll.RoughSphere(adhroll.Table().asperity(") and "density=100000.0" in text
    again = eval(text, {"adhroll": adhroll})
    assert repr(again) == text and again.load(5e-4) == sphere.load(5e-4)
    back = pickle.loads(pickle.dumps(sphere))
    assert repr(back) == text and back.state(7e-4) == sphere.state(7e-4)
    exact = adhroll.RoughSphere(adhroll.ExactAsperity(G, P0), rho_over_R=RHO, density=ETA)
    assert exact.asperity.__class__ is adhroll.ExactAsperity
    # The exact model and the table agree to the table's accuracy (1e-7 of the load scale, normalized by P here
    # at a state well inside contact, where P is the sum of many asperities' loads, each within 1e-7 of F).
    assert exact.load(5e-4) == pytest.approx(sphere.load(5e-4), rel=1e-6)


@pytest.mark.parametrize(
    "call, needle",
    [
        (lambda a: adhroll.RoughSphere(a, rho_over_R=RHO, density=0.0), "eta R^2 = 0 is outside the valid range (0, inf)"),
        (lambda a: adhroll.RoughSphere(a, rho_over_R=RHO, density=-1.0), "eta R^2 = -1"),
        (lambda a: adhroll.RoughSphere(a, rho_over_R=RHO, density=math.inf), "eta R^2 = inf"),
        (lambda a: adhroll.RoughSphere(a, rho_over_R=1.0, density=ETA), "rho/R = 1 is outside the valid range (0, 1)"),
    ],
)
def test_a_bad_geometry_is_refused_naming_the_value_and_range(call, needle):
    with pytest.raises(ValueError, match=None) as info:
        call(adhroll.Table().asperity(G, P0))
    assert needle in str(info.value)


def test_density_nan_is_named():
    with pytest.raises(ValueError) as info:
        adhroll.RoughSphere(adhroll.Table().asperity(G, P0), rho_over_R=RHO, density=math.nan)
    assert "density = nan" in str(info.value)


@pytest.mark.parametrize(
    "kwargs, needle",
    [
        (dict(motion="withdrawal", c_max_over_R=1e-4), "c_max/R = 1e-04 is below c/R = 5e-04"),
        (dict(motion="rolling", c_max_over_R=1e-3), "c_max/R = 0.001 is given with the motion rolling"),
        (dict(motion="approach", c_max_over_R=1e-3), "given with the motion approach"),
        (dict(motion="withdrawal"), "motion withdrawal needs c_max/R"),
        (dict(motion="sliding"), "motion = 'sliding' is unknown: it must be one of rolling, approach, withdrawal"),
        (dict(heights="gaussian"), "Gaussian heights need their r.m.s. sigma/R > 0"),
        (dict(sigma_over_R=1e-5), "sigma/R = 1e-05 is given with single-level heights"),
    ],
)
def test_a_bad_motion_or_heights_is_refused_in_every_call(sphere, kwargs, needle):
    for f in (sphere.state, sphere.load, sphere.moment, sphere.warnings):
        with pytest.raises(ValueError) as info:
            f(5e-4, **kwargs)
        assert needle in str(info.value), (f, str(info.value))
    if "below" not in needle:  # solve_load has no c to compare c_max with
        with pytest.raises(ValueError) as info:
            sphere.solve_load(1e-5, **kwargs)
        assert needle in str(info.value)


# --- SI units ------------------------------------------------------------------------------------------------

R, TIP, ETA_SI = 1e-3, 1e-6, 1e11  # rho/R = 1e-3, eta R^2 = 1e5
MATERIAL = dict(elastic_modulus=1e9, work_of_adhesion=1.0, cohesive_stress=1e8)  # w/(p0 rho) = 0.01, p0/E* = 0.1


@pytest.fixture(scope="module")
def rough():
    return si.RoughSphere(radius=R, tip_radius=TIP, asperity_density=ETA_SI, **MATERIAL)


@pytest.fixture(scope="module")
def model():
    return adhroll.RoughSphere(adhroll.Table().asperity(G, P0), rho_over_R=TIP / R, density=ETA_SI * R * R)


def test_si_scales_the_dimensionless_sphere(rough, model):
    # The SI call divides by R and multiplies by E* R^2 (E* R^3): a few roundings (4 ulps budget each way).
    assert rough.rho_over_R == pytest.approx(1e-3, rel=1e-15) and rough.density == pytest.approx(1e5, rel=1e-15)
    E = MATERIAL["elastic_modulus"]
    for c in (2e-4, 5e-4, 1e-3):
        s, d = rough.state(c * R), model.state(c)
        assert s["force"] == pytest.approx(d["P"] * E * R**2, rel=1e-15)
        assert s["moment"] == pytest.approx(d["M"] * E * R**3, rel=1e-15)
        assert s["real_area"] == pytest.approx(d["S_r"] * R**2, rel=1e-15)
        assert s["N"] == pytest.approx(d["N"], rel=1e-15)


def test_si_force_moment_and_rolling_resistance_at_a_load(rough, model):
    E = MATERIAL["elastic_modulus"]
    force = 1e-4 * E * R**2  # P/(E* R^2) = 1e-4
    st = rough.at_load(force)
    (want,) = model.solve_load(1e-4)  # a compressive load has exactly one root
    assert st["force"] == pytest.approx(force, rel=1e-12)  # the root's residual: 4 ulps of c times the slope
    assert st["penetration"] == pytest.approx(want["c"] * R, rel=1e-15)
    assert st["moment"] == pytest.approx(want["M"] * E * R**3, rel=1e-15)
    assert st["rolling_resistance"] == pytest.approx(want["mu_r"], rel=1e-15)
    assert rough.rolling_resistance(force) == st["rolling_resistance"]


def test_si_takes_arrays_like_si_cylinder(rough):
    pen = np.array([[2e-7, 5e-7], [8e-7, 1e-6]])
    F, M = rough.force(pen), rough.moment(pen)
    assert F.shape == M.shape == (2, 2)
    loads = F.ravel()
    mu = rough.rolling_resistance(loads)
    at = rough.at_load(loads)
    for i, (p, f) in enumerate(zip(pen.ravel(), loads)):
        assert rough.force(float(p)) == F.ravel()[i] and rough.moment(float(p)) == M.ravel()[i]
        assert mu[i] == rough.rolling_resistance(float(f)) == at["rolling_resistance"][i]
        # at_load inverts force(): back to the penetration within the root's 4e-15 relative tolerance.
        assert at["penetration"][i] == pytest.approx(p, rel=1e-12)
    with_sigma = rough.state(pen, sigma=np.array([1e-8, 2e-8]))  # broadcast against the last axis
    assert with_sigma["force"].shape == (2, 2)


def test_si_repr_and_pickle(rough):
    text = repr(rough)
    assert text.startswith("adhroll.si.RoughSphere(radius=0.001, tip_radius=1e-06, asperity_density=100000000000.0")
    assert repr(eval(text, {"adhroll": adhroll})) == text
    back = pickle.loads(pickle.dumps(rough))
    assert repr(back) == text and back.force(5e-7) == rough.force(5e-7)


@pytest.mark.parametrize(
    "kwargs, needle",
    [
        (dict(asperity_density=0.0), "asperity_density = 0 1/m^2 is invalid: it must be finite and > 0"),
        (dict(asperity_density=-5.0), "asperity_density = -5 1/m^2"),
        (dict(asperity_density=math.inf), "asperity_density = inf 1/m^2"),
        (dict(radius=1e-6), "rho/R = 1 is outside the valid range (0, 1)"),
        (dict(radius=5e-7), "rho/R = 2 is outside the valid range (0, 1)"),
    ],
)
def test_si_bad_geometry_is_refused_naming_the_value(kwargs, needle):
    args = dict(radius=R, tip_radius=TIP, asperity_density=ETA_SI, **MATERIAL)
    args.update(kwargs)
    with pytest.raises(ValueError) as info:
        si.RoughSphere(**args)
    assert needle in str(info.value)


def test_si_bad_load_or_penetration_is_refused(rough):
    for f, needle in [(0.0, "force = 0 N is invalid"), (-1.0, "force = -1 N"), (1e300, "is not reached")]:
        with pytest.raises(ValueError) as info:
            rough.at_load(f)
        assert needle in str(info.value)
    with pytest.raises(ValueError) as info:
        rough.force(np.array([1e-7, 1.0]))
    assert "penetration = 1 m is outside the supported range" in str(info.value)
    with pytest.raises(ValueError) as info:
        rough.state(1e-7, sigma=-1e-9)
    assert "sigma = -1e-09 m is invalid" in str(info.value)
