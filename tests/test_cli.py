"""The `esp` command line end to end on tiny runs: evolve, show (a valid PNG), resume,
and errors as one line with exit status 2 that leave the disk unchanged."""

import signal
import struct
import subprocess
import sys
import zlib

import pytest

from esp.cli import main
from esp.genome.codec import load_genome
from esp.store.db import RunStore

TINY = ["--population", "4", "--generations", "2", "--workers", "1", "--seed", "3",
        "--param", "duration=0.5"]


def esp(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "esp.cli", *map(str, args)],
                          capture_output=True, text=True, cwd=cwd, timeout=120)


def png_chunks(data):
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, chunks = 8, []
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        assert crc == zlib.crc32(kind + body) & 0xFFFFFFFF
        chunks.append((kind, body))
        pos += 12 + length
    return chunks


def test_evolve_then_show_writes_champion_and_a_valid_png(tmp_path, capsys):
    run = tmp_path / "run"
    assert main(["evolve", "--out", str(run), *TINY]) == 0
    assert "champion fitness" in capsys.readouterr().out
    load_genome(run / "champion.json")
    assert main(["show", str(run)]) == 0
    out = capsys.readouterr().out
    assert "2/2 generations (finished)" in out and "champion: fitness" in out
    chunks = png_chunks((run / "fitness.png").read_bytes())
    kinds = [k for k, _ in chunks]
    assert kinds[0] == b"IHDR" and kinds[-1] == b"IEND"
    w, h, depth, color = struct.unpack(">IIBB", chunks[0][1][:10])
    pixels = zlib.decompress(b"".join(b for k, b in chunks if k == b"IDAT"))
    assert (depth, color) == (8, 2) and len(pixels) == h * (w * 3 + 1)
    # Not a blank canvas: the chart drew something besides white.
    assert len(set(pixels[1::3])) > 2


def test_settings_file_and_flags_combine(tmp_path, capsys):
    settings = tmp_path / "s.toml"
    settings.write_text("population = 5\nseed = 9\ntask_params = { duration = 0.5 }\n")
    run = tmp_path / "run"
    assert main(["evolve", "--settings", str(settings), "--out", str(run),
                 "--generations", "1", "--workers", "1"]) == 0
    with RunStore.open(run, write=False) as store:
        stored = store.settings()
        assert store.count_rows("individuals") == 5
    assert (stored["population"], stored["seed"], stored["generations"]) == (5, 9, 1)


def test_resume_of_a_finished_run_changes_nothing(tmp_path, capsys):
    run = tmp_path / "run"
    assert main(["evolve", "--out", str(run), *TINY]) == 0
    with RunStore.open(run, write=False) as store:
        before = store.count_rows("individuals")
    assert main(["resume", str(run)]) == 0
    with RunStore.open(run, write=False) as store:
        assert store.count_rows("individuals") == before


def test_resume_while_another_writer_holds_the_run_is_refused(tmp_path, capsys):
    run = tmp_path / "run"
    assert main(["evolve", "--out", str(run), *TINY]) == 0
    capsys.readouterr()
    with RunStore.open(run, write=True):
        assert main(["resume", str(run)]) == 2
    err = capsys.readouterr().err
    assert "in use" in err and len(err.strip().splitlines()) == 1


def test_errors_are_one_line_exit_2_and_leave_no_folder(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("population = 'many'\n")
    cases = [
        (["evolve", "--settings", bad, "--out", tmp_path / "a"], "population"),
        (["evolve", "--population", "1", "--out", tmp_path / "b"], "at least 2"),
        (["evolve", "--task", "flying", "--out", tmp_path / "c"], "unknown task"),
        (["evolve", "--selection", "best", "--out", tmp_path / "d"], "invalid choice"),
        (["show", tmp_path / "nothing"], "not a run folder"),
    ]
    for args, words in cases:
        proc = esp(*args)
        assert proc.returncode == 2, args
        lines = proc.stderr.strip().splitlines()
        assert len(lines) == 1 and words in lines[0], (args, proc.stderr)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.toml"]


def test_evolve_refuses_a_non_empty_folder(tmp_path):
    folder = tmp_path / "taken"
    folder.mkdir()
    (folder / "keep.txt").write_text("x")
    proc = esp("evolve", "--out", folder, *TINY)
    assert proc.returncode == 2 and "not empty" in proc.stderr
    assert [p.name for p in folder.iterdir()] == ["keep.txt"]


@pytest.mark.parametrize("workers", ["1", "2"])
def test_ctrl_c_stops_cleanly_and_resume_finishes_the_run(tmp_path, workers):
    run = tmp_path / "run"
    proc = subprocess.Popen(
        [sys.executable, "-m", "esp.cli", "evolve", "--out", str(run), "--population", "4",
         "--generations", "40", "--workers", workers, "--param", "duration=0.5"],
        stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True,
        # a suite run as a background job ignores SIGINT; the child must hear Ctrl-C
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    # Progress lines arrive one per generation when stderr is not a terminal.
    first = proc.stderr.readline()
    assert first.startswith("generation 0 (1/40)")
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    assert f"esp resume {run}" in err and "Traceback" not in err
    with RunStore.open(run, write=False) as store:
        done = store.last_generation(1)
        assert store.count_rows("individuals") == 4 * (done + 1)
    assert done < 39
    assert esp("resume", run).returncode == 0
    with RunStore.open(run, write=False) as store:
        assert store.last_generation(1) == 39 and store.stages()[0]["finished"]


def test_trace_and_export_of_an_evolved_champion(tmp_path, capsys):
    import json

    import mujoco

    run = tmp_path / "run"
    assert main(["evolve", "--out", str(run), *TINY]) == 0
    champion = run / "champion.json"
    trace = tmp_path / "trace.json"
    assert main(["trace", str(champion), "--task", "forward", "--param", "duration=0.5",
                 "--out", str(trace)]) == 0
    doc = json.loads(trace.read_text())
    assert doc["meta"]["task"] == "forward" and len(doc["frames"]) > 1
    xml = tmp_path / "creature.xml"
    assert main(["export", str(champion), "--mjcf", str(xml)]) == 0
    model = mujoco.MjModel.from_xml_path(str(xml))
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "seg0") >= 0


def test_trace_of_a_bad_genome_file_is_one_line(tmp_path):
    bad = tmp_path / "g.json"
    bad.write_text('{"schema": 1, "segments": "none"}')
    proc = esp("trace", bad, "--out", tmp_path / "t.json")
    assert proc.returncode == 2 and len(proc.stderr.strip().splitlines()) == 1
    assert str(bad) in proc.stderr and not (tmp_path / "t.json").exists()
