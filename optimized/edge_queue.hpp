#pragma once
//! The decimation's priority queue: an indexed 4-ary min-heap of edges keyed by (cost, a, b), with the
//! key stored in the heap entry (no pointer chase per comparison) and each queued edge's heap position
//! kept, so that an edge's key can be replaced or removed in O(log E). Four children per node halve the
//! depth of a binary heap and put siblings on one or two cache lines: a large mesh's heap does not fit in
//! cache, and its levels, not the comparisons, are what a sift pays for. The pop order is the key order
//! (keys are distinct), whatever the heap's layout, which is what makes it interchangeable with the
//! reference's std::set of keys. Each queued edge also carries a Value, kept in a slot pool so that
//! sifting moves only the small heap entries; the heap, the values and the positions (per slot) are
//! O(queued edges), and per edge there is one bit (queued or not) and one slot index.

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <utility>
#include <vector>

#include "optimized/half_edge_mesh.hpp"
#include "optimized/uninitialized_allocator.hpp"

namespace mesh567::optimized {

struct EdgeKey {
  double cost = 0.0;
  Index a = 0;  //!< the smaller endpoint
  Index b = 0;

  //! (cost, a, b) lexicographically, exactly as std::tie(cost, a, b) < ... compares in C++20 (through
  //! <=>: a cost that is greater or unordered (NaN) decides "not less", an equal one passes to a, b),
  //! written out because heap sifts spend much of their time here.
  friend bool operator<(const EdgeKey& l, const EdgeKey& r) {
    if (l.cost < r.cost) return true;
    if (!(l.cost == r.cost)) return false;
    return l.a < r.a || (l.a == r.a && l.b < r.b);
  }
};

template <class Value>
class EdgeQueue {
 public:
  explicit EdgeQueue(Index edge_slots) : queued_((std::size_t{edge_slots} + 63) / 64, 0) {
    slot_of_.resize(edge_slots);  // uninitialized: read only where queued_ says so
  }

  bool empty() const { return heap_.empty(); }
  //! One bit per edge: an operation asks this of some thirty edges around it, nearly all of them not
  //! queued, and a bit array stays in cache where an index per edge does not.
  bool contains(Index e) const { return ((queued_[e >> 6U] >> (e & 63U)) & 1U) != 0; }
  const EdgeKey& key(Index e) const { return heap_[at_[slot_of_[e]]].key; }
  //! The value stored with e. Precondition: contains(e).
  const Value& value(Index e) const { return values_[slot_of_[e]]; }
  //! The edge with the smallest key. Precondition: !empty().
  Index top() const { return heap_.front().edge; }

  //! Inserts e or replaces its key and value. O(log E).
  void set(Index e, const EdgeKey& key, const Value& value) {
    if (contains(e)) {
      const Index slot = slot_of_[e];
      const Index at = at_[slot];
      const bool smaller = key < heap_[at].key;
      heap_[at].key = key;
      values_[slot] = value;
      if (smaller) {
        sift_up(at);
      } else {
        sift_down(at);
      }
      return;
    }
    const Index slot = take_slot(value);
    slot_of_[e] = slot;
    queued_[e >> 6U] |= std::uint64_t{1} << (e & 63U);
    heap_.push_back({key, e, slot});
    at_[slot] = static_cast<Index>(heap_.size() - 1);
    sift_up(static_cast<Index>(heap_.size() - 1));
  }

  //! Removes e if present. O(log E).
  void erase(Index e) {
    if (!contains(e)) return;
    queued_[e >> 6U] &= ~(std::uint64_t{1} << (e & 63U));
    const Index slot = slot_of_[e];
    const Index at = at_[slot];
    free_slots_.push_back(slot);
    if (at + 1 == heap_.size()) {
      heap_.pop_back();
      return;
    }
    heap_[at] = heap_.back();
    heap_.pop_back();
    at_[heap_[at].slot] = at;
    if (at > 0 && heap_[at].key < heap_[parent(at)].key) {
      sift_up(at);
    } else {
      sift_down(at);
    }
  }

  //! Replaces the whole content by `entries` (edge, key), each edge at most once, with values[i] stored
  //! for entries[i]. O(E).
  void assign(std::vector<std::pair<Index, EdgeKey>> entries, std::vector<Value> values) {
    for (const Entry& entry : heap_) queued_[entry.edge >> 6U] &= ~(std::uint64_t{1} << (entry.edge & 63U));
    heap_.clear();
    free_slots_.clear();
    // Huge pages (uninitialized_allocator.hpp) for the heap and the slot arrays, with room to grow: a
    // sift and a value look-up land anywhere in them.
    const std::size_t room = 2 * entries.size();
    values_.clear();
    reserve_huge(values_, room);
    values_.insert(values_.end(), std::make_move_iterator(values.begin()), std::make_move_iterator(values.end()));
    values = {};
    reserve_huge(at_, room);
    at_.assign(values_.size(), 0);
    reserve_huge(heap_, room);
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const Index e = entries[i].first;
      heap_.push_back({entries[i].second, e, static_cast<Index>(i)});
      slot_of_[e] = static_cast<Index>(i);
      queued_[e >> 6U] |= std::uint64_t{1} << (e & 63U);
    }
    entries = {};
    for (std::size_t i = 0; i < heap_.size(); ++i) at_[heap_[i].slot] = static_cast<Index>(i);
    for (std::size_t i = heap_.size() / kArity + 1; i-- > 0;) {
      if (i < heap_.size()) sift_down(static_cast<Index>(i));
    }
  }

 private:
  struct Entry {
    EdgeKey key;
    Index edge = 0;
    Index slot = 0;  // into values_ and at_; fills what would be padding
  };
  static constexpr Index kArity = 4;

  static Index parent(Index at) { return (at - 1) / kArity; }

  Index take_slot(const Value& value) {
    if (free_slots_.empty()) {
      values_.push_back(value);
      at_.push_back(0);
      return static_cast<Index>(values_.size() - 1);
    }
    const Index slot = free_slots_.back();
    free_slots_.pop_back();
    values_[slot] = value;
    return slot;
  }

  // A sift moves entries between levels and records each one's new position. Positions are kept per
  // slot, not per edge: the slots in use are dense (freed ones are reused first), so these writes stay
  // in a small array instead of landing on a cold cache line of an edge-sized one at every level.
  void place(Index at, const Entry& entry) {
    heap_[at] = entry;
    at_[entry.slot] = at;
  }

  void sift_up(Index at) {
    const Entry moving = heap_[at];
    while (at > 0) {
      const Index up = parent(at);
      if (!(moving.key < heap_[up].key)) break;
      place(at, heap_[up]);
      at = up;
    }
    place(at, moving);
  }

  void sift_down(Index at) {
    const Entry moving = heap_[at];
    const auto n = static_cast<Index>(heap_.size());
    for (;;) {
      const Index first = kArity * at + 1;
      if (first >= n) break;
      Index child = first;
      const Index last = std::min(first + kArity, n);
      for (Index c = first + 1; c < last; ++c) {
        if (heap_[c].key < heap_[child].key) child = c;
      }
      if (!(heap_[child].key < moving.key)) break;
      place(at, heap_[child]);
      at = child;
    }
    place(at, moving);
  }

  std::vector<Entry> heap_;
  std::vector<std::uint64_t> queued_;  // bit e: e is in heap_
  IndexArray slot_of_;                 // per edge: its slot while queued
  std::vector<Index> at_;              // per slot: where its entry is in heap_
  std::vector<Value> values_;          // per slot
  std::vector<Index> free_slots_;
};

}  // namespace mesh567::optimized
