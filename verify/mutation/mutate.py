#!/usr/bin/env python3
"""Mutation testing: does the default test suite notice a broken line?

Draws operator mutants of the library's sources (core/, reference/, optimized/) at random from a seed,
applies each in a scratch worktree of the current commit, rebuilds incrementally and runs the default
ctest suite; a mutant is killed when the build's tests fail (or time out), survives when they all pass,
and is not counted when it does not compile. Writes a JSON record of every mutant and prints the
survivors by file and line.

    python3 verify/mutation/mutate.py --mutants 60 --seed 567 [--commit REV] [--work ../mesh567-mutation]
        [--report verify/mutation/last_run.json] [--timeout 300] [--resume]

Operators: comparison (< <= > >= == !=, each to a neighbour), arithmetic (+ - * /), boolean (&& ||,
dropping a !), off by one (an integer literal n to n + 1 or n - 1), which includes the valence
constants 5, 6 and 7. Hours for 60 mutants on two cores: not part of the default CI run.

Speed without weakening the verdict: each mutant first runs the tests whose names share a word with the
mutated file (a mutant of decimate.cpp meets the decimation tests first) and stops at the first failure;
only a mutant that passes those runs the whole suite, so every survivor has passed all of it.
"""

import argparse
import json
import os
import random
import re
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SOURCE_DIRS = ("core", "reference", "optimized")

COMPARISON = {"<": ["<=", ">"], "<=": ["<", ">"], ">": [">=", "<"], ">=": [">", "<"], "==": ["!="], "!=": ["=="]}
ARITHMETIC = {"+": ["-"], "-": ["+"], "*": ["/"], "/": ["*"]}
BOOLEAN = {"&&": ["||"], "||": ["&&"]}

# Binary operators stand between spaces in this code base (clang-format), which keeps templates
# (std::vector<int>), pointers and unary minus out of the candidates.
SPACED_OPERATOR = re.compile(r"(?<= )(<=|>=|==|!=|&&|\|\||<|>|\+|-|\*|/)(?= )")
NEGATION = re.compile(r"(?<![\w)\]])!(?!=)")
INTEGER = re.compile(r"(?<![\w.])(\d+)(?![\w.])")


def code_part(line):
    """The line without its comment and string literals (blanked, so columns stay)."""
    out = []
    in_string = None
    i = 0
    while i < len(line):
        c = line[i]
        if in_string:
            out.append(" ")
            if c == "\\":
                out.append(" ")
                i += 1
            elif c == in_string:
                in_string = None
        elif c in "\"'":
            in_string = c
            out.append(" ")
        elif line.startswith("//", i):
            break
        else:
            out.append(c)
        i += 1
    return "".join(out)


def sites(path):
    """Every (line number, column, original, replacement, operator class) in one file."""
    found = []
    for number, line in enumerate(path.read_text().splitlines(), start=1):
        stripped = line.strip()
        if not stripped or stripped.startswith(("#", "//", "*", "/*")) or "static_assert" in line:
            continue
        code = code_part(line)
        for m in SPACED_OPERATOR.finditer(code):
            op = m.group(1)
            for table, kind in ((COMPARISON, "comparison"), (ARITHMETIC, "arithmetic"), (BOOLEAN, "boolean")):
                for replacement in table.get(op, []):
                    found.append((number, m.start(), op, replacement, kind))
        for m in NEGATION.finditer(code):
            found.append((number, m.start(), "!", "", "boolean"))
        for m in INTEGER.finditer(code):
            value = int(m.group(1))
            kind = "valence constant" if value in (5, 6, 7) else "off by one"
            for replacement in (value + 1, value - 1):
                if replacement >= 0:
                    found.append((number, m.start(), m.group(1), str(replacement), kind))
    return found


def all_sites(tree):
    result = []
    for folder in SOURCE_DIRS:
        for path in sorted((tree / folder).rglob("*")):
            if path.suffix in (".cpp", ".hpp") and "build" not in path.relative_to(tree).parts:
                rel = path.relative_to(tree)
                result.extend((str(rel),) + site for site in sites(path))
    return result


def run(command, cwd, timeout=None):
    """Exit code and output; no exit code when the time ran out."""
    try:
        done = subprocess.run(command, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                              timeout=timeout)
        return done.returncode, done.stdout
    except subprocess.TimeoutExpired:
        return None, ""


def words_of(file_name):
    """ctest name patterns (case-insensitive in their first letter) for the words of a file's name."""
    stem = Path(file_name).stem
    return [f"[{w[0]}{w[0].upper()}]{w[1:]}" for w in stem.split("_") if len(w) > 3]


def prepare(work, build, commit, check_baseline):
    if not (work / ".git").exists():
        subprocess.run(["git", "worktree", "add", "--detach", "-f", str(work), commit], cwd=ROOT, check=True)
    else:
        subprocess.run(["git", "checkout", "-q", "--", "."], cwd=work, check=True)
        subprocess.run(["git", "checkout", "-q", "--detach", commit], cwd=work, check=True)
    meshes = ROOT / ".cache" / "cgal-meshes"
    configure = ["cmake", "-S", str(work), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                 "-DCMAKE_CXX_COMPILER=g++", "-DMESH567_BUILD_TESTS=ON", "-DMESH567_BUILD_BENCH=OFF",
                 f"-DMESH567_REAL_MESH_DIR={meshes}"]
    shared = ROOT.parent / "shared" / "meshes"
    if shared.is_dir():
        configure.append(f"-DMESH567_SHARED_MESH_DIR={shared}")
    subprocess.run(configure, check=True, stdout=subprocess.DEVNULL)
    code, out = run(["cmake", "--build", str(build), f"-j{os.cpu_count()}"], cwd=work)
    if code != 0:
        sys.exit("the unmutated tree does not build:\n" + out[-3000:])
    if not check_baseline:
        return
    code, out = run(["ctest", "--test-dir", str(build), f"-j{os.cpu_count()}"], cwd=work)
    if code != 0:
        sys.exit("the unmutated suite fails; mutation testing needs a green baseline:\n" + out[-3000:])


def test_mutant(work, build, file_name, timeout):
    """'killed', 'survived' or 'uncompilable', and the test that killed it."""
    code, out = run(["cmake", "--build", str(build), f"-j{os.cpu_count()}"], cwd=work, timeout=timeout)
    if code != 0:
        return "uncompilable", None
    jobs = f"-j{os.cpu_count()}"
    words = words_of(file_name)
    if words:
        code, out = run(["ctest", "--test-dir", str(build), jobs, "--stop-on-failure", "--timeout", "300", "-R",
                         "|".join(words)], cwd=work, timeout=timeout)
        if code is None:
            return "killed", "timeout"
        if code != 0 and "No tests were found" not in out:
            return "killed", failed_test(out)
    code, out = run(["ctest", "--test-dir", str(build), jobs, "--stop-on-failure", "--timeout", "300"], cwd=work,
                    timeout=timeout)
    if code is None:
        return "killed", "timeout"
    return ("killed", failed_test(out)) if code != 0 else ("survived", None)


def failed_test(output):
    m = re.search(r"Test\s+#\d+: (\S+) \.+\*+(Failed|Exception|Timeout)", output) or \
        re.search(r"\d+ - (\S+) \((Failed|Timeout|SEGFAULT|Subprocess aborted|Exception)\)", output)
    return m.group(1) if m else "some test"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--mutants", type=int, default=60, help="compiling mutants to test")
    parser.add_argument("--seed", type=int, default=567)
    parser.add_argument("--work", type=Path, default=ROOT.parent / "mesh567-mutation")
    parser.add_argument("--report", type=Path, default=ROOT / "verify" / "mutation" / "last_run.json")
    parser.add_argument("--timeout", type=int, default=300, help="seconds per mutant's build or suite run")
    parser.add_argument("--commit", default="HEAD", help="the commit whose sources are mutated")
    parser.add_argument("--resume", action="store_true",
                        help="keep the mutants of an earlier run of the same seed and commit in --report")
    args = parser.parse_args()

    commit = subprocess.run(["git", "rev-parse", args.commit], cwd=ROOT, text=True, capture_output=True,
                            check=True).stdout.strip()
    earlier = json.loads(args.report.read_text()) if args.resume and args.report.exists() else {}
    resuming = earlier.get("commit") == commit and earlier.get("seed") == args.seed
    work = args.work.resolve()
    build = work / "build" / "mutation"
    prepare(work, build, commit, check_baseline=not resuming)
    candidates = all_sites(work)
    rng = random.Random(args.seed)
    rng.shuffle(candidates)

    record = {"commit": commit, "seed": args.seed, "sites": len(candidates), "mutants": []}
    done = set()
    if resuming:
        record["mutants"] = earlier["mutants"]
        done = {(m["file"], m["line"], m["from"], m["to"]) for m in record["mutants"]}
    tested = len(record["mutants"])
    for file_name, line, column, original, replacement, kind in candidates:
        if tested >= args.mutants:
            break
        if (file_name, line, original, replacement) in done:
            continue
        path = work / file_name
        text = path.read_text()
        lines = text.split("\n")
        old = lines[line - 1]
        lines[line - 1] = old[:column] + replacement + old[column + len(original):]
        path.write_text("\n".join(lines))
        start = time.time()
        try:
            verdict, killer = test_mutant(work, build, file_name, args.timeout)
        finally:
            path.write_text(text)
        entry = {"file": file_name, "line": line, "kind": kind, "from": original, "to": replacement,
                 "code": old.strip(), "verdict": verdict, "killed_by": killer, "seconds": round(time.time() - start)}
        if verdict == "uncompilable":
            print(f"  (does not compile) {file_name}:{line} {original} -> {replacement}", flush=True)
            continue
        tested += 1
        record["mutants"].append(entry)
        print(f"{tested:3d} {verdict:9s} {file_name}:{line} {kind}: {original} -> {replacement or '(dropped)'}"
              f"   [{entry['seconds']} s{', ' + killer if killer else ''}]", flush=True)
        args.report.write_text(json.dumps(record, indent=1) + "\n")
    # Leave the scratch tree as the commit has it, so that the next run starts from a clean build.
    subprocess.run(["cmake", "--build", str(build), f"-j{os.cpu_count()}"], cwd=work, stdout=subprocess.DEVNULL)

    killed = sum(m["verdict"] == "killed" for m in record["mutants"])
    total = len(record["mutants"])
    record["killed"] = killed
    record["score"] = killed / total if total else None
    args.report.write_text(json.dumps(record, indent=1) + "\n")
    print(f"\n{killed} of {total} mutants killed ({100.0 * killed / max(total, 1):.0f}%), seed {args.seed}, "
          f"commit {commit[:10]}")
    survivors = [m for m in record["mutants"] if m["verdict"] == "survived"]
    if survivors:
        print("survivors:")
        for m in survivors:
            print(f"  {m['file']}:{m['line']}  {m['from']} -> {m['to'] or '(dropped)'}   {m['code']}")


if __name__ == "__main__":
    main()
