// LeakSanitizer suppressions built into every fuzz target, so that a plain
// `fuzz_<target> INPUT` replay needs no LSAN_OPTIONS.
//
// CLN allocates a few objects at start-up and never frees them (26 bytes
// on the first number made); it is built without frame pointers, so the
// report stops at libcln and cannot be told apart by its caller.
extern "C" const char* __lsan_default_suppressions() { return "leak:libcln.so\n"; }
