// The Lennard-Jones table: its spec (`law = lj`), and building and verifying its family from the exact model
// (tables/README.md, "The Lennard-Jones table").
#pragma once
#include <string>

#include "adhroll/detail/lj_family.hpp"
#include "build.hpp"
#include "lj_table_data.hpp"

namespace adhroll::gen {

struct LJSpec {
  // The domain in Tabor's mu; the nodes extend mu_stencil/2 beyond it on each side.
  double mu_min = 0.05, mu_max = 10.0;
  int mu_nodes_per_decade = 23;
  // Every curve reaches c/eps = delta_max (c = 10 rho needs gamma/(p0 rho) >= 10 (9 sqrt3/16)/delta_max).
  double delta_max = 65536;
  int octave_degree = 12;  ///< polynomial degree per panel and function
  /// The generator refuses a table whose spot checks exceed this (normalised, LJ units).
  double verify_tolerance = 1e-8;
  int verify_every = 4;  ///< spot-check the midpoint after every verify_every-th node (and the domain's ends)

  /// The canonical text (what is hashed and stored in the file); its first line is `law = lj`.
  std::string canonical() const;
};

/// True if a spec's text selects the Lennard-Jones law (a `law = lj` line).
bool is_lj_spec(const std::string& text);
/// Parses a `law = lj` spec; throws adhroll::Error naming the line on any unknown key or bad value.
LJSpec parse_lj_spec(const std::string& text, const std::string& origin);

struct LJVerifyReport {
  double max_err = 0;  ///< normalised, over Delta, P and A at the checked parameters
  double worst_mu = 0, worst_sigma = 0;
  double max_scalar_err = 0;  ///< c_r, c_l, dw, pull-off of the bound curve against the exact model's
  double worst_scalar_mu = 0;
  long checks = 0;
  int curves = 0;
};

/// The family and the nodes' scalars, from one exact curve per node (in parallel).
void build_lj_family(const LJSpec& s, int threads, const Progress& progress, detail::lj::Family& family,
                     detail::lj::NodeScalars& nodes);
/// Spot checks: at mu between nodes, the interpolated curve against the exact curve at random parameters of every
/// panel, and the bound analysis's scalars against the exact model's. Throws adhroll::Error above the tolerance.
LJVerifyReport verify_lj_family(const LJSpec& s, const detail::lj::Family& family, int threads,
                                const Progress& progress);
std::string lj_summary(const detail::lj::Family& f, const LJVerifyReport& r);

}  // namespace adhroll::gen
