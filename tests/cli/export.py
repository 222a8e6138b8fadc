#!/usr/bin/env python3
"""`wavetank export` and `wavetank mesh` end to end: what ParaView, Blender
and glTF viewers read is the result's data.

A small run (a pre-tensioned 12 x 10 tank, periodic in x so the normals
wrap, four snapshots) is written twice: once recording normals.npy (the
run's Model::normals) and velocities.npy, and once without. Then:
  --xdmf  the .h5's datasets equal the result's .npy snapshots (positions,
          heights bitwise; normals bitwise the recorded ones, also for the
          run that did not record them: one formula; velocity bitwise, and
          only where recorded), the .xdmf parses
          (xml.etree), its Time values are snapshots.csv's, every DataItem
          names a dataset of the .h5 with the dimensions it states;
  --glb   passes gltf_validate.py (the glTF 2.0 rules) and its decoded
          frames equal the snapshots to float32 rounding;
  mesh    the PLY's nx ny nz are unit and the run's normals;
and the output rules: an existing output is replaced only with --force and
only when wavetank wrote it; refusals exit 2 and leave everything as it was.

usage: export.py CLI SRC WORK
"""
import hashlib
import json
import os
import shutil
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gltf_validate  # noqa: E402
from cli_harness import check, finish, run, start  # noqa: E402

CLI, SRC, WORK = start()
SCENE = os.path.join(SRC, "experiments", "scenes", "paper_fig4.toml")
SMALL = ["--set", "grid.nx=12", "--set", "grid.ny=10", "--set", "model.s=0.9", "--set", "time.t_end=6.0",
         "--set", "record.snapshots=[0.0,2.0,4.0,6.0]", "--set", "record.probes=[]",
         "--set", "disturbance.0.center=[5.5,4.5]", "--set", "boundary.west=periodic",
         "--set", "boundary.east=periodic", "--quiet"]
F32 = 2.0 ** -24  # float32 rounding, relative


def digest(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest() if os.path.exists(path) else None


REC, BARE = os.path.join(WORK, "rec"), os.path.join(WORK, "bare")
rc, err = run("simulate", SCENE, *SMALL, "--set", "record.normals=true", "--set", "record.velocity=true", "--out", REC)
assert rc == 0, err
rc, err = run("simulate", SCENE, *SMALL, "--out", BARE)
assert rc == 0, err
times = [float(line.split(",")[1]) for line in open(os.path.join(REC, "snapshots.csv")).read().split("\n")[1:] if line]
P = np.load(os.path.join(REC, "positions.npy"))
H = np.load(os.path.join(REC, "heights.npy"))
N = np.load(os.path.join(REC, "normals.npy"))
V = np.load(os.path.join(REC, "velocities.npy"))
S, ny, nx = H.shape
check(V.shape == P.shape and np.any(V != 0), "velocities.npy is not [S, ny, nx, 3] of a moving surface")
check(not os.path.exists(os.path.join(BARE, "velocities.npy")), "velocities.npy written without record.velocity")
check(np.array_equal(P, np.load(os.path.join(BARE, "positions.npy"))), "the two runs differ (recording changed the run)")

# ---- XDMF + HDF5 ------------------------------------------------------------------
for name, res in (("rec", REC), ("bare", BARE)):
    out = os.path.join(WORK, name + ".xdmf")
    rc, err = run("export", res, "--xdmf", out)
    check(rc == 0, "export --xdmf %s: exit %d: %s" % (name, rc, err))
    h5 = h5py.File(os.path.join(WORK, name + ".h5"), "r")
    check(h5.attrs["written_by"] in (b"wavetank", "wavetank"), "the .h5 has no written_by marker")
    check(np.array_equal(h5["time"][()], times), "/time is not snapshots.csv's t")
    tri = h5["topology"][()]
    check(tri.shape == (2 * (nx - 1) * (ny - 1), 3) and tri.min() == 0 and tri.max() == nx * ny - 1,
          "/topology is not the full triangulation of the grid")
    for k in range(S):
        g = h5["frames/%06d" % k]
        check(np.array_equal(g["positions"][()], P[k].reshape(-1, 3)), "%s frame %d positions" % (name, k))
        check(np.array_equal(g["height"][()], H[k].reshape(-1)), "%s frame %d heights" % (name, k))
        # bitwise: the exporter applies the run's own normal formula to the same positions
        check(np.array_equal(g["normal"][()], N[k].reshape(-1, 3)), "%s frame %d normals" % (name, k))
        if name == "rec":
            check(np.array_equal(g["velocity"][()], V[k].reshape(-1, 3)), "%s frame %d velocities" % (name, k))
        else:
            check("velocity" not in g, "%s frame %d: a velocity the result did not record" % (name, k))
    root = ET.parse(out).getroot()
    check(root.tag == "Xdmf" and root.get("Version") == "3.0", "not an XDMF 3 document")
    coll = root.find("Domain/Grid")
    check(coll.get("GridType") == "Collection" and coll.get("CollectionType") == "Temporal", "not a Temporal collection")
    grids = coll.findall("Grid")
    check(len(grids) == S, "%d grids for %d snapshots" % (len(grids), S))
    check([float(g.find("Time").get("Value")) for g in grids] == times, "the Time values are not snapshots.csv's")
    for g in grids:
        check(g.get("GridType") == "Uniform", "a grid is not Uniform")
        topo = g.find("Topology")
        check(topo.get("TopologyType") == "Triangle" and int(topo.get("NumberOfElements")) == len(tri),
              "Topology is not the %d triangles" % len(tri))
        check(g.find("Geometry").get("GeometryType") == "XYZ", "Geometry is not XYZ")
        attrs = {a.get("Name"): a for a in g.findall("Attribute")}
        want = {"height", "normal"} | ({"velocity"} if name == "rec" else set())
        check(set(attrs) == want and all(a.get("Center") == "Node" for a in attrs.values()),
              "the attributes are not %s at the nodes" % sorted(want))
        for item in g.iter("DataItem"):
            file, path = item.text.strip().split(":", 1)
            check(file == name + ".h5", "DataItem names %s" % file)
            check(path in h5, "DataItem %s is not in the .h5" % path)
            if path in h5:
                dims = tuple(int(d) for d in item.get("Dimensions").split())
                check(dims == h5[path].shape, "DataItem %s: Dimensions %s, dataset %s" % (path, dims, h5[path].shape))
                prec = int(item.get("Precision"))
                check(prec == h5[path].dtype.itemsize, "DataItem %s: Precision %d" % (path, prec))
    h5.close()

# the output rules: no replacing without --force; with it only wavetank's files
X = os.path.join(WORK, "rec.xdmf")
before = (digest(X), digest(X[:-5] + ".h5"))
rc, err = run("export", REC, "--xdmf", X)
check(rc == 2 and "--force" in err and (digest(X), digest(X[:-5] + ".h5")) == before, "existing .xdmf: %d %s" % (rc, err))
rc, err = run("export", REC, "--xdmf", X, "--force")
check(rc == 0, "export --force over its own files: %d %s" % (rc, err))
foreign = os.path.join(WORK, "foreign")
open(foreign + ".h5", "w").write("not wavetank's\n")
rc, err = run("export", REC, "--xdmf", foreign + ".xdmf", "--force")
check(rc == 2 and "foreign.h5" in err and not os.path.exists(foreign + ".xdmf") and
      open(foreign + ".h5").read() == "not wavetank's\n", "a foreign .h5 replaced: %d %s" % (rc, err))
for args, says in ((["--xdmf", os.path.join(WORK, "x.vtk")], ".xdmf"), ([], "exactly one"),
                   (["--glb", os.path.join(WORK, "s.glb"), "--snapshot", str(S)], "--snapshot %d" % S),
                   (["--glb", os.path.join(WORK, "s.gltf")], ".glb")):
    rc, err = run("export", REC, *args)
    check(rc == 2 and says in err, "export %s: %d %s" % (args, rc, err))
check(not [f for f in os.listdir(WORK) if f.startswith(("x.", "s."))], "a refused export wrote something")
notres = os.path.join(WORK, "notres")
os.makedirs(notres)
rc, err = run("export", notres, "--glb", os.path.join(WORK, "n.glb"))
check(rc == 2 and "meta.json" in err and not os.path.exists(os.path.join(WORK, "n.glb")), "not a result: %d %s" % (rc, err))

# a result written before meta.json carried the marker (a provenance git revision): still a wavetank result
LEGACY = os.path.join(WORK, "legacy")
shutil.copytree(BARE, LEGACY)
meta = json.load(open(os.path.join(LEGACY, "meta.json")))
del meta["written_by"], meta["files"]
json.dump(meta, open(os.path.join(LEGACY, "meta.json"), "w"))
rc, err = run("export", LEGACY, "--glb", os.path.join(WORK, "legacy.glb"))
check(rc == 0, "a result from before the marker: %d %s" % (rc, err))

# ---- glTF -------------------------------------------------------------------------
for label, extra, ks in (("sequence", [], list(range(S))), ("snapshot", ["--snapshot", "2"], [2])):
    out = os.path.join(WORK, label + ".glb")
    rc, err = run("export", BARE, "--glb", out, *extra)
    check(rc == 0, "export --glb %s: %d %s" % (label, rc, err))
    try:
        g, b = gltf_validate.validate(out)
    except gltf_validate.Invalid as e:
        check(False, "%s.glb: %s" % (label, e))
        continue
    ft, fp, fn, idx = gltf_validate.frames(g, b)
    check(len(fp) == len(ks), "%s: %d frames, expected %d" % (label, len(fp), len(ks)))
    if len(ks) > 1:
        check(np.array_equal(np.array(ft), np.float32([times[k] for k in ks])), "%s: the animation times" % label)
    check(np.array_equal(idx, h5py.File(os.path.join(WORK, "bare.h5"), "r")["topology"][()]), "%s: indices" % label)
    p0 = P[ks[0]].reshape(-1, 3)
    for f, k in enumerate(ks):
        want = P[k].reshape(-1, 3)
        # frame 0 is one float32 rounding of the snapshot; frame k is float32(p0) +
        # float32(pk - p0), summed in float32: three roundings of |p0| + |pk - p0|
        bound = 3 * F32 * (np.abs(p0) + np.abs(want - p0)) + 1e-30
        check(np.all(np.abs(fp[f] - want) <= bound), "%s frame %d: positions are not the snapshot's" % (label, f))
        check(np.all(np.abs(fn[f] - N[k].reshape(-1, 3)) <= 3 * F32 * 2), "%s frame %d: normals" % (label, f))
rc, err = run("export", BARE, "--glb", os.path.join(WORK, "sequence.glb"), "--force")
check(rc == 0, "export --glb --force over its own file: %d %s" % (rc, err))

# ---- PLY normals (computed: BARE recorded none) -----------------------------------
ply = os.path.join(WORK, "s1.ply")
rc, err = run("mesh", BARE, "--snapshot", "1", "--out", ply, "--ascii")
check(rc == 0, "mesh: %d %s" % (rc, err))
lines = open(ply).read().split("\n")
end = lines.index("end_header")
check("property float nx" in lines[:end], "the PLY has no normals")
vert = np.array([[float(x) for x in line.split()] for line in lines[end + 1:end + 1 + nx * ny]])
# vertices are numbered by first use in the triangles: find each one's node by its position
node = np.argmin(np.linalg.norm(vert[:, None, :3] - P[1].reshape(1, -1, 3), axis=2), axis=1)
check(len(set(node)) == nx * ny, "the PLY's vertices are not the grid's nodes")
nrm = vert[:, 3:6]
# ASCII %.9g of float32: within 2^-24 relative of the double normal
check(np.max(np.abs(np.linalg.norm(nrm, axis=1) - 1)) <= 3 * F32, "PLY normals are not unit")
check(np.max(np.abs(nrm - N[1].reshape(-1, 3)[node])) <= F32, "PLY normals are not the run's")

finish()
