#!/ usr / bin / env python3
"""Turns the JSON files written by bench/run_slam_benchmarks.sh into the Markdown tables of docs/BENCHMARKS.md."""
import json
import os
import sys

out = sys.argv[1]


def load(name):
    path = os.path.join(out, name)
    return json.load(open(path)) if os.path.exists(path) else None


def speed(summary):
    if not summary:
        return ["—", "—", "—"]
    slam = summary.get("slam")
    if not slam:
        return ["%.0f×" % summary["real_time_factor"], "—", "—"]
    lc = slam["loop_closures"]
    return ["%.1f×" % slam["total_real_time_factor"],
            "%d/%d/%d" % (lc["tried"], lc["accepted"], lc["rejected"]),
            "%.1f / %.1f" % (slam["optimization_wall_s"], slam["constraint_search_wall_s"])]


def relations_row(label, name):
    report = load(name + ".eval.json")
    if not report:
        return "| %s | (missing) |" % label
    ev = report["estimate"]
    a, l = ev["all"], ev["long"]
    cells = [label, "%.4f" % a["translation_m"]["mean"], "%.3f" % a["rotation_deg"]["mean"],
             "%.4f" % l["translation_m"]["mean"], "%.3f" % l["rotation_deg"]["mean"]]
    return "| " + " | ".join(cells + speed(load(name + ".summary.json"))) + " |"


def ate_row(dataset, label, name):
    report = load(name + ".eval.json")
    if not report:
        return "| %s | %s | (missing) |" % (dataset, label)
    t, r = report["translation_m"], report["rotation_deg"]
    cells = [dataset, label, "%.3f" % t["rmse"], "%.3f" % t["max"], "%.2f" % r["rmse"]]
    return "| " + " | ".join(cells + speed(load(name + ".summary.json"))) + " |"


print("| CSAIL | all m | all ° | long m | long ° | real time | LC tried/acc/rej | opt / search s |")
print("|---|---|---|---|---|---|---|---|")
print(relations_row("raw odometry", "csail-odometry"))
for fe in ("wsdf-lm", "hector-gn"):
    print(relations_row("front-end only, %s" % fe, "csail-fe-%s" % fe))
    print(relations_row("--slam, %s" % fe, "csail-slam-%s" % fe))
    print(relations_row("--slam, %s, no odometry" % fe, "csail-slam-%s-noodom" % fe))
print()
print("| log | run | ATE rmse m | max m | rot rmse ° | real time | LC tried/acc/rej | opt / search s |")
print("|---|---|---|---|---|---|---|---|")
for dataset in ("intel", "aces", "freiburg-079"):
    print(ate_row(dataset, "raw odometry", dataset + "-odometry"))
    print(ate_row(dataset, "front-end only, wsdf-lm", dataset + "-fe-wsdf-lm"))
    for fe in ("wsdf-lm", "hector-gn"):
        print(ate_row(dataset, "--slam, %s" % fe, "%s-slam-%s" % (dataset, fe)))
    print(ate_row(dataset, "--slam, wsdf-lm, no odometry", dataset + "-slam-wsdf-lm-noodom"))
    for tag in ("scale3-bias2", "scale-3-bias-2-noisy-drop10", "scale-5-bias3-noisy-drop5", "scale2-bias-1-noisy-drop20"):
        print(ate_row(dataset, "%s: raw odometry" % tag, "%s-%s-odometry" % (dataset, tag)))
        print(ate_row(dataset, "%s: front-end only" % tag, "%s-%s-fe-wsdf-lm" % (dataset, tag)))
        print(ate_row(dataset, "%s: --slam, wsdf-lm" % tag, "%s-%s-slam-wsdf-lm" % (dataset, tag)))
