#!/usr/bin/env python3
"""Remeshes every real test mesh with default options and writes the per-mesh fidelity table (issue #5).

Usage (from the repository root; these are the defaults):
    python3 bench/fidelity.py --mesh567 build/release/app/mesh567 --meshes ../shared/meshes \
        --write bench/README.md --json bench/results/fidelity.json

Runs `mesh567 remesh IN -o OUT --stats-json STATS` on thesis/{venus,eight,cow,horse,fish}.off and on every
cgal/*.off in a temporary folder, keeps the raw statistics in the JSON file, and replaces the block between
the fidelity markers of the Markdown file with the table and the goal summary (appending the block when the
file has none; nothing outside it is touched). Progress goes to stderr; any failed run ends the script
with exit status 1 before anything is written.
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


def remesh(mesh567, name, path, folder):
    """Runs mesh567 remesh with default options and returns its --stats-json object."""
    stats_path = folder / f"{name.replace('/', '-')}.json"
    # Binary PLY is the quickest output to write; the mesh itself is not kept.
    output = folder / f"{name.replace('/', '-')}.ply"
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


def run_all(mesh567, meshes):
    runs = []
    with tempfile.TemporaryDirectory(prefix="mesh567-fidelity-") as folder:
        for index, (name, path) in enumerate(meshes, 1):
            progress = f"fidelity: [{index}/{len(meshes)}] {name}"
            print(progress, file=sys.stderr, flush=True)
            stats = remesh(mesh567, name, path, Path(folder))
            run = Run(name, path.relative_to(path.parent.parent).as_posix(), stats)
            print(f"{progress}: {run.faces_in} -> {run.faces_out} faces, {stats['stop_reason']}, "
                  f"{stats['seconds']:.1f} s", file=sys.stderr, flush=True)
            runs.append(run)
    return runs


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


def block(runs, seconds):
    lines = [BEGIN, "<!-- generated by bench/fidelity.py: edit the script, not this block -->", ""]
    lines += table(runs)
    lines += ["", f"{len(runs)} meshes, default options, {seconds:.0f} s in all. Goals, computed from the "
              "numbers above (a goal with a reference value counts only the meshes that have one):", ""]
    lines += goal_summary(runs)
    lines += ["", "Hausdorff and RMS are symmetric, sampled, relative to the input's bounding-box diagonal. "
              "The paper's Metro error does not state its normalisation, and its horse and fish rows were "
              "measured on 1.5K- and 1K-face versions of those models. CGAL isotropic remeshing's relative "
              "Hausdorff at native resolution is as quoted in issue #5. Inverted faces are output faces "
              "facing away from the nearest input triangle.", END]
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
    meshes = find_meshes(args.meshes)
    start = time.monotonic()
    runs = run_all(args.mesh567, meshes)
    seconds = time.monotonic() - start
    raw = {"runs": [{"mesh": r.name, "file": r.file, "stats": r.stats} for r in runs]}
    write_atomically(args.json, json.dumps(raw, indent=2) + "\n")
    write_atomically(args.write, replace_block(args.write, block(runs, seconds)))
    print(f"fidelity: {len(runs)} meshes in {seconds:.0f} s; wrote {args.write} and {args.json}", file=sys.stderr)


if __name__ == "__main__":
    main()
