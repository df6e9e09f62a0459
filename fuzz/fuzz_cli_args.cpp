// libFuzzer target: arbitrary argument vectors for the `adhroll` tool, through adhroll::cli::run (the
// function main() calls). The input is split on '\n' and '\0' into argv[1..] (entry_points.hpp, shared
// with the Catch2 replay of saved findings).
//
// Expected: a JSON object, or adhroll::Error. A bug: any other exception (uncaught, so libFuzzer
// reports it), a crash or sanitizer report, or output that is not a JSON object.
//
// Sandbox: --table only ever reaches a temporary directory holding a small valid table (t.h5), junk
// (junk.h5) and a directory (dir.h5); the `figures` command is skipped (see cli_args()).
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
    const std::string out = adhroll::cli::run(static_cast<int>(args.size()), argv.data()).text;
    if (!adhroll::fuzz::is_json_object(out)) {
      std::fprintf(stderr, "fuzz_cli_args: BUG: output is not a JSON object: %.200s\n", out.c_str());
      std::abort();
    }
  } catch (const adhroll::Error&) {
    // Bad input, reported as the policy says.
  }
  return 0;
}
