#!/usr/bin/env python3
"""Runs every benchmark of issue #4 and writes their tables and a plot into bench/README.md.

Usage: python3 bench/run_all.py [--build build/release] [--quick]

- conversion_bench and decimation_bench (Google Benchmark, JSON into bench/results/), and pipeline_bench
  one benchmark per process (so that each peak RSS is that input's own), on irregular spheres, noisy tori
  of genus 1-5, CGAL's bunny00 and armadillo, and bunny00 after two midpoint subdivisions (~1.2M faces);
- the whole command-line pipeline (read, convert, decimate, enhance, write) under /usr/bin/time -v on the
  1M-face sphere, the 1M-face genus-3 torus, the subdivided bunny and the horse on 1 and 2 threads, and on
  armadillo subdivided twice and a 4M-face sphere on 2 threads, for wall time, peak resident memory and
  the seconds of each stage;
- one Markdown block between <!-- bench:begin --> and <!-- bench:end --> in bench/README.md (issue #12's
  goals, each met or its gap, then the tables), and the plot bench/results/decimation.svg (seconds per
  removed face against input size, every decimator).

--quick leaves out every case of ~3M converted faces or more and the command-line runs (about 5
minutes instead of ~35). The machine is shared: compare peers within one run, not across runs.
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
HORSE = os.path.join(os.path.dirname(ROOT), "shared", "meshes", "thesis", "horse.off")

# Google Benchmark filters (a leading "-" excludes). --quick drops the sphere arguments 524288 and 1000000,
# the torus sizes 300000 and 1000000 and the subdivided bunny: every case of ~3M converted faces or more.
QUICK_EXCLUDE = "-/(524288|1000000)(/|$)|faces:(300000|1000000)/|subdivided"
PIPELINE = ("^BM_PipelineOptimized_Sphere/faces:(5000|1000000)/|^BM_PipelineReference_Sphere/|_Torus/|"
            "^BM_PipelineOptimized_Cgal/(bunny00|armadillo)/")
STAGES = ["low", "subdivide", "high", "decimate", "enhance"]
# The decimators, as their benchmark families begin, in the tables' column order.
DECIMATORS = [("DecimateOptimized", "ours (5-6-7)"), ("DecimateReference", "reference"),
              ("DecimateOpenMeshQuadric", "OpenMesh ModQuadricT"), ("MeshoptSimplify", "meshopt_simplify")]


def log(message):
    print(message, file=sys.stderr, flush=True)


def run_benchmark(build, program, name, extra):
    out = os.path.join(RESULTS, name + ".json")
    command = [os.path.join(build, "bench", program), "--benchmark_out=" + out, "--benchmark_out_format=json"] + extra
    log("running " + " ".join(command))
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        return json.load(f)


def run_each(build, program, name, pattern, quick):
    """Runs every benchmark of `program` matching `pattern` in a process of its own, one JSON for all."""
    listing = subprocess.run([os.path.join(build, "bench", program), "--benchmark_list_tests",
                              "--benchmark_filter=" + pattern], check=True, capture_output=True, text=True)
    names = [n for n in listing.stdout.split() if n.startswith("BM_")]
    if quick:
        names = [n for n in names if not re.search(QUICK_EXCLUDE[1:], n)]
    merged = None
    for i, benchmark in enumerate(names):
        data = run_benchmark(build, program, f"{name}_{i}", ["--benchmark_filter=^" + re.escape(benchmark) + "$"])
        os.remove(os.path.join(RESULTS, f"{name}_{i}.json"))
        if merged is None:
            merged = data
        else:
            merged["benchmarks"] += data["benchmarks"]
    with open(os.path.join(RESULTS, name + ".json"), "w") as f:
        json.dump(merged, f, indent=2)
    return merged


def iterations(data):
    return [b for b in data["benchmarks"] if b.get("run_type") == "iteration" and not b.get("error_occurred")]


def seconds(run):
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[run.get("time_unit", "ns")]
    return run["real_time"] * scale


def fmt(value):
    if value >= 1e6:
        return f"{value / 1e6:.2f}M"
    if value >= 1e3:
        return f"{value / 1e3:.1f}K"
    return f"{value:.3g}"


def short(name):
    """The benchmark name without Google Benchmark's suffixes (/real_time, /iterations:1, ...)."""
    return re.sub(r"/(real_time|process_time|iterations:\d+|min_time:[\d.]+s?)", "", name)


def conversion_table(data):
    rows = ["| input | input faces | output faces | seconds | output faces/s |", "|---|---|---|---|---|"]
    for run in iterations(data):
        rows.append(f"| `{short(run['name'])}` | {fmt(run.get('input_faces', 0))} | {fmt(run.get('output_faces', 0))} "
                    f"| {seconds(run):.3f} | {fmt(run.get('output_faces_per_s', 0))} |")
    return rows


def removed(run):
    return run.get("input_faces", 0) - run.get("output_faces", 0)


def decimation_case(run):
    """(decimator family, input kind, input label) of a decimation_bench run."""
    family, _, rest = short(run["name"]).partition("/")
    decimator, _, kind = family.replace("BM_", "").partition("_")
    if kind == "Torus":
        genus, faces = re.match(r"genus:(\d+)/faces:(\d+)", rest).groups()
        return decimator, "torus", f"torus genus {genus}, {fmt(int(faces))}"
    if kind == "Cgal":
        return decimator, "cgal", rest
    if kind == "RawTorus":
        return decimator, "raw", "torus genus 3, 1M, unconverted (the command line's peer)"
    return decimator, "sphere", f"sphere {fmt(int(rest))}"


def ratio(cells, numerator, denominator):
    """cells[numerator] / cells[denominator] to two places, or — when either is missing."""
    if not cells.get(numerator) or not cells.get(denominator):
        return "—"
    return f"{cells[numerator] / cells[denominator]:.2f}"


def decimation_table(data):
    """One row per input, one column per decimator: seconds and removed faces per second."""
    rows, cells = [], {}
    for run in iterations(data):
        decimator, _, label = decimation_case(run)
        if label not in cells:
            rows.append(label)
            cells[label] = {"faces": f"{fmt(run['input_faces'])} → {fmt(run['output_faces'])}"}
        if decimator == "DecimateOptimized":
            cells[label]["faces"] = f"{fmt(run['input_faces'])} → {fmt(run['output_faces'])}"
        cells[label][decimator] = f"{seconds(run):.2f} s ({fmt(run.get('removed_faces_per_s', 0))}/s)"
        cells[label][decimator + "_rate"] = run.get("removed_faces_per_s", 0)
    lines = ["| input | faces: converted → target | " + " | ".join(title for _, title in DECIMATORS) +
             " | ours ÷ meshopt rate | ours ÷ OpenMesh rate |", "|---" * (4 + len(DECIMATORS)) + "|"]
    for label in rows:
        lines.append(f"| {label} | {cells[label]['faces']} | " +
                     " | ".join(cells[label].get(d, "—") for d, _ in DECIMATORS) + " | " +
                     " | ".join(ratio(cells[label], "DecimateOptimized_rate", peer + "_rate")
                                for peer in ("MeshoptSimplify", "DecimateOpenMeshQuadric")) + " |")
    for fit in (b for b in data["benchmarks"] if b.get("aggregate_name") == "BigO"):
        lines += ["", f"`{fit['name']}`: {fit.get('big_o')}, coefficient "
                      f"{fit.get('real_coefficient', fit.get('cpu_coefficient', 0)):.3g}"]
    return lines


def pipeline_table(data):
    rows = ["| input | seconds | " + " | ".join(STAGES) + " | peak RSS MB |", "|---" * (3 + len(STAGES)) + "|"]
    for run in iterations(data):
        cells = [f"{run[s + '_s']:.2f}" if s + "_s" in run else "" for s in STAGES]
        rows.append(f"| `{short(run['name'])}` | {seconds(run):.2f} | " + " | ".join(cells) +
                    f" | {run.get('peak_rss_mb', 0):.0f} |")
    return rows


def plot(data, path):
    """Seconds per removed face against converted faces, log-log: one colour per decimator, a line through
    the spheres, circles for the tori and squares for the CGAL meshes."""
    points = {}
    for run in iterations(data):
        if removed(run) > 0 and run.get("input_faces", 0) > 0:
            decimator, kind, _ = decimation_case(run)
            points.setdefault((decimator, kind), []).append((run["input_faces"], seconds(run) / removed(run)))
    every = [p for pts in points.values() for p in pts]
    if not every:
        return
    width, height, margin, right = 720, 420, 60, 170
    xs = [math.log10(p[0]) for p in every]
    ys = [math.log10(p[1]) for p in every]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys) - 0.1, max(ys) + 0.1

    def to_px(x, y):
        return (margin + (math.log10(x) - x0) / max(x1 - x0, 1e-9) * (width - margin - right),
                height - margin - (math.log10(y) - y0) / max(y1 - y0, 1e-9) * (height - 2 * margin))

    colours = dict(zip((d for d, _ in DECIMATORS), ["#1b9e77", "#d95f02", "#7570b3", "#e7298a"]))
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="12">',
             f'<rect width="{width}" height="{height}" fill="white"/>',
             f'<text x="{width / 2}" y="20" text-anchor="middle">decimation: seconds per removed face vs converted faces (log-log)</text>']
    for k in range(math.floor(x0), math.ceil(x1) + 1):
        px, _ = to_px(10 ** k, 10 ** y0)
        if margin <= px <= width - right:
            parts.append(f'<line x1="{px:.1f}" y1="{margin}" x2="{px:.1f}" y2="{height - margin}" stroke="#ddd"/>')
            parts.append(f'<text x="{px:.1f}" y="{height - margin + 16}" text-anchor="middle">1e{k}</text>')
    for k in range(math.floor(y0), math.ceil(y1) + 1):
        _, py = to_px(10 ** x0, 10 ** k)
        if margin <= py <= height - margin:
            parts.append(f'<line x1="{margin}" y1="{py:.1f}" x2="{width - right}" y2="{py:.1f}" stroke="#ddd"/>')
            parts.append(f'<text x="{margin - 6}" y="{py + 4:.1f}" text-anchor="end">1e{k}</text>')
    for (decimator, kind), pts in sorted(points.items()):
        colour = colours.get(decimator, "black")
        pixels = [to_px(*p) for p in sorted(pts)]
        if kind == "sphere":
            path_points = " ".join(f"{x:.1f},{y:.1f}" for x, y in pixels)
            parts.append(f'<polyline points="{path_points}" fill="none" stroke="{colour}" stroke-width="2"/>')
        for x, y in pixels:
            if kind == "torus":
                parts.append(f'<circle cx="{x:.1f}" cy="{y:.1f}" r="4" fill="none" stroke="{colour}" stroke-width="1.5"/>')
            elif kind == "cgal":
                parts.append(f'<rect x="{x - 4:.1f}" y="{y - 4:.1f}" width="8" height="8" fill="{colour}"/>')
    legend_x = width - right + 16
    for i, (decimator, title) in enumerate(DECIMATORS):
        parts.append(f'<text x="{legend_x}" y="{margin + 16 * i}" fill="{colours[decimator]}">{title}</text>')
    for i, text in enumerate(["line: spheres", "circles: tori, genus 1-5", "squares: CGAL meshes"]):
        parts.append(f'<text x="{legend_x}" y="{margin + 16 * (len(DECIMATORS) + 1 + i)}">{text}</text>')
    parts.append("</svg>")
    with open(path, "w") as f:
        f.write("\n".join(parts) + "\n")


def whole_pipeline(build, name, source_args, threads):
    """Wall seconds, peak RSS and per-stage seconds of `mesh567 remesh` on a bench input (source_args:
    write_input's arguments, or one existing mesh file), read and write included (the stages are what
    remesh prints on stderr)."""
    with tempfile.TemporaryDirectory() as work:
        if len(source_args) == 1:
            source = source_args[0]
        else:
            source = os.path.join(work, "input.ply")
            subprocess.run([os.path.join(build, "bench", "write_input")] + source_args + [source], check=True)
        rows = []
        for n in threads:
            command = ["/usr/bin/time", "-v", os.path.join(build, "app", "mesh567"), "remesh", source, "-o",
                       os.path.join(work, "out.ply"), "--threads", str(n)]
            log("running " + " ".join(command))
            done = subprocess.run(command, check=True, capture_output=True, text=True)
            wall = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", done.stderr)
            rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", done.stderr)
            stages = dict(re.findall(r"^(\w+)\s+([\d.]+) s\s", done.stderr, re.MULTILINE))
            faces = re.findall(r"^\w+\s+[\d.]+ s\s+\d+ vertices\s+(\d+) faces", done.stderr, re.MULTILINE)
            h, m, s = wall.groups()
            rows.append((name, n, int(h or 0) * 3600 + int(m) * 60 + float(s), int(rss.group(1)) / 1024, stages,
                         int(faces[-1]) if faces else 0))
        return rows


def whole_pipeline_table(rows):
    lines = ["| input | threads | wall seconds | peak RSS MB | output faces | " + " | ".join(STAGES) + " |",
             "|---" * (5 + len(STAGES)) + "|"]
    for name, n, wall, rss, stages, faces in rows:
        lines.append(f"| {name} | {n} | {wall:.2f} | {rss:.0f} | {fmt(faces)} | " +
                     " | ".join(f"{float(stages[s]):.2f}" if s in stages else "" for s in STAGES) + " |")
    return lines


def find_run(data, pattern):
    """The first iteration run of `data` whose short name matches `pattern`, or None."""
    return next((r for r in iterations(data) if re.search(pattern, short(r["name"]))), None)


def goals_table(conversion, decimation, cli):
    """Issue #12's goals, each measured in this run: the value, the goal, and met or the gap."""
    def cli_row(name, threads):
        return next((r for r in cli if r[0] == name and r[1] == threads), None)

    def verdict(value, goal, smaller_is_better=True):
        if value is None:
            return "not measured"
        met = value <= goal if smaller_is_better else value >= goal
        return "met" if met else f"gap {value / goal:.2f}×" if smaller_is_better else f"gap {goal / value:.2f}×"

    rows = ["| goal | measured | target | verdict |", "|---|---|---|---|"]
    for threads, goal in ((2, 10.0), (1, 15.0)):
        row = cli_row("sphere 1M", threads)
        rows.append(f"| whole CLI, 1M sphere, {threads} thread{'s' if threads > 1 else ''} | "
                    f"{f'{row[2]:.1f} s' if row else '—'} | ≤ {goal:.0f} s | {verdict(row and row[2], goal)} |")
    rss = max((r[3] for r in cli if r[0] == "sphere 1M"), default=None)
    rows.append(f"| whole CLI, 1M sphere, peak RSS | {f'{rss:.0f} MB' if rss else '—'} | ≤ 1536 MB | "
                f"{verdict(rss, 1536.0)} |")
    torus = cli_row("torus genus 3, 1M", 2)
    openmesh = find_run(decimation, r"^BM_DecimateOpenMeshQuadric_RawTorus")
    if torus and openmesh:
        share = torus[2] / seconds(openmesh)
        rows.append(f"| whole CLI, 1M torus (2 threads) ÷ OpenMesh DecimaterT on it to a ninth | "
                    f"{torus[2]:.1f} s ÷ {seconds(openmesh):.1f} s = {share:.2f} | ≤ 0.55 | {verdict(share, 0.55)} |")
    rss = max((r[3] for r in cli if r[0] == "torus genus 3, 1M"), default=None)
    rows.append(f"| whole CLI, 1M torus, peak RSS | {f'{rss:.0f} MB' if rss else '—'} | ≤ 1229 MB | "
                f"{verdict(rss, 1229.0)} |")
    for label, ours, peer in (("sphere 9.8M → 1M", r"^BM_DecimateOptimized/1000000$", r"^BM_MeshoptSimplify/1000000$"),
                              ("torus 3.0M → 300K", r"^BM_DecimateOptimized_Torus/genus:3/faces:300000$",
                               r"^BM_MeshoptSimplify_Torus/genus:3/faces:300000$")):
        a, b = find_run(decimation, ours), find_run(decimation, peer)
        if a and b:
            share = a["removed_faces_per_s"] / b["removed_faces_per_s"]
            rows.append(f"| decimation rate ÷ meshopt_simplify's, {label} | {fmt(a['removed_faces_per_s'])}/s ÷ "
                        f"{fmt(b['removed_faces_per_s'])}/s = {share:.2f} | ≥ 1.0 | {verdict(share, 1.0, False)} |")
    spheres = [r for r in iterations(decimation) if re.match(r"^BM_DecimateOptimized/\d+$", short(r["name"]))]
    if spheres:
        rates = [(removed(r), r["removed_faces_per_s"]) for r in spheres]
        spread = max(r for _, r in rates) / min(r for _, r in rates)
        rows.append(f"| decimation rate, {fmt(min(n for n, _ in rates))} to {fmt(max(n for n, _ in rates))} removed "
                    f"faces (spheres) | {fmt(max(r for _, r in rates))}/s … {fmt(min(r for _, r in rates))}/s = "
                    f"{spread:.2f}× | ≤ 1.5× | {verdict(spread, 1.5)} |")
    run = find_run(conversion, r"^BM_ConvertOptimized_Sphere/faces:1000000/threads:2")
    if run:
        rows.append(f"| conversion, 1M sphere, cold, 2 threads | {fmt(run['output_faces_per_s'])} output faces/s | "
                    f"≥ 50M/s | {verdict(run['output_faces_per_s'], 50e6, False)} |")
    for name, _, wall, _, stages, faces in (r for r in cli if r[1] == 2 and "enhance" in r[4] and r[5]):
        per_million = float(stages["enhance"]) / (faces / 1e6)
        rows.append(f"| enhancement, {name}, 2 threads | {per_million:.2f} s per million output faces | "
                    f"≤ 1 s | {verdict(per_million, 1.0)} |")
    horse = cli_row("horse (40K)", 2)
    rows.append(f"| horse, whole CLI, 2 threads | {f'{horse[2]:.2f} s' if horse else '—'} | ≤ 0.5 s | "
                f"{verdict(horse and horse[2], 0.5)} |")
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
    quick_filter = ["--benchmark_filter=" + QUICK_EXCLUDE] if args.quick else []
    conversion = run_benchmark(args.build, "conversion_bench", "conversion", quick_filter)
    decimation = run_benchmark(args.build, "decimation_bench", "decimation", quick_filter)
    pipeline = run_each(args.build, "pipeline_bench", "pipeline", PIPELINE, args.quick)
    plot(decimation, os.path.join(RESULTS, "decimation.svg"))
    block = [f"Measured by `python3 bench/run_all.py{' --quick' if args.quick else ''}` "
             f"({conversion['context'].get('num_cpus')} CPUs, {conversion['context'].get('date')}); "
             "JSON in `bench/results/`.", "",
             "**Conversion** (low-valence removal, 1-to-9, high-valence removal):", ""] + conversion_table(conversion)
    block += ["", "**Decimation** of the converted mesh back to the face count before conversion, every decimator "
              "on the same mesh and target (seconds, and removed faces per second); — is not run: the reference "
              "only on small inputs, OpenMesh not at ~10M faces (about 4 minutes each) nor on the 300K torus:", ""]
    block += decimation_table(decimation)
    block += ["", "![decimation time per removed face](results/decimation.svg)", "",
              "**Pipeline in process** (`remesh`, default options, one process per row):", ""] + pipeline_table(pipeline)
    rows = []
    if not args.quick:
        rows = whole_pipeline(args.build, "sphere 1M", ["sphere", "1000000"], [1, 2])
        rows += whole_pipeline(args.build, "torus genus 3, 1M", ["torus", "3", "1000000"], [1, 2])
        rows += whole_pipeline(args.build, "bunny00 subdivided twice", ["subdivided", "bunny00", "2"], [1, 2])
        rows += whole_pipeline(args.build, "horse (40K)", [HORSE], [1, 2])
        rows += whole_pipeline(args.build, "armadillo subdivided twice (832K)", ["subdivided", "armadillo", "2"], [2])
        rows += whole_pipeline(args.build, "sphere 4M", ["sphere", "4000000"], [2])
        block += ["", "**Whole command line** (`mesh567 remesh`, read and write included, `/usr/bin/time -v`; "
                  "stage seconds as `remesh` prints them; the 4M sphere and the subdivided armadillo on 2 threads "
                  "only, to keep the run near 30 minutes):", ""] + whole_pipeline_table(rows)
    block = ["**Goals of issue #12**, each measured in this run:", ""] + goals_table(conversion, decimation, rows) + \
        [""] + block
    write_readme(block)
    log("wrote " + README)


if __name__ == "__main__":
    main()
