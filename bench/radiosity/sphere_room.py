#!/usr/bin/env python3
"""Writes a room of finely tessellated objects: the hierarchy's check beside the gallery.

A 6 x 3 x 5 m room (one polygon a wall, meshed by --patch-area) with three UV spheres of 5184
faces each (72 x 36, triangles at the poles), each its own OBJ object and material: `red`
resting on the floor, `blue` at 1.2 m, `white` at 0.8 m; one square lamp under the ceiling.
Unlike the gallery's plinths, nothing large sits inside a box: the objects' patches are all
small, so the error on them is the error on what the hierarchy was made for.

Usage: bench/radiosity/sphere_room.py DIRECTORY   (writes DIRECTORY/sphere_room.obj and .mtl)
Then: bench/radiosity/hierarchy_payoff.py --scene DIRECTORY/sphere_room.obj --objects red,white,blue
scripts/accuracy-study imports write_sphere_room for its room of finely tessellated objects.
"""
import math
import os
import sys


# The materials of the three spheres: the objects whose error the hierarchy is judged on.
OBJECTS = ("red", "blue", "white")


def write_sphere_room(directory):
    """Writes DIRECTORY/sphere_room.obj and .mtl; returns the path of the OBJ."""
    vertices, lines = [], ["mtllib sphere_room.mtl"]

    def face(corners):
        first = len(vertices) + 1
        vertices.extend(corners)
        lines.append("f " + " ".join(str(first + i) for i in range(len(corners))))

    sx, sy, sz = 6.0, 3.0, 5.0
    lines += ["o room", "usemtl wall"]
    # Fronts (counter-clockwise side) into the room.
    face([(0, 0, 0), (0, 0, sz), (sx, 0, sz), (sx, 0, 0)])
    face([(0, sy, 0), (sx, sy, 0), (sx, sy, sz), (0, sy, sz)])
    face([(0, 0, 0), (0, sy, 0), (0, sy, sz), (0, 0, sz)])
    face([(sx, 0, 0), (sx, 0, sz), (sx, sy, sz), (sx, sy, 0)])
    face([(0, 0, 0), (sx, 0, 0), (sx, sy, 0), (0, sy, 0)])
    face([(0, 0, sz), (0, sy, sz), (sx, sy, sz), (sx, 0, sz)])

    def sphere(name, centre, radius, around=72, down=36):
        lines.extend([f"o {name}", f"usemtl {name}"])

        def at(i, j):
            theta, phi = math.pi * j / down, 2 * math.pi * i / around
            return (centre[0] + radius * math.sin(theta) * math.cos(phi), centre[1] + radius * math.cos(theta),
                    centre[2] + radius * math.sin(theta) * math.sin(phi))

        for j in range(down):  # fronts out of the sphere
            for i in range(around):
                a, b, c, d = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
                face([a, c, d] if j == 0 else [a, b, c] if j == down - 1 else [a, b, c, d])

    sphere("red", (2.0, 0.401, 2.0), 0.4)
    sphere("blue", (4.0, 1.2, 2.5), 0.35)
    sphere("white", (3.0, 0.8, 3.6), 0.3)
    lines += ["o lamp", "usemtl lamp"]
    face([(2.6, sy - 0.001, 2.2), (3.4, sy - 0.001, 2.2), (3.4, sy - 0.001, 3.0), (2.6, sy - 0.001, 3.0)])

    obj_path = os.path.join(directory, "sphere_room.obj")
    with open(obj_path, "w") as f:
        f.write(lines[0] + "\n")
        f.writelines(f"v {x:.6f} {y:.6f} {z:.6f}\n" for x, y, z in vertices)
        f.write("\n".join(lines[1:]) + "\n")
    with open(os.path.join(directory, "sphere_room.mtl"), "w") as f:
        for name, kd, ke in (("wall", "0.75 0.75 0.72", "0 0 0"), ("red", "0.7 0.3 0.25", "0 0 0"),
                             ("blue", "0.3 0.4 0.7", "0 0 0"), ("white", "0.8 0.8 0.8", "0 0 0"),
                             ("lamp", "0.8 0.8 0.8", "30 30 30")):
            f.write(f"newmtl {name}\nKd {kd}\nKe {ke}\n")
    return obj_path


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    write_sphere_room(sys.argv[1])


if __name__ == "__main__":
    main()
