"""adhroll from Python: a rough sphere in its three motions, its load inverted, and in SI units.

Exits 1 if a check fails: the normal loop opens as the model says (on withdrawal the hanging asperities pull, so
the load is below the approach one), a load comes back from its own root, and the SI sphere's rolling
resistance is the dimensionless one."""
import sys

import numpy as np

import adhroll

asp = adhroll.Table().asperity(0.01, 0.1)          # gamma/(p0 rho), p0/E*
ball = adhroll.RoughSphere(asp, rho_over_R=1e-3, density=1e5)  # rho/R, eta R^2 (asperities per R^2)
print(f"c^r/R = {ball.c_r:.4g}, c^l/R = {ball.c_l:.4g}, largest c/R = {ball.max_c:.4g}")

c = np.linspace(ball.c_l, 1e-3, 7)                  # c/R: any shape, float64 out
rolling = ball.load(c)                              # steady rolling (the default motion)
pressed = ball.load(c, "approach")                  # pressed in from far away
pulled = ball.load(c, "withdrawal", c_max_over_R=1e-3)  # pulled back after pressing to c_max
print("P/(E* R^2) rolling:   ", rolling)
print("P/(E* R^2) approach:  ", pressed)
print("P/(E* R^2) withdrawal:", pulled)
ok = bool(np.all(pulled <= pressed))                # hanging asperities pull: the normal hysteresis loop

s = ball.state(5e-4)                                # {c, P, M, S_r, N, mu_r}, as `adhroll sphere --c` prints
print(f"c/R = 5e-4: P = {s['P']:.4g}, M = {s['M']:.4g}, N = {s['N']:.1f}, mu_r = {s['mu_r']:.4g}")
for root in ball.solve_load(1e-4):                  # every c with P(c) = 1e-4
    print(f"P = 1e-4 at c/R = {root['c']:.6g}, mu_r = {root['mu_r']:.4g}")
    ok &= abs(root["P"] - 1e-4) <= 1e-12            # the root's residual: 4 ulps of c times the slope
for w in ball.warnings(5e-4):                       # each assumption this state stretches ([] if none)
    print("warning:", w)
print("Gaussian heights, sigma/R = 1e-5:", ball.load(5e-4, heights="gaussian", sigma_over_R=1e-5))

# The same sphere in SI units: R = 1 mm, asperity tips of 1 um at 1e11 per m^2.
steel = adhroll.si.RoughSphere(radius=1e-3, tip_radius=1e-6, asperity_density=1e11, elastic_modulus=1e9,
                               work_of_adhesion=1.0, cohesive_stress=1e8)  # w/(p0 rho) = 0.01, p0/E* = 0.1
at = steel.at_load(np.array([0.05, 0.1, 0.2]))      # forces in N: arrays in, arrays out
print("penetration [m]:", at["penetration"], "moment [N m]:", at["moment"], "mu_r:", at["rolling_resistance"])
mu = steel.rolling_resistance(0.1)
(same,) = ball.solve_load(0.1 / (1e9 * 1e-3**2))    # P/(E* R^2) of 0.1 N
ok &= abs(mu - same["mu_r"]) <= 1e-12 * mu          # SI only rescales: the same root, a few roundings apart
print(f"mu_r at 0.1 N: {mu:.4g}")

try:
    ball.state(5e-4, "withdrawal", c_max_over_R=1e-4)  # c_max below c
except ValueError as e:
    print("ValueError:", e)
sys.exit(0 if ok else 1)
