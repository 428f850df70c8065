// Sanitizer options built into every fuzz target, so that a plain
// `fuzz_<target> INPUT` replay needs no LSAN_OPTIONS or ASAN_OPTIONS.
//
// - CLN allocates a few objects at start-up and never frees them (26 bytes
//   on the first number made); it is built without frame pointers, so the
//   report stops at libcln and cannot be told apart by its caller.
// - GiNaC's power::subs allocates the new power with `new` before
//   evaluating it; when the evaluation throws (a parameter value making
//   1/a a pole, tests/fuzz/spec/equilibrium_pole.yaml) the object is lost
//   (72 bytes). The reader turns the exception into error[undefined_value]
//   and the CLI exits, so this is GiNaC's, not ours, and harmless there.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libcln.so\n"
         "leak:GiNaC::power::subs\n";
}

// CLN asks malloc for absurd sizes on values like exp(exp(exp(100))) and
// turns the NULL into an exception the reader reports (error[bad_value]);
// ASan must return NULL there too instead of aborting.
extern "C" const char* __asan_default_options() { return "allocator_may_return_null=1"; }
