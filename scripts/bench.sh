#!/usr/bin/env bash
# Builds Release and runs the Google Benchmark programs in tests/bench (not part
# of ctest). Results go to stdout and, as JSON, to out/bench/<name>.json.
# Usage: scripts/bench.sh [benchmark-name ...]   (default: all)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

install_missing_packages
configure_and_build
mkdir -p "$ROOT/out/bench"
names=("$@")
if [ "${#names[@]}" -eq 0 ]; then
  for b in "$BUILD_DIR"/bench/bench_*; do names+=("$(basename "$b")"); done
fi
for name in "${names[@]}"; do
  step "running $name"
  "$BUILD_DIR/bench/$name" --benchmark_out="$ROOT/out/bench/$name.json" --benchmark_out_format=json
done
