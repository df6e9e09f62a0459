// The `adhroll` tool: its commands' parser (CLI11), help, version, --format, and the translation of every
// usage error into the tool's words (options.hpp, check_arguments).
#include "commands.hpp"

#include "adhroll/version.hpp"
#include "options.hpp"

namespace adhroll::cli {
namespace {

const char* const kDescription =
    "adhroll " ADHROLL_VERSION_STRING
    ": the adhesive rolling resistance of a rigid rough cylinder on an elastic "
    "half-space (Goryacheva & Makhovskaya 2007), from the exact Maugis-Dugdale asperity model or its HDF5 table.\n"
    "Every command prints one JSON object on stdout (--format table: aligned columns with units, for people; "
    "--format csv: one table, for spreadsheets). Errors go to stderr, with exit code 1 for a usage error or "
    "bad input and 2 for a bad table file.";

const char* const kFooter =
    "Units: one asperity in rho units (c/rho, q/(E* rho^2), a/rho, dw/(E* rho^3)), the cylinder in R units (c/R, "
    "P/(E* R^2), S/R^2, M/(E* R^3)); the material is gamma/(p0 rho) and p0/E* (--gamma, --p0), or in SI the "
    "asperity radius, contact modulus, work of adhesion and cohesive stress (--radius, --modulus, "
    "--work-of-adhesion, --cohesive-stress; docs/design.md). c > 0 is pressed in, q > 0 compressive.\n"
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

std::string format_list() {
  std::string s;
  for (const std::string& f : formats()) s += (s.empty() ? "" : "|") + f;
  return s;
}

void add_format_flag(CLI::App& c) {
  add_value(c, "format", format_list(),
            "json (default): one JSON object, the contract scripts read; table: aligned columns whose headers carry "
            "the units, the scalars above them and the warnings below, for people; csv: the main table with the "
            "scalars as leading columns, for spreadsheets");
}

/// --format, checked before the command runs (its own errors come after).
void check_format(const Args& a) {
  if (!a.has("format")) return;
  for (const std::string& f : formats())
    if (a.get("format") == f) return;
  usage_error(a.command(), "--format = '" + a.get("format") + "' is invalid: use json, table or csv");
}

/// A usage error CLI11 raised although check_arguments passed the arguments, in the tool's words: CLI11 names
/// the option before a ':' in its message.
[[noreturn]] void parse_failure(const std::string& command, const CLI::ParseError& e) {
  const std::string what = e.what();
  const std::size_t colon = what.find(':');
  const std::string flag = colon != std::string::npos && what.rfind("--", 0) == 0 ? what.substr(0, colon) : "";
  usage_error(command, flag.empty() ? "the arguments could not be read: check each flag and its value"
                                    : flag + " could not be read: give it once, with one value");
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
    app.set_version_flag("-V,--version", "adhroll " ADHROLL_VERSION_STRING, "print the version and exit");
    app.get_formatter()->label("SUBCOMMAND", "COMMAND");
    std::string footer = kFooter;
    for (const Command& cmd : commands) footer += "\n  " + cmd.example;
    app.footer(footer + "\n  adhroll help cylinder");
    app.require_subcommand(0, 1);
    for (const Command& cmd : commands) {
      CLI::App* s = app.add_subcommand(cmd.name, cmd.summary)->group("Commands");
      s->set_help_flag("-h,--help", "print this command's help and exit");
      s->footer("Example:\n  " + cmd.example);
      cmd.add_flags(*s);
      add_format_flag(*s);
      subs.push_back(s);
    }
    help = app.add_subcommand("help", "Prints the help of every command, or of one.")->group("Commands");
    help->footer("Example:\n  adhroll help cylinder");
    help->add_option("command", topic, "the command to describe (default: all of them)");
  }
  /// Every command's help (from a fresh parser: once a subcommand is parsed, CLI11 formats that one alone).
  std::string all_help() const { return trimmed(Parser(commands).app.help("", CLI::AppFormatMode::All)); }

  /// A missing or unknown command, or a bad top-level flag, in words CLI11 would not use.
  void check_command(int argc, const char* const* argv) const {
    if (argc < 2) usage_error("", "no command given; commands: " + names);
    const std::string first = argv[1];
    if (first.size() > 1 && first[0] == '-') {
      for (const char* ok : {"-h", "--help", "-V", "--version"})
        if (first == ok) return;
      const std::string best = closest(first, {"--help", "--version"});
      usage_error("", "unknown flag '" + first + "'" + (best.empty() ? "" : " (did you mean " + best + "?)") +
                          "; give a command first: " + names);
    }
    if (find_command(app, first)) {
      if (first != "help") check_arguments(*find_command(app, first), first, {argv + 2, argv + argc});
      return;
    }
    std::vector<std::string> known;
    for (const Command& c : commands) known.push_back(c.name);
    const std::string best = closest(first, known);
    usage_error("", "unknown command '" + first + "'" + (best.empty() ? "" : " (did you mean " + best + "?)") +
                        "; commands: " + names);
  }

  /// Parses argv; returns the help or version text if that is what was asked for, "" otherwise.
  std::string parse(int argc, const char* const* argv) {
    check_command(argc, argv);
    topic.clear();  // CLI11 clears its own state when it parses again, not the variables it fills
    try {
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      return app.get_subcommands().empty() ? all_help() : trimmed(app.help());
    } catch (const CLI::CallForVersion& e) {
      return e.what();
    } catch (const CLI::ParseError& e) {
      const std::vector<CLI::App*> chosen = app.get_subcommands();
      parse_failure(chosen.empty() ? "" : chosen.front()->get_name(), e);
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
    if (parser_->subs[k]->parsed()) {
      const Args args(commands_[k].name, *parser_->subs[k]);
      check_format(args);
      return {render(commands_[k].run(args), args.format()), args.format() == "json"};
    }
  usage_error("", "no command given; commands: " + parser_->names);
}

Output run(int argc, const char* const* argv, const std::vector<Command>& commands) {
  return Tool(commands).run(argc, argv);
}

}  // namespace adhroll::cli
