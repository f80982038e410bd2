#include "mamp/planners/cspace/cspace_cache.h"

#include <cstring>

namespace mamp::planners {

const std::shared_ptr<CSpaceCache>& CSpaceCache::shared() {
  static const std::shared_ptr<CSpaceCache> cache = std::make_shared<CSpaceCache>();
  return cache;
}

std::shared_ptr<const CSpaceLayer> CSpaceCache::layer(std::uint64_t key,
                                                      const std::function<CSpaceLayer()>& build) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto found = entries_.find(key);
    if (found != entries_.end()) {
      ++stats_.hits;
      ages_.splice(ages_.begin(), ages_, found->second.age);
      return found->second.layer;
    }
    ++stats_.misses;
  }
  auto built = std::make_shared<const CSpaceLayer>(build());
  std::lock_guard<std::mutex> lock(mutex_);
  const auto found = entries_.find(key);  // another thread may have built it meanwhile
  if (found != entries_.end()) return found->second.layer;
  const std::size_t bytes = built->bytes();
  ages_.push_front(key);
  entries_[key] = {built, bytes, ages_.begin()};
  stats_.bytes += bytes;
  while (stats_.bytes > maxBytes_ && ages_.size() > 1) {
    const auto oldest = entries_.find(ages_.back());
    stats_.bytes -= oldest->second.bytes;
    entries_.erase(oldest);
    ages_.pop_back();
  }
  return built;
}

void CSpaceCache::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  entries_.clear();
  ages_.clear();
  stats_.bytes = 0;
}

CSpaceCache::Stats CSpaceCache::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Stats s = stats_;
  s.layers = entries_.size();
  return s;
}

ContentHash& ContentHash::add(std::uint64_t value) {
  // FNV-1a over the eight bytes, then a multiply-xorshift to spread them.
  for (int i = 0; i < 8; ++i) {
    state_ ^= (value >> (8 * i)) & 0xffu;
    state_ *= 0x100000001b3ull;
  }
  state_ ^= state_ >> 29;
  return *this;
}

ContentHash& ContentHash::add(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return add(bits);
}

ContentHash& ContentHash::add(const Polygon& polygon) {
  add(static_cast<std::uint64_t>(polygon.size()));
  for (const Vec2& v : polygon.vertices) add(v.x()).add(v.y());
  return *this;
}

ContentHash& ContentHash::add(const Se2CellGrid& grid) {
  return add(grid.x0)
      .add(grid.y0)
      .add(grid.cellX)
      .add(grid.cellY)
      .add(grid.cellTheta)
      .add(std::uint64_t{grid.cellsX})
      .add(std::uint64_t{grid.cellsY})
      .add(std::uint64_t{grid.cellsTheta});
}

}  // namespace mamp::planners
