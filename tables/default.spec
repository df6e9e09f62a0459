# The spec of tables/default.h5: adhroll-generate's built-in default (tables/README.md documents
# every key). Regenerate: build/release/adhroll-generate --spec tables/default.spec --out tables/default.h5
gamma_bar_min = 1e-05
gamma_bar_max = 1
gamma_bar_count = 51
p0_bar_min = 0.001
p0_bar_max = 1
p0_bar_count = 31
lambda_nodes_per_decade = 130
curve_nodes = 700
c_max_over_rho = 10
fold_band = 1.1
exact_zone_band = 1.15
exact_zone_x = 0.4
verify_tolerance = 1e-07
