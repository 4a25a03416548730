#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz build for a bounded time, one after another, each on a copy
# of its committed seed corpus (fuzz/corpus/<target>/) in a temporary directory, so the repository
# stays clean. Fails on any crash, sanitizer report, FUZZ_CHECK, timeout or out-of-memory, and
# prints per target the executions per second and total executions (libFuzzer's final stats).
#
#   fuzz/run_fuzzers.sh <build-dir> [seconds per target, default 20] [target ...]
#
# Reproducers of failures are kept in <build-dir>/fuzz-artifacts/ (run: <build-dir>/fuzz/<target> file).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:?usage: run_fuzzers.sh <build-dir> [seconds] [target ...]}"
seconds="${2:-20}"
shift $(( $# >= 2 ? 2 : 1 ))
build="$(cd "$build" && pwd)"
targets=("$@")
if ((${#targets[@]} == 0)); then
  for exe in "$build"/fuzz/fuzz_*; do [[ -x "$exe" && -f "$exe" ]] && targets+=("$(basename "$exe")"); done
fi
((${#targets[@]})) || { echo "run_fuzzers: no fuzz_* executables in $build/fuzz (cmake --build --preset fuzz)"; exit 1; }

artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

failed=()
printf '%-22s %12s %14s %8s\n' target "execs/s" "total execs" result >"$work/summary"
for t in "${targets[@]}"; do
  name="${t#fuzz_}"
  mkdir -p "$work/$name"
  [[ -d "$here/corpus/$name" ]] && cp -r "$here/corpus/$name/." "$work/$name/"
  log="$work/$name.log"
  echo "=== $t: ${seconds} s"
  rc=0
  "$build/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$artifacts/$t-" "$work/$name" >"$log" 2>&1 || rc=$?
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)"
  rate="$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)"
  if ((rc != 0)) || grep -qE 'ERROR: (AddressSanitizer|UndefinedBehaviorSanitizer|libFuzzer)|runtime error:|FUZZ_CHECK failed' "$log"; then
    failed+=("$t")
    echo "--- $t FAILED (exit $rc); log tail:"
    grep -A1 -E "FUZZ_CHECK|runtime error|ERROR:|SUMMARY|Test unit written" "$log" | head -20 || true
    tail -5 "$log"
    printf '%-22s %12s %14s %8s\n' "$t" "${rate:-?}" "${execs:-?}" FAIL >>"$work/summary"
  else
    printf '%-22s %12s %14s %8s\n' "$t" "${rate:-?}" "${execs:-?}" ok >>"$work/summary"
  fi
done
echo
cat "$work/summary"
if ((${#failed[@]})); then
  echo "run_fuzzers: FAILED: ${failed[*]} (reproducers in $artifacts)"
  exit 1
fi
echo "run_fuzzers: all ${#targets[@]} targets clean, ${seconds} s each"
