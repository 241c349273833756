// A map kept as one sorted vector of pairs: for the per-state error bounds of a run,
// which a generated deck gives for tens of thousands of states and every run copies
// (a std::map is an allocation and a rebalancing per entry, and as much again per copy).
#pragma once

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace csmp {

template <class K, class V>
class FlatMap {
 public:
  using value_type = std::pair<K, V>;
  using const_iterator = typename std::vector<value_type>::const_iterator;

  /// k's value is v from now on. Keys in increasing order cost one append; a key before
  /// the last is put in order by Normalize, which every reader must be given first.
  void Set(const K& k, V v) {
    if (items_.empty() || items_.back().first < k) {
      items_.emplace_back(k, std::move(v));
      return;
    }
    if (sorted_) {
      auto it = std::lower_bound(items_.begin(), items_.end(), k, Less);
      if (it != items_.end() && !(k < it->first)) {
        it->second = std::move(v);
        return;
      }
    }
    items_.emplace_back(k, std::move(v));  // out of order: Normalize sorts it in
    sorted_ = false;
  }

  /// Sorted by key, one entry per key (the value set last): what the readers need.
  void Normalize() {
    if (sorted_) return;
    // Stable: of the entries of one key, the last written stays last.
    std::stable_sort(items_.begin(), items_.end(),
                     [](const value_type& a, const value_type& b) { return a.first < b.first; });
    size_t out = 0;
    for (size_t i = 0; i < items_.size(); ++i) {
      if (i + 1 < items_.size() && !(items_[i].first < items_[i + 1].first)) continue;
      items_[out++] = std::move(items_[i]);
    }
    items_.resize(out);
    sorted_ = true;
  }

  bool normalized() const { return sorted_; }
  /// The entry of k, else end(). Normalized maps only.
  const_iterator find(const K& k) const {
    auto it = std::lower_bound(items_.begin(), items_.end(), k, Less);
    return it != items_.end() && !(k < it->first) ? it : items_.end();
  }
  /// k's value; std::out_of_range when there is none (as std::map::at).
  const V& at(const K& k) const {
    auto it = find(k);
    if (it == end()) throw std::out_of_range("FlatMap::at: no such key");
    return it->second;
  }
  const_iterator begin() const { return items_.begin(); }
  const_iterator end() const { return items_.end(); }
  bool empty() const { return items_.empty(); }
  size_t size() const { return items_.size(); }

 private:
  static bool Less(const value_type& a, const K& k) { return a.first < k; }
  std::vector<value_type> items_;
  bool sorted_ = true;
};

}  // namespace csmp
