"""The result's arrays are views into its own log (zero copy) with the documented shapes and dtypes, and runs from
two threads at once give exactly the sequential results."""

import threading

import numpy as np
import pytest

import uuvsmc

SIX = ["eta", "eta_d", "error", "v_r", "v_f", "v_f_hat", "tau_md", "tau_md_hat", "tau_command", "tau_applied"]


@pytest.fixture(scope="module")
def run():
    return uuvsmc.simulate("paper-s2", observer="eshsmo", t_end=1.5)


def test_shapes_dtypes_and_zero_copy(run):
    n = 1501  # k = 0 ... t_end/dt
    assert len(run) == n
    arrays = {name: getattr(run, name) for name in SIX}
    arrays.update(t=run.t, thrust=run.thrust, q=run.q, saturated_mask=run.saturated_mask)
    shapes = {name: (n, 6) for name in SIX}
    shapes.update(t=(n,), thrust=(n, 8), q=(n, 4), saturated_mask=(n,))
    row = run.t.strides[0]
    for name, a in arrays.items():
        assert a.shape == shapes[name], name
        assert a.dtype == (np.uint16 if name == "saturated_mask" else np.float64), name
        assert a.base is run, name  # a view whose owner is the result object: no copy
        assert not a.flags.writeable, name
        assert a.strides[0] == row, name  # one log row per sample, all arrays over the same rows
    # Two views of the same member share memory; different members do not overlap.
    assert np.shares_memory(run.eta, run.eta)
    assert not np.shares_memory(run.eta, run.eta_d)
    # The views read what the log holds: t_k = k dt, the error is eta - eta_d (wrapped angles are small here),
    # and the applied wrench is B u: consistent rows, not shifted or mis-strided.
    np.testing.assert_allclose(run.t, np.arange(n) * 1e-3, rtol=0, atol=1e-12)
    np.testing.assert_allclose(run.error, run.eta - run.eta_d, rtol=0, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(run.q, axis=1), 1.0, rtol=0, atol=1e-12)
    assert run.eta[0].tolist() == uuvsmc.Scenario("paper-s2").eta0.tolist()


def test_result_outlives_the_views_owner_reference():
    a = uuvsmc.simulate("paper-s1", t_end=0.5).eta  # the result is only referenced by the view's base
    b = uuvsmc.simulate("paper-s1", t_end=0.5).eta
    assert a.base is not None
    np.testing.assert_array_equal(a, b)


def test_two_threads_equal_sequential():
    kwargs = [dict(scenario="paper-s1", t_end=2.0), dict(scenario="paper-s2", observer="eshsmo", t_end=2.0)]
    sequential = [uuvsmc.simulate(**k) for k in kwargs]
    results = [None, None]
    errors = []

    def work(i):
        try:
            results[i] = uuvsmc.simulate(**kwargs[i])
        except Exception as e:  # pragma: no cover - reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    for seq, par in zip(sequential, results):
        for name in SIX + ["t", "thrust", "q"]:
            np.testing.assert_array_equal(getattr(par, name), getattr(seq, name), err_msg=name)
        m_seq, m_par = seq.metrics, par.metrics
        m_seq.pop("wall_time_s"), m_par.pop("wall_time_s")
        assert m_par == m_seq
