#!/usr/bin/env python3
"""Every repository path the documentation and the code's comments name exists.

A path is a word with at least one '/' that ends in a source or document extension (`src/...`,
`docs/reference/panda.md`, `tests/ros/teaching_protocol.cpp`); it is looked up from the
repository's root and from the folders a text usually abbreviates (src/, tests/, ...). Paths of a
run's output, of the build, of system headers and of placeholders are not the repository's and
are skipped. Exit 1 lists every path that points nowhere, with the file that names it.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
SEARCH_ROOTS = ["", "src/", "apps/", "tests/", "docs/", "web/", "fuzz/", "cmake/", "examples/"]
PATH = re.compile(
    r"(?<![A-Za-z0-9_./$-])((?:[A-Za-z0-9_.-]+/)+[A-Za-z0-9_.-]+\.(?:hpp|cpp|md|yaml|mjs|js|py|sh|cmake))\b")
# Not files of this repository: run outputs, build trees, system and third-party headers,
# placeholders, and a cmake file that is generated from its .in template.
SKIP_PREFIXES = ("out/", "build/", "DIR/", "USER/", "/", "http", "usr/", "opt/", "include/",
                 "nlohmann/", "opencv2/", "Eigen/", "CLI/", "ros/", "experiments/A2.yaml")
SKIP_SUFFIXES = ("ilosaConfig.cmake",)


def texts():
    for pattern in ("README.md", "docs/*.md", "third_party_notes/*.md", "src/**/*.hpp",
                    "src/**/*.cpp", "apps/**/*.hpp", "apps/**/*.cpp", "tests/**/*.cpp",
                    "tests/**/*.hpp", "scripts/*.sh", "bench/**/*.cpp", "examples/**/*.hpp",
                    "examples/**/*.cpp"):
        yield from ROOT.glob(pattern)


def exists(path, named_in):
    if any((ROOT / root / path).exists() for root in SEARCH_ROOTS):
        return True
    return (named_in.parent / path).exists()


missing = []
for text in texts():
    for match in PATH.finditer(text.read_text(encoding="utf-8", errors="replace")):
        path = match.group(1)
        if path.startswith(SKIP_PREFIXES) or path.endswith(SKIP_SUFFIXES) or "<" in path:
            continue
        if not exists(path, text):
            missing.append(f"{text.relative_to(ROOT)}: {path}")
for line in sorted(set(missing)):
    print("names a path that does not exist:", line)
print(f"doc paths: {len(set(missing))} missing")
sys.exit(1 if missing else 0)
