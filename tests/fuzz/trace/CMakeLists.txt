spatial_fuzzer(trace SOURCES engine/input/trace.cpp engine/input/trace_replay.cpp engine/input/sample_guard.cpp)
