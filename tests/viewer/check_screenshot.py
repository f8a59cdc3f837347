#!/usr/bin/python3
"""Checks a viewer screenshot: the rendered image (pixel variance in the middle, where no panel
is) and the UI (the panels' known colour, app/panels.h kPanelColor, where the chain panel sits).
Standard library only: Debian's python3 without numpy. Usage: check_screenshot.py PNG"""
import struct
import sys
import zlib

PANEL = (28, 38, 58)  # app/panels.h kPanelColor


def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", "not a PNG"
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, ctype = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and ctype in (2, 6), "expected 8-bit RGB or RGBA"
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride = zlib.decompress(idat), width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, bpp, rows


def region(rows, bpp, x0, y0, x1, y1):
    for y in range(y0, y1, 2):
        for x in range(x0, x1, 2):
            yield tuple(rows[y][x * bpp:x * bpp + 3])


def main():
    width, height, bpp, rows = read_png(sys.argv[1])
    assert (width, height) == (960, 540), f"size {width}x{height}, expected 960x540"
    # The middle, between the side panels and above the time bar: the rendered scene.
    lum = [0.2126 * r + 0.7152 * g + 0.0722 * b
           for r, g, b in region(rows, bpp, 350, 20, 585, 420)]
    mean = sum(lum) / len(lum)
    var = sum((v - mean) ** 2 for v in lum) / len(lum)
    # The chain panel's body (top left, under its title bar).
    px = list(region(rows, bpp, 0, 30, 330, 220))
    panel = sum(all(abs(p[i] - PANEL[i]) <= 3 for i in range(3)) for p in px) / len(px)
    print(f"scene: mean {mean:.1f} variance {var:.1f}; chain panel colour: {panel:.0%} of its region")
    assert var > 200, "the scene area is flat: nothing rendered"
    assert 10 < mean < 245, "the scene area is black or white"
    assert panel > 0.4, "the UI's panel colour is missing where the chain panel belongs"


main()
