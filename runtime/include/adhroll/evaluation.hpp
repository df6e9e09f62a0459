// adhroll::Evaluation: how a rough body's state is evaluated (docs/model.md §7-§8): the asperity heights
// (one level, or independent Gaussian heights of r.m.s. sigma), the lattice phase, and averaging over it.
//
// It is the one value every surface fills from its own syntax (the command line's --heights,
// --sigma-over-R, --paper-gaussian, --phase and --phase-average; the C API's arguments; Python's keywords)
// and that every cylinder call takes: state, load, moment, solve_load, profile and warnings. validate()
// holds the rules and their messages, once.
#pragma once

namespace adhroll {

/// How the asperity heights enter the load, the areas and the counts.
enum class Heights {
  single,   ///< every asperity at one level (the paper's P, S and N)
  gaussian  ///< independent Gaussian heights of r.m.s. sigma: P, S_r, S_n, N_r, N_l are expectations
};

/// How N1 (asperities whose largest penetration per turn exceeds c^r) follows from Gaussian heights.
enum class GaussianN1 {
  shifted_by_c_r,  ///< N1 = N Phi((c - c^r)/sigma): an asperity raised by t reaches c + t (docs/model.md §7)
  paper            ///< N1 = N Phi(c/sigma): the paper's (4.4), which drops c^r
};

struct Evaluation {
  Heights heights = Heights::single;
  /// r.m.s. of the asperity heights over R: finite and >= 0. Heights::gaussian needs sigma > 0. With
  /// Heights::single, sigma > 0 makes the moment alone Gaussian (GM2007 (4.4): the paper's mixed model);
  /// sigma = 0 is the single-level moment.
  double sigma_over_R = 0;
  /// The moment's N1 under Gaussian heights (needs sigma > 0 to mean anything; refused otherwise).
  GaussianN1 n1 = GaussianN1::shifted_by_c_r;
  /// Lattice phase phi in [0, 1): the asperities sit at angles (i + phi) 2 pi/N from the bottom, i integer.
  /// 0 is the paper's lattice, with one asperity exactly at the centre (docs/model.md §8).
  double phase = 0;
  /// Average P, S_r, S_n, N_r and N_l over the lattice phase (the continuum integral over the contact arc);
  /// not with a phase other than 0, which it would ignore.
  bool phase_average = false;

  /// True for one level at one phase: the counts are whole numbers.
  bool single_level() const noexcept { return heights == Heights::single && !phase_average; }
  /// True when the moment uses Gaussian heights.
  bool gaussian_moment() const noexcept { return sigma_over_R > 0.0; }
};

/// Throws adhroll::Error (bad_argument) naming the value and the valid range unless sigma/R is finite and
/// >= 0, Gaussian heights have sigma/R > 0, the paper's N1 has sigma/R > 0, 0 <= phase < 1, and the phase
/// average comes with phase 0.
void validate(const Evaluation& e);

const char* to_string(Heights h) noexcept;  ///< "single" or "gaussian"

}  // namespace adhroll
