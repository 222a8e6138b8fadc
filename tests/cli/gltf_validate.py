#!/usr/bin/env python3
"""A validator for the .glb files `wavetank export --glb` writes, against the
rules of the glTF 2.0 specification (Khronos) that matter for them, and a
decoder of their frames.

  validate(path) -> (gltf JSON, BIN bytes)   raises Invalid naming the rule
  frames(gltf, bin) -> (times, [positions [N,3]], [normals [N,3]], indices [T,3])

Rules checked: the GLB header (magic, version 2, total length) and its two
chunks (JSON then BIN, 4-byte aligned); asset.version "2.0"; every
bufferView inside its buffer and the buffer's byteLength within the BIN
chunk; every accessor's byteOffset + count x element size inside its
bufferView, a componentType and type the spec defines, aligned to its
component size; min and max present on every POSITION accessor (the base
and each morph target's) and equal to the data's bounds; indices below the
vertex count; normals of length 1 (base + each target's delta); morph
targets with the same attributes as each other; each animation sampler's
input strictly increasing, non-negative, with min/max, and its output count
= input count x the number of weights.

usage: gltf_validate.py FILE.glb   (prints what it found, exit 1 when invalid)
"""
import json
import struct
import sys

import numpy as np

COMPONENTS = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
TYPES = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
# normals are float32 unit vectors: their length is 1 within a few float32
# roundings (2^-24 each) of the double normal and of the base + delta sum
UNIT_TOL = 8 * 2.0 ** -24


class Invalid(Exception):
    pass


def need(cond, what):
    if not cond:
        raise Invalid(what)


def read_glb(path):
    data = open(path, "rb").read()
    need(len(data) >= 20, "shorter than a GLB header")
    magic, version, length = struct.unpack_from("<III", data, 0)
    need(magic == 0x46546C67, "GLB magic is not 'glTF'")
    need(version == 2, "GLB version %d, expected 2" % version)
    need(length == len(data), "GLB header length %d, file has %d bytes" % (length, len(data)))
    jlen, jtype = struct.unpack_from("<II", data, 12)
    need(jtype == 0x4E4F534A, "first chunk is not JSON")
    need(jlen % 4 == 0 and 20 + jlen <= len(data), "JSON chunk length %d not aligned or past the end" % jlen)
    gltf = json.loads(data[20:20 + jlen].decode("utf-8"))
    at = 20 + jlen
    binary = b""
    if at < len(data):
        blen, btype = struct.unpack_from("<II", data, at)
        need(btype == 0x004E4942, "second chunk is not BIN")
        need(blen % 4 == 0 and at + 8 + blen == len(data), "BIN chunk length %d not aligned or not the rest" % blen)
        binary = data[at + 8:at + 8 + blen]
    return gltf, binary


def accessor_data(gltf, binary, index):
    """The accessor's elements as a numpy array [count, ncomp], after checking its bounds."""
    acc = gltf["accessors"][index]
    need(acc.get("componentType") in COMPONENTS, "accessor %d: componentType %s" % (index, acc.get("componentType")))
    need(acc.get("type") in TYPES, "accessor %d: type %s" % (index, acc.get("type")))
    dtype, ncomp = np.dtype(COMPONENTS[acc["componentType"]]), TYPES[acc["type"]]
    count, offset = acc["count"], acc.get("byteOffset", 0)
    need(count >= 1, "accessor %d: count %d < 1" % (index, count))
    view = gltf["bufferViews"][acc["bufferView"]]
    stride = view.get("byteStride", dtype.itemsize * ncomp)
    need(stride == dtype.itemsize * ncomp, "accessor %d: interleaved views are not written by wavetank" % index)
    need(offset % dtype.itemsize == 0 and (view.get("byteOffset", 0) + offset) % dtype.itemsize == 0,
         "accessor %d: not aligned to its component size" % index)
    need(offset + stride * count <= view["byteLength"],
         "accessor %d: byteOffset %d + %d elements x %d bytes past its bufferView's byteLength %d"
         % (index, offset, count, stride, view["byteLength"]))
    start = view.get("byteOffset", 0) + offset
    return np.frombuffer(binary, dtype=dtype.newbyteorder("<"), count=count * ncomp, offset=start).reshape(count, ncomp)


def check_bounds(gltf, data, index, what):
    acc = gltf["accessors"][index]
    need("min" in acc and "max" in acc, "%s accessor %d has no min/max" % (what, index))
    need(len(acc["min"]) == data.shape[1] and len(acc["max"]) == data.shape[1], "%s accessor %d: min/max size" % (what, index))
    need(np.array_equal(np.array(acc["min"], dtype=data.dtype), data.min(axis=0)) and
         np.array_equal(np.array(acc["max"], dtype=data.dtype), data.max(axis=0)),
         "%s accessor %d: min/max are not the data's bounds" % (what, index))


def check_unit(normals, what):
    lengths = np.linalg.norm(normals.astype(np.float64), axis=1)
    worst = np.max(np.abs(lengths - 1))
    need(worst <= UNIT_TOL, "%s: a normal of length 1 %+g" % (what, worst))


def validate(path):
    gltf, binary = read_glb(path)
    need(gltf.get("asset", {}).get("version") == "2.0", "asset.version is not \"2.0\"")
    buffers = gltf.get("buffers", [])
    need(len(buffers) == 1 and "uri" not in buffers[0], "a .glb holds one buffer, the BIN chunk")
    need(buffers[0]["byteLength"] <= len(binary), "buffer byteLength %d > the BIN chunk's %d"
         % (buffers[0]["byteLength"], len(binary)))
    for i, v in enumerate(gltf.get("bufferViews", [])):
        need(v.get("byteOffset", 0) + v["byteLength"] <= buffers[v["buffer"]]["byteLength"],
             "bufferView %d: byteOffset + byteLength past its buffer" % i)
    for mesh in gltf["meshes"]:
        for prim in mesh["primitives"]:
            attrs = prim["attributes"]
            pos = accessor_data(gltf, binary, attrs["POSITION"])
            check_bounds(gltf, pos, attrs["POSITION"], "POSITION")
            nrm = accessor_data(gltf, binary, attrs["NORMAL"])
            need(nrm.shape == pos.shape, "NORMAL count is not POSITION's")
            check_unit(nrm, "NORMAL")
            idx = accessor_data(gltf, binary, prim["indices"])
            need(prim.get("mode", 4) == 4 and idx.size % 3 == 0, "not a triangle list")
            need(int(idx.max()) < pos.shape[0], "index %d >= vertex count %d" % (int(idx.max()), pos.shape[0]))
            targets = prim.get("targets", [])
            need(len(mesh.get("weights", [])) == len(targets), "mesh.weights does not match the targets")
            for t, target in enumerate(targets):
                need(set(target) == {"POSITION", "NORMAL"}, "target %d: attributes %s" % (t, sorted(target)))
                d = accessor_data(gltf, binary, target["POSITION"])
                check_bounds(gltf, d, target["POSITION"], "target %d POSITION" % t)
                need(d.shape == pos.shape, "target %d: count is not the base's" % t)
                dn = accessor_data(gltf, binary, target["NORMAL"])
                check_unit(nrm.astype(np.float64) + dn, "target %d NORMAL (base + delta)" % t)
    for a, anim in enumerate(gltf.get("animations", [])):
        for s, sampler in enumerate(anim["samplers"]):
            t = accessor_data(gltf, binary, sampler["input"])[:, 0]
            check_bounds(gltf, t[:, None], sampler["input"], "animation %d sampler %d input" % (a, s))
            need(t[0] >= 0 and np.all(np.diff(t) > 0), "animation %d sampler %d: input not strictly increasing" % (a, s))
            out = accessor_data(gltf, binary, sampler["output"])
            for ch in anim["channels"]:
                if ch["sampler"] == s and ch["target"]["path"] == "weights":
                    nw = len(gltf["meshes"][gltf["nodes"][ch["target"]["node"]]["mesh"]]["weights"])
                    need(out.size == t.size * nw, "animation %d sampler %d: output is not input x weights" % (a, s))
    return gltf, binary


def frames(gltf, binary):
    """Every frame the file holds, decoded: frame 0 is the base, frame k the
    base plus target k-1's deltas (the weight 1 the animation gives it at
    times[k]), summed in float32 as a viewer does."""
    prim = gltf["meshes"][0]["primitives"][0]
    pos = accessor_data(gltf, binary, prim["attributes"]["POSITION"])
    nrm = accessor_data(gltf, binary, prim["attributes"]["NORMAL"])
    P, Nn = [pos.copy()], [nrm.copy()]
    for target in prim.get("targets", []):
        P.append(pos + accessor_data(gltf, binary, target["POSITION"]))
        Nn.append(nrm + accessor_data(gltf, binary, target["NORMAL"]))
    times = [0.0]
    if gltf.get("animations"):
        sampler = gltf["animations"][0]["samplers"][0]
        times = list(accessor_data(gltf, binary, sampler["input"])[:, 0])
        w = accessor_data(gltf, binary, sampler["output"])[:, 0].reshape(len(times), -1)
        expect = np.zeros_like(w)
        for k in range(1, len(times)):
            expect[k, k - 1] = 1
        need(np.array_equal(w, expect), "the weights are not one target per snapshot")
    return times, P, Nn, accessor_data(gltf, binary, prim["indices"]).reshape(-1, 3)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__)
        sys.exit(2)
    try:
        g, b = validate(sys.argv[1])
    except Invalid as e:
        print("%s: invalid: %s" % (sys.argv[1], e))
        sys.exit(1)
    times, P, _, idx = frames(g, b)
    print("%s: valid glTF 2.0, %d frames of %d vertices, %d triangles" % (sys.argv[1], len(P), P[0].shape[0], len(idx)))
