#!/usr/bin/env bash
# Builds the API reference (Doxygen, target `docs`) with warnings as errors, then checks it as a
# reader would: the pages a reader starts from exist (index, the conventions page first among the
# pages, the file list, a header's page, a function with its parameters), headless Chromium renders
# the index and a function page to screenshots (written next to the site, not blank) and its DOM
# shows the tree view filled in by the site's JavaScript, and every internal link and anchor
# resolves (tools/check/doc_links.py).
# Debian 12 packages: doxygen, chromium.   usage: tools/check/docs.sh [BUILD_DIR]  (build/docs)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-build/docs}
cmake -S . -B "$out" -DORIENT_BUILD_TESTS=OFF -DORIENT_BUILD_EXAMPLES=OFF -DORIENT_BUILD_BENCHMARKS=OFF \
  -DORIENT_BUILD_TOOLS=OFF -DORIENT_DOCS_WARN_AS_ERROR=FAIL_ON_WARNINGS >/dev/null
if ! cmake --build "$out" --target docs; then
  echo "docs: Doxygen warnings (they are errors):"
  cat "$out/docs/warnings.log"
  exit 1
fi
if [[ -s $out/docs/warnings.log ]]; then
  cat "$out/docs/warnings.log"
  echo "docs: warnings above"
  exit 1
fi
mkdir -p "$out"
html=$(cd "$out" && pwd)/docs/html
fail() {
  echo "docs: $*"
  exit 1
}

# The pages a reader starts from.
for page in index.html pages.html files.html namespaceorient.html md_docs_conventions.html slerp_8hpp.html; do
  [[ -f $html/$page ]] || fail "missing page $page"
done
# The conventions come first among the pages (after the main page itself).
first=$(grep -o 'href="md_docs_[a-z_]*\.html"' "$html/pages.html" | head -1)
[[ $first == 'href="md_docs_conventions.html"' ]] || fail "first page is $first, not the conventions"
# One function, documented in full: slerp's entry has its parameters and its return value.
grep -q 'memname.*slerp' "$html/namespaceorient.html" || fail "no slerp entry in namespaceorient.html"
python3 - "$html/namespaceorient.html" <<'PY' || fail "slerp's documentation lacks its parameters or return value"
import re, sys
text = open(sys.argv[1], encoding="utf-8").read()
# Each member's documentation is one <div class="memitem"> block; find slerp(a, b, t)'s.
items = re.split(r'<div class="memitem">', text)
ok = [i for i in items if re.search(r'<td class="memname">.*orient::slerp\s*</td>', i)
      and 'Parameters' in i and 'Returns' in i and 'shortest' in i]
sys.exit(0 if ok else 1)
PY

# What a browser shows. Chromium runs without its sandbox (CI runs as root) and with a virtual time
# budget, so the tree view's scripts run before the screenshot.
browser=${ORIENT_DOCS_BROWSER:-chromium}
slerp_anchor=$(grep -o 'href="namespaceorient.html#[a-f0-9]*">slerp</a>' "$html/namespaceorient.html" | head -1 |
  sed 's/.*#\([a-f0-9]*\)".*/\1/')
[[ -n $slerp_anchor ]] || fail "no link to slerp's documentation"
shoot() { # url png
  "$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars --virtual-time-budget=5000 \
    --window-size=1280,1400 --screenshot="$2" "$1" >/dev/null 2>&1 || fail "chromium failed on $1"
  local size
  size=$(stat -c %s "$2")
  # A blank 1280x1400 page compresses to a few kB; rendered text is tens of kB.
  ((size > 30000)) || fail "screenshot $2 looks blank ($size bytes)"
  echo "docs: screenshot $2 ($size bytes)"
}
shoot "file://$html/index.html" "$out/docs/index.png"
shoot "file://$html/namespaceorient.html#$slerp_anchor" "$out/docs/slerp.png"
dom=$("$browser" --headless --no-sandbox --disable-gpu --virtual-time-budget=5000 --dump-dom \
  "file://$html/index.html" 2>/dev/null)
grep -q 'id="nav-tree-contents"' <<<"$dom" || fail "the tree view did not render"
grep -q 'conventions' <<<"$dom" || fail "the rendered index does not link the conventions"

python3 tools/check/doc_links.py "$html"
echo "docs: ok ($html/index.html)"
