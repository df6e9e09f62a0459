// Argument parsing, collective errors, table loading (adhroll_lammps_common.h).
#include "adhroll_lammps_common.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <adhroll/error.hpp>

namespace adhroll_lammps {

using LAMMPS_NS::LAMMPS;

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void ArgReader::fail(const std::string& msg) const { lmp_->error->all(FLERR, style_ + ": " + msg); }

std::string ArgReader::word(const std::string& what) {
  if (i_ >= narg_) fail("missing value: expected " + what + " after '" + std::string(arg_[i_ - 1]) + "'");
  return arg_[i_++];
}

double ArgReader::number(const std::string& what) {
  const std::string w = word(what);
  char* end = nullptr;
  const double v = std::strtod(w.c_str(), &end);
  if (w.empty() || *end != '\0' || !std::isfinite(v)) fail(what + " = '" + w + "' is not a finite number");
  return v;
}

double ArgReader::positive(const std::string& what) {
  const double v = number(what);
  if (!(v > 0.0)) fail(what + " = " + num(v) + " is invalid: it must be > 0");
  return v;
}

long long ArgReader::integer(const std::string& what, long long lo, long long hi) {
  const std::string w = word(what);
  char* end = nullptr;
  const long long v = std::strtoll(w.c_str(), &end, 10);
  if (w.empty() || *end != '\0') fail(what + " = '" + w + "' is not an integer");
  if (v < lo || v > hi)
    fail(what + " = " + w + " is outside the valid range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

bool ArgReader::number_or_null(const std::string& what, double& v) {
  if (i_ < narg_ && std::string(arg_[i_]) == "NULL") {
    ++i_;
    return false;
  }
  v = number(what + " (a number or NULL)");
  return true;
}

void stop_if_any(LAMMPS* lmp, const std::string& local_message) {
  int mine = local_message.empty() ? INT_MAX : lmp->comm->me, first = INT_MAX;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, lmp->world);
  if (first == INT_MAX) return;
  int n = static_cast<int>(local_message.size());
  MPI_Bcast(&n, 1, MPI_INT, first, lmp->world);
  std::vector<char> text(local_message.begin(), local_message.end());
  text.resize(static_cast<std::size_t>(n));
  MPI_Bcast(text.data(), n, MPI_CHAR, first, lmp->world);
  lmp->error->all(FLERR, std::string(text.begin(), text.end()));
}

bool ModelOptions::parse(const std::string& key, ArgReader& args) {
  if (key == "law") {
    const std::string v = args.word("md or lj after 'law'");
    if (v != "md" && v != "lj")
      args.fail("law = '" + v + "' is invalid: it must be md (Maugis-Dugdale) or lj (Lennard-Jones)");
    law = adhroll::parse_adhesion_law(v);
  } else if (key == "model") {
    const std::string v = args.word("table or exact after 'model'");
    if (v == "table")
      exact = false;
    else if (v == "exact")
      exact = true;
    else
      args.fail("model = '" + v + "' is invalid: it must be table or exact");
  } else if (key == "table") {
    table_path = args.word("a table file after 'table'");
  } else if (key == "fallback") {
    const std::string v = args.word("none or exact after 'fallback'");
    if (v == "none")
      fallback_exact = false;
    else if (v == "exact")
      fallback_exact = true;
    else
      args.fail("fallback = '" + v + "' is invalid: it must be none or exact");
  } else if (key == "cache") {
    cache_capacity = static_cast<std::size_t>(args.integer("the cache capacity (radii)", 1, 100000000));
  } else {
    return false;
  }
  return true;
}

ModelTables open_tables(LAMMPS* lmp, const std::string& command, const ModelOptions& options) {
  ModelTables t;
  if (options.exact) return t;
  const bool lj = options.lennard_jones();
  std::string msg;
  try {
    if (lj)
      t.lj = std::make_shared<const adhroll::LJTable>(
          options.table_path.empty() ? adhroll::LJTable::embedded() : adhroll::LJTable::open(options.table_path));
    else
      t.md = std::make_shared<const adhroll::AsperityTable>(options.table_path.empty()
                                                                ? adhroll::AsperityTable::embedded()
                                                                : adhroll::AsperityTable::open(options.table_path));
  } catch (const std::exception& e) {
    msg = command + ": cannot use the " + (lj ? "Lennard-Jones table " : "table ") +
          (options.table_path.empty() ? std::string("(embedded default)") : "'" + options.table_path + "'") + ": " +
          e.what();
  }
  stop_if_any(lmp, msg);
  return t;
}

adhroll::AsperityModel ModelTables::bind(const ModelOptions& o, double g, double p) const {
  if (lj) return adhroll::AsperityModel::bind(o.source(), *lj, g, p);
  if (md) return adhroll::AsperityModel::bind(o.source(), *md, g, p);
  return adhroll::AsperityModel::bind(o.law, adhroll::ModelSource::exact, g, p);  // model exact
}

double free_beyond(const ModelOptions& options, double work, double cohesion_e) {
  if (!options.lennard_jones()) return work / cohesion_e;
  return -adhroll::lj_delta_cut() * adhroll::lj_range_over_rho(work / cohesion_e);  // eps/rho at rho = 1: eps
}

std::string outside_lj_table(const ModelOptions& o, const ModelTables& t, double g, double p) {
  if (!t.lj || o.source() != adhroll::ModelSource::table) return "";
  const adhroll::LJTableDomain& d = t.lj->domain();
  const double mu = adhroll::tabor_mu(g, p);
  if (mu >= d.mu_min && mu <= d.mu_max) return "";
  return "Tabor's mu = " + num(mu) + " lies outside the Lennard-Jones table's domain [" + num(d.mu_min) + ", " +
         num(d.mu_max) + "] (mu^3 is proportional to the radius: mu^3 = (P0/ESTAR)^2 (9 sqrt(3)/16)^3 P0 R/W)";
}

bool CommonOptions::parse(const std::string& key, ArgReader& args) {
  const auto it = std::find(plane_keywords.begin(), plane_keywords.end(), key);
  if (it != plane_keywords.end()) {
    if (!plane_keyword.empty() && plane_keyword != key)
      args.fail("'" + key + "' after '" + plane_keyword + "': give the walls of one axis only");
    plane_keyword = key;
    axis = key[0] - 'x';
    planes.parse(args, key);
  } else if (key == "work") {
    work = args.positive("work W (energy/area)");
  } else if (key == "cohesion") {
    cohesion = args.positive("cohesion P0 (pressure)");
  } else if (key == "modulus") {
    modulus = args.positive("modulus ESTAR (pressure)");
  } else {
    return model.parse(key, args);
  }
  return true;
}

void CommonOptions::finish(ArgReader& args, LAMMPS* lmp) {
  const std::string& first = plane_keywords.front();
  const std::string axis_name(1, static_cast<char>(std::toupper(static_cast<unsigned char>(first[0]))));
  if (!planes.has_lo && !planes.has_hi) {
    std::string others;
    for (std::size_t k = 1; k < plane_keywords.size(); ++k) others += (k > 1 ? ", " : "") + plane_keywords[k];
    args.fail("missing '" + first + " " + axis_name + "LO " + axis_name + "HI'" +
              (others.empty() ? "" : " (or " + others + " with the same values)"));
  }
  if (!(work > 0)) args.fail("missing 'work W' (work of adhesion, energy/area)");
  if (!(cohesion > 0)) args.fail("missing 'cohesion P0' (Dugdale cohesive stress, pressure)");
  if (!(modulus > 0)) args.fail("missing 'modulus ESTAR' (contact modulus, pressure)");
  if (model.exact && !model.table_path.empty()) args.fail("'table FILE' cannot be used with 'model exact'");
  cohesion_e = cohesion / lmp->force->nktv2p;
  modulus_e = modulus / lmp->force->nktv2p;
}

std::string CommonOptions::keywords() const {
  std::string k;
  for (const auto& p : plane_keywords) k += p + ", ";
  return k + "work, cohesion, modulus, law, model, table, fallback, cache";
}

double GlobalVector::get(LAMMPS* lmp, int n) {
  if (!current_) {
    const double mine[3] = {step_[0], step_[1], loss_};
    MPI_Allreduce(mine, all_, 3, MPI_DOUBLE, MPI_SUM, lmp->world);
    current_ = true;
  }
  return all_[n];
}

void GlobalVector::write_restart(LAMMPS* lmp, FILE* fp) const {
  double total = 0.0;
  MPI_Allreduce(&loss_, &total, 1, MPI_DOUBLE, MPI_SUM, lmp->world);
  if (lmp->comm->me == 0) {
    const int size = static_cast<int>(sizeof(double));
    std::fwrite(&size, sizeof(int), 1, fp);
    std::fwrite(&total, sizeof(double), 1, fp);
  }
}

void GlobalVector::read_restart(LAMMPS* lmp, const char* buf) {
  double total = 0.0;
  std::memcpy(&total, buf, sizeof(double));
  loss_ = lmp->comm->me == 0 ? total : 0.0;
  current_ = false;
}

void Planes::parse(ArgReader& args, const std::string& keyword) {
  has_lo = args.number_or_null(keyword + " LO", lo);
  has_hi = args.number_or_null(keyword + " HI", hi);
  if (!has_lo && !has_hi) args.fail(keyword + " NULL NULL defines no wall: give LO, HI or both");
  if (has_lo && has_hi && !(lo < hi)) args.fail(keyword + " LO = " + num(lo) + " must be below HI = " + num(hi));
}

}  // namespace adhroll_lammps
