#!/usr/bin/python3
"""Structural checker for glTF 2.0 files (.gltf with external or data-URI buffers, or .glb), plus
fxgraph's mask rules. Debian's Python and numpy only:

    /usr/bin/python3 tools/check-gltf.py [--strict] assets/scenes/default.gltf [more files...]

Prints one line per problem as `FILE: error: message` and exits 1 if there is any, else prints
a summary and exits 0. It is not the Khronos validator; it checks what fxgraph relies on:

- JSON structure: asset.version "2.0", every index in range, required properties present,
  the node graph is a forest, scene roots are roots, extensionsRequired is a subset of
  extensionsUsed, and every extension used in the file is listed in extensionsUsed.
- buffers: URIs stay inside the file's folder, data URIs decode, lengths equal byteLength.
- bufferViews inside their buffer; byteStride >= element size; accessors inside their view,
  aligned to their component size; POSITION and animation inputs have min/max, and every
  min/max present equals the data's actual bounds exactly (float32).
- primitives: attribute counts agree, index values are below the vertex count, a triangle
  list has a multiple of 3 indices; NORMAL is unit length. With --strict (used for our own
  scene; third-party models legitimately break these two) no triangle is degenerate and every
  triangle's vertex normals lie on the side of its counter-clockwise geometric normal.
- images: PNG signature and every chunk CRC. Materials: factors in range, texture indices.
- animations: inputs strictly increasing and >= 0, output counts (x3 for CUBICSPLINE),
  rotations unit quaternions (within 1e-3, or 1e-5 with --strict). Cameras and KHR_lights_punctual parameters in range.
- masks (nodes with extras.fx_mask): names unique; each mask's triangles are coplanar, and
  when a wall node lists the mask in extras.fx_openings, the mask's outline is exactly one hole
  outline of that wall's front face (same float32 vertices, same area), and the wall's front
  face plus its masks tile the wall's outer rectangle with no gap and no overlap.
"""

import base64
import json
import math
import os
import struct
import sys
import zlib

import numpy as np

COMP = {5120: ("i1", 1), 5121: ("u1", 1), 5122: ("<i2", 2), 5123: ("<u2", 2),
        5125: ("<u4", 4), 5126: ("<f4", 4)}
NCOMP = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
KNOWN_EXT = {"KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_texture_transform",
             "KHR_materials_unlit"}


class Checker:
    def __init__(self, path, strict=False):
        self.path = path
        self.strict = strict
        self.unit_tol = 1e-5 if strict else 1e-3
        self.errors = []
        self.warnings = []
        self.doc = None
        self.buffers = []
        self.acc_cache = {}

    def err(self, msg):
        self.errors.append("%s: error: %s" % (self.path, msg))

    def strict_err(self, msg):
        """An error with --strict (our own files), a warning for third-party files."""
        if self.strict:
            self.err(msg)
        else:
            self.warnings.append("%s: warning: %s" % (self.path, msg))

    # ---- loading -------------------------------------------------------------------------------

    def load(self):
        with open(self.path, "rb") as f:
            raw = f.read()
        glb_bin = None
        if raw[:4] == b"glTF":
            if len(raw) < 20:
                self.err("GLB shorter than its header")
                return False
            magic, version, length = struct.unpack_from("<4sII", raw, 0)
            if version != 2 or length != len(raw):
                self.err("GLB header: version %d, length %d for a %d-byte file" % (version, length, len(raw)))
            off, chunks = 12, []
            while off + 8 <= len(raw):
                clen, ctype = struct.unpack_from("<I4s", raw, off)
                chunks.append((ctype, raw[off + 8:off + 8 + clen]))
                off += 8 + clen
            if not chunks or chunks[0][0] != b"JSON":
                self.err("GLB: first chunk is not JSON")
                return False
            text = chunks[0][1]
            if len(chunks) > 1 and chunks[1][0] == b"BIN\x00":
                glb_bin = chunks[1][1]
        else:
            text = raw
        try:
            self.doc = json.loads(text.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError) as e:
            self.err("invalid JSON: %s" % e)
            return False
        if not isinstance(self.doc, dict):
            self.err("top level is not an object")
            return False
        folder = os.path.dirname(os.path.abspath(self.path))
        for i, buf in enumerate(self.doc.get("buffers", [])):
            data = None
            uri = buf.get("uri")
            if uri is None:
                if i == 0 and glb_bin is not None:
                    data = glb_bin
                else:
                    self.err("buffers[%d]: no uri and no GLB BIN chunk" % i)
            elif uri.startswith("data:"):
                head, _, payload = uri.partition(",")
                if not head.endswith(";base64"):
                    self.err("buffers[%d]: data URI is not base64" % i)
                else:
                    try:
                        data = base64.b64decode(payload, validate=True)
                    except ValueError:
                        self.err("buffers[%d]: bad base64" % i)
            else:
                full = os.path.normpath(os.path.join(folder, uri))
                if os.path.isabs(uri) or os.path.commonpath([folder, full]) != folder:
                    self.err("buffers[%d]: uri %r leaves the asset's folder" % (i, uri))
                elif not os.path.isfile(full):
                    self.err("buffers[%d]: missing file %r" % (i, uri))
                else:
                    with open(full, "rb") as f:
                        data = f.read()
            if data is not None:
                bl = buf.get("byteLength")
                if glb_bin is not None and uri is None:
                    if not (bl <= len(data) <= bl + 3):
                        self.err("buffers[%d]: BIN chunk %d bytes for byteLength %s" % (i, len(data), bl))
                elif len(data) != bl:
                    self.err("buffers[%d]: %d bytes, byteLength says %s" % (i, len(data), bl))
            self.buffers.append(data)
        return True

    # ---- helpers -------------------------------------------------------------------------------

    def arr(self, key):
        v = self.doc.get(key, [])
        if not isinstance(v, list):
            self.err("%s is not an array" % key)
            return []
        return v

    def index(self, where, value, key):
        n = len(self.arr(key))
        if not isinstance(value, int) or isinstance(value, bool) or not (0 <= value < n):
            self.err("%s: index %r not in %s (size %d)" % (where, value, key, n))
            return False
        return True

    def accessor_data(self, ai):
        """Returns the accessor's values as an (count, ncomp) array, or None."""
        if ai in self.acc_cache:
            return self.acc_cache[ai]
        acc = self.arr("accessors")[ai]
        out = None
        try:
            dt, size = COMP[acc["componentType"]]
            nc = NCOMP[acc["type"]]
            count = acc["count"]
            if "bufferView" not in acc:
                out = np.zeros((count, nc), dt)
            else:
                bv = self.arr("bufferViews")[acc["bufferView"]]
                data = self.buffers[bv["buffer"]]
                if data is not None:
                    start = bv.get("byteOffset", 0) + acc.get("byteOffset", 0)
                    stride = bv.get("byteStride", size * nc)
                    rows = [np.frombuffer(data, dt, nc, start + k * stride) for k in range(count)] \
                        if stride != size * nc else None
                    out = np.stack(rows) if rows is not None else \
                        np.frombuffer(data, dt, count * nc, start).reshape(count, nc)
        except (KeyError, IndexError, TypeError, ValueError):
            out = None
        self.acc_cache[ai] = out
        return out

    # ---- checks --------------------------------------------------------------------------------

    def check_structure(self):
        d = self.doc
        asset = d.get("asset")
        if not isinstance(asset, dict) or asset.get("version") != "2.0":
            self.err("asset.version must be \"2.0\"")
        used = set(d.get("extensionsUsed", []))
        req = set(d.get("extensionsRequired", []))
        if not req <= used:
            self.err("extensionsRequired %s not in extensionsUsed" % sorted(req - used))
        for e in req - KNOWN_EXT:
            self.err("extensionsRequired lists %s, which fxgraph does not support" % e)
        found = set()

        def walk(v):
            if isinstance(v, dict):
                for k, x in v.items():
                    if k == "extensions" and isinstance(x, dict):
                        found.update(x.keys())
                    if k != "extras":
                        walk(x)
            elif isinstance(v, list):
                for x in v:
                    walk(x)
        walk(d)
        for e in sorted(found - used):
            self.err("extension %s is used but not listed in extensionsUsed" % e)

        if "scene" in d:
            self.index("scene", d["scene"], "scenes")
        nodes = self.arr("nodes")
        parent = {}
        for i, n in enumerate(nodes):
            for c in n.get("children", []):
                if self.index("nodes[%d].children" % i, c, "nodes"):
                    if c in parent:
                        self.err("node %d has two parents (%d and %d)" % (c, parent[c], i))
                    parent[c] = i
            if "mesh" in n:
                self.index("nodes[%d].mesh" % i, n["mesh"], "meshes")
            if "camera" in n:
                self.index("nodes[%d].camera" % i, n["camera"], "cameras")
            if "skin" in n:
                self.index("nodes[%d].skin" % i, n["skin"], "skins")
            if "matrix" in n and any(k in n for k in ("translation", "rotation", "scale")):
                self.err("nodes[%d]: matrix together with TRS" % i)
            if "rotation" in n:
                q = n["rotation"]
                if len(q) != 4 or abs(math.sqrt(sum(v * v for v in q)) - 1) > self.unit_tol:
                    self.err("nodes[%d].rotation is not a unit quaternion" % i)
            if "scale" in n and len(n["scale"]) != 3:
                self.err("nodes[%d].scale needs 3 values" % i)
            if "translation" in n and len(n["translation"]) != 3:
                self.err("nodes[%d].translation needs 3 values" % i)
            lp = n.get("extensions", {}).get("KHR_lights_punctual")
            if lp is not None:
                lights = d.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", [])
                if not (isinstance(lp.get("light"), int) and 0 <= lp["light"] < len(lights)):
                    self.err("nodes[%d]: light index %r out of range" % (i, lp.get("light")))
        for i in range(len(nodes)):          # cycles
            seen, k = set(), i
            while k in parent:
                if k in seen:
                    self.err("node hierarchy has a cycle through node %d" % i)
                    break
                seen.add(k)
                k = parent[k]
        for si, s in enumerate(self.arr("scenes")):
            for r in s.get("nodes", []):
                if self.index("scenes[%d].nodes" % si, r, "nodes") and r in parent:
                    self.err("scenes[%d]: node %d is not a root" % (si, r))

        for mi, m in enumerate(self.arr("meshes")):
            if not m.get("primitives"):
                self.err("meshes[%d] has no primitives" % mi)
            for pi, p in enumerate(m.get("primitives", [])):
                where = "meshes[%d].primitives[%d]" % (mi, pi)
                if "material" in p:
                    self.index(where + ".material", p["material"], "materials")
                if "indices" in p:
                    self.index(where + ".indices", p["indices"], "accessors")
                if "POSITION" not in p.get("attributes", {}):
                    self.err(where + ": no POSITION")
                for a, ai in p.get("attributes", {}).items():
                    self.index(where + "." + a, ai, "accessors")

        for ti, t in enumerate(self.arr("textures")):
            if "source" in t:
                self.index("textures[%d].source" % ti, t["source"], "images")
            if "sampler" in t:
                self.index("textures[%d].sampler" % ti, t["sampler"], "samplers")
        for mi, m in enumerate(self.arr("materials")):
            pbr = m.get("pbrMetallicRoughness", {})
            for k in ("metallicFactor", "roughnessFactor"):
                if k in pbr and not (0 <= pbr[k] <= 1):
                    self.err("materials[%d].%s out of [0, 1]" % (mi, k))
            for k in ("baseColorFactor",):
                if k in pbr and (len(pbr[k]) != 4 or not all(0 <= v <= 1 for v in pbr[k])):
                    self.err("materials[%d].%s must be 4 values in [0, 1]" % (mi, k))
            if "emissiveFactor" in m and (len(m["emissiveFactor"]) != 3 or
                                          not all(0 <= v <= 1 for v in m["emissiveFactor"])):
                self.err("materials[%d].emissiveFactor must be 3 values in [0, 1]" % mi)
            es = m.get("extensions", {}).get("KHR_materials_emissive_strength")
            if es is not None and not (es.get("emissiveStrength", 1.0) >= 0):
                self.err("materials[%d]: emissiveStrength must be >= 0" % mi)
            if m.get("alphaMode", "OPAQUE") not in ("OPAQUE", "MASK", "BLEND"):
                self.err("materials[%d].alphaMode invalid" % mi)
            texrefs = [pbr.get("baseColorTexture"), pbr.get("metallicRoughnessTexture"),
                       m.get("normalTexture"), m.get("occlusionTexture"), m.get("emissiveTexture")]
            for tr in texrefs:
                if tr is not None:
                    self.index("materials[%d] texture" % mi, tr.get("index"), "textures")
        for ci, c in enumerate(self.arr("cameras")):
            if c.get("type") == "perspective":
                p = c.get("perspective", {})
                if not (0 < p.get("yfov", 0) < math.pi) or not (p.get("znear", 0) > 0):
                    self.err("cameras[%d]: yfov must be in (0, pi) and znear > 0" % ci)
                if "zfar" in p and p["zfar"] <= p.get("znear", 0):
                    self.err("cameras[%d]: zfar <= znear" % ci)
                if "aspectRatio" in p and p["aspectRatio"] <= 0:
                    self.err("cameras[%d]: aspectRatio <= 0" % ci)
            elif c.get("type") == "orthographic":
                pass
            else:
                self.err("cameras[%d]: type must be perspective or orthographic" % ci)
        lights = d.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", [])
        for li, l in enumerate(lights):
            if l.get("type") not in ("point", "spot", "directional"):
                self.err("lights[%d]: bad type" % li)
            if l.get("intensity", 1.0) < 0:
                self.err("lights[%d]: negative intensity" % li)
            if l.get("type") == "spot":
                s = l.get("spot", {})
                inner, outer = s.get("innerConeAngle", 0.0), s.get("outerConeAngle", math.pi / 4)
                if not (0 <= inner < outer <= math.pi / 2):
                    self.err("lights[%d]: need 0 <= innerConeAngle < outerConeAngle <= pi/2" % li)

    def check_buffers(self):
        views = self.arr("bufferViews")
        for vi, bv in enumerate(views):
            if not self.index("bufferViews[%d].buffer" % vi, bv.get("buffer"), "buffers"):
                continue
            data = self.buffers[bv["buffer"]]
            bl = self.arr("buffers")[bv["buffer"]].get("byteLength", 0)
            end = bv.get("byteOffset", 0) + bv.get("byteLength", 0)
            if end > bl or (data is not None and end > len(data)):
                self.err("bufferViews[%d] ends at %d, beyond its buffer (%d bytes)" % (vi, end, bl))
            if "byteStride" in bv and not (4 <= bv["byteStride"] <= 252 and bv["byteStride"] % 4 == 0):
                self.err("bufferViews[%d].byteStride must be a multiple of 4 in 4..252" % vi)
        for ai, acc in enumerate(self.arr("accessors")):
            where = "accessors[%d]" % ai
            if acc.get("componentType") not in COMP or acc.get("type") not in NCOMP:
                self.err(where + ": bad componentType or type")
                continue
            _, size = COMP[acc["componentType"]]
            nc = NCOMP[acc["type"]]
            if not isinstance(acc.get("count"), int) or acc["count"] < 1:
                self.err(where + ": count must be >= 1")
                continue
            if "bufferView" in acc:
                if not self.index(where + ".bufferView", acc["bufferView"], "bufferViews"):
                    continue
                bv = views[acc["bufferView"]]
                stride = bv.get("byteStride", size * nc)
                if stride < size * nc:
                    self.err(where + ": byteStride smaller than an element")
                off = acc.get("byteOffset", 0)
                need = off + stride * (acc["count"] - 1) + size * nc
                if need > bv.get("byteLength", 0):
                    self.err(where + ": needs %d bytes of a %d-byte bufferView" % (need, bv.get("byteLength", 0)))
                    continue
                if (bv.get("byteOffset", 0) + off) % size:
                    self.err(where + ": not aligned to its component size")
            data = self.accessor_data(ai)
            if data is None:
                continue
            if acc["componentType"] == 5126 and not np.all(np.isfinite(data)):
                self.err(where + ": non-finite values")
            if ("min" in acc) != ("max" in acc):
                self.err(where + ": min without max or max without min")
            if "min" in acc and "max" in acc:
                mn, mx = data.min(axis=0), data.max(axis=0)
                if len(acc["min"]) != nc or len(acc["max"]) != nc:
                    self.err(where + ": min/max need %d values" % nc)
                elif acc["componentType"] == 5126:
                    if not (np.array_equal(np.float32(acc["min"]), mn) and np.array_equal(np.float32(acc["max"]), mx)):
                        self.err(where + ": min/max %s/%s, data bounds %s/%s" % (
                            acc["min"], acc["max"], mn.tolist(), mx.tolist()))
                elif acc["min"] != mn.tolist() or acc["max"] != mx.tolist():
                    self.err(where + ": min/max differ from the data's bounds")

    def check_primitives(self):
        accs = self.arr("accessors")
        for mi, m in enumerate(self.arr("meshes")):
            for pi, p in enumerate(m.get("primitives", [])):
                where = "meshes[%d].primitives[%d]" % (mi, pi)
                attrs = p.get("attributes", {})
                if any(not (isinstance(a, int) and 0 <= a < len(accs)) for a in attrs.values()):
                    continue
                counts = {k: accs[a]["count"] for k, a in attrs.items()}
                if len(set(counts.values())) > 1:
                    self.err(where + ": attribute counts differ %s" % counts)
                if "POSITION" in attrs:
                    pa = accs[attrs["POSITION"]]
                    if pa.get("type") != "VEC3" or pa.get("componentType") != 5126:
                        self.err(where + ": POSITION must be float VEC3")
                    if "min" not in pa or "max" not in pa:
                        self.err(where + ": POSITION accessor %d has no min/max" % attrs["POSITION"])
                nverts = counts.get("POSITION", 0)
                mode = p.get("mode", 4)
                idx = None
                if "indices" in p and isinstance(p["indices"], int) and 0 <= p["indices"] < len(accs):
                    ia = accs[p["indices"]]
                    if ia.get("componentType") not in (5121, 5123, 5125) or ia.get("type") != "SCALAR":
                        self.err(where + ": indices must be unsigned SCALAR")
                    if "bufferView" in ia and self.arr("bufferViews")[ia["bufferView"]].get("byteStride"):
                        self.err(where + ": index bufferView has a byteStride")
                    d = self.accessor_data(p["indices"])
                    if d is not None:
                        idx = d[:, 0].astype(np.int64)
                        if idx.size and idx.max() >= nverts:
                            self.err(where + ": index %d >= vertex count %d" % (idx.max(), nverts))
                            idx = None
                if "indices" in p and idx is None:
                    continue        # already reported, or the index data is unreadable
                if mode == 4:
                    n = idx.size if idx is not None else nverts
                    if n % 3:
                        self.err(where + ": %d indices/vertices is not a multiple of 3" % n)
                        continue
                    if "POSITION" not in attrs:
                        continue
                    pos = self.accessor_data(attrs["POSITION"])
                    if pos is None:
                        continue
                    tri = idx.reshape(-1, 3) if idx is not None else np.arange(nverts).reshape(-1, 3)
                    if tri.size and tri.max() >= len(pos):
                        continue
                    a, b, c = (pos[tri[:, k]].astype(np.float64) for k in range(3))
                    gn = np.cross(b - a, c - a)
                    area = np.linalg.norm(gn, axis=1)
                    if np.any(area <= 1e-12):
                        self.strict_err(where + ": %d degenerate triangles" % int(np.sum(area <= 1e-12)))
                    if "NORMAL" in attrs:
                        nrm = self.accessor_data(attrs["NORMAL"])
                        if nrm is not None:
                            ln = np.linalg.norm(nrm.astype(np.float64), axis=1)
                            if np.any(np.abs(ln - 1) > 1e-3):
                                self.err(where + ": NORMAL not unit length")
                            vn = nrm[tri].astype(np.float64).sum(axis=1)
                            bad = np.sum(np.einsum("ij,ij->i", vn, gn) <= 0)
                            if bad:
                                self.strict_err(where + ": %d triangles wound against their normals" % int(bad))

    def check_images(self):
        folder = os.path.dirname(os.path.abspath(self.path))
        for ii, im in enumerate(self.arr("images")):
            data = None
            if "bufferView" in im:
                if self.index("images[%d].bufferView" % ii, im["bufferView"], "bufferViews"):
                    bv = self.arr("bufferViews")[im["bufferView"]]
                    buf = self.buffers[bv["buffer"]]
                    if buf is not None:
                        o = bv.get("byteOffset", 0)
                        data = buf[o:o + bv["byteLength"]]
                if "mimeType" not in im:
                    self.err("images[%d]: bufferView image without mimeType" % ii)
            elif "uri" in im:
                uri = im["uri"]
                if uri.startswith("data:"):
                    data = base64.b64decode(uri.partition(",")[2])
                else:
                    full = os.path.normpath(os.path.join(folder, uri))
                    if os.path.isabs(uri) or os.path.commonpath([folder, full]) != folder:
                        self.err("images[%d]: uri leaves the asset's folder" % ii)
                    elif os.path.isfile(full):
                        with open(full, "rb") as f:
                            data = f.read()
                    else:
                        self.err("images[%d]: missing file %r" % (ii, uri))
            if data is None or data[:8] != b"\x89PNG\r\n\x1a\n":
                if data is not None and data[:3] != b"\xff\xd8\xff":
                    self.err("images[%d]: neither PNG nor JPEG" % ii)
                continue
            off = 8
            while off + 12 <= len(data):
                ln, kind = struct.unpack_from(">I4s", data, off)
                body = data[off + 8:off + 8 + ln]
                crc = struct.unpack_from(">I", data, off + 8 + ln)[0] if off + 12 + ln <= len(data) else None
                if crc != zlib.crc32(kind + body) & 0xFFFFFFFF:
                    self.err("images[%d]: bad CRC in chunk %s" % (ii, kind))
                    break
                off += 12 + ln
                if kind == b"IEND":
                    break
            else:
                self.err("images[%d]: PNG without IEND" % ii)

    def check_animations(self):
        accs = self.arr("accessors")
        for an, a in enumerate(self.arr("animations")):
            samplers = a.get("samplers", [])
            for si, s in enumerate(samplers):
                where = "animations[%d].samplers[%d]" % (an, si)
                if not (self.index(where + ".input", s.get("input"), "accessors") and
                        self.index(where + ".output", s.get("output"), "accessors")):
                    continue
                ia = accs[s["input"]]
                if "min" not in ia or "max" not in ia:
                    self.err(where + ": input accessor without min/max")
                t = self.accessor_data(s["input"])
                v = self.accessor_data(s["output"])
                if t is None or v is None:
                    continue
                t = t[:, 0]
                if np.any(np.diff(t) <= 0) or t[0] < 0:
                    self.err(where + ": input times not strictly increasing from >= 0")
                interp = s.get("interpolation", "LINEAR")
                k = 3 if interp == "CUBICSPLINE" else 1
                if interp not in ("LINEAR", "STEP", "CUBICSPLINE"):
                    self.err(where + ": bad interpolation %r" % interp)
                if len(v) != k * len(t):
                    self.err(where + ": %d outputs for %d keys (%s)" % (len(v), len(t), interp))
            for ci, c in enumerate(a.get("channels", [])):
                where = "animations[%d].channels[%d]" % (an, ci)
                if not (isinstance(c.get("sampler"), int) and 0 <= c["sampler"] < len(samplers)):
                    self.err(where + ": bad sampler")
                    continue
                tgt = c.get("target", {})
                if "node" in tgt:
                    self.index(where + ".target.node", tgt["node"], "nodes")
                path = tgt.get("path")
                want = {"translation": "VEC3", "scale": "VEC3", "rotation": "VEC4", "weights": "SCALAR"}
                if path not in want:
                    self.err(where + ": bad path %r" % path)
                    continue
                s = samplers[c["sampler"]]
                if not (isinstance(s.get("output"), int) and 0 <= s["output"] < len(accs)):
                    continue
                if accs[s["output"]].get("type") != want[path]:
                    self.err(where + ": %s output must be %s" % (path, want[path]))
                if path == "rotation" and s.get("interpolation", "LINEAR") != "CUBICSPLINE":
                    v = self.accessor_data(s["output"])
                    if v is not None and accs[s["output"]].get("componentType") == 5126:
                        if np.any(np.abs(np.linalg.norm(v.astype(np.float64), axis=1) - 1) > self.unit_tol):
                            self.err(where + ": rotation keys are not unit quaternions")

    # ---- masks ---------------------------------------------------------------------------------

    def world_matrices(self):
        nodes = self.arr("nodes")
        parent = {}
        for i, n in enumerate(nodes):
            for c in n.get("children", []):
                parent[c] = i
        cache = {}

        def local(n):
            if "matrix" in n:
                return np.array(n["matrix"], np.float64).reshape(4, 4).T
            t = np.array(n.get("translation", [0, 0, 0]), np.float64)
            x, y, z, w = n.get("rotation", [0, 0, 0, 1])
            s = np.array(n.get("scale", [1, 1, 1]), np.float64)
            r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                          [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                          [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
            m = np.eye(4)
            m[:3, :3] = r * s
            m[:3, 3] = t
            return m

        def world(i):
            if i not in cache:
                m = local(nodes[i])
                cache[i] = world(parent[i]) @ m if i in parent else m
            return cache[i]
        return world

    def mesh_triangles(self, mesh_index, matrix):
        """World-space float64 triangles (n, 3, 3) and the float32 local vertices of a mesh."""
        out, locs = [], []
        for p in self.arr("meshes")[mesh_index].get("primitives", []):
            pos = self.accessor_data(p["attributes"]["POSITION"])
            if pos is None:
                continue
            idx = self.accessor_data(p["indices"])[:, 0] if "indices" in p else np.arange(len(pos))
            w = (np.c_[pos.astype(np.float64), np.ones(len(pos))] @ matrix.T)[:, :3]
            out.append(w[idx.reshape(-1, 3)])
            locs.append(pos[idx.reshape(-1, 3)])
        if not out:
            return np.zeros((0, 3, 3)), np.zeros((0, 3, 3), np.float32)
        return np.concatenate(out), np.concatenate(locs)

    def check_masks(self):
        nodes = self.arr("nodes")
        world = self.world_matrices()
        masks = {}
        for i, n in enumerate(nodes):
            name = n.get("extras", {}).get("fx_mask") if isinstance(n.get("extras"), dict) else None
            if name is None:
                continue
            if not isinstance(name, str) or not name:
                self.err("nodes[%d]: extras.fx_mask must be a non-empty string" % i)
                continue
            if name in masks:
                self.err("mask %r declared twice (nodes %d and %d)" % (name, masks[name], i))
            if "mesh" not in n:
                self.err("mask %r: node %d has no mesh" % (name, i))
                continue
            masks[name] = i
        self.mask_report = []
        for i, n in enumerate(nodes):
            ex = n.get("extras", {})
            if not isinstance(ex, dict) or "fx_openings" not in ex:
                continue
            if "mesh" not in n:
                self.err("nodes[%d]: fx_openings on a node without a mesh" % i)
                continue
            wall, _ = self.mesh_triangles(n["mesh"], world(i))
            for name in ex["fx_openings"]:
                if name not in masks:
                    self.err("nodes[%d] lists opening %r, but no node has extras.fx_mask %r" % (i, name, name))
            names = [nm for nm in ex["fx_openings"] if nm in masks]
            self.check_wall(n.get("name", "nodes[%d]" % i), wall,
                            {nm: self.mesh_triangles(nodes[masks[nm]]["mesh"], world(masks[nm])) for nm in names})

    def check_wall(self, wname, wall, masks):
        # The wall's front face: the triangles in the plane of the mask polygons, facing the
        # same way. Each mask must be planar; take the plane from the first mask.
        if not masks:
            return
        plane = None
        if len(wall) == 0 or any(len(t) == 0 for t, _ in masks.values()):
            self.err("%s or one of its masks has no readable triangles" % wname)
            return
        for name, (tris, _) in masks.items():
            gn = np.cross(tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0])
            nrm = gn.sum(axis=0)
            nrm /= np.linalg.norm(nrm)
            dist = tris.reshape(-1, 3) @ nrm
            if np.ptp(dist) > 1e-6:
                self.err("mask %r is not planar (spread %.3g m)" % (name, np.ptp(dist)))
            if np.any(gn @ nrm <= 0):
                self.err("mask %r: triangles face different ways" % name)
            if plane is None:
                plane = (nrm, float(np.mean(dist)))
            elif abs(nrm @ plane[0] - 1) > 1e-9 or abs(np.mean(dist) - plane[1]) > 1e-6:
                self.err("mask %r is not in the plane of the other masks of %s" % (name, wname))
        nrm, off = plane
        wn = np.cross(wall[:, 1] - wall[:, 0], wall[:, 2] - wall[:, 0])
        wn /= np.linalg.norm(wn, axis=1)[:, None]
        onplane = np.all(np.abs(wall @ nrm - off) < 1e-6, axis=1) & (wn @ nrm > 1 - 1e-9)
        front = wall[onplane]
        if len(front) == 0:
            self.err("%s: no front face coplanar with its masks" % wname)
            return
        # 2D frame in the plane
        u = np.cross(nrm, [0, 1, 0]) if abs(nrm[1]) < 0.9 else np.cross(nrm, [1, 0, 0])
        u /= np.linalg.norm(u)
        v = np.cross(nrm, u)
        to2 = lambda t: np.stack([t @ u, t @ v], axis=-1)

        def boundary(tris_local):
            """Boundary loops (as sets of exact float32 vertex tuples) of a triangle set."""
            count = {}
            for t in tris_local:
                vs = [tuple(np.float32(c) for c in p) for p in t]
                for k in range(3):
                    e = (vs[k], vs[(k + 1) % 3])
                    key = frozenset(e)
                    count[key] = count.get(key, 0) + 1
            edges = [tuple(k) for k, c in count.items() if c == 1]
            adj = {}
            for a, b in edges:
                adj.setdefault(a, []).append(b)
                adj.setdefault(b, []).append(a)
            loops, seen = [], set()
            for start in adj:
                if start in seen:
                    continue
                loop, stack = set(), [start]
                while stack:
                    p = stack.pop()
                    if p in loop:
                        continue
                    loop.add(p)
                    stack.extend(adj[p])
                seen |= loop
                loops.append(frozenset(loop))
            return loops

        # wall front boundary loops in float32 world coordinates (the masks use identity-like
        # transforms in the default scene; compare in world space rounded to float32)
        wall_loops = boundary(front)
        area2 = lambda t2: 0.5 * np.abs(np.cross(t2[:, 1] - t2[:, 0], t2[:, 2] - t2[:, 0]))
        for name, (tris, _) in masks.items():
            mloops = boundary(tris)
            if len(mloops) != 1:
                self.err("mask %r has %d boundary loops, expected 1" % (name, len(mloops)))
                continue
            if mloops[0] not in wall_loops:
                self.err("mask %r: its outline is not one of %s's hole outlines" % (name, wname))
            self.mask_report.append("%s in %s: %d vertices, area %.4f m^2" % (
                name, wname, len(mloops[0]), float(area2(to2(tris)).sum())))
        # tiling: sample points over the outer rectangle (odd offsets avoid edges); each must be
        # covered exactly once by the wall's front face or a mask
        f2 = to2(front)
        allm = np.concatenate([to2(t) for t, _ in masks.values()])
        lo, hi = f2.reshape(-1, 2).min(axis=0), f2.reshape(-1, 2).max(axis=0)
        nx, ny = 401, 163
        gx = lo[0] + (np.arange(nx) + 0.5 + 0.1234567) / (nx + 1) * (hi[0] - lo[0])
        gy = lo[1] + (np.arange(ny) + 0.5 + 0.0765432) / (ny + 1) * (hi[1] - lo[1])
        P = np.stack(np.meshgrid(gx, gy), axis=-1).reshape(-1, 2)

        def cover(t2):
            c = np.zeros(len(P), np.int32)
            for a, b, cc in t2:
                s = np.sign(np.cross(b - a, cc - a))
                d0 = np.cross(b - a, P - a) * s
                d1 = np.cross(cc - b, P - b) * s
                d2 = np.cross(a - cc, P - cc) * s
                c += ((d0 > 0) & (d1 > 0) & (d2 > 0))
            return c
        cw, cm = cover(f2), cover(allm)
        total = cw + cm
        if np.any(total != 1):
            self.err("%s: wall front + masks do not tile the wall: %d sample points covered 0 times, "
                     "%d more than once" % (wname, int(np.sum(total == 0)), int(np.sum(total > 1))))
        if np.any((cw > 0) & (cm > 0)):
            self.err("%s: a mask overlaps the wall's surface" % wname)

    def run(self):
        if not self.load():
            return self.errors
        for step in (self.check_structure, self.check_buffers, self.check_primitives,
                     self.check_images, self.check_animations, self.check_masks):
            try:
                step()
            except Exception as e:        # a broken file must not crash the checker silently
                self.err("%s failed: %s: %s" % (step.__name__, type(e).__name__, e))
        return self.errors


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 2 if len(argv) < 2 else 0
    strict = "--strict" in argv
    paths = [a for a in argv[1:] if a != "--strict"]
    bad = 0
    for path in paths:
        c = Checker(path, strict)
        errs = c.run()
        for w in c.warnings:
            print(w, file=sys.stderr)
        for e in errs:
            print(e, file=sys.stderr)
        if errs:
            bad += 1
            continue
        d = c.doc
        ntris = 0
        for m in d.get("meshes", []):
            for p in m["primitives"]:
                ntris += d["accessors"][p["indices"]]["count"] // 3 if "indices" in p else \
                    d["accessors"][p["attributes"]["POSITION"]]["count"] // 3
        print("%s: ok: %d nodes, %d meshes, %d triangles, %d materials, %d textures, %d cameras, "
              "%d lights, %d animations" % (
                  path, len(d.get("nodes", [])), len(d.get("meshes", [])), ntris,
                  len(d.get("materials", [])), len(d.get("textures", [])), len(d.get("cameras", [])),
                  len(d.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", [])),
                  len(d.get("animations", []))))
        for line in getattr(c, "mask_report", []):
            print("  mask " + line)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
