#!/usr/bin/env bash
# End-to-end (issue 17): a tool plugin built outside the tree against the
# installed package, loaded by `replay --plugin` and from the plugins folder,
# and used through the menu like a tree tool; a plugin built against other
# headers, a library that is no plugin and a missing file are refused with a
# clear message while the replay goes on.
# Usage: plugin_test.sh SPATIAL_SKETCH BUILD_DIR SOURCE_DIR WORK_DIR
set -u
sketch="$1"; build="$2"; src="$3"; work="$4"
rm -rf "$work"; mkdir -p "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# The tool API, installed as a package (headers, generated headers, CMake config).
cmake --install "$build" --prefix "$work/prefix" --component tool_api >"$work/install.txt" 2>&1 ||
  { echo "FAIL: cmake --install: $(cat "$work/install.txt")"; exit 1; }
[ -f "$work/prefix/lib/cmake/SpatialSketch/SpatialSketchConfig.cmake" ] || fail "no package config installed"
generator=(); command -v ninja >/dev/null && generator=(-G Ninja)
build_example() {  # PREFIX BUILD_DIR
  cmake -S "$src/examples/circle_tool" -B "$2" "${generator[@]}" -DCMAKE_PREFIX_PATH="$1" -DCMAKE_BUILD_TYPE=Release \
    >"$2.log" 2>&1 && cmake --build "$2" >>"$2.log" 2>&1
}
build_example "$work/prefix" "$work/circle" || { echo "FAIL: the example plugin does not build: $(tail -30 "$work/circle.log")"; exit 1; }
plugin="$work/circle/circle_tool.so"
[ -f "$plugin" ] || { echo "FAIL: no $plugin"; exit 1; }

# A second installation whose headers differ (one changed line): a plugin built there must be refused here.
cp -r "$work/prefix" "$work/other"
sed -i 's/#define SPATIAL_PLUGIN_FINGERPRINT "\([0-9a-f]*\)/#define SPATIAL_PLUGIN_FINGERPRINT "0\1/' \
  "$work/other/include/spatial-sketch/spatial/plugin_fingerprint.h"
build_example "$work/other" "$work/circle_other" || fail "the example does not build against the other headers"

# The same headers, another compiler (clang, where it is installed: the fuzzers' compiler): refused too.
clang=$(command -v clang++-14 || command -v clang++ || true)
if [ -n "$clang" ]; then
  cmake -S "$src/examples/circle_tool" -B "$work/circle_clang" "${generator[@]}" -DCMAKE_PREFIX_PATH="$work/prefix" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$clang" >"$work/circle_clang.log" 2>&1 &&
    cmake --build "$work/circle_clang" >>"$work/circle_clang.log" 2>&1 ||
    fail "the example does not build with $clang: $(tail -20 "$work/circle_clang.log")"
fi

# The session: choose CIRCLE in the menu's tool row (after the built-in tools and TAPE), drag out a circle;
# then TAPE: two pins and a double-click.
python3 - "$src/scripts" "$work/session.csv" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
from story import Story, icon
s = Story()
s.hold(0.3)
s.click(icon(10, 0))                                  # CIRCLE: the tool row is full, a row of its own at the end
s.move_to([150, -120, 0])
s.drag(lambda u: [150, -120 + 60 * u, 20 * u], 0.6)   # centre (-120, 0), out to the rim
s.hold(0.3)
s.click(icon(0, 4))                                   # TAPE
s.click([150, 20, -60])
s.click([150, 120, -60], after=0.6)
s.double_click([150, 120, 40])
s.hold(0.5)
s.write(sys.argv[2], "plugin_test: a circle from the plugin, a tape line")
PY

summary_check() {  # OUT_DIR PYTHON_ASSERTS
  python3 - "$1/summary.json" "$2" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
exec(sys.argv[2])
PY
}

# 1. --plugin: loaded, in the menu, used.
out="$work/with_plugin"
if "$sketch" replay "$work/session.csv" --fast --no-plugin-folder --plugin "$plugin" --out "$out" --size 160x90 \
    >"$work/with_plugin.txt" 2>&1; then
  grep -q "plugin circle 1.0 loaded from .*circle_tool.so: pen tools circle" "$work/with_plugin.txt" ||
    fail "no load message: $(cat "$work/with_plugin.txt")"
  summary_check "$out" '
p = s["plugins"]
assert [l["name"] for l in p["loaded"]] == ["circle"], p
assert p["refused"] == [], p
assert "circle" in s["pen_tools"] and "tape" in s["pen_tools"], s["pen_tools"]
assert s["entities"].get("curve") == 2, s["entities"]   # the circle and the tape
assert s["commands_refused"] == [], s["commands_refused"]
' || fail "with --plugin: $(head -c 1500 "$out/summary.json")"
else
  fail "replay with the plugin: $(cat "$work/with_plugin.txt")"
fi

# 2. The plugins folder, with no --plugin.
mkdir -p "$work/plugins"; cp "$plugin" "$work/plugins/"
out="$work/from_folder"
if SPATIAL_SKETCH_PLUGIN_DIR="$work/plugins" "$sketch" replay "$work/session.csv" --fast --out "$out" --size 160x90 \
    >"$work/from_folder.txt" 2>&1; then
  summary_check "$out" '
assert [l["name"] for l in s["plugins"]["loaded"]] == ["circle"], s["plugins"]
assert s["entities"].get("curve") == 2, s["entities"]
' || fail "from the folder: $(head -c 1500 "$out/summary.json")"
else
  fail "replay with the plugins folder: $(cat "$work/from_folder.txt")"
fi

# 3. Refusals: built against other headers, not a plugin, not there. The replay goes on without them.
libm=$(ls /lib/x86_64-linux-gnu/libm.so.6 /usr/lib/x86_64-linux-gnu/libm.so.6 2>/dev/null | head -1)
out="$work/refused"
if "$sketch" replay "$work/session.csv" --fast --no-plugin-folder --plugin "$work/circle_other/circle_tool.so" \
    --plugin "$libm" --plugin "$work/no_such_plugin.so" --out "$out" --size 160x90 >"$work/refused.txt" 2>&1; then
  grep -q "circle_other/circle_tool.so (plugin circle 1.0) refused: it was built against other headers" \
    "$work/refused.txt" || fail "no mismatch message: $(cat "$work/refused.txt")"
  grep -q "libm.so.6: not a Spatial Sketch plugin" "$work/refused.txt" || fail "no 'not a plugin' message: $(cat "$work/refused.txt")"
  grep -q "no_such_plugin.so: cannot be read" "$work/refused.txt" || fail "no 'cannot be read' message: $(cat "$work/refused.txt")"
  summary_check "$out" '
p = s["plugins"]
assert p["loaded"] == [] and len(p["refused"]) == 3, p
assert "circle" not in s["pen_tools"], s["pen_tools"]
assert s["entities"].get("curve") == 1, s["entities"]   # the tape only: no CIRCLE icon to click
' || fail "refused: $(head -c 1500 "$out/summary.json")"
else
  fail "replay with refused plugins did not go on: $(cat "$work/refused.txt")"
fi

# 3b. Built with another compiler against the same headers.
if [ -n "$clang" ] && [ -f "$work/circle_clang/circle_tool.so" ]; then
  out="$work/clang"
  if "$sketch" replay "$work/session.csv" --fast --no-plugin-folder --plugin "$work/circle_clang/circle_tool.so" \
      --out "$out" --size 160x90 >"$work/clang.txt" 2>&1; then
    grep -q "refused: it was built with another compiler or C++ library ABI (clang-" "$work/clang.txt" ||
      fail "no compiler mismatch message: $(cat "$work/clang.txt")"
  else
    fail "replay with a clang-built plugin did not go on: $(cat "$work/clang.txt")"
  fi
fi

# 4. A plugin whose pen tool clashes with one there (loaded twice from two files) is refused and taken back out.
cp "$plugin" "$work/circle_copy.so"
out="$work/clash"
if "$sketch" replay "$work/session.csv" --fast --no-plugin-folder --plugin "$plugin" --plugin "$work/circle_copy.so" \
    --out "$out" --size 160x90 >"$work/clash.txt" 2>&1; then
  summary_check "$out" '
p = s["plugins"]
assert [l["name"] for l in p["loaded"]] == ["circle"] and len(p["refused"]) == 1, p
assert "already there" in p["refused"][0] or "both claim" in p["refused"][0] or "two pen tools" in p["refused"][0], p
assert s["pen_tools"].count("circle") == 1, s["pen_tools"]
assert s["entities"].get("curve") == 2, s["entities"]
' || fail "clash: $(head -c 1500 "$out/summary.json")"
else
  fail "replay with a clashing plugin: $(cat "$work/clash.txt")"
fi

[ "$failures" -eq 0 ] && echo "plugin: ok"
exit "$failures"
