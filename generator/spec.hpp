// The generator's spec: what table to build. A small "key = value" text file; '#' starts a comment.
// Documented in tables/README.md. Every key has a default: the default table's spec.
#pragma once
#include <cstdint>
#include <string>

namespace adhroll::gen {

struct Spec {
  // The user's grid (log-spaced): gamma/(p0 rho) and p0/E*.
  double gamma_bar_min = 1e-5, gamma_bar_max = 1.0;
  int gamma_bar_count = 51;
  double p0_bar_min = 1e-3, p0_bar_max = 1.0;
  int p0_bar_count = 31;
  // The c range: from c^l up to c_max_over_rho for every material of the grid.
  double c_max_over_rho = 10.0;
  // The lambda family (runtime/include/adhroll/detail/family.hpp): nodes uniform in xi = ln s + s,
  // s = |ln(lambda/lambda_1)|, lambda_step apart, from s = lambda_switch_gap on each side of the fold switch
  // lambda_1 = 0.93795 (plus a node at lambda_1 itself), to 4 steps beyond the grid's lambda range.
  double lambda_step = 0.12;
  double lambda_switch_gap = 1e-8;
  // Degree of the polynomial per octave of y = c/D - c_s/D and per function (q and a).
  int octave_degree = 12;
  // The generator refuses to write a table whose spot-check error exceeds this (normalized, Maugis units;
  // below y = 1e-10, this plus the fold floor).
  double verify_tolerance = 1e-9;

  /// The canonical text of the spec (what is hashed and stored in the file).
  std::string canonical() const;
};

/// Parses a spec file's text; throws adhroll::Error naming the line on any unknown key or bad value.
Spec parse_spec(const std::string& text, const std::string& origin);

/// XXH3-64 hash of a text, as 16 hex digits.
std::string spec_hash(const std::string& canonical_text);

}  // namespace adhroll::gen
