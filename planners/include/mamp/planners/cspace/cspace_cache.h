// Layers of certified configuration spaces kept across queries. The sequencer asks many queries of
// one body among the same fixed obstacles and a few objects placed at their initial poses or
// goals: each layer (the fixed obstacles, or one object at one pose) is built once and found again
// by its content. Bounded in bytes (least recently used layers go first) and thread-safe.
#pragma once

#include <cstdint>
#include <functional>
#include <list>
#include <memory>
#include <mutex>
#include <unordered_map>

#include "mamp/planners/cspace/cspace_layer.h"

namespace mamp::planners {

class CSpaceCache {
 public:
  explicit CSpaceCache(std::size_t maxBytes = std::size_t{256} << 20) : maxBytes_(maxBytes) {}

  /// The process-wide cache PotentialField uses unless given another.
  static const std::shared_ptr<CSpaceCache>& shared();

  /// The layer stored under `key`, built by `build` (outside the lock) when absent.
  std::shared_ptr<const CSpaceLayer> layer(std::uint64_t key,
                                           const std::function<CSpaceLayer()>& build);
  void clear();

  struct Stats {
    std::uint64_t hits = 0, misses = 0;
    std::size_t bytes = 0, layers = 0;
  };
  Stats stats() const;

 private:
  struct Entry {
    std::shared_ptr<const CSpaceLayer> layer;
    std::size_t bytes = 0;
    std::list<std::uint64_t>::iterator age;
  };
  std::size_t maxBytes_;
  mutable std::mutex mutex_;
  std::unordered_map<std::uint64_t, Entry> entries_;
  std::list<std::uint64_t> ages_;  // most recently used first
  Stats stats_;
};

/// Hashing the content a layer depends on (polygons, grid, margin) into its cache key.
class ContentHash {
 public:
  ContentHash& add(double value);
  ContentHash& add(std::uint64_t value);
  ContentHash& add(const Polygon& polygon);
  ContentHash& add(const Se2CellGrid& grid);
  std::uint64_t value() const { return state_; }

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ull;
};

}  // namespace mamp::planners
