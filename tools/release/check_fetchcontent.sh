#!/usr/bin/env bash
# Runs the README's FetchContent example as it is written: tests/package/fetchcontent/CMakeLists.txt
# (the README shows that file's text) is configured, built and run against a file:// clone of this
# checkout's committed tree, with ORIENT_GIT_REPOSITORY (the one line a user changes) pointing at
# the clone and GIT_TAG the release tag v<version>. The tag is created in the clone if the checkout
# has none (CI clones main without tags). Also checks that the snippet's GIT_TAG is v<version of
# orient/version.hpp> (a version bump must update it) and, once README.md names the snippet's file,
# that README.md shows its text verbatim.
# Usage: tools/release/check_fetchcontent.sh [build-dir]   (default build/fetchcontent)
set -euo pipefail
cd "$(dirname "$0")/../.."
src=$PWD
out=${1:-build/fetchcontent}
snippet_dir=tests/package/fetchcontent
snippet=$snippet_dir/CMakeLists.txt
say() { echo "fetchcontent: $*"; }
die() {
  echo "fetchcontent: FAILED: $*" >&2
  exit 1
}

version=$(sed -n 's/^#define ORIENT_VERSION_STRING "\(.*\)"$/\1/p' include/orient/version.hpp)
[[ -n $version ]] || die "no ORIENT_VERSION_STRING in include/orient/version.hpp"
tag=v$version
grep -qE "^  GIT_TAG $tag\$" "$snippet" || die "$snippet does not say GIT_TAG $tag (orient/version.hpp is $version)"

if grep -q "$snippet" README.md; then
  python3 - "$snippet" <<'EOF' || die "README.md names $snippet but does not show its text verbatim"
import sys
text = open(sys.argv[1]).read()
sys.exit(0 if text in open("README.md").read() else 1)
EOF
  say "README.md shows $snippet verbatim"
else
  say "NOTE: README.md does not name $snippet yet, so its snippet is not compared"
fi

rm -rf "$out"
mkdir -p "$out"
out=$(cd "$out" && pwd)
if ! git diff --quiet HEAD -- 2>/dev/null; then
  say "NOTE: the checkout has uncommitted changes; the clone (and so this check) has the committed tree only"
fi
say "git clone file://$src $out/orient"
git clone --quiet "file://$src" "$out/orient"
[[ $(git -C "$out/orient" rev-parse HEAD) == $(git rev-parse HEAD) ]] || die "the clone's HEAD is not this checkout's HEAD"
if git -C "$out/orient" rev-parse -q --verify "refs/tags/$tag" >/dev/null; then
  say "the clone has tag $tag already ($(git -C "$out/orient" rev-parse --short "$tag^{commit}"))"
else
  git -C "$out/orient" tag "$tag"
  say "created tag $tag in the clone, at HEAD ($(git -C "$out/orient" rev-parse --short HEAD))"
fi

url=file://$out/orient
say "configure $snippet with -DORIENT_GIT_REPOSITORY=$url"
cmake -S "$snippet_dir" -B "$out/build" -DORIENT_GIT_REPOSITORY="$url" -DCMAKE_CXX_COMPILER="${CXX:-g++}" \
  -DCMAKE_BUILD_TYPE=Release >"$out/configure.log" 2>&1 || {
  cat "$out/configure.log"
  die "configure failed"
}
fetched=$out/build/_deps/orient-src
[[ -d $fetched/.git ]] || die "FetchContent did not clone orient into $fetched"
[[ $(git -C "$fetched" rev-parse HEAD) == $(git -C "$out/orient" rev-parse "$tag^{commit}") ]] ||
  die "the fetched tree is not at $tag"
[[ $(git -C "$fetched" remote get-url origin) == "$url" ]] || die "FetchContent cloned from somewhere else"
say "fetched $tag from $url (shallow: $(git -C "$fetched" rev-parse --is-shallow-repository))"
cmake --build "$out/build" >"$out/build.log" 2>&1 || {
  cat "$out/build.log"
  die "build failed"
}
# orient as a subproject defines no tests, examples or helper targets of its own.
for d in tests examples bench tools fuzz; do
  [[ ! -e $out/build/_deps/orient-build/$d ]] || die "orient configured its $d/ inside the example project"
done
run=$("$out/build/my_app") || die "my_app failed: $run"
echo "    $run"
[[ $run == "orient $version: "* ]] || die "my_app did not report orient $version"
say "ok: the README's FetchContent example builds and runs against $tag"
