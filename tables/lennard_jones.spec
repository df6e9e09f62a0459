law = lj
mu_min = 0.05
mu_max = 10
mu_nodes_per_decade = 25
delta_max = 65536
octave_degree = 12
verify_tolerance = 1e-08
verify_every = 4
