// The object type of fx::json::Value: a map that keeps its keys in insertion order (so a file's
// members read, and a written file comes out, in the order written) with constant-time look-up.
//
// nlohmann::ordered_map keeps the order too, but finds a key by scanning every member, so
// building an object of n members costs O(n^2): a graph file with 100,000 resources took 84 s to
// load (docs/benchmarks.md, "Loading large graph files"). This map is the same vector of pairs
// plus a hash table of positions in it: open addressing with linear probing in a power-of-two
// array kept at most half full. Maps of up to kLinear members (most objects in effect and chain
// files) have no table and are scanned, which is faster at that size.
//
// The vector is a private base, so every change goes through a member that keeps the table in
// step: nlohmann::basic_json calls only the members below (the compiler says if one is missing).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <memory>
#include <new>
#include <stdexcept>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

namespace fx::json {

template <class Key, class T, class IgnoredLess = std::less<Key>,
          class Allocator = std::allocator<std::pair<const Key, T>>>
class IndexedMap : private std::vector<std::pair<const Key, T>, Allocator> {
  using Container = std::vector<std::pair<const Key, T>, Allocator>;

 public:
  using key_type = Key;
  using mapped_type = T;
  using value_type = typename Container::value_type;
  using size_type = typename Container::size_type;
  using difference_type = typename Container::difference_type;
  using allocator_type = typename Container::allocator_type;
  using reference = typename Container::reference;
  using const_reference = typename Container::const_reference;
  using iterator = typename Container::iterator;
  using const_iterator = typename Container::const_iterator;
  // Transparent, so basic_json looks keys up by std::string_view without building a string.
  using key_compare = std::equal_to<>;

  IndexedMap() = default;
  explicit IndexedMap(const Allocator& alloc) : Container(alloc) {}
  template <class It>
  IndexedMap(It first, It last, const Allocator& alloc = Allocator()) : Container(alloc) {
    insert(first, last);
  }
  IndexedMap(std::initializer_list<value_type> init, const Allocator& alloc = Allocator())
      : Container(alloc) {
    insert(init.begin(), init.end());
  }

  using Container::begin;
  using Container::cbegin;
  using Container::cend;
  using Container::empty;
  using Container::end;
  using Container::max_size;
  using Container::size;

  template <class K>
  iterator find(const K& key) {
    return begin() + difference_type(indexOf(key));
  }
  template <class K>
  const_iterator find(const K& key) const {
    return begin() + difference_type(indexOf(key));
  }
  template <class K>
  size_type count(const K& key) const {
    return indexOf(key) < size() ? 1 : 0;
  }
  template <class K>
  T& at(const K& key) {
    return checked(find(key))->second;
  }
  template <class K>
  const T& at(const K& key) const {
    const const_iterator it = find(key);
    if (it == end()) throw std::out_of_range("key not found");
    return it->second;
  }

  // The member `key`, made (from `args`) and appended when absent.
  template <class K, class... Args>
  std::pair<iterator, bool> emplace(K&& key, Args&&... args) {
    if (const size_t i = indexOf(key); i < size()) return {begin() + difference_type(i), false};
    if (size() == Container::capacity()) grow();
    Container::emplace_back(std::piecewise_construct, std::forward_as_tuple(std::forward<K>(key)),
                            std::forward_as_tuple(std::forward<Args>(args)...));
    indexLast();
    return {std::prev(end()), true};
  }
  template <class K>
  T& operator[](K&& key) {
    return emplace(std::forward<K>(key)).first->second;
  }
  template <class K>
  const T& operator[](const K& key) const {
    return at(key);
  }

  std::pair<iterator, bool> insert(const value_type& value) {
    return emplace(value.first, value.second);
  }
  std::pair<iterator, bool> insert(value_type&& value) {
    return emplace(value.first, std::move(value.second));
  }
  template <class It, class = typename std::iterator_traits<It>::iterator_category>
  void insert(It first, It last) {
    for (; first != last; ++first) emplace(first->first, first->second);
  }

  template <class K, class = std::enable_if_t<!std::is_convertible_v<K, const_iterator>>>
  size_type erase(const K& key) {
    const iterator it = find(key);
    if (it == end()) return 0;
    erase(it);
    return 1;
  }
  iterator erase(iterator pos) { return erase(pos, std::next(pos)); }
  // The members after the erased ones move down. Their keys are const, so each is destroyed and
  // made again in place, as nlohmann::ordered_map does.
  iterator erase(iterator first, iterator last) {
    const difference_type offset = first - begin(), gap = last - first;
    if (gap == 0) return first;
    for (iterator it = first; it + gap != end(); ++it) {
      it->~value_type();
      new (&*it) value_type{std::move(*(it + gap))};
    }
    Container::resize(size() - size_type(gap));
    rebuild();
    return begin() + offset;
  }
  void clear() {
    Container::clear();
    slots_.clear();
  }

  friend bool operator==(const IndexedMap& a, const IndexedMap& b) {
    return a.members() == b.members();
  }
  friend bool operator!=(const IndexedMap& a, const IndexedMap& b) { return !(a == b); }
  friend bool operator<(const IndexedMap& a, const IndexedMap& b) {
    return a.members() < b.members();
  }

 private:
  static constexpr size_t kLinear = 8;

  [[nodiscard]] const Container& members() const { return *this; }
  static size_t hashOf(std::string_view key) { return std::hash<std::string_view>{}(key); }
  iterator checked(iterator it) {
    if (it == end()) throw std::out_of_range("key not found");
    return it;
  }

  // The position of `key`, or size() when absent.
  template <class K>
  [[nodiscard]] size_t indexOf(const K& key) const {
    const std::string_view k(key);
    const Container& items = *this;
    if (slots_.empty()) {
      for (size_t i = 0; i < items.size(); ++i)
        if (std::string_view(items[i].first) == k) return i;
      return items.size();
    }
    const size_t mask = slots_.size() - 1;
    for (size_t s = hashOf(k) & mask;; s = (s + 1) & mask) {
      if (slots_[s] == 0) return items.size();
      if (std::string_view(items[slots_[s] - 1].first) == k) return slots_[s] - 1;
    }
  }
  // Puts position `i` into the table (which has a free slot).
  void place(size_t i) {
    const size_t mask = slots_.size() - 1;
    size_t s = hashOf(std::string_view(Container::operator[](i).first)) & mask;
    while (slots_[s] != 0) s = (s + 1) & mask;
    slots_[s] = uint32_t(i + 1);
  }
  // Doubles the capacity. std::vector would copy every member here, values included (a pair
  // with a const key has no noexcept move), which made growing an object of large values cost
  // a deep copy of them each time; here only the keys are copied and the values moved.
  void grow() {
    Container bigger(Container::get_allocator());
    bigger.reserve(std::max<size_t>(4, 2 * size()));
    for (value_type& member : static_cast<Container&>(*this))
      bigger.emplace_back(std::piecewise_construct, std::forward_as_tuple(member.first),
                          std::forward_as_tuple(std::move(member.second)));
    Container::swap(bigger);
  }
  // After a member is appended: the table grows by doubling, so n appends cost O(n) in all.
  void indexLast() {
    if (size() <= kLinear) return;
    if (2 * size() > slots_.size()) return rebuild();
    place(size() - 1);
  }
  void rebuild() {
    slots_.clear();
    if (size() <= kLinear) return;
    size_t capacity = 32;
    while (capacity < 4 * size()) capacity *= 2;
    slots_.assign(capacity, 0);
    for (size_t i = 0; i < size(); ++i) place(i);
  }

  // 0: empty; otherwise a member's position + 1. Empty for maps of up to kLinear members.
  std::vector<uint32_t> slots_;
};

}  // namespace fx::json
