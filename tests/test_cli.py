"""The command line: bad input exits 2 with a one-line message and no traceback."""
import subprocess
import sys

from dropwall.paths import CASES


def dropwall(*args):
    return subprocess.run([sys.executable, "-m", "dropwall.cli", *args], capture_output=True, text=True,
                          timeout=120)


def test_bad_value_exits_with_a_message_not_a_traceback():
    res = dropwall("run", str(CASES / "chandra-24C.yaml"), "--set", "drop.diameter=-2mm", "--out", "/tmp/x")
    assert res.returncode == 2
    assert "drop.diameter" in res.stderr and "-2mm" in res.stderr
    assert "Traceback" not in res.stderr


def test_missing_case_file_and_bad_resume(tmp_path):
    res = dropwall("run", str(tmp_path / "nope.yaml"))
    assert res.returncode == 2 and "not found" in res.stderr and "Traceback" not in res.stderr
    res = dropwall("run", str(CASES / "chandra-24C.yaml"), "--resume", "--out", str(tmp_path / "empty"))
    assert res.returncode == 2 and "no checkpoint" in res.stderr


def test_validate_list_names_every_validation():
    res = dropwall("validate", "--list")
    assert res.returncode == 0
    for name in ("elliptical-drop", "hydrostatic", "poiseuille", "impact-chandra-24C"):
        assert name in res.stdout
    res = dropwall("validate", "nonsense")
    assert res.returncode == 2 and "allowed" in res.stderr
