#pragma once
//! The decimation's priority queue: an indexed binary min-heap of edges keyed by (cost, a, b), with the
//! key stored in the heap entry (no pointer chase per comparison) and each edge's heap position kept, so
//! that an edge's key can be replaced or removed in O(log E). The pop order is the key order, which is
//! what makes it interchangeable with the reference's std::set of keys.

#include <cstdint>
#include <tuple>
#include <utility>
#include <vector>

#include "optimized/half_edge_mesh.hpp"

namespace mesh567::optimized {

struct EdgeKey {
  double cost = 0.0;
  Index a = 0;  //!< the smaller endpoint
  Index b = 0;

  friend bool operator<(const EdgeKey& l, const EdgeKey& r) {
    return std::tie(l.cost, l.a, l.b) < std::tie(r.cost, r.a, r.b);
  }
};

class EdgeQueue {
 public:
  explicit EdgeQueue(Index edge_slots) : position_(edge_slots, kAbsent) {}

  bool empty() const { return heap_.empty(); }
  bool contains(Index e) const { return position_[e] != kAbsent; }
  const EdgeKey& key(Index e) const { return heap_[position_[e]].key; }
  //! The edge with the smallest key. Precondition: !empty().
  Index top() const { return heap_.front().edge; }

  //! Inserts e or replaces its key. O(log E).
  void set(Index e, const EdgeKey& key) {
    if (contains(e)) {
      const Index at = position_[e];
      const bool smaller = key < heap_[at].key;
      heap_[at].key = key;
      if (smaller) {
        sift_up(at);
      } else {
        sift_down(at);
      }
      return;
    }
    heap_.push_back({key, e});
    position_[e] = static_cast<Index>(heap_.size() - 1);
    sift_up(position_[e]);
  }

  //! Removes e if present. O(log E).
  void erase(Index e) {
    if (!contains(e)) return;
    const Index at = position_[e];
    position_[e] = kAbsent;
    if (at + 1 == heap_.size()) {
      heap_.pop_back();
      return;
    }
    heap_[at] = heap_.back();
    heap_.pop_back();
    position_[heap_[at].edge] = at;
    if (at > 0 && heap_[at].key < heap_[(at - 1) / 2].key) {
      sift_up(at);
    } else {
      sift_down(at);
    }
  }

  //! Replaces the whole content by `entries` (edge, key), each edge at most once. O(E).
  void assign(std::vector<std::pair<Index, EdgeKey>> entries) {
    for (const Entry& entry : heap_) position_[entry.edge] = kAbsent;
    heap_.clear();
    heap_.reserve(entries.size());
    for (const auto& [e, key] : entries) heap_.push_back({key, e});
    entries = {};
    for (std::size_t i = 0; i < heap_.size(); ++i) position_[heap_[i].edge] = static_cast<Index>(i);
    for (std::size_t i = heap_.size() / 2; i-- > 0;) sift_down(static_cast<Index>(i));
  }

 private:
  struct Entry {
    EdgeKey key;
    Index edge = 0;
  };
  static constexpr Index kAbsent = kInvalid;

  void place(Index at, const Entry& entry) {
    heap_[at] = entry;
    position_[entry.edge] = at;
  }

  void sift_up(Index at) {
    const Entry moving = heap_[at];
    while (at > 0) {
      const Index parent = (at - 1) / 2;
      if (!(moving.key < heap_[parent].key)) break;
      place(at, heap_[parent]);
      at = parent;
    }
    place(at, moving);
  }

  void sift_down(Index at) {
    const Entry moving = heap_[at];
    const auto n = static_cast<Index>(heap_.size());
    for (;;) {
      Index child = 2 * at + 1;
      if (child >= n) break;
      if (child + 1 < n && heap_[child + 1].key < heap_[child].key) ++child;
      if (!(heap_[child].key < moving.key)) break;
      place(at, heap_[child]);
      at = child;
    }
    place(at, moving);
  }

  std::vector<Entry> heap_;
  std::vector<Index> position_;
};

}  // namespace mesh567::optimized
