gamma_bar_count = 3
p0_bar_count = 3
lambda_nodes_per_decade = 8
curve_nodes = 40
verify_tolerance = 1
