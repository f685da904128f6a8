#!/usr/bin/env bash
# End-to-end checks of `spatial-sketch render`: a document drawn offscreen in
# every stereo layout under the validation layer (PNG sizes checked), in a
# window under Xvfb, and clear errors for bad input.
# Usage: render_cli_test.sh SPATIAL_SKETCH DATA_DIR WORK_DIR
set -u
sketch="$1"; data="$2"; work="$3"
rm -rf "$work"; mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
doc="$work/car.ssk"
"$sketch" edit "$doc" --commands "$data/session.json" >/dev/null 2>&1 || fail "could not build the test document"

png_size() { python3 -c 'import struct,sys; d=open(sys.argv[1],"rb").read(24); print("%dx%d" % struct.unpack(">II", d[16:24]))' "$1"; }
for mode in quad-buffer side-by-side side-by-side-half top-bottom top-bottom-half anaglyph mono; do
  out="$work/$mode.png"
  if ! "$sketch" render "$doc" --out "$out" --stereo "$mode" --size 320x240 --screen 600x450 --head 600,50,50 \
      --validation >"$work/$mode.txt" 2>&1; then
    fail "render $mode: $(cat "$work/$mode.txt")"
    continue
  fi
  [ "$(png_size "$out")" = "320x240" ] || fail "$mode: image is $(png_size "$out"), not 320x240"
  grep -q "wrote .*$mode.png (320x240, $mode, 3 objects)" "$work/$mode.txt" || fail "$mode summary: $(cat "$work/$mode.txt")"
done
# Something was drawn: the image is not one flat colour (more than a few distinct bytes).
python3 - "$work/mono.png" <<'PY' || fail "the mono image looks empty"
import sys, zlib
data = open(sys.argv[1], "rb").read()
# PNG IDAT chunks -> raw scanlines; count distinct pixel values crudely.
pos, idat = 8, b""
while pos < len(data):
    n = int.from_bytes(data[pos:pos+4], "big"); kind = data[pos+4:pos+8]
    if kind == b"IDAT": idat += data[pos+8:pos+8+n]
    pos += 12 + n
raw = zlib.decompress(idat)
sys.exit(0 if len(set(raw)) > 20 else 1)
PY
"$sketch" render "$doc" --out "$work/zebra.png" --stereo mono --size 160x120 --zebra --validation >/dev/null 2>&1 \
  || fail "zebra render"

# In a window under Xvfb: a few frames, then it quits by itself.
if command -v xvfb-run >/dev/null; then
  xvfb-run -a -s "-screen 0 800x600x24" "$sketch" render "$doc" --window --frames 5 --size 320x240 --stereo quad-buffer \
    --validation >"$work/window.txt" 2>&1 || fail "window: $(cat "$work/window.txt")"
  grep -q "showed 5 frames of 3 objects" "$work/window.txt" || fail "window summary: $(cat "$work/window.txt")"
fi

# Bad input: a clear message and the usage exit code (2) or the failure code (1).
"$sketch" render "$doc" --out "$work/x.png" --stereo 3d >"$work/bad.txt" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "unknown stereo output '3d'" "$work/bad.txt" || fail "bad --stereo: $code $(cat "$work/bad.txt")"
"$sketch" render "$doc" --out "$work/x.png" --size huge >"$work/bad.txt" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "size 'huge'" "$work/bad.txt" || fail "bad --size: $code $(cat "$work/bad.txt")"
"$sketch" render "$doc" --out "$work/x.png" --head -5,0,0 >"$work/bad.txt" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "in front of the screen" "$work/bad.txt" || fail "bad --head: $code $(cat "$work/bad.txt")"
"$sketch" render "$doc" --out "$work/x.png" --head nan,0,0 >"$work/bad.txt" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "in front of the screen" "$work/bad.txt" || fail "--head nan: $code $(cat "$work/bad.txt")"
"$sketch" render "$doc" --out "$work/x.png" --ipd nan >"$work/bad.txt" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "40..90 mm" "$work/bad.txt" || fail "--ipd nan: $code $(cat "$work/bad.txt")"
# Issue 19.3: a PNG may not replace the document or its journal.
cp "$doc" "$work/before.ssk"
for out in "$doc" "$doc.journal"; do
  "$sketch" render "$doc" --out "$out" --size 64x48 >"$work/bad.txt" 2>&1; code=$?
  [ "$code" -eq 2 ] && grep -q "choose another output file" "$work/bad.txt" || fail "render over $out: $code $(cat "$work/bad.txt")"
done
cmp -s "$doc" "$work/before.ssk" || fail "render replaced the document"
"$sketch" render "$work/missing.ssk" --out "$work/x.png" >"$work/bad.txt" 2>&1; code=$?
[ "$code" -eq 1 ] && grep -q "missing.ssk" "$work/bad.txt" || fail "missing document: $code $(cat "$work/bad.txt")"
"$sketch" render "$doc" >"$work/bad.txt" 2>&1; code=$?
[ "$code" -eq 2 ] && grep -q "\-\-out" "$work/bad.txt" || fail "no --out: $code $(cat "$work/bad.txt")"

if [ "$failures" -ne 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "render cli: all checks passed"
