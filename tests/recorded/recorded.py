#!/usr/bin/env python3
"""Recorded outputs: what the command line and the Python module print for a fixed set of queries.

  recorded.py record --cli PATH --out FILE   writes every case's output (run once, before a refactor)
  recorded.py check --cli PATH --data FILE   reruns every case and fails on any difference

The check compares parsed values exactly: every double must read back as the same double, every count,
string and key must match. It exists so that a change of the code's shape (not of its results) can be
shown to change no result. The Python cases need the module importable (PYTHONPATH).
"""
import argparse
import json
import math
import subprocess
import sys

# --- the command line: (arguments, expected exit code) ------------------------------------------------
MATERIALS = [
    ("0.01", "0.1"),      # the paper's asperity, lambda = 1.127
    ("0.1", "0.1"),       # Fig. 6, lambda = 0.523 (lands on the no-contact branch)
    ("0.0106", "0.1"),    # next to lambda_1 = 0.93795
    ("0.041", "0.1"),     # next to lambda_2 = 0.65519
    ("1e-4", "0.01"),     # JKR-like
    ("0.5", "0.002"),     # DMT-like
]
C_LIST = "--c=-0.05,-0.02,-0.017,-0.015,-0.01,-0.005,-0.001,0,1e-4,0.001,0.01,0.05,0.1,0.5,2,9.5"
CYL = ["cylinder", "--gamma", "0.01", "--p0", "0.1", "--rho-over-R", "0.01", "--N", "5000"]
CYL6 = ["cylinder", "--gamma", "0.1", "--p0", "0.1", "--rho-over-R", "0.01", "--N", "10000"]

CLI_CASES = []
for g, p in MATERIALS:
    CLI_CASES.append((["asperity", "--gamma", g, "--p0", p, C_LIST], 0))
    CLI_CASES.append((["asperity", "--gamma", g, "--p0", p, C_LIST, "--source", "exact"], 0))
CLI_CASES += [
    (["asperity", "--gamma", "2", "--p0", "0.1", "--c=0,0.1", "--source", "exact"], 0),
    (["asperity", "--gamma", "2", "--p0", "0.1", "--c=0"], 1),
    (CYL + ["--c", "9.27e-4"], 0),
    (CYL + ["--c", "9.27e-4", "--profile"], 0),
    (CYL + ["--c", "-1e-5"], 0),
    (CYL + ["--c", "9.27e-4", "--source", "exact"], 0),
    (CYL + ["--load", "1.25e-4"], 0),
    (CYL + ["--load", "1.25e-4", "--source", "exact"], 0),
    (CYL + ["--load", "-1e-6"], 0),
    (CYL + ["--load", "0"], 0),
    (CYL + ["--load", "1.25e-4", "--profile"], 0),
    (CYL + ["--c", "9.27e-4", "--phase", "0.25"], 0),
    (CYL + ["--load", "1.25e-4", "--phase", "0.5"], 0),
    (CYL + ["--c", "9.27e-4", "--phase-average"], 0),
    (CYL + ["--load", "1.25e-4", "--phase-average"], 0),
    (CYL + ["--c", "9.27e-4", "--heights", "gaussian", "--sigma-over-R", "2e-5"], 0),
    (CYL + ["--load", "1.25e-4", "--heights", "gaussian", "--sigma-over-R", "1e-5"], 0),
    (CYL + ["--c", "9.27e-4", "--heights", "gaussian", "--sigma-over-R", "2e-5", "--phase-average"], 0),
    (CYL + ["--load", "1.25e-4", "--heights", "gaussian", "--sigma-over-R", "1e-5", "--phase-average"], 0),
    (CYL + ["--c", "9.27e-4", "--heights", "gaussian", "--sigma-over-R", "2e-5", "--phase", "0.3"], 0),
    (CYL6 + ["--c", "1e-3", "--sigma-over-R", "0.01"], 0),
    (CYL6 + ["--c", "1e-3", "--sigma-over-R", "0.01", "--paper-gaussian"], 0),
    (CYL6 + ["--load", "1e-4", "--sigma-over-R", "0.01"], 0),
    (["cylinder", "--gamma", "0.5", "--p0", "0.05", "--rho-over-R", "0.05", "--N", "300", "--c", "0.02"], 0),
    (["cylinder", "--gamma", "0.5", "--p0", "0.05", "--rho-over-R", "0.05", "--N", "300", "--load", "1e-3"], 0),
    (["info"], 0),
]

# --- Python: expressions evaluated with adhroll imported, results turned into JSON values -------------
PY_SETUP = """
import numpy as np
import adhroll
from adhroll import si
t = adhroll.Table()
A = [t.asperity(0.01, 0.1), t.asperity(0.1, 0.1), t.asperity(0.0106, 0.1), t.asperity(0.041, 0.1),
     t.asperity(1e-4, 0.01), t.asperity(0.5, 0.002), t.asperity(2.0, 0.1, fallback="exact")]
E = [adhroll.ExactAsperity(0.01, 0.1), adhroll.ExactAsperity(0.041, 0.1), adhroll.ExactAsperity(2.0, 0.1)]
cs = np.array([-0.05, -0.02, -0.017, -0.015, -0.01, -0.005, 0.0, 1e-3, 0.01, 0.1, 1.0, 9.5])
def scal(m): return [m.lam, m.c_r, m.c_l, m.dw, m.pull_off]
def curves(m): return [m.q(cs, branch="approach").tolist(), m.a(cs, branch="approach").tolist(),
                       m.q(cs, branch="withdrawal").tolist(), m.a(cs, branch="withdrawal").tolist()]
def steps(m):
    h = adhroll.Contact(m); out = []
    for x in np.concatenate([np.linspace(-0.03, 0.05, 17), np.linspace(0.05, -0.03, 17)]):
        q, a = h.step(float(x)); out.append([q, a, h.attached])
    return out
cyl = adhroll.Cylinder(A[0], rho_over_R=0.01, N=5000)
cyle = adhroll.Cylinder(E[0], rho_over_R=0.01, N=5000)
cyl6 = adhroll.Cylinder(A[1], rho_over_R=0.01, N=10000)
ccs = np.array([-2e-4, -1e-4, 0.0, 2e-4, 5e-4, 9.27e-4, 1.5e-3])
sph = si.Sphere(radius=1e-6, elastic_modulus=1e9, work_of_adhesion=0.05, cohesive_stress=5e7)
sphx = si.Sphere(radius=1e-6, elastic_modulus=1e9, work_of_adhesion=0.05, cohesive_stress=5e7, source="exact")
pen = np.array([-5e-8, -2e-8, -1e-8, 0.0, 1e-8, 1e-7])
scyl = si.Cylinder(sph, radius=1e-4, N=5000)
"""
PY_CASES = [f"scal(A[{i}])" for i in range(7)] + [f"curves(A[{i}])" for i in range(7)]
PY_CASES += [f"scal(E[{i}])" for i in range(3)] + [f"curves(E[{i}])" for i in range(3)]
PY_CASES += ["steps(A[0])", "steps(E[0])", "steps(A[3])"]
PY_CASES += [
    "cyl.load(ccs).tolist()", "cyle.load(ccs).tolist()", "cyl.moment(ccs).tolist()",
    "cyl6.moment(np.array([1e-4, 1e-3, 2e-3]), sigma_over_R=0.01).tolist()",
    "cyl.solve_load(1.25e-4)", "cyle.solve_load(1.25e-4)", "cyl.solve_load(-1e-6)",
    "cyl.load(ccs, heights='gaussian', sigma_over_R=2e-5).tolist()",
    "cyl.load(ccs, phase_average=True).tolist()",
    "cyl.solve_load(1.25e-4, heights='gaussian', sigma_over_R=1e-5)",
    "cyl.solve_load(1.25e-4, phase_average=True)",
    "[sph.force(pen, branch='approach').tolist(), sph.force(pen, branch='withdrawal').tolist(), "
    "sph.contact_radius(pen, branch='withdrawal').tolist(), sph.jump_in_penetration, sph.jump_out_penetration, "
    "sph.pull_off_force, sph.loss_per_cycle]",
    "[sphx.force(pen, branch='withdrawal').tolist(), sphx.pull_off_force, sphx.loss_per_cycle]",
    "scyl.at_penetration(9.27e-8)", "scyl.at_load(1.0)", "scyl.rolling_resistance(1.0)",
    "scyl.at_penetration(9.27e-8, sigma=1e-6)", "scyl.expected_at_penetration(9.27e-8, sigma=1e-7)",
    "scyl.expected_at_penetration(9.27e-8, sigma=0.0, phase_average=True)", "scyl.warnings(9.27e-8)",
    "scyl.warnings(9.27e-8, sigma=1e-7)", "scyl.phase_range(1.0)",
    "cyl.warnings(9.27e-4)", "cyl.phase_range(1.25e-4)", "cyl.state(9.27e-4, 2e-5, heights='gaussian')", "cyl.state(9.27e-4, phase_average=True)", "cyl.load_gaps(1.25e-4)", "cyl.state(9.27e-4, 0.01)",
]


def canonical(v):
    """JSON-ready value; floats kept exact (json writes repr, which round-trips)."""
    if isinstance(v, dict):
        return {k: canonical(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [canonical(x) for x in v]
    if isinstance(v, bool) or v is None or isinstance(v, (int, str)):
        return v
    f = float(v)
    return f if math.isfinite(f) else repr(f)


def run_cli(cli, args):
    p = subprocess.run([cli] + args, capture_output=True, text=True)
    out = json.loads(p.stdout) if p.returncode == 0 else None
    return {"args": args, "exit": p.returncode, "stdout": out}


def run_python():
    env = {}
    exec(PY_SETUP, env)
    return [{"expr": e, "value": canonical(eval(e, env))} for e in PY_CASES]


def record(ns):
    data = {"cli": [run_cli(ns.cli, a) for a, _ in CLI_CASES], "python": run_python()}
    for (args, code), got in zip(CLI_CASES, data["cli"]):
        if got["exit"] != code:
            sys.exit(f"recorded.py: {' '.join(args)} exited {got['exit']}, expected {code}")
    with open(ns.out, "w") as f:
        json.dump(data, f, indent=0, sort_keys=False)
        f.write("\n")


def differences(want, got, where):
    if type(want) != type(got) and not (isinstance(want, (int, float)) and isinstance(got, (int, float))
                                        and not isinstance(want, bool) and not isinstance(got, bool)):
        return [f"{where}: {want!r} != {got!r}"]
    if isinstance(want, dict):
        if list(want) != list(got):
            return [f"{where}: keys {list(want)} != {list(got)}"]
        return [d for k in want for d in differences(want[k], got[k], f"{where}.{k}")]
    if isinstance(want, list):
        if len(want) != len(got):
            return [f"{where}: length {len(want)} != {len(got)}"]
        return [d for i, (a, b) in enumerate(zip(want, got)) for d in differences(a, b, f"{where}[{i}]")]
    return [] if want == got else [f"{where}: {want!r} != {got!r}"]


def check(ns):
    with open(ns.data) as f:
        data = json.load(f)
    bad = []
    for want in data["cli"]:
        got = run_cli(ns.cli, want["args"])
        bad += differences(want, got, "adhroll " + " ".join(want["args"]))
    if not ns.cli_only:
        for want, got in zip(data["python"], run_python()):
            bad += differences(want["value"], got["value"], want["expr"])
        if len(data["python"]) != len(PY_CASES):
            bad.append(f"{len(data['python'])} recorded Python cases, {len(PY_CASES)} now")
    for line in bad[:40]:
        print(line)
    if bad:
        sys.exit(f"recorded.py: {len(bad)} differences from the recorded outputs")
    print(f"recorded.py: {len(data['cli'])} command lines and {len(data['python'])} Python results identical")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="mode", required=True)
    r = sub.add_parser("record")
    r.add_argument("--cli", required=True)
    r.add_argument("--out", required=True)
    c = sub.add_parser("check")
    c.add_argument("--cli", required=True)
    c.add_argument("--data", required=True)
    c.add_argument("--cli-only", action="store_true", help="skip the Python cases (no module built)")
    ns = ap.parse_args()
    record(ns) if ns.mode == "record" else check(ns)


if __name__ == "__main__":
    main()
