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
# clang-tidy analyses every database entry of a file it is given, so a source compiled twice is
# analysed twice. The database it reads keeps one entry per distinct way a source is compiled:
# entries that differ only in their object file or include paths (the mixed-ISA test's two link
# orders, the demo's sources in the demo and in its adapter test) are one; the benchmarks' -march=native copies are dropped (their
# baseline entries analyse the same source, and tests/mixed_isa/probe_avx2.cpp analyses the
# headers' AVX2/FMA paths). Entries that differ in macros (tests/fast_math_test.cpp's three parts)
# all stay.
python3 - "$build/compile_commands.json" "$build/tidy-db" <<'PY'
import json, os, shlex, sys
entries = json.load(open(sys.argv[1]))
def words(e):
    return shlex.split(e["command"]) if "command" in e else list(e["arguments"])
def key(e):
    # What decides the code clang-tidy sees: the macros, the target and language options. Include
    # paths and the object file differ between targets that compile one source the same way.
    return e["file"], tuple(w for w in words(e) if w.startswith(("-D", "-U", "-m", "-f", "-std", "-O"))
                            and not w.startswith("-DORIENT_BENCH_FLAGS="))
native = lambda e: "-march=native" in words(e)
baseline = {e["file"] for e in entries if not native(e)}
seen, out = set(), []
for e in entries:
    k = key(e)
    if (native(e) and e["file"] in baseline) or k in seen:
        continue
    seen.add(k)
    out.append(e)
os.makedirs(sys.argv[2], exist_ok=True)
json.dump(out, open(os.path.join(sys.argv[2], "compile_commands.json"), "w"), indent=1)
print(f"tidy: {len(out)} of {len(entries)} database entries are distinct")
PY
"$runner" -p "$build/tidy-db" -quiet -j "$(nproc)" "^($PWD/(tests|examples|bench|tools)/|$build_abs/tests/headers/cxx17/)" \
  > "$build/clang-tidy.log" 2>&1 || { grep -E 'error:|warning:' "$build/clang-tidy.log" | sort -u | head -100; echo "tidy: findings above (full log $build/clang-tidy.log)"; exit 1; }
echo "tidy: clean"
