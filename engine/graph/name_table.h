// Internal to the compiler: resource and pass names to indices, built once per compile.
//
// validate looks up every name a pass reads or writes, so this table is the compiler's busiest
// data structure. It is a flat array with open addressing (linear probing in a power-of-two array
// kept at most half full), which costs one hash and usually one comparison per look-up; a
// std::unordered_map costs a node allocation per name and a division per look-up, which measured
// more than the rest of validation together (docs/benchmarks.md, "Frame-graph compiler"). The
// table holds views: the names must outlive it (they live in the Graph being compiled, or in
// CompileState::implicitImports).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace fx::graph::detail {

class NameTable {
 public:
  // Makes room for `count` names in all, so that inserting them never rehashes.
  void reserve(size_t count);
  // Stores name -> index and returns index; where name is already there, keeps the first index
  // stored and returns that.
  int insert(std::string_view name, int index);
  // The index stored for name; -1 when it is not there.
  [[nodiscard]] int find(std::string_view name) const;

 private:
  struct Slot {
    std::string_view name;
    uint32_t hash = 0;   // the low bits of the name's hash, compared before the name
    int32_t index = -1;  // -1: empty
  };
  // The slot holding name, or the empty slot where it would go.
  [[nodiscard]] size_t slotOf(std::string_view name, uint32_t hash) const;

  std::vector<Slot> slots_;  // size 0 or a power of two
  size_t count_ = 0;
};

}  // namespace fx::graph::detail
