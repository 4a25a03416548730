#!/usr/bin/env python3
"""Writes orient_all.hpp, the whole library in one header, for users who copy one file.

Usage: tools/release/single_header.py OUTPUT        (e.g. build/single-header/orient_all.hpp)

It is include/orient/orient.hpp with every `#include "..."` of orient's own headers replaced by that
header's text, each header once, at its first include (so a header's text comes after everything it
includes: dependency order), depth first from orient.hpp. Standard-library includes stay where they
are (one copy of each at file level; those inside a #if, as in config.hpp, stay inside it). Every
`#pragma once` goes but one, at the top, under a comment naming the version (orient/version.hpp)
and saying that the file is generated. What orient.hpp leaves out stays out: io.hpp (printing),
glm.hpp and eigen.hpp (which need GLM and Eigen); users of those use include/ (docs/release.md).

The output is a build artefact, not committed. tools/release/check_single_header.sh compiles code
against it alone. Fails (exit 1) if a quoted include is conditional (inside #if: inlining it once
would change its meaning), names a missing header, or if anything quoted is left in the output.
"""
import pathlib
import re
import sys

root = pathlib.Path(__file__).resolve().parents[2] / "include" / "orient"
quoted = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
system = re.compile(r"^\s*#\s*include\s+<([^>]+)>")
pragma_once = re.compile(r"^\s*#\s*pragma\s+once\b")
opens = re.compile(r"^\s*#\s*(if|ifdef|ifndef)\b")
closes = re.compile(r"^\s*#\s*endif\b")


def fail(message):
    print(f"single_header: {message}", file=sys.stderr)
    sys.exit(1)


def version():
    text = (root / "version.hpp").read_text()
    m = re.search(r'^#define ORIENT_VERSION_STRING "([^"]+)"', text, re.M)
    if not m:
        fail("no ORIENT_VERSION_STRING in include/orient/version.hpp")
    return m.group(1)


done = set()  # headers already inlined (paths relative to include/orient)
system_seen = set()  # standard headers already included at file level
order = []  # the inlined headers, in order, for the summary line


def inline(header, out):
    rel = header.relative_to(root).as_posix()
    done.add(rel)
    depth = 0
    out.append(f"// ---- orient/{rel} " + "-" * max(4, 90 - len(rel)) + "\n")
    for n, line in enumerate(header.read_text().splitlines(keepends=True), 1):
        if pragma_once.match(line):
            continue
        if opens.match(line):
            depth += 1
        elif closes.match(line):
            depth -= 1
        m = quoted.match(line)
        if m:
            if depth:
                fail(f"{rel}:{n}: a conditional include of {m.group(1)}; the generator cannot inline it")
            target = (header.parent / m.group(1)).resolve()
            if not target.is_file() or root not in target.parents:
                fail(f"{rel}:{n}: {m.group(1)} is not a header under include/orient")
            if target.relative_to(root).as_posix() not in done:
                inline(target, out)
            continue
        m = system.match(line)
        if m and depth == 0:
            if m.group(1) in system_seen:
                continue
            system_seen.add(m.group(1))
        out.append(line if line.endswith("\n") else line + "\n")
    if depth:
        fail(f"{rel}: unbalanced #if / #endif")
    order.append(rel)


def main():
    if len(sys.argv) != 2:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        sys.exit(2)
    output = pathlib.Path(sys.argv[1])
    v = version()
    body = []
    inline(root / "orient.hpp", body)
    left = [line for line in body if quoted.match(line)]
    if left:
        fail(f"quoted includes left in the output: {left}")
    left_out = sorted(h.relative_to(root).as_posix() for h in root.rglob("*.hpp")
                      if h.relative_to(root).as_posix() not in done)
    head = [
        f"// orient {v}: header-only C++17 rotation math, the whole library in one header.\n",
        "//\n",
        "// GENERATED FILE, do not edit: tools/release/single_header.py wrote it from include/orient/\n",
        f"// (orient.hpp and the {len(order) - 1} headers it includes, each once, in dependency order).\n",
        "// Use: copy this file into your project and write  #include \"orient_all.hpp\"\n",
        f"// Not in it, as not in orient.hpp: {', '.join(left_out)} (use include/orient/ for those).\n",
        "// Licence: MIT (the LICENSE file of orient). Documentation: README.md and docs/ of orient.\n",
        "#pragma once\n",
        "\n",
    ]
    output.parent.mkdir(parents=True, exist_ok=True)
    output.write_text("".join(head + body))
    print(f"single_header: wrote {output} (orient {v}, {len(order)} headers, {sum(1 for _ in body)} lines; "
          f"left out: {', '.join(left_out)})")


main()
