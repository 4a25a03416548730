#!/usr/bin/env bash
# Generates the single header (tools/release/single_header.py) and checks that code compiles and
# runs against it ALONE: examples/quickstart.cpp and tests/package/consumer/main.cpp are copied into
# an empty directory next to orient_all.hpp, their `#include <orient/orient.hpp>` rewritten to the
# line users of the single header write, `#include "orient_all.hpp"`, and built with no -I at all,
# with g++ and clang++ (-std=c++17 and the project's warnings as errors), once with -ffast-math,
# with -fno-exceptions -fno-rtti, and in C++20; each program is run and must exit 0.
# Usage: tools/release/check_single_header.sh [build-dir]   (default build/single-header; the
#        header is left at <build-dir>/orient_all.hpp)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-build/single-header}
mkdir -p "$out"
out=$(cd "$out" && pwd)
alone=$out/alone
rm -rf "$alone"
mkdir -p "$alone"

echo "single header: generating $out/orient_all.hpp"
python3 tools/release/single_header.py "$out/orient_all.hpp"
if grep -nE '^\s*#\s*include\s+"' "$out/orient_all.hpp"; then
  echo "single header: FAILED: the generated header still has quoted includes (above)" >&2
  exit 1
fi
cp "$out/orient_all.hpp" "$alone/"

# The sources, with the one include of the library rewritten; nothing else of orient may remain.
rewrite() {
  local from=$1 to=$2
  sed 's|^#include <orient/orient.hpp>$|#include "orient_all.hpp"|' "$from" >"$alone/$to"
  if [[ $(grep -c '^#include "orient_all.hpp"$' "$alone/$to") != 1 ]] || grep -q 'include <orient/' "$alone/$to"; then
    echo "single header: FAILED: $from does not include exactly <orient/orient.hpp> once" >&2
    exit 1
  fi
}
rewrite examples/quickstart.cpp quickstart.cpp
rewrite tests/package/consumer/main.cpp consumer.cpp
# The header twice (#pragma once) and the version, in every configuration below.
cat >"$alone/twice.cpp" <<'EOF'
#include "orient_all.hpp"
#include "orient_all.hpp"

#include <cstdio>
#include <cstring>

int main() {
  std::printf("orient_all.hpp: orient %s, %s\n", orient::version_string, orient::configuration_name());
  return std::strcmp(orient::version_string, ORIENT_VERSION_STRING) == 0 ? 0 : 1;
}
EOF

warnings=(-Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Werror)
count=0
# build NAME COMPILER FLAGS... -- SOURCES...: compiles each source into its own program and runs it.
build() {
  local name=$1 cxx=$2
  shift 2
  local flags=()
  while [[ $1 != -- ]]; do
    flags+=("$1")
    shift
  done
  shift
  for source in "$@"; do
    local exe=$alone/${source%.cpp}-$name
    echo "single header: $cxx ${flags[*]} $source"
    (cd "$alone" && "$cxx" "${flags[@]}" "${warnings[@]}" "$source" -o "$exe")
    local rc=0
    "$exe" >"$exe.log" 2>&1 || rc=$?
    if ((rc)); then
      cat "$exe.log"
      echo "single header: FAILED: $exe exited with status $rc" >&2
      exit 1
    fi
    sed 's/^/    /' "$exe.log"
    count=$((count + 1))
  done
}
programs=(quickstart.cpp consumer.cpp twice.cpp)
start=$SECONDS
build gcc g++ -std=c++17 -O2 -- "${programs[@]}"
build clang clang++ -std=c++17 -O2 -- "${programs[@]}"
build gcc-fastmath g++ -std=c++17 -O2 -ffast-math -- quickstart.cpp consumer.cpp
build gcc-noexc g++ -std=c++17 -O2 -fno-exceptions -fno-rtti -- consumer.cpp twice.cpp
build clang-noexc clang++ -std=c++17 -O2 -fno-exceptions -fno-rtti -- consumer.cpp twice.cpp
build gcc-cxx20 g++ -std=c++20 -O2 -- twice.cpp
echo "single header: ok, $count programs built against $out/orient_all.hpp alone and run ($((SECONDS - start)) s)"
