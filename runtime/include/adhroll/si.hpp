// adhroll::si: the asperity and the rough cylinder in SI units (metres, newtons, pascals, joules).
//
// A Sphere is one Maugis-Dugdale asperity described the way ContactEngineering/Adhesion's MaugisDugdale
// describes it: radius rho [m], contact modulus E* (elastic_modulus) [Pa], work of adhesion w [J/m^2] and
// cohesive stress p0 [Pa]. The model's parameters follow (docs/model.md §2):
//   gamma/(p0 rho) = w / (p0 rho),   p0/E* = p0 / E*,
// and its rho-unit results scale back as
//   penetration c = (c/rho) rho,  force = (q/(E* rho^2)) E* rho^2,  radius a = (a/rho) rho,
//   energy = (dw/(E* rho^3)) E* rho^3.
// Signs as everywhere in adhroll: penetration > 0 is pressed in, force > 0 is compressive.
//
// A RoughSphere is the rough sphere of docs/model.md §12 in SI units: radius R [m] carrying these asperities
// (their tip radius rho is the Sphere's radius) at eta asperities per m^2, in steady rolling. Its scales are
//   c = (c/R) R,  force P = (P/(E* R^2)) E* R^2,  moment M = (M/(E* R^3)) E* R^3,  area S_r = (S_r/R^2) R^2,
// with the model's rho/R = rho/R and density ETA = eta R^2.
//
// A Cylinder is the rough cylinder of docs/model.md §6-§7 in SI units: radius R [m] with N of these
// asperities around each cross-section. One "ring" is one row of N asperities, which covers a length
// l = 2 pi R/N of the cylinder; "per length" values are the ring's divided by l. Its scales are
//   c = (c/R) R,  load per ring P = (P/(E* R^2)) E* R^2,  moment per ring M = (M/(E* R^3)) E* R^3,
//   area per ring S = (S/R^2) R^2.
//
// The model's source (adhroll::ModelSource): by default the embedded table, with the exact model outside the
// table's domain (ModelSource::table_or_exact: root solves instead of lookups there);
// ModelSource::table refuses materials outside the table, ModelSource::exact always solves the exact model.
// How a cylinder's state is evaluated is si::Evaluation, adhroll::Evaluation with the heights' r.m.s. in
// metres; the cylinder's lattice phase is its own, given at construction. Every object is immutable and
// thread-safe; every input is validated and an adhroll::Error names the SI value and, for the model's
// parameters, the derived dimensionless one.
#pragma once
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "adhroll/contact.hpp"
#include "adhroll/cylinder.hpp"
#include "adhroll/evaluation.hpp"
#include "adhroll/model.hpp"
#include "adhroll/sphere.hpp"
#include "adhroll/table.hpp"

namespace adhroll::si {

/// One state of a Sphere, SI units.
struct SphereState {
  double penetration = 0;     ///< m
  double force = 0;           ///< N, > 0 compressive
  double contact_radius = 0;  ///< m (0 when not in contact)
};

class Sphere {
 public:
  /// Binds the asperity on the embedded default table (or the exact model, per `source`).
  /// Throws adhroll::Error naming the value unless every argument is finite and > 0, and if the derived
  /// gamma/(p0 rho), p0/E* are refused by the model (or, with ModelSource::table, lie outside the table).
  Sphere(double radius, double elastic_modulus, double work_of_adhesion, double cohesive_stress,
         ModelSource source = ModelSource::table_or_exact);
  /// The same on a given table (ignored with ModelSource::exact).
  Sphere(const AsperityTable& table, double radius, double elastic_modulus, double work_of_adhesion,
         double cohesive_stress, ModelSource source = ModelSource::table_or_exact);
  /// Under either adhesion law (AsperityModel::bind(law, ...)): maugis_dugdale is the first constructor's model.
  Sphere(AdhesionLaw law, double radius, double elastic_modulus, double work_of_adhesion, double cohesive_stress,
         ModelSource source = ModelSource::table_or_exact);

  AdhesionLaw law() const noexcept;

  double radius() const noexcept { return rho_; }             ///< m
  double elastic_modulus() const noexcept { return Estar_; }  ///< E*, Pa
  double work_of_adhesion() const noexcept { return w_; }     ///< J/m^2
  double cohesive_stress() const noexcept { return p0_; }     ///< Pa
  double gamma_over_p0rho() const noexcept;                   ///< w/(p0 rho)
  double p0_over_Estar() const noexcept;                      ///< p0/E*
  double lambda() const noexcept;                             ///< Maugis' parameter
  /// True when the states come from root solves (ModelSource::exact, or outside the table with table_or_exact).
  bool evaluates_exactly() const noexcept;

  double jump_in_penetration() const noexcept;   ///< c^r, m (< 0: the gap closes before contact)
  double jump_out_penetration() const noexcept;  ///< c^l, m
  double pull_off_force() const noexcept;        ///< the most tensile force on the curve, N (< 0)
  double loss_per_cycle() const noexcept;        ///< energy lost per approach-withdrawal cycle, J (> 0)

  /// Force [N] at a penetration [m] on the approach or withdrawal branch (0 where nothing interacts).
  /// Throws adhroll::Error naming the penetration unless it is finite and at most max_penetration().
  double force(double penetration, Branch d = Branch::approach) const;
  /// Contact radius [m] at a penetration [m] on one branch.
  double contact_radius(double penetration, Branch d = Branch::approach) const;
  SphereState state(double penetration, Branch d = Branch::approach) const;
  /// n states on one branch; force or contact_radius may be null. Validates every penetration first and
  /// throws before writing anything.
  void evaluate(Branch d, const double* penetration, std::size_t n, double* force, double* contact_radius) const;
  /// Advances the per-contact history (adhroll/contact.hpp) to `penetration` and returns the state there.
  SphereState step(ContactHistory& h, double penetration) const;
  double max_penetration() const noexcept;  ///< m (10 rho)

  /// The contact-branch state with this contact radius [m] (finite, >= 0), stable or not: Maugis' curve by its
  /// contact radius (ExactAsperity::at_contact_radius), from the exact model whatever the source, with no
  /// limit on the penetration. Throws adhroll::Error naming the contact radius.
  SphereState at_contact_radius(double contact_radius) const;
  /// n of them; penetration or force may be null. Validates every contact radius first and throws before
  /// writing anything.
  void at_contact_radius(const double* contact_radius, std::size_t n, double* penetration, double* force) const;

  /// The bound model in rho units.
  const AsperityModel& model() const noexcept { return *model_; }

 private:
  double force_scale() const noexcept { return Estar_ * rho_ * rho_; }  ///< E* rho^2, N: one rounding order
  std::shared_ptr<const AsperityModel> model_;
  double rho_, Estar_, w_, p0_;
};

/// Maugis' parameter of a sphere of radius rho [m], contact modulus E* [Pa], work of adhesion w [J/m^2] and
/// cohesive stress p0 [Pa]: lambda = 2 p0 (9 rho/(16 pi w E*^2))^(1/3) (docs/model.md §2), the lambda of the
/// sphere's gamma/(p0 rho) and p0/E*. Throws adhroll::Error naming the value unless each is finite and > 0.
double maugis_parameter(double radius, double elastic_modulus, double work_of_adhesion, double cohesive_stress);
/// Its inverse in p0: the cohesive stress [Pa] that gives Maugis' parameter lambda (> 0),
/// p0 = (lambda/2) (16 pi w E*^2/(9 rho))^(1/3). Throws adhroll::Error naming the value unless each is finite
/// and > 0 (and the result a finite, normal double).
double cohesive_stress(double maugis_parameter, double radius, double elastic_modulus, double work_of_adhesion);

/// A rough cylinder's state at one penetration, SI units ("ring": one row of N asperities, length 2 pi R/N).
/// The counts are whole numbers for single-level heights at one phase, expectations or averages otherwise.
struct CylinderState {
  double penetration = 0;            ///< c of the central asperity (the heights' mean level), m
  double load_per_ring = 0;          ///< P, N
  double load_per_length = 0;        ///< P/l, N/m
  double moment_per_ring = 0;        ///< M, N m
  double moment_per_length = 0;      ///< M/l, N m/m
  double N_r = 0, N_l = 0;           ///< interacting neighbours, approaching and leaving
  double real_area_per_ring = 0;     ///< S_r, m^2
  double nominal_area_per_ring = 0;  ///< S_n, m^2
};

/// Deprecated name of CylinderState, kept for one version.
using ExpectedCylinderState [[deprecated("use adhroll::si::CylinderState")]] = CylinderState;

/// How a cylinder's state is evaluated (adhroll::Evaluation, docs/model.md §7-§8), with the heights' r.m.s. in
/// metres. The lattice phase is the cylinder's own.
struct Evaluation {
  Heights heights = Heights::single;
  double sigma = 0;  ///< r.m.s. of the asperity heights, m (>= 0; with Heights::single only the moment uses it)
  GaussianN1 n1 = GaussianN1::shifted_by_c_r;
  bool phase_average = false;  ///< average over the lattice phase (a cylinder at phase 0 only)
};

/// How much a cylinder rolling steadily under a load bobs (docs/model.md §8): the lowest and the highest
/// penetration that carries the load over every phase of the asperity lattice.
struct PhaseRange {
  double load_per_length = 0;                       ///< N/m
  bool reached = false;                             ///< some phase carries the load; the rest is meaningful only then
  double penetration_min = 0, penetration_max = 0;  ///< m
  double phase_at_min = 0, phase_at_max = 0;        ///< lattice phases in [0, 1) where they occur
};

class Cylinder {
 public:
  /// N copies of `asperity` around each cross-section of a cylinder of radius R [m], with the lattice at
  /// phase 0 <= phase < 1: the asperities sit at angles (i + phase) 2 pi/N from the bottom (0: one asperity
  /// at the bottom, as the paper has it). Throws adhroll::Error naming the value unless R is finite and
  /// > asperity.radius() (rho/R in (0, 1)), 1 <= N <= 1e7 and the phase is in [0, 1).
  Cylinder(const Sphere& asperity, double radius, long long N, double phase = 0.0);

  const Sphere& asperity() const noexcept { return sphere_; }
  double radius() const noexcept { return R_; }     ///< R, m
  long long asperities_per_ring() const noexcept;   ///< N
  double ring_length() const noexcept;              ///< l = 2 pi R/N, m
  double max_penetration() const noexcept;          ///< largest supported c, m
  double phase() const noexcept { return phase_; }  ///< the lattice phase, [0, 1)

  /// Load, counts, areas and moment at penetration c [m]. Throws adhroll::Error naming the value for a
  /// penetration outside (-inf, max_penetration()] or a bad evaluation (sigma not finite and >= 0, Gaussian
  /// heights without sigma > 0, c + 8 sigma beyond max_penetration(), the phase average at a phase other
  /// than 0).
  CylinderState state(double penetration, const Evaluation& e = {}) const;
  double load_per_length(double penetration, const Evaluation& e = {}) const;    ///< N/m
  double moment_per_length(double penetration, const Evaluation& e = {}) const;  ///< N m/m

  /// The state under a load per unit length [N/m] (> 0): the smallest penetration where the load (as `e`
  /// evaluates it) equals it, i.e. the first equilibrium reached when the cylinder is lowered onto the
  /// surface under that load. Throws adhroll::Error (bad_argument) naming the load and the jumps of P around
  /// it when the load is never reached, or when P(c) first jumps over it (no equilibrium there).
  CylinderState at_load(double load_per_length, const Evaluation& e = {}) const;
  /// Rolling-resistance coefficient mu_r = M/(P R) at that state (M of docs/model.md §7), dimensionless.
  double rolling_resistance(double load_per_length, const Evaluation& e = {}) const;

  /// The model assumptions the state at penetration c [m] stretches (adhroll::Warning, with dimensionless
  /// values and limits: a/R against l/(2R), a/rho against 0.2, |c^l|/R against 0.01); empty when nothing is
  /// stretched. With Gaussian heights the spot is the r.m.s. one. Throws adhroll::Error naming the value.
  std::vector<Warning> warnings(double penetration, const Evaluation& e = {}) const;
  /// The range of the single-level penetrations that carry a load per length [N/m] (finite) over every
  /// lattice phase (adhroll::Cylinder::phase_range).
  PhaseRange phase_range(double load_per_length) const;

  /// The bound model in R units.
  const adhroll::Cylinder& model() const noexcept { return cyl_; }

 private:
  adhroll::Evaluation in_R_units(double penetration, const Evaluation& e) const;
  CylinderState scaled(const adhroll::CylinderState& s) const;
  Sphere sphere_;
  adhroll::Cylinder cyl_;
  double R_, Estar_, phase_;
};

/// A rough sphere's state in steady rolling, SI units (expectations over the asperities' positions).
struct RoughSphereState {
  double penetration = 0;      ///< c, m
  double force = 0;            ///< P, N (> 0 compressive)
  double moment = 0;           ///< M resisting rolling, N m
  double real_area = 0;        ///< S_r, m^2
  double N = 0;                ///< expected number of interacting asperities
  std::optional<double> mu_r;  ///< the rolling-resistance coefficient M/(P R); empty where P <= 0
};

class RoughSphere {
 public:
  /// A sphere of radius R [m] carrying `asperity` (its radius is the tip radius rho) at asperity_density eta
  /// [1/m^2]. Throws adhroll::Error naming the value unless R is finite and > asperity.radius() (rho/R in
  /// (0, 1)) and eta is finite and > 0.
  RoughSphere(const Sphere& asperity, double radius, double asperity_density);

  const Sphere& asperity() const noexcept { return sphere_; }
  double radius() const noexcept { return R_; }              ///< R, m
  double asperity_density() const noexcept { return eta_; }  ///< eta, 1/m^2
  double max_penetration() const noexcept;                   ///< largest supported c, m

  /// The state at penetration c [m] in steady rolling, single-level heights for sigma = 0, Gaussian heights of
  /// r.m.s. sigma [m] for sigma > 0 (c + 8 sigma within max_penetration()). Throws adhroll::Error naming the
  /// penetration or sigma.
  RoughSphereState state(double penetration, double sigma = 0.0) const;
  /// The rolling state under a compressive force [N] (finite, > 0): P(c) is 0 where nothing interacts, falls
  /// and then rises (docs/model.md §12), so a positive force has exactly one root, on the rising side. Throws
  /// adhroll::Error naming the force if it is not reached up to max_penetration().
  RoughSphereState at_load(double force, double sigma = 0.0) const;
  /// The rolling-resistance coefficient mu_r = M/(P R) (dimensionless) at that state.
  double rolling_resistance(double force, double sigma = 0.0) const;
  /// The model assumptions the rolling state at penetration c [m] stretches (dimensionless values and limits).
  std::vector<SphereWarning> warnings(double penetration, double sigma = 0.0) const;

  /// The bound model in R units.
  const adhroll::RoughSphere& model() const noexcept { return sp_; }

 private:
  adhroll::Evaluation in_R_units(double penetration, double sigma) const;
  RoughSphereState scaled(const adhroll::SphereState& s) const;
  Sphere sphere_;
  adhroll::RoughSphere sp_;
  double R_, eta_, Estar_;
};

}  // namespace adhroll::si
