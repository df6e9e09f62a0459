// Section "LAMMPS": what one contact costs per step inside LAMMPS, adhroll's wall against LAMMPS's own JKR and
// DMT walls, from the results the LAMMPS benchmark leaves in bench/results/lammps.json (bench/README.md gives
// its keys). The cost per contact-step is a wall's own time (its run minus the baseline's, `fix wall/reflect`,
// from the same start) per sphere in contact: (ns per atom-step - baseline) x atoms / contacts per step.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "report.hpp"

namespace adhroll::report {
namespace {

double number_or_nan(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : nan_v;
}

const LammpsRun* find_run(const LammpsResults& r, const std::string& model, const std::string& start) {
  for (const LammpsRun& x : r.runs)
    if (x.model == model && x.start == start) return &x;
  return nullptr;
}

/// The wall's own ns per contact-step from one start, or NaN (no baseline, no contact count).
double per_contact(const LammpsResults& r, const LammpsRun& run) {
  const LammpsRun* base = find_run(r, "reflect", run.start);
  if (!base || !(run.contacts_per_step > 0)) return nan_v;
  return (run.ns_per_atom_step - base->ns_per_atom_step) * static_cast<double>(r.atoms) / run.contacts_per_step;
}

void md_lammps_table(std::ostream& md, const LammpsResults& r) {
  md << "| start | wall | ns per atom-step | contacts per step | own ns per contact-step | vs JKR | vs DMT |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const LammpsRun& run : r.runs) {
    const double own = run.model == "reflect" ? nan_v : per_contact(r, run);
    const LammpsRun *jkr = find_run(r, "jkr", run.start), *dmt = find_run(r, "dmt", run.start);
    const double vj = jkr ? own / per_contact(r, *jkr) : nan_v, vd = dmt ? own / per_contact(r, *dmt) : nan_v;
    md << "| " << run.start << " | " << run.label << " | " << ns3(run.ns_per_atom_step) << " | "
       << (std::isnan(run.contacts_per_step) ? std::string("—") : fixed(run.contacts_per_step, 0)) << " | " << ns3(own)
       << " | " << (std::isnan(vj) ? "—" : fixed(vj, 2) + "×") << " | " << (std::isnan(vd) ? "—" : fixed(vd, 2) + "×")
       << " |\n";
  }
}

}  // namespace

LammpsResults read_lammps_results(const fs::path& file, const std::string& shown) {
  LammpsResults r;
  r.path = shown;
  std::ifstream in(file);
  if (!in) {
    r.problem = "no LAMMPS results: " + r.path + " does not exist (the LAMMPS benchmark writes it; bench/README.md)";
    return r;
  }
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    r.command = j.value("command", "");
    r.machine = j.value("machine", "");
    r.lammps = j.value("lammps", "");
    r.atoms = j.at("atoms").get<long long>();
    for (const nlohmann::json& x : j.at("runs"))
      r.runs.push_back(LammpsRun{x.at("model").get<std::string>(), x.value("label", x.at("model").get<std::string>()),
                                 x.at("start").get<std::string>(), number_or_nan(x, "ns_per_atom_step"),
                                 number_or_nan(x, "contacts_per_step")});
  } catch (const nlohmann::json::exception& e) {
    r.runs.clear();
    r.problem = "the LAMMPS results " + r.path + " could not be read: " + e.what();
  }
  return r;
}

void md_lammps(std::ostream& md, const LammpsResults& r) {
  md << "## LAMMPS: the cost of one contact per step, against JKR and DMT\n\n";
  if (!r.problem.empty()) {
    md << r.problem << ".\n\n";
    return;
  }
  const LammpsRun* ours = find_run(r, "adhroll_table", "resting");
  const LammpsRun *jkr = find_run(r, "jkr", "resting"), *dmt = find_run(r, "dmt", "resting");
  if (ours && jkr && dmt) {
    const double a = per_contact(r, *ours), j = per_contact(r, *jkr), d = per_contact(r, *dmt);
    md << "With every sphere resting on the wall, `fix adhroll/wall` from the default table costs **" << ns3(a)
       << " ns per contact-step: " << fixed(a / j, 2) << "× LAMMPS's JKR wall and " << fixed(a / d, 2)
       << "× its DMT wall** (" << ns3(j) << " and " << ns3(d) << " ns).\n\n";
  }
  md << "From `" << r.path << "`: `" << r.command << "` on " << r.machine << ", " << r.lammps << ", " << r.atoms
     << " spheres, 1 MPI rank (lammps/bench/README.md describes the runs). A wall's own cost is its run minus "
        "the baseline's (`fix wall/reflect`, from the same start), per sphere in contact; where the spheres in "
        "contact are not counted (—), only the whole step compares.\n\n";
  md_lammps_table(md, r);
  md << "\n";
}

}  // namespace adhroll::report
