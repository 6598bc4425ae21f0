#!/usr/bin/env python3
"""Writes the built-in scenes (cube, cornell_box, office, gallery) as OBJ + MTL in this folder.

Faces are one-sided: each quad's corners are ordered so that its front (counter-clockwise
side) faces the way the scene needs it (into the room, out of a solid). Run it again after
changing a scene; the output is deterministic.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def sub(a, b): return [a[i] - b[i] for i in range(3)]
def dot(a, b): return sum(a[i] * b[i] for i in range(3))


def newell(corners):
    n = [0.0, 0.0, 0.0]
    for i, a in enumerate(corners):
        b = corners[(i + 1) % len(corners)]
        n[0] += a[1] * b[2] - a[2] * b[1]
        n[1] += a[2] * b[0] - a[0] * b[2]
        n[2] += a[0] * b[1] - a[1] * b[0]
    return n


class Obj:
    def __init__(self, name, camera=None):
        self.name, self.camera = name, camera
        self.vertices, self.lines, self.materials = [], [], {}

    def material(self, name, kd, ke=(0, 0, 0)):
        self.materials[name] = (kd, ke)

    def group(self, name, material):
        self.lines.append(f"o {name}")
        self.lines.append(f"usemtl {material}")

    def face(self, corners, facing):
        """A polygon whose front faces along the vector `facing` (reordered if needed)."""
        if dot(newell(corners), facing) < 0:
            corners = corners[::-1]
        first = len(self.vertices) + 1
        self.vertices.extend(corners)
        self.lines.append("f " + " ".join(str(first + i) for i in range(len(corners))))

    def box(self, lo, hi, skip=()):
        """An axis-aligned solid: faces point out; `skip` names faces hidden by contact."""
        (x0, y0, z0), (x1, y1, z1) = lo, hi
        faces = {
            "bottom": ([(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)], (0, -1, 0)),
            "top": ([(x0, y1, z0), (x1, y1, z0), (x1, y1, z1), (x0, y1, z1)], (0, 1, 0)),
            "left": ([(x0, y0, z0), (x0, y1, z0), (x0, y1, z1), (x0, y0, z1)], (-1, 0, 0)),
            "right": ([(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)], (1, 0, 0)),
            "back": ([(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0)], (0, 0, -1)),
            "front": ([(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)], (0, 0, 1)),
        }
        for name, (corners, facing) in faces.items():
            if name not in skip:
                self.face(corners, facing)

    def room(self, size, material_of):
        """The inside of an axis-aligned room [0, size]: faces point in."""
        sx, sy, sz = size
        walls = {
            "floor": ([(0, 0, 0), (sx, 0, 0), (sx, 0, sz), (0, 0, sz)], (0, 1, 0)),
            "ceiling": ([(0, sy, 0), (sx, sy, 0), (sx, sy, sz), (0, sy, sz)], (0, -1, 0)),
            "wall_x0": ([(0, 0, 0), (0, sy, 0), (0, sy, sz), (0, 0, sz)], (1, 0, 0)),
            "wall_x1": ([(sx, 0, 0), (sx, sy, 0), (sx, sy, sz), (sx, 0, sz)], (-1, 0, 0)),
            "wall_z0": ([(0, 0, 0), (sx, 0, 0), (sx, sy, 0), (0, sy, 0)], (0, 0, 1)),
            "wall_z1": ([(0, 0, sz), (sx, 0, sz), (sx, sy, sz), (0, sy, sz)], (0, 0, -1)),
        }
        for name, (corners, facing) in walls.items():
            self.group(name, material_of(name))
            self.face(corners, facing)

    def mesh(self, path, scale, rotate_y_degrees, base):
        """The faces of the OBJ `path` as they are (their own orientation), scaled, turned about
        +y and moved so that the lowest point of the mesh is at `base` (x and z: the centre of its
        footprint). Only vertex positions and faces are kept (texture coordinates are dropped)."""
        vertices, faces = [], []
        with open(path) as source:
            for line in source:
                words = line.split()
                if words and words[0] == "v":
                    vertices.append([float(c) for c in words[1:4]])
                elif words and words[0] == "f":
                    faces.append([int(c.split("/")[0]) for c in words[1:]])
        a = math.radians(rotate_y_degrees)
        turned = [(scale * (x * math.cos(a) + z * math.sin(a)), scale * y, scale * (-x * math.sin(a) + z * math.cos(a)))
                  for x, y, z in vertices]
        lo = [min(v[i] for v in turned) for i in range(3)]
        hi = [max(v[i] for v in turned) for i in range(3)]
        shift = (base[0] - (lo[0] + hi[0]) / 2, base[1] - lo[1], base[2] - (lo[2] + hi[2]) / 2)
        first = len(self.vertices) + 1
        self.vertices.extend(tuple(v[i] + shift[i] for i in range(3)) for v in turned)
        for face in faces:
            assert all(i > 0 for i in face), path + ": negative face indices are not read here"
            self.lines.append("f " + " ".join(str(first + i - 1) for i in face))
        return [hi[i] - lo[i] for i in range(3)]

    def furnished_room(self, size, wall, ceiling, floor):
        """`room` with its three materials: walls, ceiling, floor (defined first, in that order)."""
        self.material("wall", wall)
        self.material("ceiling", ceiling)
        self.material("floor", floor)
        self.room(size, lambda name: {"floor": "floor", "ceiling": "ceiling"}.get(name, "wall"))

    def ceiling_lamp(self, size, cx, cz, half):
        """A square lamp of side 2 `half` centred on (cx, cz), 5 mm under the ceiling, facing down."""
        y = size[1] - 0.005
        self.face([(cx - half, y, cz - half), (cx + half, y, cz - half), (cx + half, y, cz + half),
                   (cx - half, y, cz + half)], (0, -1, 0))

    def write(self):
        fmt = lambda v: " ".join(f"{c:.6g}" for c in v)
        with open(os.path.join(HERE, self.name + ".mtl"), "w") as mtl:
            mtl.write("# generated by generate_scenes.py; Kd = reflectance, Ke = emitted radiosity (W/m^2)\n")
            for name, (kd, ke) in self.materials.items():
                mtl.write(f"newmtl {name}\nKd {fmt(kd)}\nKe {fmt(ke)}\n")
        with open(os.path.join(HERE, self.name + ".obj"), "w") as obj:
            obj.write("# generated by generate_scenes.py\n")
            if self.camera:
                obj.write(f"# camera {self.camera}\n")
            obj.write(f"mtllib {self.name}.mtl\n")
            obj.writelines(f"v {fmt(v)}\n" for v in self.vertices)
            obj.writelines(line + "\n" for line in self.lines)


def cube():
    """The unit cube of ORACLES.md: the floor emits E = 1, every face has rho = 0.5."""
    obj = Obj("cube", camera="eye 0.5 0.5 0.999 target 0.5 0.5 0 up 0 1 0 fov 90")
    obj.material("grey", (0.5, 0.5, 0.5))
    obj.material("emitter", (0.5, 0.5, 0.5), (1, 1, 1))
    obj.room((1, 1, 1), lambda wall: "emitter" if wall == "floor" else "grey")
    obj.write()


def cornell_box():
    """Cornell's measured geometry (ORACLES.md), in metres; the light is lowered 1 mm below
    the ceiling so it is not coplanar with it."""
    mm = lambda *p: tuple(round(c / 1000.0, 7) for c in p)
    obj = Obj("cornell_box", camera="eye 0.278 0.273 -0.8 target 0.278 0.273 0 up 0 1 0 fov 39.3077")
    obj.material("white", (0.725, 0.71, 0.68))
    obj.material("red", (0.63, 0.065, 0.05))
    obj.material("green", (0.14, 0.45, 0.091))
    obj.material("light", (0.78, 0.78, 0.78), (17, 12, 4))
    inward = (0.278, 0.274, 0.28)

    def wall(name, material, *corners):
        obj.group(name, material)
        c = [mm(*p) for p in corners]
        centre = [sum(v[i] for v in c) / len(c) for i in range(3)]
        obj.face(c, sub(inward, centre))

    wall("floor", "white", (552.8, 0, 0), (0, 0, 0), (0, 0, 559.2), (549.6, 0, 559.2))
    wall("ceiling", "white", (556, 548.8, 0), (556, 548.8, 559.2), (0, 548.8, 559.2), (0, 548.8, 0))
    wall("back_wall", "white", (549.6, 0, 559.2), (0, 0, 559.2), (0, 548.8, 559.2), (556, 548.8, 559.2))
    wall("green_wall", "green", (0, 0, 559.2), (0, 0, 0), (0, 548.8, 0), (0, 548.8, 559.2))
    wall("red_wall", "red", (552.8, 0, 0), (549.6, 0, 559.2), (556, 548.8, 559.2), (556, 548.8, 0))
    obj.group("light", "light")
    obj.face([mm(343, 547.8, 227), mm(343, 547.8, 332), mm(213, 547.8, 332), mm(213, 547.8, 227)], (0, -1, 0))

    def block(name, top, height):
        obj.group(name, "white")
        tops = [mm(x, height, z) for x, _, z in top]
        bottoms = [mm(x, 0, z) for x, _, z in top]
        obj.face(tops, (0, 1, 0))
        centre = [sum(v[i] for v in tops) / 4 for i in range(3)]
        for i in range(4):
            j = (i + 1) % 4
            side = [bottoms[i], bottoms[j], tops[j], tops[i]]
            mid = [sum(v[k] for v in side) / 4 for k in range(3)]
            obj.face(side, sub(mid, centre))

    block("short_block", [(130, 165, 65), (82, 165, 225), (240, 165, 272), (290, 165, 114)], 165)
    block("tall_block", [(423, 330, 247), (265, 330, 296), (314, 330, 456), (472, 330, 406)], 330)
    obj.write()


def office():
    """A 6 x 3 x 5 m office: four tables, a desk, five chairs, one lamp at the ceiling's centre."""
    obj = Obj("office", camera="eye 0.4 2.3 4.6 target 3.4 0.7 1.6 up 0 1 0 fov 65")
    size = (6.0, 3.0, 5.0)
    obj.furnished_room(size, wall=(0.75, 0.74, 0.70), ceiling=(0.8, 0.8, 0.8), floor=(0.45, 0.35, 0.25))
    obj.material("wood", (0.6, 0.45, 0.3))
    obj.material("desk", (0.35, 0.25, 0.18))
    obj.material("chair", (0.2, 0.3, 0.6))
    obj.material("metal", (0.5, 0.5, 0.5))
    obj.material("lamp", (0.8, 0.8, 0.8), (40, 38, 34))

    obj.group("lamp", "lamp")
    obj.ceiling_lamp(size, size[0] / 2, size[2] / 2, 0.3)

    def table(name, x, z, w=1.4, d=0.8, h=0.72, top="wood"):
        obj.group(name, top)
        obj.box((x, h - 0.04, z), (x + w, h, z + d))
        obj.group(name + "_legs", "metal")
        for lx, lz in ((x + 0.05, z + 0.05), (x + w - 0.1, z + 0.05), (x + 0.05, z + d - 0.1), (x + w - 0.1, z + d - 0.1)):
            obj.box((lx, 0, lz), (lx + 0.05, h - 0.04, lz + 0.05), skip=("bottom", "top"))

    def chair(name, x, z, facing_z):
        obj.group(name, "chair")
        obj.box((x, 0.42, z), (x + 0.45, 0.47, z + 0.45))
        back_z = z + 0.4 if facing_z < 0 else z
        obj.box((x, 0.47, back_z), (x + 0.45, 0.95, back_z + 0.05), skip=("bottom",))
        obj.group(name + "_legs", "metal")
        for lx, lz in ((x, z), (x + 0.41, z), (x, z + 0.41), (x + 0.41, z + 0.41)):
            obj.box((lx, 0, lz), (lx + 0.04, 0.42, lz + 0.04), skip=("bottom", "top"))

    for i, (x, z) in enumerate(((0.8, 0.8), (3.6, 0.8), (0.8, 2.6), (3.6, 2.6))):
        table(f"table{i + 1}", x, z)
        chair(f"chair{i + 1}", x + 0.5, z + 0.85, -1)
    obj.group("desk", "desk")
    obj.box((2.0, 0, 4.0), (4.0, 0.75, 4.7), skip=("bottom",))
    chair("chair5", 2.8, 3.35, 1)
    obj.write()


def gallery():
    """A 7 x 3.2 x 6 m gallery: two scanned meshes (gallery/README.md: source and licence) on
    plinths, two lamps under the ceiling. The meshes keep their own triangles, one patch each."""
    obj = Obj("gallery", camera="eye 3.5 1.65 5.9 target 3.5 1.0 2.8 up 0 1 0 fov 40")
    size = (7.0, 3.2, 6.0)
    obj.furnished_room(size, wall=(0.78, 0.76, 0.72), ceiling=(0.8, 0.8, 0.8), floor=(0.35, 0.3, 0.26))
    obj.material("plinth", (0.85, 0.85, 0.83))
    obj.material("spot", (0.75, 0.45, 0.25))
    obj.material("teapot", (0.3, 0.45, 0.7))
    obj.material("lamp", (0.8, 0.8, 0.8), (30, 29, 26))
    lift = 0.001  # the meshes stand 1 mm above their plinths, so no face lies in a plinth's top
    for name, material, (x, z), (w, h, d), scale, turn in (
            ("spot", "spot", (2.9, 2.9), (0.6, 0.9, 0.7), 0.36, 215),
            ("teapot", "teapot", (4.15, 2.7), (0.8, 0.8, 0.6), 0.11, -25)):
        obj.group(name + "_plinth", "plinth")
        obj.box((x - w / 2, 0, z - d / 2), (x + w / 2, h, z + d / 2), skip=("bottom",))
        obj.group(name, material)
        obj.mesh(os.path.join(HERE, "gallery", name + ".obj"), scale, turn, (x, h + lift, z))
    obj.group("lamps", "lamp")
    for cx, cz in ((2.9, 3.4), (4.15, 3.2)):
        obj.ceiling_lamp(size, cx, cz, 0.4)
    obj.write()


if __name__ == "__main__":
    cube()
    cornell_box()
    office()
    gallery()
