// The cache of large batch outputs (output_cache.hpp).
#include "output_cache.hpp"

#include <dlfcn.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <new>
#include <vector>

namespace armkin::py_bind {
namespace {

using Array = py::array_t<double>;

using Array = py::array_t<double>;

// Large batch outputs (fk's (N, 3) and (N, 3, 3), jacobian's (N, 6, n)) are blocks of their
// own that go back to a small cache when their NumPy array is freed (the capsule below), and the
// next batch takes them from there. Why: a fresh block is new pages, which the kernel zeroes on
// first touch, inside the batch's threads: 10^6 poses' outputs are 96 MB, and touching them fresh
// costs about as long as the C++ batch FK of those poses (10 ms). A NumPy view holds its base
// (the array, which holds the capsule), so a block is reused only once no array sees it: every
// array returned is new memory that no other live array shares, and the batch writes every entry.
// Held when free: at most kCachedBlocks blocks and kCachedBytes in all (the oldest dropped first),
// all of it freed when the last Arm is destroyed; _output_cache() reports it (the tests read it).
// (MADV_HUGEPAGE on the blocks was tried: 54 page faults instead of 23,440 for a fresh 96 MB pair,
// but 3.5 times the CPU time on this VM, where fresh huge pages are slow to come by.)
class BlockCache {
 public:
  static constexpr size_t kMinBytes = size_t{1} << 20;  // smaller arrays: NumPy's own allocation
  static constexpr size_t kCachedBlocks = 4;
  static constexpr size_t kCachedBytes = size_t{512} << 20;
  static constexpr size_t kHeader = 64;  // the block's size, then the data at 64-byte alignment
  static constexpr unsigned kNumpyDomain = 389047;  // NumPy's tracemalloc domain

  static Array make(std::vector<py::ssize_t> shape) {
    size_t bytes = sizeof(double);
    for (py::ssize_t d : shape) bytes *= static_cast<size_t>(d);
    if (bytes < kMinBytes) return Array(shape);
    char* block = instance().take(bytes);
    // Reported to tracemalloc in NumPy's domain, as NumPy reports its own data (the tests measure it).
    if (const auto track = tracemalloc().track) track(kNumpyDomain, reinterpret_cast<uintptr_t>(block), bytes);
    py::capsule owner(block + kHeader, [](void* data) {
      char* b = static_cast<char*>(data) - kHeader;
      if (const auto untrack = tracemalloc().untrack) untrack(kNumpyDomain, reinterpret_cast<uintptr_t>(b));
      instance().give(b);
    });
    return Array(shape, reinterpret_cast<double*>(block + kHeader), owner);
  }

  // The arms alive: while there is none, nothing is kept.
  static void arm_made() {
    std::lock_guard<std::mutex> lock(instance().mutex_);
    ++instance().arms_;
  }
  static void arm_gone() {
    BlockCache& c = instance();
    std::vector<char*> drop;
    {
      std::lock_guard<std::mutex> lock(c.mutex_);
      if (--c.arms_ == 0) {
        drop.swap(c.free_);
        c.held_ = 0;
      }
    }
    for (char* b : drop) std::free(b);
  }

  // {"blocks", "bytes"} held now, and the bounds.
  static py::dict stats() {
    BlockCache& c = instance();
    py::dict d;
    std::lock_guard<std::mutex> lock(c.mutex_);
    d["blocks"] = c.free_.size();
    d["bytes"] = c.held_;
    d["max_blocks"] = kCachedBlocks;
    d["max_bytes"] = kCachedBytes;
    d["min_array_bytes"] = kMinBytes;
    return d;
  }

 private:
  // Python 3.11's tracemalloc.h declares these without C linkage, so they are looked up by name.
  struct TraceMalloc {
    int (*track)(unsigned, uintptr_t, size_t) = nullptr;
    int (*untrack)(unsigned, uintptr_t) = nullptr;
  };
  static const TraceMalloc& tracemalloc() {
    static const TraceMalloc t = [] {
      TraceMalloc r;
      r.track = reinterpret_cast<int (*)(unsigned, uintptr_t, size_t)>(dlsym(RTLD_DEFAULT, "PyTraceMalloc_Track"));
      r.untrack = reinterpret_cast<int (*)(unsigned, uintptr_t)>(dlsym(RTLD_DEFAULT, "PyTraceMalloc_Untrack"));
      return r;
    }();
    return t;
  }
  static BlockCache& instance() {
    static BlockCache* cache = new BlockCache;  // never destroyed: arrays may outlive static destruction
    return *cache;
  }
  static size_t bytes_of(const char* block) {
    size_t bytes;
    std::memcpy(&bytes, block, sizeof bytes);
    return bytes;
  }
  static char* new_block(size_t bytes) {
    char* b = static_cast<char*>(std::aligned_alloc(64, (kHeader + bytes + 63) / 64 * 64));
    if (!b) throw std::bad_alloc();
    std::memcpy(b, &bytes, sizeof bytes);
    return b;
  }
  char* take(size_t bytes) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (size_t i = 0; i < free_.size(); ++i)
        if (bytes_of(free_[i]) == bytes) {
          char* b = free_[i];
          free_.erase(free_.begin() + static_cast<long>(i));
          held_ -= bytes;
          return b;
        }
    }
    return new_block(bytes);
  }
  void give(char* block) {
    const size_t bytes = bytes_of(block);
    std::vector<char*> drop;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (arms_ > 0 && bytes <= kCachedBytes) {
        free_.push_back(block);
        held_ += bytes;
        // Over a bound: the oldest go, so that a program that moves to another batch size keeps
        // its new blocks rather than the old ones.
        while (free_.size() > kCachedBlocks || held_ > kCachedBytes) {
          drop.push_back(free_.front());
          held_ -= bytes_of(free_.front());
          free_.erase(free_.begin());
        }
      } else {
        drop.push_back(block);
      }
    }
    for (char* b : drop) std::free(b);
  }
  std::mutex mutex_;
  std::vector<char*> free_;  // oldest first
  size_t held_ = 0;          // bytes of the arrays in free_
  long arms_ = 0;
};

}  // namespace

py::array_t<double> output_array(std::vector<py::ssize_t> shape) { return BlockCache::make(std::move(shape)); }
void output_cache_arm_made() { BlockCache::arm_made(); }
void output_cache_arm_gone() { BlockCache::arm_gone(); }
py::dict output_cache_stats() { return BlockCache::stats(); }

}  // namespace armkin::py_bind
