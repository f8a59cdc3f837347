#include "engine/graph/name_table.h"

#include <functional>

namespace fx::graph::detail {
namespace {

uint32_t hashOf(std::string_view name) { return uint32_t(std::hash<std::string_view>{}(name)); }

}  // namespace

void NameTable::reserve(size_t count) {
  size_t size = 16;
  while (size < 2 * count) size *= 2;
  if (size <= slots_.size()) return;
  std::vector<Slot> old = std::move(slots_);
  slots_.assign(size, Slot{});
  for (const Slot& slot : old)
    if (slot.index >= 0) slots_[slotOf(slot.name, slot.hash)] = slot;
}

int NameTable::insert(std::string_view name, int index) {
  if (2 * (count_ + 1) > slots_.size()) reserve(count_ + 1);
  const uint32_t hash = hashOf(name);
  Slot& slot = slots_[slotOf(name, hash)];
  if (slot.index >= 0) return slot.index;
  slot = Slot{name, hash, index};
  ++count_;
  return index;
}

int NameTable::find(std::string_view name) const {
  if (slots_.empty()) return -1;
  return slots_[slotOf(name, hashOf(name))].index;
}

size_t NameTable::slotOf(std::string_view name, uint32_t hash) const {
  const size_t mask = slots_.size() - 1;
  size_t i = hash & mask;
  while (slots_[i].index >= 0 && (slots_[i].hash != hash || slots_[i].name != name))
    i = (i + 1) & mask;
  return i;
}

}  // namespace fx::graph::detail
