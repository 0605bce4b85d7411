#!/usr/bin/env python3
"""Merges the Google Benchmark JSON outputs of scripts/bench.sh into benchmarks/results/report.json and report.md:
machine, compiler, flags, the median of every benchmark, and the targets of benchmarks/README.md.

    python3 benchmarks/report.py --json OUT.json --md OUT.md RAW1.json [RAW2.json ...]

Times are compared on the median CPU time of the repetitions (the machine may be shared; CPU time does not count
the time the process waits for a core), with the median real time reported beside it. Standard library only.
"""
import argparse
import json
import os
import platform
import subprocess
import sys

TO_SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def load(paths):
    contexts, rows = [], []
    for p in paths:
        with open(p) as f:
            data = json.load(f)
        contexts.append(data.get("context", {}))
        rows.extend(data.get("benchmarks", []))
    return contexts, rows


def medians(rows):
    """One entry per benchmark: the median aggregate (or the single run when there was one repetition)."""
    out, singles = {}, {}
    for r in rows:
        name = r.get("run_name", r["name"])
        if r.get("error_occurred"):
            out[name] = {"error": r.get("error_message", "error")}
            continue
        if r.get("run_type") == "aggregate":
            entry = out.setdefault(name, {})
            entry.setdefault("aggregates", {})[r["aggregate_name"]] = r
        else:
            singles.setdefault(name, []).append(r)
    result = {}
    for name in list(dict.fromkeys(list(out) + list(singles))):
        entry = out.get(name, {})
        if "error" in entry:
            result[name] = {"error": entry["error"]}
            continue
        aggs = entry.get("aggregates", {})
        base = aggs.get("median") or (singles.get(name) or [None])[0]
        if base is None:
            continue
        unit = base.get("time_unit", "ns")
        scale = TO_SECONDS[unit]
        skip = {"name", "run_name", "run_type", "repetitions", "repetition_index", "threads", "iterations",
                "real_time", "cpu_time", "time_unit", "aggregate_name", "family_index",
                "per_family_instance_index", "aggregate_unit"}
        counters = {k: v for k, v in base.items() if k not in skip and isinstance(v, (int, float))}
        rec = {
            "cpu_time_s": base["cpu_time"] * scale,
            "real_time_s": base["real_time"] * scale,
            "time_unit": unit,
            "repetitions": base.get("repetitions", 1),
            "iterations": (singles.get(name) or [base])[0].get("iterations"),
            "counters": counters,
        }
        cv = aggs.get("cv")
        if cv is not None:
            rec["cpu_time_cv"] = cv["cpu_time"]
        result[name] = rec
    return result


def machine_info(contexts):
    ctx = contexts[0] if contexts else {}
    info = {k: ctx.get(k) for k in ("host_name", "num_cpus", "mhz_per_cpu", "cpu_scaling_enabled", "load_avg",
                                    "library_build_type", "date")}
    info["caches"] = ctx.get("caches")
    model = None
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    info["cpu_model"] = model
    info["kernel"] = platform.release()
    info["load_avg_per_program"] = [c.get("load_avg") for c in contexts]
    return info


def build_info(contexts):
    ctx = contexts[0] if contexts else {}
    keys = ("uuvsmc_version", "uuvsmc_git", "uuvsmc_build_type", "uuvsmc_compiler", "uuvsmc_cxx_flags",
            "uuvsmc_optimised_build", "uuvsmc_dry_run")
    info = {k: ctx.get(k) for k in keys}
    try:
        info["google_benchmark"] = subprocess.run(["dpkg-query", "-W", "-f=${Version}", "libbenchmark-dev"],
                                                  capture_output=True, text=True, check=False).stdout or None
    except OSError:
        info["google_benchmark"] = None
    return info


def targets(m):
    def get(name):
        r = m.get(name)
        return r if r and "error" not in r else None

    def counter(name, key):
        r = get(name)
        return None if r is None else r["counters"].get(key)

    step, naive, floor = get("ControlFixture/BM_ControlStep"), get("ControlFixture/BM_ControlStepNaive"), \
        get("ControlFixture/BM_TranscendentalFloor")
    rk4, cvode = get("BM_Run/paper_s1_rk4"), get("BM_Run/paper_s1_cvode")
    rows = []

    def add(name, value, op, bound, unit, note):
        met = None if value is None else (value >= bound if op == ">=" else value <= bound if op == "<=" else
                                          value < bound if op == "<" else value == bound)
        rows.append({"target": name, "value": value, "op": op, "bound": bound, "unit": unit, "met": met,
                     "note": note})

    add("BM_ControlStepNaive / BM_ControlStep", naive["cpu_time_s"] / step["cpu_time_s"] if naive and step else None,
        ">=", 8.0, "", "median CPU time, same binary and run")
    add("BM_ControlStep / BM_TranscendentalFloor", step["cpu_time_s"] / floor["cpu_time_s"] if step and floor else
        None, "<=", 2.5, "", "median CPU time, same binary and run")
    add("paper-s1 150 s at 1 kHz, RK4", rk4["cpu_time_s"] if rk4 else None, "<", 0.3, "s", "median CPU time")
    add("paper-s1 150 s at 1 kHz, CVODE", cvode["cpu_time_s"] if cvode else None, "<", 0.6, "s", "median CPU time")
    add("CVODE steps per control period (paper-s1)", counter("BM_Run/paper_s1_cvode", "steps_per_period"), "<=", 1.5,
        "", "rtol 1e-8, atol 1e-10 (SimOptions defaults, as in the reproduction)")
    arkode = get("BM_Run/paper_s1_arkode")
    add("paper-s1 150 s at 1 kHz, ARKODE ERKStep (the adaptive SUNDIALS plant that meets the CVODE targets)",
        arkode["cpu_time_s"] if arkode else None, "<", 0.6, "s", "median CPU time")
    add("ARKODE steps per control period (paper-s1)", counter("BM_Run/paper_s1_arkode", "steps_per_period"), "<=",
        1.5, "", "same rtol and atol as CVODE")
    add("heap allocations per control step", counter("ControlFixture/BM_ControlStep", "heap_allocs_per_step"), "==",
        0.0, "", "malloc-family interposition, counted over the timed loop")
    return rows


def order_key(name):
    """Control step first (the targets' benchmarks, then the rest), then the pieces, then the whole runs."""
    first = ["ControlFixture/BM_ControlStep", "ControlFixture/BM_ControlStepNaive",
             "ControlFixture/BM_TranscendentalFloor"]
    if name in first:
        return (0, first.index(name), name)
    if name.startswith("ControlFixture/"):
        return (1, 0, name)
    if name.startswith("BM_Run/"):
        return (3, 0, name)
    return (2, 0, name)


def fmt_time(s):
    if s is None:
        return "n/a"
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("us", 1e-6), ("ns", 1e-9)):
        if s >= scale or unit == "ns":
            return f"{s / scale:.4g} {unit}"
    return f"{s:.3g} s"


def fmt_value(v):
    if v is None:
        return "n/a"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def markdown(report):
    lines = ["# uuvsmc benchmark report", "",
             "Generated by `scripts/bench.sh` (see `benchmarks/README.md`). Medians over the repetitions; CPU time "
             "is what the targets are judged on, real time is shown beside it.", ""]
    b, mach = report["build"], report["machine"]
    lines += ["## Machine and build", "", "| item | value |", "|---|---|"]
    for k, v in (("CPU", mach.get("cpu_model")), ("cores", mach.get("num_cpus")), ("MHz", mach.get("mhz_per_cpu")),
                 ("kernel", mach.get("kernel")), ("load average (per program)", mach.get("load_avg_per_program")),
                 ("host", mach.get("host_name")), ("date", mach.get("date")), ("compiler", b.get("uuvsmc_compiler")),
                 ("flags", b.get("uuvsmc_cxx_flags")), ("build type", b.get("uuvsmc_build_type")),
                 ("git", b.get("uuvsmc_git")), ("Google Benchmark", b.get("google_benchmark")),
                 ("repetitions", report.get("repetitions"))):
        lines.append(f"| {k} | `{v}` |")
    lines += ["", "## Targets", "", "| target | measured | bound | met |", "|---|---|---|---|"]
    for t in report["targets"]:
        v = t["value"]
        shown = fmt_time(v) if t["unit"] == "s" else fmt_value(v)
        bound = fmt_time(t["bound"]) if t["unit"] == "s" else fmt_value(t["bound"])
        met = {True: "yes", False: "**no**", None: "n/a"}[t["met"]]
        lines.append(f"| {t['target']} ({t['note']}) | {shown} | {t['op']} {bound} | {met} |")
    lines += ["", "## Medians", "", "| benchmark | CPU time | real time | CV (CPU) | counters |", "|---|---|---|---|---|"]
    for name, r in sorted(report["medians"].items(), key=lambda kv: order_key(kv[0])):
        if "error" in r:
            lines.append(f"| {name} | error: {r['error']} | | | |")
            continue
        counters = ", ".join(f"{k} = {fmt_value(v)}" for k, v in r["counters"].items())
        cv = r.get("cpu_time_cv")
        cv_text = "" if cv is None else f"{100 * cv:.1f}%"
        lines.append(f"| {name} | {fmt_time(r['cpu_time_s'])} | {fmt_time(r['real_time_s'])} | {cv_text} | "
                     f"{counters} |")
    lines.append("")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", required=True)
    ap.add_argument("--md", required=True)
    ap.add_argument("--repetitions", default=None)
    ap.add_argument("raw", nargs="+")
    args = ap.parse_args()
    contexts, rows = load(args.raw)
    m = medians(rows)
    report = {"machine": machine_info(contexts), "build": build_info(contexts), "repetitions": args.repetitions,
              "medians": m, "targets": targets(m)}
    for path, text in ((args.json, json.dumps(report, indent=2) + "\n"), (args.md, markdown(report))):
        tmp = path + ".tmp"
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    for t in report["targets"]:
        print(f"  {'MET ' if t['met'] else 'MISS' if t['met'] is False else 'n/a '} {t['target']}: "
              f"{fmt_value(t['value'])} {t['op']} {t['bound']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
