#!/usr/bin/env bash
# ctest campaign-long: the example campaign examples/campaigns/s1-robustness.yaml at full size (1000 samples of
# paper-s1, 200 s at 1 kHz, RK4) on 2 threads, and again as two shards merged; the result files (envelope.csv
# included) must be byte-identical, and the summary must count 1000 samples.   usage: long_campaign.sh UUVSMC SOURCE_DIR WORK_DIR
set -euo pipefail
uuvsmc=$1 src=$2 work=$3
campaign=$src/examples/campaigns/s1-robustness.yaml
rm -rf "$work" && mkdir -p "$work" && cd "$work"
"$uuvsmc" campaign "$campaign" --threads 2 --out whole
"$uuvsmc" campaign "$campaign" --shard 0/2 --out part0 > /dev/null
"$uuvsmc" campaign "$campaign" --shard 1/2 --out part1 > /dev/null
"$uuvsmc" campaign merge part0 part1 --out merged > /dev/null
cmp whole/results.sqlite merged/results.sqlite
cmp whole/results.csv merged/results.csv
cmp whole/envelope.csv merged/envelope.csv
grep -q '"samples": 1000' whole/summary.json
sha256sum whole/results.sqlite whole/results.csv whole/envelope.csv
