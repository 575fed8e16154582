#!/usr/bin/env python3
"""Turns Google Benchmark JSON files (--benchmark_out_format=json) into one Markdown table per file.

Usage: bench/report.py bench/results/*.json
Columns: benchmark, real and CPU time per iteration, then the counters the programs set (faces per
second, input and output faces, peak RSS, per-stage seconds), and the Complexity() fits when present.
"""
import json
import sys

SKIP = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads", "iterations",
        "real_time", "cpu_time", "time_unit", "family_index", "per_family_instance_index", "aggregate_name",
        "aggregate_unit", "label", "error_occurred", "error_message", "big_o", "rms", "complexity_n"}


def fmt(value):
    if isinstance(value, float):
        if abs(value) >= 1e6:
            return f"{value / 1e6:.2f}M"
        if abs(value) >= 1e3:
            return f"{value / 1e3:.1f}k"
        return f"{value:.3g}"
    return str(value)


def table(path):
    with open(path) as f:
        data = json.load(f)
    runs = [b for b in data["benchmarks"] if b.get("run_type") == "iteration"]
    fits = [b for b in data["benchmarks"] if b.get("aggregate_name") in ("BigO", "RMS")]
    counters = []
    for run in runs:
        for key in run:
            if key not in SKIP and key not in counters:
                counters.append(key)
    print(f"### {path}\n")
    print(f"machine: {data['context'].get('num_cpus')} CPUs, {data['context'].get('date')}\n")
    print("| benchmark | real | CPU | " + " | ".join(counters) + " |")
    print("|---" * (3 + len(counters)) + "|")
    for run in runs:
        unit = run.get("time_unit", "ns")
        cells = [run["name"], f"{run['real_time']:.4g} {unit}", f"{run['cpu_time']:.4g} {unit}"]
        cells += [fmt(run[key]) if key in run else "" for key in counters]
        if run.get("error_occurred"):
            cells[1] = "error: " + run.get("error_message", "")
        print("| " + " | ".join(cells) + " |")
    for fit in fits:
        if fit.get("aggregate_name") == "BigO":
            print(f"\n{fit['name']}: {fit.get('big_o')} coefficient {fit.get('cpu_coefficient', 0):.4g} (CPU)")
        else:
            print(f"{fit['name']}: {fit.get('rms', 0):.3g}")
    print()


for p in sys.argv[1:]:
    table(p)
