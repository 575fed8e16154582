#!/usr/bin/env python3
"""Runs every benchmark of issue #4 and writes their tables and a plot into bench/README.md.

Usage: python3 bench/run_all.py [--build build/release] [--quick]

- conversion_bench, decimation_bench and pipeline_bench (Google Benchmark, JSON into bench/results/);
- the whole command-line pipeline (read, convert, decimate, enhance, write) on a 1M-face sphere under
  /usr/bin/time -v, on 1 and 2 threads, for wall time and peak resident memory;
- one Markdown block between <!-- bench:begin --> and <!-- bench:end --> in bench/README.md, and the plot
  bench/results/decimation.svg (seconds per removed face against input size, every decimator).

--quick skips the ~9M-face decimation and the 1M-face command-line runs (minutes instead of ~20).
The machine is shared: compare peers within one run, not across runs.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RESULTS = os.path.join(ROOT, "bench", "results")
README = os.path.join(ROOT, "bench", "README.md")
BEGIN, END = "<!-- bench:begin -->", "<!-- bench:end -->"


def log(message):
    print(message, file=sys.stderr, flush=True)


def run_benchmark(build, program, name, extra):
    out = os.path.join(RESULTS, name + ".json")
    command = [os.path.join(build, "bench", program), "--benchmark_out=" + out, "--benchmark_out_format=json"] + extra
    log("running " + " ".join(command))
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        return json.load(f)


def iterations(data):
    return [b for b in data["benchmarks"] if b.get("run_type") == "iteration"]


def seconds(run):
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[run.get("time_unit", "ns")]
    return run["real_time"] * scale


def fmt(value):
    if value >= 1e6:
        return f"{value / 1e6:.2f}M"
    if value >= 1e3:
        return f"{value / 1e3:.1f}K"
    return f"{value:.3g}"


def conversion_table(data):
    rows = ["| input | output faces | seconds | output faces/s |", "|---|---|---|---|"]
    for run in iterations(data):
        rows.append(f"| `{run['name'].split('/process_time')[0].split('/real_time')[0]}` | {fmt(run.get('output_faces', 0))} "
                    f"| {seconds(run):.3f} | {fmt(run.get('output_faces_per_s', 0))} |")
    return rows


def removed(run):
    return run.get("input_faces", 0) - run.get("output_faces", 0)


def decimation_table(data):
    rows = ["| decimator / input faces | removed faces | seconds | removed faces/s |", "|---|---|---|---|"]
    for run in iterations(data):
        rows.append(f"| `{run['name'].split('/min_time')[0].split('/real_time')[0]}` | {fmt(removed(run))} "
                    f"| {seconds(run):.3f} | {fmt(run.get('removed_faces_per_s', 0))} |")
    fits = [b for b in data["benchmarks"] if b.get("aggregate_name") == "BigO"]
    for fit in fits:
        rows.append("")
        rows.append(f"`{fit['name']}`: {fit.get('big_o')}, coefficient {fit.get('real_coefficient', fit.get('cpu_coefficient', 0)):.3g}")
    return rows


def pipeline_table(data):
    stages = ["low", "subdivide", "high", "decimate", "enhance"]
    rows = ["| input | seconds | " + " | ".join(stages) + " | peak RSS MB |", "|---" * (3 + len(stages)) + "|"]
    for run in iterations(data):
        cells = [f"{run[s + '_s']:.2f}" if s + "_s" in run else "" for s in stages]
        rows.append(f"| `{run['name'].split('/iterations')[0]}` | {seconds(run):.2f} | " + " | ".join(cells) +
                    f" | {run.get('peak_rss_mb', 0):.0f} |")
    return rows


def plot(data, path):
    """Seconds per removed face against input faces, log-log, one polyline per decimator."""
    series = {}
    for run in iterations(data):
        if removed(run) <= 0:
            continue
        family = run["name"].split("/")[0].replace("BM_", "")
        series.setdefault(family, []).append((run["input_faces"], seconds(run) / removed(run)))
    points = [p for s in series.values() for p in s if p[0] > 0]
    if not points:
        return
    width, height, margin = 640, 400, 60
    xs = [math.log10(p[0]) for p in points]
    ys = [math.log10(p[1]) for p in points]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys) - 0.1, max(ys) + 0.1

    def to_px(x, y):
        return (margin + (math.log10(x) - x0) / max(x1 - x0, 1e-9) * (width - 2 * margin),
                height - margin - (math.log10(y) - y0) / max(y1 - y0, 1e-9) * (height - 2 * margin))

    colours = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e"]
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="12">',
             f'<rect width="{width}" height="{height}" fill="white"/>',
             f'<text x="{width / 2}" y="20" text-anchor="middle">decimation: seconds per removed face vs input faces (log-log)</text>']
    for k in range(math.floor(x0), math.ceil(x1) + 1):
        px, _ = to_px(10 ** k, 10 ** y0)
        if margin <= px <= width - margin:
            parts.append(f'<line x1="{px:.1f}" y1="{margin}" x2="{px:.1f}" y2="{height - margin}" stroke="#ddd"/>')
            parts.append(f'<text x="{px:.1f}" y="{height - margin + 16}" text-anchor="middle">1e{k}</text>')
    for k in range(math.floor(y0), math.ceil(y1) + 1):
        _, py = to_px(10 ** x0, 10 ** k)
        if margin <= py <= height - margin:
            parts.append(f'<line x1="{margin}" y1="{py:.1f}" x2="{width - margin}" y2="{py:.1f}" stroke="#ddd"/>')
            parts.append(f'<text x="{margin - 6}" y="{py + 4:.1f}" text-anchor="end">1e{k}</text>')
    for i, (family, pts) in enumerate(sorted(series.items())):
        pts = sorted(p for p in pts if p[0] > 0)
        colour = colours[i % len(colours)]
        path_points = " ".join(f"{x:.1f},{y:.1f}" for x, y in (to_px(*p) for p in pts))
        parts.append(f'<polyline points="{path_points}" fill="none" stroke="{colour}" stroke-width="2"/>')
        parts.append(f'<text x="{width - margin + 4}" y="{margin + 16 * i}" fill="{colour}" text-anchor="end">{family}</text>')
    parts.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(parts) + "\n")


def whole_pipeline(build, faces, threads):
    """Wall seconds and peak RSS of `mesh567 remesh` on the bench sphere, read and write included."""
    with tempfile.TemporaryDirectory() as work:
        source = os.path.join(work, "sphere.ply")
        subprocess.run([os.path.join(build, "bench", "write_input"), "sphere", str(faces), source], check=True)
        rows = []
        for n in threads:
            command = ["/usr/bin/time", "-v", os.path.join(build, "app", "mesh567"), "remesh", source, "-o",
                       os.path.join(work, "out.ply"), "--threads", str(n), "-q"]
            log("running " + " ".join(command))
            done = subprocess.run(command, check=True, capture_output=True, text=True)
            wall = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", done.stderr)
            rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", done.stderr)
            h, m, s = wall.groups()
            rows.append((n, int(h or 0) * 3600 + int(m) * 60 + float(s), int(rss.group(1)) / 1024))
        return rows


def write_readme(block):
    with open(README) as f:
        text = f.read()
    section = BEGIN + "\n" + "\n".join(block) + "\n" + END
    if BEGIN in text and END in text:
        text = text[:text.index(BEGIN)] + section + text[text.index(END) + len(END):]
    else:
        text = text.rstrip("\n") + "\n\n## Results of `bench/run_all.py`\n\n" + section + "\n"
    with open(README + ".tmp", "w") as f:
        f.write(text)
    os.replace(README + ".tmp", README)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(ROOT, "build", "release"))
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    for program in ("conversion_bench", "decimation_bench", "pipeline_bench", "write_input"):
        if not os.path.exists(os.path.join(args.build, "bench", program)):
            sys.exit(f"run_all.py: {args.build}/bench/{program} is missing; build with "
                     f"`cmake --preset release && cmake --build build/release -j2`")
    os.makedirs(RESULTS, exist_ok=True)
    quick_filter = ["--benchmark_filter=-.*/1000000($|/)"] if args.quick else []
    conversion = run_benchmark(args.build, "conversion_bench", "conversion", quick_filter)
    decimation = run_benchmark(args.build, "decimation_bench", "decimation", quick_filter)
    pipeline = run_benchmark(args.build, "pipeline_bench", "pipeline",
                             ["--benchmark_filter=Sphere/faces:(5000|1000000)"] if not args.quick
                             else ["--benchmark_filter=Sphere/faces:5000"])
    plot(decimation, os.path.join(RESULTS, "decimation.svg"))
    block = [f"Measured by `python3 bench/run_all.py` ({conversion['context'].get('num_cpus')} CPUs, "
             f"{conversion['context'].get('date')}); JSON in `bench/results/`.", "",
             "**Conversion** (low-valence removal, 1-to-9, high-valence removal):", ""] + conversion_table(conversion)
    block += ["", "**Decimation** back to the input face count, with its peers on the same meshes:", ""]
    block += decimation_table(decimation)
    block += ["", "![decimation time per removed face](results/decimation.svg)", "",
              "**Pipeline in process** (`remesh`, default options):", ""] + pipeline_table(pipeline)
    if not args.quick:
        rows = whole_pipeline(args.build, 1000000, [1, 2])
        block += ["", "**Whole command line** on the 1M-face sphere (`mesh567 remesh`, read and write included, "
                  "`/usr/bin/time -v`):", "", "| threads | wall seconds | peak RSS MB |", "|---|---|---|"]
        block += [f"| {n} | {wall:.2f} | {rss:.0f} |" for n, wall, rss in rows]
    write_readme(block)
    log("wrote " + README)


if __name__ == "__main__":
    main()
