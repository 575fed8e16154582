"""The Python bindings: arrays in and out, the command line's results and messages."""
import os
import subprocess
import threading
import time

import numpy as np
import pytest

import mesh567

CLI = os.environ["MESH567_CLI"]
SAMPLE = os.path.join(os.environ["MESH567_SOURCE_DIR"], "app", "sample", "eight.off")

# Octahedron with one face missing (open): readable, but not a closed surface.
OPEN_V = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [0, 0, -1]], dtype=np.float64)
OPEN_F = np.array([[0, 1, 2], [0, 2, 3], [0, 3, 4], [5, 2, 1], [5, 3, 2], [5, 4, 3], [5, 1, 4]])


def cli(*arguments):
    return subprocess.run([CLI, *arguments], capture_output=True, text=True)


def test_read_gives_float64_and_integer_arrays():
    V, F = mesh567.read(SAMPLE)
    assert V.dtype == np.float64 and V.shape == (315, 3)
    assert np.issubdtype(F.dtype, np.integer) and F.shape == (634, 3)
    assert F.min() >= 0 and F.max() < len(V)


def test_stats_has_the_keys_of_stats_json():
    import json

    V, F = mesh567.read(SAMPLE)
    ours = mesh567.stats(V, F)
    theirs = json.loads(cli("stats", "--json", SAMPLE).stdout)
    assert ours == theirs
    assert ours["genus"] == 2 and ours["valid"] is True


def test_remesh_is_bit_identical_to_the_command_line(tmp_path):
    V, F = mesh567.read(SAMPLE)
    V2, F2, report = mesh567.remesh(V, F)
    ours = tmp_path / "python.ply"
    mesh567.write(str(ours), V2, F2)
    theirs = tmp_path / "cli.ply"
    assert cli("remesh", "-q", SAMPLE, "-o", str(theirs)).returncode == 0
    assert ours.read_bytes() == theirs.read_bytes()
    assert report["output"]["share_567"] == 1.0
    assert report["output"]["genus"] == report["input"]["genus"] == 2
    assert report["stop_reason"] in ("target_reached", "no_flip_possible")
    assert [s["name"] for s in report["stages"]][-1] == "enhance"


def test_remesh_options_match_the_command_line_flags(tmp_path):
    V, F = mesh567.read(SAMPLE)
    V2, F2, report = mesh567.remesh(V, F, target_faces=400, iterations=3, threads=1, rigidity=0.2)
    ours = tmp_path / "python.off"
    mesh567.write(str(ours), V2, F2)
    theirs = tmp_path / "cli.off"
    flags = ["--target-faces", "400", "--iterations", "3", "--threads", "1", "--rigidity", "0.2"]
    assert cli("remesh", "-q", SAMPLE, "-o", str(theirs), *flags).returncode == 0
    assert ours.read_bytes() == theirs.read_bytes()
    _, _, stopped = mesh567.remesh(V, F, stop_after="subdivide")
    assert stopped["stop_reason"] == "stopped_after_subdivide"
    with pytest.raises(ValueError, match="expected one of low, subdivide, high or decimate"):
        mesh567.remesh(V, F, stop_after="middle")
    with pytest.raises(TypeError, match="unexpected keyword argument 'speed'"):
        mesh567.remesh(V, F, speed=2)


def test_flip_flatness_alone_bounds_both_phases_as_on_the_command_line(tmp_path):
    V, F = mesh567.read(SAMPLE)
    for keywords, flags in (({"flip_flatness": 0.95}, ["--flip-flatness", "0.95"]),
                            ({"flip_flatness": 0.95, "enhance_flip_flatness": 0.5},
                             ["--flip-flatness", "0.95", "--enhance-flip-flatness", "0.5"])):
        V2, F2, _ = mesh567.remesh(V, F, **keywords)
        ours = tmp_path / "python.off"
        mesh567.write(str(ours), V2, F2)
        theirs = tmp_path / "cli.off"
        assert cli("remesh", "-q", SAMPLE, "-o", str(theirs), *flags).returncode == 0
        assert ours.read_bytes() == theirs.read_bytes(), keywords


def test_equalise_lengths_off_is_no_length_pass_on_the_command_line(tmp_path):
    V, F = mesh567.read(SAMPLE)
    V2, F2, _ = mesh567.remesh(V, F, equalise_lengths=False)
    ours = tmp_path / "python.off"
    mesh567.write(str(ours), V2, F2)
    theirs = tmp_path / "cli.off"
    assert cli("remesh", "-q", SAMPLE, "-o", str(theirs), "--no-length-pass").returncode == 0
    assert ours.read_bytes() == theirs.read_bytes()
    # Without the pass enhancement keeps decimation's vertices; with it, it collapses and splits some.
    _, _, with_pass = mesh567.remesh(V, F)
    _, _, without = mesh567.remesh(V, F, equalise_lengths=False)
    assert without["output"]["vertices"] == without["stages"][-2]["vertices"]
    assert with_pass["output"]["vertices"] != with_pass["stages"][-2]["vertices"]


def test_bad_meshes_raise_value_error_with_the_command_lines_message(tmp_path):
    path = tmp_path / "open.off"
    mesh567.write(str(path), OPEN_V, OPEN_F)
    message = cli("remesh", str(path), "-o", str(tmp_path / "out.off")).stderr.strip()
    assert message.startswith("error: " + str(path) + ": ")
    problem = message[len("error: " + str(path) + ": "):]
    with pytest.raises(ValueError) as raised:
        mesh567.remesh(OPEN_V, OPEN_F)
    assert str(raised.value) == problem
    with pytest.raises(ValueError, match=r"F\[0\]: face refers to vertex 9 but V has 6 vertices"):
        mesh567.remesh(OPEN_V, np.array([[0, 1, 9]]))
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        mesh567.remesh(np.zeros((4, 2)), OPEN_F)
    with pytest.raises(ValueError, match="integers"):
        mesh567.remesh(OPEN_V, OPEN_F.astype(np.float64))


def test_file_errors_are_os_errors_and_data_errors_value_errors(tmp_path):
    missing = str(tmp_path / "missing.off")
    with pytest.raises(OSError) as raised:
        mesh567.read(missing)
    assert str(raised.value) == cli("stats", missing).stderr.strip()[len("error: "):]
    bad = tmp_path / "bad.obj"
    bad.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
    with pytest.raises(ValueError, match=str(bad) + ":4: "):
        mesh567.read(str(bad))
    with pytest.raises(OSError, match="cannot write"):
        mesh567.write(str(tmp_path / "no" / "such" / "folder.ply"), OPEN_V, OPEN_F)
    assert not (tmp_path / "no").exists()


def test_remeshing_releases_the_gil():
    # While one thread remeshes, another keeps running Python code, which needs the GIL: it records the
    # times it ran, and some must fall well inside the call (a thread holding the GIL would block it).
    V, F = mesh567.read(SAMPLE)
    V, F, _ = mesh567.remesh(V, F, decimate=False, enhance=False)  # about 5700 faces
    # Eight disjoint copies (components are allowed), so that the call lasts well beyond the margins below
    # on a fast idle machine too (one copy took 60 ms on an idle CI machine).
    width = 2.0 * float(np.ptp(V, axis=0).max())
    V = np.concatenate([V + np.array([width * k, 0.0, 0.0]) for k in range(8)])
    F = np.concatenate([F + k * (len(V) // 8) for k in range(8)])
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.perf_counter())

    counter = threading.Thread(target=count)
    counter.start()
    start = time.perf_counter()
    mesh567.remesh(V, F, threads=1)
    end = time.perf_counter()
    done.set()
    counter.join()
    margin = 0.02  # longer than Python's switch interval (5 ms)
    assert end - start > 4 * margin, "remeshing was too quick to tell"
    assert any(start + margin < t < end - margin for t in ticks)
