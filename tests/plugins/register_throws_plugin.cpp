// A test plugin whose registration throws.
#include <stdexcept>

#include <mamp/plugin.h>

MAMP_PLUGIN(registry) {
  (void)registry;
  throw std::runtime_error("deliberate failure while registering");
}
