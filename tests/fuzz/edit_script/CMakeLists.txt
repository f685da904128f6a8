spatial_fuzzer(edit_script LIBS fuzz_document)
