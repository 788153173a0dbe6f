# SPDX-License-Identifier: MIT
# Writes the project of README.md's "Using brdfbake from another project" into DIR: each fenced
# block there whose first line names a file ("# CMakeLists.txt", "// my_engine.cpp") becomes that
# file, and my_tool.cpp is the C++ block of "Library". Exits 1 unless examples/consumer holds the
# same files (each after its SPDX line; my_tool.cpp is a link to examples/library/main.cpp).
# Usage: readme_project.py SOURCE_DIR DIR
import os
import re
import sys

source, out = sys.argv[1], sys.argv[2]
readme = open(os.path.join(source, "README.md")).read()


def section(title):
    return readme.split("\n## " + title + "\n", 1)[1].split("\n## ", 1)[0]


files = {}
for block in re.findall(r"```(?:cmake|toml|cpp)\n(.*?)```\n", section("Using brdfbake from another project"), re.S):
    first = block.split("\n", 1)[0]
    name = re.fullmatch(r"(?:#|//) ([\w.]+)", first)
    if name:
        files[name.group(1)] = block
files["my_tool.cpp"] = re.search(r"```cpp\n(.*?)```\n", section("Library"), re.S).group(1)
expected = {"CMakeLists.txt", "tables.toml", "my_engine.cpp", "my_tool.cpp"}
if set(files) != expected:
    sys.exit(f"README.md's project has the files {sorted(files)}, not {sorted(expected)}")

os.makedirs(out, exist_ok=True)
stale = []
for name, text in files.items():
    open(os.path.join(out, name), "w").write(text)
    example = open(os.path.join(source, "examples", "consumer", name)).read()
    if example.split("\n", 1)[1] != text:  # without its SPDX line
        stale.append(name)
if stale:
    sys.exit(f"examples/consumer/{', '.join(stale)}: not the README's text")
