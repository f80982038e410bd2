// What every harness shares: quiet OMPL, seeded once, and the bytes as text.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace mamp::fuzz {

inline void quietOmpl() {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(1);
}

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// A file in the source tree (the harnesses run from anywhere).
inline std::string sourcePath(const std::string& relative) {
  return std::string(MAMP_SOURCE_DIR) + "/" + relative;
}

}  // namespace mamp::fuzz
