// What the fuzz targets do with one input, shared with the Catch2 replay of saved findings
// (tests/test_fuzz_regressions.cpp), so that both go through the same entry points.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "adhroll/error.hpp"
#include "adhroll/table.hpp"

namespace adhroll::fuzz {

/// The outcome of loading one table image.
struct TableOutcome {
  bool loaded = false;      ///< from_image accepted it
  ErrorKind kind{};         ///< if not loaded: the error's kind
  bool non_finite = false;  ///< loaded, and an evaluation gave a non-finite number (a bug)
  double value = 0;         ///< that number
  std::string where;        ///< which call gave it
};

/// AsperityTable::from_image on the bytes; if the table loads, binds materials at the corners and the centre
/// of its domain and evaluates both branches from below c^r to c_max. adhroll::Error from from_image or
/// a binding is expected; any other exception propagates (a bug).
inline TableOutcome load_and_evaluate(const std::uint8_t* data, std::size_t size) {
  TableOutcome o;
  try {
    const AsperityTable t = AsperityTable::from_image(data, size, "fuzz:image");
    o.loaded = true;
    const TableDomain& d = t.domain();
    const double gs[3] = {d.gamma_bar_min, std::sqrt(d.gamma_bar_min * d.gamma_bar_max), d.gamma_bar_max};
    const double ps[3] = {d.p0_bar_min, std::sqrt(d.p0_bar_min * d.p0_bar_max), d.p0_bar_max};
    for (double g : gs)
      for (double p : ps) {
        try {
          const TableAsperity a = t.asperity(g, p);
          for (double x : {-2.0, -1.0, -0.5, 0.0, 0.01, 0.3, 1.0, 3.0, 10.0}) {
            const double c = x < 0 ? x * g : x * d.c_max_over_rho / 10.0;
            const AsperityState r = a.approach(c), l = a.withdrawal(c);
            const double vs[4] = {r.q_over_Estar_rho2, r.a_over_rho, l.q_over_Estar_rho2, l.a_over_rho};
            for (double v : vs)
              if (!std::isfinite(v)) {
                o.non_finite = true;
                o.value = v;
                o.where = "gamma/(p0 rho) = " + std::to_string(g) + ", p0/E* = " + std::to_string(p) +
                          ", c/rho = " + std::to_string(c);
                return o;
              }
          }
        } catch (const Error&) {
          // A material or penetration the table cannot serve, reported as an error: the policy.
        }
      }
  } catch (const Error& e) {
    o.kind = e.kind();
  }
  return o;
}

/// The sandbox fuzz_cli_args runs in: a small valid table (t.h5), junk (junk.h5), a directory (dir.h5).
inline void make_cli_sandbox(const std::string& dir, const std::string& small_table) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::copy_file(small_table, fs::path(dir) / "t.h5", fs::copy_options::overwrite_existing, ec);  // optional
  std::ofstream(fs::path(dir) / "junk.h5") << "\x89HDF\r\n\x1a\n not really";
  fs::create_directory(fs::path(dir) / "dir.h5", ec);
}

/// Turns a fuzz input into argv for adhroll::cli::run: argv[0] = "adhroll", then the input split on
/// '\n' and '\0'. Returns false for inputs the target skips: more than 64 arguments, or an argument with
/// a '/' (no paths outside the sandbox). (`adhroll figures`, which writes files and runs gnuplot, is not
/// among the commands run() is given here: it answers "unknown command".)
/// The value after --table (or of --table=) is prefixed with the sandbox directory.
inline bool cli_args(const std::uint8_t* data, std::size_t size, const std::string& sandbox,
                     std::vector<std::string>& args) {
  args.assign(1, "adhroll");
  std::string cur;
  for (std::size_t i = 0; i < size; ++i) {
    const char ch = static_cast<char>(data[i]);
    if (ch == '\n' || ch == '\0') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  if (size > 0) args.push_back(cur);
  if (args.size() > 65) return false;
  for (std::size_t i = 1; i < args.size(); ++i)
    if (args[i].find('/') != std::string::npos) return false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--table" && i + 1 < args.size())
      args[i + 1] = sandbox + "/" + args[i + 1];
    else if (args[i].rfind("--table=", 0) == 0)
      args[i] = "--table=" + sandbox + "/" + args[i].substr(8);
  }
  return true;
}

/// True if `out` looks like the JSON object every command prints.
inline bool is_json_object(const std::string& out) { return !out.empty() && out.front() == '{' && out.back() == '}'; }

/// What adhroll::cli::run may print (its Output's text and json): a command's JSON object, or (for --help,
/// help and --version) some text.
inline bool is_valid_output(const std::string& text, bool json) { return json ? is_json_object(text) : !text.empty(); }

}  // namespace adhroll::fuzz
