"""adhroll from Python: an asperity, its hysteresis, a rough cylinder, and SI units."""
import numpy as np

import adhroll

table = adhroll.Table()                        # the embedded default table
asp = table.asperity(0.01, 0.1)               # gamma/(p0 rho), p0/E*
print(f"lambda = {asp.lam:.4f}, c^r = {asp.c_r}, c^l = {asp.c_l:.5f}, dw = {asp.dw:.4g}")

c = np.linspace(asp.c_l, 0.05, 6)             # c/rho: any shape, float64 out
print("q^l(c) =", asp.q(c, branch="withdrawal"))
print("a^r(0.02) =", asp.a(0.02))             # a float in, a float out (branch="approach" by default)

contact = adhroll.Contact(asp)                # per-contact hysteresis, starts never touched
for x in (-0.012, -0.005, -0.015, -0.02):
    q, a = contact.step(x)
    print(f"step to c = {x}: q = {q:.4g}, attached = {contact.attached}")

cyl = adhroll.Cylinder(asp, rho_over_R=0.01, N=5000)
for s in cyl.solve_load(1.25e-4):             # every state with P(c) = P, in R units
    print(f"c/R = {s['c']:.5g}: N_r = {s['N_r']}, N_l = {s['N_l']}, M = {s['M']:.4g}")
# Gaussian asperity heights (sigma/R = 1e-4) in the load, the lattice phase, and the model's validity limits.
print("expected P(9e-4) =", cyl.load(9e-4, heights="gaussian", sigma_over_R=1e-4),
      "phase-averaged:", cyl.load(9e-4, phase_average=True))
r = cyl.phase_range(1.25e-4)                  # how much it bobs rolling under that load
print(f"c/R between {r['c_min']:.6g} and {r['c_max']:.6g} over the lattice phase")
for w in cyl.warnings(9e-4):                  # each assumption this state stretches ([] if none)
    print("warning:", w)

tip = adhroll.si.Sphere(radius=1e-6, elastic_modulus=1e9, work_of_adhesion=1.0, cohesive_stress=1e8)
print(f"pull-off {tip.pull_off_force:.4g} N, loss per cycle {tip.loss_per_cycle:.4g} J,",
      f"force at 20 nm {tip.force(2e-8):.4g} N")
roller = adhroll.si.Cylinder(tip, radius=1e-4, N=5000)
print(f"mu_r at 10 kN/m: {roller.rolling_resistance(1e4):.4g}")

try:
    table.asperity(0.01, 2.0)                 # p0/E* outside the table
except adhroll.DomainError as e:               # a ValueError
    print("DomainError:", e)
