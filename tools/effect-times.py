#!/usr/bin/env python3
"""Every effect's GPU time alone, from the `effects` part of tools/gpu-bench.sh.

  tools/effect-times.py DIR                    a Markdown table (for docs/benchmarks.md)
  tools/effect-times.py DIR --pages --run TEXT  also writes the time into each docs/effects page

DIR holds effect_NAME_WxH.json (one `fxgraph bench --json` run per effect and size). A page gets
its figures between the markers <!-- effect-times --> and <!-- /effect-times -->, placed first
under its "## Time" heading; a paragraph that said only "not yet measured" is dropped, since the
figures replace it. Only the standard library, so it runs with any python3.
"""
import argparse
import json
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SIZES = ("1920x1080", "3840x2160")
BEGIN, END = "<!-- effect-times -->", "<!-- /effect-times -->"
UNMEASURED = re.compile(r"^H100 times? at 1080p and 4K: not (yet )?measured"
                        r"( here \(the lead measures GPU numbers\))?\.\n", re.M)


def read_runs(folder):
    """{effect: {size: (ms, passes, x bound)}} and the renderer's name: ms is the sum
    of the effect's pass medians, x bound that over the sum of their bandwidth bounds."""
    found, renderer = {}, ""
    for name in sorted(os.listdir(folder)):
        m = re.fullmatch(r"effect_(.+)_(\d+x\d+)\.json", name)
        if not m:
            continue
        try:
            with open(os.path.join(folder, name)) as f:
                data = json.load(f)
        except (OSError, ValueError) as e:
            print(f"skipped {name}: {e}", file=sys.stderr)
            continue
        # An effect that reads scene buffers ran on a scene: its scene pass is not its cost.
        passes = [p for p in data["runs"][0]["passes"] if p["name"] != "scene"]
        ms = sum(p["median_ms"] for p in passes)
        bound = sum(p["median_ms"] / p["x_bound"] for p in passes if p.get("x_bound"))
        found.setdefault(m.group(1), {})[m.group(2)] = (
            ms, len(passes), ms / bound if bound else 0.0)
        renderer = data.get("renderer", renderer)
    return found, renderer


def table(found):
    rows = ["| effect | passes | 1080p ms | 4K ms | 4K x bound |", "| --- | ---: | ---: | ---: | ---: |"]
    for effect, by_size in sorted(found.items()):
        hd, uhd = by_size.get(SIZES[0]), by_size.get(SIZES[1])
        cells = [f"{hd[0]:.3f}" if hd else "-", f"{uhd[0]:.3f}" if uhd else "-",
                 f"{uhd[2]:.1f}" if uhd else "-"]
        passes = (uhd or hd)[1]
        rows.append(f"| [{effect}](effects/{effect}.md) | {passes} | " + " | ".join(cells) + " |")
    return "\n".join(rows)


def page_block(by_size, run):
    parts = [f"{by_size[s][0]:.3f} ms at {'1080p' if s == SIZES[0] else '4K'}"
             for s in SIZES if s in by_size]
    return (f"{BEGIN}\nAlone at its defaults (rgba16f noise in, rgba16f out), the sum of its passes'"
            f" median GPU times: {', '.join(parts)}. {run}; every effect in"
            f" [benchmarks.md](../benchmarks.md#every-effect-alone).\n{END}\n")


def write_page(effect, by_size, run):
    path = os.path.join(ROOT, "docs", "effects", effect + ".md")
    if not os.path.exists(path):
        return False
    with open(path) as f:
        text = f.read()
    text = re.sub(re.escape(BEGIN) + r".*?" + re.escape(END) + r"\n\n?", "", text, flags=re.S)
    head = text.find("## Time\n\n")
    if head < 0:
        print(f"{path}: no '## Time' section", file=sys.stderr)
        return False
    body = head + len("## Time\n\n")
    rest = UNMEASURED.sub("", text[body:], count=1).lstrip("\n")
    text = text[:body] + page_block(by_size, run) + ("\n" + rest if rest else "")
    with open(path, "w") as f:
        f.write(text)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--pages", action="store_true", help="write each effect's page too")
    ap.add_argument("--run", default="", help="the run: card, date, commit (for the pages)")
    args = ap.parse_args()
    found, renderer = read_runs(args.dir)
    if not found:
        sys.exit(f"no effect_*.json in {args.dir}")
    print(f"Renderer: {renderer}\n")
    print(table(found))
    if args.pages:
        written = [e for e, s in sorted(found.items()) if write_page(e, s, args.run or renderer)]
        print(f"\nwrote {len(written)} pages", file=sys.stderr)


if __name__ == "__main__":
    main()
