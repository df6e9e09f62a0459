// The flag groups the query commands share, and their translation into the core's values: the material
// (dimensionless --gamma/--p0, or SI --radius/--modulus/--work-of-adhesion/--cohesive-stress: one form or the
// other, never both), the model's source (--source, --table) and the cylinder's size (--rho-over-R, or
// --cylinder-radius with the SI material). A new command (e.g. a rough sphere) declares the groups it needs
// and reads them back with the same functions, so every command words its flags and errors alike.
#pragma once
#include <CLI/CLI.hpp>
#include <optional>

#include "adhroll/model.hpp"
#include "adhroll/sphere.hpp"
#include "adhroll/table.hpp"
#include "options.hpp"

namespace adhroll::cli {

/// --gamma (--gamma-bar), --p0 (--p0-bar), and the SI --radius, --modulus, --work-of-adhesion, --cohesive-stress.
void add_material_flags(CLI::App& command);
/// --source table|exact and --table FILE.
void add_source_flags(CLI::App& command);
/// --table FILE alone.
void add_table_flag(CLI::App& command);
/// --rho-over-R X, or --cylinder-radius R [m] with the SI material.
void add_size_flags(CLI::App& command);
/// The rough sphere's geometry: --rho-over-R X or --sphere-radius R [m], and --density ETA (asperities per R^2)
/// or --asperity-density [1/m^2] with the SI material and --sphere-radius.
void add_sphere_flags(CLI::App& command);

/// The material as the model takes it, and the asperity radius when it was given in SI.
struct MaterialInput {
  double gamma_bar = 0;            ///< gamma/(p0 rho)
  double p0_bar = 0;               ///< p0/E*
  std::optional<double> radius_m;  ///< rho [m], with the SI flags
};

/// The material flags read back: one form complete, or a usage error naming what is missing or doubled.
MaterialInput material_of(const Args& a);
/// --table FILE, or the embedded default table.
AsperityTable table_of(const Args& a);
/// The material bound per --source (default: the table), with the tool's hint on an out-of-domain error.
/// --law (md unless given); a usage error naming any other value.
AdhesionLaw law_of(const Args& a);
AsperityModel model_of(const Args& a);
/// rho/R from --rho-over-R, or from the SI --radius over --cylinder-radius.
double rho_over_R_of(const Args& a, const MaterialInput& m);
/// The sphere's rho/R and ETA = eta R^2 from add_sphere_flags' flags (the core validates their ranges).
SphereGeometry sphere_geometry_of(const Args& a, const MaterialInput& m);

}  // namespace adhroll::cli
