// A one-line progress bar on stderr, redrawn in place.
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace mamp::bench {

class ProgressBar {
 public:
  ProgressBar(std::size_t total, bool enabled)
      : total_(total), enabled_(enabled), begin_(std::chrono::steady_clock::now()) {}

  void step(const std::string& what) {
    ++done_;
    if (!enabled_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin_).count();
    const int width = 30;
    const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
    std::fprintf(stderr, "\r[%s%s] %zu/%zu runs, %.0f s  %-40.40s",
                 std::string(filled, '=').c_str(), std::string(width - filled, ' ').c_str(), done_,
                 total_, elapsed, what.c_str());
    if (done_ == total_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  std::size_t total_;
  std::size_t done_ = 0;
  bool enabled_;
  std::chrono::steady_clock::time_point begin_;
};

}  // namespace mamp::bench
