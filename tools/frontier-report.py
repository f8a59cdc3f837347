#!/usr/bin/env python3
"""The report section of docs/speed-vs-error.md from one run of tools/frontier.sh.

    tools/frontier-report.py DIR [--plots REL] [--run TEXT] [--errors-only] > section.md

DIR holds the `fxgraph frontier --json` outputs (one NAME.json per spec) and, when
tools/frontier-plot.py has run, NAME.png beside them. --plots is the plots' folder as the page
links it (the PNGs are copied there by hand or by the caller); --run is a line naming the
command, card, date and commit, printed above the summary.

The summary gives, per spec: the default setting, its time and display error; the fastest
setting within one 8-bit display step of the reference (1/255, the issue's bar); the speed-up
between them; and whether the default is on the Pareto front. --errors-only (a run on llvmpipe,
whose times are CPU wall time and say nothing of a GPU) leaves out every time, the speed-up and
the front, and lists the settings within one step instead.
"""
import argparse
import json
import pathlib


def ms(v):
    return "-" if v is None else f"{v:.3f}"


def num(v, digits=3):
    if v is None:
        return "exact"
    return f"{v:.{digits}g}"


def load(d):
    specs = []
    for p in sorted(pathlib.Path(d).glob("*.json")):
        try:
            specs.append((p.stem, json.loads(p.read_text())))
        except json.JSONDecodeError:
            print(f"<!-- {p.name}: not JSON, left out -->")
    return specs


def within_one_step(s):
    return s.get("max_steps") is not None and s["max_steps"] <= 1 and not s.get("non_finite")


def summary_row(name, spec):
    settings = spec["settings"]
    default = next((s for s in settings if s.get("default")), settings[0])
    ok = [s for s in settings if within_one_step(s)]
    fastest = min(ok, key=lambda s: s["total_ms"]) if ok else None
    speedup = (f"{default['total_ms'] / fastest['total_ms']:.2f}x"
               if fastest and fastest["total_ms"] > 0 else "-")
    return (f"| [{name}](#{name.replace('_', '-')}) | {default['label']} | "
            f"{ms(default['total_ms'])} | {default['max_steps']} | "
            f"{fastest['label'] if fastest else 'none'} | "
            f"{ms(fastest['total_ms']) if fastest else '-'} | {speedup} | "
            f"{'yes' if default.get('pareto') else 'no'} |")


def errors_row(name, spec):
    settings = spec["settings"]
    default = next((s for s in settings if s.get("default")), settings[0])
    ok = [s["label"] for s in settings if within_one_step(s)]
    return (f"| [{name}](#{name.replace('_', '-')}) | {default['label']} | "
            f"{default['max_steps']} | {'; '.join(ok) if ok else 'none'} |")


def section(name, spec, plots, errors_only=False):
    out = [f"### {name}", "", spec.get("description", ""), ""]
    w, h = spec.get("size", ["?", "?"])
    out.append(f"Reference: {spec['reference']}. Size {w}x{h}, {spec.get('frames', '?')} "
               f"timed frames, on "
               f"{spec.get('renderer', '?')}; display error {spec.get('display', '?')}"
               + ("." if errors_only else f"; front by {spec.get('metric', '?')}."))
    out.append("")
    if plots:
        out += [f"![{name}: time against error]({plots}/{name}.png)", ""]
    time_head, time_rule = ("", "") if errors_only else (" time ms |", " ---: |")
    out.append(f"| setting |{time_head} max abs | RMSE | PSNR dB | max steps | > 1 step | SSIM "
               "| marks |")
    out.append(f"| --- |{time_rule} ---: | ---: | ---: | ---: | ---: | ---: | --- |")
    for s in spec["settings"]:
        marks = [m for m, on in (("front", s.get("pareto") and not errors_only),
                                 ("default", s.get("default")),
                                 ("reference", s.get("reference"))) if on]
        t = "" if errors_only else f" {ms(s['total_ms'])} |"
        out.append(f"| {s['label']} |{t} {num(s['max_abs'])} | "
                   f"{num(s['rmse'])} | {num(s['psnr_db'], 4)} | {s['max_steps']} | "
                   f"{100 * s['over_one_step']:.1f}% | {s['ssim']:.5f} | {', '.join(marks)} |")
    out.append("")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dir")
    ap.add_argument("--plots", default="")
    ap.add_argument("--run", default="")
    ap.add_argument("--errors-only", action="store_true")
    a = ap.parse_args()
    specs = load(a.dir)
    if a.run:
        print(a.run + "\n")
    if a.errors_only:
        print("| spec | default | its max steps | settings within 1 step |")
        print("| --- | --- | ---: | --- |")
        for name, spec in specs:
            print(errors_row(name, spec))
    else:
        print("| spec | default | time ms | its max steps | fastest within 1 step | time ms | "
              "speed-up | default on the front |")
        print("| --- | --- | ---: | ---: | --- | ---: | ---: | --- |")
        for name, spec in specs:
            print(summary_row(name, spec))
    print()
    for name, spec in specs:
        print(section(name, spec, a.plots, a.errors_only))


if __name__ == "__main__":
    main()
