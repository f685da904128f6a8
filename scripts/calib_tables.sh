#!/usr/bin/env bash
# Reproduces the calibration tables of docs/CALIBRATION.md: simulated data sets
# (seeds 1-3, and seed 4 with a metal object), each fitted and evaluated on its
# held-out points with every method, plus the screen and depth fits.
# Usage: scripts/calib_tables.sh [OUT_DIR]   (default out/calib)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

install_missing_packages
configure_and_build
OUT="${1:-$ROOT/out/calib}"
CALIB="$BUILD_DIR/bin/spatial-calib"
mkdir -p "$OUT"
for run in "1" "2" "3" "4 --metal"; do
  set -- $run
  seed="$1"; shift
  dir="$OUT/seed$seed"
  if [ $# -gt 0 ]; then dir="$dir-metal"; fi
  step "seed $seed $*"
  "$CALIB" simulate --out "$dir" --seed "$seed" "$@" >/dev/null
  "$CALIB" table --eye "$dir/eye.csv" --pen "$dir/pen.csv" "$dir/test.csv"
  "$CALIB" screen "$dir/grid.csv" --out "$dir/screen.json" | head -2
  "$CALIB" depth "$dir/depth.csv" --out "$dir/depth.json" | sed -n '1,4p'
done
