# libFuzzer targets and their ctest replay runner (filled in by the I/O work).
