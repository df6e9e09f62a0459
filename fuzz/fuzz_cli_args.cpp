// libFuzzer target: arbitrary argument vectors for the `adhroll` tool, through adhroll::cli::Tool::run (what
// main() calls; one parser is kept for the whole run). The input is split on '\n' and '\0' into argv[1..]
// (entry_points.hpp, shared with the Catch2 replay of saved findings).
//
// Expected: a JSON object (help text for --help, help and --version), or adhroll::Error. A bug: any other exception
// (uncaught, so libFuzzer reports it), a crash or sanitizer report, or output that is not a JSON object.
//
// Sandbox: --table only ever reaches a temporary directory holding a small valid table (t.h5), junk
// (junk.h5) and a directory (dir.h5). The fuzzed command set is the query commands' (no `figures`: it is
// added by the adhroll executable alone, so nothing here writes files or runs gnuplot).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "entry_points.hpp"

namespace {
std::string g_sandbox;
}

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // No chdir: libFuzzer reads and writes its corpus directories by the paths it was given.
  char tmpl[] = "/tmp/adhroll-fuzz-cli.XXXXXX";
  if (!::mkdtemp(tmpl)) std::abort();
  g_sandbox = tmpl;
  adhroll::fuzz::make_cli_sandbox(g_sandbox, ADHROLL_FUZZ_SMALL_TABLE);
  std::atexit([] {  // every process (fork mode starts many) removes its own sandbox
    std::error_code ec;
    std::filesystem::remove_all(g_sandbox, ec);
  });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args;
  if (!adhroll::fuzz::cli_args(data, size, g_sandbox, args)) return 0;
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  try {
    static adhroll::cli::Tool tool;  // the query commands; its parser is built once
    const adhroll::cli::Output out = tool.run(static_cast<int>(args.size()), argv.data());
    if (!adhroll::fuzz::is_valid_output(out.text, out.json)) {
      std::fprintf(stderr, "fuzz_cli_args: BUG: output is not a JSON object (or help text): %.200s\n",
                   out.text.c_str());
      std::abort();
    }
  } catch (const adhroll::Error&) {
    // Bad input, reported as the policy says.
  }
  return 0;
}
