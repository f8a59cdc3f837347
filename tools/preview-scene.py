#!/usr/bin/python3
"""A small CPU preview of a glTF scene (numpy only), to check the default scene's composition
without the engine. Not the engine's renderer and not a reference for it.

    /usr/bin/python3 tools/preview-scene.py [FILE.gltf] [--camera N] [--time T] [--size WxH]
                                            [--out PNG] [--masks PNG] [--ss K]

Defaults: assets/scenes/default.gltf, camera 0, time 0, 640x360, 2x2 supersampling,
out/scene-preview.png and out/scene-preview-masks.png.

What it does: evaluates the node hierarchy with the animation at time T (LINEAR with slerp,
STEP, CUBICSPLINE), rasterises every triangle with a z-buffer after clipping at the near plane,
shades per pixel (Lambert plus a Blinn-Phong lobe, point and spot lights with inverse-square
falloff, a small ambient term, emissive x KHR_materials_emissive_strength, base-colour and
emissive textures with nearest sampling), tone maps with the Narkowicz ACES fit and writes sRGB.
Nodes with extras.fx_mask are not shaded; they are rasterised afterwards, depth-tested against
the scene (a mask pixel counts where the mask is not farther than the scene depth), and drawn as
coloured overlays into the masks image. It prints, per mask, the visible pixel count and the
count hidden by closer geometry (at the output size, after supersampling), and the number of
pixels where two different masks are visible at once (one opening seen through another).
"""

import argparse
import base64
import json
import math
import os
import struct
import sys
import zlib

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
COMP = {5121: "u1", 5123: "<u2", 5125: "<u4", 5126: "<f4", 5120: "i1", 5122: "<i2"}
NCOMP = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
MASK_COLOURS = [(1.0, 0.15, 0.15), (0.15, 1.0, 0.2), (0.25, 0.45, 1.0), (1.0, 0.9, 0.1),
                (1.0, 0.3, 1.0), (0.2, 1.0, 1.0)]


# ---- files ----------------------------------------------------------------------------------------

def read_png(data):
    """8-bit non-interlaced grey/RGB/RGBA PNG -> float (h, w, 4) in [0, 1]."""
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    off, idat, w = 8, b"", 0
    while off < len(data):
        ln, kind = struct.unpack_from(">I4s", data, off)
        body = data[off + 8:off + 8 + ln]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, lace = struct.unpack(">IIBBBBB", body)
            assert depth == 8 and lace == 0 and ctype in (0, 2, 6)
            ch = {0: 1, 2: 3, 6: 4}[ctype]
        elif kind == b"IDAT":
            idat += body
        off += 12 + ln
    raw = zlib.decompress(idat)
    stride = w * ch
    out = np.zeros((h, stride), np.int32)
    prev = np.zeros(stride, np.int32)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = np.frombuffer(raw, np.uint8, stride, y * (stride + 1) + 1).astype(np.int32)
        cur = np.zeros(stride, np.int32)
        for x in range(stride):
            a = cur[x - ch] if x >= ch else 0
            b = prev[x]
            c = prev[x - ch] if x >= ch else 0
            if f == 0:
                p = 0
            elif f == 1:
                p = a
            elif f == 2:
                p = b
            elif f == 3:
                p = (a + b) // 2
            else:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            cur[x] = (line[x] + p) & 255
        out[y] = cur
        prev = cur
    img = out.reshape(h, w, ch).astype(np.float64) / 255.0
    if ch == 1:
        img = np.repeat(img, 3, axis=2)
    if img.shape[2] == 3:
        img = np.concatenate([img, np.ones((h, w, 1))], axis=2)
    return img


def write_png(path, rgb):
    """rgb: (h, w, 3) float in [0, 1], already display-encoded."""
    img = np.clip(np.round(rgb * 255.0), 0, 255).astype(np.uint8)
    h, w, _ = img.shape
    raw = b"".join(b"\x00" + img[y].tobytes() for y in range(h))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


class Gltf:
    def __init__(self, path):
        self.folder = os.path.dirname(os.path.abspath(path))
        with open(path, "rb") as f:
            raw = f.read()
        glb = None
        if raw[:4] == b"glTF":
            off, chunks = 12, []
            while off + 8 <= len(raw):
                ln, kind = struct.unpack_from("<I4s", raw, off)
                chunks.append(raw[off + 8:off + 8 + ln])
                off += 8 + ln
            raw, glb = chunks[0], (chunks[1] if len(chunks) > 1 else None)
        self.d = json.loads(raw.decode("utf-8"))
        self.buffers = []
        for b in self.d.get("buffers", []):
            uri = b.get("uri")
            if uri is None:
                self.buffers.append(glb)
            elif uri.startswith("data:"):
                self.buffers.append(base64.b64decode(uri.partition(",")[2]))
            else:
                with open(os.path.join(self.folder, uri), "rb") as f:
                    self.buffers.append(f.read())
        self.images = {}

    def view_bytes(self, vi):
        bv = self.d["bufferViews"][vi]
        o = bv.get("byteOffset", 0)
        return self.buffers[bv["buffer"]][o:o + bv["byteLength"]], bv.get("byteStride")

    def acc(self, ai):
        a = self.d["accessors"][ai]
        nc = NCOMP[a["type"]]
        dt = np.dtype(COMP[a["componentType"]])
        data, stride = self.view_bytes(a["bufferView"])
        off = a.get("byteOffset", 0)
        if stride and stride != dt.itemsize * nc:
            rows = [np.frombuffer(data, dt, nc, off + k * stride) for k in range(a["count"])]
            v = np.stack(rows)
        else:
            v = np.frombuffer(data, dt, a["count"] * nc, off).reshape(a["count"], nc)
        v = v.astype(np.float64)
        if a.get("normalized"):
            v = v / float(np.iinfo(dt).max)
        return v

    def texture(self, ti):
        if ti in self.images:
            return self.images[ti]
        src = self.d["textures"][ti].get("source")
        im = self.d["images"][src]
        if "bufferView" in im:
            data = self.view_bytes(im["bufferView"])[0]
        elif im["uri"].startswith("data:"):
            data = base64.b64decode(im["uri"].partition(",")[2])
        else:
            with open(os.path.join(self.folder, im["uri"]), "rb") as f:
                data = f.read()
        try:
            img = read_png(data)
        except (AssertionError, zlib.error):
            img = None
        self.images[ti] = img
        return img


# ---- transforms and animation ---------------------------------------------------------------------

def quat_mat(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def slerp(a, b, t):
    a, b = np.asarray(a, float), np.asarray(b, float)
    d = np.dot(a, b)
    if d < 0:
        b, d = -b, -d
    if d > 0.9995:
        r = a + t * (b - a)
    else:
        th = math.acos(d)
        r = (math.sin((1 - t) * th) * a + math.sin(t * th) * b) / math.sin(th)
    return r / np.linalg.norm(r)


def sample(times, values, interp, t, path):
    n = len(times)
    if interp == "CUBICSPLINE":
        vals = values.reshape(n, 3, -1)
    if t <= times[0]:
        return vals[0, 1] if interp == "CUBICSPLINE" else values[0]
    if t >= times[-1]:
        return vals[-1, 1] if interp == "CUBICSPLINE" else values[-1]
    k = int(np.searchsorted(times, t, side="right") - 1)
    t0, t1 = times[k], times[k + 1]
    dt = t1 - t0
    s = (t - t0) / dt
    if interp == "STEP":
        return values[k]
    if interp == "CUBICSPLINE":
        p0, m0 = vals[k, 1], vals[k, 2] * dt
        p1, m1 = vals[k + 1, 1], vals[k + 1, 0] * dt
        s2, s3 = s * s, s * s * s
        r = (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * m1
        return r / np.linalg.norm(r) if path == "rotation" else r
    if path == "rotation":
        return slerp(values[k], values[k + 1], s)
    return values[k] * (1 - s) + values[k + 1] * s


def world_matrices(g, time, anim_index=0):
    nodes = g.d.get("nodes", [])
    trs = []
    for n in nodes:
        trs.append({"translation": np.array(n.get("translation", [0, 0, 0]), float),
                    "rotation": np.array(n.get("rotation", [0, 0, 0, 1]), float),
                    "scale": np.array(n.get("scale", [1, 1, 1]), float)})
    anims = g.d.get("animations", [])
    if anims and anim_index < len(anims):
        a = anims[anim_index]
        end = 0.0
        for s in a["samplers"]:
            end = max(end, float(g.acc(s["input"])[:, 0].max()))
        t = time % end if end > 0 else 0.0
        for c in a["channels"]:
            tgt = c["target"]
            if "node" not in tgt or tgt["path"] == "weights":
                continue
            s = a["samplers"][c["sampler"]]
            v = sample(g.acc(s["input"])[:, 0], g.acc(s["output"]), s.get("interpolation", "LINEAR"), t,
                       tgt["path"])
            trs[tgt["node"]][tgt["path"]] = np.asarray(v, float)
    parent = {}
    for i, n in enumerate(nodes):
        for c in n.get("children", []):
            parent[c] = i
    cache = {}

    def local(i):
        n = nodes[i]
        if "matrix" in n:
            return np.array(n["matrix"], float).reshape(4, 4).T
        m = np.eye(4)
        m[:3, :3] = quat_mat(trs[i]["rotation"]) * trs[i]["scale"]
        m[:3, 3] = trs[i]["translation"]
        return m

    def world(i):
        if i not in cache:
            cache[i] = world(parent[i]) @ local(i) if i in parent else local(i)
        return cache[i]
    return [world(i) for i in range(len(nodes))]


# ---- rasteriser -----------------------------------------------------------------------------------

class Target:
    def __init__(self, w, h):
        self.w, self.h = w, h
        self.depth = np.full((h, w), np.inf)
        self.pos = np.zeros((h, w, 3))
        self.nrm = np.zeros((h, w, 3))
        self.uv = np.zeros((h, w, 2))
        self.mat = np.full((h, w), -1, np.int32)


def clip_near(tri_v, attrs, near):
    """tri_v: (3, 3) view-space; attrs: (3, k). Clips against z <= -near. Returns polygons."""
    inside = tri_v[:, 2] <= -near
    if inside.all():
        return [(tri_v, attrs)]
    if not inside.any():
        return []
    pv, pa = [], []
    for k in range(3):
        j = (k + 1) % 3
        a, b = tri_v[k], tri_v[j]
        if inside[k]:
            pv.append(a)
            pa.append(attrs[k])
        if inside[k] != inside[j]:
            t = (-near - a[2]) / (b[2] - a[2])
            pv.append(a + t * (b - a))
            pa.append(attrs[k] + t * (attrs[j] - attrs[k]))
    out = []
    for k in range(1, len(pv) - 1):
        out.append((np.array([pv[0], pv[k], pv[k + 1]]), np.array([pa[0], pa[k], pa[k + 1]])))
    return out


def raster(target, view, proj, tris_world, attrs, callback, near):
    """tris_world: (n, 3, 3); attrs: (n, 3, k). callback(mask, ys, xs, depth, interp_attrs)."""
    w, h = target.w, target.h
    n = len(tris_world)
    vw = np.einsum("ij,nkj->nki", view[:3, :3], tris_world) + view[:3, 3]
    for t in range(n):
        for tv, ta in clip_near(vw[t], attrs[t], near):
            clip = tv @ proj[:3, :3].T + proj[:3, 3]
            wcl = -tv[:, 2]
            ndc = clip[:, :2] / wcl[:, None]
            zn = clip[:, 2] / wcl
            sx = (ndc[:, 0] * 0.5 + 0.5) * w
            sy = (0.5 - ndc[:, 1] * 0.5) * h
            x0, x1 = max(int(math.floor(sx.min())), 0), min(int(math.ceil(sx.max())), w - 1)
            y0, y1 = max(int(math.floor(sy.min())), 0), min(int(math.ceil(sy.max())), h - 1)
            if x0 > x1 or y0 > y1:
                continue
            area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0])
            if abs(area) < 1e-12:
                continue
            xs = np.arange(x0, x1 + 1) + 0.5
            ys = np.arange(y0, y1 + 1) + 0.5
            X, Y = np.meshgrid(xs, ys)
            w0 = ((sx[1] - X) * (sy[2] - Y) - (sx[2] - X) * (sy[1] - Y)) / area
            w1 = ((sx[2] - X) * (sy[0] - Y) - (sx[0] - X) * (sy[2] - Y)) / area
            w2 = 1 - w0 - w1
            m = (w0 >= 0) & (w1 >= 0) & (w2 >= 0)
            if not m.any():
                continue
            z = w0 * zn[0] + w1 * zn[1] + w2 * zn[2]
            iw = w0 / wcl[0] + w1 / wcl[1] + w2 / wcl[2]
            pa = (w0[..., None] * (ta[0] / wcl[0]) + w1[..., None] * (ta[1] / wcl[1]) +
                  w2[..., None] * (ta[2] / wcl[2])) / iw[..., None]
            callback(m, slice(y0, y1 + 1), slice(x0, x1 + 1), z, pa, area)


def perspective(yfov, aspect, near, far):
    f = 1.0 / math.tan(yfov / 2)
    return np.array([[f / aspect, 0, 0, 0], [0, f, 0, 0],
                     [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)], [0, 0, -1, 0]])


# ---- main -----------------------------------------------------------------------------------------

def aces(x):
    return np.clip((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0, 1)


def srgb(v):
    v = np.clip(v, 0, 1)
    return np.where(v <= 0.0031308, v * 12.92, 1.055 * v ** (1 / 2.4) - 0.055)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file", nargs="?", default=os.path.join(ROOT, "assets", "scenes", "default.gltf"))
    ap.add_argument("--camera", type=int, default=0)
    ap.add_argument("--time", type=float, default=0.0)
    ap.add_argument("--size", default="640x360")
    ap.add_argument("--ss", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "scene-preview.png"))
    ap.add_argument("--masks", default=os.path.join(ROOT, "out", "scene-preview-masks.png"))
    ap.add_argument("--ambient", type=float, default=0.03)
    args = ap.parse_args()
    W, H = (int(v) for v in args.size.lower().split("x"))
    ss = max(1, args.ss)
    w, h = W * ss, H * ss

    g = Gltf(args.file)
    d = g.d
    mats = world_matrices(g, args.time)
    nodes = d.get("nodes", [])
    cam_nodes = [i for i, n in enumerate(nodes) if "camera" in n]
    # camera N is the N-th entry of "cameras", found on the first node that uses it
    cam_node = next(i for i in cam_nodes if nodes[i]["camera"] == args.camera)
    cam = d["cameras"][args.camera]["perspective"]
    cm = mats[cam_node].copy()
    cm[:3, :3] /= np.linalg.norm(cm[:3, :3], axis=0)
    view = np.linalg.inv(cm)
    near = cam.get("znear", 0.05)
    proj = perspective(cam["yfov"], W / H, near, cam.get("zfar", 100.0))

    # collect triangles per material (scene) and per mask
    scene = {}
    masks = []
    for i, n in enumerate(nodes):
        if "mesh" not in n:
            continue
        M = mats[i]
        nm = np.linalg.inv(M[:3, :3]).T
        mask = n.get("extras", {}).get("fx_mask") if isinstance(n.get("extras"), dict) else None
        for p in d["meshes"][n["mesh"]]["primitives"]:
            if p.get("mode", 4) != 4:
                continue
            pos = g.acc(p["attributes"]["POSITION"])
            idx = g.acc(p["indices"])[:, 0].astype(int) if "indices" in p else np.arange(len(pos))
            wp = pos @ M[:3, :3].T + M[:3, 3]
            if "NORMAL" in p["attributes"]:
                wn = g.acc(p["attributes"]["NORMAL"]) @ nm.T
                wn /= np.maximum(np.linalg.norm(wn, axis=1), 1e-12)[:, None]
            else:
                wn = np.zeros_like(wp)
            uv = g.acc(p["attributes"]["TEXCOORD_0"]) if "TEXCOORD_0" in p["attributes"] else np.zeros((len(pos), 2))
            tri = idx.reshape(-1, 3)
            if mask is not None:
                masks.append((mask, wp[tri]))
                continue
            attrs = np.concatenate([wp, wn, uv], axis=1)[tri]
            scene.setdefault(p.get("material", -1), []).append((wp[tri], attrs))

    T = Target(w, h)

    for mi, parts in scene.items():
        def cb(m, ys, xs, z, pa, area, mi=mi):
            zc = T.depth[ys, xs]
            win = m & (z < zc)
            zc[win] = z[win]
            T.pos[ys, xs][win] = pa[..., 0:3][win]
            T.nrm[ys, xs][win] = pa[..., 3:6][win]
            T.uv[ys, xs][win] = pa[..., 6:8][win]
            T.mat[ys, xs][win] = mi
        for tw, ta in parts:
            raster(T, view, proj, tw, ta, cb, near)

    # shading
    lights = []
    ldefs = d.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", [])
    for i, n in enumerate(nodes):
        li = n.get("extensions", {}).get("KHR_lights_punctual", {}).get("light")
        if li is not None:
            M = mats[i]
            lights.append((ldefs[li], M[:3, 3].copy(), -(M[:3, 2] / np.linalg.norm(M[:3, 2]))))
    eye = cm[:3, 3]
    col = np.zeros((h, w, 3))
    for mi in np.unique(T.mat):
        if mi < 0:
            continue
        sel = T.mat == mi
        P, N, UV = T.pos[sel], T.nrm[sel], T.uv[sel]
        mat = d["materials"][mi] if mi < len(d.get("materials", [])) else {}
        pbr = mat.get("pbrMetallicRoughness", {})
        base = np.tile(np.array(pbr.get("baseColorFactor", [1, 1, 1, 1])[:3], float), (len(P), 1))

        def tex(ref):
            img = g.texture(ref["index"])
            if img is None:
                return np.ones((len(P), 3))
            th, tw_ = img.shape[:2]
            u = np.floor((UV[:, 0] % 1.0) * tw_).astype(int) % tw_
            v = np.floor((UV[:, 1] % 1.0) * th).astype(int) % th
            c = img[v, u, :3]
            return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
        if "baseColorTexture" in pbr:
            base = base * tex(pbr["baseColorTexture"])
        metal = pbr.get("metallicFactor", 1.0)
        rough = max(pbr.get("roughnessFactor", 1.0), 0.04)
        V = eye - P
        V /= np.linalg.norm(V, axis=1)[:, None]
        if mat.get("doubleSided"):
            N = np.where((np.einsum("ij,ij->i", N, V) < 0)[:, None], -N, N)
        diff = base * (1 - metal)
        f0 = 0.04 * (1 - metal) + base * metal
        shin = 2.0 / (rough ** 4) - 2.0
        c = args.ambient * diff + args.ambient * 4.0 * f0 * (1 - rough)
        for L, lp, ldir in lights:
            lc = np.array(L.get("color", [1, 1, 1]), float) * L.get("intensity", 1.0)
            if L["type"] == "directional":
                Ld = np.tile(-ldir, (len(P), 1))
                att = np.ones(len(P))
            else:
                Lv = lp - P
                dist2 = np.maximum(np.einsum("ij,ij->i", Lv, Lv), 1e-6)
                Ld = Lv / np.sqrt(dist2)[:, None]
                att = 1.0 / dist2
                if "range" in L:
                    att *= np.clip(1 - (np.sqrt(dist2) / L["range"]) ** 4, 0, 1) ** 2
                if L["type"] == "spot":
                    s = L.get("spot", {})
                    ci, co = math.cos(s.get("innerConeAngle", 0)), math.cos(s.get("outerConeAngle", math.pi / 4))
                    cd = -np.einsum("ij,j->i", Ld, ldir)
                    att *= np.clip((cd - co) / max(ci - co, 1e-4), 0, 1) ** 2
            ndl = np.clip(np.einsum("ij,ij->i", N, Ld), 0, None)
            Hh = Ld + V
            Hh /= np.maximum(np.linalg.norm(Hh, axis=1), 1e-9)[:, None]
            ndh = np.clip(np.einsum("ij,ij->i", N, Hh), 0, None)
            spec = f0 * ((shin + 8) / (8 * math.pi) * ndh ** shin)[:, None]
            c = c + (diff / math.pi + spec) * (lc * (att * ndl)[:, None])
        emis = np.array(mat.get("emissiveFactor", [0, 0, 0]), float)
        strength = mat.get("extensions", {}).get("KHR_materials_emissive_strength", {}).get("emissiveStrength", 1.0)
        e = np.tile(emis * strength, (len(P), 1))
        if "emissiveTexture" in mat:
            e = e * tex(mat["emissiveTexture"])
        col[sel] = c + e

    # masks: depth-tested against the scene (not farther than it)
    mask_id = np.full((h, w), -1, np.int32)
    hidden = np.zeros((h, w), np.int32) - 1
    overlap = np.zeros((h, w), bool)
    names = []
    for k, (name, tw) in enumerate(masks):
        if name not in names:
            names.append(name)
        mid = names.index(name)

        def cbm(m, ys, xs, z, pa, area, mid=mid):
            vis = m & (z <= T.depth[ys, xs] + 1e-7)
            cur = mask_id[ys, xs]
            overlap[ys, xs] |= vis & (cur >= 0) & (cur != mid)
            cur[vis] = mid
            hidden[ys, xs][m & ~vis] = mid
        raster(T, view, proj, tw, np.zeros((len(tw), 3, 1)), cbm, near)

    def down(a):
        return a.reshape(H, ss, W, ss, -1).mean(axis=(1, 3))

    hdr = down(col)
    ldr = srgb(aces(hdr))
    write_png(args.out, ldr)
    print("wrote %s (%dx%d, camera %d, t = %.3f s); HDR max %.1f, mean %.3f, %.1f%% pixels > 1" % (
        args.out, W, H, args.camera, args.time, hdr.max(), hdr.mean(), 100.0 * np.mean(hdr.max(axis=2) > 1)))
    # masks image: dimmed beauty, visible mask pixels tinted, hidden mask pixels hatched
    over = ldr * 0.55
    for mid, name in enumerate(names):
        c = np.array(MASK_COLOURS[mid % len(MASK_COLOURS)])
        vis = down((mask_id == mid).astype(float)[..., None])[..., 0]
        hid = down((hidden == mid).astype(float)[..., None])[..., 0]
        yy, xx = np.mgrid[0:H, 0:W]
        hatch = ((xx + yy) % 6 < 2).astype(float)
        over = over * (1 - 0.6 * vis[..., None]) + 0.6 * vis[..., None] * c
        over = over * (1 - 0.8 * (hid * hatch)[..., None]) + 0.8 * (hid * hatch)[..., None] * c
        print("  mask %-9s visible %6d px, hidden by closer geometry %6d px (of %dx%d)" % (
            name, int(round(vis.sum())), int(round(hid.sum())), W, H))
    if names:
        print("  pixels where two different masks are visible: %d" % int(round(
            down(overlap.astype(float)[..., None]).sum())))
        write_png(args.masks, over)
        print("wrote %s" % args.masks)


if __name__ == "__main__":
    sys.exit(main())
