#!/usr/bin/env bash
# fuzz/run.sh TARGET SECONDS [RUNS]: fuzzes build/fuzz/fuzz_TARGET (built by the fuzz preset) for at
# most SECONDS seconds and RUNS executions (default: no limit), on one core. TARGET is table_image or
# cli_args. New corpus entries go to build/fuzz/corpus-run/TARGET, findings to build/fuzz/artifacts/.
# Exit status: 0 if nothing was found, else libFuzzer's (non-zero). See fuzz/README.md.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: fuzz/run.sh table_image|cli_args SECONDS [RUNS]}
secs=${2:?usage: fuzz/run.sh table_image|cli_args SECONDS [RUNS]}
runs=${3:--1}
case "$target" in
  table_image) seeds=build/fuzz/fuzz/corpus/table_image; max_len=600000 ;;  # the seed tables are 180 and 550 KB
  cli_args) seeds=fuzz/corpus/cli_args; max_len=1024 ;;
  *) echo "fuzz/run.sh: unknown target '$target'" >&2; exit 1 ;;
esac
work=build/fuzz/corpus-run/$target
mkdir -p "$work" build/fuzz/artifacts
# HDF5 trusts size fields: a corrupt file can ask for a 60 GB buffer. glibc's malloc refuses it and the
# load fails cleanly (exit 2 in the release build); under ASan, let malloc return null the same way.
export ASAN_OPTIONS="allocator_may_return_null=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$PWD/fuzz/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
# -timeout=60: a valid query can take seconds under ASan (N = 8e6 asperities at rho/R = 0.8: ~1.1 million
# interact, and the load inverse sums them a few hundred times: 3.7 s in the release build, 11 s here).
# FUZZ_SEED=N: a fixed seed (with RUNS instead of a time limit, the run is then reproducible, as in CI).
if [ -n "${FUZZ_SEED:-}" ]; then extra_seed=(-seed="$FUZZ_SEED"); else extra_seed=(); fi
# FUZZ_KEEP_GOING=1: fork mode with one worker, which saves each finding and carries on (for long runs).
extra=()
if [ "${FUZZ_KEEP_GOING:-0}" = 1 ]; then extra=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1); fi
exec "build/fuzz/fuzz_$target" -max_total_time="$secs" -runs="$runs" -max_len="$max_len" -timeout=60 \
  -rss_limit_mb=2048 -malloc_limit_mb=131072 -print_final_stats=1 "${extra_seed[@]}" "${extra[@]}" \
  -artifact_prefix="build/fuzz/artifacts/$target-" "$work" "$seeds"
