#!/usr/bin/env python3
"""Pictures of the effect library on the default scene, for docs/effects/ (run by hand, not in CI).

For every effect in effects/ (a folder with an effect.json), renders assets/scenes/default.gltf
through the real `fxgraph render` binary with a one-effect chain generated on the fly, and writes
docs/effects/img/NAME.png. Effects on linear light run before ACES (Hill) tone mapping, as in
assets/chains/default.json; display-space effects (listed in AFTER_TONEMAP) run after it. The
pictures without any effect are docs/effects/img/none.png (scene -> tonemap) and, for tonemap's
own page, docs/effects/img/none_linear.png (the linear render clamped to [0, 1], no tone curve).

    tools/make-effect-pictures.py                 # every effect, 480x270, build/tools/fxgraph
    tools/make-effect-pictures.py vignette bloom  # only these (and the two pictures without)
    tools/make-effect-pictures.py --build build-release --size 960x540
    tools/make-effect-pictures.py --param-table vignette   # a Markdown table of its parameters

An engineer adding an effect adds its name to AFTER_TONEMAP if it works on display values,
to PARAMS if its defaults show nothing on this scene, to RENDER for extra render options, and
to SCENES if it needs a variant of the scene (then NAME_none.png is that variant without it).
"""

import argparse
import json
import os
import struct
import subprocess
import sys
import tempfile
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(ROOT, "assets", "scenes", "default.gltf")

# Effects that read display-referred (tone-mapped, sRGB-encoded) values.
AFTER_TONEMAP = {"posterize", "fxaa", "watercolour"}

# Parameter values for the picture where the defaults would show nothing on the default scene.
PARAMS = {
    # 0.006 moves the corners of a 1920x1080 frame by 6.6 pixels but of 480x270 by 1.6.
    "chromatic_aberration": {"amount": 0.025},
    "edge": {"geometry": 1},  # silhouettes and creases as well as luma lines
    "sharpen": {"amount": 1.5},  # the default 0.6 is hard to see at 480x270
    "neon": {"geometry": 1},  # silhouettes and creases glow too
    # 50 mm at f/2 blurs by 1 to 2 pixels at 270 pixels high: 85 mm at f/1.4 shows the layers.
    "depth_of_field": {"focal_length": 85.0, "f_number": 1.4},
    "lens_stars": {"ghosts": 4, "halo": 0.5},  # the ghosts and the halo are off by default
}

# Extra `fxgraph render` options: feedback effects need frames (and motion) to show anything.
RENDER = {
    "motion_blur_feedback": ["--frames", "30", "--time", "0.5"],
    # t = 0.5 s: the mover, the slider and the bouncer move steadily and the camera of
    # SCENES["motion_blur"] strafes and pans at its steady rate.
    "motion_blur": ["--time", "0.5"],
}

# Effects pictured on a variant of the default scene: NAME -> a function writing the variant's
# glTF into a folder and returning its path.
SCENES = {}

TONEMAP = {"effect": "tonemap", "params": {"operator": "aces_hill", "exposure": 0.0}}


def effect_names():
    folder = os.path.join(ROOT, "effects")
    return sorted(n for n in os.listdir(folder)
                  if os.path.isfile(os.path.join(folder, n, "effect.json")))


def moving_camera_scene(folder):
    """The default scene with camera 0 strafing right at 3 m/s and panning right at 30 degrees/s
    around t = 0.5 s (a 4 s loop, like the scene's own animation), so that everything on screen
    moves: motion blur's picture shows camera motion and object motion together. The glTF is
    self-contained (data: URIs), so it can live anywhere; docs/effects/motion_blur.md and its bench
    chains use it (--write-moving-camera writes it)."""
    import base64
    import math
    with open(SCENE) as f:
        g = json.load(f)
    with open(os.path.join(ROOT, "assets", "scenes", g["buffers"][0]["uri"]), "rb") as f:
        base = f.read()
    g["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(
        base).decode()
    cam = next(i for i, n in enumerate(g["nodes"]) if n.get("name") == "camera_main")
    node = g["nodes"][cam]
    times = [0.0, 1.0, 2.0, 3.0, 4.0]
    offsets = [0.0, 3.0, 0.0, -3.0, 0.0]  # x, metres
    yaws = [0.0, -30.0, 0.0, 30.0, 0.0]  # degrees about +y; negative turns right

    def times_q(q, yaw):  # q * (rotation by yaw about +y), both (x, y, z, w)
        h = math.radians(yaw) / 2
        b = (0.0, math.sin(h), 0.0, math.cos(h))
        x1, y1, z1, w1 = q
        x2, y2, z2, w2 = b
        return (w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
                w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2, w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2)

    t0, r0 = node["translation"], node["rotation"]
    trans = [(t0[0] + o, t0[1], t0[2]) for o in offsets]
    rots = [times_q(r0, y) for y in yaws]
    rots = [tuple(c / math.sqrt(sum(v * v for v in q)) for c in q) for q in rots]
    blob = struct.pack("<5f", *times) + b"".join(struct.pack("<3f", *t) for t in trans) + \
        b"".join(struct.pack("<4f", *q) for q in rots)
    g["buffers"].append({"byteLength": len(blob), "uri": "data:application/octet-stream;base64," +
                         base64.b64encode(blob).decode()})
    buf = len(g["buffers"]) - 1
    views = [(0, 20), (20, 60), (80, 80)]
    first_view, first_acc = len(g["bufferViews"]), len(g["accessors"])
    for off, n in views:
        g["bufferViews"].append({"buffer": buf, "byteOffset": off, "byteLength": n})
    g["accessors"] += [
        {"bufferView": first_view, "componentType": 5126, "count": 5, "type": "SCALAR",
         "min": [0.0], "max": [4.0]},
        {"bufferView": first_view + 1, "componentType": 5126, "count": 5, "type": "VEC3"},
        {"bufferView": first_view + 2, "componentType": 5126, "count": 5, "type": "VEC4"}]
    g["animations"].append({"name": "camera_move", "samplers": [
        {"input": first_acc, "output": first_acc + 1, "interpolation": "LINEAR"},
        {"input": first_acc, "output": first_acc + 2, "interpolation": "LINEAR"}], "channels": [
        {"sampler": 0, "target": {"node": cam, "path": "translation"}},
        {"sampler": 1, "target": {"node": cam, "path": "rotation"}}]})
    path = os.path.join(folder, "default_moving_camera.gltf")
    with open(path, "w") as f:
        json.dump(g, f, separators=(",", ":"))
    return path


SCENES["motion_blur"] = moving_camera_scene


def chain_for(name, scene=SCENE):
    """The chain that shows `name`: None is no effect at all, "" is tone mapping only."""
    if name is None:
        effects = []
    elif name == "":
        effects = [TONEMAP]
    elif name == "tonemap":
        effects = [TONEMAP]
    else:
        entry = {"effect": name}
        if name in PARAMS:
            entry["params"] = PARAMS[name]
        effects = [TONEMAP, entry] if name in AFTER_TONEMAP else [entry, TONEMAP]
    return {"description": "generated by tools/make-effect-pictures.py", "scene": scene,
            "effect_path": [os.path.join(ROOT, "effects")], "effects": effects}


def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else (b if pb <= pc else c)


def shrink_png(path):
    """Rewrites an 8-bit RGBA PNG whose alpha is all 255 as RGB, with a per-row choice of PNG
    filter and zlib level 9: about a third smaller, the same pixels."""
    data = open(path, "rb").read()
    pos, chunks = 8, []
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunks.append((kind, data[pos + 8:pos + 8 + n]))
        pos += 12 + n
    w, h, depth, ctype = struct.unpack(">IIBB", chunks[0][1][:10])
    if depth != 8 or ctype != 6 or chunks[0][1][12] != 0:
        return
    raw = zlib.decompress(b"".join(c for k, c in chunks if k == b"IDAT"))
    stride, bpp = w * 4, 4
    rows, prev = [], bytearray(stride)
    for y in range(h):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            line[i] = (line[i] + (0, a, b, (a + b) // 2, _paeth(a, b, c))[f]) & 255
        rows.append(line)
        prev = line
    if any(row[i] != 255 for row in rows for i in range(3, stride, 4)):
        return
    rgb = [bytes(row[i] for i in range(stride) if i % 4 != 3) for row in rows]
    stride, bpp, out, prev = w * 3, 3, bytearray(), bytes(stride)
    for line in rgb:
        best = None
        for f in range(5):
            enc = bytearray(stride)
            for i in range(stride):
                a = line[i - bpp] if i >= bpp else 0
                b, c = prev[i], prev[i - bpp] if i >= bpp else 0
                enc[i] = (line[i] - (0, a, b, (a + b) // 2, _paeth(a, b, c))[f]) & 255
            cost = sum(v if v < 128 else 256 - v for v in enc)
            if best is None or cost < best[0]:
                best = (cost, f, enc)
        out += bytes([best[1]]) + best[2]
        prev = line

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(
            ">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
                chunk(b"IDAT", zlib.compress(bytes(out), 9)) + chunk(b"IEND", b""))


def render(binary, chain, out, size, extra, workdir):
    path = os.path.join(workdir, "chain.json")
    with open(path, "w") as f:
        json.dump(chain, f, indent=1)
    cmd = [binary, "render", path, "--size", size, "--ambient", "0.1", "--out", out] + extra
    result = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit("failed: %s\n%s%s" % (" ".join(cmd), result.stdout, result.stderr))
    shrink_png(out)
    print("wrote %s (%d bytes)" % (os.path.relpath(out, ROOT), os.path.getsize(out)))


def param_table(name):
    """A Markdown table of an effect's parameters, for its docs/effects page."""
    with open(os.path.join(ROOT, "effects", name, "effect.json")) as f:
        params = json.load(f).get("params", {})
    rows = ["| parameter | type | default | range | meaning |", "| --- | --- | --- | --- | --- |"]
    for key, p in params.items():
        kind = p["type"]
        if kind == "enum":
            kind = "enum: " + ", ".join("`%s`" % c for c in p["choices"])
        lo, hi = p.get("min"), p.get("max")
        span = "" if lo is None and hi is None else "%s to %s" % (
            "-" if lo is None else json.dumps(lo), "-" if hi is None else json.dumps(hi))
        meaning = p.get("label", key)
        if "description" in p:
            meaning += ": " + p["description"]
        rows.append("| `%s` | %s | `%s` | %s | %s |" % (key, kind, json.dumps(p["default"]), span,
                                                         meaning.replace("|", "\\|")))
    return "\n".join(rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("effects", nargs="*", help="effects to picture (default: all of effects/)")
    ap.add_argument("--build", default="build", help="build folder holding tools/fxgraph")
    ap.add_argument("--size", default="480x270", help="picture size, WxH")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "effects", "img"))
    ap.add_argument("--param-table", metavar="NAME", help="print NAME's parameters as Markdown")
    ap.add_argument("--write-moving-camera", metavar="FOLDER",
                    help="write the moving-camera scene variant there (motion_blur's bench scene)")
    args = ap.parse_args()
    if args.write_moving_camera:
        print(moving_camera_scene(args.write_moving_camera))
        return
    if args.param_table:
        print(param_table(args.param_table))
        return
    binary = os.path.join(ROOT, args.build, "tools", "fxgraph")
    if not os.access(binary, os.X_OK):
        sys.exit("no fxgraph binary at %s (make build, or --build DIR)" % binary)
    names = args.effects or effect_names()
    unknown = set(names) - set(effect_names())
    if unknown:
        sys.exit("not effects in effects/: %s" % ", ".join(sorted(unknown)))
    os.makedirs(args.out, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        render(binary, chain_for(""), os.path.join(args.out, "none.png"), args.size, [], tmp)
        render(binary, chain_for(None), os.path.join(args.out, "none_linear.png"), args.size, [],
               tmp)
        for name in names:
            scene = SCENE
            if name in SCENES:  # and the same variant without the effect: NAME_none.png
                scene = SCENES[name](tmp)
                render(binary, chain_for("", scene), os.path.join(args.out, name + "_none.png"),
                       args.size, RENDER.get(name, []), tmp)
            render(binary, chain_for(name, scene), os.path.join(args.out, name + ".png"),
                   args.size, RENDER.get(name, []), tmp)


if __name__ == "__main__":
    main()
