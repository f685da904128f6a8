spatial_fuzzer(dtrack_datagram SOURCES engine/input/dtrack.cpp engine/input/sample_guard.cpp)
