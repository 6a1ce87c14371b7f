#!/usr/bin/env python3
"""Writes the key tables of docs/scene-format.md and docs/rendering.md from the scene schema.

usage: scene-format-tables.py BUCKETDEM [--check]

The schema is `BUCKETDEM keys` on the shipped scenes (every key the readers ask for, with its
type, default, range, unit and meaning as the code records them). A table in a page is the block

    <!-- scene keys: NAME NAME ... -->
    ...
    <!-- end scene keys -->

holding the keys whose first part (before the first `.` or `[`) is one of the NAMEs. Without
--check the blocks are rewritten; with it the script exits 1 when a block differs from the
schema, and in both cases when a key is in no block or a block holds none.
"""
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
PAGES = [ROOT / "docs" / "scene-format.md", ROOT / "docs" / "rendering.md"]
SCENES = [ROOT / "scenes" / "base.yaml", ROOT / "scenes" / "small-dig.yaml"]
BLOCK = re.compile(r"(<!-- scene keys: ([^>]*?) -->\n)(.*?)(<!-- end scene keys -->)", re.S)


def schema(bucketdem):
    out = subprocess.run([bucketdem, "keys", *map(str, SCENES)], check=True, capture_output=True, text=True).stdout
    lines = out.splitlines()
    header, rows = lines[:2], lines[2:]
    return header, [(re.match(r"\| `([^`]*)`", row).group(1), row) for row in rows]


def first_part(key):
    return re.split(r"[.\[]", key, maxsplit=1)[0]


def main():
    if len(sys.argv) not in (2, 3) or (len(sys.argv) == 3 and sys.argv[2] != "--check"):
        sys.exit(__doc__.splitlines()[2])
    check = len(sys.argv) == 3
    header, rows = schema(sys.argv[1])
    placed = set()
    failed = False
    for page in PAGES:
        text = page.read_text()

        def table(match):
            nonlocal failed
            names = match.group(2).split()
            chosen = [row for key, row in rows if first_part(key) in names]
            if not chosen:
                print(f"{page.name}: the block for {' '.join(names)} holds no key of the schema")
                failed = True
            placed.update(key for key, _ in rows if first_part(key) in names)
            return match.group(1) + "\n".join(header + chosen) + "\n" + match.group(4)

        new = BLOCK.sub(table, text)
        if new != text:
            if check:
                print(f"{page.relative_to(ROOT)}: a key table differs from the schema "
                      f"(run scripts/scene-format-tables.py build/bucketdem)")
                failed = True
            else:
                page.write_text(new)
                print(f"wrote the key tables of {page.relative_to(ROOT)}")
    for key, _ in rows:
        if key not in placed:
            print(f"{key}: in no key table (add its first part to a <!-- scene keys: ... --> block)")
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
