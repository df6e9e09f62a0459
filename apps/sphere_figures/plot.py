#!/usr/bin/python3
"""Draws the rough sphere's figures (docs/model.md §12-§13) from the CSV that adhroll-sphere-figures writes.

Usage: /usr/bin/python3 apps/sphere_figures/plot.py DIR   (reads DIR/sphere_*.csv, writes DIR/sphere_*.png)
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def mu_r(d):
    data = rows(f"{d}/sphere_mu_r.csv")
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, body, xlabel in ((axes[0], "sphere", r"$P/(E^*R^2)$"),
                             (axes[1], "cylinder", r"$P/(E^*R\,l)$ per unit length")):
        for heights, style, label in (("single", "-", "one level"), ("gaussian", "--", r"Gaussian, $\sigma/R = 2\cdot10^{-5}$")):
            pts = [(float(r["load"]), float(r["mu_r"])) for r in data if r["body"] == body and r["heights"] == heights]
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], style, label=label)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(r"$\mu_r = M/(PR)$")
        ax.set_title(f"rough {body}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle(r"Rolling resistance against load: $\bar\gamma = 0.01$, $\bar p_0 = 0.1$, $\rho/R = 0.01$, "
                 r"the same areal density ($N = 5000$, $\eta R^2 = (N/2\pi)^2$)", fontsize=9)
    fig.tight_layout()
    fig.savefig(f"{d}/sphere_mu_r.png", dpi=130)


def loop(d):
    data = rows(f"{d}/sphere_loop.csv")
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for motion, cm, style in (("approach", "", "k-"), ("rolling", "", "r-"), ("withdrawal", "0.001", "b-"),
                              ("withdrawal", "0.0005", "b--"), ("withdrawal", "0.0002", "b:")):
        pts = [(float(r["c_over_R"]), float(r["P_over_EstarR2"])) for r in data
               if r["motion"] == motion and r["c_max_over_R"] == cm]
        label = motion if not cm else f"withdrawal from $c_{{max}}/R = {float(cm):g}$"
        ax.plot([p[0] for p in pts], [p[1] for p in pts], style, label=label)
    ax.axhline(0, color="grey", lw=0.5)
    ax.set_xlabel(r"$c/R$")
    ax.set_ylabel(r"$P/(E^*R^2)$")
    ax.set_ylim(-1.2e-4, 3e-4)
    ax.set_title(r"A rough sphere's normal hysteresis loop ($\bar\gamma = 0.01$, $\bar p_0 = 0.1$, "
                 r"$\rho/R = 0.01$, $\eta R^2 = 10^5$)", fontsize=9)
    ax.legend(fontsize=8)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(f"{d}/sphere_loop.png", dpi=130)


def tracking(d):
    steady = rows(f"{d}/sphere_tracking.csv")
    path = rows(f"{d}/sphere_tracking_path.csv")
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    c = [float(r["c_over_R"]) for r in steady]
    for ax, q, label in ((axes[0][0], "P", r"$P/(E^*R^2)$"), (axes[1][0], "M", r"$M/(E^*R^3)$")):
        ax.plot(c, [float(r[f"{q}_continuum"]) for r in steady], "k-", label="continuum")
        ax.errorbar(c, [float(r[f"{q}_tracked"]) for r in steady], yerr=[4 * float(r[f"{q}_se"]) for r in steady],
                    fmt="o", ms=3, capsize=2, label="tracked asperities (±4 s.e., 8 seeds)")
        ax.set_xlabel(r"$c/R$")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    axes[0][0].set_title("steady rolling", fontsize=9)
    s = [float(r["step"]) for r in path]
    for ax, q, label in ((axes[0][1], "P", r"$P/(E^*R^2)$"), (axes[1][1], "M", r"$M/(E^*R^3)$")):
        ax.plot(s, [float(r[f"{q}_tracked"]) for r in path], "o", ms=1.5, label="tracked asperities (256 seeds)")
        ax.plot(s, [float(r[f"{q}_reduced"]) for r in path], "r-", lw=1, label="reduced contact state")
        ax.set_xlabel("step (press 0-100, pull back 100-200, roll, pull off rolling)")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    axes[0][1].set_title(r"combined path: press to $10^{-3}R$, pull back to $2\cdot10^{-4}R$, roll, pull off "
                         r"rolling", fontsize=9)
    fig.tight_layout()
    fig.savefig(f"{d}/sphere_tracking.png", dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    mu_r(sys.argv[1])
    loop(sys.argv[1])
    tracking(sys.argv[1])
