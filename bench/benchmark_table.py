#!/usr/bin/env python3
"""Turns the JSON files written by bench/run_benchmarks.sh into the Markdown tables of docs/BENCHMARKS.md."""
import json
import os
import platform
import subprocess
import sys

out = sys.argv[1]


def load(name):
    path = os.path.join(out, name)
    return json.load(open(path)) if os.path.exists(path) else None


def relations_row(label, name):
    ev = load(name + ".eval.json")["estimate"]
    summary = load(name + ".summary.json")
    a, l = ev["all"], ev["long"]
    cells = [label,
             "%.4f ± %.4f" % (a["translation_m"]["mean"], a["translation_m"]["std"]),
             "%.3f ± %.3f" % (a["rotation_deg"]["mean"], a["rotation_deg"]["std"]),
             "%.4f ± %.4f" % (l["translation_m"]["mean"], l["translation_m"]["std"]),
             "%.3f ± %.3f" % (l["rotation_deg"]["mean"], l["rotation_deg"]["std"]),
             "%d/%d" % (a["matched"], a["matched"] + a["unmatched"])]
    if summary:
        cells += ["%.0f×" % summary["real_time_factor"], "%.2f" % summary["latency_ms"]["p50"],
                  "%.2f" % summary["latency_ms"]["p99"], "%.1f" % summary["peak_rss_mib"],
                  "%.1f" % (summary["map_bytes"] / 2**20)]
    else:
        cells += ["—"] * 5
    return "| " + " | ".join(cells) + " |"


def cpu():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


print("Machine: %s, %d cores, %s" % (cpu(), os.cpu_count(), platform.platform()))
print()
print("### MIT CSAIL, relations metric (1172 relations; long = |t2 − t1| > 20 s, 126)")
print()
print("| trajectory | all: trans m | all: rot ° | long: trans m | long: rot ° | matched | real time | p50 ms | p99 ms | peak RSS MiB | map MiB |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
print(relations_row("raw odometry", "csail-odometry"))
for frontend in ("hector-gn", "wsdf-lm"):
    print(relations_row(frontend + " (odometry)", "csail-" + frontend))
for frontend in ("hector-gn", "wsdf-lm"):
    print(relations_row(frontend + " (no odometry)", "csail-" + frontend + "-noodom"))
print()
print("### Corrected logs, ATE after SE(2) alignment against the logged (GMapping-class) poses")
print()
print("| log | trajectory | ATE RMSE m | ATE max m | rot RMSE ° | matched | real time | p99 ms |")
print("|---|---|---|---|---|---|---|---|")
for dataset in ("intel", "aces", "freiburg-079"):
    for label, name in [("raw odometry", dataset + "-odometry")] + [
            ("%s (%s)" % (f, v or "odometry"), "%s-%s%s" % (dataset, f, "-noodom" if v else ""))
            for v in ("", "no odometry") for f in ("hector-gn", "wsdf-lm")]:
        ev = load(name + ".eval.json")
        summary = load(name + ".summary.json")
        est = ev.get("estimate", ev)
        t = est["translation_m"]
        r = est["rotation_deg"]
        print("| %s | %s | %.4f | %.4f | %.3f | %d | %s | %s |" % (
            dataset, label, t["rmse"], t["max"], r["rmse"], est["matched"],
            "%.0f×" % summary["real_time_factor"] if summary else "—",
            "%.2f" % summary["latency_ms"]["p99"] if summary else "—"))
