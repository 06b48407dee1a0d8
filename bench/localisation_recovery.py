#!/usr/bin/env python3
"""Compares a localisation trajectory with the --slam trajectory of the same log (TUM files, matched by stamp).

Usage: localisation_recovery.py SLAM.tum LOCALISED.tum [KIDNAP_END_S]
Prints the per-scan position difference (median, 95th percentile, max, scans over 0.3 m); with KIDNAP_END_S
(seconds after the first scan at which the left-out gap ends), the scans after the gap until the pose stays
within 0.3 m of the --slam pose for 10 scans ("back on track").
"""
import math
import sys


def load(path):
    poses = {}
    for line in open(path):
        fields = line.split()
        if line.startswith('#') or len(fields) < 8:
            continue
        poses[round(float(fields[0]), 6)] = (float(fields[1]), float(fields[2]))
    return poses


def main():
    slam, localised = load(sys.argv[1]), load(sys.argv[2])
    stamps = sorted(set(slam) & set(localised))
    errors = [math.dist(slam[t], localised[t]) for t in stamps]
    ranked = sorted(errors)
    print('scans %d, median %.3f m, p95 %.3f m, max %.3f m, over 0.3 m: %d' %
          (len(errors), ranked[len(ranked) // 2], ranked[int(0.95 * len(ranked))], ranked[-1],
           sum(e > 0.3 for e in errors)))
    if len(sys.argv) > 3:
        first = min(slam)
        after = [math.dist(slam[t], localised[t]) for t in stamps if t - first >= float(sys.argv[3])]
        back = next((i for i in range(len(after)) if all(e < 0.3 for e in after[i:i + 10])), -1)
        print('after the gap: %s' % ' '.join('%.2f' % e for e in after[:15]))
        print('back on track after %d scans' % back)


if __name__ == '__main__':
    main()
