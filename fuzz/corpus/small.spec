gamma_bar_count = 3
p0_bar_count = 3
lambda_step = 1
octave_degree = 6
verify_tolerance = 1
