#!/usr/bin/env bash
# Runs the controller fuzzer (libFuzzer + ASan + UBSan, built by the asan preset) for a bounded
# time on the corpus in tests/fuzz/corpus (new inputs it finds go to a scratch folder).
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-30}
[ -x build/asan/tests/controller_fuzzer ] || { cmake --preset asan > /dev/null && cmake --build --preset asan; }
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
build/asan/tests/controller_fuzzer -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 "$scratch" tests/fuzz/corpus
echo "fuzz: 1 passed, 0 failed"
