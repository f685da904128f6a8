#!/usr/bin/env bash
# ThreadSanitizer over the ECS and the frame graph (its worker pool, main-thread
# systems, parallel phases): a build tree of its own with -fsanitize=thread
# (SPATIAL_SANITIZE_THREAD, as `cmake --preset tsan` makes), only these tests
# built, run with TSan stopping at the first report. The tool tests build the
# same way with --tools (the whole game stack: about 25 minutes on 2 cores, so
# not in CI); they run with SPATIAL_WORKER_THREADS=2.
# Usage: tsan_test.sh SOURCE_DIR BUILD_DIR [--tools]
set -u
src="$1"; build="$2"; tools="${3:-}"
generator=(); command -v ninja >/dev/null && generator=(-G Ninja)
targets=(engine_ecs_test engine_frame_test)
[ "$tools" = "--tools" ] && targets+=(game_tool_tape_line_test game_tool_section_cut_test game_tools_sketch_test)
cmake -S "$src" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSPATIAL_SANITIZE_THREAD=ON \
  -DSPATIAL_BUILD_BENCHMARKS=OFF >"$build.configure.log" 2>&1 || { echo "FAIL: configure: $(tail -30 "$build.configure.log")"; exit 1; }
cmake --build "$build" --target "${targets[@]}" >"$build.build.log" 2>&1 || { echo "FAIL: build: $(grep -m5 -A5 error "$build.build.log")"; exit 1; }
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1"
export SPATIAL_WORKER_THREADS=2
failures=0
for t in "${targets[@]}"; do
  # Death tests fork a threaded process, which TSan reports by itself: they run in the normal build.
  if ! "$build/tests/$t" --gtest_filter='-*Death*' >"$build.$t.log" 2>&1; then
    echo "FAIL: $t under ThreadSanitizer:"; grep -m1 -A40 "WARNING: ThreadSanitizer\|FAILED" "$build.$t.log" | head -60
    failures=$((failures + 1))
  fi
done
[ "$failures" -eq 0 ] && echo "tsan: ok (${targets[*]})"
exit "$failures"
