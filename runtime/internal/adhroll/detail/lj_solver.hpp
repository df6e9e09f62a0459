// The self-consistent Lennard-Jones asperity: the discretised integral equation and its Newton solver
// (internal; docs/model.md §15). Everything here is in LJ units (lennard_jones.hpp): radii x = r/sqrt(rho eps),
// gaps H = h/eps, approach Delta = c/eps, pressure P = p/(w/eps), force Q = q/(pi w rho).
//
// The equation. With m = mu^(3/2), the gap is
//   H(x) = 1 - Delta + x^2/2 + m (4/pi) integral_0^inf P(H(s)) K(k) s/(x + s) ds,   k = 2 sqrt(x s)/(x + s),
// (the Boussinesq ring kernel, K the complete elliptic integral of the first kind) with the Derjaguin 3-9 law
// P(H) = (8/3)(H^-9 - H^-3), and Q = 2 integral_0^inf P x dx.
//
// The discretisation (Nystrom with product integration). The radius is cut into panels, each with the Gauss-
// Legendre nodes of a fixed order; P is interpolated on each panel by its Lagrange polynomial, and the ring
// kernel is integrated against each basis polynomial exactly up to quadrature error (graded Gauss-Legendre
// around its logarithmic singularity), so the kernel is exact for every polynomial pressure of the panel's
// degree, ring-wise constant pressure included. Panels are graded geometrically away from the edge of the
// attraction zone (the radius where H = kEdgeGap), down to a finest panel well below the zone's width, and
// reach 100 times the attraction scale; beyond, an analytic tail (the rigid gap x^2/2 with the point-force
// displacement) adds its force and its nearly uniform displacement.
//
// The mesh moves with the edge. A mesh is a design (panel boundaries in xi = x/L, the weights W at L = 1) and a
// scale L: the kernel is homogeneous of degree 1, so W(L) = L W(1) and one design serves a range of L. Past the
// centre, L is the edge radius itself, so the nodes move with the zone and the tangent is taken at fixed xi.
//
// The curve parameter sigma. Along the whole curve sigma rises: sigma = -2 (H0 - kEdgeGap) while the centre gap
// H0 exceeds kEdgeGap, and sigma = r_e^2 (r_e: the radius where H = kEdgeGap) once it does not. Both are 0 at
// the switch, where the tracing stops and restarts.
#pragma once
#include <Eigen/Dense>

#include <memory>
#include <mutex>
#include <vector>

namespace adhroll::detail::lj {

/// The gap that marks the edge of the attraction zone, where the mesh is finest (between the traction's sign
/// change at H = 1 and the zone's outer part).
constexpr double kEdgeGap = 1.5;

/// The Derjaguin 3-9 law and its derivative (positive pushes apart).
inline double pressure(double H) noexcept {
  const double i3 = 1.0 / (H * H * H);
  return (8.0 / 3.0) * (i3 * i3 * i3 - i3);
}
inline double pressure_slope(double H) noexcept {
  const double i = 1.0 / H, i2 = i * i, i4 = i2 * i2;
  return (8.0 / 3.0) * (-9.0 * i4 * i4 * i2 + 3.0 * i4);
}

/// The numerical parameters (LennardJonesNumerics in lennard_jones.hpp, validated there).
struct Numerics {
  int order = 16;          ///< Gauss-Legendre nodes per panel
  double edge_cell = 0.1;  ///< finest panel, in units of min(1, 1/m)
  double grading = 1.5;    ///< size ratio of neighbouring panels near the edge
  double reach = 100;      ///< the mesh's outer radius, in units of max(1, attraction scale)
  double max_step = 0.15;  ///< largest continuation step (asinh metric)
  double near_field = 8;   ///< radius (LJ units) up to which panels grow by `grading`, doubling beyond
};

/// A panel layout in xi with its nodes, weights and kernel matrix at unit scale.
struct Design {
  int order = 0;
  std::vector<double> bounds;  ///< panel boundaries, from 0
  std::vector<double> xi, w;   ///< nodes and quadrature weights
  Eigen::MatrixXd W;           ///< W(i, j): displacement at node i of the basis polynomial of node j
  int panels() const noexcept { return static_cast<int>(bounds.size()) - 1; }
  int size() const noexcept { return static_cast<int>(xi.size()); }
  double xi_out() const noexcept { return bounds.back(); }
  /// Lagrange basis of panel p at xi (values and d/dxi), for the order's nodes.
  void basis(int p, double xi, double* l, double* dl) const;
  int panel_of(double xi) const noexcept;
};

/// The shared design for a layout key (built once, shared while in use; thread-safe).
/// kind 0: uniform panels on [0, 1] then graded; kind k > 0: an edge at xi = 1 with finest panel 2^-k.
std::shared_ptr<const Design> design(const Numerics& n, int kind, int exp_near, int exp_out);

/// A mesh: a design and how its scale follows sigma.
struct Mesh {
  std::shared_ptr<const Design> d;
  int kind = 0;     ///< 0: centre design, L = L0 (grows with sqrt(H0) far away); k > 0: L = sqrt(sigma)
  double L0 = 0;    ///< the centre design's base scale
  double big = 20;  ///< H0 above which the centre design's scale grows like sqrt(H0)
  double L(double sigma) const noexcept;
  double dL(double sigma) const noexcept;
};

/// One solution of the discrete equation.
struct State {
  Mesh mesh;
  std::vector<double> H;  ///< gaps at the nodes
  double Delta = 0, sigma = 0;
  double Q = 0, H0 = 0, A = 0;  ///< force, centre gap, radius of the traction's sign change (0 if none)
  // The tangent along the curve at fixed xi, per unit length in the (asinh Delta, asinh sigma) metric.
  std::vector<double> tH;
  double tD = 0, ts = 0;
  double dDelta_dsigma() const noexcept;  ///< slope of the curve (its sign marks the stable parts)
  double dQ_dsigma() const noexcept;
  double dQ_dtau = 0;  ///< dQ along the tangent
};

/// The solver for one mu.
class Solver {
 public:
  Solver(double mu, const Numerics& n);
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;
  double mu() const noexcept { return mu_; }
  double m() const noexcept { return m_; }
  double edge_cell() const noexcept { return lt_; }
  const Numerics& numerics() const noexcept { return n_; }

  /// The mesh for a state at sigma.
  Mesh mesh_for(double sigma) const;
  /// The far-field start at the centre gap G: the rigid gap as first guess, solved at fixed sigma.
  State start(double G) const;
  /// Newton at fixed sigma (a state predicted near it), with the tangent along rising sigma if asked. Returns
  /// false if it does not converge.
  bool solve_sigma(State& s, double sigma, bool with_tangent = true) const;
  /// A factorised Jacobian kept between nearby solves (the chord method of solve_sigma_chord).
  struct Factor {
    std::shared_ptr<const Design> d;
    Eigen::PartialPivLU<Eigen::MatrixXd> lu;
    bool valid = false;
  };
  /// Fixed-sigma solve by chord iterations on a kept factorisation (refactorised when the design changes or the
  /// iterations slow down), for the many nearby solves of tabulation; the same converged state as solve_sigma.
  bool solve_sigma_chord(State& s, double sigma, Factor& f) const;
  /// The same at a fixed centre gap H0 (sigma and Delta free), for sigma >= 0 (H0 <= kEdgeGap).
  bool solve_gap_chord(State& s, double H0, Factor& f) const;
  /// Newton at fixed Delta, sigma free.
  bool solve_delta(State& s, double Delta) const;
  /// One pseudo-arc-length step of length h from s (with its tangent); on success the new state has its tangent
  /// oriented along s's. `iterations` is set to the Newton count.
  bool step(const State& s, double h, State& out, int& iterations) const;
  /// The state predicted at arc length h from s, on the mesh for its sigma.
  State predict(const State& s, double h) const;
  /// The state predicted at sigma from s (along the tangent), on the mesh for sigma.
  State predict_sigma(const State& s, double sigma) const;
  /// Computes s's tangent, oriented like (tD, ts).
  void tangent(State& s, double tD, double ts) const;

  static double hat(double v) noexcept;
  static double dhat(double v) noexcept;
  static double unhat(double h) noexcept;

 private:
  enum class Row { arc, sigma, delta, gap };
  struct Target {
    Row row;
    double value;   // sigma, Delta or H0 for Row::sigma / Row::delta / Row::gap
    double hD, hS;  // predicted point (asinh units) for Row::arc
    double tD, ts;  // direction for Row::arc
  };
  void assemble(const State& s, const Target& t, Eigen::MatrixXd& J, Eigen::VectorXd& F) const;
  bool newton(State& s, const Target& t, int max_iterations, int* iterations,
              Eigen::PartialPivLU<Eigen::MatrixXd>* last = nullptr) const;
  bool chord(State& s, const Target& t, Factor& f) const;
  void tangent_from(State& s, const Eigen::PartialPivLU<Eigen::MatrixXd>& lu) const;
  void outputs(State& s) const;
  double tail_shift(const Mesh& me, double L) const noexcept;
  std::shared_ptr<const Design> keep(std::shared_ptr<const Design> d) const;
  double mu_, m_, lt_;
  Numerics n_;
  // Every design this solver has used, kept for its lifetime: solves between traced states reuse them (a design is
  // costly to build; the shared cache holds a design only while someone uses it).
  mutable std::mutex keep_mutex_;
  mutable std::vector<std::shared_ptr<const Design>> kept_;
};

}  // namespace adhroll::detail::lj
