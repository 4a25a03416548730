#!/usr/bin/env python3
"""Checks that every internal link of a generated HTML site resolves: each href / src that is not
an external URL must name an existing file, and its #fragment an element id (or <a name>) in
that file. Links in the tree view's JavaScript data (navtreedata.js, <file>_8hpp.js ...) are checked
the same way, except that Doxygen's tree sends a file's members to that file's page, which lists
them (a summary row, <tr class="memitem:ANCHOR">) while their documentation is on the namespace
page: such a row counts as the anchor for the tree's links, and an enum's row for the links to its
enumerators (Doxygen's enumerator anchors are the enum's anchor followed by the enumerator's). usage: doc_links.py HTML_DIR   (exit 1 and a list of the broken links if any)."""
import html.parser
import pathlib
import re
import sys
import urllib.parse


class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.anchors = set()
        self.summary_rows = set()
        self.links = []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name"):
            if a.get(key) and (key == "id" or tag == "a"):
                self.anchors.add(a[key])
        for cls in a.get("class", "").split():
            if cls.startswith("memitem:"):
                self.summary_rows.add(cls[len("memitem:"):])
        for key in ("href", "src"):
            if a.get(key):
                self.links.append((a[key], self.getpos()[0]))


def is_external(url):
    return re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", url) is not None and not url.startswith("file:")


def main():
    root = pathlib.Path(sys.argv[1]).resolve()
    pages = {}
    for p in root.rglob("*.html"):
        parser = Page()
        parser.feed(p.read_text(encoding="utf-8", errors="replace"))
        pages[p.resolve()] = parser
    # The tree view's data: ["title", "page.html#anchor", ...] entries in *.js files.
    js_links = []
    for p in root.rglob("*.js"):
        for m in re.finditer(r'"([A-Za-z0-9_.\-]+\.html(?:#[A-Za-z0-9_\-]+)?)"', p.read_text(errors="replace")):
            js_links.append((p.resolve(), m.group(1), -1))
    broken = []
    checked = 0
    targets = [(page, url, line) for page, parser in pages.items() for url, line in parser.links]
    for page, url, line in targets + js_links:
        if is_external(url) or url.startswith("javascript:") or url.startswith("mailto:"):
            continue
        parts = urllib.parse.urlsplit(url)
        path = urllib.parse.unquote(parts.path)
        target = page if path == "" else (page.parent / path).resolve()
        checked += 1
        if not target.exists():
            broken.append(f"{page.relative_to(root)}:{line}: {url}: no file {path}")
            continue
        if parts.fragment and target.suffix == ".html":
            if target not in pages:
                broken.append(f"{page.relative_to(root)}:{line}: {url}: outside the site")
            elif parts.fragment not in pages[target].anchors and not (
                    line == -1 and (parts.fragment in pages[target].summary_rows
                                    or parts.fragment[:33] in pages[target].summary_rows)):
                broken.append(f"{page.relative_to(root)}:{line}: {url}: no anchor #{parts.fragment}")
    for b in sorted(set(broken)):
        print(b)
    print(f"doc_links: {len(pages)} pages, {checked} internal links, {len(set(broken))} broken")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
