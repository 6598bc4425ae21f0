#!/usr/bin/env python3
"""Compares per-patch radiosity CSVs written by multipath / multipath_master.

compare_radiosity.py REFERENCE.csv OTHER.csv [--identical | --relative TOL]
--identical: every field the same text (the same bits, since values are printed with %.17g).
--relative TOL: same patches, areas and materials; each B within TOL relative (absolute
below 1e-300). Prints the largest difference; exit status 1 when the files disagree.
"""
import csv
import sys


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    reference, other, mode = rows(sys.argv[1]), rows(sys.argv[2]), sys.argv[3]
    if len(reference) != len(other):
        print(f"{sys.argv[2]}: {len(other)} patches, {sys.argv[1]} has {len(reference)}")
        return 1
    if mode == "--identical":
        for a, b in zip(reference, other):
            if a != b:
                print(f"patch {a['patch']} differs: {dict(a)} against {dict(b)}")
                return 1
        print(f"identical: {len(reference)} patches")
        return 0
    tolerance = float(sys.argv[4])
    worst, where = 0.0, None
    for a, b in zip(reference, other):
        if (a["patch"], a["material"], a["area"]) != (b["patch"], b["material"], b["area"]):
            print(f"patch {a['patch']}: different geometry or material")
            return 1
        for key in ("B_r", "B_g", "B_b"):
            x, y = float(a[key]), float(b[key])
            scale = max(abs(x), abs(y), 1e-300)
            if abs(x - y) / scale > worst:
                worst, where = abs(x - y) / scale, (a["patch"], key)
    print(f"largest relative difference {worst:.3e} (patch {where[0]}, {where[1]})" if where else "no difference")
    return 0 if worst <= tolerance else 1


if __name__ == "__main__":
    sys.exit(main())
