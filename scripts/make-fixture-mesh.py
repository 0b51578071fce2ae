#!/usr/bin/env python3
"""Writes scenarios/fixture.stl, the mesh fixture of scenarios/cell-example.yaml: a closed
hexagonal prism (a clamp block) of circumradius 40 mm and height 60 mm standing on z = 0, in
millimetres as CAD exports it (the scenario scales it by 0.001). ASCII STL, outward normals."""
import math
import pathlib

R_MM, H_MM, SIDES = 40.0, 60.0, 6
ring = [(R_MM * math.cos(2 * math.pi * k / SIDES), R_MM * math.sin(2 * math.pi * k / SIDES)) for k in range(SIDES)]
tris = []
for k in range(SIDES):
    (x0, y0), (x1, y1) = ring[k], ring[(k + 1) % SIDES]
    a, b, c, d = (x0, y0, 0.0), (x1, y1, 0.0), (x1, y1, H_MM), (x0, y0, H_MM)
    tris += [(a, b, c), (a, c, d)]                               # side, counter-clockwise seen from outside
    tris += [((0.0, 0.0, 0.0), b, a), ((0.0, 0.0, H_MM), d, c)]  # bottom (normal -z), top (+z)


def normal(t):
    (ax, ay, az), (bx, by, bz), (cx, cy, cz) = t
    u, v = (bx - ax, by - ay, bz - az), (cx - ax, cy - ay, cz - az)
    n = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
    length = math.sqrt(sum(x * x for x in n))
    return tuple(x / length for x in n)


lines = ["solid fixture"]
for t in tris:
    lines.append("  facet normal %.6f %.6f %.6f" % normal(t))
    lines.append("    outer loop")
    lines += ["      vertex %.6f %.6f %.6f" % p for p in t]
    lines += ["    endloop", "  endfacet"]
lines.append("endsolid fixture")
out = pathlib.Path(__file__).resolve().parent.parent / "scenarios" / "fixture.stl"
out.write_text("\n".join(lines) + "\n")
print(f"wrote {out} ({len(tris)} triangles)")
