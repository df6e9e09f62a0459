"""Draws the hysteresis loop of three asperities (lambda = 0.1, 1, 5) with matplotlib and checks the curve
against peer reference values: the Maugis-Dugdale states computed by ContactEngineering/Adhesion's
MaugisDugdale solution (tests/data/maugis_contact_branch_reference.csv, in Maugis units).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/hysteresis_loop.py loop.png

Writes the PNG; exits 1 if any reference state on the stable branch is missed.
"""
import argparse
import csv
import math
import pathlib
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import adhroll  # noqa: E402

REFERENCE = pathlib.Path(__file__).resolve().parents[2] / "tests" / "data" / "maugis_contact_branch_reference.csv"


def read_reference(path):
    """{lambda: [(m, A, P, delta), ...]} sorted by m = b/a (the header's '#' lines give the units)."""
    rows = defaultdict(list)
    with open(path) as f:
        for row in csv.DictReader(line for line in f if not line.startswith("#")):
            rows[float(row["lambda"])].append(tuple(float(row[k]) for k in ("m", "A", "P", "delta")))
    return {lam: sorted(r) for lam, r in rows.items()}


def material_for(lam, domain):
    """(gamma_bar, p0_bar) with Maugis' lambda = 2 p0bar^(2/3) (9/(16 pi gammabar))^(1/3) (docs/model.md §2), i.e.
    gammabar = 9 p0bar^2/(2 pi lambda^3), with the smallest work of adhesion w = gammabar p0bar inside the table's
    domain: the Maugis length D = L^2 is then smallest, so the most reference states fit in c/rho <= 10."""
    g_min, p_min = domain["gamma_bar"][0], domain["p0_bar"][0]
    p0 = 1.01 * max(p_min, math.sqrt(g_min * 2.0 * math.pi * lam ** 3 / 9.0))
    return 9.0 * p0 * p0 / (2.0 * math.pi * lam ** 3), p0


def maugis_scales(asp):
    """L, D, F in rho units (rho = E* = 1): K = 4/3, w = gamma_bar p0_bar, L = (pi w/K)^(1/3), D = L^2, F = pi w."""
    w = asp.gamma_bar * asp.p0_bar
    L = (math.pi * w / (4.0 / 3.0)) ** (1.0 / 3.0)
    return L, L * L, math.pi * w


def split_rows(rows):
    """(stable, not claimed). Along the contact branch delta(m) has a single minimum (the fold) and the small-m
    (Hertz) side is stable: a row whose successor has a smaller delta lies before the minimum, so it is stable.
    The others (past the minimum, and the last row) may lie on the unstable part and are not checked."""
    stable, other = [], []
    for r, nxt in zip(rows, rows[1:] + [None]):
        (stable if nxt is not None and nxt[3] < r[3] else other).append(r)
    return stable, other


def check(asp, rows):
    """Max |error| / tolerance over the stable reference rows within c/rho <= 10, and how many were checked."""
    L, D, F = maugis_scales(asp)
    P_of = lambda d: asp.q(d * D, "withdrawal") / F  # noqa: E731 (Maugis units on the stable branch)
    A_of = lambda d: asp.a(d * D, "withdrawal") / L  # noqa: E731
    worst, n = 0.0, 0
    for m, A, P, delta in rows:
        if delta * D > 10.0:  # beyond the runtime's domain (c/rho <= 10)
            continue
        h = 1e-6 * max(1.0, abs(delta))
        for f, ref in ((P_of, P), (A_of, A)):
            # Tolerance: one unit of the peer's 6th printed decimal (1e-6, as in tests/test_exact.cpp) on the
            # value, and on delta too, which moves the model's value by |df/d delta| 1e-6 (large near the fold);
            # the peer's own solve (1e-12 relative); the table's bound, 1e-7 of max(|value|, 1) in Maugis units.
            slope = abs(f(delta + h) - f(delta)) / h
            tol = 1e-6 * (1.0 + slope) + 1e-12 * abs(ref) + 1e-7 * max(1.0, abs(ref))
            worst = max(worst, abs(f(delta) - ref) / tol)
        n += 1
    return worst, n


def draw(ax, asp, stable, other, lam):
    L, D, F = maugis_scales(asp)
    d_lo, d_hi = asp.c_l / D - 0.6, max(3.0, asp.c_r / D + 2.0)
    c = np.linspace(d_lo * D, d_hi * D, 2000)
    c = np.sort(np.concatenate([c, [np.nextafter(asp.c_r, -1), asp.c_r, asp.c_l, np.nextafter(asp.c_l, -1)]]))
    qr, ql = asp.q(c, "approach") / F, asp.q(c, "withdrawal") / F
    ax.plot(c / D, qr, color="tab:blue", label=r"approach $q^r$")
    ax.plot(c / D, ql, color="tab:red", ls="--", label=r"withdrawal $q^l$")
    ax.fill_between(c / D, qr, ql, where=(c >= asp.c_l) & (c < asp.c_r), color="tab:orange", alpha=0.3,
                    label=r"loss $\Delta w$")
    for rows, style, name in ((stable, "ko", "peer: stable"), (other, "kx", "peer: not claimed")):
        pts = [(r[3], r[2]) for r in rows if d_lo <= r[3] <= d_hi]
        if pts:
            ax.plot(*zip(*pts), style, ms=5, mfc="none" if style == "ko" else None, label=name)
    ax.set_xlim(d_lo, d_hi)
    ax.set_ylim(-2.3, 2.5)  # the pull-off lies between -2 (DMT) and -1.5 (JKR) in these units
    ax.axhline(0, color="gray", lw=0.5)
    ax.set_title(rf"$\lambda$ = {lam:g} ($\bar\gamma$ = {asp.gamma_bar:.3g}, $\bar p_0$ = {asp.p0_bar:.3g})")
    ax.set_xlabel(r"$\delta = c/D$")
    ax.legend(fontsize=7)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("png", help="where to write the figure")
    ap.add_argument("--reference", default=str(REFERENCE), help="the peer CSV (default: %(default)s)")
    args = ap.parse_args()
    ref = read_reference(args.reference)
    table = adhroll.Table()
    fig, axes = plt.subplots(1, len(ref), figsize=(5 * len(ref), 4))
    failed = False
    for ax, (lam, rows) in zip(np.atleast_1d(axes), sorted(ref.items())):
        asp = table.asperity(*material_for(lam, table.domain))
        assert abs(asp.lam - lam) <= 1e-12 * lam, (asp.lam, lam)
        stable, other = split_rows(rows)
        worst, n = check(asp, stable)
        ok = n > 0 and worst <= 1.0
        failed |= not ok
        print(f"lambda = {lam:g}: {n} stable reference states checked, max |error|/tolerance = {worst:.3g}"
              f" {'ok' if ok else 'MISMATCH'}")
        draw(ax, asp, stable, other, lam)
    axes[0].set_ylabel(r"$P = q/F$")
    fig.tight_layout()
    fig.savefig(args.png, dpi=110)
    print(f"wrote {args.png}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
