// libFuzzer target: arbitrary argument vectors for the `adhroll` tool, through adhroll::cli::run (the
// same function main() calls). The input is split on '\n' and '\0' into argv[1..]; argv[0] = "adhroll".
//
// Expected: JSON text, or adhroll::Error. A bug: any other exception (uncaught, so libFuzzer reports
// it), a crash or sanitizer report, or output that is not a JSON object.
//
// Sandbox: a fresh temporary directory holds a small valid table (t.h5), junk (junk.h5) and a
// directory (dir.h5). Inputs with an argument containing '/' are skipped, and the value after --table
// (or of --table=) is prefixed with that directory, so --table only ever reaches files there. The
// `figures` command (it writes files and runs gnuplot) is skipped.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "adhroll/error.hpp"
#include "commands.hpp"

namespace fs = std::filesystem;

namespace {
std::string g_sandbox;  // no trailing '/'
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // No chdir: libFuzzer reads and writes its corpus directories by the paths it was given.
  char tmpl[] = "/tmp/adhroll-fuzz-cli.XXXXXX";
  if (!::mkdtemp(tmpl)) std::abort();
  g_sandbox = tmpl;
  std::error_code ec;
  fs::copy_file(ADHROLL_FUZZ_SMALL_TABLE, fs::path(g_sandbox) / "t.h5", ec);  // a missing seed is not fatal
  std::ofstream(fs::path(g_sandbox) / "junk.h5") << "\x89HDF\r\n\x1a\n not really";
  fs::create_directory(fs::path(g_sandbox) / "dir.h5");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args{"adhroll"};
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
  if (args.size() > 64) return 0;  // argument vectors this long only slow the search down
  for (std::size_t i = 1; i < args.size(); ++i)
    if (args[i].find('/') != std::string::npos) return 0;  // sandbox: no paths outside the work dir
  if (args.size() > 1 && args[1] == "figures") return 0;    // writes files and runs gnuplot
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--table" && i + 1 < args.size()) args[i + 1] = g_sandbox + "/" + args[i + 1];
    else if (args[i].rfind("--table=", 0) == 0) args[i] = "--table=" + g_sandbox + "/" + args[i].substr(8);
  }

  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  try {
    const std::string out = adhroll::cli::run(static_cast<int>(args.size()), argv.data());
    if (out.empty() || out.front() != '{' || out.back() != '}') {
      std::fprintf(stderr, "fuzz_cli_args: BUG: output is not a JSON object: %.200s\n", out.c_str());
      std::abort();
    }
  } catch (const adhroll::Error&) {
    // Bad input, reported as the policy says.
  }
  return 0;
}
