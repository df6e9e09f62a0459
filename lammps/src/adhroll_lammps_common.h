// What fix adhroll/wall and fix adhroll/roll share: argument parsing, collective errors, the choice of asperity
// model, and the per-radius cache of bound models (lammps/README.md documents all of it).
#pragma once
#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <adhroll/asperity.hpp>
#include <adhroll/exact.hpp>
#include <adhroll/law.hpp>
#include <adhroll/lj_table.hpp>
#include <adhroll/model.hpp>
#include <adhroll/table.hpp>

#include "lammps_headers.h"

namespace adhroll_lammps {

/// A number as %g, for error messages (LAMMPS's convention).
std::string num(double v);

/// Reads the words of a command one keyword at a time; every failure stops LAMMPS through error->all with a
/// message that starts with the command (e.g. "fix adhroll/wall:", "pair_coeff 1 2:") and names the keyword and
/// the word. All ranks parse the same words, so error->all is safe here.
class ArgReader {
 public:
  ArgReader(LAMMPS_NS::LAMMPS* lmp, const std::string& command, int narg, char** arg, int first)
      : lmp_(lmp), style_(command), narg_(narg), arg_(arg), i_(first) {}

  bool done() const { return i_ >= narg_; }
  /// The next word (error if none is left; `what` says what was expected).
  std::string word(const std::string& what);
  /// The next word as a finite number.
  double number(const std::string& what);
  /// The next word as a finite number > 0.
  double positive(const std::string& what);
  /// The next word as an integer in [lo, hi].
  long long integer(const std::string& what, long long lo, long long hi);
  /// The next word as a finite number, or NULL (returns false).
  bool number_or_null(const std::string& what, double& v);
  [[noreturn]] void fail(const std::string& msg) const;

 private:
  LAMMPS_NS::LAMMPS* lmp_;
  std::string style_;
  int narg_;
  char** arg_;
  int i_;
};

/// Stops LAMMPS on every rank when any rank has a message (empty: nothing wrong), printing the message of the
/// lowest such rank. Collective: every rank must call it.
void stop_if_any(LAMMPS_NS::LAMMPS* lmp, const std::string& local_message);

/// Where the asperity model comes from: the `law`, `model`, `table`, `fallback` and `cache` keywords.
struct ModelOptions {
  adhroll::AdhesionLaw law = adhroll::AdhesionLaw::maugis_dugdale;  ///< law md|lj
  bool exact = false;                                               ///< model exact: the exact model for every radius
  std::string table_path;             ///< table FILE (empty: the embedded default table of the law)
  bool fallback_exact = false;        ///< fallback exact: the exact model where the table does not reach
  std::size_t cache_capacity = 4096;  ///< most radii kept bound at once (cache N)

  /// Consumes `key` and its value if it is one of the five keywords; false if it is not one of them.
  bool parse(const std::string& key, ArgReader& args);
  adhroll::ModelSource source() const {
    return exact            ? adhroll::ModelSource::exact
           : fallback_exact ? adhroll::ModelSource::table_or_exact
                            : adhroll::ModelSource::table;
  }
  bool lennard_jones() const { return law == adhroll::AdhesionLaw::lennard_jones; }
};

/// The table a style's options name, opened once on every rank (both null with model exact; one of them
/// otherwise, the law's). Binds materials the one way every style does.
struct ModelTables {
  std::shared_ptr<const adhroll::AsperityTable> md;  ///< law md
  std::shared_ptr<const adhroll::LJTable> lj;        ///< law lj
  /// The material gamma/(p0 rho), p0/E* under the options' law and source; throws adhroll::Error like
  /// AsperityModel::bind (out_of_domain outside the table's domain without fallback exact).
  adhroll::AsperityModel bind(const ModelOptions& options, double gamma_over_p0rho, double p0_over_Estar) const;
};

/// Opens the options' table (or the law's embedded one) on every rank, unless model exact; stops LAMMPS with the
/// file's error on failure, the message starting with `command` (e.g. "fix adhroll/wall").
ModelTables open_tables(LAMMPS_NS::LAMMPS* lmp, const std::string& command, const ModelOptions& options);

/// How far beyond touching (c = 0) a detached contact can feel its partner, as a length: -c^r = W/P0 under the
/// Maugis-Dugdale law, and under Lennard-Jones the tail's cut, -delta_cut eps with eps = 16 W/(9 sqrt(3) P0)
/// (both independent of the radius). work W (energy/area), cohesion_e P0 (energy/volume).
double free_beyond(const ModelOptions& options, double work, double cohesion_e);

/// Under law lj on a table without fallback exact: why the material is outside the Lennard-Jones table's domain
/// (Tabor's mu and the domain), or an empty string if it is inside. Always empty otherwise (the Maugis-Dugdale
/// table's domain is checked by each style, naming its radii).
std::string outside_lj_table(const ModelOptions& options, const ModelTables& tables, double gamma_over_p0rho,
                             double p0_over_Estar);

/// Bound models (or anything built from one radius) keyed by the exact radius value, filled lazily.
/// At most `capacity` entries: inserting into a full cache empties it first (entries are immutable and
/// cheap to rebuild; only a step that needs more distinct radii than the capacity pays for it every step).
/// A slot hint (a double kept per atom, any value is safe) skips the hash lookup when the atom's radius is
/// still where it was last time.
template <class Value>
class RadiusCache {
 public:
  explicit RadiusCache(std::size_t capacity = 1) : capacity_(capacity < 1 ? 1 : capacity) {}

  /// The entry for `radius`, built with make(radius) if absent; `slot` is read as a hint and set to the
  /// entry's slot. The reference is valid until the next get().
  template <class Make>
  const Value& get(double radius, Make&& make, double& slot) {
    if (slot >= 0.0 && slot < static_cast<double>(entries_.size())) {  // false for NaN too
      const auto& e = entries_[static_cast<std::size_t>(slot)];
      if (e.first == radius) return e.second;
    }
    std::size_t k;
    const auto it = index_.find(radius);
    if (it != index_.end()) {
      k = it->second;
    } else {
      Value v = make(radius);  // may throw: the cache is left as it was
      if (entries_.size() >= capacity_) {
        clear();
        ++flushes_;
      }
      k = entries_.size();
      entries_.emplace_back(radius, std::move(v));
      index_.emplace(radius, k);
    }
    slot = static_cast<double>(k);
    return entries_[k].second;
  }
  /// The same with one hint for all callers: fast when consecutive calls share a radius.
  template <class Make>
  const Value& get(double radius, Make&& make) {
    return get(radius, std::forward<Make>(make), last_slot_);
  }

  /// Empties the cache and sets its capacity (>= 1).
  void reset(std::size_t capacity) {
    clear();
    capacity_ = capacity < 1 ? 1 : capacity;
  }
  std::size_t size() const { return entries_.size(); }
  std::size_t flushes() const { return flushes_; }
  /// f(value) for every entry.
  template <class F>
  void for_each(F&& f) const {
    for (const auto& e : entries_) f(e.second);
  }
  void clear() {
    entries_.clear();
    index_.clear();
  }

 private:
  std::size_t capacity_;
  std::vector<std::pair<double, Value>> entries_;
  std::unordered_map<double, std::size_t> index_;
  double last_slot_ = -1.0;
  std::size_t flushes_ = 0;
};

/// A wall plane normal to one axis: `lo` faces +axis, `hi` faces -axis; either may be absent (NULL).
struct Planes {
  bool has_lo = false, has_hi = false;
  double lo = 0, hi = 0;
  /// Reads "LO HI" (numbers or NULL) after the plane keyword; requires one plane at least and LO < HI.
  void parse(ArgReader& args, const std::string& keyword);
};

/// The keywords both fixes take: the planes (under one of the fix's plane keywords), the asperity material
/// (work, cohesion, modulus) and the model (law, model, table, fallback, cache).
struct CommonOptions {
  /// plane_keywords: the plane keywords the fix takes, the first being the default's name in messages
  /// (e.g. {"zplane", "xplane", "yplane"}); exactly one of them must be given.
  explicit CommonOptions(std::vector<std::string> plane_keywords) : plane_keywords(std::move(plane_keywords)) {}
  std::vector<std::string> plane_keywords;
  std::string plane_keyword;  ///< the one given (empty until parsed)
  int axis = -1;              ///< its axis: 0, 1, 2 for x, y, z
  Planes planes;
  double work = 0, cohesion = 0, modulus = 0;  ///< W (energy/area), P0 and E* (pressure)
  double cohesion_e = 0, modulus_e = 0;        ///< P0 and E* as energy/volume (pressure / force->nktv2p)
  ModelOptions model;

  /// Consumes `key` and its values if it is one of these keywords; false if it is not.
  bool parse(const std::string& key, ArgReader& args);
  /// After the last keyword: requires the plane and the material, checks the combinations, and converts the
  /// pressures (LAMMPS's pressure units need not be energy/volume: real uses atm, metal bar).
  void finish(ArgReader& args, LAMMPS_NS::LAMMPS* lmp);
  /// The keywords parse() knows, for an "unknown keyword" message.
  std::string keywords() const;
};

/// Both fixes' global vector: [0] the force on the walls and [1] a count, this step, summed over ranks; [2] a
/// cumulative loss (energy), kept in restart files. Each rank adds its own atoms' shares.
class GlobalVector {
 public:
  /// Call at every force evaluation, before adding: forgets the last step's [0] and [1].
  void new_step() {
    step_[0] = step_[1] = 0.0;
    current_ = false;
  }
  void add_force(double f) { step_[0] += f; }
  void add_count() { step_[1] += 1.0; }
  void add_loss(double e) { loss_ += e; }
  /// Entry n (0, 1, 2) summed over ranks (one MPI_Allreduce per step). Collective.
  double get(LAMMPS_NS::LAMMPS* lmp, int n);
  /// The fix's global restart data: the cumulative loss summed over ranks (written by rank 0). Collective.
  void write_restart(LAMMPS_NS::LAMMPS* lmp, FILE* fp) const;
  /// Takes the restart file's total: all of it on rank 0, none elsewhere.
  void read_restart(LAMMPS_NS::LAMMPS* lmp, const char* buf);

 private:
  double step_[2] = {0, 0};
  double loss_ = 0;
  double all_[3] = {0, 0, 0};
  bool current_ = false;
};

/// Registers fix adhroll/wall and fix adhroll/roll in this LAMMPS instance's style map (before its input runs).
void register_styles(LAMMPS_NS::LAMMPS* lmp);

}  // namespace adhroll_lammps
