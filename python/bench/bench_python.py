"""Timings of the Python module (docs/python.md "Performance"; a measurement, not a test).

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_python.py --cli build/uuvsmc [--repeat 5]

1. paper-s1 (FSTSMC, no observer, CVODE, 200 s at 1 kHz): the same run from C++, `uuvsmc simulate paper-s1`
   (the process, and its loop's wall_time_s), and from Python, `uuvsmc.simulate("paper-s1", keep_log=False)` (the
   whole call: experiment built, loop, metrics, metrics.json text) and with the full log kept (the default: the
   call beside the C++ loop's own time with that log). The runs alternate; the minimum of each is reported (the
   machine is shared).
2. The cost of a Python control law per step: paper-s1 for 10 s with a law that plays back the C++ PID's commands
   (the adapter's own cost: GIL, seven arrays, the call, the result read back) and with the task-space PID written
   in numpy, each against the C++ PID over the same trajectory (the same integrator work).
3. Two Python threads simulating at once against one (the GIL is released while C++ runs).
"""

import argparse
import json
import os
import subprocess
import sys
import threading
import time

import numpy as np

import uuvsmc

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests"))
from test_python_controller import KD, KI, KP, PythonPid  # noqa: E402


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", required=True)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()

    # keep_log=False is the CLI's run (online metrics, no log); keep_log=True keeps the full log (137 MB for 200 s),
    # whose cost is the C++ loop's own (wall_time_s is measured by the C++ loop with its FullLog).
    py_online, py_full, py_full_loop, cli_total, cli_loop = [], [], [], [], []
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        r = uuvsmc.simulate("paper-s1", keep_log=False)
        _ = r.metrics
        py_online.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        r = uuvsmc.simulate("paper-s1")
        _ = r.metrics
        py_full.append(time.perf_counter() - t0)
        py_full_loop.append(r.wall_time_s)
        del r
        t0 = time.perf_counter()
        p = subprocess.run([args.cli, "simulate", "paper-s1"], capture_output=True, text=True, check=True)
        cli_total.append(time.perf_counter() - t0)
        cli_loop.append(json.loads(p.stdout)["wall_time_s"])
    print(f"paper-s1 200 s, min of {args.repeat}:")
    print(f"  C++ `uuvsmc simulate paper-s1`: process {min(cli_total):.3f} s, loop {min(cli_loop):.3f} s")
    print(f"  Python simulate(keep_log=False): {min(py_online):.3f} s "
          f"({min(py_online) / min(cli_total):.3f} x the C++ process)")
    print(f"  Python simulate() with the full log: {min(py_full):.3f} s, of which the C++ loop with its log "
          f"{min(py_full_loop):.3f} s ({min(py_full) / min(py_full_loop):.3f} x)")

    steps = 10001
    cpp_runs = [uuvsmc.simulate("paper-s1", controller="pid", t_end=10) for _ in range(3)]
    cpp = min(r.wall_time_s for r in cpp_runs)
    tau = np.array(cpp_runs[0].tau_command)

    def replay(t, *a):  # the C++ PID's commands played back: the same dynamics, only the adapter's cost added
        return tau[int(round(t * 1000.0))]

    print(f"Python control law, paper-s1 10 s ({steps} steps, the C++ PID's trajectory); C++ PID loop {cpp:.3f} s "
          f"({cpp / steps * 1e6:.1f} us/step):")
    for name in ("replayed C++ commands", "numpy PID law"):
        walls = []
        for _ in range(3):
            f = replay if name.startswith("replayed") else PythonPid(uuvsmc.Vehicle("paper"), 1e-3, KP, KI, KD)
            walls.append(uuvsmc.simulate("paper-s1", controller=f, t_end=10).wall_time_s)
        w = min(walls)
        print(f"  {name}: loop {w:.3f} s, {w / steps * 1e6:.1f} us/step, "
              f"{(w - cpp) / steps * 1e6:.1f} us/step more than the C++ PID")
    # 3. Two threads at once (the GIL is released in the C++ loop): wall time of two 50 s runs in two threads
    # against one run alone.
    def one():
        uuvsmc.simulate("paper-s1", t_end=50, keep_log=False)

    single, double = [], []
    for _ in range(3):
        t0 = time.perf_counter()
        one()
        single.append(time.perf_counter() - t0)
        threads = [threading.Thread(target=one) for _ in range(2)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        double.append(time.perf_counter() - t0)
    print(f"two threads: one 50 s run {min(single):.3f} s, two at once {min(double):.3f} s "
          f"({min(double) / min(single):.2f} x one; {os.cpu_count()} CPUs)")


if __name__ == "__main__":
    main()
