#include "commands.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "adhroll/cylinder.hpp"
#include "adhroll/evaluation.hpp"
#include "adhroll/model.hpp"
#include "adhroll/table.hpp"
#include "adhroll/version.hpp"
#include "options.hpp"

namespace adhroll::cli {
namespace {

using Json = nlohmann::ordered_json;  // keys in the contract's order

/// The tool's JSON text: compact, every double in its shortest form that reads back to the same double,
/// bytes that are not UTF-8 (a corrupt table's strings) replaced by U+FFFD.
std::string text(const Json& j) { return j.dump(-1, ' ', false, Json::error_handler_t::replace); }

// ---- the flags the query commands share ----------------------------------------------------------------

void add_material_flags(CLI::App& c) {
  add_value(c, "gamma", "G",
            "gamma/(p0 rho) = h0/rho: the adhesive range over the asperity radius, > 0 "
            "(the default table covers [1e-5, 1])",
            true);
  add_value(c, "p0", "P0",
            "p0/E*: the Maugis-Dugdale adhesive stress over the contact modulus, > 0 "
            "(the default table covers [1e-3, 1])",
            true);
}

void add_source_flags(CLI::App& c) {
  add_value(c, "source", "table|exact", "table (default): interpolate the table; exact: solve the exact model");
  add_value(c, "table", "FILE", "an HDF5 table (tables/README.md); default: the default table built into adhroll");
}

AsperityTable table_of(const Args& a) {
  return a.has("table") ? AsperityTable::open(a.get("table")) : AsperityTable::embedded();
}

/// --source table|exact (default table) and --table FILE, bound into the one model value.
AsperityModel model_of(const Args& a) {
  const std::string source = a.has("source") ? a.get("source") : "table";
  if (source != "exact" && source != "table")
    usage_error(a.command(), "--source = '" + source + "' is invalid: use table or exact");
  if (source == "exact" && a.has("table")) usage_error(a.command(), "--table is meaningless with --source exact");
  const double g = a.number("gamma"), p0 = a.number("p0");
  if (source == "exact") return AsperityModel::bind(ModelSource::exact, g, p0);
  try {
    return AsperityModel::bind(ModelSource::table, table_of(a), g, p0);
  } catch (const Error& e) {
    throw with_hint(e, "pass --source exact to use the exact model");
  }
}

// ---- asperity: rho units (c/rho, q/(E* rho^2), a/rho, dw/(E* rho^3)) ---------------------------------

std::string asperity_json(const AsperityModel& e, const std::vector<double>& cs) {
  Json points = Json::array();
  for (double c : cs) {
    const AsperityState r = e.approach(c), l = e.withdrawal(c);
    points.push_back(Json{{"c", c},
                          {"q_r", r.q_over_Estar_rho2},
                          {"a_r", r.a_over_rho},
                          {"q_l", l.q_over_Estar_rho2},
                          {"a_l", l.a_over_rho}});
  }
  return text(Json{{"lambda", e.lambda()},
                   {"c_r", e.c_r()},
                   {"c_l", e.c_l()},
                   {"dw", e.dw()},
                   {"pull_off", e.pull_off()},
                   {"points", points}});
}

Command asperity_command() {
  Command c;
  c.name = "asperity";
  c.summary =
      "One asperity: its approach (q^r, a^r) and withdrawal (q^l, a^l) states at each penetration c, with the "
      "material's lambda, jump-in c^r, jump-out c^l, loss per cycle dw and pull-off force.\n"
      "Prints {\"lambda\",\"c_r\",\"c_l\",\"dw\",\"pull_off\",\"points\":[{\"c\",\"q_r\",\"a_r\",\"q_l\",\"a_l\"}]} in "
      "rho "
      "units: c/rho, q/(E* rho^2), a/rho, dw/(E* rho^3); c > 0 is pressed in, q > 0 compressive.";
  c.example = "adhroll asperity --gamma 0.01 --p0 0.1 --c=-0.017,-0.015,0,0.05";
  c.add_flags = [](CLI::App& s) {
    add_material_flags(s);
    add_value(s, "c", "C1[,C2,...]",
              "penetrations c/rho, comma-separated, each <= 10 (write a list that starts with "
              "'-' as --c -0.015,0 or --c=-0.015,0)",
              true);
    add_source_flags(s);
  };
  c.run = [](const Args& a) { return asperity_json(model_of(a), a.numbers("c")); };
  return c;
}

// ---- cylinder: R units (c/R, P/(E* R^2), S/R^2, M/(E* R^3)) -------------------------------------------

/// --heights single|gaussian, --sigma-over-R, --paper-gaussian, --phase and --phase-average as the core's
/// Evaluation (its rules are the core's: adhroll::validate(Evaluation)).
Evaluation evaluation_of(const Args& a) {
  Evaluation e;
  const std::string heights = a.has("heights") ? a.get("heights") : "single";
  if (heights != "single" && heights != "gaussian")
    usage_error(a.command(), "--heights = '" + heights + "' is invalid: use single or gaussian");
  e.heights = heights == "gaussian" ? Heights::gaussian : Heights::single;
  if (a.has("sigma-over-R")) {
    e.sigma_over_R = a.number("sigma-over-R");
    if (!(e.sigma_over_R > 0.0))
      usage_error(a.command(), "--sigma-over-R = " + a.get("sigma-over-R") +
                                   " is invalid: it must be > 0 (leave it out for single-level heights)");
  }
  if (a.on("paper-gaussian")) e.n1 = GaussianN1::paper;
  if (a.has("phase")) e.phase = a.number("phase");
  e.phase_average = a.on("phase-average");
  validate(e);
  return e;
}

Json messages(const std::vector<Warning>& w) {
  Json list = Json::array();
  for (const Warning& x : w) list.push_back(x.message);
  return list;
}

/// A count as the contract prints it: a whole number at one level and one phase, else a real number.
Json count(double n, const Evaluation& e) { return e.single_level() ? Json(static_cast<long long>(n)) : Json(n); }

Json cylinder_state(const Cylinder& cyl, double c, const Args& a, const Evaluation& e) {
  const CylinderState st = cyl.state(c, e);
  Json j = Json{{"c", c},
                {"P", st.load_over_EstarR2},
                {"N_r", count(st.N_r, e)},
                {"N_l", count(st.N_l, e)},
                {"S_r", st.real_area_over_R2},
                {"S_n", st.nominal_area_over_R2},
                {"M", st.moment_over_EstarR3}};
  if (a.on("profile")) {
    Json& list = j["asperities"] = Json::array();
    for (const ProfilePoint& p : cyl.profile(c, e))
      list.push_back(Json{{"x", p.x_over_R},
                          {"c", p.c_over_R},
                          {"q", p.q_over_EstarR2},
                          {"a", p.a_over_R},
                          {"branch", p.side == Side::right  ? "approach"
                                     : p.side == Side::left ? "withdrawal"
                                                            : "center"},
                          {"state", to_string(p.kind)}});
  }
  j["warnings"] = messages(cyl.warnings(c, e));
  return j;
}

std::string cylinder_json(const AsperityModel& model, const Args& a) {
  const Geometry g{a.number("rho-over-R"), a.count("N", Geometry::max_N)};
  const Evaluation e = evaluation_of(a);
  const Cylinder cyl(model, g);
  if (a.has("c") == a.has("load")) usage_error(a.command(), "give exactly one of --c C and --load P");
  if (a.has("c")) return text(cylinder_state(cyl, a.number("c"), a, e));
  const LoadSolutions sol = cyl.solve_load(a.number("load"), e);
  Json solutions = Json::array(), gaps = Json::array();
  // The scene's warnings: the geometry's own, and for each kind the worst of the solutions'.
  std::vector<Warning> worst = cyl.scene_warnings();
  for (double c : sol.c_over_R) {
    solutions.push_back(cylinder_state(cyl, c, a, e));
    for (const Warning& w : cyl.warnings(c, e)) {
      const auto same = std::find_if(worst.begin(), worst.end(), [&](const Warning& x) { return x.kind == w.kind; });
      if (same == worst.end())
        worst.push_back(w);
      else if (w.value > same->value)
        *same = w;
    }
  }
  for (const LoadGap& gp : sol.gaps)
    gaps.push_back(
        Json{{"c", gp.c_over_R}, {"P_below", gp.load_below_over_EstarR2}, {"P_above", gp.load_above_over_EstarR2}});
  return text(Json{{"load", sol.load_over_EstarR2},
                   {"solutions", solutions},
                   {"gaps", gaps},
                   {"zero_without_contact", sol.zero_without_contact},
                   {"warnings", messages(worst)}});
}

Command cylinder_command() {
  Command c;
  c.name = "cylinder";
  c.summary =
      "A rigid cylinder on an elastic half-space in steady rolling, N asperities per row around its circumference. "
      "With --c: its load, the interacting asperities on the approach (N_r) and withdrawal (N_l) sides, the real and "
      "nominal contact areas and the rolling-resistance moment. With --load: every penetration that carries the load, "
      "and the jumps of P(c) over it.\n"
      "Prints {\"c\",\"P\",\"N_r\",\"N_l\",\"S_r\",\"S_n\",\"M\",\"warnings\"} with --c, and {\"load\",\"solutions\":"
      "[{...the same...}],\"gaps\":[{\"c\",\"P_below\",\"P_above\"}],\"zero_without_contact\",\"warnings\"} with "
      "--load, in "
      "R units: c/R, P/(E* R^2), S/R^2, M/(E* R^3), per row. \"warnings\" lists each model assumption the scene "
      "stretches, with its values (empty when none): contact spots wider than half the pitch, a/rho > 0.2, "
      "|c^l|/R > 0.01. With --heights gaussian or --phase-average the counts are real numbers.";
  c.example = "adhroll cylinder --gamma 0.01 --p0 0.1 --rho-over-R 0.01 --N 5000 --load 1.25e-4";
  c.add_flags = [](CLI::App& s) {
    add_material_flags(s);
    add_value(s, "rho-over-R", "X", "rho/R: the asperity radius over the cylinder radius, 0 < X < 1", true);
    add_value(s, "N", "N", "asperities around the circumference, a whole number in [1, 1e7] (pitch l = 2 pi R/N)",
              true);
    add_value(s, "c", "C", "the cylinder's penetration c/R (give exactly one of --c and --load)");
    add_value(s, "load", "P", "the load P/(E* R^2) per row: prints every c/R that carries it");
    add_value(s, "sigma-over-R", "S",
              "sigma/R > 0: r.m.s. of Gaussian asperity heights. With --heights single "
              "(default) only the moment M uses them; with --heights gaussian everything does");
    add_value(s, "heights", "single|gaussian",
              "single (default: single-level heights): every asperity at one level, as "
              "the paper computes P, S and N; "
              "gaussian: P, S_r, S_n, N_r, N_l are expectations over independent "
              "Gaussian heights of r.m.s. --sigma-over-R (needs it; c/R + 8 sigma/R "
              "must stay in the domain)");
    add_value(s, "phase", "F",
              "lattice phase 0 <= F < 1 (default 0): the asperities sit at angles (i + F) 2 pi/N "
              "from the bottom; 0 puts one at the bottom, as the paper does");
    add_switch(s, "phase-average",
               "P, S_r, S_n, N_r, N_l averaged over the lattice phase (the continuum integral "
               "over the contact arc); with --load, every c/R where the averaged P meets it");
    add_switch(s, "paper-gaussian",
               "with --sigma-over-R: N1 = N Phi(c/sigma), as the paper prints it (default: "
               "N Phi((c - c^r)/sigma))");
    add_switch(s, "profile",
               "adds \"asperities\":[{\"x\",\"c\",\"q\",\"a\",\"branch\",\"state\"}], one per interacting "
               "asperity (R units)");
    add_source_flags(s);
  };
  c.run = [](const Args& a) { return cylinder_json(model_of(a), a); };
  return c;
}

// ---- info ------------------------------------------------------------------------------------------------

std::string info_json(const Args& a) {
  const AsperityTable t = table_of(a);
  const TableInfo& i = t.info();
  const TableDomain& d = t.domain();
  const auto size = [](std::size_t n) { return static_cast<long long>(n); };
  return text(Json{{"source", i.source},
                   {"format", i.format},
                   {"format_version", i.format_version},
                   {"model", i.model},
                   {"library_version", i.library_version},
                   {"created", i.created},
                   {"spec_hash", i.spec_hash},
                   {"spec", i.spec},
                   {"grid", Json{{"n_gamma", size(i.n_gamma)}, {"n_p0", size(i.n_p0)}}},
                   {"family", Json{{"n_lambda", size(i.n_lambda)}, {"n_x", size(i.n_x)}, {"bytes", size(i.bytes)}}},
                   {"domain", Json{{"gamma_min", d.gamma_bar_min},
                                   {"gamma_max", d.gamma_bar_max},
                                   {"p0_min", d.p0_bar_min},
                                   {"p0_max", d.p0_bar_max},
                                   {"lambda_min", d.lambda_min},
                                   {"lambda_max", d.lambda_max},
                                   {"c_max", d.c_max_over_rho}}}});
}

Command info_command() {
  Command c;
  c.name = "info";
  c.summary =
      "A table's metadata (source, format, model, library version, creation time, the spec it was built from and "
      "its hash), its sizes, and its domain: the ranges of gamma/(p0 rho), p0/E*, lambda and c/rho it serves.";
  c.example = "adhroll info --table tables/default.h5";
  c.add_flags = [](CLI::App& s) {
    add_value(s, "table", "FILE", "an HDF5 table (tables/README.md); default: the default table built into adhroll");
  };
  c.run = info_json;
  return c;
}

// ---- the tool: help, version, dispatch --------------------------------------------------------------------

const char* const kDescription =
    "adhroll " ADHROLL_VERSION_STRING
    ": the adhesive rolling resistance of a rigid rough cylinder on an elastic "
    "half-space (Goryacheva & Makhovskaya 2007), from the exact Maugis-Dugdale asperity model or its HDF5 table.\n"
    "Every command prints one JSON object on stdout. Errors go to stderr, with exit code 1 for a usage error or "
    "bad input and 2 for a bad table file.";

const char* const kFooter =
    "Units: one asperity in rho units (c/rho, q/(E* rho^2), a/rho, dw/(E* rho^3)), the cylinder in R units (c/R, "
    "P/(E* R^2), S/R^2, M/(E* R^3)); the material is gamma/(p0 rho) and p0/E* (docs/design.md). c > 0 is pressed in, "
    "q > 0 compressive.\n"
    "Run 'adhroll help COMMAND' or 'adhroll COMMAND --help' for one command.\n"
    "Examples:";

std::string names_of(const std::vector<Command>& commands) {
  std::string s;
  for (const Command& c : commands) s += c.name + ", ";
  return s + "help";
}

/// The subcommand called `name`, or null.
const CLI::App* find_command(const CLI::App& app, const std::string& name) {
  const std::vector<const CLI::App*> found =
      app.get_subcommands([&](const CLI::App* s) { return s->get_name() == name; });
  return found.empty() ? nullptr : found.front();
}

/// CLI11's help text without its final newline (the caller prints one).
std::string trimmed(std::string s) {
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

}  // namespace

/// The tool's CLI11 parser: one subcommand per command, and `help [COMMAND]`.
struct Tool::Parser {
  CLI::App app{kDescription, "adhroll"};
  std::vector<CLI::App*> subs;  // one per command, in order
  CLI::App* help = nullptr;
  std::string topic;  // help's argument
  std::string names;  // "asperity, cylinder, ..., help"
  const std::vector<Command>& commands;

  explicit Parser(const std::vector<Command>& c) : names(names_of(c)), commands(c) {
    app.set_help_flag("-h,--help", "print this help (every command and flag) and exit");
    app.set_version_flag("--version", "adhroll " ADHROLL_VERSION_STRING, "print the version and exit");
    app.get_formatter()->label("SUBCOMMAND", "COMMAND");
    std::string footer = kFooter;
    for (const Command& c : commands) footer += "\n  " + c.example;
    app.footer(footer + "\n  adhroll help cylinder");
    app.require_subcommand(0, 1);
    for (const Command& c : commands) {
      CLI::App* s = app.add_subcommand(c.name, c.summary)->group("Commands");
      s->set_help_flag("-h,--help", "print this command's help and exit");
      s->footer("Example:\n  " + c.example);
      c.add_flags(*s);
      subs.push_back(s);
    }
    help = app.add_subcommand("help", "Prints the help of every command, or of one.")->group("Commands");
    help->footer("Example:\n  adhroll help cylinder");
    help->add_option("command", topic, "the command to describe (default: all of them)");
  }
  /// Every command's help (from a fresh parser: once a subcommand is parsed, CLI11 formats that one alone).
  std::string all_help() const { return trimmed(Parser(commands).app.help("", CLI::AppFormatMode::All)); }

  /// Parses argv; returns the help or version text if that is what was asked for, "" otherwise.
  std::string parse(int argc, const char* const* argv) {
    // A missing or unknown command, in words CLI11 would not use.
    if (argc < 2) usage_error("", "no command given; commands: " + names);
    const std::string first = argv[1];
    if (!(first.size() > 1 && first[0] == '-') && !find_command(app, first))
      usage_error("", "unknown command '" + first + "'; commands: " + names);
    topic.clear();  // CLI11 clears its own state when it parses again, not the variables it fills
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      return app.get_subcommands().empty() ? all_help() : trimmed(app.help());
    } catch (const CLI::CallForVersion& e) {
      return e.what();
    } catch (const CLI::ParseError& e) {
      const std::vector<CLI::App*> chosen = app.get_subcommands();
      const CLI::App& where = chosen.empty() ? app : *chosen.front();
      std::string message = e.what();
      if (dynamic_cast<const CLI::ExtrasError*>(&e)) {  // CLI11 2.1 lists them backwards: name them in order
        message = "unexpected arguments (an unknown flag, or a value without its flag):";
        for (const std::string& w : where.remaining()) message += " '" + w + "'";
      }
      usage_error(chosen.empty() ? "" : where.get_name(), message);
    }
    if (!help->parsed()) return "";
    if (topic.empty()) return all_help();
    const CLI::App* s = find_command(app, topic);
    if (!s) usage_error("help", "unknown command '" + topic + "'; commands: " + names);
    return trimmed(s->help("adhroll"));
  }
};

std::vector<Command> query_commands() { return {asperity_command(), cylinder_command(), info_command()}; }

Tool::Tool(std::vector<Command> commands)
    : commands_(std::move(commands)), parser_(std::make_unique<Parser>(commands_)) {}

Tool::~Tool() = default;

Output Tool::run(int argc, const char* const* argv) {
  const std::string text = parser_->parse(argc, argv);
  if (!text.empty()) return {text, false};
  for (std::size_t k = 0; k < commands_.size(); ++k)
    if (parser_->subs[k]->parsed()) return {commands_[k].run(Args(commands_[k].name, *parser_->subs[k])), true};
  usage_error("", "no command given; commands: " + parser_->names);
}

Output run(int argc, const char* const* argv, const std::vector<Command>& commands) {
  return Tool(commands).run(argc, argv);
}

}  // namespace adhroll::cli
