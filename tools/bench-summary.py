#!/usr/bin/env python3
"""Markdown tables from the JSON files that tools/gpu-bench.sh writes (docs/benchmarks.md).

  tools/bench-summary.py DIR                 one row per chain run: total, bound, x bound, frame
  tools/bench-summary.py DIR --base BASEDIR  the same with the baseline build's total beside it
  tools/bench-summary.py DIR --passes NAME   the per-pass table of one file (NAME without .json)
  tools/bench-summary.py DIR --probe         the copy probe's variants, fastest first

Only the standard library, so it runs with any python3 (here and on the device machine).
"""
import argparse
import json
import os
import sys


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        print(f"skipped {path}: {e}", file=sys.stderr)
        return None


def chain_files(folder):
    return sorted(n[:-5] for n in os.listdir(folder)
                  if n.endswith(".json") and n != "copy_probe.json")


def first_run(doc):
    # The first run is the chain as planned; --baselines adds the forced-mode runs after it.
    return doc["runs"][0] if doc and doc.get("runs") else None


def bound_ms(doc, run):
    if "bound_ms" in run:
        return run["bound_ms"]
    total_bytes = sum(p["bytes"] for p in run["passes"])
    return total_bytes / (doc["copy_gbps"] * 1e6) if doc.get("copy_gbps") else 0.0


def summary(folder, base):
    head = "| run | total ms | bound ms | x bound | frame ms | copy GB/s |"
    rule = "| --- | ---: | ---: | ---: | ---: | ---: |"
    if base:
        head += " baseline total ms | new / baseline |"
        rule += " ---: | ---: |"
    print(head)
    print(rule)
    for name in chain_files(folder):
        doc = load(os.path.join(folder, name + ".json"))
        run = first_run(doc)
        if not run:
            continue
        b = bound_ms(doc, run)
        row = (f"| {name} | {run['total_ms']:.4f} | {b:.4f} | "
               f"{run['total_ms'] / b if b else 0:.2f} | {run['frame_ms']:.4f} | "
               f"{doc.get('copy_gbps', 0):.0f} |")
        if base:
            other = first_run(load(os.path.join(base, name + ".json"))
                              if os.path.exists(os.path.join(base, name + ".json")) else None)
            if other:
                row += f" {other['total_ms']:.4f} | {run['total_ms'] / other['total_ms']:.2f}x |"
            else:
                row += " - | - |"
        print(row)


def passes(folder, name):
    doc = load(os.path.join(folder, name + ".json"))
    if not doc:
        return
    copy = doc.get("copy_gbps", 0)
    print(f"Copy baseline: {copy:.0f} GB/s ({doc.get('renderer', '?')})\n")
    for run in doc["runs"]:
        print(f"{run['label']}: total {run['total_ms']:.4f} ms, frame {run['frame_ms']:.4f} ms\n")
        print("| pass | size | mode | ms | GB/s | x bound |")
        print("| --- | --- | --- | ---: | ---: | ---: |")
        for p in run["passes"]:
            x = p["median_ms"] / (p["bytes"] / (copy * 1e6)) if copy and p["bytes"] else 0
            print(f"| {p['name']} | {p['size'][0]}x{p['size'][1]} | {p['mode']} | "
                  f"{p['median_ms']:.4f} | {p['gbps']:.0f} | {x:.2f} |")
        print()


def probe(folder):
    doc = load(os.path.join(folder, "copy_probe.json"))
    if not doc:
        return
    print(f"{doc['renderer']}\n")
    for size in doc["sizes"]:
        print(f"{size['width']}x{size['height']}:\n")
        print("| variant | ms | GB/s | exact |")
        print("| --- | ---: | ---: | --- |")
        for r in sorted(size["rows"], key=lambda r: r["ms"]):
            print(f"| {r['variant']} | {r['ms']:.4f} | {r['gbps']:.0f} | {r['exact']} |")
        print()


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("--base")
    ap.add_argument("--passes")
    ap.add_argument("--probe", action="store_true")
    a = ap.parse_args()
    if a.probe:
        probe(a.dir)
    elif a.passes:
        passes(a.dir, a.passes)
    else:
        summary(a.dir, a.base)


if __name__ == "__main__":
    main()
