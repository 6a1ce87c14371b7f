#!/usr/bin/env python3
"""Lists the C++ functions under the given folders whose definition is longer than a limit.

usage: long-functions.py [--limit N] [--allow FILE] FOLDER...

A function's length runs from the first line of its declaration to its closing brace, lambdas and
local classes included. The scan strips comments, string literals and preprocessor lines, then
matches braces: a brace at namespace or class scope whose header holds a parameter list opens a
function. Exits 1 when a function not named in the allow-list (lines of `path:function`, `#`
comments) is over the limit, and when an allow-list entry no longer names a long function.
"""
import argparse
import pathlib
import re
import sys

SOURCE_SUFFIXES = {".cpp", ".h", ".hpp", ".cc"}
SCOPE_KEYWORDS = re.compile(r"\b(namespace|class|struct|union|enum)\b")
NAME_BEFORE_PARAMETERS = re.compile(r"([~\w:]+(?:operator\s*\S+?)?)\s*(?:<[^()]*>)?\s*$")


def strip_code(text):
    """Blanks comments, string and character literals and preprocessor lines, keeping newlines."""
    out = []
    i, n = 0, len(text)
    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":
            while i < n and text[i] != "\n":
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append("\n")
                    i += 2
                    continue
                i += 1
            continue
        if c == "/" and text.startswith("//", i):
            while i < n and text[i] != "\n":
                i += 1
            continue
        if c == "/" and text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append("\n" * text.count("\n", i, end))
            i = end
            continue
        if c == "R" and text.startswith('R"', i) and (i == 0 or not text[i - 1].isalnum()):
            open_paren = text.find("(", i)
            delimiter = ")" + text[i + 2:open_paren] + '"'
            end = text.find(delimiter, open_paren)
            end = n if end < 0 else end + len(delimiter)
            out.append('""' + "\n" * text.count("\n", i, end))
            i = end
            continue
        if c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator: 1'000
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
            continue
        out.append(c)
        if c == "\n":
            line_start = True
        elif not c.isspace():
            line_start = False
        i += 1
    return "".join(out)


def function_name(header):
    """The function's name in a definition's header, or None when the header opens no function."""
    flat = " ".join(header.split())
    if not flat or "(" not in flat or re.search(r"=\s*$|\breturn\b", flat):
        return None
    depth = 0
    for k, c in enumerate(flat):  # the first parenthesis at depth 0 outside template brackets
        if c == "<":
            depth += 1
        elif c == ">":
            depth = max(depth - 1, 0)
        elif c == "(" and depth == 0:
            match = NAME_BEFORE_PARAMETERS.search(flat[:k])
            if not match or SCOPE_KEYWORDS.search(flat[:k].split("<")[0]):
                return None
            return match.group(1)
    return None


def in_initialiser_list(header):
    """Whether a constructor's header ends inside its initialiser list, at a member's brace."""
    flat = " ".join(header.split())
    depth, close = 0, None
    for k, c in enumerate(flat):
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                close = k
                break
    if close is None:
        return False
    after = flat[close + 1:]
    return re.match(r"\s*(noexcept\s*)?:(?!:)", after) is not None and re.search(r"[\w>]\s*$", flat) is not None


def functions(code):
    """(name, first line, last line) of every function defined at namespace or class scope."""
    found = []
    line_of = [0] * (len(code) + 1)
    line = 1
    for k, c in enumerate(code):
        line_of[k] = line
        line += c == "\n"
    line_of[len(code)] = line

    def scan(start, end):
        header_start = start
        k = start
        while k < end:
            c = code[k]
            if c in ";}":
                header_start = k + 1
            elif c == "{":
                close = matching_brace(code, k)
                header = code[header_start:k]
                name = function_name(header)
                if name is not None and in_initialiser_list(header):
                    k = close + 1  # a member's brace initialiser, b_{a}: the body comes later
                    continue
                if name is not None:
                    first = header_start + (len(header) - len(header.lstrip()))
                    found.append((name, line_of[first], line_of[close]))
                elif SCOPE_KEYWORDS.search(header) or re.search(r'\bextern\b', header):
                    scan(k + 1, close)
                k = close
                header_start = k + 1
            k += 1

    scan(0, len(code))
    return found


def matching_brace(code, open_index):
    depth = 0
    for k in range(open_index, len(code)):
        if code[k] == "{":
            depth += 1
        elif code[k] == "}":
            depth -= 1
            if depth == 0:
                return k
    return len(code) - 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=int, default=120)
    parser.add_argument("--allow", type=pathlib.Path)
    parser.add_argument("--root", type=pathlib.Path, default=pathlib.Path.cwd(),
                        help="paths are printed relative to this folder")
    parser.add_argument("folders", nargs="+", type=pathlib.Path)
    args = parser.parse_args()

    allowed = set()
    if args.allow:
        for entry in args.allow.read_text().splitlines():
            entry = entry.split("#")[0].strip()
            if entry:
                allowed.add(entry)

    long_ones = []
    for folder in args.folders:
        for path in sorted(p for p in folder.rglob("*") if p.suffix in SOURCE_SUFFIXES):
            code = strip_code(path.read_text(encoding="utf-8", errors="replace"))
            relative = path.resolve().relative_to(args.root.resolve()).as_posix()
            for name, first, last in functions(code):
                length = last - first + 1
                if length > args.limit:
                    long_ones.append((length, f"{relative}:{name}", first))

    failed = False
    seen = set()
    for length, key, first in sorted(long_ones, reverse=True):
        seen.add(key)
        verdict = "allowed (geometry kernel)" if key in allowed else "over the limit"
        failed |= key not in allowed
        print(f"{length:5d} lines  {key} (line {first})  {verdict}")
    for key in sorted(allowed - seen):
        print(f"allow-list entry {key} is not a function over {args.limit} lines: remove it")
        failed = True
    if not long_ones:
        print(f"no function over {args.limit} lines")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
