#!/usr/bin/env bash
# --out-mesh from the command line: a .ply and a .glb written in one run with the PNG (read back
# here: counts, colours, radiosity), and the outputs' rules: an unknown extension is refused
# before the scene is even read (one line, exit status 2, nothing written), as is a mesh written
# twice to one file; a failed write leaves the earlier files as they were.
# Usage: mesh_outputs.sh path/to/multipath
set -u
multipath=$1
source "$(dirname "$0")/output_test_common.sh"

# The scene's lamp has radiosity 1 exactly, its white quad (facing -z, into the void) 0; each is
# cut into 5 x 5 patches (36 corners).
run "${scene[@]}" --out-png "$out/r.png" --out-mesh "$out/r.ply" --out-mesh "$out/r.glb" 2>"$work/run.err" ||
  { fail "good run: exit status $?"; cat "$work/run.err"; }
python3 - "$out/r.ply" "$out/r.glb" <<'EOF' || fail "meshes read back wrong"
import json, struct, sys
ok = True
def check(what, got, expected):
    global ok
    if got != expected:
        print(f"FAIL {what}: {got!r}, expected {expected!r}")
        ok = False

ply = open(sys.argv[1], "rb").read()
end = ply.index(b"end_header\n") + len(b"end_header\n")
header = ply[:end].decode().splitlines()
check("ply format", header[1], "format binary_little_endian 1.0")
counts = {w[1]: int(w[2]) for w in (line.split() for line in header) if w[0] == "element"}
check("ply counts", counts, {"vertex": 72, "face": 50})
# x y z, red green blue, radiosity r g b: the lamp's vertices (z = 0, both sides) are told apart by
# their radiosity: 1 and white (the camera sees only the lamp: its 95th percentile is 1), or 0 and black.
lit = dark = 0
for v in range(72):
    x, y, z, r, g, b, br, bg, bb = struct.unpack_from("<3f3B3f", ply, end + 27 * v)
    if (r, g, b, br, bg, bb) == (255, 255, 255, 1.0, 1.0, 1.0): lit += 1
    elif (r, g, b, br, bg, bb) == (0, 0, 0, 0.0, 0.0, 0.0): dark += 1
check("ply lamp and white vertices", (lit, dark), (36, 36))
faces = end + 27 * 72
for f in range(50):
    check("ply face size", ply[faces], 4)
    faces += 1 + 16
check("ply size", len(ply), faces)

glb = open(sys.argv[2], "rb").read()
magic, version, length = struct.unpack_from("<4sII", glb, 0)
check("glb header", (magic, version, length), (b"glTF", 2, len(glb)))
json_length, json_type = struct.unpack_from("<I4s", glb, 12)
check("glb JSON chunk", (json_type, json_length % 4), (b"JSON", 0))
gltf = json.loads(glb[20:20 + json_length])
bin_length, bin_type = struct.unpack_from("<I4s", glb, 20 + json_length)
check("glb BIN chunk", (bin_type, bin_length % 4, 28 + json_length + bin_length), (b"BIN\0", 0, len(glb)))
check("glb version", gltf["asset"]["version"], "2.0")
primitive = gltf["meshes"][0]["primitives"][0]
accessors = gltf["accessors"]
position = accessors[primitive["attributes"]["POSITION"]]
check("glb vertices", position["count"], 72)
check("glb bounds", (position["min"], position["max"]), ([0, 0, 0], [1, 1, 0]))
check("glb triangles", accessors[primitive["indices"]]["count"], 3 * 100)
colour = accessors[primitive["attributes"]["COLOR_0"]]
view = gltf["bufferViews"][colour["bufferView"]]
colours = struct.unpack_from("<216f", glb, 28 + json_length + view["byteOffset"])
check("glb lamp and white colours", (colours.count(1.0), colours.count(0.0)), (108, 108))
sys.exit(0 if ok else 1)
EOF

before=$(snapshot)
refused_run stl "multipath: error: --out-mesh $out/x.stl: unknown mesh format '.stl' (expected .ply or .glb)" \
  "${scene[@]}" --out-mesh "$out/r.ply" --out-mesh "$out/x.stl"
# Before the scene is read: a missing scene is not what it complains about.
refused_run stl_before_scene "--out-mesh x.stl: unknown mesh format '.stl'" --scene "$work/none.obj" --out-mesh x.stl
refused_run no_extension "--out-mesh $out/mesh: unknown mesh format ''" "${scene[@]}" --out-mesh "$out/mesh"
refused_run same_mesh_twice "--out-mesh $out/r.ply: the same file as --out-mesh $out/r.ply" \
  "${scene[@]}" --out-mesh "$out/r.ply" --out-mesh "$out/r.ply"
refused_run mesh_over_png "--out-mesh $out/r.glb: the same file as --out-png $out/r.glb" \
  "${scene[@]}" --out-png "$out/r.glb" --out-mesh "$out/r.glb"
refused_run one_file_per_option "argument was not expected: $out/b.glb" \
  "${scene[@]}" --out-mesh "$out/a.ply" "$out/b.glb"
refused_run crease_angle "--crease-angle: '181' is not a number in [0, 180]" "${scene[@]}" --crease-angle 181

# A write that fails late (the glTF, after the PLY of 3 kB was written: past `ulimit -f 4`, 4 kB):
# exit status 1, the earlier files as they were, no temporary left.
(ulimit -f 4; run "${scene[@]}" --out-mesh "$out/r.ply" --out-mesh "$out/r.glb" 2> "$work/full.err")
status=$?
[ "$status" -eq 1 ] || fail "file too large: exit status $status, expected 1"
grep -qF -- "--out-mesh $out/r.glb: cannot write" "$work/full.err" || { fail "file too large: no message:"; cat "$work/full.err"; }
[ "$(snapshot)" = "$before" ] || fail "file too large: files changed"

[ "$failures" -eq 0 ] && echo "meshes written and read back; bad names refused"
exit $((failures > 0))
