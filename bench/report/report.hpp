// adhroll-report's parts (bench/report/), one file per section of REPORT.md and per stage that feeds them:
//   environment.cpp       the options' helpers, the machine, number formats
//   queries.cpp           the seeded query sets (materials x penetrations) and their exact answers
//   measure.cpp           errors against the exact model, and the round-robin CPU-time clock
//   asperity_methods.cpp  the methods that answer asperity queries (exact, tables, pchip, bilinear, the floor)
//   cylinder.cpp          Fig. 4's cylinder: P(c) and its inverse on each model, and their rows
//   stages.cpp            the tables (generated), the query sets and the method lists a run uses
//   lammps.cpp            section "LAMMPS": the cost per contact-step against JKR and DMT (bench/results/lammps.json)
//   rolling.cpp           section "Rolling resistance": mu_r against the load, table and exact, and its cost
//   speed_vs_error.cpp    section "Speed against error": the rows, the plot data, the plot and the table
//   details.cpp           sections "Query sets", "Methods", "Where the error sits", "Worst points", "Reading it"
//   embedding.cpp         section "Embedding surfaces": the C API and Python beside C++ (adhroll-bench-embed)
//   lennard_jones.cpp     section "Lennard-Jones law": its table against the exact model, the exact model converged
//   main.cpp              the run: every stage in order, REPORT.md's order, the command line
#pragma once
#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"
#include "sampling.hpp"

namespace adhroll::report {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();
/// Where a zero error is drawn on the log-log plot (the exact model's, by definition).
constexpr double kPlotErrorFloor = 1e-12;

// ---- environment.cpp ---------------------------------------------------------------------------------

struct Options {
  std::string out_dir;
  bool quick = false;  ///< a small run for the ctest smoke test: fewer points, two tables, three repetitions
  bool plot = true;
  std::uint64_t seed = 5;
  int reps = 7;
  std::string generator;  ///< adhroll-generate; default: beside this executable
  std::string lammps;     ///< the LAMMPS benchmark's results; default: bench/results/lammps.json
};

std::string load_average();  ///< the three load averages, or ""
std::string self_dir();      ///< this executable's directory
std::string sci(double x, int digits = 2);
std::string fixed(double x, int decimals);
std::string ns3(double x);  ///< three significant figures (12.3, 1230)
std::string bytes_h(double b);

/// What every stage shares: the options, the clock, the scratch directory (removed at the end).
struct Context {
  const Options& opt;
  Clock::time_point t_start = Clock::now();
  fs::path work;
  explicit Context(const Options& o);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  double seconds() const { return std::chrono::duration<double>(Clock::now() - t_start).count(); }
  void say(const std::string& s) const;  ///< progress on stderr
};

// ---- queries.cpp -----------------------------------------------------------------------------------------

enum class MaterialKind { bulk, landing_switch, fold_switch, next_to_switch, corner, count };
enum class PointKind { mixed, near_c_l, near_c_r, near_onset, near_top, uniform, count };
extern const char* const kMaterialKindName[];
extern const char* const kPointKindName[];
/// Per material, how many points of each kind (sums to the points per material).
constexpr std::array<int, static_cast<int>(PointKind::count)> kPointsPerKind = {20, 8, 6, 6, 4, 6};
constexpr int kPointsPerMaterial = 50;
constexpr double kCTop_over_rho = 10.0;  ///< the supported range, c/rho <= 10

/// Materials x penetrations, grouped by material (a scene answers many queries), with the exact answers.
struct QuerySet {
  std::vector<bench::MaterialPoint> material;
  std::vector<MaterialKind> material_kind;
  std::vector<std::size_t> first;  ///< queries of material m are [first[m], first[m+1])
  std::vector<double> c_over_rho;
  std::vector<PointKind> kind;
  std::vector<std::size_t> owner;    ///< material of each query
  std::vector<ExactAsperity> exact;  ///< one per material
  std::vector<double> q_ref, a_ref;  ///< the exact model, rho units
  std::vector<double> F, L;          ///< per material: pi gammabar p0bar and (3 pi gammabar p0bar/4)^(1/3)
  double exact_construct_us = 0;     ///< mean ExactAsperity construction
  std::size_t size() const { return c_over_rho.size(); }
};

/// n_materials seeded materials (half uniform, half where tables are hard; p0_fixed > 0 pins p0bar) with
/// kPointsPerMaterial penetrations each, shuffled within each material.
QuerySet make_queries(std::size_t n_materials, std::uint64_t seed, double p0_fixed);
/// Its log-uniform materials' band-and-tail and uniform points (no hard points), same material indexing.
QuerySet typical_subset(const QuerySet& qs);

// ---- measure.cpp -----------------------------------------------------------------------------------------

struct ErrorStats {
  double max = 0, p99 = 0, max_q = 0, max_a = 0;
  std::size_t worst = 0;
  std::size_t non_finite = 0;
};

/// Outputs of one method on one query set, rho units.
struct Outputs {
  std::vector<double> q, a;
  void resize(std::size_t n) {
    q.assign(n, 0);
    a.assign(n, 0);
  }
};

/// Per point: max(e_q, e_a), and each.
struct PointErrors {
  std::vector<double> e, e_q, e_a;
};

PointErrors asperity_errors(const QuerySet& qs, const Outputs& o);
ErrorStats stats_of(const std::vector<double>& e, const std::vector<double>* e_q = nullptr,
                    const std::vector<double>* e_a = nullptr);
double median(std::vector<double> v);

/// One timed pass over a whole query set. run() writes its outputs to arrays that the error step reads.
struct Timed {
  Timed() = default;
  Timed(std::string k, std::function<void()> f, double n) : key(std::move(k)), run(std::move(f)), calls(n) {}
  std::string key;
  std::function<void()> run;
  double calls = 1;                     ///< model calls per run(), for ns per call
  int inner = 1;                        ///< run() repeats per sample, so that a sample lasts >= 20 ms
  std::vector<double> cpu_ns, wall_ns;  ///< per call, one entry per repetition
  double ns() const { return median(cpu_ns); }
  double wall() const { return median(wall_ns); }
};

/// A warm-up pass each, then `reps` passes of every task in turn (the machine is shared: a load spike hits
/// all of them alike), timed in this thread's CPU time and in wall time.
void time_round_robin(std::vector<Timed*>& tasks, int reps);

// ---- asperity_methods.cpp --------------------------------------------------------------------------------

/// One way of answering asperity queries. It gets a row per query set it runs on (the whole set and its
/// typical subset, or the p0bar slice). To compare another method, add it to asperity_methods() (stages.cpp).
struct AsperityMethod {
  std::string method, resolution;
  std::string plot_label;      ///< its point's label on the plot
  std::string breakdown_name;  ///< its column in "Where the error sits" ("": not listed, as the reference)
  bool reference = false;      ///< the exact model: its rows say "the reference"
  std::string note;            ///< on its row for the whole set
  double setup_us = nan_v, table_bytes = nan_v, scene_bytes = nan_v;
  std::function<void(const QuerySet&, Outputs&)> scalar;  ///< fills every point's q, a
  std::function<void(const QuerySet&, Outputs&)> batch;   ///< the same through a batch call; empty if none
};

struct TableCase {
  std::string label;       ///< e.g. "step 0.12, degree 12 (default)"
  std::string path;        ///< the HDF5 file
  bool shipped = false;    ///< tables/default.h5
  double lambda_step = 0;  ///< spec keys lambda_step and octave_degree (tables/README.md)
  int octave_degree = 0;
  std::string generator_note;  ///< the generator's own spot-check line
  double generate_s = 0;
};

std::string plot_label_of(const TableCase& tc);  ///< "lambda step/octave degree", * for the shipped default
AsperityMethod exact_method(const QuerySet& qs);
AsperityMethod table_method(const AsperityTable& ts, const TableCase& tc, const QuerySet& materials);
AsperityMethod unbound_method(const AsperityTable& ts, const TableCase& tc);
constexpr int kPchipNodes = 2000;
AsperityMethod pchip_method(const QuerySet& qs, int nodes);
AsperityMethod bilinear_method(double p0_bar, std::size_t n_gamma, std::size_t n_c);
/// The naive bilinear table's nodes: gammabar x c.
std::pair<std::size_t, std::size_t> bilinear_nodes(bool quick);

/// The reference every hot-path figure is a ratio to (adhroll-bench's BM_Floor): a bare cubic Hermite lookup.
struct Floor {
  std::vector<double> vs, x, out;
  double inv_h = 699.0;
  Floor();
  void run();
};

/// A method's passes over one query set, and its answers.
struct MethodRun {
  const AsperityMethod* method = nullptr;
  Outputs scalar_out, batch_out;
  Timed scalar, batch;  ///< batch.run is empty when the method has no batch call
};

/// A query set and the methods that run on it: one block of rows.
struct Group {
  std::string name;
  const QuerySet* q = nullptr;
  bool whole_set = false;  ///< the methods' notes go on these rows
  std::vector<std::unique_ptr<MethodRun>> runs;
};

Group make_group(const std::string& name, const QuerySet& q, const std::vector<AsperityMethod>& methods,
                 bool whole_set);

// ---- cylinder.cpp ----------------------------------------------------------------------------------------

constexpr double kPaperGammaBar = 0.01, kPaperP0Bar = 0.1, kRhoOverR = 0.01, kPaperLoad = 1.25e-4;
constexpr long long kN = 5000;

struct CylinderSet {
  std::vector<double> c_over_R, loads;
  std::vector<double> P_ref;                   ///< exact P(c)
  std::vector<std::vector<double>> roots_ref;  ///< exact roots per load
  double F_R = 0, D_R = 0;                     ///< force and penetration scales in R units
  double c0_over_R = 0;
};

/// One model under Fig. 4's cylinder: its answers and its timed passes (P(c), and all roots of P(c) = P).
struct CylinderMethod {
  std::string method, resolution, plot_label;
  double table_bytes = 0, setup_us = 0;
  bool reference = false;
  std::vector<double> P;
  std::vector<std::vector<double>> roots;
  Timed load, inverse;
};

CylinderSet make_cylinder_set(std::uint64_t seed, bool quick);

// ---- speed_vs_error.cpp (the rows) -------------------------------------------------------------------------

struct Row {
  std::string group, method, resolution, plot_label;
  ErrorStats err;
  const Timed* scalar = nullptr;  ///< null: no such call
  const Timed* batch = nullptr;
  double setup_us = nan_v;  ///< per material (or per cylinder)
  double table_bytes = nan_v, scene_bytes = nan_v;
  std::string note;
  double ns_scalar() const { return scalar ? scalar->ns() : nan_v; }
  double ns_batch() const { return batch ? batch->ns() : nan_v; }
  double wall_scalar() const { return scalar ? scalar->wall() : nan_v; }
  double wall_batch() const { return batch ? batch->wall() : nan_v; }
};

std::vector<Row> cylinder_rows(const CylinderSet& cs, const std::vector<std::unique_ptr<CylinderMethod>>& cyl);

// ---- stages.cpp ------------------------------------------------------------------------------------------

/// The tables compared, coarse to fine: generated ones and the shipped default.
struct Tables {
  std::vector<TableCase> cases;
  std::vector<AsperityTable> sets;
  std::size_t default_index = 0;  ///< the shipped one
};

struct Queries {
  QuerySet all, typical, slice;
};

Tables make_tables(const Context& cx);
Queries make_query_sets(const Context& cx);
/// The methods on the whole set and its typical subset: the exact model, each table, pchip.
std::vector<AsperityMethod> asperity_methods(const Context& cx, const Tables& t, const Queries& q);
/// The methods on the p0bar = 0.1 slice: the default table and the naive bilinear table.
std::vector<AsperityMethod> slice_methods(const Context& cx, const Tables& t, const Queries& q);
/// Fig. 4's cylinder on the exact model (the reference, first) and on each table.
std::vector<std::unique_ptr<CylinderMethod>> cylinder_methods(const Context& cx, const Tables& t,
                                                              const CylinderSet& cs);

// ---- lammps.cpp ------------------------------------------------------------------------------------------

/// One run of the LAMMPS benchmark: a wall model from one start.
struct LammpsRun {
  std::string model;  ///< reflect (the baseline), adhroll_table, adhroll_exact, jkr, dmt
  std::string label;  ///< e.g. "fix wall/gran granular jkr"
  std::string start;  ///< e.g. "resting", "deposition"
  double ns_per_atom_step = nan_v;
  double contacts_per_step = nan_v;  ///< mean spheres in contact per step (NaN: not counted)
};

/// bench/results/lammps.json, as the LAMMPS benchmark writes it (bench/README.md gives its keys).
struct LammpsResults {
  std::string path;
  std::string problem;  ///< "" when read; else why there are no results
  std::string command, machine, lammps;
  long long atoms = 0;
  std::vector<LammpsRun> runs;
};

/// `shown`: how REPORT.md names the file (bench/results/lammps.json for the default).
LammpsResults read_lammps_results(const fs::path& file, const std::string& shown);
void md_lammps(std::ostream& md, const LammpsResults& r);

// ---- rolling.cpp -----------------------------------------------------------------------------------------

/// mu_r = M/(P R) of Fig. 4's cylinder at one load, from the table and the exact model.
struct RollingRow {
  double load = 0;                            ///< P/(E* R^2) per row
  double mu_table = nan_v, mu_exact = nan_v;  ///< single-level heights, the first root
  double mu_gauss = nan_v;                    ///< Gaussian heights, sigma/R = kRollingSigma
  double c_table = nan_v, c_exact = nan_v;    ///< that root, c/R
};
constexpr double kRollingSigma = 2e-4;  ///< sigma/R of the Gaussian rows: about the penetrations' own scale

struct Rolling {
  std::vector<RollingRow> rows;
  Timed table, exact;  ///< one mu_r per call: the root of P(c) = P, then M there
};

/// The loads and the timed passes; time_round_robin fills the answers.
std::unique_ptr<Rolling> make_rolling(const Tables& t, bool quick);
void md_rolling(std::ostream& md, const Rolling& r, double floor_ns);

// ---- embedding.cpp -----------------------------------------------------------------------------------------

/// One adhroll-bench-embed row: a benchmark's median CPU time per item (a point of a batch call, or a call).
struct EmbedRow {
  std::string name;  ///< e.g. BM_EmbedCBatch/4096
  double ns_per_item = nan_v;
};

/// Runs adhroll-bench-embed (beside this program; built with the Python module) once, so that C++, C and
/// Python are timed side by side in one process. Empty when it is not built.
std::vector<EmbedRow> embed_rows(const Context& cx);
void md_embedding(std::ostream& md, const std::vector<EmbedRow>& rows);

// ---- the whole report (main.cpp) and its sections --------------------------------------------------------

/// Everything the report's files are written from.
struct Report {
  Tables tables;
  Queries q;
  std::vector<AsperityMethod> methods, on_slice;
  std::vector<Group> groups;  ///< all points, typical points, the slice
  CylinderSet cs;
  std::vector<std::unique_ptr<CylinderMethod>> cyl;  ///< [0]: the exact model
  std::unique_ptr<Rolling> rolling;
  LammpsResults lammps;
  Floor floor;
  Timed floor_t;  ///< ns per lookup of the floor, timed with the rest
  int reps = 0;
  double wall_over_cpu = 0;
  std::string load_before, load_after, plot_note;
  std::vector<Row> rows;
  std::vector<EmbedRow> embed;  ///< adhroll-bench-embed, when built
  std::size_t floor_row = 0, typ_first_row = 0, slice_first_row = 0, cyl_first_row = 0, inv_first_row = 0;
};

// speed_vs_error.cpp
void collect_rows(Report& rp);
void write_plot_data(const fs::path& dat, const Report& rp);
std::string plot(const Context& cx, const Report& rp, const fs::path& dat, const fs::path& png);
void md_speed_vs_error(std::ostream& md, const Report& rp);
void md_wall_clock(std::ostream& md, const Report& rp);

// details.cpp
void md_query_sets(std::ostream& md, const Report& rp);
void md_methods(std::ostream& md, const Options& opt, const Report& rp);
void md_breakdown(std::ostream& md, const Report& rp);
void md_worst(std::ostream& md, const Report& rp);
void md_reading(std::ostream& md, const Report& rp);

}  // namespace adhroll::report
