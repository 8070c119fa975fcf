// A cache of shared values with a byte budget, least recently used out: the host cache of both
// the brick stream (decoded chunks of a store) and the step cache (decoded steps of a series).
// Not thread-safe: its owner locks.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <utility>

namespace tfs {

template <typename Key, typename Value>
class ByteLru {
 public:
  explicit ByteLru(std::size_t budget) : budget_(budget) {}

  /// The value held for `key`, now the most recently used; null when none is held.
  std::shared_ptr<const Value> find(const Key& key) {
    auto it = entries_.find(key);
    if (it == entries_.end()) {
      return nullptr;
    }
    order_.splice(order_.begin(), order_, it->second.at);
    return it->second.value;
  }
  bool contains(const Key& key) const { return entries_.count(key) != 0; }

  /// Holds `value` (`bytes` long) for `key`, or keeps the one already held and returns it; then
  /// drops the least recently used values, but for those `keep` names and the newest, until the
  /// bytes held fit the budget.
  std::shared_ptr<const Value> insert(const Key& key, std::shared_ptr<const Value> value,
                                      std::size_t bytes,
                                      const std::function<bool(const Key&)>& keep = {}) {
    if (auto held = find(key)) {
      return held;
    }
    order_.push_front(key);
    entries_.emplace(key, Entry{value, bytes, order_.begin()});
    bytes_ += bytes;
    for (auto it = std::prev(order_.end()); bytes_ > budget_ && it != order_.begin();) {
      const auto victim = it--;
      if (keep && keep(*victim)) {
        continue;
      }
      auto e = entries_.find(*victim);
      bytes_ -= e->second.bytes;
      entries_.erase(e);
      order_.erase(victim);
    }
    peak_ = std::max(peak_, bytes_);
    return value;
  }
  /// Drops every value `drop` names.
  void erase(const std::function<bool(const Key&)>& drop) {
    for (auto it = order_.begin(); it != order_.end();) {
      if (drop(*it)) {
        auto e = entries_.find(*it);
        bytes_ -= e->second.bytes;
        entries_.erase(e);
        it = order_.erase(it);
      } else {
        ++it;
      }
    }
  }

  std::size_t bytes() const { return bytes_; }  ///< held now
  std::size_t peak() const { return peak_; }    ///< the most ever held
  std::size_t size() const { return entries_.size(); }
  std::size_t budget() const { return budget_; }

 private:
  struct Entry {
    std::shared_ptr<const Value> value;
    std::size_t bytes;
    typename std::list<Key>::iterator at;
  };
  std::size_t budget_;
  std::size_t bytes_ = 0;
  std::size_t peak_ = 0;
  std::list<Key> order_;  ///< most recently used first
  std::map<Key, Entry> entries_;
};

}  // namespace tfs
