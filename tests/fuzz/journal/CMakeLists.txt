spatial_fuzzer(journal LIBS fuzz_document)
