#!/usr/bin/env python3
"""Writes effects/common/blue_noise.png: a tileable 64x64 blue-noise texture, four independent
channels (RGBA), each a dither array made by the void-and-cluster method of R. Ulichney, "The
void-and-cluster method for dither array generation", Proc. SPIE 1913, 1993.

Every pixel of a channel gets a rank 0..4095; the byte stored is rank // 16, so each of the 256
values occurs exactly 16 times and effects/common/noise.glsl reads (byte + 0.5) / 256, uniform in
(0, 1). Energies are computed on the torus, so the texture tiles without seams. Standard library
only, deterministic: the same file every run (tests/effects/test_blue_noise.cpp checks its
spectrum and that the GLSL lookup reads it).

Usage: tools/make-blue-noise.py [OUTPUT]   (default effects/common/blue_noise.png)
"""

import math
import os
import random
import struct
import sys
import zlib

SIZE = 64
N = SIZE * SIZE
SIGMA = 1.5  # Ulichney's Gaussian filter width, in pixels
RADIUS = 8  # exp(-8^2 / (2 sigma^2)) < 1e-6: the kernel beyond it changes no choice in practice
INITIAL_FRACTION = 0.1  # the initial binary pattern's minority pixels
SEEDS = (1, 2, 3, 4)  # one per channel: independent patterns

KERNEL = [
    (dx, dy, math.exp(-(dx * dx + dy * dy) / (2.0 * SIGMA * SIGMA)))
    for dy in range(-RADIUS, RADIUS + 1)
    for dx in range(-RADIUS, RADIUS + 1)
]


def splat(energy, index, sign):
    """Adds (sign 1) or removes (-1) the toroidal Gaussian of a minority pixel at `index`."""
    x0, y0 = index % SIZE, index // SIZE
    for dx, dy, w in KERNEL:
        energy[((y0 + dy) % SIZE) * SIZE + (x0 + dx) % SIZE] += sign * w


def tightest_cluster(energy, pattern):
    """The minority pixel with the highest energy (first on ties)."""
    return max((i for i in range(N) if pattern[i]), key=energy.__getitem__)


def largest_void(energy, pattern):
    """The majority pixel with the lowest energy (first on ties)."""
    return min((i for i in range(N) if not pattern[i]), key=energy.__getitem__)


def initial_pattern(rng):
    """Ulichney's step 1: random minority pixels, then swapped from the tightest cluster into the
    largest void until the two coincide, which spreads them evenly."""
    pattern = [False] * N
    for i in rng.sample(range(N), int(N * INITIAL_FRACTION)):
        pattern[i] = True
    energy = [0.0] * N
    for i in range(N):
        if pattern[i]:
            splat(energy, i, 1)
    while True:
        cluster = tightest_cluster(energy, pattern)
        pattern[cluster] = False
        splat(energy, cluster, -1)
        void = largest_void(energy, pattern)
        pattern[void] = True
        splat(energy, void, 1)
        if void == cluster:
            return pattern, energy


def dither_array(seed):
    """The rank of every pixel: phase 1 removes the prototype's tightest clusters (ranks below
    its count), phases 2 and 3 fill the largest voids (the rest). Phase 3's "tightest cluster of
    the majority pixels" is the largest void of the minority ones, so one loop does both."""
    prototype, proto_energy = initial_pattern(random.Random(seed))
    ones = sum(prototype)
    rank = [0] * N
    pattern, energy = list(prototype), list(proto_energy)
    for r in range(ones - 1, -1, -1):
        cluster = tightest_cluster(energy, pattern)
        pattern[cluster] = False
        splat(energy, cluster, -1)
        rank[cluster] = r
    pattern, energy = list(prototype), list(proto_energy)
    for r in range(ones, N):
        void = largest_void(energy, pattern)
        pattern[void] = True
        splat(energy, void, 1)
        rank[void] = r
    return rank


def write_png(path, width, height, rows):
    """An 8-bit RGBA PNG; `rows` are bytes of width * 4 each, top row first."""

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + row for row in rows)  # filter type 0 on every row
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", header))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "effects", "common",
                                                             "blue_noise.png")
    channels = [dither_array(seed) for seed in SEEDS]
    rows = []
    for y in range(SIZE):
        row = bytearray()
        for x in range(SIZE):
            row.extend(ch[y * SIZE + x] * 256 // N for ch in channels)
        rows.append(bytes(row))
    write_png(out, SIZE, SIZE, rows)


if __name__ == "__main__":
    main()
