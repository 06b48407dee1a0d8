#!/usr/bin/env python3
"""How finely the MIT CSAIL relations can judge a trajectory (docs/BENCHMARKS.md §9.6).

The relations file (Kuemmerle et al. 2009) gives relative poses between scan stamps. This script compares the
short relations (under --short-s apart, most of them consecutive scans) with the raw odometry: where the
reference differs from the odometry, it differs by a step of a world-aligned lattice (5 cm, 0.25 deg on CSAIL).
It then scores an estimated trajectory per relation duration, and once more with the odometry's motion taken
wherever the estimate's short-relation motion is within --snap-m of it (a post-hoc substitution on the
relations, not a trajectory: it shows how much of the score is agreement with the reference's construction).

Usage: bench/csail_relations_lattice.py RELATIONS ODOMETRY.tum ESTIMATE.tum [--short-s 0.5] [--snap-m 0.03]
(ODOMETRY.tum from `wsdf-carmen2tum LOG --pose odometry --out ODOMETRY.tum`). Standard library only.
"""

import argparse
import bisect
import collections
import math
import statistics


def load_tum(path):
    stamps, poses = [], []
    with open(path) as f:
        for line in f:
            v = line.split()
            if len(v) < 8 or line.startswith("#"):
                continue
            stamps.append(float(v[0]))
            poses.append((float(v[1]), float(v[2]), 2.0 * math.atan2(float(v[6]), float(v[7]))))
    return stamps, poses


def find(stamps, t, max_dt=0.01):
    k = bisect.bisect_left(stamps, t)
    best = None
    for i in (k - 1, k):
        if 0 <= i < len(stamps) and abs(stamps[i] - t) <= max_dt:
            if best is None or abs(stamps[i] - t) < abs(stamps[best] - t):
                best = i
    return best


def relative(a, b):
    """Pose b in the frame of pose a: (x, y, yaw)."""
    c, s = math.cos(a[2]), math.sin(a[2])
    dx, dy = b[0] - a[0], b[1] - a[1]
    return (c * dx + s * dy, -s * dx + c * dy, math.atan2(math.sin(b[2] - a[2]), math.cos(b[2] - a[2])))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("relations")
    parser.add_argument("odometry")
    parser.add_argument("estimate")
    parser.add_argument("--short-s", type=float, default=0.5)
    parser.add_argument("--snap-m", type=float, default=0.03)
    args = parser.parse_args()

    relations = []
    with open(args.relations) as f:
        for line in f:
            v = line.split()
            if len(v) >= 8:
                relations.append((float(v[0]), float(v[1]), float(v[2]), float(v[3]), float(v[7])))
    odo_t, odo_p = load_tum(args.odometry)
    est_t, est_p = load_tum(args.estimate)

    rows = []  # (duration s, reference, odometry motion, estimated motion)
    for t1, t2, x, y, yaw in relations:
        i, j, k, l = find(odo_t, t1), find(odo_t, t2), find(est_t, t1), find(est_t, t2)
        if None in (i, j, k, l):
            continue
        rows.append((abs(t2 - t1), (x, y, yaw), relative(odo_p[i], odo_p[j]), relative(est_p[k], est_p[l])))
    short = [r for r in rows if r[0] < args.short_s]
    print(f"relations matched: {len(rows)} of {len(relations)}; short (< {args.short_s} s): {len(short)}")

    # The reference against the odometry on short relations: how far apart, rounded to 5 mm / 0.05 deg.
    translation = collections.Counter()
    rotation = collections.Counter()
    for _, ref, odo, _ in short:
        translation[round(math.hypot(ref[0] - odo[0], ref[1] - odo[1]) / 0.005) * 0.005] += 1
        d_yaw = math.degrees(math.atan2(math.sin(ref[2] - odo[2]), math.cos(ref[2] - odo[2])))
        rotation[round(d_yaw / 0.05) * 0.05] += 1
    print("short relations, |reference - odometry| translation (m): count")
    print("  " + ", ".join(f"{d:.3f}: {n}" for d, n in sorted(translation.items())[:12]))
    print("short relations, reference - odometry rotation (deg), most common: count")
    print("  " + ", ".join(f"{d:+.2f}: {n}" for d, n in rotation.most_common(12)))

    def error(ref, motion):
        return math.hypot(motion[0] - ref[0], motion[1] - ref[1])

    bins = [0.0, args.short_s, 20.0, math.inf]
    print("mean translation error (m) by relation duration:  odometry / estimate")
    for lo, hi in zip(bins[:-1], bins[1:]):
        part = [r for r in rows if lo <= r[0] < hi]
        if part:
            odo_e = statistics.mean(error(r[1], r[2]) for r in part)
            est_e = statistics.mean(error(r[1], r[3]) for r in part)
            print(f"  [{lo:g}, {hi:g}) s  n={len(part):4d}  {odo_e:.4f} / {est_e:.4f}")
    all_est = statistics.mean(error(r[1], r[3]) for r in rows)

    def snapped(r):
        if r[0] < args.short_s and error(r[2], r[3]) < args.snap_m:
            return r[2]
        return r[3]

    snapped_short = statistics.mean(error(r[1], snapped(r)) for r in short)
    snapped_all = statistics.mean(error(r[1], snapped(r)) for r in rows)
    taken = sum(1 for r in short if error(r[2], r[3]) < args.snap_m)
    print(f"all relations: estimate {all_est:.4f} m")
    print(
        f"odometry's motion taken on the {taken} short relations where the estimate is within {args.snap_m} m "
        f"of it: short {snapped_short:.4f} m, all {snapped_all:.4f} m"
    )


if __name__ == "__main__":
    main()
