"""Import a hairgan strand file into Blender as a hair object, on the bust.

Run it in Blender (3.3 or newer; checked with Debian 12's Blender 3.4.1):

    blender --python scripts/blender_import_hair.py -- OUT/hair.data --bust OUT/bust.obj
    blender --background --python scripts/blender_import_hair.py -- OUT/hair.data \\
        --bust OUT/bust.obj --save OUT/hair.blend

(`hairgan reconstruct -o OUT` writes both files and prints this command; `hairgan hairstyles` writes
.data files on the procedural bust, which `hairgan bust -o bust.obj` exports.) From Blender's
Scripting tab: open this file in the Text Editor, fill ARGS below, e.g.
ARGS = ["/path/OUT/hair.data", "--bust", "/path/OUT/bust.obj"], and press Run Script.

Options (after `--`):
    HAIR               strand file: .data (USC-HairSalon) or .hair (cyHair, signature "HAIR")
    --bust OBJ         bust mesh to import and put the hair on (e.g. `hairgan bust -o bust.obj`)
    --width W          hair diameter at the root, metres (default: the .hair file's thickness
                       per point, else 1e-4, the width of hairgan's .usda files)
    --tip-width W      diameter at the tip, metres (default: the root width); linear in the
                       point index from the root width (--width, else the file's at the root)
    --empty-scene      delete every object of the scene first (the startup file's cube, camera and
                       light)
    --save FILE.blend  save the scene there afterwards

What it makes:
    * the bust (if given): Blender's OBJ importer (wm.obj_import, forward -Z, up Y), a mesh object
      named after the file;
    * the hair: a Curves object (Blender's hair curves data-block, editable in Sculpt mode) named
      after the strand file, one poly curve per strand with 2 or more points (1-point "no hair at
      this root" strands are left out, as hairgan's .usda/.ply/.obj files leave them out), root
      first, in the file's strand order, with a `radius` point attribute (= width / 2, metres) and
      a brown material; parented to the bust, whose surface it names (Curves.surface).
      Blender 3.4's Python API cannot resize a Curves data-block, so the strands are built as a
      legacy curve with POLY splines and converted (object.convert target CURVES), which keeps
      positions and radii.

Frame: hairgan's model space is metres, y up, +z towards the camera (the face looks along +z);
Blender is z up. Both objects keep the file's coordinates as their local (mesh / curve)
coordinates, and their object transform turns model space into Blender's world, as the OBJ
importer does for the bust: world = (x, -z, y), a +90 degree rotation about x. So the face looks
along -y, towards Blender's front view (numpad 1), and the hair sits on the head.

Only the Python standard library and Blender's bpy are used.
"""

import math
import os
import struct
import sys
import time
from array import array

# Arguments for a run from the Scripting tab (used when Blender was started without `--`).
ARGS = []

DEFAULT_WIDTH_M = 1e-4  # hairgan's .usda default diameter (docs/io.md "USD widths")
HAIR_COLOR = (0.30, 0.20, 0.12)  # linear RGB, the colour hairgan writes into .hair and .usda


class HairFileError(Exception):
    """A strand file that cannot be read; the message names the file and the byte offset."""


class Strands:
    """Strands read from a file: points[k] is a flat array('f') x0 y0 z0 x1 ..., root first, in
    model space (metres, y up, +z towards the camera); widths[k] the diameters per point (metres)
    or None where the file has none."""

    def __init__(self):
        self.points = []
        self.widths = []


def _floats(data, offset, count, path):
    end = offset + 4 * count
    if end > len(data):
        raise HairFileError(f"{path}: byte {offset}: {count} floats run past the end of the file")
    values = array("f")
    values.frombytes(data[offset:end])
    if sys.byteorder != "little":
        values.byteswap()
    return values


def read_data(path):
    """USC-HairSalon .data: int32 n; per strand int32 m, then m x 3 float32; little endian."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 4:
        raise HairFileError(f"{path}: byte 0: too short for a strand count")
    (n,) = struct.unpack_from("<i", data, 0)
    if n < 0 or 4 + 4 * n > len(data):
        raise HairFileError(f"{path}: byte 0: strand count {n} does not fit the file")
    strands = Strands()
    offset = 4
    for k in range(n):
        if offset + 4 > len(data):
            raise HairFileError(f"{path}: byte {offset}: strand {k}: no point count")
        (m,) = struct.unpack_from("<i", data, offset)
        if m < 0:
            raise HairFileError(f"{path}: byte {offset}: strand {k}: point count {m}")
        strands.points.append(_floats(data, offset + 4, 3 * m, path))
        strands.widths.append(None)
        offset += 4 + 12 * m
    if offset != len(data):
        raise HairFileError(f"{path}: byte {offset}: {len(data) - offset} trailing bytes")
    return strands


def read_hair(path):
    """cyHair .hair with signature "HAIR": 128-byte header, then the arrays its flags name
    (segments uint16[n], points float[P][3], thickness float[P], transparency, colours)."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 128 or data[:4] != b"HAIR":
        raise HairFileError(
            f"{path}: byte 0: not a cyHair file with the signature \"HAIR\" (for the lab's "
            f"\"hair\" or header-less variants run `hairgan convert {path} hair.data` first)")
    n, total, flags, default_segments, default_thickness = struct.unpack_from("<IIIIf", data, 4)
    if not flags & 2:
        raise HairFileError(f"{path}: byte 12: flags {flags}: no points array")
    offset = 128
    if flags & 1:
        if offset + 2 * n > len(data):
            raise HairFileError(f"{path}: byte {offset}: {n} segment counts run past the end")
        counts = array("H")
        counts.frombytes(data[offset:offset + 2 * n])
        if sys.byteorder != "little":
            counts.byteswap()
        counts = [c + 1 for c in counts]
        offset += 2 * n
    else:
        counts = [default_segments + 1] * n
    if sum(counts) != total:
        raise HairFileError(
            f"{path}: byte 8: point count {total} differs from the strands' {sum(counts)}")
    points = _floats(data, offset, 3 * total, path)
    offset += 12 * total
    thickness = None
    if flags & 4:
        thickness = _floats(data, offset, total, path)
        offset += 4 * total
    for bit, per_point in ((8, 1), (16, 3)):  # transparency, colours: read past, not used
        if flags & bit:
            _floats(data, offset, per_point * total, path)
            offset += 4 * per_point * total
    if offset != len(data):
        raise HairFileError(f"{path}: byte {offset}: {len(data) - offset} trailing bytes")
    strands = Strands()
    start = 0
    for m in counts:
        strands.points.append(points[3 * start:3 * (start + m)])
        if thickness is not None:
            strands.widths.append(thickness[start:start + m])
        elif default_thickness > 0:
            strands.widths.append(array("f", [default_thickness]) * m)
        else:
            strands.widths.append(None)
        start += m
    return strands


def read_strands(path):
    ext = os.path.splitext(path)[1].lower()
    if ext == ".data":
        return read_data(path)
    if ext == ".hair":
        return read_hair(path)
    raise HairFileError(
        f"{path}: unknown strand format '{ext}': give a .data or .hair file "
        f"(`hairgan convert` makes one)")


def parse_args(argv):
    import argparse

    parser = argparse.ArgumentParser(
        prog="blender --python blender_import_hair.py --",
        description="Import a hairgan strand file (.data or .hair) as a Blender hair object.")
    parser.add_argument("hair", help="strand file: .data or .hair")
    parser.add_argument("--bust", help="bust OBJ (model space) to import and parent the hair to")
    parser.add_argument("--width", type=float, help="root diameter, metres")
    parser.add_argument("--tip-width", type=float, help="tip diameter, metres")
    parser.add_argument("--empty-scene", action="store_true", help="delete all objects first")
    parser.add_argument("--save", help="save the scene as this .blend file")
    args = parser.parse_args(argv)
    for name in ("width", "tip_width"):
        w = getattr(args, name)
        if w is not None and not 0 < w <= 0.01:
            parser.error(f"--{name.replace('_', '-')} {w} m is outside (0, 0.01]")
    return args


def model_to_blender():
    """Object matrix taking hairgan model space (y up, +z to the camera) to Blender's z-up world:
    (x, y, z) -> (x, -z, y)."""
    import mathutils

    return mathutils.Matrix.Rotation(math.radians(90.0), 4, "X")


def radii_of(points, widths, root_width, tip_width):
    """Per-point radius (width / 2) of one strand of len(points) // 3 points."""
    m = len(points) // 3
    if root_width is None and tip_width is None and widths is not None:
        return array("f", (0.5 * w for w in widths))
    if root_width is not None:
        root = root_width
    else:
        root = widths[0] if widths is not None else DEFAULT_WIDTH_M
    tip = root if tip_width is None else tip_width
    if tip == root:
        return array("f", [0.5 * root]) * m
    return array("f", (0.5 * (root + (tip - root) * i / (m - 1)) for i in range(m)))


def import_bust(path):
    import bpy

    before = set(bpy.data.objects)
    bpy.ops.wm.obj_import(filepath=path, forward_axis="NEGATIVE_Z", up_axis="Y")
    new = [o for o in bpy.data.objects if o not in before and o.type == "MESH"]
    if len(new) != 1:
        raise HairFileError(f"{path}: expected one mesh in the bust OBJ, got {len(new)}")
    return new[0]


def hair_material():
    import bpy

    mat = bpy.data.materials.get("hairgan hair") or bpy.data.materials.new("hairgan hair")
    mat.diffuse_color = (*HAIR_COLOR, 1.0)  # Workbench / solid viewport
    mat.use_nodes = True
    nodes = mat.node_tree.nodes
    bsdf = nodes.get("Principled BSDF")
    if bsdf is not None:
        bsdf.inputs["Base Color"].default_value = (*HAIR_COLOR, 1.0)
        bsdf.inputs["Roughness"].default_value = 0.4
    return mat


def build_hair_object(name, strands, root_width, tip_width):
    """A Curves object with one poly curve per strand of >= 2 points (model-space coordinates)."""
    import bpy

    curve = bpy.data.curves.new(name, "CURVE")
    curve.dimensions = "3D"
    for points, widths in zip(strands.points, strands.widths):
        m = len(points) // 3
        if m < 2:
            continue
        spline = curve.splines.new("POLY")
        spline.points.add(m - 1)
        co = array("f", [1.0]) * (4 * m)  # x y z w, w = 1
        co[0::4] = points[0::3]
        co[1::4] = points[1::3]
        co[2::4] = points[2::3]
        spline.points.foreach_set("co", co)
        spline.points.foreach_set("radius", radii_of(points, widths, root_width, tip_width))
    obj = bpy.data.objects.new(name, curve)
    bpy.context.collection.objects.link(obj)  # the active collection, as the OBJ importer does
    if bpy.context.object is not None and bpy.context.object.mode != "OBJECT":
        bpy.ops.object.mode_set(mode="OBJECT")
    for other in bpy.context.view_layer.objects:
        other.select_set(False)
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    bpy.ops.object.convert(target="CURVES")
    hair = bpy.context.view_layer.objects.active
    if hair.type != "CURVES":
        raise RuntimeError(f"converting the strands to a Curves object gave a {hair.type}")
    # The legacy curve is left behind with no user but a stale user count of 1 (Blender 3.4), which
    # would save it into the .blend: remove it when nothing refers to it.
    if not bpy.data.user_map(subset=[curve])[curve]:
        curve.user_clear()
        bpy.data.curves.remove(curve)
    hair.name = name
    hair.data.name = name
    hair.data.materials.append(hair_material())
    return hair


def frame_view(objects):
    """In a window: every 3D view shows `objects` from the front (orthographic), framed; runs once
    Blender's window is up."""
    import bpy
    import mathutils

    corners = [o.matrix_world @ mathutils.Vector(c) for o in objects for c in o.bound_box]
    lo = mathutils.Vector([min(c[k] for c in corners) for k in range(3)])
    hi = mathutils.Vector([max(c[k] for c in corners) for k in range(3)])

    def views():
        for window in bpy.context.window_manager.windows:
            for area in window.screen.areas:
                if area.type == "VIEW_3D":
                    yield window, area

    def front():
        for window, area in views():
            region = next(r for r in area.regions if r.type == "WINDOW")
            with bpy.context.temp_override(window=window, area=area, region=region):
                bpy.ops.view3d.view_axis(type="FRONT")  # animated: frame after it has ended
        bpy.app.timers.register(frame, first_interval=1.0)

    def frame():
        for _, area in views():
            view = area.spaces.active.region_3d
            view.view_location = (lo + hi) / 2
            view.view_distance = 1.1 * max(hi - lo)

    bpy.app.timers.register(front, first_interval=0.2)


def import_hair(hair_path, bust_path=None, width=None, tip_width=None, empty_scene=False):
    """Imports the strands (and the bust); returns (hair object, bust object or None)."""
    import bpy

    if bpy.app.version < (3, 3, 0):
        raise RuntimeError("Blender 3.3 or newer is needed (hair curves objects)")
    start = time.perf_counter()
    strands = read_strands(hair_path)
    read_s = time.perf_counter() - start
    if bust_path and not os.path.isfile(bust_path):  # before the scene is changed
        raise HairFileError(f"{bust_path}: no such bust file")
    if empty_scene:
        for obj in list(bpy.context.scene.objects):
            bpy.data.objects.remove(obj)
    bust = import_bust(bust_path) if bust_path else None
    name = os.path.splitext(os.path.basename(hair_path))[0]
    hair = build_hair_object(name, strands, width, tip_width)
    if bust is not None:
        hair.parent = bust
        hair.data.surface = bust
        bpy.context.view_layer.update()  # the bust's matrix_world, for the line below
    # The OBJ importer maps the bust's model space to the world (in 3.4 by its object rotation);
    # the hair gets the same map whatever the bust's own transform is (identity local transform
    # under a bust that carries the rotation).
    hair.matrix_world = model_to_blender()
    drawn = sum(1 for p in strands.points if len(p) >= 6)
    points = sum(len(p) // 3 for p in strands.points if len(p) >= 6)
    print(
        f"blender_import_hair: {hair_path}: {drawn} strands, {points} points "
        f"({len(strands.points) - drawn} strands with < 2 points left out) -> Curves object "
        f"'{hair.name}'" + (f" on bust '{bust.name}'" if bust else "") +
        f"; read {read_s:.2f} s, total {time.perf_counter() - start:.2f} s")
    return hair, bust


def main(argv):
    args = parse_args(argv)
    import bpy

    hair, bust = import_hair(args.hair, args.bust, args.width, args.tip_width, args.empty_scene)
    if args.save:
        bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(args.save))
        print(f"blender_import_hair: saved {args.save}")
    if not bpy.app.background:
        frame_view([o for o in (hair, bust) if o is not None])


if __name__ == "__main__":
    if "--" in sys.argv:
        argv = sys.argv[sys.argv.index("--") + 1:]
    else:
        argv = ARGS
    try:
        main(argv)
    except (HairFileError, OSError) as error:
        print(f"blender_import_hair: error: {error}", file=sys.stderr)
        if "--" in sys.argv:
            sys.exit(1)
        raise
