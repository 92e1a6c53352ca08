"""`dropwall bench`: the entry point, its refusals, and the bare loop and elliptical drop at smoke size
(timings are measured in benchmarks/, never asserted here)."""
import importlib.util
import json
import py_compile
from pathlib import Path

import pytest

from dropwall import bench
from dropwall.cli import main


@pytest.fixture
def results(tmp_path, monkeypatch):
    """Where a benchmark run without --out writes: under the current directory, here tmp_path."""
    monkeypatch.chdir(tmp_path)
    return tmp_path / "benchmarks" / "results"


def test_pair_loop_counts_the_lattice_neighbours(results):
    assert main(["bench", "pair-loop", "--quick", "--threads", "1"]) == 0
    data = json.loads((results / "pair-loop-quick.json").read_text())
    rows = {r["dim"]: r for r in data["rows"]}
    # h = 1.3 dx, support 2.6 dx: an interior lattice particle has 20 (2-D) and 80 (3-D) neighbours
    # (jittered by 0.1 dx); the blocks' faces have fewer, so the means lie a little below
    assert 17.0 < rows[2]["mean_neighbours"] < 20.5
    assert 55.0 < rows[3]["mean_neighbours"] < 81.0
    assert data["benchmark"] == "pair-loop" and "versions" in data


def test_elliptical_drop_without_a_peer_reports_both_setups(results):
    assert main(["bench", "elliptical-drop", "--quick", "--threads", "1"]) == 0
    row = json.loads((results / "elliptical-drop-quick.json").read_text())["table"][0]
    assert row["nx"] == 20 and "pysph" not in row
    for setup in ("matched-support", "default"):
        # the validation reaches 1 % at nx = 40 and halves its error per doubling (0.54 % at 80)
        assert row[setup]["rel_error"] < 0.03 and row[setup]["particles"] == 1257


@pytest.mark.parametrize("args, message", [
    (["bench", "no-such"], "benchmark 'no-such': allowed pair-loop"),
    (["bench", "impact-3d", "--vs", "pysph"], "only elliptical-drop has a PySPH peer"),
    (["bench", "elliptical-drop", "--vs", "sphysics"], "--vs 'sphysics': allowed pysph"),
    (["bench", "pair-loop", "--threads", "0"], "--threads 0: allowed 1 to"),
    (["bench", "elliptical-drop", "--vs", "pysph", "--pysph-python", "/nonexistent/python"], "no PySPH in"),
])
def test_bad_requests_exit_2_naming_the_field(args, message, capsys, results):
    assert main(args) == 2
    assert message in capsys.readouterr().err


def test_out_puts_the_results_under_the_directory_given(tmp_path, results):
    assert main(["bench", "pair-loop", "--quick", "--threads", "1", "--out", str(tmp_path / "elsewhere")]) == 0
    assert (tmp_path / "elsewhere" / "benchmarks" / "results" / "pair-loop-quick.json").is_file()
    assert not results.exists()


@pytest.mark.parametrize("script", [importlib.util.find_spec(f"dropwall.benchmarks.{module}").origin
                                    for module in sorted(bench.MODULES.values()) + ["pysph_elliptical_drop"]]
                         + [str(Path(__file__).parents[1] / "benchmarks" / "tables.py")], ids=lambda p: Path(p).stem)
def test_every_benchmark_script_compiles(script):
    # most benchmarks run for minutes and are not run here: at least none may be broken Python
    # (py_compile raises on a syntax error and returns the path of the byte code it wrote)
    assert py_compile.compile(script, doraise=True)


def test_ambient_gas_benchmark_runs_both_variants(results):
    assert main(["bench", "ambient-gas", "--quick", "--threads", "1"]) == 0
    row = json.loads((results / "ambient-gas-quick.json").read_text())["table"][0]
    assert row["free_surface"]["status"] == row["ambient_gas"]["status"] == "completed"
    assert row["free_surface"]["gas_particles"] == 0 < row["ambient_gas"]["gas_particles"]
    # the acoustic limit rules both runs, dt ~ h / (c + |v|max) with c_gas = 24 c_liquid (n-heptane/air,
    # c_liquid = 9.5 m/s), so the steps grow by (24 c_l + |v|) / (c_l + |v|) = 22 at |v| ~ 1 m/s
    assert 15.0 < row["steps_ratio"] < 25.0
