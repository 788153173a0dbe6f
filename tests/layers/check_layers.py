#!/usr/bin/env python3
"""The include graph points one way: util <- platform <- physics <- integrate <- tables <- kinds <-
bake <- io <- recipe <- pipeline <- cli, tools. Fails (exit 1) naming every include of a file in the
same or a higher layer of another directory, and prints the edges between layers with their counts.
Usage: check_layers.py SOURCE_DIR"""
import collections, os, re, sys

ORDER = ["util", "platform", "physics", "integrate", "tables", "kinds", "bake", "io", "recipe", "pipeline", "cli", "tools"]
RANK = {name: i for i, name in enumerate(ORDER)}
# The public headers at the top of include/brdfbake/: errors.h is the base of every layer's
# bad-input error; pipeline.h is the pipeline's; brdfbake.h and version.h stand outside the layers.
TOP_LEVEL = {"errors.h": "util", "pipeline.h": "pipeline"}


def layer(path):
    """The layer of a repository path or an include path, or None."""
    for prefix in ("include/brdfbake/", "src/", "brdfbake/"):
        if path.startswith(prefix):
            path = path[len(prefix):]
    if path.startswith("tools/"):
        return "tools"
    top = path.split("/")[0]
    return TOP_LEVEL.get(top, top if top in RANK else None)


def main(root):
    edges, upward = collections.Counter(), []
    for base in ("include", "src", "tools"):
        for directory, _, files in os.walk(os.path.join(root, base)):
            for name in files:
                if not name.endswith((".h", ".cpp")):
                    continue
                path = os.path.relpath(os.path.join(directory, name), root)
                here = layer(path)
                if here is None:
                    continue
                with open(os.path.join(root, path)) as f:
                    includes = re.findall(r'#include "([^"]+)"', f.read())
                for included in includes:
                    there = layer(included)
                    if there is None or there == here:
                        continue
                    edges[(here, there)] += 1
                    if RANK[there] >= RANK[here]:
                        upward.append(f"{path} includes {included} ({here} -> {there})")
    for (a, b), n in sorted(edges.items(), key=lambda e: (RANK[e[0][0]], RANK[e[0][1]])):
        print(f"{a} -> {b}: {n}")
    for line in upward:
        print("upward:", line)
    return 1 if upward else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
