# The spec of tables/default.h5: adhroll-generate's built-in default (tables/README.md documents every
# key). Regenerate: build/release/adhroll-generate --spec tables/default.spec --out tables/default.h5
gamma_bar_min = 1e-05
gamma_bar_max = 1
gamma_bar_count = 51
p0_bar_min = 0.001
p0_bar_max = 1
p0_bar_count = 31
c_max_over_rho = 10
lambda_step = 0.12
lambda_switch_gap = 1e-08
octave_degree = 12
verify_tolerance = 1e-09
