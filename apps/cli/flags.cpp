#include "flags.hpp"

#include <string>
#include <vector>

namespace adhroll::cli {
namespace {

const std::vector<std::string> kDimensionless = {"gamma", "p0"};
const std::vector<std::string> kSI = {"radius", "modulus", "work-of-adhesion", "cohesive-stress"};

std::vector<std::string> given(const Args& a, const std::vector<std::string>& flags) {
  std::vector<std::string> g;
  for (const std::string& f : flags)
    if (a.has(f)) g.push_back("--" + f);
  return g;
}

/// "--a", "--a and --b", "--a, --b and --c".
std::string listed(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) s += (k == 0 ? "" : k + 1 == v.size() ? " and " : ", ") + v[k];
  return s;
}

std::vector<std::string> missing(const Args& a, const std::vector<std::string>& flags) {
  std::vector<std::string> m;
  for (const std::string& f : flags)
    if (!a.has(f)) m.push_back("--" + f);
  return m;
}

MaterialInput si_material(const Args& a) {
  const std::vector<std::string> lack = missing(a, kSI);
  if (!lack.empty())
    usage_error(a.command(), listed(lack) + (lack.size() == 1 ? " is" : " are") +
                                 " missing: the SI material needs --radius, --modulus, --work-of-adhesion and "
                                 "--cohesive-stress");
  MaterialInput m;
  const double rho = a.positive("radius", "a length > 0, in m");
  const double E = a.positive("modulus", "a contact modulus > 0, in Pa");
  const double w = a.positive("work-of-adhesion", "an energy per area > 0, in J/m^2");
  const double p0 = a.positive("cohesive-stress", "a stress > 0, in Pa");
  // docs/model.md §2: gamma/(p0 rho) = (w/p0)/rho, the adhesive range over the radius, and p0/E*.
  m.gamma_bar = w / (p0 * rho);
  m.p0_bar = p0 / E;
  m.radius_m = rho;
  return m;
}

}  // namespace

void add_material_flags(CLI::App& c) {
  add_value(c, "gamma", "G",
            "gamma/(p0 rho) = h0/rho: the adhesive range h0 = w/p0 over the asperity radius, > 0 (the default table "
            "covers [1e-5, 1]); also spelled --gamma-bar. Not the work of adhesion: that is --work-of-adhesion",
            {"gamma-bar"});
  add_value(c, "p0", "P0",
            "p0/E*: the Maugis-Dugdale adhesive stress over the contact modulus, > 0 (the default table covers "
            "[1e-3, 1]); also spelled --p0-bar",
            {"p0-bar"});
  add_value(c, "radius", "M",
            "SI material (with --modulus, --work-of-adhesion and --cohesive-stress, instead of --gamma and --p0): "
            "the asperity's tip radius rho, in m");
  add_value(c, "modulus", "PA", "SI material: the contact modulus E*, in Pa");
  add_value(c, "work-of-adhesion", "J_M2", "SI material: the work of adhesion w, in J/m^2");
  add_value(c, "cohesive-stress", "PA", "SI material: the Maugis-Dugdale adhesive stress p0, in Pa");
}

void add_table_flag(CLI::App& c) {
  add_value(c, "table", "FILE", "an HDF5 table (tables/README.md); default: the default table built into adhroll");
}

void add_source_flags(CLI::App& c) {
  add_value(c, "law", "md|lj",
            "the adhesion law: md (default), the Maugis-Dugdale step; lj, the self-consistent Lennard-Jones law "
            "(docs/model.md §15)");
  add_value(c, "source", "table|exact",
            "table (default): interpolate the table; exact: solve the exact model. With --law lj the default is "
            "the Lennard-Jones table where it covers the material (and one is built in), else the exact model");
  add_table_flag(c);
}

void add_size_flags(CLI::App& c) {
  add_value(c, "rho-over-R", "X", "rho/R: the asperity radius over the cylinder radius, 0 < X < 1");
  add_value(c, "cylinder-radius", "M",
            "with the SI material, instead of --rho-over-R: the cylinder's radius R, in m (rho/R = --radius/R)");
}

MaterialInput material_of(const Args& a) {
  const std::vector<std::string> dimensionless = given(a, kDimensionless), si = given(a, kSI);
  if (!dimensionless.empty() && !si.empty())
    usage_error(a.command(),
                "give the material either as --gamma and --p0 (dimensionless) or as --radius, --modulus, "
                "--work-of-adhesion and --cohesive-stress (SI), not both: " +
                    dimensionless.front() + " and " + si.front() + " were given");
  if (!si.empty()) return si_material(a);
  if (dimensionless.empty())
    usage_error(a.command(),
                "give the material: --gamma G --p0 P0 (dimensionless), or --radius, --modulus, "
                "--work-of-adhesion and --cohesive-stress (SI)");
  const std::vector<std::string> lack = missing(a, kDimensionless);
  if (!lack.empty())
    usage_error(a.command(), lack.front() +
                                 " is missing: the material needs --gamma and --p0 (gamma/(p0 rho) and "
                                 "p0/E*)");
  return MaterialInput{a.number("gamma"), a.number("p0"), std::nullopt};
}

AsperityTable table_of(const Args& a) {
  return a.has("table") ? AsperityTable::open(a.get("table")) : AsperityTable::embedded();
}

AdhesionLaw law_of(const Args& a) {
  const std::string law = a.has("law") ? a.get("law") : "md";
  if (law != "md" && law != "lj") usage_error(a.command(), "--law = '" + law + "' is invalid: use md or lj");
  return parse_adhesion_law(law);
}

namespace {
AsperityModel lj_model_of(const Args& a, const MaterialInput& m) {
  const ModelSource source = !a.has("source")             ? ModelSource::table_or_exact
                             : a.get("source") == "exact" ? ModelSource::exact
                                                          : ModelSource::table;
  try {
    if (a.has("table")) return AsperityModel::bind(source, LJTable::open(a.get("table")), m.gamma_bar, m.p0_bar);
    return AsperityModel::bind(AdhesionLaw::lennard_jones, source, m.gamma_bar, m.p0_bar);
  } catch (const Error& e) {
    throw with_hint(e, "pass --source exact to use the exact Lennard-Jones model");
  }
}
}  // namespace

AsperityModel model_of(const Args& a) {
  const std::string source = a.has("source") ? a.get("source") : "table";
  if (source != "exact" && source != "table")
    usage_error(a.command(), "--source = '" + source + "' is invalid: use table or exact");
  if (source == "exact" && a.has("table")) usage_error(a.command(), "--table is meaningless with --source exact");
  const AdhesionLaw law = law_of(a);
  const MaterialInput m = material_of(a);
  if (law == AdhesionLaw::lennard_jones) return lj_model_of(a, m);
  if (source == "exact") return AsperityModel::bind(ModelSource::exact, m.gamma_bar, m.p0_bar);
  try {
    return AsperityModel::bind(ModelSource::table, table_of(a), m.gamma_bar, m.p0_bar);
  } catch (const Error& e) {
    throw with_hint(e, "pass --source exact to use the exact model");
  }
}

namespace {

/// rho/R from --rho-over-R, or from the SI --radius over the body's radius flag (`flag`, e.g. cylinder-radius).
double size_ratio_of(const Args& a, const MaterialInput& m, const std::string& flag, const std::string& body) {
  if (a.has("rho-over-R") && a.has(flag)) usage_error(a.command(), "give --rho-over-R or --" + flag + ", not both");
  if (a.has("rho-over-R")) return a.number("rho-over-R");
  if (!a.has(flag))
    usage_error(a.command(),
                "give the " + body + "'s size: --rho-over-R X (or, with the SI material, --" + flag + " R in m)");
  if (!m.radius_m)
    usage_error(a.command(), "--" + flag +
                                 " needs the SI material (--radius, --modulus, --work-of-adhesion, "
                                 "--cohesive-stress); with --gamma and --p0 give --rho-over-R");
  return *m.radius_m / a.positive(flag, "a length > 0, in m");
}

}  // namespace

double rho_over_R_of(const Args& a, const MaterialInput& m) {
  return size_ratio_of(a, m, "cylinder-radius", "cylinder");
}

void add_sphere_flags(CLI::App& c) {
  add_value(c, "rho-over-R", "X", "rho/R: the asperity tip radius over the sphere radius, 0 < X < 1");
  add_value(c, "sphere-radius", "M",
            "with the SI material, instead of --rho-over-R: the sphere's radius R, in m (rho/R = --radius/R)");
  add_value(c, "density", "ETA",
            "ETA = eta R^2: the asperities per R^2 of the sphere's surface, finite and > 0 (a continuum: results are "
            "expectations over their positions)");
  add_value(c, "asperity-density", "PER_M2",
            "with --sphere-radius, instead of --density: the asperities per m^2, eta (ETA = eta R^2)");
}

SphereGeometry sphere_geometry_of(const Args& a, const MaterialInput& m) {
  SphereGeometry g;
  g.rho_over_R = size_ratio_of(a, m, "sphere-radius", "sphere");
  if (a.has("density") == a.has("asperity-density"))
    usage_error(a.command(), "give exactly one of --density ETA (per R^2) and --asperity-density (per m^2)");
  if (a.has("density")) {
    g.density = a.number("density");
  } else {
    if (!a.has("sphere-radius"))
      usage_error(a.command(),
                  "--asperity-density needs --sphere-radius (ETA = eta R^2); with --rho-over-R give "
                  "--density");
    const double R = a.positive("sphere-radius", "a length > 0, in m");
    g.density = a.number("asperity-density") * R * R;  // ETA = eta R^2 (docs/model.md §12)
  }
  return g;
}

}  // namespace adhroll::cli
