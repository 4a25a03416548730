#!/usr/bin/env python3
"""Copies the generated summary tables into README.md, between its marker comments:
the accuracy summary from docs/accuracy.md (written by the accuracy_doc target) and the speed
ratios from docs/performance.md (written by tools/perf/render_performance.py). Run it after
regenerating either document; it never invents numbers. Standard library only.

usage: tools/update_readme.py
"""
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def first_table_after(text, heading):
    i = text.find(heading)
    if i < 0:
        sys.exit(f"heading {heading!r} not found")
    lines = text[i:].splitlines()
    table, started = [], False
    for line in lines[1:]:
        if line.startswith("|"):
            table.append(line)
            started = True
        elif started:
            break
    return "\n".join(table)


def replace_block(readme, name, content):
    pattern = re.compile(rf"(<!-- {name}:begin -->\n).*?(<!-- {name}:end -->)", re.S)
    if not pattern.search(readme):
        sys.exit(f"markers for {name} not found in README.md")
    return pattern.sub(lambda m: m.group(1) + content + "\n" + m.group(2), readme)


def main():
    readme_path = os.path.join(ROOT, "README.md")
    readme = open(readme_path).read()
    accuracy = open(os.path.join(ROOT, "docs", "accuracy.md")).read()
    readme = replace_block(readme, "accuracy-table", first_table_after(accuracy, "## Summary"))
    perf_path = os.path.join(ROOT, "docs", "performance.md")
    if os.path.exists(perf_path) and "<!-- performance-table:begin -->" in readme:
        perf = open(perf_path).read()
        readme = replace_block(readme, "performance-table", first_table_after(perf, "## All settings"))
    open(readme_path, "w").write(readme)
    print("README.md tables updated")


if __name__ == "__main__":
    main()
