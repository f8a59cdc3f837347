#!/usr/bin/env python3
"""Writes a raw graph file of N full-screen passes in a row, for the load benchmark.

Pass i reads resource t(i-1) and writes t(i); the last writes 'output'. Every resource is
declared in 'resources', so the file has an object of N keys and an array of N passes: the two
shapes whose loading must stay linear in the file's size (docs/benchmarks.md, "Loading large
graph files").

  tools/make-long-graph.py 100000 > long.graph.json            # minified, one line
  tools/make-long-graph.py 100000 --indent > long.graph.json   # indented, one value a line
"""
import argparse
import json
import sys


def graph(n):
    resources = {f"t{i}": {"format": "rgba16f"} for i in range(1, n)}
    passes = []
    for i in range(1, n + 1):
        p = {"name": f"p{i}", "effect": "copy", "reads": [], "writes": []}
        p["reads"] = ["scene.color"] if i == 1 else [f"t{i - 1}"]
        p["writes"] = ["output"] if i == n else [f"t{i}"]
        passes.append(p)
    return {
        "description": f"{n} full-screen passes in a row.",
        "viewport": [1920, 1080],
        "imports": ["scene.color", "output"],
        "resources": resources,
        "passes": passes,
        "outputs": ["output"],
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("passes", type=int)
    ap.add_argument("--indent", action="store_true", help="one value a line, indented by 2")
    args = ap.parse_args()
    if args.passes < 1:
        ap.error("passes must be at least 1")
    if args.indent:
        json.dump(graph(args.passes), sys.stdout, indent=2)
    else:
        json.dump(graph(args.passes), sys.stdout, separators=(",", ":"))
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
