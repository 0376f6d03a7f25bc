// Linked into every executable of a sanitizer build (MODSYNTH_SANITIZE): a sanitizer
// report exits 86, so it can never pass for modsynth's own statuses (1: bad input).
extern "C" const char* __asan_default_options() { return "exitcode=86:detect_leaks=1"; }
extern "C" const char* __ubsan_default_options() { return "exitcode=86:halt_on_error=1:print_stacktrace=1"; }
