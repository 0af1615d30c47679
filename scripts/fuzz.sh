#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzzes every parser for a while (README "Fuzzing"): the libFuzzer fuzzers of preset fuzz
# (clang), one after the other, each for SECONDS (default 3600), growing the build's corpus.
# A crash, leak or hang is left as build/fuzz/fuzz-findings/<Target>/<kind>-<hash>: reproduce it
# with build/fuzz/bin/<Target> FILE, fix it, and keep it as a regression input in
# Testing/Fuzz/regressions/<Target>/ (then the normal test suite replays it).
#
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds=${1:-3600}
shift || true
if [ ! -f build/fuzz/CMakeCache.txt ]; then
  cmake --preset fuzz
fi
cmake --build --preset fuzz
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(FuzzOFF FuzzMeshGate FuzzCurve FuzzLabels FuzzClassifier FuzzGIfTI FuzzFreeSurfer
    FuzzModel FuzzTransform)
fi
status=0
for target in "${targets[@]}"; do
  work=build/fuzz/Testing/Fuzz/corpus/$target
  findings=build/fuzz/fuzz-findings/$target
  mkdir -p "$work" "$findings"
  regressions=()
  if [ -d "Testing/Fuzz/regressions/$target" ]; then
    regressions=("Testing/Fuzz/regressions/$target")
  fi
  echo "== $target: $seconds s"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "build/fuzz/bin/$target" "-max_total_time=$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 "-artifact_prefix=$findings/" "$work" "Testing/Fuzz/corpus/$target" \
    "${regressions[@]}" 2>&1 | grep -E "^#[0-9]+ +DONE|stat::number_of_executed_units|ERROR|SUMMARY|finding" || true
  if [ -n "$(ls -A "$findings")" ]; then
    echo "$target: findings in $findings" >&2
    status=1
  fi
done
exit "$status"
