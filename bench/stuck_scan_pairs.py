#!/usr/bin/env python3
"""Counts consecutive scan pairs where the reference moves > 0.5 m and the estimate < 20 % of that.

Usage: bench/stuck_scan_pairs.py REFERENCE.tum ESTIMATE.tum (poses paired by timestamp)."""
import sys, math
def load(p):
    d = {}
    for line in open(p):
        if line.startswith('#') or not line.strip(): continue
        f = line.split(); d[round(float(f[0]), 6)] = (float(f[1]), float(f[2]))
    return d
ref, est = load(sys.argv[1]), load(sys.argv[2])
ts = sorted(t for t in est if t in ref)
n = 0
for a, b in zip(ts, ts[1:]):
    dr = math.dist(ref[a], ref[b]); de = math.dist(est[a], est[b])
    if dr > 0.5 and de < 0.2 * dr: n += 1
print(f"stuck pairs: {n} of {len(ts)-1}")
