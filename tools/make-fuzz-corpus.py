#!/usr/bin/env python3
"""Writes the seed corpora of the libFuzzer harnesses into tests/fuzz/corpus/HARNESS/.

The seeds are the repository's own small files (graphs, effects, chains, bad files the tests
use) plus a few tiny made-up files where the repository has none small enough (multi-file GLSL,
2x2x2 LUTs, 2x2 images, a one-triangle glTF and GLB). Each seed is kept under 8 KB so a short
run (CI's 30 s) goes through the whole corpus many times. Run from the repository root; it
replaces the folders it writes. docs/reliability.md, "Fuzzing", says how they are used.
"""
import base64
import glob
import json
import os
import shutil
import struct
import zlib

OUT = "tests/fuzz/corpus"
MAX_SEED = 8192


def folder(name):
    path = os.path.join(OUT, name)
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def copy_small(dest, patterns, rename=None):
    for pattern in patterns:
        for src in sorted(glob.glob(pattern)):
            if os.path.getsize(src) > MAX_SEED:
                continue
            name = rename(src) if rename else os.path.basename(src)
            shutil.copyfile(src, os.path.join(dest, name))


def write(dest, name, data):
    mode = "wb" if isinstance(data, bytes) else "w"
    with open(os.path.join(dest, name), mode) as f:
        f.write(data)


def png(width, height, rows, colour_type=6, depth=8):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(
            ">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    raw = b"".join(b"\x00" + r for r in rows)
    ihdr = struct.pack(">IIBBBBB", width, height, depth, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw)) +
            chunk(b"IEND", b""))


def triangle_gltf(buffer_uri):
    return {
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
        "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.2, 1]}}],
        "buffers": [{"byteLength": 36, **({"uri": buffer_uri} if buffer_uri else {})}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]}],
    }


def main():
    d = folder("graph")
    copy_small(d, ["assets/graphs/*.json", "tests/golden/*.graph.json"])

    d = folder("effect")
    copy_small(d, ["effects/*/effect.json", "tests/effect/bad/*/effect.json"],
               rename=lambda p: p.split("/")[-2] + ".json")

    d = folder("chain")
    copy_small(d, ["assets/chains/*.json", "assets/chains/bench/*.json",
                   "tests/effect/bad/*.chain.json"])

    d = folder("cube")
    copy_small(d, ["tests/effect/bad/*.cube"])
    write(d, "identity_2.cube", "TITLE \"identity\"\nLUT_3D_SIZE 2\n" + "".join(
        f"{r} {g} {b}\n" for b in (0, 1) for g in (0, 1) for r in (0, 1)))
    write(d, "domain_3.cube", "# comment\r\nLUT_3D_SIZE 3\r\nDOMAIN_MIN 0 0 0\r\n"
          "DOMAIN_MAX 2 2 2\r\n" + "".join(
              f"{r / 2} {g / 2} {b / 2}\r\n" for b in range(3) for g in range(3) for r in range(3)))

    d = folder("glsl")
    sep = "\n#--\n"
    write(d, "include_chain.txt", sep.join([
        '#include "b.glsl"\nvec4 effect(vec2 uv, ivec2 pixel) { return tint(fx_fetch(0, pixel)); }',
        '#include "c.glsl"\nvec4 tint(vec4 c) { return c * k(); }',
        '#pragma once\nfloat k() { return 0.5; }',
        '',
        '0:3(12): error: `foo\' undeclared\n0:1(1): preprocessor error: bad']))
    write(d, "include_twice.txt", sep.join([
        '#include "b.glsl"\n#include "b.glsl"\nvoid main() {}',
        '#include "c.glsl"\n#include "c.glsl"\n', '// c\n', '',
        "ERROR: 0:2: 'x' : undeclared identifier\n0(2) : error C1008: undefined variable"]))
    write(d, "cycle.txt", sep.join(['#include "b.glsl"\n', '#include "a.glsl"\n', '', '', '']))
    write(d, "outside.txt", sep.join(['#include "../../etc/passwd"\n#line 5 2\n', '', '', '',
                                      '0:900000(3): error: far']))
    copy_small(d, ["effects/negative/*.glsl", "effects/common/color.glsl"])

    d = folder("image")
    write(d, "rgba_2x2.png", png(2, 2, [b"\xff\x00\x00\xff\x00\xff\x00\x80"] * 2))
    write(d, "grey16_2x1.png", png(2, 1, [b"\x12\x34\xff\xff"], colour_type=0, depth=16))
    write(d, "huge_claim.png", png(16384, 16384, [], colour_type=0, depth=1)[:33] +
          b"\x00\x00\x00\x00IEND\xaeB`\x82")
    write(d, "rgb_2x2.pfm", b"PF\n2 2\n-1.0\n" + struct.pack("<12f", *range(12)))
    write(d, "grey_1x1.pfm", b"Pf\n1 1\n1.0\n" + struct.pack(">f", 0.25))
    write(d, "flat_2x1.hdr", b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 2\n" +
          b"\x80\x80\x80\x81\x40\x40\x40\x82")
    copy_small(d, ["assets/images/*.png", "assets/images/*.hdr"])

    d = folder("gltf")
    positions = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
    data_uri = "data:application/octet-stream;base64," + base64.b64encode(positions).decode()
    write(d, "triangle.gltf", json.dumps(triangle_gltf(data_uri)))
    write(d, "triangle_bin.gltf", json.dumps(triangle_gltf("default.bin")))
    body = json.dumps(triangle_gltf(None)).encode()
    body += b" " * (-len(body) % 4)
    glb = (struct.pack("<I", len(body)) + b"JSON" + body +
           struct.pack("<I", len(positions)) + b"BIN\x00" + positions)
    write(d, "triangle.glb", b"glTF" + struct.pack("<II", 2, 12 + len(glb)) + glb)


if __name__ == "__main__":
    main()
