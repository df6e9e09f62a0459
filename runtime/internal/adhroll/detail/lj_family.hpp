// The tabulated Lennard-Jones family in mu and its binding to one material (internal; tables/README.md, "The
// Lennard-Jones table", and docs/model.md §15). Shared by the generator (which fills and verifies it) and the
// runtime (which loads, binds and evaluates it).
//
// What is stored. Each curve is stored in three pieces, each against a coordinate that rises or falls
// monotonically along it (so the curve is smooth through every turning point) and in which the curve is smooth in
// mu at a fixed value of the coordinate:
//   N: centre gap H0 above 1.5 eps (sigma < 0, detail/lj_solver.hpp), against u = -sigma = 2 (H0 - 1.5);
//   T: H0 from 1.5 to 1 (the traction still tensile everywhere), against u = H0 - 1 (in mu the curve is far
//      smoother at fixed H0 here than at fixed sigma, whose features move like mu^-3 next to sigma = 0);
//   C: H0 below 1 (sigma >= sigma_a, where the traction's sign change appears), against v = sigma - sigma_a, with
//      sigma_a(mu) stored per node.
// Each piece is cut into panels (graded towards the piece start, octaves far out), and each panel holds, per
// node mu_j and function (Delta = c/eps, P = q/(pi w rho), A^2 = (a/sqrt(rho eps))^2), the monomial coefficients
// in tau in [-1, 1] of the polynomial through its values at the Chebyshev points. A material's curve is the
// Lagrange interpolation in ln mu of its stencil's nodes (uniform in ln mu), coefficient by coefficient.
//
// A bound material. Binding interpolates the curve, finds its turning points (roots of d Delta/d tau), the
// approach and withdrawal paths, the loss (the closed integral of P d Delta, exact on the polynomials) and the
// pull-off, and tabulates each piece of each path in c as cells like the Maugis-Dugdale table's (graded octaves
// of the distance from the piece's singular end, degree-5 polynomials for q and a), so that a query is a few
// comparisons and one cell.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "adhroll/detail/family.hpp"

namespace adhroll::detail::lj {

constexpr int kPieces = 3;          ///< N, T, C
constexpr int kTableFunctions = 3;  ///< Delta, P, A^2
constexpr int kMuStencil = 10;      ///< Lagrange points in ln mu

/// The panel boundaries of the three pieces (in their coordinates u, u and v), from 0, ascending.
struct Layout {
  std::array<std::vector<double>, kPieces> bounds;
  std::size_t panels(int piece) const noexcept { return bounds[static_cast<std::size_t>(piece)].size() - 1; }
  std::size_t panels() const noexcept { return panels(0) + panels(1) + panels(2); }
  std::size_t offset(int piece) const noexcept {
    std::size_t o = 0;
    for (int p = 0; p < piece; ++p) o += panels(p);
    return o;
  }
};
/// The default layout: N to u = 2^11 (beyond the tail's cut), T from 1/2 graded to 2^-21, C graded to 2^-8 and out
/// to 2^v_octaves.
Layout default_layout(int v_octaves);

/// The piece coordinate (u, u or v) at tau in [-1, 1] of a piece's panel.
double coordinate_of(const Layout& l, int piece, std::size_t panel, double tau) noexcept;

struct Family {
  double log_mu_lo = 0, log_mu_step = 0;  ///< node j at mu = exp(log_mu_lo + j log_mu_step)
  std::vector<double> mu;                 ///< the nodes
  double mu_min = 0, mu_max = 0;          ///< the domain (a centred stencil inside it)
  double delta_max = 0;                   ///< c/eps up to which every curve is stored
  double delta_cut = 0;                   ///< c/eps below which the tail is cut
  int degree = 12;
  Layout layout;
  std::vector<double> sigma_a;  ///< [n_mu]
  /// [n_mu][n_panels][kTableFunctions][degree + 1], panels in piece order N, T, C.
  std::vector<double> coeffs;
  std::size_t stride() const noexcept { return static_cast<std::size_t>(kTableFunctions * (degree + 1)); }
  const double* at(std::size_t node, std::size_t panel) const noexcept {
    return coeffs.data() + (node * layout.panels() + panel) * stride();
  }
  double* at(std::size_t node, std::size_t panel) noexcept {
    return coeffs.data() + (node * layout.panels() + panel) * stride();
  }
};

/// The stencil of mu: first node and weights (Lagrange in ln mu, shifted inwards at the ends).
struct MuStencil {
  std::size_t first = 0;
  std::array<double, kMuStencil> weight{};
};
MuStencil mu_stencil(const Family& f, double mu) noexcept;

/// One material's curve: the stencil's weighted sum of the panel polynomials. It is parametrised by the curve
/// coordinate kappa in [0, panels()], rising along the curve: ordered panel i = floor(kappa) runs through N's panels
/// from its last (far away) to its first, then T's likewise (u = H0 - 1 falls), then C's from its first, each
/// crossed at unit speed.
struct Curve {
  double mu = 0;  ///< the material's Tabor mu (for messages)
  int degree = 0;
  double sigma_a = 0;
  const Layout* layout = nullptr;
  std::vector<double> coeffs;  ///< [n_panels][kTableFunctions][degree + 1], stored (not ordered) panel order
  std::size_t panels() const noexcept { return layout->panels(); }
  /// Delta, P and A^2 at kappa, and their kappa-derivatives if d is given.
  void eval(double kappa, double* v, double* d = nullptr) const noexcept;
  /// kappa where the T piece starts (H0 = 1.5) and where C starts (H0 = 1, sigma = sigma_a).
  double kappa_T() const noexcept { return static_cast<double>(layout->panels(0)); }
  double kappa_C() const noexcept { return static_cast<double>(layout->panels(0) + layout->panels(1)); }
};
Curve interpolate(const Family& f, double mu);

/// A point on a material's curve.
struct CurvePoint {
  double kappa = 0;
  double delta = 0, P = 0, A = 0;  ///< A = sqrt(max(A^2, 0)) (0 before sigma_a)
};
CurvePoint point_at(const Curve& c, double kappa) noexcept;

/// A monotone piece of a displacement-controlled path: the curve from lo to hi (kappa rising, delta rising).
struct PathPiece {
  CurvePoint lo, hi;
  bool singular_lo = false, singular_hi = false;  ///< a turning point or the traction's onset at that end
};
/// The analysis of one material's curve, in LJ units.
struct Analysis {
  std::vector<CurvePoint> turning_points;
  /// The approach and withdrawal paths as pieces ascending in delta, from the curve's start to its end.
  std::vector<PathPiece> approach, withdrawal;
  std::vector<std::pair<CurvePoint, CurvePoint>> jumps;  ///< approach jumps, then withdrawal jumps
  std::optional<double> delta_r, delta_l;
  std::optional<CurvePoint> jump_in, jump_out;
  double dw = 0;  ///< pi w rho eps: the closed integral of P d delta along the paths
  CurvePoint pull_off;
};
/// Throws adhroll::Error(internal) if a path cannot be followed (a jump with nowhere to land).
Analysis analyse(const Curve& c);

/// The curve coordinate in [lo, hi] of a path piece where delta is reached (bracketed Newton on the polynomials).
double solve_piece(const Curve& c, const PathPiece& p, double delta);

}  // namespace adhroll::detail::lj
