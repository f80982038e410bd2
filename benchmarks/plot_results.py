#!/usr/bin/python3
"""Plots for a `mamp bench` output folder: time box plots and success bars per query (OMPL
suites, from results.json), or per scene and configuration (the pipeline suite, pipeline.json).
Usage: plot_results.py DIR   (writes DIR/*.png)"""

import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def slug(text):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", text).strip("_")[:80]


def plot_ompl(results, folder):
    for index, query in enumerate(results["queries"]):
        query = dict(query, planners=[p for p in query["planners"] if not p.get("unsupported")])
        labels = [p["label"] for p in query["planners"]]
        times = [[r["seconds"] for r in p["runs"]] for p in query["planners"]]
        success = [100.0 * sum(r["solved"] for r in p["runs"]) / max(1, len(p["runs"])) for p in query["planners"]]
        proved = [100.0 * sum(r["proved_infeasible"] for r in p["runs"]) / max(1, len(p["runs"]))
                  for p in query["planners"]]
        fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5), gridspec_kw={"width_ratios": [3, 2]})
        left.boxplot(times, labels=labels, showfliers=True)
        left.set_yscale("log")
        left.set_ylabel("time (s), log scale")
        left.axhline(results["time_limit"], color="grey", linestyle=":", linewidth=1)
        left.tick_params(axis="x", rotation=45)
        positions = range(len(labels))
        right.bar(positions, success, color="tab:green", label="solved")
        right.bar(positions, proved, bottom=success, color="tab:blue", label="proved infeasible")
        right.set_xticks(list(positions))
        right.set_xticklabels(labels, rotation=45, ha="right")
        right.set_ylim(0, 100)
        right.set_ylabel("% of runs")
        right.legend(loc="lower right", fontsize=8)
        fig.suptitle(query["label"])
        fig.tight_layout()
        fig.savefig(os.path.join(folder, "query_%02d_%s.png" % (index, slug(query["label"]))), dpi=90)
        plt.close(fig)


def plot_pipeline(records, folder):
    groups = {}
    for r in records:
        groups.setdefault((r["scene"], r["config"]), []).append(r)
    keys = sorted(groups)
    labels = ["%s\n%s" % k for k in keys]
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 4.5))
    left.boxplot([[r["seconds"] for r in groups[k]] for k in keys], labels=labels)
    left.set_yscale("log")
    left.set_ylabel("planning time (s), log scale")
    left.tick_params(axis="x", rotation=60, labelsize=7)
    makespans = [[r.get("makespan", float("nan")) for r in groups[k]] for k in keys]
    sequential = [[r.get("sequential_makespan", float("nan")) for r in groups[k]] for k in keys]
    positions = range(len(keys))
    right.bar([p - 0.2 for p in positions], [sorted(s)[len(s) // 2] for s in sequential], width=0.4,
              label="sequential")
    right.bar([p + 0.2 for p in positions], [sorted(m)[len(m) // 2] for m in makespans], width=0.4,
              label="parallel")
    right.set_xticks(list(positions))
    right.set_xticklabels(labels, rotation=60, fontsize=7)
    right.set_ylabel("makespan (s), median")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "pipeline.png"), dpi=90)
    plt.close(fig)


def main():
    folder = sys.argv[1]
    if os.path.exists(os.path.join(folder, "results.json")):
        with open(os.path.join(folder, "results.json")) as f:
            plot_ompl(json.load(f), folder)
    if os.path.exists(os.path.join(folder, "pipeline.json")):
        with open(os.path.join(folder, "pipeline.json")) as f:
            plot_pipeline(json.load(f), folder)


if __name__ == "__main__":
    main()
