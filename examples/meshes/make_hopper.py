#!/usr/bin/env python3
"""Writes hopper.stl, the conical hopper of examples/hopper.toml, as ASCII STL.

A cylinder of radius 0.4 mm from z = 0.746 mm up to 1.9 mm on a cone that
narrows from 0.4 mm to an orifice of 0.2 mm radius at z = 0.4 mm (walls
30 degrees off the vertical), both about the axis x = y = 0.44 mm, cut
into `SEGMENTS` facets around and one band per section. Lengths in m.

Usage: examples/meshes/make_hopper.py [SEGMENTS] [ORIFICE_RADIUS_M] [OUT]
  (default 64, 0.2e-3, hopper.stl beside this script)
"""
import math
import pathlib
import sys

AXIS = (0.44e-3, 0.44e-3)


def rings(orifice: float) -> list[tuple[float, float]]:
    """(radius, height) of the orifice, the cone's top and the cylinder's top."""
    return [(orifice, 0.4e-3), (0.4e-3, 0.4e-3 + (0.4e-3 - orifice) / math.tan(math.radians(30))),
            (0.4e-3, 1.9e-3)]


def main() -> None:
    segments = int(sys.argv[1]) if len(sys.argv) > 1 else 64
    RINGS = rings(float(sys.argv[2]) if len(sys.argv) > 2 else 0.2e-3)
    out = ["solid hopper"]

    def point(ring: int, k: int) -> tuple[float, float, float]:
        r, z = RINGS[ring]
        phi = 2.0 * math.pi * (k % segments) / segments
        return (AXIS[0] + r * math.cos(phi), AXIS[1] + r * math.sin(phi), z)

    def facet(a, b, c) -> None:
        out.append("  facet normal 0 0 0\n    outer loop")
        for p in (a, b, c):
            out.append("      vertex {:.17g} {:.17g} {:.17g}".format(*p))
        out.append("    endloop\n  endfacet")

    for ring in range(len(RINGS) - 1):
        for k in range(segments):
            a, b = point(ring, k), point(ring, k + 1)
            c, d = point(ring + 1, k + 1), point(ring + 1, k)
            facet(a, b, c)
            facet(a, c, d)
    out.append("endsolid hopper")
    path = pathlib.Path(sys.argv[3]) if len(sys.argv) > 3 else pathlib.Path(__file__).with_name("hopper.stl")
    path.write_text("\n".join(out) + "\n")
    print(f"{path}: {2 * segments * (len(RINGS) - 1)} triangles")


if __name__ == "__main__":
    main()
