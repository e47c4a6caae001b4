// LeakSanitizer (CI runs the unit tests with detect_leaks=1): OSMesa itself leaks ~0.5 KB per
// process (its framebuffer list is never freed; a plain OSMesaCreateContext/OSMesaDestroyContext
// program shows the same report). Suppress leaks whose allocation stack is inside libOSMesa only;
// our own code stays checked. LSan reads this hook at start-up; without a sanitizer it is unused.
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
