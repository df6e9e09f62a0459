"""The adhesion law at the Python surfaces: law='md' (the default, the same model) and law='lj'."""

import os
import pickle
import subprocess
import json

import pytest

import adhroll
import adhroll.si

# Tabor's mu = 0.42 (< 0.70: the Lennard-Jones curve is single-valued) for gamma_bar 0.5, p0_bar 0.2.
G, P = 0.5, 0.2


@pytest.fixture(scope="module")
def lj():
    return adhroll.ExactAsperity(G, P, law="lj")


def test_md_is_the_default_and_the_same_model():
    a, b = adhroll.ExactAsperity(0.01, 0.1), adhroll.ExactAsperity(0.01, 0.1, law="md")
    assert a.law == b.law == "md"
    assert (a.c_l, a.dw, a.q(0.0, "withdrawal")) == (b.c_l, b.dw, b.q(0.0, "withdrawal"))
    # lambda = 1.1570 mu, the constant to its five digits
    assert a.lam / a.mu == pytest.approx(1.1570, rel=1e-4)


def test_lennard_jones_single_valued(lj):
    assert lj.law == "lj"
    assert lj.c_r is None and lj.c_l is None
    assert lj.dw == 0.0
    assert lj.q(-0.3, "approach") == lj.q(-0.3, "withdrawal")
    assert lj.q(-0.3) < 0.0  # the far-field attraction, before any contact
    assert repr(lj) == "adhroll.ExactAsperity(gamma_bar=0.5, p0_bar=0.2, law='lj')"
    back = pickle.loads(pickle.dumps(lj))
    assert back.law == "lj" and back.q(0.0) == lj.q(0.0)


def test_lennard_jones_cylinder_has_no_moment_without_a_loop(lj):
    cyl = adhroll.Cylinder(lj, 1e-3, 2000)
    s = cyl.state(2e-3)
    assert s["M"] == 0.0
    assert s["P"] != 0.0


def test_si_sphere_takes_the_law():
    s = adhroll.si.Sphere(1e-6, 1e9, 0.05, 1e8, law="lj", source="exact")
    assert s.law == "lj"
    assert "law='lj'" in repr(s)


@pytest.mark.parametrize("law", ["LJ", "", "dmt"])
def test_unknown_law_is_a_value_error_naming_it(law):
    with pytest.raises(ValueError, match=f"law = '{law}' is invalid: it must be md"):
        adhroll.ExactAsperity(G, P, law=law)
    with pytest.raises(ValueError, match=f"law = '{law}' is invalid"):
        adhroll.Table().asperity(G, P, law=law)


def test_mu_outside_the_exact_range_names_it():
    with pytest.raises(ValueError, match=r"outside the Lennard-Jones model's range \[0.02, 20\]"):
        adhroll.ExactAsperity(1e-6, 1.0, law="lj")


def test_cli_asperity_law_contract():
    cli = os.environ.get("ADHROLL_CLI")
    if not cli:
        pytest.skip("ADHROLL_CLI is not set")
    out = subprocess.run([cli, "asperity", "--law", "lj", "--gamma", str(G), "--p0", str(P), "--c=-0.3,0"],
                         check=True, capture_output=True, text=True).stdout
    r = json.loads(out)
    assert r["law"] == "lj" and r["c_r"] is None and r["c_l"] is None and r["dw"] == 0.0
    assert r["mu"] == pytest.approx(0.4198, rel=1e-4)  # (p0bar^2 (9 sqrt3/16)^3/gammabar)^(1/3)
    assert [set(p) for p in r["points"]] == [{"c", "q_r", "a_r", "q_l", "a_l"}] * 2
    bad = subprocess.run([cli, "asperity", "--law", "xx", "--gamma", "0.5", "--p0", "0.2", "--c", "0"],
                         capture_output=True, text=True)
    assert bad.returncode != 0 and "--law = 'xx' is invalid: use md or lj" in bad.stderr


def _cli(*args):
    cli = os.environ.get("ADHROLL_CLI")
    if not cli:
        pytest.skip("ADHROLL_CLI is not set")
    return subprocess.run([cli, *args], capture_output=True, text=True)


def test_cli_cylinder_law():
    geo = ["--rho-over-R", "1e-3", "--N", "2000", "--c", "2e-3"]
    lj = _cli("cylinder", "--law", "lj", "--gamma", str(G), "--p0", str(P), *geo)
    assert lj.returncode == 0, lj.stderr
    r = json.loads(lj.stdout)
    assert r["M"] == 0.0 and r["P"] != 0.0  # no loop below the critical mu: no rolling moment
    assert not any("step law" in w for w in r["warnings"])
    md = json.loads(_cli("cylinder", "--gamma", str(G), "--p0", str(P), *geo).stdout)
    assert md["M"] > 0.0
    assert any("is the step law's own" in w and "Lennard-Jones law (mu = 0.4198" in w for w in md["warnings"])
    # The table source without a table for the material: a clear error, nonzero exit.
    bad = _cli("cylinder", "--law", "lj", "--source", "table", "--gamma", "1e-6", "--p0", "1", *geo)
    assert bad.returncode != 0
    assert "Lennard-Jones" in bad.stderr and ("mu = " in bad.stderr or "embeds no Lennard-Jones table" in bad.stderr)
    exact = _cli("asperity", "--law", "lj", "--source", "exact", "--gamma", "1e-6", "--p0", "1", "--c", "0")
    assert exact.returncode != 0
    assert "outside the Lennard-Jones model's range [0.02, 20]" in exact.stderr
