#!/usr/bin/env bash
# Run the test suite of a build made by scripts/setup.sh.
#
#   bash scripts/test.sh                  # unit, proofs, verification (short) in ./build
#   LABELS=unit BUILD_DIR=build-asan bash scripts/test.sh
#   UUVSMC_LONG=1 bash scripts/test.sh    # also the long runs (labels verification-long, campaign-long)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
jobs=${JOBS:-$(nproc)}

args=(--test-dir "$build_dir" --output-on-failure -j "$jobs")
if [[ -n "${LABELS:-}" ]]; then
  args+=(-L "$LABELS")
elif [[ "${UUVSMC_LONG:-0}" != "1" ]]; then
  args+=(-LE 'verification-long|campaign-long')
fi
ctest "${args[@]}"
