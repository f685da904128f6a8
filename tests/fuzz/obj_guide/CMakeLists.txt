spatial_fuzzer(obj_guide SOURCES game/document/guide_import.cpp LIBS fuzz_document)
