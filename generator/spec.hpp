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
  // The lambda family: nodes per decade of lambda in each regime piece (uniform in log lambda).
  double lambda_nodes_per_decade = 130;
  // Curve resolution: nodes of x = (delta - delta_s)^(1/6) per curve.
  int curve_nodes = 700;
  // The c range: from c^l up to c_max_over_rho for every material of the grid.
  double c_max_over_rho = 10.0;
  // Near the fold switch lambda_1 = 0.93795 the fold and contact onset merge and the curve changes its
  // local form on a scale that shrinks to zero at lambda_1 (family.hpp). The family leaves out
  // lambda in [lambda_1/fold_band, lambda_1*fold_band]: a material there binds its own exact curve.
  double fold_band = 1.1;
  // Materials with lambda in [lambda_1/exact_zone_band, lambda_1*exact_zone_band] solve the exact model
  // for states with x = (c/D - c_s/D)^(1/6) < exact_zone_x, next to the fold or onset.
  double exact_zone_band = 1.15;
  double exact_zone_x = 0.4;
  // The generator refuses to write a table whose spot-check error exceeds this (normalized, Maugis units).
  double verify_tolerance = 1e-7;

  /// The canonical text of the spec (what is hashed and stored in the file).
  std::string canonical() const;
};

/// Parses a spec file's text; throws adhroll::Error naming the line on any unknown key or bad value.
Spec parse_spec(const std::string& text, const std::string& origin);

/// XXH3-64 hash of a text, as 16 hex digits.
std::string spec_hash(const std::string& canonical_text);

}  // namespace adhroll::gen
