#!/usr/bin/env bash
# Blesses golden images: copies the images the last golden-test run wrote
# (build/tests/golden_actual/*.png, diff images excluded) into tests/golden/,
# after you have looked at them. Prints what changed; commit the ones you mean.
#   scripts/bless_goldens.sh            # all of them
#   scripts/bless_goldens.sh zebra ...  # only these names
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
src="${SPATIAL_GOLDEN_OUT:-$root/build/tests/golden_actual}"
dst="$root/tests/golden"
if [ ! -d "$src" ]; then
  echo "No rendered images in $src: run the golden tests first (ctest -L golden in build/)." >&2
  exit 1
fi
mkdir -p "$dst"
names=("$@")
if [ "${#names[@]}" -eq 0 ]; then
  for f in "$src"/*.png; do
    case "$f" in *.diff.png) continue ;; esac
    names+=("$(basename "$f" .png)")
  done
fi
for n in "${names[@]}"; do
  if [ ! -f "$src/$n.png" ]; then
    echo "no rendered image $src/$n.png" >&2
    exit 1
  fi
  if [ -f "$dst/$n.png" ] && cmp -s "$src/$n.png" "$dst/$n.png"; then
    continue
  fi
  cp "$src/$n.png" "$dst/$n.png"
  echo "blessed $n"
done
