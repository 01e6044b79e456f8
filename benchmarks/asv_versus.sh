#!/usr/bin/env bash
# The asv suite on an older checkout and on this one, each installed in turn on this
# Python (not editable), alternated ROUNDS times with --append-samples, then compared;
# the editable install of this checkout is put back at the end.
#
#     bash benchmarks/asv_versus.sh OLD_CHECKOUT [ROUNDS] > benchmarks/records/history/asv-second-adversarial-pass.txt
set -euo pipefail
cd "$(dirname "$0")/.."
old=$1
rounds=${2:-2}
command -v asv >/dev/null || { echo "asv_versus.sh: run it where planc's test extras are installed (asv)" >&2; exit 2; }
before=$(git -C "$old" rev-parse HEAD)
after=$(git rev-parse HEAD)
asv machine --yes >/dev/null
trap 'python -m pip install -q --no-deps -e . >/dev/null 2>&1' EXIT
for _ in $(seq "$rounds"); do
    python -m pip install -q --no-deps "$old" >/dev/null 2>&1
    asv run --python=same --set-commit-hash "$before" --append-samples >/dev/null 2>&1
    python -m pip install -q --no-deps . >/dev/null 2>&1
    asv run --python=same --set-commit-hash "$after" --append-samples >/dev/null 2>&1
done
echo "made by: bash benchmarks/asv_versus.sh $old $rounds (before ${before:0:7}, after ${after:0:7})"
asv compare --split "$before" "$after"
