"""A control law written in Python: the task-space PID of control/pid.hpp, written here from its equations with
the model pieces the module exposes (J, J^-1, dJ/dt, M, f), reproduces the C++ PID's run."""

import numpy as np
import pytest

import uuvsmc


class PythonPid:
    """tau = f(v_r, eta) - M tau_md_hat + M J^-1 (ddeta_d - dJ v_r - Kd de - Kp e - Ki int e), e = eta - eta_d
    (angles wrapped), de = J v_r + v_f_hat - deta_d; the integral advances by dt e after each step."""

    def __init__(self, vehicle, dt, kp, ki, kd):
        self.model = vehicle.model()
        self.m = self.model.mass_matrix()
        self.dt = dt
        self.kp, self.ki, self.kd = (np.asarray(k, dtype=float) for k in (kp, ki, kd))
        self.calls = 0
        self.reset()

    def reset(self):
        self.integral = np.zeros(6)

    def __call__(self, t, eta, v_r, eta_d, deta_d, ddeta_d, estimate):
        self.calls += 1
        v_f_hat, tau_md_hat = estimate[0], estimate[1]
        j, j_inv, j_dot = uuvsmc.kinematics(eta, v_r)
        e = uuvsmc.pose_error(eta, eta_d)
        e_dot = j @ v_r + v_f_hat - deta_d
        a = ddeta_d - j_dot @ v_r - self.kd * e_dot - self.kp * e - self.ki * self.integral
        tau = self.model.f(v_r, eta) - self.m @ tau_md_hat + self.m @ (j_inv @ a)
        self.integral = self.integral + self.dt * e
        return tau


# The PID gains of control/gains.hpp (the defaults of `uuvsmc show gains --controller pid`).
KP = [1.4, 1.4, 1.4, 6.0, 6.0, 6.0]
KI = [0.2, 0.2, 0.2, 2.0, 2.0, 2.0]
KD = [2.2, 2.2, 2.2, 4.5, 4.5, 4.5]


@pytest.mark.parametrize("observer", ["none", "eshsmo"])
def test_python_pid_reproduces_the_cpp_pid(observer):
    scenario = "paper-s1" if observer == "none" else "paper-s2"
    law = PythonPid(uuvsmc.Vehicle("paper"), 1e-3, KP, KI, KD)
    py = uuvsmc.simulate(scenario, controller=law, observer=observer, t_end=2.0)
    cpp = uuvsmc.simulate(scenario, controller="pid", observer=observer, t_end=2.0)
    assert law.calls == len(cpp) == 2001
    assert py.controller == "python" and cpp.controller == "pid"
    for name in ("eta", "v_r", "tau_command", "tau_applied", "thrust", "v_f_hat", "tau_md_hat"):
        a, b = getattr(py, name), getattr(cpp, name)
        scale = np.max(np.abs(b))  # 0 for the estimates without an observer: then equal exactly
        assert np.max(np.abs(a - b)) <= 1e-12 * scale, name
    # The commands differ at all (the law is not a copy of the C++ result): the same within rounding, not equal.
    assert py.metrics["tracking"]["rmse"] == pytest.approx(cpp.metrics["tracking"]["rmse"], rel=1e-10)


def test_law_with_wrong_output_is_refused():
    with pytest.raises(ValueError, match="6 numbers"):
        uuvsmc.simulate("paper-s1", controller=lambda *a: [0.0] * 5, t_end=0.01)
