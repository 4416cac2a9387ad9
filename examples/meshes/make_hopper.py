#!/usr/bin/env python3
"""Writes hopper.stl, the conical hopper of examples/hopper.toml, as ASCII STL.

A cylinder of radius 0.4 mm from z = 0.746 mm up to 1.9 mm on a cone that
narrows from 0.4 mm to an orifice of 0.2 mm radius at z = 0.4 mm (walls
30 degrees off the vertical), both about the axis x = y = 0.44 mm, cut
into `SEGMENTS` facets around and one band per section. Lengths in m.
--radius, --top and --axis make other hoppers of the same cone
(bench/hopper/ makes a larger one).

Usage: examples/meshes/make_hopper.py [SEGMENTS] [ORIFICE_RADIUS_M] [OUT]
         [--radius M] [--top M] [--axis M]
  (default 64, 0.2e-3, hopper.stl beside this script, 0.4e-3, 1.9e-3, 0.44e-3)
"""
import argparse
import math
import pathlib

ORIFICE_Z = 0.4e-3  # m


def rings(orifice: float, radius: float = 0.4e-3,
          top: float = 1.9e-3) -> list[tuple[float, float]]:
    """(radius, height) of the orifice, the cone's top and the cylinder's top."""
    return [(orifice, ORIFICE_Z),
            (radius, ORIFICE_Z + (radius - orifice) / math.tan(math.radians(30))), (radius, top)]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("segments", nargs="?", type=int, default=64)
    ap.add_argument("orifice", nargs="?", type=float, default=0.2e-3)
    ap.add_argument("out", nargs="?", default=None)
    ap.add_argument("--radius", type=float, default=0.4e-3)
    ap.add_argument("--top", type=float, default=1.9e-3)
    ap.add_argument("--axis", type=float, default=0.44e-3)
    args = ap.parse_args()
    segments = args.segments
    RINGS = rings(args.orifice, args.radius, args.top)
    AXIS = (args.axis, args.axis)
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
    path = pathlib.Path(args.out) if args.out else pathlib.Path(__file__).with_name("hopper.stl")
    path.write_text("\n".join(out) + "\n")
    print(f"{path}: {2 * segments * (len(RINGS) - 1)} triangles")


if __name__ == "__main__":
    main()
