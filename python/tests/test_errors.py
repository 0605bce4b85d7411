"""Bad input raises ValueError with the CLI's one-line message; a numerical failure raises SimulationError with
the time and state. Each case runs in a fresh interpreter, so a crash (not an exception) fails the test."""

import json
import os
import subprocess
import textwrap

import pytest

from conftest import PYTHON, python_env, run_cli

# (simulate() call, the equivalent CLI arguments)
CASES = [
    ("uuvsmc.simulate('paper-s1', t_end=-1)", ["simulate", "paper-s1", "--t-end", "-1"]),
    ("uuvsmc.simulate('paper-s1', rtol=0.5)", ["simulate", "paper-s1", "--rtol", "0.5"]),
    ("uuvsmc.simulate('paper-s1', controller='lqr')", ["simulate", "paper-s1", "--controller", "lqr"]),
    ("uuvsmc.simulate('paper-s1', observer='kalman')", ["simulate", "paper-s1", "--observer", "kalman"]),
    ("uuvsmc.simulate('paper-s1', integrator='euler')", ["simulate", "paper-s1", "--integrator", "euler"]),
    ("uuvsmc.simulate('paper-s1', attitude='rodrigues')", ["simulate", "paper-s1", "--attitude", "rodrigues"]),
    ("uuvsmc.simulate('paper-s1', dt=0.3)", ["simulate", "paper-s1", "--dt", "0.3"]),
    ("uuvsmc.simulate('paper-s1', seed=-3)", ["simulate", "paper-s1", "--seed", "-3"]),
    ("uuvsmc.simulate('no-such-scenario')", ["simulate", "no-such-scenario"]),
    ("uuvsmc.simulate('missing.yaml')", ["simulate", "missing.yaml"]),
    ("uuvsmc.simulate('paper-s1', vehicle='submarine')", ["simulate", "paper-s1", "--vehicle", "submarine"]),
    ("uuvsmc.simulate('paper-s1', gains='missing.yaml')", ["simulate", "paper-s1", "--gains", "missing.yaml"]),
    # A float goes to the CLI's parser as repr() writes it: the message quotes that text.
    ("uuvsmc.simulate('paper-s1', t_end=1e9)", ["simulate", "paper-s1", "--t-end", "1000000000.0"]),
    ("uuvsmc.verify(mode='proof')", ["verify", "--mode", "proof"]),
    ("uuvsmc.verify(scenario='nowhere')", ["verify", "--scenario", "nowhere"]),
    # tune(): every option resolved by the CLI's code (cli::ResolveTuneOptions, cli::RunTuneVariant).
    ("uuvsmc.tune(gradient='adjoint')", ["tune", "--gradient", "adjoint"]),
    ("uuvsmc.tune(smoothing=2.0)", ["tune", "--smoothing", "2.0"]),
    ("uuvsmc.tune(smooth_tv=-1)", ["tune", "--smooth-tv", "-1"]),
    ("uuvsmc.tune(max_time=0)", ["tune", "--max-time", "0"]),
    ("uuvsmc.tune(method='cmaes')", ["tune", "--method", "cmaes"]),
    ("uuvsmc.tune(evaluations=100)", ["tune", "--evaluations", "100"]),
    ("uuvsmc.tune(method='pso', evaluations=10)", ["tune", "--method", "pso", "--evaluations", "10"]),
    ("uuvsmc.tune(method='pso', smoothing=0.01)", ["tune", "--method", "pso", "--smoothing", "0.01"]),
    ("uuvsmc.tune(risk='cvar:2')", ["tune", "--risk", "cvar:2"]),
    ("uuvsmc.tune(robust='missing.yaml')", ["tune", "--robust", "missing.yaml"]),
    ("uuvsmc.tune(fix='C,K9')", ["tune", "--fix", "C,K9"]),
    ("uuvsmc.tune(hessian='newton')", ["tune", "--hessian", "newton"]),
    ("uuvsmc.tune(hessian='differences')", ["tune", "--hessian", "differences"]),
]


def run_python(code, cwd):
    script = "import json, uuvsmc\n" + textwrap.dedent(code)
    return subprocess.run([PYTHON, "-c", script], capture_output=True, text=True, timeout=120, cwd=cwd,
                          env=python_env())


@pytest.fixture(scope="module")
def python_messages(tmp_path_factory):
    """Every call of CASES in one fresh interpreter (a crash of any fails every case): per call, the exception's
    type name, whether it is a uuvsmc.InputError, its message and field, or None when nothing was raised."""
    lines = ["out = []"]
    for call, _ in CASES:
        lines += ["try:", f"    {call}", "    out.append(None)", "except ValueError as e:",
                  "    out.append([type(e).__name__, isinstance(e, uuvsmc.InputError), str(e), e.field])"]
    lines.append("print(json.dumps(out))")
    q = run_python("\n".join(lines), tmp_path_factory.mktemp("errors"))
    assert q.returncode == 0, q.stderr  # a crash of the interpreter fails here
    return json.loads(q.stdout)


@pytest.mark.parametrize("index", range(len(CASES)), ids=[c for c, _ in CASES])
def test_value_error_carries_the_cli_message(tmp_path, python_messages, index):
    call, cli_args = CASES[index]
    p = run_cli(*cli_args, check=False, cwd=tmp_path)
    assert p.returncode == 2, p.stderr
    cli_line = p.stderr.strip()
    assert cli_line.startswith("uuvsmc: ") and "\n" not in cli_line
    assert python_messages[index] is not None, call
    name, is_input_error, message, field = python_messages[index]
    assert is_input_error and name == "InputError"
    assert "uuvsmc: " + message == cli_line
    assert message.startswith(field + " = ")


def test_dict_and_type_errors(tmp_path):
    code = """
    out = []
    for f in (lambda: uuvsmc.Gains({"controller": {"type": "fstsmc", "m": 1.5}}),
              lambda: uuvsmc.Scenario({"name": "s", "reference": {"kind": "spiral"}}),
              lambda: uuvsmc.Vehicle({"mass": -1})):
        try:
            f()
            out.append(None)
        except ValueError as e:
            out.append(e.field)
    try:
        uuvsmc.simulate(3.0)
    except TypeError:
        out.append("TypeError")
    try:
        uuvsmc.simulate('paper-s1', t_end=1, not_an_option=2)
    except TypeError:
        out.append("TypeError")
    print(json.dumps(out))
    """
    q = run_python(code, tmp_path)
    assert q.returncode == 0, q.stderr
    fields = json.loads(q.stdout)
    assert fields[0] == "controller.m" and fields[1] == "reference.kind" and fields[2] is not None
    assert fields[2].startswith("vehicle")
    assert fields[3:] == ["TypeError", "TypeError"]


def test_simulation_error_has_time_and_state(tmp_path):
    # A law that returns NaN stops the run at the first sample (non_finite), as the loop reports it.
    code = """
    import math
    try:
        uuvsmc.simulate('paper-s1', controller=lambda *a: [math.nan] * 6, t_end=1)
    except uuvsmc.SimulationError as e:
        print(json.dumps([isinstance(e, RuntimeError), e.code, e.time, list(e.state.shape), str(e)]))
    """
    q = run_python(code, tmp_path)
    assert q.returncode == 0, q.stderr
    is_runtime, code_word, t, shape, message = json.loads(q.stdout)
    assert is_runtime and code_word == "non_finite" and t == 0.0 and shape == [12]
    assert message.startswith("run failed (non_finite) at t = 0 s: ")  # the CLI's line, without "uuvsmc: "
    assert message.endswith("; state = [-5, 8, 0.5, -0.0349066, 0.0349066, 0.0349066, 0, 0, 0, 0, 0, 0]")


def test_exception_in_the_law_propagates(tmp_path):
    code = """
    def law(*a):
        raise KeyError("from the law")
    try:
        uuvsmc.simulate('paper-s1', controller=law, t_end=1)
    except KeyError as e:
        print(json.dumps(str(e)))
    """
    q = run_python(code, tmp_path)
    assert q.returncode == 0, q.stderr
    assert json.loads(q.stdout) == "'from the law'"
