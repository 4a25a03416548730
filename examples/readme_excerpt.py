#!/usr/bin/env python3
"""Checks that README.md shows an example's excerpt verbatim: the lines between "// tour:begin" and
"// tour:end" of the example, dedented, under "#include <orient/orient.hpp>", as one cpp block.
usage: readme_excerpt.py EXAMPLE.cpp README.md"""
import sys
import textwrap

source, readme = open(sys.argv[1]).read(), open(sys.argv[2]).read()
begin, end = source.index("// tour:begin\n"), source.index("// tour:end")
body = textwrap.dedent(source[begin + len("// tour:begin\n"):source.rindex("\n", 0, end) + 1])
block = "```cpp\n#include <orient/orient.hpp>\n\n" + body + "```\n"
if block not in readme:
    print(f"README.md does not show the excerpt of {sys.argv[1]} verbatim; it should contain:\n{block}")
    sys.exit(1)
print("README.md shows the excerpt verbatim")
