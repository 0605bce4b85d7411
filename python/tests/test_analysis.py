"""verify, tune and campaign from Python give the CLI's verdicts and results."""

import json
import os
import re

import pytest

import uuvsmc
from conftest import SOURCE_DIR, load_json, run_cli


def test_verify_audit_equals_the_cli():
    p = run_cli("verify", "--mode", "audit", "--json", check=False)
    cli = json.loads(p.stdout)
    r = uuvsmc.verify(mode="audit")
    assert r.exit_code == p.returncode
    assert r.report == cli
    assert r.verdict == ("holds" if cli["all_hold"] else "fails")
    assert [c.id for c in r.checks] == [c["id"] for c in cli["checks"]]
    assert [c.holds for c in r.checks] == [c["holds"] for c in cli["checks"]]
    assert [c.margin for c in r.checks] == [c["margin"] for c in cli["checks"]]
    assert r.theorems["theorem1"].verdict == ("holds" if cli["theorem1_hold"] else "fails")
    assert r.theorems["theorem2"].verdict == ("holds" if cli["theorem2_hold"] else "fails")


def test_verify_gains_object_equals_the_file(tmp_path):
    """Gains built in Python are verified as the same gains in a file: the same verdicts and margins."""
    gains = {"controller": {"type": "fstsmc", "m": 3, "C": [1] * 6, "K1": [0.8] * 6,
                            "K2": [0.01, 0.01, 0.01, 100, 100, 100], "K3": [0.001] * 6, "K4": [0.001] * 6}}
    path = tmp_path / "g.yaml"
    path.write_text(json.dumps(gains))
    p = run_cli("verify", "--gains", str(path), "--json", check=False)
    cli = json.loads(p.stdout)
    r = uuvsmc.verify(uuvsmc.Gains(gains))  # certify mode, Theorem 2 only (no observer section)
    assert r.exit_code == p.returncode == 0 and r.verdict == "proven"
    assert {t: v.verdict for t, v in r.theorems.items()} == {t["id"]: t["verdict"] for t in cli["theorems"]}
    assert [c.id for c in r.checks] == [c["id"] for t in cli["theorems"] for c in t["conditions"]]
    assert r.report["gains"] == "python"
    cli.pop("gains"), r.report.pop("gains")
    assert r.report == cli
    # A file's Gains object is passed by its path (audit: fast).
    assert uuvsmc.verify(uuvsmc.Gains.from_yaml(str(path)), mode="audit").report["gains"] == str(path)


def test_tune_bound_objective_passes_verify():
    progress = []
    r = uuvsmc.tune(objective="bound", constraints="audit", max_iter=30, progress=progress.append)
    assert r.verified and r.verification_all_hold
    assert r.gains.controller_type == "fstsmc" and r.gains.controller_given and not r.gains.observer_given
    assert progress and progress[-1]["iteration"] == r.history[-1]["iteration"]
    # The returned gains pass an independent check: audit-mode verify of their YAML, every required check.
    v = uuvsmc.verify(uuvsmc.Gains.from_yaml_text(r.gains.to_yaml()), mode="audit")
    assert v.exit_code == 0 and v.verdict == "holds"
    assert r.objective_final <= r.objective_start


SHORT_S1 = "name: s1-short\nbase: paper-s1\nt_end: 2\n"


def small_campaign(name, t_end, samples):
    """A campaign file's text: paper-s1 over t_end s, eta0[0] varied."""
    return f"""campaign:
  name: {name}
  base: {{scenario: paper-s1, t_end: {t_end}}}
  samples: {samples}
  seed: 5
  vary:
    eta0[0]: {{normal: {{mean: 0, std: 0.2}}}}
"""


# (tune() keywords, the CLI's arguments): a run that is not accepted, once per solver (Ipopt on the bound
# objective, the PSO baseline, robust tuning).
TUNE_CASES = [
    (dict(objective="bound", constraints="audit", max_iter=1),
     ["--objective", "bound", "--constraints", "audit", "--max-iter", "1"]),
    (dict(method="pso", evaluations=60, seed=3, scenario="short.yaml"),
     ["--method", "pso", "--evaluations", "60", "--seed", "3", "--scenario", "short.yaml"]),
    (dict(robust="c.yaml", robust_samples=2, max_iter=1, gradient="forward"),
     ["--robust", "c.yaml", "--robust-samples", "2", "--max-iter", "1", "--gradient", "forward"]),
    (dict(scenario="short.yaml", gradient="exact", hessian="differences", fix="K1,K2,K3,K4", max_iter=1),
     ["--scenario", "short.yaml", "--gradient", "exact", "--hessian", "differences", "--fix", "K1,K2,K3,K4",
      "--max-iter", "1"]),
]


@pytest.mark.parametrize("keywords,cli_args", TUNE_CASES, ids=["ipopt", "pso", "robust", "differences"])
def test_tune_not_accepted_equals_the_cli(tmp_path, monkeypatch, keywords, cli_args):
    """tune() resolves and runs what `uuvsmc tune` does: the same outcome, the same report on stdout (but the wall
    time) and the gains the CLI writes with --write-best, bit for bit."""
    (tmp_path / "short.yaml").write_text(SHORT_S1)
    (tmp_path / "c.yaml").write_text(small_campaign("rob-small", 2, 4))
    p = run_cli("tune", *cli_args, "--write-best", "--quiet", "--out", "g.yaml", check=False, cwd=tmp_path)
    assert p.returncode == 1, p.stderr
    monkeypatch.chdir(tmp_path)
    r = uuvsmc.tune(**keywords)
    assert r.outcome == "stopped" and not r.accepted
    assert r.failed and all(not c.startswith("verify") for c in r.failed)
    assert "outcome: stopped (" in r.report and "returned gains (not accepted" in r.report
    wall = re.compile(r"wall [0-9.]+ s")
    assert wall.sub("wall T s", r.report) == wall.sub("wall T s", p.stdout)
    assert r.gains.to_yaml() == uuvsmc.Gains.from_yaml(str(tmp_path / "g.yaml")).to_yaml()


def test_campaign_equals_the_cli(tmp_path):
    text = small_campaign("py-small", 1, 3)
    f = tmp_path / "c.yaml"
    f.write_text(text)
    run_cli("campaign", str(f), "--out", str(tmp_path / "cli"))
    r = uuvsmc.campaign(str(f), out=str(tmp_path / "py"), threads=2)
    assert r.total == 3 and r.ran == 3 and r.resumed == 0
    assert (tmp_path / "py" / "results.csv").read_text() == (tmp_path / "cli" / "results.csv").read_text()
    # summary.json names the out directory in its replay commands; everything else is equal.
    cli_summary = json.dumps(load_json(tmp_path / "cli" / "summary.json")).replace(str(tmp_path / "cli"), "OUT")
    assert json.dumps(r.summary).replace(str(tmp_path / "py"), "OUT") == cli_summary
