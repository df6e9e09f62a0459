"""The module as a Python user meets it: readable reprs that make the object again, pickling of every value
object, argument errors in the module's words (a wrong keyword, a wrong type, a NaN), NumPy arrays wherever
the SI surface takes a number, Maugis' parameter in SI units, and the exact curve by contact radius (the
unstable part included) against an independent solution of Maugis' equations."""
import inspect
import math
import os
import pickle

import numpy as np
import pytest

import adhroll
from adhroll import si

G, P0 = 0.01, 0.1
SPHERE = dict(radius=1e-6, elastic_modulus=1e9, work_of_adhesion=0.01, cohesive_stress=1e8)  # gamma_bar 0.1
ROUGH = {k: v for k, v in SPHERE.items() if k != "radius"}  # si.RoughSphere's material (tip_radius is rho)


def samples():
    """One object of every class, made in the ways users make them."""
    t = adhroll.Table()
    asp, exact = t.asperity(G, P0), adhroll.ExactAsperity(G, P0)
    far = t.asperity(3.0, 0.1, fallback="exact")
    sph = si.Sphere(**SPHERE)
    out = {
        "Table()": t, "Asperity": asp, "Asperity (fallback)": far, "ExactAsperity": exact,
        "Cylinder": adhroll.Cylinder(asp, rho_over_R=0.01, N=5000),
        "Cylinder (exact, phase)": adhroll.Cylinder(exact, rho_over_R=0.01, N=500, phase=0.25),
        "si.Sphere": sph, "si.Sphere (exact)": si.Sphere(**SPHERE, source="exact"),
        "si.Cylinder": si.Cylinder(sph, radius=1e-4, N=5000),
        "si.Cylinder (phase)": si.Cylinder(sph, radius=1e-4, N=5000, phase=0.5),
        "RoughSphere": adhroll.RoughSphere(asp, rho_over_R=1e-3, density=1e5),
        "RoughSphere (exact)": adhroll.RoughSphere(exact, rho_over_R=1e-3, density=1e5),
        "si.RoughSphere": si.RoughSphere(radius=1e-3, tip_radius=1e-6, asperity_density=1e11, **ROUGH),
        "si.RoughSphere (exact)": si.RoughSphere(
            radius=1e-3, tip_radius=1e-6, asperity_density=1e11, **ROUGH, source="exact"),
    }
    path = os.environ.get("ADHROLL_DEFAULT_TABLE_PATH")
    if path:
        out["Table(path)"] = adhroll.Table(path)
        out["si.Sphere (table)"] = si.Sphere(**SPHERE, table=adhroll.Table(path))
        out["si.RoughSphere (table)"] = si.RoughSphere(
            radius=1e-3, tip_radius=1e-6, asperity_density=1e11, **ROUGH, table=adhroll.Table(path))
    return out


SAMPLES = samples()


def results(obj):
    """Numbers that depend on everything the object was made from."""
    c = np.linspace(-0.02, 0.2, 23)
    if isinstance(obj, adhroll.Table):
        return [obj.source, obj.domain["c_max"], obj.asperity(G, P0).q(c).tolist()]
    if isinstance(obj, adhroll.Asperity):
        return [obj.lam, obj.exact, obj.q(c, "withdrawal").tolist(), obj.a(c).tolist()]
    if isinstance(obj, adhroll.Cylinder):
        x = np.linspace(obj.c_r, 2e-3, 9)
        return [obj.phase, obj.load(x).tolist(), obj.moment(x).tolist()]
    if isinstance(obj, si.Sphere):
        pen = np.linspace(2 * obj.jump_out_penetration, 1e-7, 11)
        return [obj.source, obj.exact, obj.force(pen, "withdrawal").tolist(), obj.loss_per_cycle]
    if isinstance(obj, si.Cylinder):
        return [obj.phase, obj.load_per_length(np.linspace(-1e-8, 1e-7, 7)).tolist()]
    if isinstance(obj, adhroll.RoughSphere):
        x = np.linspace(obj.c_l, 2e-3, 9)
        return [obj.density, obj.load(x).tolist(), obj.load(x, "withdrawal", 2e-3).tolist(), obj.moment(x).tolist()]
    if isinstance(obj, si.RoughSphere):
        return [obj.asperity.source, obj.force(np.linspace(-1e-8, 1e-6, 7)).tolist()]
    raise AssertionError(type(obj))


# --- repr and pickling ------------------------------------------------------------------------------------

@pytest.mark.parametrize("name", SAMPLES)
def test_repr_is_an_expression_that_makes_the_same_object(name):
    obj = SAMPLES[name]
    text = repr(obj)
    assert text.startswith("adhroll.") and "object at 0x" not in text
    again = eval(text, {"adhroll": adhroll})
    assert type(again) is type(obj) and repr(again) == text
    assert results(again) == results(obj)


@pytest.mark.parametrize("name", SAMPLES)
def test_every_value_object_pickles_to_one_with_the_same_results(name):
    obj = SAMPLES[name]
    for protocol in (2, pickle.HIGHEST_PROTOCOL):
        again = pickle.loads(pickle.dumps(obj, protocol))
        assert type(again) is type(obj) and repr(again) == repr(obj)
        assert results(again) == results(obj)


def test_a_table_pickles_as_its_path_and_the_embedded_one_as_itself():
    assert pickle.loads(pickle.dumps(adhroll.Table())).source == "embedded:default"
    if "Table(path)" in SAMPLES:
        t = SAMPLES["Table(path)"]
        assert pickle.loads(pickle.dumps(t)).source == t.source == os.environ["ADHROLL_DEFAULT_TABLE_PATH"]
        assert os.environ["ADHROLL_DEFAULT_TABLE_PATH"].encode() in pickle.dumps(t)


def test_a_contact_pickles_with_its_history():
    asp = SAMPLES["Asperity"]
    c = adhroll.Contact(asp)
    c.step(np.concatenate([np.linspace(-0.03, 0.05, 20), np.linspace(0.05, -0.03, 20), [0.0]]))
    again = pickle.loads(pickle.dumps(c))
    assert (again.attached, again.detachments) == (c.attached, c.detachments) == (True, 1)
    assert again.step(-0.005) == c.step(-0.005)
    assert repr(again).startswith("<adhroll.Contact on adhroll.Table().asperity(") and "attached" in repr(again)
    with pytest.raises(ValueError, match="attached must be 0 or 1"):
        adhroll.Contact.__new__(adhroll.Contact).__setstate__((asp, 0.5, 0.0))


def test_cylinders_and_contacts_keep_the_object_they_were_made_on():
    exact = SAMPLES["ExactAsperity"]
    assert adhroll.Cylinder(exact, rho_over_R=0.01, N=10).asperity is exact
    assert adhroll.Contact(exact).asperity is exact
    sph = SAMPLES["si.Sphere"]
    assert si.Cylinder(sph, radius=1e-4, N=10).asperity is sph


# --- argument errors in the module's words ----------------------------------------------------------------

def instances():
    """An instance of each class that has methods: {class: instance}."""
    out = {type(o): o for o in SAMPLES.values()}
    out[adhroll.Contact] = adhroll.Contact(SAMPLES["Asperity"])
    return out


def every_callable():
    """(name, callable) for every function, method and constructor of the module."""
    for cls, obj in instances().items():
        try:
            inspect.signature(cls)
            yield f"{cls.__module__}.{cls.__name__}()", cls
        except ValueError:  # made by a factory (Asperity: Table.asperity)
            pass
        for name, v in vars(cls).items():
            if not name.startswith("_") and not isinstance(v, property):
                yield f"{cls.__module__}.{cls.__name__}.{name}", getattr(obj, name)
    for name in ("maugis_parameter", "cohesive_stress"):
        yield f"adhroll.si.{name}", getattr(si, name)


CALLABLES = list(every_callable())


@pytest.mark.parametrize("name, f", CALLABLES, ids=[n for n, _ in CALLABLES])
def test_a_wrong_keyword_is_named_with_the_valid_ones(name, f):
    with pytest.raises(TypeError) as info:
        f(not_an_argument=1.0)
    text = str(info.value)
    assert "incompatible" not in text
    assert "unexpected keyword argument 'not_an_argument'" in text
    for p in inspect.signature(f).parameters:
        assert p in text, f"{name}: {text}"


@pytest.mark.parametrize("name, f", CALLABLES, ids=[n for n, _ in CALLABLES])
def test_a_wrong_type_is_named_in_words(name, f):
    ps = list(inspect.signature(f).parameters)
    if not ps:
        return
    with pytest.raises(TypeError) as info:
        f(object(), *([0.1] * (len([p for p in inspect.signature(f).parameters.values()
                                   if p.default is inspect.Parameter.empty]) - 1)))
    text = str(info.value)
    assert "incompatible" not in text and "The following argument types" not in text
    assert f"{ps[0]} = <object object at" in text, text


def test_keyword_mistakes_get_a_suggestion_and_plain_words():
    with pytest.raises(TypeError, match=r"unexpected keyword argument 'radiuss' \(did you mean 'radius'\?\); its "
                                        r"arguments are radius, elastic_modulus, work_of_adhesion, cohesive_stress, "
                                        r"source, table, law$"):
        si.Sphere(radiuss=1e-6, elastic_modulus=1e9, work_of_adhesion=0.01, cohesive_stress=1e8)
    with pytest.raises(TypeError, match=r"^adhroll.si.Sphere\(\) is missing its argument 'cohesive_stress'"):
        si.Sphere(1e-6, 1e9, 0.01)
    with pytest.raises(TypeError, match=r"^adhroll.Table.asperity\(\) got two values for argument 'gamma_bar'$"):
        adhroll.Table().asperity(0.01, 0.1, gamma_bar=0.01)
    with pytest.raises(TypeError, match=r"^adhroll.Cylinder.load\(\) takes at most 1 positional argument \(2 given\)"):
        SAMPLES["Cylinder"].load(1e-3, "gaussian")  # heights is keyword-only
    with pytest.raises(TypeError, match=r"did you mean 'sigma_over_R'"):
        SAMPLES["Cylinder"].load(1e-3, sigma_over_r=1e-5)
    with pytest.raises(adhroll.ArgumentTypeError, match=r"^adhroll.Asperity.q\(\): branch = 3 is int: it must be a str$"):
        SAMPLES["Asperity"].q(0.0, branch=3)
    with pytest.raises(adhroll.ArgumentTypeError, match=r"asperity = 3 is int: it must be an adhroll.Asperity$"):
        adhroll.Cylinder(3, rho_over_R=0.01, N=10)


@pytest.mark.parametrize("call, name", [
    (lambda: adhroll.Table().asperity(math.nan, 0.1), "gamma_bar"),
    (lambda: adhroll.ExactAsperity(0.01, p0_bar=math.nan), "p0_bar"),
    (lambda: adhroll.Cylinder(SAMPLES["Asperity"], rho_over_R=math.nan, N=10), "rho_over_R"),
    (lambda: SAMPLES["Asperity"].q(math.nan), "c"),
    (lambda: SAMPLES["Asperity"].q(np.float64("nan")), "c"),
    (lambda: SAMPLES["Cylinder"].state(1e-3, sigma_over_R=math.nan), "sigma_over_R"),
    (lambda: si.Sphere(**dict(SPHERE, radius=math.nan)), "radius"),
    (lambda: si.Cylinder(SAMPLES["si.Sphere"], radius=math.nan, N=10), "radius"),
    (lambda: SAMPLES["si.Cylinder"].rolling_resistance(math.nan), "load_per_length"),
    (lambda: si.maugis_parameter(radius=1e-6, elastic_modulus=1e9, work_of_adhesion=math.nan, cohesive_stress=1e8),
     "work_of_adhesion"),
])
def test_a_nan_is_reported_as_not_a_number(call, name):
    with pytest.raises(ValueError, match=rf"\b{name} = nan is not a number$"):
        call()


def test_a_nan_inside_an_array_is_named_by_its_index():
    with pytest.raises(ValueError, match=r"^c\[1\] = nan is not a number$"):
        SAMPLES["Asperity"].q([0.0, math.nan])
    with pytest.raises(ValueError, match=r"^load_per_length\[0, 1\] = nan is not a number$"):
        SAMPLES["si.Cylinder"].at_load(np.array([[1.0, math.nan]]))


# --- SI arrays --------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def scyl():
    return SAMPLES["si.Cylinder"]


LOADS = np.array([[0.5, 1.0, 2.0], [4.0, 8.0, 16.0]])  # N/m: each reached at contact


def as_lists(d):
    return {k: np.asarray(v).tolist() for k, v in d.items()}


def test_si_cylinder_array_calls_equal_the_scalar_calls_bit_for_bit(scyl):
    mu = scyl.rolling_resistance(LOADS)
    assert mu.shape == LOADS.shape and mu.dtype == np.float64
    assert mu.tolist() == [[scyl.rolling_resistance(float(w)) for w in row] for row in LOADS]
    st = scyl.at_load(LOADS)
    for key, v in st.items():
        assert np.asarray(v).shape == LOADS.shape
        assert np.asarray(v).tolist() == [[scyl.at_load(float(w))[key] for w in row] for row in LOADS], key
    assert st["N_r"].dtype == np.int64  # whole counts at one level
    pen = st["penetration"]
    for call in (lambda x: scyl.state(x), lambda x: scyl.at_penetration(x), lambda x: scyl.state(x, sigma=1e-8),
                 lambda x: scyl.expected_at_penetration(x, 1e-8), lambda x: scyl.state(x, 1e-8, heights="gaussian")):
        arr = as_lists(call(pen))
        for key in arr:
            assert arr[key] == [[call(float(p))[key] for p in row] for row in pen], key
    assert scyl.moment_per_length(pen).tolist() == [[scyl.moment_per_length(float(p)) for p in row] for row in pen]


def test_si_arrays_broadcast_with_sigma_and_counts_become_floats_for_expectations(scyl):
    sig = np.array([0.0, 1e-8, 2e-8])
    mu = scyl.rolling_resistance(4.0, sigma=sig)
    assert mu.shape == (3,) and mu.tolist() == [scyl.rolling_resistance(4.0, sigma=float(s)) for s in sig]
    e = scyl.expected_at_penetration(np.array([5e-8, 9e-8]), 1e-8)
    assert e["N_r"].dtype == np.float64
    with pytest.raises(ValueError, match=r"do not broadcast to one shape: load_per_length of shape \(2, 3\), "
                                         r"sigma of shape \(2,\)"):
        scyl.rolling_resistance(LOADS, sigma=np.array([0.0, 1e-8]))


def test_a_bad_value_in_an_array_is_named_and_nothing_is_returned(scyl):
    with pytest.raises(ValueError, match=r"load_per_length = -1 N/m is invalid"):
        scyl.at_load(np.array([1.0, -1.0]))
    with pytest.raises(adhroll.ArgumentTypeError, match=r"^load_per_length = "):
        scyl.rolling_resistance(np.array(["1.0"]))
    assert type(scyl.rolling_resistance(1.0)) is float and type(scyl.state(5e-8)["N_r"]) is int


# --- Maugis' parameter in SI ------------------------------------------------------------------------------

def adhesion_lambda(radius, elastic_modulus, work_of_adhesion, cohesive_stress):
    """Maugis (1992): lambda = 2 p0 / (pi w K^2 / R)^(1/3), K = 4 E*/3, written out independently."""
    K = 4 * elastic_modulus / 3
    return 2 * cohesive_stress / (np.pi * work_of_adhesion * K ** 2 / radius) ** (1 / 3)


def test_maugis_parameter_is_the_spheres_lambda_and_cohesive_stress_inverts_it():
    s = si.Sphere(**SPHERE)
    lam = si.maugis_parameter(**SPHERE)
    assert type(lam) is float and lam == s.lam
    # The same formula rearranged: a few roundings apart (cube roots and products of ~10 operations).
    assert lam == pytest.approx(adhesion_lambda(**SPHERE), rel=1e-14)
    p0 = si.cohesive_stress(maugis_parameter=lam, radius=SPHERE["radius"], elastic_modulus=SPHERE["elastic_modulus"],
                            work_of_adhesion=SPHERE["work_of_adhesion"])
    assert p0 == pytest.approx(SPHERE["cohesive_stress"], rel=1e-14)


def test_maugis_parameter_and_cohesive_stress_take_arrays_and_refuse_bad_values():
    p0 = np.logspace(6, 9, 7)
    lam = si.maugis_parameter(1e-6, 1e9, 0.01, p0)
    assert lam.shape == (7,) and np.allclose(lam, adhesion_lambda(1e-6, 1e9, 0.01, p0), rtol=1e-14, atol=0)
    assert np.allclose(si.cohesive_stress(lam, 1e-6, 1e9, 0.01), p0, rtol=1e-14, atol=0)
    assert si.maugis_parameter(np.array([[1e-6], [2e-6]]), 1e9, 0.01, p0).shape == (2, 7)
    with pytest.raises(ValueError, match=r"radius = -1 m is invalid: it must be finite and > 0"):
        si.maugis_parameter(radius=-1.0, elastic_modulus=1e9, work_of_adhesion=0.01, cohesive_stress=1e8)
    with pytest.raises(ValueError, match=r"maugis_parameter = 0 is invalid"):
        si.cohesive_stress(maugis_parameter=0.0, radius=1e-6, elastic_modulus=1e9, work_of_adhesion=0.01)
    with pytest.raises(ValueError, match=r"elastic_modulus = inf Pa is invalid"):
        si.cohesive_stress(maugis_parameter=1.0, radius=1e-6, elastic_modulus=math.inf, work_of_adhesion=0.01)


# --- the curve by contact radius --------------------------------------------------------------------------

def maugis_by_contact_radius(A, lam):
    """Maugis (1992) in his units, independently: m = b/a from his eq. (6.17) by bisection, then the load
    P = A^3 - lam A^2 (sqrt(m^2-1) + m^2 arctan sqrt(m^2-1)) and the penetration d = A^2 - (4/3) A lam sqrt(m^2-1)."""
    A = np.asarray(A, dtype=float)

    def f(m):
        mu = np.sqrt(m * m - 1)
        t = np.arctan(mu)
        return 0.5 * lam * A * A * (mu + (m * m - 2) * t) + 4 / 3 * lam * lam * A * (mu * t - m + 1) - 1

    lo, hi = np.ones_like(A), np.full_like(A, 1e12)
    for _ in range(200):  # f rises with m: bisection to the last bit
        mid = 0.5 * (lo + hi)
        up = f(mid) > 0
        hi, lo = np.where(up, mid, hi), np.where(up, lo, mid)
    m = 0.5 * (lo + hi)
    mu = np.sqrt(m * m - 1)
    return A ** 3 - lam * A * A * (mu + m * m * np.arctan(mu)), A * A - 4 / 3 * A * lam * mu, m * A


def maugis_scales(gamma_bar, p0_bar):
    """L, D, F in rho units (rho = E* = 1): L = (pi w/K)^(1/3), D = L^2, F = pi w, w = gamma_bar p0_bar."""
    w = gamma_bar * p0_bar
    L = (np.pi * w / (4 / 3)) ** (1 / 3)
    return L, L * L, np.pi * w


@pytest.mark.parametrize("gamma_bar, p0_bar", [(0.01, 0.1), (0.1, 0.1), (1e-4, 0.01), (0.5, 0.002)])
def test_the_curve_by_contact_radius_is_maugis_curve_unstable_part_included(gamma_bar, p0_bar):
    exact = adhroll.ExactAsperity(gamma_bar, p0_bar)
    L, D, F = maugis_scales(gamma_bar, p0_bar)
    A = np.geomspace(1e-3, 5.0, 60)  # from next to the onset (unstable) far into the Hertz tail
    c, q, b = exact.at_contact_radius(A * L)
    P_ref, d_ref, B_ref = maugis_by_contact_radius(A, exact.lam)
    # Two solutions of the same equations by different roots (theta by Newton, m by bisection): the states
    # agree to a few ulps of the scales, amplified by the curve's slope near the onset; 1e-11 bounds both.
    assert np.allclose(q / F, P_ref, rtol=0, atol=1e-11 * np.maximum(1, np.abs(P_ref)).max())
    assert np.allclose(c / D, d_ref, rtol=1e-11, atol=1e-11)
    assert np.allclose(b / L, B_ref, rtol=1e-11, atol=0)
    # The whole contact branch, stable or not: sampled densely, the curve by a reaches down to the pull-off
    # force and, where the fold lies on it (lambda > 0.938), to the jump-out through its unstable part, where
    # c falls as a grows. The sampling's error at a smooth minimum is (step)^2 times the curvature: < 1e-5 here.
    A = np.geomspace(1e-4, 5.0, 4000)
    c, q, _ = exact.at_contact_radius(A * L)
    assert exact.pull_off - 1e-12 * F <= q.min() <= exact.pull_off + 1e-5 * F
    if exact.lam > 0.94:
        k = int(np.argmin(c))
        assert 0 < k < len(A) - 1 and np.all(np.diff(c[:k]) < 0)  # the unstable part, below the fold's radius
        assert exact.c_l - 1e-12 * D <= c[k] <= exact.c_l + 1e-5 * D
    else:
        assert np.all(np.diff(c) > 0)  # the fold is on the no-contact branch: every contact state is stable


def test_stable_states_come_back_from_their_own_contact_radius():
    exact = adhroll.ExactAsperity(G, P0)
    c = np.linspace(0.005, 0.5, 25)  # the stable contact branch, away from the fold's square root
    cc, q, _ = exact.at_contact_radius(exact.a(c))
    assert np.allclose(cc, c, rtol=1e-12, atol=0) and np.allclose(q, exact.q(c), rtol=1e-11, atol=0)
    table = adhroll.Table().asperity(G, P0)  # the exact curve, whatever the model
    assert table.at_contact_radius(0.05) == exact.at_contact_radius(0.05)


def test_the_sphere_gives_force_and_penetration_by_contact_radius_in_si():
    s = si.Sphere(**SPHERE)
    rho, E = SPHERE["radius"], SPHERE["elastic_modulus"]
    a = np.array([1e-9, 1e-8, 5e-8, 2e-7])
    force, pen = s.force_and_penetration(a)
    c, q, _ = adhroll.ExactAsperity(s.gamma_bar, s.p0_bar).at_contact_radius(a / rho)
    assert np.allclose(force, q * E * rho ** 2, rtol=1e-15, atol=0) and np.allclose(pen, c * rho, rtol=1e-15, atol=0)
    f1, p1 = s.force_and_penetration(contact_radius=5e-8)
    assert (f1, p1) == (force[2], pen[2])
    with pytest.raises(ValueError, match=r"contact_radius = -1e-09 m is invalid: it must be finite and >= 0"):
        s.force_and_penetration(np.array([1e-8, -1e-9]))
    with pytest.raises(ValueError, match=r"a/rho = -0.1 is invalid"):
        adhroll.ExactAsperity(G, P0).at_contact_radius(-0.1)
