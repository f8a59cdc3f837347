#!/usr/bin/python3
"""Bakes the analytic "grade look" of docs/effects/color_grade.md into Adobe .cube 3D LUTs.

The look is color_grade's own controls (effects/color_grade/effect.json, steps 2 to 5):
balance, brightness, contrast around mid grey, saturation and a hue rotation, with the values
in LOOK below. The LUT maps sRGB-encoded values in [0, 1] (lut_space srgb, the default):

    lut(e) = oetf(grade(eotf(e)))

so that color_grade with these controls at their neutral values and the LUT on computes, for
inputs in [0, 1], an approximation of the same chain with the LUT off and the controls set to
LOOK. That chain is the frontier's reference for the LUT rows (assets/frontier/color_grade.json)
and tests/effects/test_lut_grade.cpp bakes the same LUTs from tests/reference/color_grade.h and
checks these files against them.

    /usr/bin/python3 tools/make-luts.py             # assets/luts/grade_look_{17,33}.cube
    /usr/bin/python3 tools/make-luts.py --size 65   # assets/luts/generated/grade_look_65.cube

65^3 lattice points are 8 MB of text, too big to commit: that one is written into
assets/luts/generated/ (ignored by git), by tools/frontier.sh before it runs the specs.
"""
import argparse
import os

import numpy as np

# Keep in step with kGradeLook in tests/effects/test_lut_grade.cpp and with the "analytic"
# setting of assets/frontier/color_grade.json.
LOOK = {
    "balance": (1.06, 1.0, 0.92),
    "brightness": 0.2,
    "contrast": 1.25,
    "saturation": 1.3,
    "hue_shift": 10.0,
}


def srgb_oetf(v):
    """The exact piecewise sRGB encoding (IEC 61966-2-1), extended linearly below 0."""
    return np.where(v <= 0.0031308, v * 12.92,
                    1.055 * np.power(np.maximum(v, 0.0031308), 1.0 / 2.4) - 0.055)


def srgb_eotf(v):
    return np.where(v <= 0.04045, v / 12.92,
                    np.power((np.maximum(v, 0.04045) + 0.055) / 1.055, 2.4))


def grade(c, look):
    """color_grade's steps 2 to 5 on linear RGB rows (tests/reference/color_grade.h)."""
    c = c * np.array(look["balance"]) * 2.0 ** look["brightness"]
    m = np.abs(c) / 0.18
    c = np.where(m > 0.0, np.sign(c) * 0.18 * np.power(m, look["contrast"]), 0.0)
    y = c @ np.array([0.2126, 0.7152, 0.0722])
    c = y[:, None] + (c - y[:, None]) * look["saturation"]
    a = np.radians(look["hue_shift"])
    cs, sn, k = np.cos(a), np.sin(a), 1.0 / np.sqrt(3.0)
    dot = k * c.sum(axis=1)
    cross = k * np.stack([c[:, 2] - c[:, 1], c[:, 0] - c[:, 2], c[:, 1] - c[:, 0]], axis=1)
    return c * cs + cross * sn + (k * dot * (1.0 - cs))[:, None]


def bake(n, look):
    """The lattice in file order: red fastest, then green, then blue."""
    i = np.arange(n) / (n - 1.0)
    b, g, r = np.meshgrid(i, i, i, indexing="ij")
    e = np.stack([r.ravel(), g.ravel(), b.ravel()], axis=1)
    return srgb_oetf(grade(srgb_eotf(e), look))


def write_cube(path, n, values):
    with open(path, "w", encoding="ascii") as out:
        out.write("# The grade look of tools/make-luts.py, %d^3, for sRGB-encoded values in [0, 1].\n"
                  % n)
        out.write("# balance %s, brightness %g, contrast %g, saturation %g, hue_shift %g.\n"
                  % (list(LOOK["balance"]), LOOK["brightness"], LOOK["contrast"],
                     LOOK["saturation"], LOOK["hue_shift"]))
        out.write('TITLE "grade look %d"\nLUT_3D_SIZE %d\n' % (n, n))
        out.write("DOMAIN_MIN 0.0 0.0 0.0\nDOMAIN_MAX 1.0 1.0 1.0\n")
        for v in values:
            out.write("%.7f %.7f %.7f\n" % (v[0], v[1], v[2]))


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--size", type=int, action="append", help="lattice sizes (default 17, 33)")
    ap.add_argument("--out", help="output folder (default: assets/luts, or its generated/ "
                    "for sizes above 33)")
    args = ap.parse_args()
    for n in args.size or [17, 33]:
        folder = args.out or os.path.join(root, "assets", "luts", "generated" if n > 33 else "")
        os.makedirs(folder, exist_ok=True)
        path = os.path.join(folder, "grade_look_%d.cube" % n)
        write_cube(path, n, bake(n, LOOK))
        print(path)


if __name__ == "__main__":
    main()
