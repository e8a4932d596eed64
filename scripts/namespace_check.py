#!/usr/bin/env python3
"""Checks that names follow folders (issue 23): a C++ file in FOLDER declares its code in
namespace icosa::FOLDER (slashes become ::), or in a `detail` namespace under it, and a
library declared in FOLDER/CMakeLists.txt is named icosa_FOLDER (slashes become _), or
icosa_FOLDER_SOMETHING for a second library of the folder. A namespace block of another
folder is allowed only for forward declarations (`class X;`, `struct X;`). Tests mirror the
folders: a test in tests/FOLDER may use its folder's namespace (or a `testing` namespace
under it) and no other of the project's code namespaces. Exits 1 and lists what disagrees.

Usage: scripts/namespace_check.py [FOLDER...]   (default: sim coordination components apps)
"""
import os
import re
import sys

CODE_LAYERS = ("sim", "coordination", "components", "apps")
# Namespaces that are not folders of code: generated topic types and test helpers.
NON_FOLDER = ("icosa::msg", "icosa::testing", "icosa::cli_testing", "icosa::bench")
BLOCK = re.compile(r"^namespace\s+(icosa(?:::\w+)*)\s*\{(.*?)^\}", re.M | re.S)
FORWARD_ONLY = re.compile(r"^(\s*((class|struct)\s+\w+\s*;|//[^\n]*))*\s*$")
LIBRARY = re.compile(r"icosa_add_library\(\s*(\w+)")


def folder_namespace(folder):
    return "icosa::" + folder.replace("/", "::")


def code_folder(path):
    """The folder whose namespace a file's code belongs to: its own, or for a test the folder
    it mirrors; None for files outside the code layers."""
    parts = path.split("/")[:-1]
    if parts[:1] == ["tests"]:
        parts = parts[1:]
    if not parts or parts[0] not in CODE_LAYERS:
        return None
    return "/".join(parts)


def namespace_problems(path, text):
    folder = code_folder(path)
    if folder is None:
        return []
    own = folder_namespace(folder)
    is_test = path.startswith("tests/")
    allowed = {own, own + "::detail"} | ({own + "::testing"} if is_test else set())
    problems = []
    for block in BLOCK.finditer(text):
        name, body = block.group(1), block.group(2)
        if name in allowed or name in NON_FOLDER or FORWARD_ONLY.match(body):
            continue
        line = text.count("\n", 0, block.start()) + 1
        problems.append(f"{path}:{line}: namespace {name} in a file of {folder}/ (expected {own})")
    return problems


def library_problems(path, text):
    folder = os.path.dirname(path)
    expected = "icosa_" + folder.replace("/", "_")
    return [
        f"{path}: library {name} (expected {expected} or {expected}_...)"
        for name in LIBRARY.findall(text)
        if name != expected and not name.startswith(expected + "_")
    ]


def main(folders):
    problems = []
    for top in folders:
        for root, dirs, files in os.walk(top):
            dirs[:] = sorted(d for d in dirs if d != "node_modules")
            for name in sorted(files):
                path = os.path.join(root, name)
                if name.endswith((".hpp", ".cpp")):
                    problems += namespace_problems(path, open(path, encoding="utf-8").read())
                elif name == "CMakeLists.txt" and not path.startswith("tests/"):
                    problems += library_problems(path, open(path, encoding="utf-8").read())
    for problem in problems:
        print(problem)
    print(f"{len(problems)} names that do not follow their folders")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:] or list(CODE_LAYERS)))
