#!/usr/bin/env python3
"""The code that docs/extending.md quotes is the code the tests compile.

A ```cpp block whose first line is `// examples/extending/<file>` quotes that file: the block's
other lines must appear in it, contiguous and verbatim. Every example file must be quoted at least
once and every quoted file must exist. Exit 1 names each block that no longer matches.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
DOC = ROOT / "docs" / "extending.md"
EXAMPLES = ROOT / "examples" / "extending"
BLOCK = re.compile(r"^```cpp\n(.*?)^```$", re.S | re.M)
SOURCE = re.compile(r"^// (examples/extending/[A-Za-z0-9_.]+)$")

failures = []
quoted = set()
blocks = 0
for match in BLOCK.finditer(DOC.read_text(encoding="utf-8")):
    lines = match.group(1).rstrip("\n").split("\n")
    source = SOURCE.match(lines[0])
    line_number = DOC.read_text(encoding="utf-8")[: match.start()].count("\n") + 1
    if source is None:
        failures.append(f"docs/extending.md:{line_number}: a C++ block that names no example file")
        continue
    blocks += 1
    path = ROOT / source.group(1)
    quoted.add(path.name)
    if not path.exists():
        failures.append(f"docs/extending.md:{line_number}: {source.group(1)} does not exist")
        continue
    excerpt = "\n".join(lines[1:]) + "\n"
    if excerpt not in path.read_text(encoding="utf-8"):
        failures.append(f"docs/extending.md:{line_number}: the quote is not in {source.group(1)}")

for path in sorted(EXAMPLES.iterdir()):
    if path.suffix in (".hpp", ".cpp") and path.name not in quoted:
        failures.append(f"examples/extending/{path.name} is not quoted in docs/extending.md")

if failures or blocks == 0:
    print("\n".join(failures) if failures else "docs/extending.md quotes no example")
    sys.exit(1)
print(f"{blocks} quotes of {len(quoted)} example files match")
