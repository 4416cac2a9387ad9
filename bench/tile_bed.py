#!/usr/bin/env python3
"""Tile a periodic bed (finepack particle CSV) T x T times in x and y.

A settled bed is periodic in x and y, so its copies side by side are again a
settled bed, T^2 times larger, with the same contacts at every seam.
Usage: tile_bed.py IN.csv LX LY T OUT.csv   (prints the new box: LX*T LY*T)
"""
import sys

src, lx, ly, tiles, dst = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
with open(src) as f:
    header = f.readline().strip()
    rows = [line.strip().split(",") for line in f if line.strip()]
cols = header.split(",")
ix, iy, iid = cols.index("x"), cols.index("y"), cols.index("id")
with open(dst, "w") as out:
    out.write(header + "\n")
    next_id = 1
    for ty in range(tiles):
        for tx in range(tiles):
            for r in rows:
                r2 = list(r)
                r2[iid] = str(next_id)
                r2[ix] = repr(float(r[ix]) + tx * lx)
                r2[iy] = repr(float(r[iy]) + ty * ly)
                out.write(",".join(r2) + "\n")
                next_id += 1
print(lx * tiles, ly * tiles)
