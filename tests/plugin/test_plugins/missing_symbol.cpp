// A shared library with code but no manifest hook.
extern "C" __attribute__((visibility("default"))) int vertisim_not_the_manifest() {
  return 42;
}
