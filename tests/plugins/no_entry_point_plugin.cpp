// A shared library that is not a mamp plugin: it lacks the entry points MAMP_PLUGIN defines.
extern "C" __attribute__((visibility("default"))) int not_a_mamp_plugin() {
  return 0;
}
