#!/usr/bin/env bash
# Builds orient's packages with CPack (cmake/packaging.cmake) and checks them the way a user gets
# them: the .deb installed into this machine with dpkg, tests/package/consumer configured with a
# plain find_package(orient) (no CMAKE_PREFIX_PATH: found under /usr), built, run, the version CMake
# found checked against orient/version.hpp, orient.pc found by pkg-config without PKG_CONFIG_PATH;
# then dpkg -r and every file of the package checked gone (an EXIT trap removes the package even when
# a step fails). The .tar.gz is extracted and the consumer built against it too.
# Needs root (dpkg -i); CI runs as root. Refuses to run if orient is already installed in /usr.
# Usage: tools/release/check_deb.sh <build-dir>   (e.g. build/deb; wiped first)
set -euo pipefail
cd "$(dirname "$0")/../.."
src=$PWD
say() { echo "deb: $*"; }
die() {
  echo "deb: FAILED: $*" >&2
  exit 1
}
(($# == 1)) || die "usage: tools/release/check_deb.sh <build-dir>"
[[ $(id -u) == 0 ]] || die "needs root, for dpkg -i and dpkg -r"
cxx=${CXX:-g++}
package=liborient-dev
is_installed() { [[ $(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true) == *"ok installed" ]]; }
version=$(sed -n 's/^#define ORIENT_VERSION_STRING "\(.*\)"$/\1/p' include/orient/version.hpp)
[[ -n $version ]] || die "no ORIENT_VERSION_STRING in include/orient/version.hpp"
if is_installed; then
  die "$package is already installed; remove it first (dpkg -r $package)"
fi
for p in /usr/include/orient /usr/share/cmake/orient /usr/share/pkgconfig/orient.pc; do
  [[ ! -e $p ]] || die "$p exists already (an orient installed some other way?); not overwriting it"
done
# Nothing from the environment may point find_package or pkg-config elsewhere.
unset CMAKE_PREFIX_PATH PKG_CONFIG_PATH orient_DIR orient_ROOT

rm -rf "$1"
mkdir -p "$1"
build=$(cd "$1" && pwd)

say "configure a packaging build (no tests, examples, benchmarks or tools) in $build/package"
cmake -S "$src" -B "$build/package" -DCMAKE_CXX_COMPILER="$cxx" -DORIENT_BUILD_TESTS=OFF \
  -DORIENT_BUILD_EXAMPLES=OFF -DORIENT_BUILD_BENCHMARKS=OFF -DORIENT_BUILD_TOOLS=OFF >"$build/configure.log" 2>&1 || {
  cat "$build/configure.log"
  die "configure failed"
}
for generator in DEB TGZ; do
  say "cpack -G $generator"
  (cd "$build/package" && cpack -G "$generator" >"$build/cpack-$generator.log" 2>&1) || {
    cat "$build/cpack-$generator.log"
    die "cpack -G $generator failed"
  }
done
deb=$build/package/${package}_${version}_all.deb
tgz=$build/package/orient-$version.tar.gz
[[ -f $deb ]] || die "no $deb"
[[ -f $tgz ]] || die "no $tgz"
for field in Package:$package Version:$version Architecture:all Section:libdevel; do
  got=$(dpkg-deb -f "$deb" "${field%%:*}")
  [[ $got == "${field#*:}" ]] || die "$deb: ${field%%:*} is '$got', not '${field#*:}'"
done
say "$(basename "$deb"): $(dpkg-deb -f "$deb" Package Version Architecture Section | tr '\n' ' ')"
dpkg-deb -c "$deb" >"$build/contents.txt"  # (not piped into grep -q, which would close the pipe early)
grep -q '\./usr/include/orient/version\.hpp$' "$build/contents.txt" || die "$deb has no /usr/include/orient/version.hpp"

# consumer NAME CMAKE-ARGS...: configures, builds and runs tests/package/consumer (find_package
# mode, C++17, -Werror); prints where orient was found.
consumer() {
  local name=$1 dir=$build/consumer-$1
  shift
  cmake -S "$src/tests/package/consumer" -B "$dir" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_STANDARD=17 \
    -DCMAKE_CXX_STANDARD_REQUIRED=ON -DCMAKE_CXX_EXTENSIONS=OFF -DORIENT_MODE=find_package "$@" \
    >"$dir.log" 2>&1 || {
    cat "$dir.log"
    die "consumer ($name): configure failed"
  }
  found_dir=$(sed -n 's/^orient_DIR:PATH=//p' "$dir/CMakeCache.txt")
  cmake --build "$dir" >>"$dir.log" 2>&1 || {
    cat "$dir.log"
    die "consumer ($name): build failed"
  }
  local run
  run=$("$dir/consumer") || die "consumer ($name) failed: $run"
  [[ $run == "orient $version consumer: ok" ]] || die "consumer ($name) said '$run'"
  say "consumer ($name): orient_DIR=$found_dir: $run"
}

installed=0
remove() {
  if ((installed)); then
    say "dpkg -r $package (cleanup)"
    dpkg -r "$package" >/dev/null || echo "deb: could not remove $package: run dpkg -r $package" >&2
    installed=0
  fi
}
trap remove EXIT

say "dpkg -i $(basename "$deb")"
installed=1
dpkg -i "$deb" >"$build/dpkg-install.log" 2>&1 || {
  cat "$build/dpkg-install.log"
  die "dpkg -i failed"
}
dpkg-query -L "$package" >"$build/files.txt"
say "installed $(wc -l <"$build/files.txt") paths"

consumer deb
[[ $found_dir == /usr/share/cmake/orient ]] || die "find_package found orient in $found_dir, not in /usr/share/cmake/orient"

pc_version=$(pkg-config --modversion orient) || die "pkg-config does not find orient"
[[ $pc_version == "$version" ]] || die "pkg-config --modversion orient is $pc_version, not $version"
pkg-config --exact-version="$version" orient || die "pkg-config --exact-version=$version orient failed"
# shellcheck disable=SC2046  # the flags are words
"$cxx" -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror $(pkg-config --cflags orient) \
  tests/package/consumer/main.cpp -o "$build/pc_consumer" || die "building with pkg-config's flags failed"
[[ $("$build/pc_consumer") == "orient $version consumer: ok" ]] || die "the pkg-config consumer failed"
say "pkg-config: orient $pc_version, cflags '$(pkg-config --cflags orient)', consumer ok"

say "dpkg -r $package"
dpkg -r "$package" >"$build/dpkg-remove.log" 2>&1 || {
  cat "$build/dpkg-remove.log"
  die "dpkg -r failed"
}
installed=0
left=()
while IFS= read -r path; do
  [[ -f $path || -L $path ]] && left+=("$path")
done <"$build/files.txt"
((${#left[@]} == 0)) || die "files left after dpkg -r: ${left[*]}"
[[ ! -e /usr/include/orient ]] || die "/usr/include/orient is still there after dpkg -r"
if is_installed; then
  die "$package still installed"
fi
say "removed: none of the package's files is left"

say "extract $(basename "$tgz")"
mkdir -p "$build/tgz"
tar -xzf "$tgz" -C "$build/tgz"
root=$build/tgz/orient-$version
[[ -f $root/include/orient/version.hpp ]] || die "$tgz has no orient-$version/include/orient/version.hpp"
consumer tgz -DCMAKE_PREFIX_PATH="$root"
[[ $found_dir == "$root/share/cmake/orient" ]] || die "find_package found orient in $found_dir, not in the extracted tree"
pc_version=$(PKG_CONFIG_PATH=$root/share/pkgconfig pkg-config --modversion orient)
[[ $pc_version == "$version" ]] || die "the .tar.gz's orient.pc says $pc_version"
# orient.pc is relocatable (its prefix is ${pcfiledir}/../..): its flags find the extracted headers
# (the only orient headers on this machine now: /usr/include/orient is gone, checked above).
tgz_cflags=$(PKG_CONFIG_PATH=$root/share/pkgconfig pkg-config --cflags orient)
# shellcheck disable=SC2086  # the flags are words
"$cxx" -std=c++17 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror $tgz_cflags \
  tests/package/consumer/main.cpp -o "$build/pc_consumer_tgz" || die "building with the .tar.gz's orient.pc failed"
[[ $("$build/pc_consumer_tgz") == "orient $version consumer: ok" ]] || die "the .tar.gz pkg-config consumer failed"
say "pkg-config (tgz): orient $pc_version, cflags '$tgz_cflags'"
say "ok: $(basename "$deb") installs, is found by find_package and pkg-config, and removes cleanly; $(basename "$tgz") works where it is extracted"
