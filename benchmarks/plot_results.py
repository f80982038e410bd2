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


def median(values):
    values = sorted(v for v in values if v == v)
    if not values:
        return float("nan")
    middle = len(values) // 2
    return values[middle] if len(values) % 2 else 0.5 * (values[middle - 1] + values[middle])


def plot_scaling(records, folder):
    """Generated scenes: time per stage against the object count, object queries against the
    sequencer's bound n 2^(n-1), and the ratio of parallel to sequential makespan."""
    records = [r for r in records if "objects" in r and "seconds" in r]
    if not records:
        return
    configs = sorted({r["config"] for r in records})
    counts = sorted({r["objects"] for r in records})
    fig, (times, queries, ratios) = plt.subplots(1, 3, figsize=(15, 4.5))
    for config in configs:
        mine = [r for r in records if r["config"] == config]
        def at(n, key):
            # Only a run with a plan parallelizes: the others would count as 0 s.
            runs = [r for r in mine if r["objects"] == n and
                    (r["success"] or key != "seconds_parallelization")]
            return median([r[key] for r in runs])
        line, = times.plot(counts, [at(n, "seconds") for n in counts], marker="o",
                           label="%s total" % config)
        for key, style in (("seconds_sequencing", "--"), ("seconds_arm_planning", ":"),
                           ("seconds_parallelization", "-.")):
            times.plot(counts, [at(n, key) for n in counts], linestyle=style, color=line.get_color(),
                       label="%s %s" % (config, key.replace("seconds_", "").replace("_", " ")))
        queries.plot(counts, [at(n, "object_queries") for n in counts], marker="o",
                     color=line.get_color(), label=config)
        planned = [r for r in mine if r["success"]]
        ratios.plot(counts, [median([r["makespan"] / r["sequential_makespan"] for r in planned
                                     if r["objects"] == n]) for n in counts],
                    marker="o", color=line.get_color(), label=config)
    queries.plot(counts, [n * 2 ** (n - 1) for n in counts], color="grey", linestyle=":",
                 label="n 2^(n-1)")
    times.set_yscale("log")
    times.set_xlabel("objects")
    times.set_ylabel("seconds (median over scenes), log scale")
    times.legend(fontsize=6)
    queries.set_yscale("log")
    queries.set_xlabel("objects")
    queries.set_ylabel("object queries planned (median)")
    queries.legend(fontsize=8)
    ratios.set_xlabel("objects")
    ratios.set_ylabel("parallel / sequential makespan (median)")
    ratios.set_ylim(0, 1.05)
    ratios.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "scaling.png"), dpi=90)
    plt.close(fig)


def main():
    folder = sys.argv[1]
    if os.path.exists(os.path.join(folder, "results.json")):
        with open(os.path.join(folder, "results.json")) as f:
            plot_ompl(json.load(f), folder)
    if os.path.exists(os.path.join(folder, "pipeline.json")):
        with open(os.path.join(folder, "pipeline.json")) as f:
            records = json.load(f)
        plot_pipeline([r for r in records if "seconds" in r], folder)
        plot_scaling(records, folder)


if __name__ == "__main__":
    main()
