// A large array of bytes that starts at zero without being written: calloc hands back fresh
// pages the system zeroes when they are first touched, so a search that visits a small part of
// a million-cell grid pays only for the pages it visits.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>

namespace mamp::planners {

class ZeroedBytes {
 public:
  ZeroedBytes() = default;
  explicit ZeroedBytes(std::size_t count)
      : bytes_(static_cast<std::uint8_t*>(std::calloc(count ? count : 1, 1))), size_(count) {
    if (!bytes_) throw std::bad_alloc();
  }
  std::uint8_t& operator[](std::size_t i) { return bytes_.get()[i]; }
  std::uint8_t operator[](std::size_t i) const { return bytes_.get()[i]; }
  std::size_t size() const { return size_; }

 private:
  struct Free {
    void operator()(std::uint8_t* p) const { std::free(p); }
  };
  std::unique_ptr<std::uint8_t, Free> bytes_;
  std::size_t size_ = 0;
};

}  // namespace mamp::planners
