"""Checks, inside Blender, what tests/blender_import.sh made (run with blender --background
--python tests/blender_check_import.py -- ARGS):

    --obj HAIR.obj       hairgan's default OBJ of the strands (written by `hairgan convert`, i.e.
                         by the C++ reader and writer, not by the script under test): imported
                         with Blender's default OBJ importer it must give exactly one vertex per
                         `v` line and one edge per `l a b` line, at the converted positions; its
                         points and strands (chains of segments) are the reference for the rest
    --bust BUST.obj      the bust the hair was imported onto
    --blend FILE.blend R0 R1   a scene saved by scripts/blender_import_hair.py, with the expected
                         radius at the root and the tip of each strand (metres; repeatable)

Axis conversion checked: a model-space point (x, y, z) (y up, +z towards the camera) must lie at
(x, -z, y) in Blender's world (z up), for the bust and the hair alike. Points must match the file
within 1e-5 m. Exits 1 with the failures listed.
"""

import sys

import bpy

TOLERANCE_M = 1e-5
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL " + message)
    return condition


def to_blender(p):
    return (p[0], -p[2], p[1])


def read_obj(path):
    """The `v` points and `l` index lists of an OBJ file."""
    points, lines = [], []
    with open(path) as f:
        for line in f:
            fields = line.split()
            if not fields:
                continue
            if fields[0] == "v":
                points.append(tuple(float(x) for x in fields[1:4]))
            elif fields[0] == "l":
                lines.append([int(i) for i in fields[1:]])
    return points, lines


def strands_of_segments(points, lines):
    """Strands (lists of points) from two-index segment lines written strand by strand."""
    strands = []
    previous = None
    for a, b in lines:
        if previous != a:
            strands.append([points[a - 1]])
        strands[-1].append(points[b - 1])
        previous = b
    return strands


def max_distance(world, local_points, expected):
    worst = 0.0
    for p, q in zip(local_points, expected):
        w = world @ p
        worst = max(worst, max(abs(w[k] - q[k]) for k in range(3)))
    return worst


def import_obj(path):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.wm.obj_import(filepath=path)
    meshes = [o for o in bpy.data.objects if o.type == "MESH"]
    check(len(meshes) == 1, f"{path}: {len(meshes)} mesh objects imported, expected 1")
    return meshes[0]


def check_default_obj(path):
    points, lines = read_obj(path)
    check(all(len(l) == 2 for l in lines), f"{path}: an `l` line is not a two-index segment")
    obj = import_obj(path)
    mesh = obj.data
    check(len(mesh.vertices) == len(points),
          f"{path}: {len(mesh.vertices)} vertices imported, the file has {len(points)}")
    check(len(mesh.edges) == len(lines),
          f"{path}: {len(mesh.edges)} edges imported, the file has {len(lines)}")
    imported = {tuple(sorted(e.vertices)) for e in mesh.edges}
    written = {tuple(sorted((a - 1, b - 1))) for a, b in lines}
    check(imported == written, f"{path}: the imported edges differ from the file's")
    d = max_distance(obj.matrix_world, [v.co for v in mesh.vertices], map(to_blender, points))
    check(d < TOLERANCE_M, f"{path}: imported vertices {d:.3g} m from (x, -z, y) of the file's")
    print(f"ok default OBJ: {len(mesh.vertices)} vertices, {len(mesh.edges)} edges, "
          f"max deviation {d:.2g} m")
    return points, lines


def check_blend(path, strands, bust_points, root_radius, tip_radius):
    bpy.ops.wm.open_mainfile(filepath=path)
    failures_before = len(failures)
    hairs = [o for o in bpy.data.objects if o.type == "CURVES"]
    if not check(len(hairs) == 1, f"{path}: {len(hairs)} Curves objects, expected 1"):
        return
    hair = hairs[0]
    check(len(bpy.data.curves) == 0, f"{path}: legacy curve data left behind")
    bust = hair.parent
    if check(bust is not None and bust.type == "MESH", f"{path}: the hair has no bust parent"):
        check(hair.data.surface == bust, f"{path}: the hair's surface is not the bust")
        verts = bust.data.vertices
        check(len(verts) == len(bust_points),
              f"{path}: bust has {len(verts)} vertices, bust.obj {len(bust_points)}")
        d = max_distance(bust.matrix_world, [v.co for v in verts], map(to_blender, bust_points))
        check(d < TOLERANCE_M, f"{path}: bust vertices {d:.3g} m from (x, -z, y) of bust.obj's")
    curves = hair.data
    expected_points = sum(len(s) for s in strands)
    check(len(curves.curves) == len(strands),
          f"{path}: {len(curves.curves)} curves, the file has {len(strands)} strands")
    check(len(curves.points) == expected_points,
          f"{path}: {len(curves.points)} points, the file has {expected_points}")
    if len(curves.points) != expected_points or len(curves.curves) != len(strands):
        return
    sizes = [c.points_length for c in curves.curves]
    check(sizes == [len(s) for s in strands], f"{path}: points per curve differ from the file's")
    firsts = [c.first_point_index for c in curves.curves]
    check(firsts == [sum(sizes[:k]) for k in range(len(sizes))], f"{path}: curves out of order")
    flat = [p for s in strands for p in s]
    positions = [p.position for p in curves.points]
    d = max_distance(hair.matrix_world, positions, map(to_blender, flat))
    check(d < TOLERANCE_M, f"{path}: hair points {d:.3g} m from (x, -z, y) of the file's")
    radii = [v.value for v in curves.attributes["radius"].data]
    expected = [root_radius + (tip_radius - root_radius) * i / (len(s) - 1)
                for s in strands for i in range(len(s))]
    worst = max(abs(r - e) for r, e in zip(radii, expected))
    check(worst < 1e-3 * max(root_radius, tip_radius),
          f"{path}: radii up to {worst:.3g} m from the expected {root_radius}..{tip_radius}")
    types = {v.value for v in curves.attributes["curve_type"].data}
    check(types == {1}, f"{path}: curve types {types}, expected all poly (1)")
    if len(failures) == failures_before:
        print(f"ok {path}: {len(curves.curves)} curves, {len(curves.points)} points on bust "
              f"'{bust.name}' ({len(bust.data.vertices)} vertices); max deviation {d:.2g} m; "
              f"radius {radii[0]:.3g}..{radii[sizes[0] - 1]:.3g} m")


def main(argv):
    obj_path = bust_path = None
    blends = []
    i = 0
    while i < len(argv):
        if argv[i] == "--obj":
            obj_path = argv[i + 1]
            i += 2
        elif argv[i] == "--bust":
            bust_path = argv[i + 1]
            i += 2
        elif argv[i] == "--blend":
            blends.append((argv[i + 1], float(argv[i + 2]), float(argv[i + 3])))
            i += 4
        else:
            raise SystemExit(f"blender_check_import: unknown argument {argv[i]}")
    points, lines = check_default_obj(obj_path)
    strands = strands_of_segments(points, lines)
    check(sum(len(s) for s in strands) == len(points), f"{obj_path}: points outside the chains")
    bust_points, _ = read_obj(bust_path)
    for path, r0, r1 in blends:
        check_blend(path, strands, bust_points, r0, r1)
    if failures:
        print(f"{len(failures)} failure(s)")
        sys.exit(1)


main(sys.argv[sys.argv.index("--") + 1:])
