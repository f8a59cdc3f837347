#!/usr/bin/python3
"""Plots `fxgraph frontier --json` output: time against error, the Pareto front, the default.

  tools/frontier-plot.py RESULT.json OUT.png [--metric rmse|max_abs|max_steps|ssim]

The metric defaults to the one the spec chose for its front. Errors of 0 (the self-reference)
are drawn at the bottom of the axis, marked "exact". Needs Debian's python3-matplotlib
(/usr/bin/python3; the pyenv python3 on PATH lacks it).
"""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {
    "rmse": "RMSE, linear light",
    "max_abs": "max absolute error, linear light",
    "max_steps": "max error in 8-bit display steps",
    "ssim": "1 - SSIM of display luma",
}


def value(row, metric):
    v = row.get(metric)
    if metric == "ssim":
        return 1.0 - v
    return float("inf") if v is None else float(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("result")
    ap.add_argument("out")
    ap.add_argument("--metric")
    a = ap.parse_args()
    with open(a.result) as f:
        doc = json.load(f)
    metric = a.metric or doc.get("metric", "rmse")
    rows = doc["settings"]
    errors = [value(r, metric) for r in rows]
    positive = [e for e in errors if 0 < e < float("inf")]
    floor = min(positive) / 4 if positive else 1e-6
    times = [r["total_ms"] for r in rows]
    shown = [e if e > 0 else floor for e in errors]

    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=110)
    front = sorted((t, e) for t, e, r in zip(times, shown, rows) if r["pareto"])
    if front:
        ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="#999",
                zorder=1, label="Pareto front")
    for t, e, r in zip(times, shown, rows):
        style = dict(marker="*", s=160, color="#d62728") if r["default"] else dict(
            marker="o", s=40, color="#1f77b4" if r["pareto"] else "#aaa")
        ax.scatter([t], [e], zorder=2, **style)
        text = r["label"] + (" (exact)" if e == floor and value(r, metric) == 0 else "")
        ax.annotate(text, (t, e), textcoords="offset points", xytext=(6, 4), fontsize=8)
    if metric != "max_steps" or positive:
        ax.set_yscale("log")
    ax.set_xlabel("GPU time of the chain's passes, ms (sum of medians, scene pass left out)")
    ax.set_ylabel(LABELS.get(metric, metric))
    w, h = doc["size"]
    ax.set_title(f"{doc['spec'].split('/')[-1]}: {w}x{h}, {doc['renderer']}", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    fig.savefig(a.out)


if __name__ == "__main__":
    main()
