#!/usr/bin/env bash
# Build the benchmarks in Release (in build-bench), run them with repetitions, and write
# benchmarks/results/report.json and benchmarks/results/report.md (machine, compiler, flags, medians, targets).
#
#   bash scripts/bench.sh
#   REPETITIONS=20 RUN_REPETITIONS=5 bash scripts/bench.sh
#
# Environment: BUILD_DIR (build-bench), JOBS (nproc), REPETITIONS (10, the micro-benchmarks), RUN_REPETITIONS (5,
# the whole runs), MIN_TIME (0.2 s per repetition of a micro-benchmark), FILTER (a --benchmark_filter regex for
# both programs, default all). Needs python3 (standard library only) for the report. Nothing here is a test: the
# script fails only if a build, a program or the report fails, never on a time.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build-bench}
jobs=${JOBS:-$(nproc)}
reps=${REPETITIONS:-10}
run_reps=${RUN_REPETITIONS:-5}
min_time=${MIN_TIME:-0.2}
filter=${FILTER:-.}
results=$root/benchmarks/results

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DUUVSMC_BUILD_BENCHMARKS=ON \
      -DUUVSMC_BUILD_TESTS=OFF -DUUVSMC_BUILD_VERIFICATION=OFF -DUUVSMC_BUILD_PROOFS=OFF
cmake --build "$build_dir" --target uuvsmc_bench_step uuvsmc_bench_runs -j "$jobs"

mkdir -p "$results"
raw_step=$build_dir/benchmarks/raw_step.json
raw_runs=$build_dir/benchmarks/raw_runs.json

# Micro-benchmarks: repetitions interleaved at random, so that BM_ControlStep, BM_ControlStepNaive and
# BM_TranscendentalFloor see the same machine load and their ratios are side by side.
echo "bench: control step and pieces (${reps} repetitions)"
"$build_dir/benchmarks/uuvsmc_bench_step" --benchmark_filter="$filter" --benchmark_repetitions="$reps" \
  --benchmark_min_time="$min_time" --benchmark_enable_random_interleaving=true \
  --benchmark_report_aggregates_only=true --benchmark_counters_tabular=true \
  --benchmark_out="$raw_step" --benchmark_out_format=json

echo "bench: whole runs (${run_reps} repetitions)"
"$build_dir/benchmarks/uuvsmc_bench_runs" --benchmark_filter="$filter" --benchmark_repetitions="$run_reps" \
  --benchmark_min_time=0 --benchmark_report_aggregates_only=true --benchmark_counters_tabular=true \
  --benchmark_out="$raw_runs" --benchmark_out_format=json

python3 "$root/benchmarks/report.py" --json "$results/report.json" --md "$results/report.md" \
  --repetitions "step ${reps} x ${min_time} s, runs ${run_reps} x 1 iteration" "$raw_step" "$raw_runs"
echo "bench: wrote $results/report.json and $results/report.md"
