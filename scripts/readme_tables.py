#!/usr/bin/env python3
"""Puts generated Markdown tables into the README.

  scripts/readme_tables.py README.md TABLES.md [TABLES.md ...]

Each table of the TABLES files (a header row, a |---| row and its rows, as
`hexcmap table --markdown` and scripts/reparam_tables.py print them)
replaces the table of README.md whose header row is the same, keeping that
table's indentation.  A table whose header the README does not have, or has
twice, is an error: nothing is written then.
"""
import os
import sys


def tables(lines):
    """(start, end, header) of each table in `lines` (end exclusive)."""
    found, i = [], 0
    while i < len(lines):
        if lines[i].lstrip().startswith("|") and i + 1 < len(lines) and lines[i + 1].lstrip().startswith("|---"):
            j = i + 2
            while j < len(lines) and lines[j].lstrip().startswith("|") and not (
                    j + 1 < len(lines) and lines[j + 1].lstrip().startswith("|---")):
                j += 1
            found.append((i, j, lines[i].strip()))
            i = j
        else:
            i += 1
    return found


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    readme = sys.argv[1]
    with open(readme) as f:
        lines = f.read().split("\n")
    new = {}
    for path in sys.argv[2:]:
        with open(path) as f:
            rows = f.read().split("\n")
        for start, end, header in tables(rows):
            new[header] = [r.strip() for r in rows[start:end]]
    targets = tables(lines)
    for header in new:
        n = sum(1 for t in targets if t[2] == header)
        if n != 1:
            sys.exit(f"{readme}: {n} tables with the header {header}")
    for start, end, header in reversed(targets):
        if header in new:
            indent = lines[start][: len(lines[start]) - len(lines[start].lstrip())]
            lines[start:end] = [indent + r for r in new[header]]
    with open(readme + ".tmp", "w") as f:
        f.write("\n".join(lines))
    os.replace(readme + ".tmp", readme)
    print(f"{readme}: {len(new)} tables replaced")


if __name__ == "__main__":
    main()
