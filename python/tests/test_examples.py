"""The example script and the notebook of examples/python/ run headless (Agg backend; the notebook executed by
nbconvert with Debian's ipykernel), and what they print is what the library computes."""

import json
import os
import subprocess

import pytest

from conftest import PYTHON, SOURCE_DIR, python_env

EXAMPLES = os.path.join(SOURCE_DIR, "examples", "python")


def test_script_runs_headless(tmp_path):
    env = python_env()
    env.pop("DISPLAY", None)
    p = subprocess.run([PYTHON, os.path.join(EXAMPLES, "simulate_paper_s1.py"), "--t-end", "5", "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=120, env=env, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    png = tmp_path / "trajectory.png"
    assert png.exists() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    import uuvsmc

    rmse = uuvsmc.simulate("paper-s1", t_end=5).metrics["tracking"]["rmse"]
    assert f"RMSE x, y, z (m): {rmse[0]:.4f}, {rmse[1]:.4f}, {rmse[2]:.4f}" in p.stdout
    assert "paper-s1 / fstsmc / none: 5001 samples" in p.stdout
    assert "verify (audit): " in p.stdout


def test_notebook_runs_headless(tmp_path):
    env = python_env()
    env.pop("DISPLAY", None)
    env["UUVSMC_SOURCE_DIR"] = SOURCE_DIR
    env["MPLBACKEND"] = "Agg"
    p = subprocess.run([PYTHON, "-m", "nbconvert", "--execute", "--to", "notebook",
                        "--ExecutePreprocessor.timeout=300", "--output-dir", str(tmp_path),
                        os.path.join(EXAMPLES, "table2_fstsmc.ipynb")],
                       capture_output=True, text=True, timeout=400, env=env, cwd=tmp_path)
    assert p.returncode == 0, p.stderr[-3000:]
    nb = json.loads((tmp_path / "table2_fstsmc.ipynb").read_text())
    outputs = [o for c in nb["cells"] if c["cell_type"] == "code" for o in c.get("outputs", [])]
    assert not [o for o in outputs if o.get("output_type") == "error"]
    text = "".join("".join(o.get("text", "")) for o in outputs)
    assert "Table 2, FSTSMC row: all 18 cells agree with the reproduction answers" in text
