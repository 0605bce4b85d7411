#!/usr/bin/env bash
# Idempotent setup: install the Debian packages uuvsmc needs (only those missing; nothing when all are there),
# then configure and build into BUILD_DIR (default: build).
#
#   bash scripts/setup.sh                 # Release build in ./build
#   BUILD_DIR=build-asan UUVSMC_SANITIZE=ON bash scripts/setup.sh   # ASan + UBSan build
#
# Environment: BUILD_DIR, BUILD_TYPE (Release), UUVSMC_SANITIZE (OFF), JOBS (nproc), CI (warnings become errors).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${BUILD_DIR:-$root/build}
build_type=${BUILD_TYPE:-Release}
sanitize=${UUVSMC_SANITIZE:-OFF}
jobs=${JOBS:-$(nproc)}

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev              # Eigen 3.4
  libsundials-dev            # SUNDIALS 6.4 (CVODE, ARKODE)
  coinor-libipopt-dev        # Ipopt
  libpagmo-dev               # pagmo's PSO, the global baseline of `tune --method pso`
  libboost-dev libboost-test-dev   # Boost.Interval (header-only), Boost.Test
  libbenchmark-dev           # Google Benchmark
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libginac-dev               # symbolic proof checks (proofs/)
  libgmp-dev                 # exact rational verdicts of verify (GMP via Boost.Multiprecision)
  libsqlite3-dev             # the campaign store (SQLite)
  librandom123-dev           # counter-based random numbers of campaigns (Random123, header-only)
  libssl-dev                 # SHA-256 of campaign files (OpenSSL's libcrypto)
  libopenmpi-dev openmpi-bin # MPI campaign executor (campaign::RunOnMpi; CMake option UUVSMC_WITH_MPI, AUTO)
  ccache                     # compiler cache: rebuilds of unchanged sources (CI's second build, other clones)
  clang-14 libclang-rt-14-dev  # libFuzzer + sanitizers for the fuzz targets (fuzz/, build-fuzz)
  pybind11-dev python3-dev python3-numpy  # the Python module (python/, docs/python.md; CMake UUVSMC_BUILD_PYTHON)
  python3-pytest python3-nbconvert python3-nbclient python3-ipykernel python3-matplotlib python3-pandas python3-yaml
                             # its tests, the example notebook run headless, its plots, to_pandas(), YAML in tests
  chromium                   # headless browser of the report's tests and of `uuvsmc report --figures`
  firefox-esr                # the report's Firefox test (tests/report/firefox.test.mjs, puppeteer-core over BiDi)
)
# node and npm (tools/report: plotly.js embedded by the build, playwright-core and puppeteer-core for the browser
# tests): Debian's packages unless a node with npm is already there (e.g. a NodeSource install, which conflicts with them).
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup: installing missing Debian packages: ${missing[*]}"
  sudo=""
  if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all Debian packages present"
fi

# The report's browser tooling, pinned by tools/report/package-lock.json: npm ci, skipped when node_modules was
# installed from this very lockfile (a copy of it is kept there).
report_tools="$root/tools/report"
if ! cmp -s "$report_tools/package-lock.json" "$report_tools/node_modules/.uuvsmc-package-lock.json"; then
  echo "setup: npm ci in tools/report (plotly.js partial bundles, playwright-core, puppeteer-core)"
  (cd "$report_tools" && npm ci --ignore-scripts --no-audit --no-fund)
  cp "$report_tools/package-lock.json" "$report_tools/node_modules/.uuvsmc-package-lock.json"
else
  echo "setup: tools/report/node_modules matches its lockfile"
fi

werror=OFF
if [[ "${CI:-}" == "true" ]]; then werror=ON; fi

# ccache keys on paths relative to the checkout, so clones in other folders share its entries.
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="$root"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type" -DUUVSMC_WARNINGS_AS_ERRORS="$werror" \
      -DUUVSMC_SANITIZE="$sanitize" "${launcher[@]}" ${UUVSMC_CMAKE_ARGS:-}
cmake --build "$build_dir" -j "$jobs"
echo "setup: built $build_dir ($build_type, sanitize=$sanitize)"
