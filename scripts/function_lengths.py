#!/usr/bin/env python3
"""Lists the C++ functions longer than --max lines (their bodies, braces included) under the
given folders; exits 1 when there is one. A textual check, not a parser: comments and string
literals are blanked, then every '{' that follows a parameter list ')' (with optional
qualifiers, a trailing return type or a constructor's initialiser list) opens a function body;
lambdas and control statements are skipped, so a lambda's lines count toward its enclosing
function. Used by the test house.NoFunctionOver60Lines (issue 23's rule for sim/,
coordination/, components/ and apps/).

Usage: scripts/function_lengths.py [--max N] FOLDER...
"""
import argparse
import os
import re
import sys

CONTROL = re.compile(r"\b(if|for|while|switch|catch|return|sizeof|decltype|alignof|noexcept)\s*$")
BODY_START = re.compile(
    r"\)\s*(const\s*)?(noexcept\s*)?(override\s*)?(final\s*)?(->\s*[\w:<>,\s\*&]+?)?\s*"
    r"(:[^;{}]*?)?\{")


def blank_comments_and_strings(source):
    """The source with comments and literals emptied, keeping every newline."""
    out, i, n = [], 0, len(source)
    while i < n:
        if source.startswith("//", i):
            j = source.find("\n", i)
            i = n if j < 0 else j
        elif source.startswith("/*", i):
            j = source.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * source.count("\n", i, j))
            i = j
        elif source.startswith('R"', i) and re.match(r'R"([^(\s]*)\(', source[i:]):
            delimiter = re.match(r'R"([^(\s]*)\(', source[i:]).group(1)
            end = source.find(")" + delimiter + '"', i)
            j = n if end < 0 else end + len(delimiter) + 2
            out.append('""' + "\n" * source.count("\n", i, j))
            i = j
        elif source[i] in "\"'":
            quote, j = source[i], i + 1
            while j < n and source[j] != quote:
                j += 2 if source[j] == "\\" else 1
            out.append(quote + quote)
            i = j + 1
        else:
            out.append(source[i])
            i += 1
    return "".join(out)


def opening_parenthesis(text, close):
    depth = 0
    for j in range(close, -1, -1):
        if text[j] == ")":
            depth += 1
        elif text[j] == "(":
            depth -= 1
            if depth == 0:
                return j
    return -1


def matching_brace(text, start):
    depth = 0
    for k in range(start, len(text)):
        if text[k] == "{":
            depth += 1
        elif text[k] == "}":
            depth -= 1
            if depth == 0:
                return k
    return len(text) - 1


def functions(path):
    """(lines, name, first line) of every function body in the file."""
    with open(path, encoding="utf-8", errors="replace") as f:
        text = blank_comments_and_strings(f.read())
    found = []
    for match in BODY_START.finditer(text):
        open_paren = opening_parenthesis(text, match.start())
        if open_paren < 0:
            continue
        before = text[max(0, open_paren - 200):open_paren]
        name = re.search(r"([~\w:]+|operator\S+)\s*$", before)
        if not name or CONTROL.search(before) or re.search(r"\]\s*$", before):
            continue  # a call, a control statement or a lambda
        start = match.end() - 1
        first = text.count("\n", 0, start) + 1
        last = text.count("\n", 0, matching_brace(text, start)) + 1
        found.append((last - first + 1, name.group(1), first))
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max", type=int, default=60)
    parser.add_argument("folders", nargs="+")
    args = parser.parse_args()
    long_ones = []
    for folder in args.folders:
        for directory, _, files in os.walk(folder):
            for name in sorted(files):
                if name.endswith((".cpp", ".hpp")):
                    path = os.path.join(directory, name)
                    for lines, function, line in functions(path):
                        if lines > args.max:
                            long_ones.append((lines, f"{path}:{line}", function))
    for lines, where, function in sorted(set(long_ones), reverse=True):
        print(f"{where}: {function} is {lines} lines (at most {args.max})")
    return 1 if long_ones else 0


if __name__ == "__main__":
    sys.exit(main())
