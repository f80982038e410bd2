// The rasterised C-space's bit planes as rows (internal to the certified search): a row per
// (theta, y), x along its bits, `words` 64-bit words long. Its flood fill and its NF1 both step
// to the nine rows around a row (y +- 1 bounded, theta +- 1 wrapping) and dilate a row by one
// cell in x; this is that geometry, once.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mamp::planners {

struct CSpaceBitRows {
  std::uint32_t ny, nt;
  std::size_t words;

  std::size_t row(std::uint32_t y, std::uint32_t t) const { return std::size_t{t} * ny + y; }

  /// Calls fn(row) for the rows at y - 1 .. y + 1 (inside the grid) and theta - 1 .. theta + 1
  /// (wrapping) of `row`, `row` itself included.
  template <class Fn>
  void forRowsAround(std::size_t row, Fn fn) const {
    const auto y = static_cast<std::uint32_t>(row % ny), t = static_cast<std::uint32_t>(row / ny);
    for (int dt = -1; dt <= 1; ++dt) {
      const std::uint32_t tt = dt < 0 ? (t + nt - 1) % nt : dt > 0 ? (t + 1) % nt : t;
      for (int dy = -1; dy <= 1; ++dy) {
        const std::int64_t yy = std::int64_t{y} + dy;
        if (yy < 0 || yy >= ny) continue;
        fn(this->row(static_cast<std::uint32_t>(yy), tt));
      }
    }
  }

  /// Word w of the row `bits` dilated by one cell in x (carrying across words).
  std::uint64_t dilatedWord(const std::uint64_t* bits, std::size_t w) const {
    std::uint64_t v = bits[w] | (bits[w] << 1) | (bits[w] >> 1);
    if (w > 0) v |= bits[w - 1] >> 63;
    if (w + 1 < words) v |= bits[w + 1] << 63;
    return v;
  }
};

}  // namespace mamp::planners
