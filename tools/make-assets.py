#!/usr/bin/python3
"""Generates fxgraph's bundled assets, deterministically (fixed seeds, no timestamps).

Run from anywhere with Debian's Python and numpy (apt-get install python3-numpy):
    /usr/bin/python3 tools/make-assets.py
The outputs are committed; rerunning must reproduce them byte for byte on the same zlib.

assets/textures/noise.png   256x256 RGBA8, tileable in both directions. R, G and B are
                            independent smooth value-noise fBm (5 octaves on a wrapping lattice,
                            quintic fade), normalised to [0, 1]; A is uniform white noise.
                            Stored values are data, not colours (load with ColorSpace::raw).
assets/luts/identity_17.cube  17^3 identity. Lattice values k/16 print exactly in 6 decimals.
assets/luts/warm_33.cube      33^3 gentle warm grade for display-referred sRGB-encoded input
                            in [0, 1]: a white-balance shift in linear light (R x1.06, B x0.88),
                            a mild S-curve, +8% saturation and warm-lifted shadows; output
                            clamped to [0, 1].
assets/images/input.hdr     640x360 linear Radiance HDR, the default `make run` input: a sky
                            gradient with clouds and a sun (core ~50), hazy mountains, a
                            perspective checkerboard ground (edges down to sub-pixel detail),
                            three shaded spheres with soft shadows and bright speculars,
                            lamp posts with emitters of 4 to 20, a neon bar (6), and a chart
                            board with saturated patches, a grey ramp, an 18% grey area and a
                            Siemens star. Rendered at 4x4 supersampling, box-filtered.
assets/images/input_small.png  128x72 sRGB PNG: input.hdr box-filtered 5x5, tonemapped with
                            the Narkowicz ACES fit, sRGB-encoded (exact piecewise OETF).
"""

import os
import struct
import zlib

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def out_path(rel):
    path = os.path.join(ROOT, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    return path


# ---- colour -----------------------------------------------------------------------------------

def srgb_to_linear(v):
    return np.where(v <= 0.04045, v / 12.92, ((v + 0.055) / 1.055) ** 2.4)


def linear_to_srgb(v):
    v = np.maximum(v, 0.0)
    return np.where(v <= 0.0031308, v * 12.92, 1.055 * v ** (1.0 / 2.4) - 0.055)


# ---- writers ----------------------------------------------------------------------------------

def write_png_rgba8(path, img):
    """img: (h, w, 4) uint8, top row first."""
    h, w, _ = img.shape
    raw = b"".join(b"\x00" + img[y].tobytes() for y in range(h))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(out_path(path), "wb") as f:
        f.write(png)


def write_hdr(path, img):
    """img: (h, w, 3) float, linear, top row first. Flat (uncompressed) RGBE scanlines."""
    h, w, _ = img.shape
    rgb = np.maximum(np.nan_to_num(img.astype(np.float64)), 0.0)
    m = rgb.max(axis=2)
    mant, expo = np.frexp(m)
    scale = np.where(m > 1e-32, mant * 256.0 / np.where(m > 1e-32, m, 1.0), 0.0)
    rgbe = np.zeros((h, w, 4), np.uint8)
    rgbe[..., :3] = np.clip(np.floor(rgb * scale[..., None]), 0, 255).astype(np.uint8)
    rgbe[..., 3] = np.where(m > 1e-32, expo + 128, 0).astype(np.uint8)
    header = b"#?RADIANCE\n# fxgraph tools/make-assets.py\nFORMAT=32-bit_rle_rgbe\n\n"
    with open(out_path(path), "wb") as f:
        f.write(header + b"-Y %d +X %d\n" % (h, w) + rgbe.tobytes())


def write_cube(path, title, comment, size, fn):
    """fn maps an (n, 3) array of lattice inputs in [0, 1] to outputs. Red varies fastest."""
    k = np.arange(size) / (size - 1)
    b, g, r = np.meshgrid(k, k, k, indexing="ij")
    rgb = np.stack([r.ravel(), g.ravel(), b.ravel()], axis=1)
    out = fn(rgb)
    lines = ["# " + c for c in comment] + [
        'TITLE "%s"' % title, "LUT_3D_SIZE %d" % size, "DOMAIN_MIN 0.0 0.0 0.0",
        "DOMAIN_MAX 1.0 1.0 1.0", ""]
    lines += ["%.6f %.6f %.6f" % tuple(v) for v in out]
    with open(out_path(path), "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


# ---- noise ------------------------------------------------------------------------------------

def fade(t):
    return t * t * t * (t * (t * 6 - 15) + 10)


def value_noise(size, period, rng):
    """Smooth value noise on a period x period lattice that wraps, sampled size x size."""
    lattice = rng.random((period, period))
    coord = np.arange(size) * period / size
    i0 = np.floor(coord).astype(int)
    f = fade(coord - i0)
    i1 = (i0 + 1) % period
    fy, fx = f[:, None], f[None, :]
    a = lattice[np.ix_(i0, i0)] * (1 - fx) + lattice[np.ix_(i0, i1)] * fx
    b = lattice[np.ix_(i1, i0)] * (1 - fx) + lattice[np.ix_(i1, i1)] * fx
    return a * (1 - fy) + b * fy


def fbm(size, base_period, octaves, rng):
    total, amp, norm = np.zeros((size, size)), 1.0, 0.0
    for o in range(octaves):
        total += amp * value_noise(size, base_period << o, rng)
        norm += amp
        amp *= 0.5
    return total / norm


def make_noise():
    rng = np.random.default_rng(20240501)
    size = 256
    img = np.zeros((size, size, 4), np.uint8)
    for c in range(3):
        n = fbm(size, 4, 5, rng)
        n = (n - n.min()) / (n.max() - n.min())
        img[..., c] = np.round(n * 255).astype(np.uint8)
    img[..., 3] = rng.integers(0, 256, (size, size), dtype=np.uint8)
    write_png_rgba8("assets/textures/noise.png", img)


# ---- LUTs -------------------------------------------------------------------------------------

def warm_grade(rgb):
    lin = srgb_to_linear(rgb) * np.array([1.06, 1.0, 0.88])
    e = np.clip(linear_to_srgb(lin), 0.0, 1.0)
    e = e + 0.22 * (e * e * (3 - 2 * e) - e)                      # mild S-curve
    y = (e * np.array([0.2126, 0.7152, 0.0722])).sum(axis=1, keepdims=True)
    e = y + 1.08 * (e - y)                                         # +8% saturation
    e = e + (1 - e) ** 4 * np.array([0.025, 0.012, 0.0])           # warm-lifted shadows
    return np.clip(e, 0.0, 1.0)


def make_luts():
    write_cube("assets/luts/identity_17.cube", "identity 17",
               ["Identity LUT, 17^3. Generated by tools/make-assets.py."], 17, lambda x: x)
    write_cube("assets/luts/warm_33.cube", "warm 33",
               ["Gentle warm grade, 33^3, for sRGB-encoded display values in [0, 1].",
                "White balance R x1.06 B x0.88 in linear light, mild S-curve, +8% saturation,",
                "warm-lifted shadows. Generated by tools/make-assets.py."], 33, warm_grade)


# ---- the HDR scene ----------------------------------------------------------------------------

W, H, SS = 640, 360, 4
HORIZON = 222.0


def smooth(e0, e1, x):
    t = np.clip((x - e0) / (e1 - e0), 0.0, 1.0)
    return t * t * (3 - 2 * t)


def fbm1d(x, rng, octaves=6):
    total, amp = np.zeros_like(x), 1.0
    for o in range(octaves):
        freq = 2.0 ** o / 90.0
        phase = rng.random() * 1000
        knots = rng.random(int(x.max() * freq + phase) + 3)
        t = x * freq + phase
        i = np.floor(t).astype(int)
        f = fade(t - i)
        total += amp * (knots[i] * (1 - f) + knots[i + 1] * f)
        amp *= 0.5
    return total / 1.97


def render_scene():
    rng = np.random.default_rng(7)
    ys = (np.arange(H * SS) + 0.5) / SS
    xs = (np.arange(W * SS) + 0.5) / SS
    x, y = np.meshgrid(xs, ys)
    img = np.zeros((H * SS, W * SS, 3))

    # Sky: zenith blue to a warm horizon, soft clouds, the sun and its glow.
    t = np.clip(y / HORIZON, 0, 1)[..., None]
    zenith, horizon = np.array([0.08, 0.20, 0.62]), np.array([1.05, 0.82, 0.62])
    sky = zenith * (1 - t ** 2.2) + horizon * t ** 2.2
    clouds = fbm(1024, 4, 6, rng)
    cl = clouds[(y * 1024 / (H * 1.6)).astype(int) % 1024, (x * 1024 / W).astype(int) % 1024]
    cover = smooth(0.56, 0.78, cl)[..., None] * (1 - t * 0.6)
    sky = sky * (1 - 0.55 * cover) + cover * np.array([1.0, 0.97, 0.95]) * 0.75
    sun_x, sun_y = 505.0, 62.0
    d = np.hypot(x - sun_x, y - sun_y)[..., None]
    sky = sky + np.exp(-d / 30.0) * np.array([1.4, 1.0, 0.6]) + np.exp(-d / 7.0) * 5.0
    sky = np.where(d < 13.0, np.array([50.0, 46.0, 40.0]), sky)

    # Mountains: two ridges of 1D fBm fading into the haze.
    for base, height, col in ((HORIZON, 55.0, [0.32, 0.38, 0.50]), (HORIZON, 30.0, [0.20, 0.24, 0.30])):
        ridge = base - height * fbm1d(xs, rng)[None, :] - 4
        sky = np.where((y > ridge)[..., None], np.array(col) * (1.0 + 0.25 * (1 - t)), sky)
    img[:] = sky

    # Ground: a perspective checkerboard with distance haze.
    below = y > HORIZON
    depth = 60.0 / np.maximum(y - HORIZON, 1e-3)
    gx = (x - W / 2) * depth / 80.0
    checker = ((np.floor(gx) + np.floor(depth)) % 2 == 0)
    ground = np.where(checker[..., None], np.array([0.55, 0.53, 0.48]), np.array([0.10, 0.11, 0.10]))
    haze = (1 - np.exp(-depth / 18.0))[..., None]
    ground = ground * (1 - haze) + horizon * 0.8 * haze
    sun_dir = np.array([0.55, 0.55, 0.63])
    sun_dir = sun_dir / np.linalg.norm(sun_dir)
    spheres = [(225.0, 262.0, 34.0, [0.80, 0.04, 0.03]), (320.0, 280.0, 44.0, [0.04, 0.55, 0.08]),
               (410.0, 258.0, 28.0, [0.04, 0.10, 0.82])]
    for cx, cy, r, _ in spheres:  # soft contact shadows, cast away from the sun
        sd = np.hypot((x - cx + r * 0.6) / (r * 1.3), (y - cy - r * 0.85) / (r * 0.32))
        ground = ground * (1 - 0.65 * (1 - smooth(0.6, 1.0, sd)))[..., None]
    img = np.where(below[..., None], ground, img)

    # Spheres: Lambert sun and sky ambient, a tight specular highlight (bright: feeds bloom).
    for cx, cy, r, albedo in spheres:
        dx, dy = (x - cx) / r, (y - cy) / r
        rr = dx * dx + dy * dy
        inside = rr < 1.0
        nz = np.sqrt(np.maximum(1 - rr, 0))
        n = np.stack([dx, -dy, nz], axis=-1)
        ndl = np.maximum(n @ sun_dir, 0)[..., None]
        half = sun_dir + np.array([0, 0, 1.0])
        half = half / np.linalg.norm(half)
        spec = (np.maximum(n @ half, 0) ** 120)[..., None] * 30.0
        amb = (0.35 + 0.25 * n[..., 1:2]) * np.array([0.45, 0.55, 0.75])
        col = np.array(albedo) * (ndl * np.array([2.6, 2.3, 2.0]) + amb) + spec
        edge = smooth(1.0, 0.96, np.sqrt(rr))[..., None]  # antialiased rim inside the disc
        img = np.where(inside[..., None], img * (1 - edge) + col * edge, img)

    # Lamp posts: thin dark poles with emissive bulbs and small halos.
    lamps = [(40.0, 140.0, [20.0, 12.0, 5.0]), (80.0, 170.0, [1.6, 7.2, 8.0]),
             (115.0, 190.0, [12.0, 2.4, 9.6]), (145.0, 205.0, [4.0, 4.0, 4.0])]
    for lx, top, emit in lamps:
        pole = (np.abs(x - lx) < 1.2) & (y > top) & (y < HORIZON + 40 + (lx - 40) * 0.35)
        img = np.where(pole[..., None], np.array([0.025, 0.025, 0.03]), img)
        d = np.hypot(x - lx, y - (top - 4))[..., None]
        img = img + np.exp(-d / 7.0) * np.array(emit) * 0.12
        img = np.where(d < 4.0, np.array(emit), img)

    # Neon bar.
    neon = (np.abs(y - 318.0) < 1.5) & (x > 30) & (x < 190)
    img = np.where(neon[..., None], np.array([6.0, 0.6, 4.5]), img)
    d = np.abs(y - 318.0)[..., None]
    img = img + ((x > 30) & (x < 190))[..., None] * np.exp(-d / 3.0) * np.array([0.6, 0.06, 0.45])

    # Chart board: frame, saturated patches, grey ramp, 18% grey and a Siemens star.
    bx0, by0, bx1, by1 = 452.0, 232.0, 628.0, 348.0
    board = (x >= bx0) & (x < bx1) & (y >= by0) & (y < by1)
    chart = np.full(img.shape, 0.03)
    patches = [[0.70, 0.02, 0.02], [0.02, 0.60, 0.03], [0.02, 0.04, 0.70],
               [0.03, 0.60, 0.65], [0.65, 0.03, 0.60], [0.75, 0.65, 0.02]]
    ramp = [0.0, 0.02, 0.05, 0.10, 0.18, 0.35, 0.60, 1.0]
    for i, col in enumerate(patches):
        px0 = bx0 + 6 + i * 28
        m = (x >= px0) & (x < px0 + 24) & (y >= by0 + 6) & (y < by0 + 30)
        chart = np.where(m[..., None], np.array(col), chart)
    for i, v in enumerate(ramp):
        px0 = bx0 + 6 + i * 20.75
        m = (x >= px0) & (x < px0 + 20.75) & (y >= by0 + 36) & (y < by0 + 52)
        chart = np.where(m[..., None], v, chart)
    grey = (x >= bx0 + 6) & (x < bx0 + 90) & (y >= by0 + 58) & (y < by1 - 6)
    chart = np.where(grey[..., None], 0.18, chart)
    scx, scy, sr = bx0 + 132.0, by0 + 84.0, 26.0
    ang = np.arctan2(y - scy, x - scx)
    star = (np.hypot(x - scx, y - scy) < sr)
    chart = np.where(star[..., None], np.where((np.sin(ang * 18) > 0)[..., None], 0.8, 0.02), chart)
    img = np.where(board[..., None], chart, img)

    # Box-filter the supersamples down to the final pixels.
    return img.reshape(H, SS, W, SS, 3).mean(axis=(1, 3)).astype(np.float32)


def aces_fit(x):
    return np.clip((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0)


def make_images():
    hdr = render_scene()
    write_hdr("assets/images/input.hdr", hdr)
    small = hdr.astype(np.float64).reshape(72, 5, 128, 5, 3).mean(axis=(1, 3))
    enc = linear_to_srgb(aces_fit(small * 0.8))
    rgba = np.ones((72, 128, 4))
    rgba[..., :3] = enc
    write_png_rgba8("assets/images/input_small.png",
                    np.floor(np.clip(rgba, 0, 1) * 255 + 0.5).astype(np.uint8))


if __name__ == "__main__":
    make_noise()
    make_luts()
    make_images()
