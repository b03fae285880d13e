// A binary min-heap of collapse candidates keyed by cost, addressable by candidate id (a corner) so keys
// can change and entries leave when their edge disappears. Ties break on the id: the order of collapses
// never depends on memory addresses (determinism).
#pragma once

#include <cstdint>
#include <vector>

#include "assert.h"

namespace lodkit::detail {

class IndexedHeap {
 public:
  static constexpr uint32_t kAbsent = 0xffffffffu;

  // Room for ids 0..idCount-1; `expected` entries reserved up front.
  void reset(uint32_t idCount, size_t expected) {
    position_.assign(idCount, kAbsent);
    entries_.clear();
    entries_.reserve(expected);
  }
  bool empty() const { return entries_.empty(); }
  size_t size() const { return entries_.size(); }
  bool contains(uint32_t id) const { return position_[id] != kAbsent; }
  uint32_t topId() const { return entries_[0].id; }
  double topCost() const { return entries_[0].cost; }
  double costOf(uint32_t id) const { return entries_[position_[id]].cost; }
  // Calls visit(cost) for every entry, in heap order.
  template <class Visit>
  void forEachCost(Visit&& visit) const {
    for (const Entry& e : entries_) visit(e.cost);
  }

  // Inserts id or changes its key.
  void set(uint32_t id, double cost) {
    LODKIT_ASSERT(id < position_.size() && cost == cost);
    uint32_t at = position_[id];
    if (at == kAbsent) {
      at = uint32_t(entries_.size());
      entries_.push_back({cost, id});
      position_[id] = at;
      siftUp(at);
      return;
    }
    const double old = entries_[at].cost;
    entries_[at].cost = cost;
    if (cost < old) siftUp(at);
    else siftDown(at);
  }

  void remove(uint32_t id) {
    LODKIT_ASSERT(id < position_.size());
    const uint32_t at = position_[id];
    if (at == kAbsent) return;
    const uint32_t last = uint32_t(entries_.size() - 1);
    position_[id] = kAbsent;
    if (at != last) {
      entries_[at] = entries_[last];
      position_[entries_[at].id] = at;
      entries_.pop_back();
      const uint32_t moved = entries_[at].id;
      siftUp(at);
      siftDown(position_[moved]);
    } else {
      entries_.pop_back();
    }
  }

 private:
  struct Entry {
    double cost;
    uint32_t id;
  };
  static bool before(const Entry& a, const Entry& b) { return a.cost < b.cost || (a.cost == b.cost && a.id < b.id); }

  void place(uint32_t at, const Entry& e) {
    entries_[at] = e;
    position_[e.id] = at;
  }
  void siftUp(uint32_t at) {
    const Entry e = entries_[at];
    while (at > 0) {
      const uint32_t parent = (at - 1) / 2;
      if (!before(e, entries_[parent])) break;
      place(at, entries_[parent]);
      at = parent;
    }
    place(at, e);
  }
  void siftDown(uint32_t at) {
    const uint32_t n = uint32_t(entries_.size());
    if (at >= n) return;
    const Entry e = entries_[at];
    for (;;) {
      uint32_t child = 2 * at + 1;
      if (child >= n) break;
      if (child + 1 < n && before(entries_[child + 1], entries_[child])) ++child;
      if (!before(entries_[child], e)) break;
      place(at, entries_[child]);
      at = child;
    }
    place(at, e);
  }

  std::vector<Entry> entries_;
  std::vector<uint32_t> position_;
};

}  // namespace lodkit::detail
