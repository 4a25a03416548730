#!/usr/bin/env bash
# clang-tidy 14 (.clang-tidy at the top) over every translation unit of the project's own targets:
# tests, the per-header compile checks (so each public header is analysed), examples, benchmarks
# and tools. Usage: tools/check/tidy.sh <build-dir configured with CMAKE_EXPORT_COMPILE_COMMANDS>
# (the `tidy` configure preset is one).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/tidy}
[[ -f $build/compile_commands.json ]] || { echo "tidy: no $build/compile_commands.json (cmake --preset tidy)"; exit 2; }
runner=$(command -v run-clang-tidy-14 || command -v run-clang-tidy)
# The project's sources, and the generated one-header translation units in C++17 (the C++20 copies
# add nothing for clang-tidy). The package-test consumer is a separate project, not in the database.
build_abs=$(cd "$build" && pwd)
"$runner" -p "$build" -quiet -j "$(nproc)" "^($PWD/(tests|examples|bench|tools)/|$build_abs/tests/headers/cxx17/)" \
  > "$build/clang-tidy.log" 2>&1 || { grep -E 'error:|warning:' "$build/clang-tidy.log" | sort -u | head -100; echo "tidy: findings above (full log $build/clang-tidy.log)"; exit 1; }
echo "tidy: clean ($(grep -c '"file"' "$build/compile_commands.json") translation units)"
