#!/usr/bin/env python3
"""Remeshes every real test mesh with default options and writes the per-mesh fidelity table (issues #5, #11).

Usage (from the repository root; these are the defaults):
    python3 bench/fidelity.py --mesh567 build/release/app/mesh567 --cgal build/release/bench/cgal_peer \
        --meshes ../shared/meshes --write bench/README.md --json bench/results/fidelity.json \
        --baseline bench/results/fidelity_baseline.json

Runs `mesh567 remesh IN -o OUT --stats-json STATS` on thesis/{venus,eight,cow,horse,fish}.off and on every
cgal/*.off in a temporary folder, keeps the raw statistics in the JSON file, and replaces the block between
the fidelity markers of the Markdown file with the tables and the goal summaries (appending the block when
the file has none; nothing outside it is touched). Progress goes to stderr; any failed run ends the script
with exit status 1 before anything is written.

With the CGAL peer (bench/cgal_peer.cpp: `bash .ci/install-bench-deps`, then
`cmake --build --preset release --target cgal_peer`), each input is also remeshed by CGAL's isotropic
remeshing at the input's face count, and `cgal_peer measure` measures both outputs (one independent
program, no mesh567 code): the second table, and per mesh which of issue #11's goals it meets. Without
the binary those columns are left out, with a note. The baseline file, when present, is an earlier run's
JSON whose numbers appear as "before" and whose seconds the speed goal compares with.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
BEGIN = "<!-- fidelity:begin -->"
END = "<!-- fidelity:end -->"

# The paper's results-table models, smallest first; the CGAL set is taken whole.
THESIS = ("venus", "eight", "cow", "horse", "fish")

# The paper's "Metro error" (../shared/PAPER.md, results table). The paper does not state its
# normalisation; it is compared with our Hausdorff relative to the bounding-box diagonal.
PAPER_METRO = {"thesis/venus": 0.020, "thesis/eight": 0.010, "thesis/cow": 0.020, "thesis/horse": 0.018,
               "thesis/fish": 0.010}

# CGAL isotropic remeshing at the input's resolution, relative symmetric Hausdorff, as quoted in issue #5.
CGAL_ISOTROPIC = {"thesis/eight": 0.0059, "thesis/venus": 0.020, "thesis/cow": 0.023, "thesis/horse": 0.0038,
                  "thesis/fish": 0.0041}


@dataclass
class Run:
    """One mesh's remesh: its name (folder/stem), its file relative to the meshes folder, and the
    --stats-json object exactly as mesh567 wrote it."""
    name: str
    file: str
    stats: dict

    @property
    def faces_in(self):
        return self.stats["input"]["faces"]

    @property
    def faces_out(self):
        return self.stats["output"]["faces"]

    @property
    def hausdorff(self):
        return self.stats["hausdorff"]["relative"]

    @property
    def rms(self):
        # mesh567 reports rms in model units; dividing by the same diagonal makes it comparable to
        # `relative` across meshes of any size.
        diagonal = self.stats["hausdorff"]["diagonal"]
        rms = self.stats["hausdorff"]["rms"]
        return rms / diagonal if rms is not None and diagonal else None

    @property
    def quality(self):
        return self.stats["quality"]

    # Filled only with the CGAL peer: cgal_peer measure's object for our output and for CGAL's, and
    # cgal_peer remesh's report (faces, target edge length, tries, seconds).
    ours: dict = None
    cgal: dict = None
    cgal_run: dict = None


def at_most(value, limit):
    """value <= limit, where a value mesh567 could not measure (JSON null) never meets a goal."""
    return value is not None and value <= limit


def at_least(value, limit):
    return value is not None and value >= limit


# Each goal maps a run to True (met), False (missed) or None (no reference value for that mesh).
GOALS = [
    ("every vertex has valence 5, 6 or 7", lambda r: r.stats["output"]["share_567"] == 1.0),
    ("genus preserved", lambda r: r.stats["output"]["genus"] == r.stats["input"]["genus"]),
    ("output faces ≤ 1.05 × input", lambda r: r.faces_out <= 1.05 * r.faces_in),
    ("relative Hausdorff ≤ the paper's Metro error",
     lambda r: at_most(r.hausdorff, PAPER_METRO[r.name]) if r.name in PAPER_METRO else None),
    ("relative Hausdorff ≤ 0.005", lambda r: at_most(r.hausdorff, 0.005)),
    ("relative Hausdorff ≤ CGAL isotropic remeshing's",
     lambda r: at_most(r.hausdorff, CGAL_ISOTROPIC[r.name]) if r.name in CGAL_ISOTROPIC else None),
    ("no inverted faces", lambda r: r.quality["inverted_faces"] == 0),
    ("mean min angle ≥ 30°", lambda r: at_least(r.quality["mean_min_angle_deg"], 30.0)),
    ("< 1% of triangles with a min angle below 10°", lambda r: r.quality["share_below_10deg"] is not None
     and r.quality["share_below_10deg"] < 0.01),
]


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--mesh567", type=Path, metavar="BIN", default=REPO / "build/release/app/mesh567",
                        help="the mesh567 binary (default: build/release/app/mesh567)")
    parser.add_argument("--cgal", type=Path, metavar="BIN", default=REPO / "build/release/bench/cgal_peer",
                        help="the CGAL peer (default: build/release/bench/cgal_peer; missing: CGAL columns "
                             "left out)")
    parser.add_argument("--baseline", type=Path, metavar="FILE",
                        default=REPO / "bench/results/fidelity_baseline.json",
                        help="an earlier run's JSON shown as 'before' (default: "
                             "bench/results/fidelity_baseline.json, skipped when absent)")
    parser.add_argument("--meshes", type=Path, metavar="DIR", default=REPO.parent / "shared/meshes",
                        help="folder holding thesis/ and cgal/ (default: ../shared/meshes)")
    parser.add_argument("--write", type=Path, metavar="FILE", default=REPO / "bench/README.md",
                        help="Markdown file whose fidelity block is replaced (default: bench/README.md)")
    parser.add_argument("--json", type=Path, metavar="FILE", default=REPO / "bench/results/fidelity.json",
                        help="where the raw per-mesh statistics go (default: bench/results/fidelity.json)")
    return parser.parse_args()


def find_meshes(folder):
    """(name, path) of every input, thesis models first; fails when any is missing, since a table with a
    silently absent row would read as complete."""
    thesis = [folder / "thesis" / f"{stem}.off" for stem in THESIS]
    missing = [str(path) for path in thesis if not path.is_file()]
    if missing:
        sys.exit("error: missing thesis meshes: " + ", ".join(missing))
    cgal = sorted((folder / "cgal").glob("*.off"))
    if not cgal:
        sys.exit(f"error: no .off meshes in {folder / 'cgal'}")
    return [(f"{path.parent.name}/{path.stem}", path) for path in thesis + cgal]


def run_json(command):
    """Runs a command printing one JSON object and returns it; a failure ends the script."""
    result = subprocess.run([str(c) for c in command], stdout=subprocess.PIPE, text=True)
    if result.returncode != 0:
        sys.exit(f"error: {' '.join(map(str, command))} exited with {result.returncode}")
    return json.loads(result.stdout)


def remesh(mesh567, name, path, folder):
    """Runs mesh567 remesh with default options and returns its --stats-json object; the output mesh is
    left in the folder as NAME.off for the CGAL measurer."""
    stats_path = folder / f"{name.replace('/', '-')}.json"
    output = folder / f"{name.replace('/', '-')}.off"
    command = [str(mesh567), "remesh", str(path), "-o", str(output), "--stats-json", str(stats_path)]
    # mesh567's stderr (a line per finished stage, or its error) passes through: a large mesh takes minutes
    # and the stages show where. Its stdout repeats the output statistics the JSON already holds.
    result = subprocess.run(command, stdout=subprocess.DEVNULL)
    if result.returncode != 0:
        sys.exit(f"error: {' '.join(command)} exited with {result.returncode}")
    if not stats_path.is_file():
        sys.exit(f"error: {' '.join(command)} exited with 0 but wrote no {stats_path.name}")
    with open(stats_path) as f:
        return json.load(f)


def run_all(mesh567, cgal, meshes):
    runs = []
    with tempfile.TemporaryDirectory(prefix="mesh567-fidelity-") as folder:
        for index, (name, path) in enumerate(meshes, 1):
            progress = f"fidelity: [{index}/{len(meshes)}] {name}"
            print(progress, file=sys.stderr, flush=True)
            stats = remesh(mesh567, name, path, Path(folder))
            run = Run(name, path.relative_to(path.parent.parent).as_posix(), stats)
            print(f"{progress}: {run.faces_in} -> {run.faces_out} faces, {stats['stop_reason']}, "
                  f"{stats['seconds']:.1f} s", file=sys.stderr, flush=True)
            if cgal:
                stem = Path(folder) / name.replace("/", "-")
                run.ours = run_json([cgal, "measure", path, f"{stem}.off"])
                run.cgal_run = run_json([cgal, "remesh", path, f"{stem}-cgal.off", run.faces_in])
                run.cgal = run_json([cgal, "measure", path, f"{stem}-cgal.off"])
                print(f"{progress}: CGAL {run.cgal['faces']} faces, {run.cgal_run['seconds']:.1f} s; mean min "
                      f"angle {run.ours['mean_min_angle_deg']:.1f} / {run.cgal['mean_min_angle_deg']:.1f}",
                      file=sys.stderr, flush=True)
            runs.append(run)
    return runs


def load_baseline(path):
    """mesh name -> the baseline run's entry (its stats, and its CGAL-measured numbers when it has them)."""
    if not path or not path.is_file():
        return {}
    with open(path) as f:
        return {entry["mesh"]: entry for entry in json.load(f)["runs"]}


# Issue #11's goals, per mesh, on cgal_peer's measurements of both outputs. Seconds may exceed the
# baseline's by 10% + 0.1 s: the machines these run on are shared, and small meshes take a fraction of a
# second. Each maps (run, baseline entry or None) to True, False, or None (nothing to compare with).
SLOWER_FACTOR, SLOWER_SLACK = 1.10, 0.1
VERSUS_CGAL = [
    ("5-7", "every vertex 5-7, genus kept",
     lambda r, b: r.ours["share_567"] == 1.0 and r.stats["output"]["genus"] == r.stats["input"]["genus"]),
    ("inv", "inverted faces ≤ max(0, CGAL's)", lambda r, b: r.ours["inverted_faces"] <= r.cgal["inverted_faces"]),
    ("angle", "mean min angle ≥ CGAL's",
     lambda r, b: r.ours["mean_min_angle_deg"] >= r.cgal["mean_min_angle_deg"]),
    ("<10°", "share with min angle < 10° ≤ CGAL's + 0.1 points, no angle > 170°",
     lambda r, b: r.ours["share_below_10deg"] <= r.cgal["share_below_10deg"] + 0.001
     and r.ours["faces_above_170deg"] == 0),
    ("H", "Hausdorff ≤ CGAL's or ≤ 0.005",
     lambda r, b: r.ours["hausdorff_relative"] <= max(r.cgal["hausdorff_relative"], 0.005)),
    ("faces", "faces ≤ 1.05 × input", lambda r, b: r.faces_out <= 1.05 * r.faces_in),
    ("time", f"seconds ≤ {SLOWER_FACTOR} × baseline + {SLOWER_SLACK}",
     lambda r, b: None if b is None else r.stats["seconds"] <= SLOWER_FACTOR * b["stats"]["seconds"] + SLOWER_SLACK),
]


def number(value, digits=3):
    """Significant digits, or a dash for a value mesh567 could not measure (JSON null) or we lack."""
    return "—" if value is None else f"{value:.{digits}g}"


def integer(value):
    return "—" if value is None else str(value)


def percent(share):
    return "—" if share is None else f"{100.0 * share:.1f}"


def table(runs):
    header = ["mesh", "faces in", "faces out", "out/in", "stop reason", "% 5-6-7", "genus in→out",
              "Hausdorff / diag", "RMS / diag", "paper Metro", "CGAL isotropic", "mean min angle °",
              "% min angle < 10°", "inverted faces", "seconds"]
    lines = ["| " + " | ".join(header) + " |", "|---" * len(header) + "|"]
    for r in runs:
        cells = [r.name, str(r.faces_in), str(r.faces_out), f"{r.faces_out / r.faces_in:.2f}",
                 f"`{r.stats['stop_reason']}`", percent(r.stats["output"]["share_567"]),
                 f"{r.stats['input']['genus']} → {r.stats['output']['genus']}", number(r.hausdorff),
                 number(r.rms), number(PAPER_METRO.get(r.name)), number(CGAL_ISOTROPIC.get(r.name)),
                 f"{r.quality['mean_min_angle_deg']:.1f}", percent(r.quality["share_below_10deg"]),
                 integer(r.quality["inverted_faces"]), f"{r.stats['seconds']:.1f}"]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def goal_summary(runs):
    lines = []
    for label, goal in GOALS:
        verdicts = [(r.name, goal(r)) for r in runs]
        met = [name for name, verdict in verdicts if verdict is True]
        missed = [name for name, verdict in verdicts if verdict is False]
        lines.append(f"- **{label}** — meet {len(met)}/{len(met) + len(missed)}: {', '.join(met) or 'none'}; "
                     f"miss: {', '.join(missed) or 'none'}")
    return lines


def versus_cgal_table(runs, baseline):
    """Before (baseline) / ours / CGAL per mesh, all measured by cgal_peer, and the goals each misses."""
    def trio(r, key, show):
        before = baseline.get(r.name, {}).get("ours", {})
        return " / ".join([show(before[key]) if key in before else "—", show(r.ours[key]), show(r.cgal[key])])

    header = ["mesh", "faces in", "faces ours / CGAL", "mean min angle °", "% min angle < 10°",
              "faces > 170°", "inverted", "Hausdorff / diag", "% vertices 5–7", "% valence 6",
              "edge length CV", "seconds", "goals missed"]
    lines = ["| " + " | ".join(header) + " |", "|---" * len(header) + "|"]
    for r in runs:
        entry = baseline.get(r.name)
        before_seconds = f"{entry['stats']['seconds']:.1f}" if entry else "—"
        missed = [short for short, _, goal in VERSUS_CGAL if goal(r, entry) is False]
        cells = [r.name, str(r.faces_in), f"{r.ours['faces']} / {r.cgal['faces']}",
                 trio(r, "mean_min_angle_deg", lambda v: f"{v:.1f}"),
                 trio(r, "share_below_10deg", lambda v: f"{100 * v:.1f}"),
                 trio(r, "faces_above_170deg", str), trio(r, "inverted_faces", str),
                 trio(r, "hausdorff_relative", lambda v: f"{v:.3g}"),
                 trio(r, "share_567", lambda v: f"{100 * v:.1f}"),
                 trio(r, "share_valence_6", lambda v: f"{100 * v:.1f}"),
                 trio(r, "edge_length_cv", lambda v: f"{v:.2f}"),
                 f"{before_seconds} / {r.stats['seconds']:.1f} / {r.cgal_run['seconds']:.1f}",
                 ", ".join(missed) or "none"]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def versus_cgal_summary(runs, baseline):
    lines = []
    for short, label, goal in VERSUS_CGAL:
        verdicts = [(r.name, goal(r, baseline.get(r.name))) for r in runs]
        met = [name for name, verdict in verdicts if verdict is True]
        missed = [name for name, verdict in verdicts if verdict is False]
        lines.append(f"- **{short}: {label}** — meet {len(met)}/{len(met) + len(missed)}; "
                     f"miss: {', '.join(missed) or 'none'}")
    return lines


def block(runs, seconds, baseline, cgal_note):
    lines = [BEGIN, "<!-- generated by bench/fidelity.py: edit the script, not this block -->", ""]
    lines += table(runs)
    lines += ["", f"{len(runs)} meshes, default options, {seconds:.0f} s in all. Goals, computed from the "
              "numbers above (a goal with a reference value counts only the meshes that have one):", ""]
    lines += goal_summary(runs)
    lines += ["", "Hausdorff and RMS are symmetric, sampled, relative to the input's bounding-box diagonal. "
              "The paper's Metro error does not state its normalisation, and its horse and fish rows were "
              "measured on 1.5K- and 1K-face versions of those models. CGAL isotropic remeshing's relative "
              "Hausdorff at native resolution is as quoted in issue #5. Inverted faces are output faces "
              "facing away from the nearest input triangle."]
    lines += ["", "### Against CGAL isotropic remeshing (issue #11)", ""]
    if cgal_note:
        lines += [cgal_note]
    else:
        lines += ["Each cell is *before / ours / CGAL*: before is the baseline run "
                  "(`bench/results/fidelity_baseline.json`), ours this run, CGAL "
                  "`Polygon_mesh_processing::isotropic_remeshing` (edges over 60° constrained, 5 iterations, "
                  "target edge length tuned to the input's face count within 3%, 8 tries at most). Every "
                  "number is measured by `cgal_peer measure` (bench/cgal_peer.cpp), the same program for all "
                  "three: angles per face; inverted = the face's normal has a negative dot product with that "
                  "of the input face nearest its centroid; CGAL's bounded-error symmetric Hausdorff distance "
                  "(error ≤ 1e-4 of the diagonal) over the input's bounding-box diagonal; edge length CV = standard "
                  "deviation of the edge lengths over their mean (an isotropic remesher keeps it small; ours "
                  "is the density decimation leaves). Seconds: our whole "
                  "`remesh` (read and write included) / CGAL's kept remeshing run (sharp-edge detection "
                  "included).", ""]
        lines += versus_cgal_table(runs, baseline)
        lines += ["", "Goals (abbreviations as in the last column):", ""]
        lines += versus_cgal_summary(runs, baseline)
    lines += [END]
    return "\n".join(lines)


def write_atomically(path, text):
    """A crash mid-write must not leave a truncated README or JSON behind."""
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = path.with_name(path.name + ".tmp")
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, path)


def replace_block(path, new_block):
    text = path.read_text(encoding="utf-8") if path.exists() else ""
    if BEGIN not in text and END not in text:
        return text.rstrip("\n") + "\n\n## Fidelity\n\n" + new_block + "\n"
    begin, end = text.find(BEGIN), text.find(END)
    if text.count(BEGIN) != 1 or text.count(END) != 1 or end < begin:
        sys.exit(f"error: {path}: the markers {BEGIN} and {END} must appear once each, in that order")
    return text[:begin] + new_block + text[end + len(END):]


def main():
    args = parse_arguments()
    if not (args.mesh567.is_file() and os.access(args.mesh567, os.X_OK)):
        sys.exit(f"error: no mesh567 binary at {args.mesh567} (build it: cmake --preset release && "
                 "cmake --build --preset release --target mesh567 -j2, or pass --mesh567)")
    cgal, cgal_note = args.cgal, None
    if not (cgal.is_file() and os.access(cgal, os.X_OK)):
        cgal_note = (f"Not measured: no CGAL peer at {cgal.relative_to(REPO) if cgal.is_relative_to(REPO) else cgal} "
                     "(`bash .ci/install-bench-deps && cmake --build --preset release --target cgal_peer`).")
        print(f"fidelity: {cgal_note} CGAL columns left out.", file=sys.stderr)
        cgal = None
    baseline = load_baseline(args.baseline)
    meshes = find_meshes(args.meshes)
    start = time.monotonic()
    runs = run_all(args.mesh567, cgal, meshes)
    seconds = time.monotonic() - start
    raw = {"runs": [{"mesh": r.name, "file": r.file, "stats": r.stats, "ours": r.ours, "cgal": r.cgal,
                     "cgal_run": r.cgal_run} for r in runs]}
    write_atomically(args.json, json.dumps(raw, indent=2) + "\n")
    write_atomically(args.write, replace_block(args.write, block(runs, seconds, baseline, cgal_note)))
    print(f"fidelity: {len(runs)} meshes in {seconds:.0f} s; wrote {args.write} and {args.json}", file=sys.stderr)


if __name__ == "__main__":
    main()
