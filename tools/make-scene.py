#!/usr/bin/python3
"""Writes fxgraph's default scene, assets/scenes/default.gltf + default.bin, deterministically.

Run with Debian's Python and numpy, from anywhere:
    /usr/bin/python3 tools/make-scene.py            # writes the scene, then runs tools/check-gltf.py
    /usr/bin/python3 tools/preview-scene.py         # optional CPU preview PNG (out/scene-preview.png)

Everything is generated here: geometry, the two small PNG textures (written with zlib), the
animation keys. No randomness, no timestamps; rerunning reproduces the files byte for byte on
the same zlib. Units are metres, +Y up, right-handed, cameras look down their node's -Z.
docs/default-scene.md describes what is where.

Layout (world space, x to the right of the default view, -z away from it):
    room         x -5..5, y 0..4, z -15..4 (floor, ceiling, side walls, front and back wall,
                 all facing inwards)
    partition    a wall at z = -5.5 (front face) from the left wall to x = -1, 0.2 m thick,
                 with the square opening "window"; the room continues behind it
    far wall     z = -11 (front face), the whole width, 0.2 m thick, with the openings
                 "circle", "triangle" and "lshape"; behind it an annex whose back wall
                 (z = -15) is an emissive neon pattern
    masks        one node per opening, its polygon coplanar with the wall's front face and
                 made of exactly the same float32 vertices as the hole outline
"""

import json
import math
import os
import struct
import subprocess
import sys
import zlib

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT_DIR = os.path.join(ROOT, "assets", "scenes")
GLTF_NAME = "default.gltf"
BIN_NAME = "default.bin"

# ---- layout constants (metres) ------------------------------------------------------------------

ROOM_X0, ROOM_X1 = -5.0, 5.0
ROOM_Y1 = 4.0
ROOM_Z_FRONT = 4.0          # wall behind the default camera
ROOM_Z_BACK = -15.0         # the annex's back wall (emissive backdrop)
WALL_T = 0.2                # thickness of the two walls with openings

PART_Z = -5.5               # partition front face
PART_X1 = -1.0              # partition's free end
WINDOW_C, WINDOW_S = (-3.0, 2.0), 1.4           # square opening centre (x, y) and side

FAR_Z = -11.0               # far wall front face
CIRCLE_C, CIRCLE_R, CIRCLE_N = (-0.75, 2.05), 0.8, 48
TRI_C, TRI_S = (1.35, 1.9), 1.9                 # equilateral, apex up; centroid and side
L_ORIGIN, L_W, L_H, L_BAR = (2.85, 1.1), 1.55, 1.9, 0.6     # lower-left corner, size, bar width

CAM_POS = (1.35, 1.75, 3.3)
CAM_TARGET = (-0.05, 1.55, -8.0)
CAM_YFOV = 0.80             # radians (45.8 degrees)
CAM_ASPECT = 16.0 / 9.0
CAM_ZNEAR, CAM_ZFAR = 0.1, 50.0

ANIM_PERIOD = 4.0           # seconds; every channel loops over it


def f32(v):
    """Round a Python float through float32, so JSON values equal what a loader stores."""
    return float(np.float32(v))


def r6(v):
    """Six significant digits for JSON factors and transforms (no -0.0)."""
    return float("%.6g" % v) + 0.0


# ---- PNG ------------------------------------------------------------------------------------------

def png_rgb8(img):
    """img: (h, w, 3) uint8, top row first. Filter 0 on every row, zlib level 9."""
    h, w, _ = img.shape
    raw = b"".join(b"\x00" + img[y].tobytes() for y in range(h))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def floor_tiles_image():
    """64x64 sRGB: 4x4 tiles of 16 px in two warm greys with 1 px darker grout. The floor maps
    one image to 1 m, so a tile is 0.25 m: fine texture all the way into depth, for DOF."""
    n, t = 64, 16
    y, x = np.mgrid[0:n, 0:n]
    checker = ((x // t + y // t) % 2).astype(bool)
    img = np.where(checker[..., None], np.array([176, 168, 156]), np.array([112, 106, 98]))
    grout = (x % t == 0) | (y % t == 0)
    img = np.where(grout[..., None], np.array([58, 55, 52]), img)
    # a faint deterministic speckle so blur is visible inside a tile too
    speck = ((x * 37 + y * 91 + (x * y) % 13) % 17) - 8
    img = np.clip(img + speck[..., None], 0, 255)
    return img.astype(np.uint8)


def backdrop_image():
    """128x64 sRGB emissive pattern behind the far wall: dark blue ground, diagonal neon
    stripes in three colours, a white grid of dots. High contrast in every opening."""
    w, h = 128, 64
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    img = np.zeros((h, w, 3))
    img[:] = (10, 14, 40)
    d = (x + y) % 32.0
    colours = [np.array([255, 60, 170]), np.array([40, 230, 255]), np.array([255, 200, 40])]
    band = ((x + y) // 32.0).astype(int) % 3
    stripe = (d >= 4.0) & (d < 12.0)
    for k in range(3):
        img[stripe & (band == k)] = colours[k]
    dots = ((x % 16.0 - 8.0) ** 2 + (y % 16.0 - 8.0) ** 2) <= 4.0
    img[dots] = (255, 255, 255)
    return img.astype(np.uint8)


# ---- 2D polygons ----------------------------------------------------------------------------------

def signed_area(poly):
    a = 0.0
    for i in range(len(poly)):
        x0, y0 = poly[i]
        x1, y1 = poly[(i + 1) % len(poly)]
        a += x0 * y1 - x1 * y0
    return 0.5 * a


def orient(poly, ccw):
    poly = [tuple(p) for p in poly]
    return poly if (signed_area(poly) > 0) == ccw else poly[::-1]


def cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def point_in_tri(p, a, b, c, eps=1e-12):
    """Inside or on the boundary of the CCW triangle abc."""
    return cross(a, b, p) >= -eps and cross(b, c, p) >= -eps and cross(c, a, p) >= -eps


def bridge_hole(ring, hole, pts):
    """Splices the CW hole (indices into pts) into the CCW ring through a mutually visible
    vertex pair (Eberly, 'Triangulation by Ear Clipping', section 3)."""
    m = max(hole, key=lambda i: (pts[i][0], -pts[i][1]))
    mx, my = pts[m]
    best_x, best_edge = None, None
    for k in range(len(ring)):
        a, b = pts[ring[k]], pts[ring[(k + 1) % len(ring)]]
        if (a[1] > my) == (b[1] > my):
            continue
        x = a[0] + (my - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
        if x >= mx and (best_x is None or x < best_x):
            best_x, best_edge = x, k
    assert best_edge is not None, "hole outside the outer polygon"
    ka, kb = best_edge, (best_edge + 1) % len(ring)
    kp = ka if pts[ring[ka]][0] > pts[ring[kb]][0] else kb
    ipt, ppt = (best_x, my), pts[ring[kp]]
    # A reflex ring vertex inside triangle (M, I, P) would block the bridge: take the one
    # with the smallest angle to the ray instead.
    tri = [(mx, my), ipt, ppt]
    if signed_area(tri) < 0:
        tri = tri[::-1]
    best = (None, kp)
    for k in range(len(ring)):
        q = pts[ring[k]]
        if k == kp or q == ppt:
            continue
        prev, nxt = pts[ring[k - 1]], pts[ring[(k + 1) % len(ring)]]
        reflex = cross(prev, q, nxt) <= 0
        if reflex and point_in_tri(q, *tri):
            ang = math.atan2(abs(q[1] - my), q[0] - mx)
            key = (ang, (q[0] - mx) ** 2 + (q[1] - my) ** 2)
            if best[0] is None or key < best[0]:
                best = (key, k)
    kp = best[1]
    s = hole.index(m)
    hole_loop = hole[s:] + hole[:s] + [m]
    return ring[:kp + 1] + hole_loop + ring[kp:]


def ear_clip(ring, pts):
    """Triangulates a simple CCW ring (which may touch itself at bridge vertices). Each step
    clips the valid ear with the largest minimum angle, which avoids slivers."""
    ring = list(ring)
    tris = []

    def min_angle(a, b, c):
        def ang(p, q, r):
            v1 = (q[0] - p[0], q[1] - p[1])
            v2 = (r[0] - p[0], r[1] - p[1])
            n = math.hypot(*v1) * math.hypot(*v2)
            return math.acos(max(-1.0, min(1.0, (v1[0] * v2[0] + v1[1] * v2[1]) / n)))
        return min(ang(a, b, c), ang(b, c, a), ang(c, a, b))

    while len(ring) > 3:
        best = None
        n = len(ring)
        for k in range(n):
            ia, ib, ic = ring[k - 1], ring[k], ring[(k + 1) % n]
            a, b, c = pts[ia], pts[ib], pts[ic]
            if cross(a, b, c) <= 1e-12:
                continue
            ok = True
            for j in range(n):
                q = pts[ring[j]]
                if q == a or q == b or q == c:
                    continue
                if point_in_tri(q, a, b, c):
                    ok = False
                    break
            if ok:
                score = min_angle(a, b, c)
                if best is None or score > best[0]:
                    best = (score, k)
        assert best is not None, "ear clipping found no ear"
        k = best[1]
        tris.append((ring[k - 1], ring[k], ring[(k + 1) % n]))
        del ring[k]
    tris.append(tuple(ring))
    return tris


def triangulate(outer, holes):
    """outer: list of (x, y); holes: lists of (x, y). Returns (pts, tris): tris index pts,
    counter-clockwise. pts is outer (CCW) followed by each hole (CW), unchanged."""
    outer = orient(outer, True)
    holes = [orient(h, False) for h in holes]
    pts = list(outer)
    ring = list(range(len(outer)))
    hole_idx = []
    for h in holes:
        hole_idx.append(list(range(len(pts), len(pts) + len(h))))
        pts.extend(h)
    for h in sorted(hole_idx, key=lambda hi: -max(pts[i][0] for i in hi)):
        ring = bridge_hole(ring, h, pts)
    tris = ear_clip(ring, pts)
    # sanity: the triangles tile the polygon's area exactly
    area = sum(cross(pts[a], pts[b], pts[c]) * 0.5 for a, b, c in tris)
    expect = signed_area(outer) + sum(signed_area(h) for h in holes)
    assert abs(area - expect) < 1e-9 * max(1.0, abs(expect)), (area, expect)
    return pts, tris


# ---- opening outlines (2D, in the wall's x/y plane) ------------------------------------------------

def square_outline(c, s):
    h = s / 2
    return [(c[0] - h, c[1] - h), (c[0] + h, c[1] - h), (c[0] + h, c[1] + h), (c[0] - h, c[1] + h)]


def circle_outline(c, r, n):
    return [(c[0] + r * math.cos(2 * math.pi * k / n), c[1] + r * math.sin(2 * math.pi * k / n))
            for k in range(n)]


def triangle_outline(c, s):
    h = s * math.sqrt(3) / 2
    return [(c[0] - s / 2, c[1] - h / 3), (c[0] + s / 2, c[1] - h / 3), (c[0], c[1] + 2 * h / 3)]


def l_outline(o, w, h, bar):
    x, y = o
    return [(x, y), (x + w, y), (x + w, y + bar), (x + bar, y + bar), (x + bar, y + h), (x, y + h)]


def snap(poly):
    """Rounds outline coordinates to float32 once, so wall and mask share the same values."""
    return [(f32(x), f32(y)) for x, y in poly]


# ---- meshes -----------------------------------------------------------------------------------------

class Geom:
    """Triangle soup with shared vertices: positions, normals, uvs (float), indices."""

    def __init__(self):
        self.p, self.n, self.t, self.i = [], [], [], []

    def vert(self, p, n, t):
        self.p.append(p)
        self.n.append(n)
        self.t.append(t)
        return len(self.p) - 1

    def quad(self, a, b, c, d, n, ta=(0, 1), tb=(1, 1), tc=(1, 0), td=(0, 0)):
        """A planar quad a, b, c, d (in order around it) facing n: the winding is made
        counter-clockwise as seen from the side n points to."""
        g = np.cross(np.subtract(b, a), np.subtract(c, a))
        if np.dot(g, n) < 0:
            b, d, tb, td = d, b, td, tb
        k = [self.vert(a, n, ta), self.vert(b, n, tb), self.vert(c, n, tc), self.vert(d, n, td)]
        self.i += [k[0], k[1], k[2], k[0], k[2], k[3]]

    def arrays(self):
        return (np.array(self.p, np.float32), np.array(self.n, np.float32),
                np.array(self.t, np.float32), np.array(self.i, np.uint32))


def box_geom(sx, sy, sz):
    """Centred box, outward faces, UV 0..1 per face."""
    g = Geom()
    hx, hy, hz = sx / 2, sy / 2, sz / 2
    faces = [
        ((1, 0, 0), [(hx, -hy, hz), (hx, -hy, -hz), (hx, hy, -hz), (hx, hy, hz)]),
        ((-1, 0, 0), [(-hx, -hy, -hz), (-hx, -hy, hz), (-hx, hy, hz), (-hx, hy, -hz)]),
        ((0, 1, 0), [(-hx, hy, hz), (hx, hy, hz), (hx, hy, -hz), (-hx, hy, -hz)]),
        ((0, -1, 0), [(-hx, -hy, -hz), (hx, -hy, -hz), (hx, -hy, hz), (-hx, -hy, hz)]),
        ((0, 0, 1), [(-hx, -hy, hz), (hx, -hy, hz), (hx, hy, hz), (-hx, hy, hz)]),
        ((0, 0, -1), [(hx, -hy, -hz), (-hx, -hy, -hz), (-hx, hy, -hz), (hx, hy, -hz)]),
    ]
    for n, q in faces:
        g.quad(*q, n)
    return g


def sphere_geom(r, seg, rings):
    """UV sphere, outward, u around +Y (0 at +X... wraps with a seam column), v from the top."""
    g = Geom()
    for j in range(rings + 1):
        th = math.pi * j / rings
        for k in range(seg + 1):
            ph = 2 * math.pi * k / seg
            n = (math.sin(th) * math.cos(ph), math.cos(th), -math.sin(th) * math.sin(ph))
            g.vert((r * n[0], r * n[1], r * n[2]), n, (k / seg, j / rings))
    row = seg + 1
    for j in range(rings):
        for k in range(seg):
            a, b = j * row + k, j * row + k + 1
            c, d = (j + 1) * row + k + 1, (j + 1) * row + k
            if j != 0:
                g.i += [a, d, b]
            if j != rings - 1:
                g.i += [b, d, c]
    return g


def room_geoms():
    """Inward-facing room surfaces. Floor UV = world (x, z) in metres (texture repeats)."""
    x0, x1, y1, zf, zb = ROOM_X0, ROOM_X1, ROOM_Y1, ROOM_Z_FRONT, ROOM_Z_BACK
    floor = Geom()
    floor.quad((x0, 0, zf), (x1, 0, zf), (x1, 0, zb), (x0, 0, zb), (0, 1, 0),
               (x0, zf), (x1, zf), (x1, zb), (x0, zb))
    ceiling = Geom()
    ceiling.quad((x0, y1, zb), (x1, y1, zb), (x1, y1, zf), (x0, y1, zf), (0, -1, 0),
                 (x0 / 2, zb / 2), (x1 / 2, zb / 2), (x1 / 2, zf / 2), (x0 / 2, zf / 2))
    walls = Geom()
    L = zf - zb
    walls.quad((x0, 0, zb), (x0, 0, zf), (x0, y1, zf), (x0, y1, zb), (1, 0, 0),
               (0, 1), (L / 4, 1), (L / 4, 0), (0, 0))
    walls.quad((x1, 0, zf), (x1, 0, zb), (x1, y1, zb), (x1, y1, zf), (-1, 0, 0),
               (0, 1), (L / 4, 1), (L / 4, 0), (0, 0))
    walls.quad((x1, 0, zf), (x0, 0, zf), (x0, y1, zf), (x1, y1, zf), (0, 0, -1))
    backdrop = Geom()
    backdrop.quad((x0, 0, zb), (x1, 0, zb), (x1, y1, zb), (x0, y1, zb), (0, 0, 1))
    return floor, ceiling, walls, backdrop


def wall_with_holes(x0, x1, y0, y1, z_front, t, holes, caps):
    """A slab with front face at z_front (facing +z) and back face at z_front - t, with the
    given hole outlines (2D x/y, float32-snapped) cut through it. caps: which outer sides get
    an end face ('x0', 'x1', 'y0', 'y1'); sides against the room's surfaces get none.
    Returns (geom, front_pts, front_tris) with the 2D front triangulation for the masks."""
    outer = [(f32(x0), f32(y0)), (f32(x1), f32(y0)), (f32(x1), f32(y1)), (f32(x0), f32(y1))]
    pts, tris = triangulate(outer, holes)
    zf, zb = f32(z_front), f32(z_front - t)
    g = Geom()
    uv = lambda x, y: (x - x0, y1 - y)
    front = [g.vert((x, y, zf), (0, 0, 1), uv(x, y)) for x, y in pts]
    for a, b, c in tris:
        g.i += [front[a], front[b], front[c]]
    back = [g.vert((x, y, zb), (0, 0, -1), uv(-x, y)) for x, y in pts]
    for a, b, c in tris:
        g.i += [back[a], back[c], back[b]]
    # reveals: the hole's side faces, normals pointing into the opening
    for h in holes:
        h = orient(h, False)
        for k in range(len(h)):
            (ax, ay), (bx, by) = h[k], h[(k + 1) % len(h)]
            ex, ey = bx - ax, by - ay
            ln = math.hypot(ex, ey)
            n = (ey / ln, -ex / ln, 0.0)
            g.quad((ax, ay, zf), (ax, ay, zb), (bx, by, zb), (bx, by, zf), n,
                   (0, 0), (t, 0), (t, ln), (0, ln))
    zf_, zb_ = zf, zb
    if "x1" in caps:
        g.quad((x1, y0, zf_), (x1, y0, zb_), (x1, y1, zb_), (x1, y1, zf_), (1, 0, 0))
    if "x0" in caps:
        g.quad((x0, y0, zb_), (x0, y0, zf_), (x0, y1, zf_), (x0, y1, zb_), (-1, 0, 0))
    return g, pts, tris


def polygon_geom(poly, z):
    """A flat polygon facing +z at depth z; its vertices are exactly poly's (no extra ones)."""
    pts, tris = triangulate(poly, [])
    g = Geom()
    zf = f32(z)
    idx = [g.vert((x, y, zf), (0, 0, 1), (0, 0)) for x, y in pts]
    for a, b, c in tris:
        g.i += [idx[a], idx[b], idx[c]]
    return g


# ---- transforms -------------------------------------------------------------------------------------

def quat_from_matrix(m):
    """m: 3x3 rotation (columns are the rotated axes). Returns [x, y, z, w], w >= 0."""
    t = m[0][0] + m[1][1] + m[2][2]
    if t > 0:
        s = math.sqrt(t + 1.0) * 2
        w, x = 0.25 * s, (m[2][1] - m[1][2]) / s
        y, z = (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = math.sqrt(1.0 + m[0][0] - m[1][1] - m[2][2]) * 2
        w, x = (m[2][1] - m[1][2]) / s, 0.25 * s
        y, z = (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s
    elif m[1][1] > m[2][2]:
        s = math.sqrt(1.0 + m[1][1] - m[0][0] - m[2][2]) * 2
        w, x = (m[0][2] - m[2][0]) / s, (m[0][1] + m[1][0]) / s
        y, z = 0.25 * s, (m[1][2] + m[2][1]) / s
    else:
        s = math.sqrt(1.0 + m[2][2] - m[0][0] - m[1][1]) * 2
        w, x = (m[1][0] - m[0][1]) / s, (m[0][2] + m[2][0]) / s
        y, z = (m[1][2] + m[2][1]) / s, 0.25 * s
    q = np.array([x, y, z, w])
    q /= np.linalg.norm(q)
    if q[3] < 0:
        q = -q
    return [r6(v) for v in q]


def look_at_quat(eye, target, up=(0, 1, 0)):
    """Rotation that turns a glTF camera/spot (looking down -Z, +Y up) towards target."""
    f = np.array(target, float) - np.array(eye, float)
    f /= np.linalg.norm(f)
    r = np.cross(f, up)
    r /= np.linalg.norm(r)
    u = np.cross(r, f)
    m = np.stack([r, u, -f], axis=1)
    return quat_from_matrix(m.tolist())


def axis_angle_quat(axis, ang):
    a = np.array(axis, float)
    a /= np.linalg.norm(a)
    s = math.sin(ang / 2)
    return [a[0] * s, a[1] * s, a[2] * s, math.cos(ang / 2)]


def yaw_quat(deg):
    return [r6(v) for v in axis_angle_quat((0, 1, 0), math.radians(deg))]


# ---- glTF writer ------------------------------------------------------------------------------------

FLOAT, UINT16, UINT32 = 5126, 5123, 5125
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963


class GltfBuilder:
    def __init__(self):
        self.bin = bytearray()
        self.doc = {
            "asset": {"version": "2.0", "generator": "fxgraph tools/make-scene.py",
                      "copyright": "fxgraph authors; generated, no third-party content"},
            "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_emissive_strength"],
            "scene": 0, "scenes": [], "nodes": [], "meshes": [], "materials": [],
            "accessors": [], "bufferViews": [], "buffers": [], "cameras": [],
            "textures": [], "images": [], "samplers": [], "animations": [],
            "extensions": {"KHR_lights_punctual": {"lights": []}},
        }

    def view(self, data, target=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        bv = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target is not None:
            bv["target"] = target
        self.bin += data
        self.doc["bufferViews"].append(bv)
        return len(self.doc["bufferViews"]) - 1

    def accessor(self, arr, kind, target=None, minmax=False, name=None):
        arr = np.ascontiguousarray(arr)
        if arr.dtype == np.float32:
            ctype = FLOAT
        elif arr.dtype == np.uint16:
            ctype = UINT16
        elif arr.dtype == np.uint32:
            ctype = UINT32
        else:
            raise TypeError(arr.dtype)
        acc = {"bufferView": self.view(arr.tobytes(), target), "componentType": ctype,
               "count": int(arr.shape[0]), "type": kind}
        if minmax:
            flat = arr.reshape(arr.shape[0], -1)
            conv = float if ctype == FLOAT else int
            acc["min"] = [conv(v) for v in flat.min(axis=0)]
            acc["max"] = [conv(v) for v in flat.max(axis=0)]
        if name:
            acc["name"] = name
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def geom(self, g, name):
        """Uploads a Geom once; returns the primitive attributes + indices (without material)."""
        p, n, t, i = g.arrays()
        attrs = {"POSITION": self.accessor(p, "VEC3", ARRAY_BUFFER, True, name + ".position"),
                 "NORMAL": self.accessor(n, "VEC3", ARRAY_BUFFER, False, name + ".normal"),
                 "TEXCOORD_0": self.accessor(t, "VEC2", ARRAY_BUFFER, False, name + ".uv")}
        idx = i.astype(np.uint16) if p.shape[0] < 65536 else i
        return {"attributes": attrs,
                "indices": self.accessor(idx, "SCALAR", ELEMENT_ARRAY_BUFFER, False, name + ".indices")}

    def mesh(self, name, prim, material):
        prim = dict(prim)
        prim["material"] = material
        prim["mode"] = 4
        m = {"name": name, "primitives": [prim]}
        self.doc["meshes"].append(m)
        return len(self.doc["meshes"]) - 1

    def material(self, name, base=(0.8, 0.8, 0.8, 1.0), metallic=0.0, roughness=0.5,
                 emissive=None, strength=None, base_tex=None, emissive_tex=None, **extra):
        pbr = {"baseColorFactor": [r6(v) for v in base], "metallicFactor": r6(metallic),
               "roughnessFactor": r6(roughness)}
        if base_tex is not None:
            pbr["baseColorTexture"] = {"index": base_tex}
        m = {"name": name, "pbrMetallicRoughness": pbr}
        if emissive is not None:
            m["emissiveFactor"] = [r6(v) for v in emissive]
        if emissive_tex is not None:
            m["emissiveTexture"] = {"index": emissive_tex}
        if strength is not None:
            m["extensions"] = {"KHR_materials_emissive_strength": {"emissiveStrength": r6(strength)}}
        m.update(extra)
        self.doc["materials"].append(m)
        return len(self.doc["materials"]) - 1

    def texture(self, png, name, sampler):
        img = {"name": name, "mimeType": "image/png", "bufferView": self.view(png)}
        self.doc["images"].append(img)
        self.doc["textures"].append({"name": name, "source": len(self.doc["images"]) - 1,
                                     "sampler": sampler})
        return len(self.doc["textures"]) - 1

    def node(self, name, mesh=None, t=None, r=None, s=None, **extra):
        n = {"name": name}
        if mesh is not None:
            n["mesh"] = mesh
        if t is not None:
            n["translation"] = [r6(v) for v in t]
        if r is not None:
            n["rotation"] = [r6(v) for v in r]
        if s is not None:
            n["scale"] = [r6(v) for v in s]
        n.update(extra)
        self.doc["nodes"].append(n)
        return len(self.doc["nodes"]) - 1

    def light(self, name, kind, color, intensity, **extra):
        l = {"name": name, "type": kind, "color": [r6(v) for v in color], "intensity": r6(intensity)}
        l.update(extra)
        lights = self.doc["extensions"]["KHR_lights_punctual"]["lights"]
        lights.append(l)
        return len(lights) - 1

    def camera(self, name, yfov):
        self.doc["cameras"].append({"name": name, "type": "perspective", "perspective": {
            "yfov": r6(yfov), "aspectRatio": r6(CAM_ASPECT), "znear": CAM_ZNEAR, "zfar": CAM_ZFAR}})
        return len(self.doc["cameras"]) - 1


# ---- the scene --------------------------------------------------------------------------------------

def build():
    b = GltfBuilder()
    d = b.doc
    d["samplers"] = [
        {"name": "repeat_trilinear", "magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497},
        {"name": "clamp_linear", "magFilter": 9729, "minFilter": 9729, "wrapS": 33071, "wrapT": 33071},
    ]
    tex_tiles = b.texture(png_rgb8(floor_tiles_image()), "floor_tiles", 0)
    tex_neon = b.texture(png_rgb8(backdrop_image()), "neon_backdrop", 1)

    M = {}
    M["floor"] = b.material("floor_tiles", (1, 1, 1, 1), 0.0, 0.55, base_tex=tex_tiles)
    M["wall"] = b.material("wall_plaster", (0.78, 0.76, 0.72, 1), 0.0, 0.9)
    M["ceiling"] = b.material("ceiling", (0.6, 0.6, 0.62, 1), 0.0, 0.95)
    M["partition"] = b.material("partition_blue_grey", (0.42, 0.5, 0.6, 1), 0.0, 0.7)
    M["farwall"] = b.material("far_wall_terracotta", (0.72, 0.38, 0.26, 1), 0.0, 0.8)
    M["pillar"] = b.material("pillar_concrete", (0.55, 0.55, 0.53, 1), 0.0, 0.85)
    M["backdrop"] = b.material("neon_backdrop", (0.02, 0.02, 0.02, 1), 0.0, 0.9,
                               emissive=(1, 1, 1), strength=6.0, emissive_tex=tex_neon)
    M["poster"] = b.material("neon_poster", (0.02, 0.02, 0.02, 1), 0.0, 0.9,
                             emissive=(1, 1, 1), strength=3.0, emissive_tex=tex_neon)
    M["strip"] = b.material("ceiling_strip_warm", (1, 1, 1, 1), 0.0, 0.5,
                            emissive=(1.0, 0.86, 0.66), strength=8.0)
    M["panel_cyan"] = b.material("panel_cyan", (0.1, 0.1, 0.1, 1), 0.0, 0.5,
                                 emissive=(0.25, 0.85, 1.0), strength=20.0)
    M["neon_red"] = b.material("neon_red", (0.1, 0.1, 0.1, 1), 0.0, 0.5,
                               emissive=(1.0, 0.12, 0.08), strength=12.0)
    M["orb_orange"] = b.material("orb_orange", (1, 1, 1, 1), 0.0, 0.5,
                                 emissive=(1.0, 0.55, 0.15), strength=40.0)
    M["orb_magenta"] = b.material("orb_magenta", (1, 1, 1, 1), 0.0, 0.5,
                                  emissive=(1.0, 0.2, 0.8), strength=30.0)
    M["orb_green"] = b.material("orb_green_step", (1, 1, 1, 1), 0.0, 0.5,
                                emissive=(0.3, 1.0, 0.35), strength=15.0)
    M["red"] = b.material("red_plastic", (0.8, 0.06, 0.05, 1), 0.0, 0.35)
    M["chrome"] = b.material("chrome", (0.95, 0.95, 0.95, 1), 1.0, 0.06)
    M["gold"] = b.material("gold", (1.0, 0.77, 0.34, 1), 1.0, 0.25)
    M["blue"] = b.material("blue_rough", (0.12, 0.25, 0.75, 1), 0.0, 0.95)
    M["green"] = b.material("green_glossy", (0.1, 0.6, 0.2, 1), 0.0, 0.12)
    M["copper"] = b.material("copper_brushed", (0.95, 0.64, 0.54, 1), 1.0, 0.5)
    M["white"] = b.material("white_satin", (0.9, 0.9, 0.88, 1), 0.0, 0.45)
    M["black"] = b.material("black_gloss", (0.03, 0.03, 0.03, 1), 0.0, 0.08)
    M["tiles_box"] = b.material("tiled_checker", (1, 1, 1, 1), 0.0, 0.6, base_tex=tex_tiles)
    M["mover"] = b.material("mover_yellow", (0.95, 0.7, 0.08, 1), 0.2, 0.4)
    M["bouncer"] = b.material("bouncer_purple", (0.5, 0.15, 0.75, 1), 0.0, 0.3)
    M["mask"] = b.material("fx_mask_not_shaded", (1.0, 0.0, 1.0, 0.0), 0.0, 1.0,
                           alphaMode="BLEND", doubleSided=True,
                           extras={"note": "stencil mask geometry; fxgraph does not shade it"})

    roots = []

    # room
    floor, ceiling, walls, backdrop = room_geoms()
    for name, g, mat in (("floor", floor, "floor"), ("ceiling", ceiling, "ceiling"),
                         ("room_walls", walls, "wall"), ("annex_backdrop", backdrop, "backdrop")):
        roots.append(b.node(name, b.mesh(name, b.geom(g, name), M[mat])))

    # the wall with the square opening
    window = snap(square_outline(WINDOW_C, WINDOW_S))
    part, _, _ = wall_with_holes(ROOM_X0, PART_X1, 0.0, ROOM_Y1, PART_Z, WALL_T, [window], ["x1"])
    roots.append(b.node("partition_wall", b.mesh("partition_wall", b.geom(part, "partition_wall"),
                                                 M["partition"]),
                        extras={"fx_openings": ["window"]}))

    # the wall with the circle, triangle and L-shaped openings
    circle = snap(circle_outline(CIRCLE_C, CIRCLE_R, CIRCLE_N))
    tri = snap(triangle_outline(TRI_C, TRI_S))
    lsh = snap(l_outline(L_ORIGIN, L_W, L_H, L_BAR))
    far, _, _ = wall_with_holes(ROOM_X0, ROOM_X1, 0.0, ROOM_Y1, FAR_Z, WALL_T, [circle, tri, lsh], [])
    roots.append(b.node("openings_wall", b.mesh("openings_wall", b.geom(far, "openings_wall"),
                                                M["farwall"]),
                        extras={"fx_openings": ["circle", "triangle", "lshape"]}))

    # masks: coplanar with each wall's front face, the hole's own float32 vertices
    for name, poly, z in (("window", window, PART_Z), ("circle", circle, FAR_Z),
                          ("triangle", tri, FAR_Z), ("lshape", lsh, FAR_Z)):
        g = polygon_geom(poly, z)
        p, n, _, i = g.arrays()
        prim = {"attributes": {"POSITION": b.accessor(p, "VEC3", ARRAY_BUFFER, True, "mask_" + name + ".position"),
                               "NORMAL": b.accessor(n, "VEC3", ARRAY_BUFFER, False, "mask_" + name + ".normal")},
                "indices": b.accessor(i.astype(np.uint16), "SCALAR", ELEMENT_ARRAY_BUFFER, False,
                                      "mask_" + name + ".indices")}
        roots.append(b.node("mask_" + name, b.mesh("mask_" + name, prim, M["mask"]),
                            extras={"fx_mask": name}))

    # shared unit meshes
    unit_box = b.geom(box_geom(1, 1, 1), "unit_box")
    unit_sphere = b.geom(sphere_geom(1.0, 32, 16), "unit_sphere")
    mesh_cache = {}

    def mesh_of(kind, mat):
        key = (kind, mat)
        if key not in mesh_cache:
            prim = unit_box if kind == "box" else unit_sphere
            mesh_cache[key] = b.mesh(kind + "_" + mat, prim, M[mat])
        return mesh_cache[key]

    def sphere(name, mat, c, r, **kw):
        return b.node(name, mesh_of("sphere", mat), t=c, s=(r, r, r), **kw)

    def box(name, mat, c, size, yaw=0.0, **kw):
        return b.node(name, mesh_of("box", mat), t=c, r=yaw_quat(yaw) if yaw else None, s=size, **kw)

    # the pillar that hides part of the triangle from the default camera: on the line from the
    # camera to a point right of the triangle's centroid, 1.6 m in front of the far wall
    pz = FAR_Z + 1.6
    aim = (TRI_C[0] + 0.42, TRI_C[1])
    k = (pz - CAM_POS[2]) / (FAR_Z - CAM_POS[2])
    px = CAM_POS[0] + (aim[0] - CAM_POS[0]) * k
    roots.append(box("pillar", "pillar", (px, ROOM_Y1 / 2, pz), (0.32, ROOM_Y1, 0.32)))

    # emitters (HDR): ceiling strips, a cyan panel behind the partition, a red neon on the right
    for i, x in enumerate((-2.6, 2.6)):
        roots.append(box("ceiling_strip_%d" % i, "strip", (x, ROOM_Y1 - 0.03, -3.5), (0.16, 0.05, 12.0)))
    roots.append(box("panel_cyan", "panel_cyan", (ROOM_X0 + 0.03, 1.9, -9.6), (0.04, 1.1, 2.0)))
    roots.append(box("neon_red", "neon_red", (ROOM_X1 - 0.04, 2.6, -5.0), (0.06, 0.08, 5.0)))
    roots.append(sphere("orb_near", "orb_orange", (-0.55, 1.15, 0.6), 0.07))
    roots.append(box("poster_behind_window", "poster", (-3.2, 2.0, FAR_Z + 0.015), (1.2, 0.6, 0.02)))
    roots.append(sphere("orb_far", "orb_magenta", (4.1, 3.05, -9.6), 0.12))

    # objects spread in depth (distances from the default camera roughly 2.5 m to 14 m)
    roots.append(box("pedestal_near", "white", (2.45, 0.45, 0.3), (0.4, 0.9, 0.4), 10.0))
    roots.append(sphere("sphere_red_near", "red", (2.45, 1.08, 0.3), 0.18))
    roots.append(box("box_tiled", "tiles_box", (-1.6, 0.3, -0.6), (0.6, 0.6, 0.6), 30.0))
    roots.append(sphere("sphere_tiled", "tiles_box", (0.3, 0.5, -1.8), 0.5))
    roots.append(sphere("sphere_chrome", "chrome", (1.9, 0.35, -6.0), 0.35))
    roots.append(sphere("sphere_gold", "gold", (3.1, 0.45, -4.2), 0.45))
    roots.append(sphere("sphere_blue", "blue", (-2.9, 0.55, -3.9), 0.55))
    roots.append(box("box_copper", "copper", (3.3, 0.45, -7.6), (0.9, 0.9, 0.9), -20.0))
    roots.append(sphere("sphere_green", "green", (0.8, 0.4, -8.2), 0.4))
    roots.append(box("box_black", "black", (-0.2, 0.35, -9.9), (0.7, 0.7, 0.7), 15.0))
    roots.append(sphere("sphere_white_far", "white", (3.0, 0.5, -10.2), 0.5))
    # behind the partition (seen through the window) and in the annex (seen through openings)
    roots.append(box("pedestal_behind_window", "black", (-4.1, 0.55, -8.0), (0.5, 1.1, 0.5)))
    roots.append(sphere("sphere_behind_window", "white", (-4.1, 1.5, -8.0), 0.4))
    roots.append(box("annex_column", "white", (1.1, 1.1, -13.0), (0.45, 2.2, 0.45), 45.0))

    # animated objects
    mover = box("mover", "mover", (-0.6, 1.0, -3.0), (0.5, 0.5, 0.5))
    bouncer = sphere("bouncer", "bouncer", (3.9, 0.3, -2.5), 0.3)
    hopper = sphere("hopper", "orb_green", (-0.2, 3.2, -4.0), 0.09)
    slider = box("slider", "tiles_box", (-0.4, 2.7, -2.0), (0.5, 0.3, 0.5))
    roots += [mover, bouncer, hopper, slider]

    # lights
    Lp = b.light("ceiling_point", "point", (1.0, 0.92, 0.8), 45.0)
    roots.append(b.node("light_ceiling", t=(0.3, 3.5, -1.5),
                        extensions={"KHR_lights_punctual": {"light": Lp}}))
    Lb = b.light("back_point", "point", (0.85, 0.92, 1.0), 25.0)
    roots.append(b.node("light_back", t=(-2.6, 3.4, -8.4),
                        extensions={"KHR_lights_punctual": {"light": Lb}}))
    Ls = b.light("objects_spot", "spot", (1.0, 0.97, 0.9), 160.0,
                 spot={"innerConeAngle": 0.3, "outerConeAngle": 0.6})
    spot_pos, spot_aim = (3.4, 3.8, 1.5), (1.0, 0.3, -5.0)
    roots.append(b.node("light_spot", t=spot_pos, r=look_at_quat(spot_pos, spot_aim),
                        extensions={"KHR_lights_punctual": {"light": Ls}}))
    La = b.light("annex_point", "point", (0.8, 0.85, 1.0), 18.0)
    roots.append(b.node("light_annex", t=(1.0, 3.4, -13.4),
                        extensions={"KHR_lights_punctual": {"light": La}}))

    # cameras: 0 the default view, 1 straight at the openings wall, 2 straight at the window
    c0 = b.camera("main", CAM_YFOV)
    roots.append(b.node("camera_main", t=CAM_POS, r=look_at_quat(CAM_POS, CAM_TARGET), camera=c0))
    c1 = b.camera("openings_front", 0.7)
    eye1 = (1.5, 2.0, -3.0)
    roots.append(b.node("camera_openings", t=eye1, r=look_at_quat(eye1, (1.5, 2.0, -20.0)), camera=c1))
    c2 = b.camera("window_front", 0.6)
    eye2 = (WINDOW_C[0], WINDOW_C[1], 0.5)
    roots.append(b.node("camera_window", t=eye2, r=look_at_quat(eye2, (WINDOW_C[0], WINDOW_C[1], -20.0)),
                        camera=c2))
    # the default camera comes first in "cameras" and is the first camera node in the scene
    d["scenes"].append({"name": "default", "nodes": roots})

    # ---- animation: one looping 4 s clip -----------------------------------------------------
    anim = {"name": "loop", "samplers": [], "channels": []}

    def channel(node, path, times, values, interp, kind):
        ti = b.accessor(np.array(times, np.float32), "SCALAR", None, True, "anim.%s.%s.t" % (
            d["nodes"][node]["name"], path))
        vo = b.accessor(np.array(values, np.float32), kind, None, False, "anim.%s.%s.v" % (
            d["nodes"][node]["name"], path))
        anim["samplers"].append({"input": ti, "output": vo, "interpolation": interp})
        anim["channels"].append({"sampler": len(anim["samplers"]) - 1,
                                 "target": {"node": node, "path": path}})

    # mover: LINEAR translation, a triangle wave in x at a constant 2.1 m/s (x -0.6 .. 3.6)
    T = ANIM_PERIOD
    channel(mover, "translation", [0.0, T / 2, T],
            [(-0.6, 1.0, -3.0), (3.6, 1.0, -3.0), (-0.6, 1.0, -3.0)], "LINEAR", "VEC3")
    # mover: LINEAR rotation, one turn per period about a tilted axis, keys every 45 degrees
    axis = (0.3, 1.0, 0.45)
    keys = 8
    times = [T * k / keys for k in range(keys + 1)]
    quats = [axis_angle_quat(axis, 2 * math.pi * k / keys) for k in range(keys + 1)]
    for k in range(1, len(quats)):      # keep neighbours in the same hemisphere
        if np.dot(quats[k], quats[k - 1]) < 0:
            quats[k] = [-v for v in quats[k]]
    channel(mover, "rotation", times, quats, "LINEAR", "VEC4")
    # slider: LINEAR translation only (no rotation), floating, x -0.4 .. 2.4 at a constant
    # 1.4 m/s: the plain case for an analytic velocity test
    channel(slider, "translation", [0.0, T / 2, T],
            [(-0.4, 2.7, -2.0), (2.4, 2.7, -2.0), (-0.4, 2.7, -2.0)], "LINEAR", "VEC3")
    # bouncer: CUBICSPLINE translation, two parabolic bounces per period (0.3 m .. 1.3 m)
    h, y0 = 1.0, 0.3
    bx, bz = 3.9, -2.5
    vel = 2.0 * h / (T / 4)     # dy/dt at the floor for a parabola peaking after T/4
    ct = [0.0, T / 4, T / 2, 3 * T / 4, T]
    cv = []
    for k, tk in enumerate(ct):
        up = k % 2 == 0
        yv = y0 if up else y0 + h
        tin = (0, -vel, 0) if up else (0, 0, 0)
        tout = (0, vel, 0) if up else (0, 0, 0)
        if k == 0:
            tin = (0, -vel, 0)
        cv += [tin, (bx, yv, bz), tout]
    channel(bouncer, "translation", ct, cv, "CUBICSPLINE", "VEC3")
    # hopper: STEP translation across four spots under the ceiling, one per second
    spots = [(-0.2, 3.2, -4.0), (1.2, 3.2, -4.0), (1.2, 3.2, -2.5), (-0.2, 3.2, -2.5), (-0.2, 3.2, -4.0)]
    channel(hopper, "translation", [0.0, 1.0, 2.0, 3.0, T], spots, "STEP", "VEC3")
    d["animations"].append(anim)

    while len(b.bin) % 4:
        b.bin.append(0)
    d["buffers"].append({"name": BIN_NAME, "uri": BIN_NAME, "byteLength": len(b.bin)})
    # drop empty top-level arrays (none expected, but keep the file tidy)
    for key in [k for k, v in d.items() if isinstance(v, list) and not v]:
        del d[key]
    return d, bytes(b.bin)


def dump(doc):
    """Compact but readable: one top-level array element per line."""
    parts = []
    for key, val in doc.items():
        if isinstance(val, list):
            items = ",\n    ".join(json.dumps(v, separators=(", ", ": ")) for v in val)
            parts.append('  "%s": [\n    %s\n  ]' % (key, items))
        else:
            parts.append('  "%s": %s' % (key, json.dumps(val, separators=(", ", ": "))))
    return "{\n" + ",\n".join(parts) + "\n}\n"


def main():
    doc, blob = build()
    os.makedirs(OUT_DIR, exist_ok=True)
    with open(os.path.join(OUT_DIR, GLTF_NAME), "w", newline="\n") as f:
        f.write(dump(doc))
    with open(os.path.join(OUT_DIR, BIN_NAME), "wb") as f:
        f.write(blob)
    print("wrote %s (%d bytes JSON) and %s (%d bytes)" % (
        os.path.join("assets/scenes", GLTF_NAME), len(dump(doc)), os.path.join("assets/scenes", BIN_NAME),
        len(blob)))
    checker = os.path.join(ROOT, "tools", "check-gltf.py")
    if os.path.exists(checker) and "--no-check" not in sys.argv:
        sys.exit(subprocess.call([sys.executable, checker, "--strict", os.path.join(OUT_DIR, GLTF_NAME)]))


if __name__ == "__main__":
    main()
