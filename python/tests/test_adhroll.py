"""The Python module adhroll: its contract (types, shapes, errors) and its numbers against the C++ models it
binds. Run by ctest (python_pytest) with PYTHONPATH pointing at build/<preset>/python."""
import json
import math
import os
import pathlib
import re
import statistics
import subprocess
import threading
import time

import numpy as np
import pytest

import adhroll

# The paper's asperity: gamma/(p0 rho) = 0.01, p0/E* = 0.1 (lambda = 1.13).
G, P0 = 0.01, 0.1
# The runtime's accuracy bound against the exact model, normalized by max(|q|, F) (F = pi w rho, the Maugis
# force scale, in rho units pi * gamma_bar * p0_bar).
TABLE_TOL = 1e-7


@pytest.fixture(scope="module")
def table():
    return adhroll.Table()


@pytest.fixture(scope="module")
def asp(table):
    return table.asperity(G, P0)


@pytest.fixture(scope="module")
def exact():
    return adhroll.ExactAsperity(G, P0)


def test_jump_states_are_tuples_on_both_models_and_the_exact_models_values(table, asp, exact):
    # (c, q, a) at the jump-out c^l (the fold) and the jump-in c^r (the landing), rho units: the same values,
    # solved exactly, on a table model and on the exact model.
    for m in (asp, exact, table.asperity(2.0, 0.1, fallback="exact")):
        for s in (m.jump_out_state, m.jump_in_state):
            assert isinstance(s, tuple) and len(s) == 3 and all(type(x) is float for x in s)
        assert m.jump_out_state[0] == m.c_l and m.jump_in_state[0] == m.c_r
        assert m.jump_out_state[1] < 0 and m.jump_out_state[2] >= 0
    assert asp.jump_out_state == exact.jump_out_state and asp.jump_in_state == exact.jump_in_state
    # On the withdrawal branch just above the fold the state approaches the jump-out state (a ~ sqrt(c - c^l)).
    c, q, a = exact.jump_out_state
    F = math.pi * G * P0
    assert abs(exact.q(c * (1 - 1e-12), branch="withdrawal") - q) <= 1e-5 * F


def c_samples(a, n=64, seed=1):
    """Seeded c/rho below c^l, in the hysteresis band and on the contact branch up to 0.3."""
    rng = np.random.default_rng(seed)
    return np.concatenate([rng.uniform(a.c_l - 0.01, a.c_l, n // 4), rng.uniform(a.c_l, a.c_r, n // 4),
                           rng.uniform(a.c_r, 0.3, n // 2)])


# --- module, tables, binding -------------------------------------------------------------------------

def test_version_is_major_minor_patch():
    assert re.fullmatch(r"\d+\.\d+\.\d+", adhroll.__version__)


def test_table_from_file_equals_the_embedded_table(asp):
    path = os.environ.get("ADHROLL_DEFAULT_TABLE_PATH")
    if not path:
        pytest.skip("ADHROLL_DEFAULT_TABLE_PATH not set (ctest sets it)")
    t = adhroll.Table(path)
    assert t.source == path
    assert adhroll.Table(pathlib.Path(path)).source == path  # an os.PathLike works too
    assert adhroll.Table(None).source == adhroll.Table().source == "embedded:default"
    b = t.asperity(G, P0)
    c = c_samples(asp)
    assert np.array_equal(b.q(c, branch="withdrawal"), asp.q(c, branch="withdrawal"))


def test_missing_or_bad_table_file_raises_table_error(tmp_path):
    with pytest.raises(adhroll.TableError, match="does-not-exist.h5"):
        adhroll.Table(str(tmp_path / "does-not-exist.h5"))
    with pytest.raises(adhroll.ArgumentTypeError, match="path = 3"):
        adhroll.Table(3)
    junk = tmp_path / "junk.h5"
    junk.write_bytes(b"not an HDF5 file" * 100)
    with pytest.raises(adhroll.TableError, match="junk.h5"):
        adhroll.Table(str(junk))


def test_asperity_binds_positionally_or_by_keyword(table, asp):
    b = table.asperity(gamma_bar=G, p0_bar=P0, fallback="none")
    assert (b.lam, b.c_l, b.dw) == (asp.lam, asp.c_l, asp.dw)
    assert table.asperity(G, P0, "exact").lam == asp.lam


def test_scalars_are_floats_in_rho_units(asp, exact):
    for a in (asp, exact):
        for name in ("lam", "c_r", "c_l", "dw", "pull_off"):
            assert type(getattr(a, name)) is float
        assert a.c_r == -G  # c^r = -gamma/(p0 rho) exactly
        assert a.c_l < a.c_r and a.dw > 0 and a.pull_off < 0
    # The table binds the scalars by the same root solves as the exact model: a few ulps apart.
    assert asp.lam == exact.lam
    assert asp.c_l == pytest.approx(exact.c_l, rel=1e-12)
    assert asp.dw == pytest.approx(exact.dw, rel=1e-12)
    assert not asp.exact and exact.exact
    assert isinstance(exact, adhroll.Asperity)


def test_outside_the_domain_raises_domain_error_unless_exact_fallback(table):
    with pytest.raises(adhroll.DomainError, match=r"gamma/\(p0 rho\) = 3") as info:
        table.asperity(3.0, 0.1)
    assert isinstance(info.value, ValueError)
    assert "fallback='exact'" in str(info.value)
    a = table.asperity(3.0, 0.1, fallback="exact")
    assert a.exact
    e = adhroll.ExactAsperity(3.0, 0.1)
    assert a.q(0.05) == pytest.approx(e.q(0.05), rel=1e-13)


@pytest.mark.parametrize("g, p, text", [(-1.0, 0.1, r"gamma/\(p0 rho\) = -1 "), (0.01, 0.0, r"p0/E\* = 0 "),
                                     (math.nan, 0.1, r"= nan "), (0.01, math.inf, r"= inf ")])
def test_bad_material_raises_value_error_naming_it(table, g, p, text):
    for make in (lambda: table.asperity(g, p), lambda: adhroll.ExactAsperity(g, p)):
        with pytest.raises(ValueError, match=text):
            make()


def test_bad_fallback_and_branch_names_are_refused(table, asp):
    with pytest.raises(ValueError, match="fallback = 'maybe'"):
        table.asperity(G, P0, fallback="maybe")
    with pytest.raises(ValueError, match="branch = 'up'"):
        asp.q(0.0, branch="up")


# --- evaluation: numbers, shapes, dtypes -------------------------------------------------------------

def test_float_in_float_out_and_approach_is_the_default(asp):
    for f in (asp.q, asp.a):
        v = f(0.05)
        assert type(v) is float
        assert v == f(0.05, branch="approach") == f(0.05, "approach")
    assert type(asp.q(1)) is float  # a Python int is a number
    assert type(asp.q(np.float32(0.05))) is float  # so is a NumPy scalar
    assert asp.q(np.float32(0.05)) == asp.q(float(np.float32(0.05)))


@pytest.mark.parametrize("shape", [(), (7,), (3, 4), (2, 3, 2)])
def test_array_in_float64_array_of_the_same_shape_out(asp, shape):
    c = np.linspace(-0.02, 0.2, max(1, int(np.prod(shape)))).reshape(shape)
    for branch in ("approach", "withdrawal"):
        for f in (asp.q, asp.a):
            out = f(c, branch=branch)
            assert isinstance(out, np.ndarray) and out.dtype == np.float64 and out.shape == shape
            # Batch and scalar calls share the code: equal bit for bit.
            expect = np.array([f(float(x), branch=branch) for x in c.ravel()]).reshape(shape)
            assert np.array_equal(out, expect)


def test_integer_lists_float32_and_non_contiguous_arrays_are_converted(asp):
    base = np.linspace(-0.03, 0.3, 48)
    ref = asp.q(base, "withdrawal")
    assert np.array_equal(asp.q(list(base), "withdrawal"), ref)
    assert np.array_equal(asp.q(base[::3], "withdrawal"), ref[::3])
    m = base.reshape(6, 8)
    assert np.array_equal(asp.q(m.T, "withdrawal"), ref.reshape(6, 8).T)
    assert np.array_equal(asp.q(np.asfortranarray(m), "withdrawal"), ref.reshape(6, 8))
    ints = np.array([0, 1, 2], dtype=np.int32)
    assert np.array_equal(asp.q(ints), asp.q(ints.astype(np.float64)))
    assert np.array_equal(asp.q(np.array([0, 1], dtype=np.uint8)), asp.q(np.array([0.0, 1.0])))
    f32 = base.astype(np.float32)
    assert np.array_equal(asp.q(f32), asp.q(f32.astype(np.float64)))


@pytest.mark.parametrize("bad", [np.array(["0.1"]), np.array([0.1, None], dtype=object), "0.1", None, True,
                                 np.array([True, False]), np.array([1 + 2j]), [[0.1, 0.2], [0.3]]])
def test_non_numeric_arrays_and_objects_are_refused(asp, bad):
    with pytest.raises(adhroll.ArgumentTypeError, match=r"^c = ") as info:
        asp.q(bad)
    assert isinstance(info.value, TypeError) and isinstance(info.value, ValueError)


@pytest.mark.parametrize("bad, text", [(math.nan, "nan"), (math.inf, "inf"), (10.5, "10.5")])
def test_nan_inf_and_too_deep_raise_value_error_naming_the_value(asp, exact, bad, text):
    for a in (asp, exact):
        with pytest.raises(ValueError, match=text):
            a.q(bad)
        with pytest.raises(ValueError, match=text):
            a.a(np.array([0.0, bad, 0.1]), branch="withdrawal")


def test_table_matches_the_exact_model(asp, exact):
    c = c_samples(asp, 200)
    F = math.pi * G * P0
    for branch in ("approach", "withdrawal"):
        q, qe = asp.q(c, branch), exact.q(c, branch)
        assert np.max(np.abs(q - qe) / np.maximum(np.abs(qe), F)) <= TABLE_TOL
        a, ae = asp.a(c, branch), exact.a(c, branch)
        L = (math.pi * G * P0 / (4.0 / 3.0)) ** (1.0 / 3.0)  # the Maugis radius scale in rho units
        assert np.max(np.abs(a - ae) / np.maximum(ae, L)) <= TABLE_TOL


def test_branches_differ_only_in_the_hysteresis_band(asp):
    c = c_samples(asp, 200)
    qr, ql = asp.q(c, "approach"), asp.q(c, "withdrawal")
    band = (c >= asp.c_l) & (c < asp.c_r)
    assert np.all(qr[~band] == ql[~band])
    assert np.all(qr[band] == 0.0) and np.all(ql[band] < 0.0)


def test_array_calls_release_the_gil(exact):
    # The exact model costs about a microsecond per state: 1e5 states keep the call busy for ~0.1 s. A Python
    # thread that holds no lock can only run during the call if the call released the GIL.
    c = np.linspace(exact.c_l, 0.5, 100_000)
    stamps, stop = [], threading.Event()

    def spin():
        while not stop.is_set():
            stamps.append(time.perf_counter())

    t = threading.Thread(target=spin)
    t.start()
    while not stamps:
        time.sleep(0.001)
    t0 = time.perf_counter()
    exact.q(c, "withdrawal")
    t1 = time.perf_counter()
    stop.set()
    t.join()
    inside = [s for s in stamps if t0 + 0.1 * (t1 - t0) < s < t1 - 0.1 * (t1 - t0)]
    assert len(inside) > 0, f"no other thread ran during the {t1 - t0:.3f} s call"


# --- per-contact hysteresis --------------------------------------------------------------------------

def test_contact_follows_jump_in_and_jump_out(asp):
    c = adhroll.Contact(asp)
    assert not c.attached and c.detachments == 0
    assert c.step(asp.c_r - 1e-6) == (0.0, 0.0) and not c.attached
    q, a = c.step(asp.c_r)
    assert c.attached and (q, a) == (asp.q(asp.c_r), asp.a(asp.c_r)) and q < 0
    mid = 0.5 * (asp.c_l + asp.c_r)
    assert c.step(mid) == (asp.q(mid, "withdrawal"), asp.a(mid, "withdrawal")) and c.attached
    assert c.step(asp.c_l - 1e-6) == (0.0, 0.0) and not c.attached and c.detachments == 1
    assert c.step(mid) == (0.0, 0.0) and not c.attached  # back into the band from below: nothing
    c.reset()
    assert not c.attached and c.detachments == 0


def test_contact_path_array_equals_scalar_steps_and_is_atomic(asp):
    path = np.concatenate([np.linspace(-0.03, 0.05, 50), np.linspace(0.05, -0.03, 50)] * 2)
    c1, c2 = adhroll.Contact(asp), adhroll.Contact(asp)
    q, a = c1.step(path)
    steps = [c2.step(float(x)) for x in path]
    assert np.array_equal(q, [s[0] for s in steps]) and np.array_equal(a, [s[1] for s in steps])
    assert c1.detachments == c2.detachments == 2
    c1.step(0.0)
    with pytest.raises(ValueError, match="nan"):
        c1.step(np.array([-0.5, math.nan]))  # would detach first, then fail: nothing changes
    assert c1.attached and c1.detachments == 2
    with pytest.raises(adhroll.ArgumentTypeError):
        c1.step("0.1")


# --- the cylinder ------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def cyl(asp):
    return adhroll.Cylinder(asp, rho_over_R=0.01, N=5000)  # Fig. 4's cylinder


def test_cylinder_load_and_moment_are_vectorised(cyl):
    c = np.linspace(cyl.c_r, 2e-3, 9).reshape(3, 3)
    P = cyl.load(c)
    assert P.shape == (3, 3) and np.array_equal(P.ravel(), [cyl.load(float(x)) for x in c.ravel()])
    M = cyl.moment(c, sigma_over_R=0.01)
    assert np.array_equal(M.ravel(), [cyl.moment(float(x), 0.01) for x in c.ravel()])
    assert type(cyl.moment(1e-3)) is float and cyl.moment(1e-3) > cyl.moment(1e-3, sigma_over_R=0.01) > 0


def test_solve_load_returns_every_state_with_the_contract_keys(cyl):
    P = 1.25e-4
    sols = cyl.solve_load(P)
    assert len(sols) >= 1
    for s in sols:
        assert set(s) == {"c", "P", "N_r", "N_l", "S_r", "S_n", "M"}
        assert s["P"] == pytest.approx(P, rel=1e-12)  # roots converge to ~2e-15 relative in c
        assert s == cyl.state(s["c"])
        assert type(s["N_r"]) is int and s["N_l"] >= s["N_r"] > 0
    assert [s["c"] for s in sols] == sorted(s["c"] for s in sols)
    assert cyl.solve_load(1e3) == [] and cyl.load_gaps(1e3) == []  # beyond P(max c)


def test_table_cylinder_matches_the_exact_cylinder(cyl, exact):
    e = adhroll.Cylinder(exact, rho_over_R=0.01, N=5000)
    c = np.linspace(cyl.c_r, 2e-3, 7)
    # Per asperity 1e-7 of max(|q|, F); summed over the N_r + N_l + 1 interacting ones, in R units.
    F = math.pi * G * P0 * 0.01 ** 2
    nint = np.array([1 + e.state(x)["N_r"] + e.state(x)["N_l"] for x in c])
    assert np.all(np.abs(cyl.load(c) - e.load(c)) <= TABLE_TOL * nint * np.maximum(np.abs(e.load(c)), F))


@pytest.mark.parametrize("kw, text", [({"rho_over_R": 1.5, "N": 10}, "1.5"), ({"rho_over_R": 0.01, "N": 0}, "N = 0"),
                                      ({"rho_over_R": math.nan, "N": 10}, "nan")])
def test_bad_cylinder_geometry_raises_value_error(asp, kw, text):
    with pytest.raises(ValueError, match=text):
        adhroll.Cylinder(asp, **kw)


def test_the_asperity_count_takes_integral_floats_and_numpy_integers(asp):
    # N=1e4 is how a count is often written; the cylinder is then the one of the int, bit for bit.
    c = np.array([5e-4, 9.27e-4])
    ref = adhroll.Cylinder(asp, rho_over_R=0.01, N=5000)
    for N in (5e3, np.int64(5000), np.float64(5000.0)):
        cyl = adhroll.Cylinder(asp, rho_over_R=0.01, N=N)
        assert cyl.N == 5000 and isinstance(cyl.N, int)
        assert np.array_equal(cyl.load(c), ref.load(c))


@pytest.mark.parametrize("N, text", [(5000.5, "5000.5"), (True, "True"), (math.inf, "inf"), ("5000", "'5000'"),
                                     (None, "None"), (10 ** 30, "1000000000000000000000000000000")])
def test_a_count_that_is_not_a_whole_number_raises_value_error_naming_it(asp, N, text):
    with pytest.raises(ValueError, match=text):
        adhroll.Cylinder(asp, rho_over_R=0.01, N=N)
    sphere = adhroll.si.Sphere(radius=1e-6, elastic_modulus=1e9, work_of_adhesion=0.05, cohesive_stress=1e8)
    with pytest.raises(ValueError, match=text):
        adhroll.si.Cylinder(sphere, radius=1e-4, N=N)


def test_bad_cylinder_queries_raise_value_error(cyl):
    with pytest.raises(ValueError, match="nan"):
        cyl.load(np.array([1e-3, math.nan]))
    with pytest.raises(ValueError, match="-0.5"):
        cyl.moment(1e-3, sigma_over_R=-0.5)
    with pytest.raises(ValueError, match="inf"):
        cyl.solve_load(math.inf)
    with pytest.raises(adhroll.ArgumentTypeError):
        cyl.load(np.array(["x"]))


# --- SI units ----------------------------------------------------------------------------------------

# rho = 2 um, E* = 2 GPa, w = 0.5 J/m^2, p0 = 250 MPa: gamma/(p0 rho) = 1e-3, p0/E* = 0.125.
SPHERE = dict(radius=2e-6, elastic_modulus=2e9, work_of_adhesion=0.5, cohesive_stress=2.5e8)


def test_sphere_scales_the_rho_unit_asperity(table):
    s = adhroll.si.Sphere(**SPHERE)
    rho, E = SPHERE["radius"], SPHERE["elastic_modulus"]
    assert s.gamma_bar == pytest.approx(1e-3, rel=1e-15) and s.p0_bar == pytest.approx(0.125, rel=1e-15)
    a = table.asperity(s.gamma_bar, s.p0_bar)
    assert s.lam == a.lam and not s.exact
    # c^r = -h0 = -w/p0 (docs/model.md §4)
    assert s.jump_in_penetration == pytest.approx(-SPHERE["work_of_adhesion"] / SPHERE["cohesive_stress"], rel=1e-15)
    assert s.jump_out_penetration == pytest.approx(a.c_l * rho, rel=1e-15)
    assert s.pull_off_force == pytest.approx(a.pull_off * E * rho ** 2, rel=1e-15)
    assert s.loss_per_cycle == pytest.approx(a.dw * E * rho ** 3, rel=1e-15)
    pen = np.linspace(1.5 * s.jump_out_penetration, 0.2 * rho, 40)
    for branch in ("approach", "withdrawal"):
        # The same table value times E* rho^2 (or rho): a few ulps, from pen/rho and the scale's rounding.
        assert np.allclose(s.force(pen, branch), a.q(pen / rho, branch) * E * rho ** 2, rtol=1e-14, atol=0)
        assert np.allclose(s.contact_radius(pen, branch=branch), a.a(pen / rho, branch) * rho, rtol=1e-14, atol=0)
    assert type(s.force(1e-8)) is float


def test_sphere_sources():
    inside = adhroll.si.Sphere(**SPHERE, source="exact")
    assert inside.exact
    far = dict(SPHERE, work_of_adhesion=1000.0)  # gamma/(p0 rho) = 2: outside the table
    assert adhroll.si.Sphere(**far).exact  # "auto": the exact model serves it
    with pytest.raises(adhroll.DomainError, match="work_of_adhesion = 1000 J/m"):
        adhroll.si.Sphere(**far, source="table")
    with pytest.raises(ValueError, match="source = 'fast'"):
        adhroll.si.Sphere(**SPHERE, source="fast")


@pytest.mark.parametrize("name, value, text", [("radius", -1.0, "-1 m"), ("elastic_modulus", 0.0, "0 Pa"),
                                               ("work_of_adhesion", math.nan, "nan is not a number"),
                                               ("cohesive_stress", math.inf, "inf Pa")])
def test_bad_sphere_parameters_raise_value_error_naming_them(name, value, text):
    with pytest.raises(ValueError, match=f"{name} = {text}"):
        adhroll.si.Sphere(**dict(SPHERE, **{name: value}))


def test_sphere_refuses_bad_penetrations():
    s = adhroll.si.Sphere(**SPHERE)
    with pytest.raises(ValueError, match="penetration = nan"):
        s.force(math.nan)
    with pytest.raises(ValueError, match="penetration = 1"):
        s.force(np.array([0.0, 1.0]))  # 1 m: far beyond 10 rho
    with pytest.raises(adhroll.ArgumentTypeError):
        s.contact_radius([None])


def test_si_cylinder_at_load_uses_the_smallest_root(asp):
    s = adhroll.si.Sphere(radius=1e-6, elastic_modulus=1e9, work_of_adhesion=0.01, cohesive_stress=1e8)
    R, N = 1e-4, 5000  # rho/R = 0.01
    cyl = adhroll.si.Cylinder(s, radius=R, N=N)
    ref = adhroll.Cylinder(adhroll.Table().asperity(s.gamma_bar, s.p0_bar), rho_over_R=0.01, N=N)
    assert cyl.ring_length == pytest.approx(2 * math.pi * R / N, rel=1e-15)
    W = 1.0  # N/m
    st = cyl.at_load(W)
    assert st["load_per_length"] == pytest.approx(W, rel=1e-12)
    P = W * cyl.ring_length / (s.elastic_modulus * R ** 2)
    assert st["penetration"] == pytest.approx(ref.solve_load(P)[0]["c"] * R, rel=1e-14)
    assert st["moment_per_ring"] == pytest.approx(ref.solve_load(P)[0]["M"] * s.elastic_modulus * R ** 3, rel=1e-14)
    mu = cyl.rolling_resistance(W)
    assert mu == pytest.approx(st["moment_per_ring"] / (st["load_per_ring"] * R), rel=1e-15)
    assert cyl.rolling_resistance(load_per_length=W, sigma=1e-6) < mu  # Gaussian heights: fewer asperities cycle
    pen = np.array([st["penetration"], 2 * st["penetration"]])
    assert np.allclose(cyl.load_per_length(pen), [cyl.at_penetration(p)["load_per_length"] for p in pen], rtol=0, atol=0)


def test_si_cylinder_errors_name_the_values():
    s = adhroll.si.Sphere(radius=1e-6, elastic_modulus=1e9, work_of_adhesion=0.01, cohesive_stress=1e8)
    with pytest.raises(ValueError, match=r"radius = [0-9.e-]+ m.*rho/R = 2"):
        adhroll.si.Cylinder(s, radius=5e-7, N=100)  # rho/R = 2
    cyl = adhroll.si.Cylinder(s, radius=1e-4, N=5000)
    for W in (0.0, -1.0, math.nan):
        with pytest.raises(ValueError, match="load_per_length"):
            cyl.at_load(W)
    with pytest.raises(ValueError, match="never reached"):
        cyl.at_load(1e12)
    with pytest.raises(ValueError, match=r"sigma = -[0-9.e-]+ m is invalid"):
        cyl.rolling_resistance(1.0, sigma=-1e-6)


# --- the rough cylinder's extensions: Gaussian heights, the lattice phase, warnings ------------------

SIGMA = 1e-4  # sigma/R: a tenth of the penetration below, wide against the spacing of the jumps of P(c)


def midpoint_normal_nodes(m):
    """z_k = Phi^-1((k + 1/2)/m): the midpoint rule in u = Phi(z), whose error for E[f(Z)] is at most V(f)/(2m)
    for f of bounded variation V (Koksma's inequality; the star discrepancy of the midpoints is 1/(2m))."""
    nd = statistics.NormalDist()
    return np.array([nd.inv_cdf((k + 0.5) / m) for k in range(m)])


def test_gaussian_load_is_the_single_level_load_smoothed_by_the_heights(cyl):
    # With independent heights every expectation is the single-level P(c) smoothed by the Gaussian,
    # E[P(c + sigma Z)] (detail/cylinder_gaussian.hpp): checked against a plain average over Z.
    c, m = 1e-3, 100000
    z = midpoint_normal_nodes(m)
    ref = float(np.mean(cyl.load(c + SIGMA * z)))
    # V: the variation of P over c +- 8 sigma (a fine grid catches every jump in full).
    V = float(np.sum(np.abs(np.diff(cyl.load(np.linspace(c - 8 * SIGMA, c + 8 * SIGMA, 400001))))))
    P = cyl.load(c, heights="gaussian", sigma_over_R=SIGMA)
    # Koksma's bound, plus the library's quadrature tolerance (1e-9 of the load) and its 8-sigma tail cut.
    assert abs(P - ref) <= V / (2 * m) + 1e-9 * abs(ref)
    assert P != cyl.load(c)  # the heights do change the load
    s = cyl.state(c, SIGMA, heights="gaussian")
    assert s["P"] == P and s["c"] == c and type(s["N_r"]) is float
    assert s["M"] == cyl.moment(c, SIGMA)  # the moment is the Gaussian one, as before
    assert set(s) == {"c", "P", "N_r", "N_l", "S_r", "S_n", "M"}


def test_gaussian_state_equals_the_command_line(cyl):
    cli = os.environ.get("ADHROLL_CLI")
    if not cli:
        pytest.skip("ADHROLL_CLI not set (ctest sets it)")
    args = [cli, "cylinder", "--gamma", str(G), "--p0", str(P0), "--rho-over-R", "0.01", "--N", "5000",
            "--c", "1e-3", "--heights", "gaussian", "--sigma-over-R", str(SIGMA)]
    out = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
    s = cyl.state(1e-3, SIGMA, heights="gaussian")
    # The same C++ call behind both, and JSON prints doubles to round trip: equal to the bit.
    assert {k: out[k] for k in s} == s
    assert out["warnings"] == cyl.warnings(1e-3, SIGMA, heights="gaussian") and out["warnings"]
    P = 1.25e-4
    out = json.loads(subprocess.run(args[:-6] + ["--load", str(P), "--heights", "gaussian", "--sigma-over-R",
                                                 str(SIGMA)], check=True, capture_output=True, text=True).stdout)
    assert [x["c"] for x in out["solutions"]] == [x["c"] for x in cyl.solve_load(P, SIGMA, heights="gaussian")]


def test_phase_average_is_the_mean_over_a_dense_phase_scan(asp, cyl):
    c, m = 1e-3, 2000
    states = [adhroll.Cylinder(asp, rho_over_R=0.01, N=5000, phase=(k + 0.5) / m).state(c) for k in range(m)]
    avg = cyl.state(c, phase_average=True)
    assert cyl.load(c, phase_average=True) == avg["P"] and type(avg["N_l"]) is float
    for key in ("P", "S_r", "S_n", "N_r", "N_l"):
        v = np.array([s[key] for s in states], dtype=float)
        # Koksma's bound for the midpoint rule in the phase, V/(2m), with V the periodic variation of the
        # samples; doubled for variation between samples the scan misses (jumps are caught in full).
        V = float(np.sum(np.abs(np.diff(np.append(v, v[0])))))
        assert abs(avg[key] - v.mean()) <= V / m, key


def test_phase_range_brackets_every_root(asp, cyl):
    P = 1.25e-4
    r = cyl.phase_range(P)
    assert r["reached"] and r["P"] == P
    assert all(r["c_min"] <= s["c"] <= r["c_max"] for s in cyl.solve_load(P))  # phase 0's root
    for key, end in (("phase_at_min", "c_min"), ("phase_at_max", "c_max")):
        assert 0 <= r[key] < 1
        at = adhroll.Cylinder(asp, rho_over_R=0.01, N=5000, phase=r[key])
        assert at.phase == r[key] and r[end] in [s["c"] for s in at.solve_load(P)]  # a root there, to the bit
    for j in range(32):  # the phases the search starts from: none has a root outside the range
        roots = [s["c"] for s in adhroll.Cylinder(asp, rho_over_R=0.01, N=5000, phase=j / 32).solve_load(P)]
        assert all(r["c_min"] <= x <= r["c_max"] for x in roots)
    never = cyl.phase_range(1e3)
    assert never == {"P": 1e3, "reached": False, "c_min": None, "c_max": None, "phase_at_min": None,
                     "phase_at_max": None}


def test_phase_zero_and_the_defaults_are_the_old_results(asp, cyl):
    at0 = adhroll.Cylinder(asp, rho_over_R=0.01, N=5000, phase=0.0)
    c = np.linspace(cyl.c_r, 2e-3, 11)
    assert np.array_equal(at0.load(c), cyl.load(c))
    assert np.array_equal(cyl.load(c, heights="single", phase_average=False), cyl.load(c))
    assert cyl.state(1e-3) == cyl.state(1e-3, 0.0, heights="single") and type(cyl.state(1e-3)["N_r"]) is int
    shifted = adhroll.Cylinder(asp, rho_over_R=0.01, N=5000, phase=0.5)
    assert shifted.load(1e-3) != cyl.load(1e-3) and shifted.moment(1e-3) == cyl.moment(1e-3)


def test_warnings_flag_the_papers_fig5_lattice_and_not_a_benign_one(asp):
    fig5 = adhroll.Cylinder(asp, rho_over_R=0.01, N=10000)
    w = fig5.warnings(1e-3)
    # a = 3.7e-3 R against l/2 = pi/N = 3.1e-4 R, and a/rho = 0.37 > 0.2
    assert len(w) == 2 and "l/(2R) = 0.0003142" in w[0] and "a/rho = 0.3663 > 0.2" in w[1]
    assert fig5.warnings(1e-3, SIGMA, heights="gaussian")  # the r.m.s. spot is as large
    assert fig5.scene_warnings == []  # |c^l|/R = 1.8e-4: a short adhesive range
    benign = adhroll.Cylinder(asp, rho_over_R=0.01, N=1000)
    assert benign.warnings(1e-4) == [] and benign.state(1e-4)["N_r"] > 0  # in contact, small spots


@pytest.mark.parametrize("kw, text", [({"heights": "foo"}, "heights = 'foo'"),
                                      ({"heights": "gaussian"}, "Gaussian heights need their r.m.s. sigma/R > 0"),
                                      ({"heights": "gaussian", "sigma_over_R": -1e-4}, "sigma/R = -1e-04"),
                                      ({"heights": "gaussian", "sigma_over_R": math.nan},
                                       "sigma_over_R = nan is not a number")])
def test_bad_height_keywords_raise_value_error_naming_the_value(cyl, kw, text):
    with pytest.raises(ValueError, match=re.escape(text)):
        cyl.load(1e-3, **kw)


def test_sigma_with_single_level_heights_changes_only_the_moment(cyl):
    # The command line's rule (--sigma-over-R without --heights gaussian): the paper's mixed model.
    c = np.array([2e-4, 9.27e-4])
    assert np.array_equal(cyl.load(c, sigma_over_R=1e-4), cyl.load(c))
    mixed, single = cyl.state(-5e-5, 1e-4), cyl.state(-5e-5)  # c - c^r = 0.5 sigma: Phi = 0.69
    assert mixed["P"] == single["P"] and mixed["N_r"] == single["N_r"] and mixed["M"] != single["M"]
    assert cyl.warnings(9.27e-4, 1e-4) == cyl.warnings(9.27e-4)


def test_single_level_warnings_equal_the_command_line(cyl):
    # heights="single" with a sigma: the paper's mixed model, whose sigma is the moment's alone; the warnings are
    # the single-level state's. The same flags on the command line give the same messages. At c = -1e-4 R the
    # Gaussian r.m.s. spot is twice as wide, so a sigma leaking into single-level warnings shows.
    cli = os.environ.get("ADHROLL_CLI")
    if not cli:
        pytest.skip("ADHROLL_CLI not set (ctest sets it)")
    sigma = 1e-3
    for c in (-1e-4, 2e-4, 9.27e-4):
        args = [cli, "cylinder", "--gamma", str(G), "--p0", str(P0), "--rho-over-R", "0.01", "--N", "5000",
                "--c", str(c), "--heights", "single", "--sigma-over-R", str(sigma)]
        out = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
        assert out["warnings"] == cyl.warnings(c, sigma, heights="single")
        assert out["warnings"] == cyl.warnings(c)
    assert cyl.warnings(-1e-4, sigma, heights="gaussian") != cyl.warnings(-1e-4, sigma, heights="single")


def test_bad_phases_raise_value_error_naming_the_value(asp, cyl):
    for phase, text in ((1.0, "phase = 1"), (-0.25, "phase = -0.25"), (math.nan, "phase = nan")):
        with pytest.raises(ValueError, match=re.escape(text)):
            adhroll.Cylinder(asp, rho_over_R=0.01, N=5000, phase=phase)
    shifted = adhroll.Cylinder(asp, rho_over_R=0.01, N=5000, phase=0.25)
    for call in (lambda: shifted.load(1e-3, phase_average=True), lambda: shifted.solve_load(1e-4, phase_average=True),
                 lambda: shifted.state(1e-3, phase_average=True)):
        with pytest.raises(ValueError, match=re.escape("lattice phase = 0.25")):
            call()
    with pytest.raises(ValueError, match="nan"):
        cyl.warnings(math.nan)
    with pytest.raises(ValueError, match="nan"):
        cyl.phase_range(math.nan)
    with pytest.raises(ValueError, match="nan"):
        cyl.load(math.nan, heights="gaussian", sigma_over_R=SIGMA)


def test_si_cylinder_phase_expected_states_warnings_and_phase_range(asp, cyl):
    # Fig. 4's cylinder in SI: rho = 1 um, R = 100 um, N = 5000 (the cyl fixture's material and geometry).
    tip = adhroll.si.Sphere(radius=1e-6, elastic_modulus=1e9, work_of_adhesion=1.0, cohesive_stress=1e8)
    R, E, pen, sigma = 1e-4, 1e9, 9e-8, 1e-8
    si = adhroll.si.Cylinder(tip, radius=R, N=5000)
    assert si.phase == 0.0 and adhroll.si.Cylinder(tip, radius=R, N=5000, phase=0.5).phase == 0.5
    e = si.expected_at_penetration(pen, sigma)
    ref = cyl.state(pen / R, sigma / R, heights="gaussian")
    assert set(e) == set(si.at_penetration(pen)) and type(e["N_r"]) is float
    # The R-unit value times E* R^2 (R^2): a few roundings.
    assert e["load_per_ring"] == pytest.approx(ref["P"] * E * R ** 2, rel=1e-15)
    assert e["real_area_per_ring"] == pytest.approx(ref["S_r"] * R ** 2, rel=1e-15)
    assert (e["N_r"], e["N_l"]) == (ref["N_r"], ref["N_l"])
    avg = si.expected_at_penetration(pen, 0.0, phase_average=True)
    assert avg["load_per_ring"] == pytest.approx(cyl.load(pen / R, phase_average=True) * E * R ** 2, rel=1e-15)
    single = si.expected_at_penetration(pen, 0.0)
    assert single == {k: float(v) if k in ("N_r", "N_l") else v for k, v in si.at_penetration(pen).items()}
    assert si.warnings(pen) == cyl.warnings(pen / R) != []
    assert si.warnings(pen, sigma) == cyl.warnings(pen / R, sigma / R, heights="gaussian")
    W = 1e4
    r = si.phase_range(W)
    assert r["reached"] and r["penetration_min"] <= si.at_load(W)["penetration"] <= r["penetration_max"]
    with pytest.raises(ValueError, match=re.escape("sigma = -1e-08 m")):
        si.expected_at_penetration(pen, -sigma)
    with pytest.raises(ValueError, match="lattice phase = 0.5"):
        adhroll.si.Cylinder(tip, radius=R, N=5000, phase=0.5).expected_at_penetration(pen, 0.0, phase_average=True)
    with pytest.raises(ValueError, match="phase = 1"):
        adhroll.si.Cylinder(tip, radius=R, N=5000, phase=1.0)
    with pytest.raises(ValueError, match="penetration = nan is not a number"):
        si.warnings(math.nan)
