"""simulate() gives the CLI's numbers: metrics.json bit for bit, trajectory.csv to the last row."""

import csv
import io
import json
import math
import os

import numpy as np
import pytest

import uuvsmc
from conftest import SOURCE_DIR, load_json, run_cli, without_wall_time

# (scenario, CLI options, simulate() keywords): short horizons, each a different path through the experiment.
CASES = [
    ("paper-s1", ["--t-end", "4"], dict(t_end=4)),  # FSTSMC, no observer, CVODE (Table 2's setting)
    ("paper-s2", ["--t-end", "3", "--observer", "eshsmo"], dict(t_end=3, observer="eshsmo")),
    ("paper-s1", ["--t-end", "2", "--controller", "pid", "--integrator", "rk4", "--dt", "0.002"],
     dict(t_end=2, controller="pid", integrator="rk4", dt=0.002)),
    ("paper-s1-noise", ["--t-end", "2", "--seed", "7", "--attitude", "quaternion"],
     dict(t_end=2, seed=7, attitude="quaternion")),
]


def cli_run(tmp_path, scenario, options):
    out = tmp_path / "out"
    run_cli("simulate", scenario, *options, "--out", str(out))
    return load_json(out / "metrics.json"), (out / "trajectory.csv").read_text()


@pytest.mark.parametrize("scenario,cli_options,kwargs", CASES)
def test_metrics_and_trajectory_equal_the_cli(tmp_path, scenario, cli_options, kwargs):
    metrics, trajectory = cli_run(tmp_path, scenario, cli_options)
    r = uuvsmc.simulate(scenario, **kwargs)
    # Every number of metrics.json, bit for bit (the JSON texts parse to the same doubles), wall time aside.
    assert without_wall_time(r.metrics) == without_wall_time(metrics)
    # trajectory.csv holds every 10th sample at 10 significant digits, angles in degrees: the CLI's rows are the
    # arrays' rows k = 0, 10, 20, ... printed the same way, to the last row.
    rows = list(csv.reader(io.StringIO(trajectory)))
    header, rows = rows[0], rows[1:]
    n = len(r)
    assert len(rows) == (n - 1) // 10 + 1
    assert float(rows[-1][0]) == pytest.approx(r.t[-1], abs=0, rel=1e-9)
    col = {name: i for i, name in enumerate(header)}
    deg = lambda a: a * 180.0 / math.pi  # core/math.hpp RadToDeg, the same two operations
    dof = ["x", "y", "z", "phi_deg", "theta_deg", "psi_deg"]
    vel = ["u", "v", "w", "p_deg_s", "q_deg_s", "r_deg_s"]
    checks = [("t", r.t[:, None], ["t"], False)]
    checks += [("eta", r.eta, dof, True), ("eta_d", r.eta_d, [d + "_d" for d in dof], True),
               ("error", r.error, ["e_" + d for d in dof], True), ("v_r", r.v_r, vel, True)]
    rate = ["", "", "", "_deg_s", "_deg_s", "_deg_s"]
    accel = ["", "", "", "_deg_s2", "_deg_s2", "_deg_s2"]
    checks += [("v_f", r.v_f, [f"v_f_{i + 1}{rate[i]}" for i in range(6)], True),
               ("v_f_hat", r.v_f_hat, [f"v_f_hat_{i + 1}{rate[i]}" for i in range(6)], True),
               ("tau_md", r.tau_md, [f"tau_md_{i + 1}{accel[i]}" for i in range(6)], True),
               ("tau_md_hat", r.tau_md_hat, [f"tau_md_hat_{i + 1}{accel[i]}" for i in range(6)], True)]
    wrench = ["X", "Y", "Z", "K", "M", "N"]
    checks += [("tau_command", r.tau_command, ["tau_cmd_" + w for w in wrench], False),
               ("tau_applied", r.tau_applied, ["tau_" + w for w in wrench], False),
               ("thrust", r.thrust, [f"u{i + 1}" for i in range(r.thrust.shape[1])], False)]
    if kwargs.get("attitude") == "quaternion":
        checks.append(("q", r.q, ["q_w", "q_x", "q_y", "q_z"], False))
    for name, array, columns, angles in checks:
        for j, c in enumerate(columns):
            assert c in col, (name, c)
            values = array[::10, j]
            if angles and j >= 3:
                values = deg(values)
            expected = [row[col[c]] for row in rows]
            got = ["%.10g" % v for v in values]
            assert got == expected, (name, c)
    assert [int(row[col["saturated_mask"]]) for row in rows] == list(r.saturated_mask[::10])
    # And the formatter itself: the same file, byte for byte.
    assert r.trajectory_csv(10) == trajectory


def test_objects_from_files_and_dicts_equal_the_cli(tmp_path):
    """A Scenario from a dict and Gains from a dict run the experiment the CLI runs from the same YAML files (JSON is
    YAML: the dicts are written as the files)."""
    gains = {"controller": {"type": "fstsmc", "m": 3.5, "C": [1, 1, 1, 1, 1, 1.5], "K1": [0.5] * 6,
                            "K2": [0.01, 0.01, 0.01, 100, 100, 100], "K3": [0.001] * 6, "K4": [0.001] * 6}}
    scenario = {"name": "py-line", "reference": {"kind": "line", "start": [0, 0, 0, 0, 0, 0],
                                                  "end": [5, 2, 1, 0, 0, 30], "speed": 0.5},
                "t_end": 3, "dt": 0.001}
    (tmp_path / "gains.yaml").write_text(json.dumps(gains))
    (tmp_path / "scenario.yaml").write_text(json.dumps(scenario))
    metrics, trajectory = cli_run(tmp_path, str(tmp_path / "scenario.yaml"),
                                  ["--gains", str(tmp_path / "gains.yaml")])
    r = uuvsmc.simulate(uuvsmc.Scenario(scenario), gains=uuvsmc.Gains(gains))
    expected = without_wall_time(metrics)
    got = without_wall_time(r.metrics)
    # The gains' YAML and the scenario's name are recorded as given; every number is the CLI's.
    assert got["tracking"] == expected["tracking"]
    assert got["thrust"] == expected["thrust"]
    assert got["experiment"] == expected["experiment"]
    assert r.trajectory_csv(10) == trajectory
    # And from the file paths themselves: everything, settings included, equal.
    r2 = uuvsmc.simulate(str(tmp_path / "scenario.yaml"), gains=str(tmp_path / "gains.yaml"))
    assert without_wall_time(r2.metrics) == expected


def test_to_yaml_round_trips():
    s = uuvsmc.Scenario("paper-s1")
    assert s.to_yaml() == run_cli("show", "scenario", "paper-s1").stdout
    g = uuvsmc.Gains()
    shown = run_cli("show", "gains").stdout
    assert shown.startswith("#")  # its one comment line, then the set as io::GainsToYaml writes it
    assert g.to_yaml() == shown.split("\n", 1)[1]
    assert uuvsmc.Gains.from_yaml_text(g.to_yaml()).to_yaml() == g.to_yaml()
    v = uuvsmc.Vehicle("bluerov2-heavy")
    assert v.to_yaml() == run_cli("show", "vehicle", "bluerov2-heavy").stdout
    assert v.thruster_count == 8 and v.source == "built-in"
    assert uuvsmc.scenarios() == [line.split()[0] for line in run_cli("scenarios").stdout.splitlines()]


def test_numpy_scalars_are_numbers():
    """Options given as numpy scalars reach the CLI's parsers as the same numbers (a float64 as its shortest
    round-trip text, an integer in decimal)."""
    a = uuvsmc.simulate("paper-s1-noise", t_end=np.float64(0.5), dt=np.float64(0.002), seed=np.int64(3))
    b = uuvsmc.simulate("paper-s1-noise", t_end=0.5, dt=0.002, seed=3)
    assert without_wall_time(a.metrics) == without_wall_time(b.metrics)
    with pytest.raises(ValueError, match=r"^--seed = 2\.5: "):
        uuvsmc.simulate("paper-s1", seed=2.5)


def test_without_log_equals_the_cli_without_out():
    """keep_log=False is the CLI's run without --out (online metrics, no log): the same metrics.json numbers, which
    are also those of the full-log run."""
    cli = json.loads(run_cli("simulate", "paper-s2", "--observer", "eshsmo", "--t-end", "2").stdout)
    online = uuvsmc.simulate("paper-s2", observer="eshsmo", t_end=2, keep_log=False)
    full = uuvsmc.simulate("paper-s2", observer="eshsmo", t_end=2)
    assert len(online) == 0 and online.eta.shape == (0, 6) and online.t.shape == (0,)
    assert without_wall_time(online.metrics) == without_wall_time(cli)
    assert without_wall_time(full.metrics) == without_wall_time(cli)


def test_vehicle_objects_equal_the_cli(tmp_path):
    """A Vehicle from a file runs as `--vehicle FILE`; a Vehicle from a dict of the same file's keys (read with
    PyYAML, an independent parser) runs the same numbers."""
    yaml = pytest.importorskip("yaml")
    text = run_cli("show", "vehicle", "bluerov2-heavy").stdout
    path = tmp_path / "rov.yaml"
    path.write_text(text)
    metrics, trajectory = cli_run(tmp_path, "bluerov2-helix", ["--t-end", "2", "--vehicle", str(path)])
    from_file = uuvsmc.simulate("bluerov2-helix", t_end=2, vehicle=uuvsmc.Vehicle(str(path)))
    assert without_wall_time(from_file.metrics) == without_wall_time(metrics)
    from_dict = uuvsmc.simulate("bluerov2-helix", t_end=2, vehicle=uuvsmc.Vehicle(yaml.safe_load(text)))
    assert from_dict.metrics["tracking"] == metrics["tracking"]
    assert from_dict.metrics["thrust"] == metrics["thrust"]
    assert from_dict.trajectory_csv(10) == trajectory
    assert uuvsmc.Vehicle(yaml.safe_load(text)).source == "python dict"


def test_to_pandas_is_the_log():
    pd = pytest.importorskip("pandas")
    r = uuvsmc.simulate("paper-s2", observer="eshsmo", t_end=0.5)
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == len(r)
    np.testing.assert_array_equal(df.index.to_numpy(), r.t)
    np.testing.assert_array_equal(df["eta_psi"].to_numpy(), r.eta[:, 5])
    np.testing.assert_array_equal(df["tau_md_hat_z"].to_numpy(), r.tau_md_hat[:, 2])
    np.testing.assert_array_equal(df["u8"].to_numpy(), r.thrust[:, 7])
    assert list(df.columns[-5:]) == ["saturated_mask", "q_w", "q_x", "q_y", "q_z"]
