#include "app/chain_model.h"

#include <algorithm>
#include <numeric>
#include <set>

#include "app/chain_locations.h"
#include "engine/core/json_read.h"
#include "engine/core/json_write.h"
#include "engine/effect/chain_file.h"
#include "engine/effect/chain_write.h"

namespace fx::viewer {

Status ChainModel::load(const std::string& path) {
  auto doc = json::Document::load(path);
  if (!doc) return doc.errors();
  auto chain = effect::parseChain(doc.value());
  if (!chain) return chain.errors();
  library_.clear();  // effect files may have changed on disk since the last load
  std::vector<effect::Warning> warnings;
  if (Status st = effect::resolveChain(chain.value(), library_, &warnings); !st) return st;
  std::string description;
  if (auto d = doc->root().find("description"); d && d->isString())
    description = d->value().get<std::string>();
  chain_ = std::move(chain.value());
  description_ = std::move(description);
  source_ = std::move(doc.value());
  origin_.resize(chain_.entries.size());
  std::iota(origin_.begin(), origin_.end(), 0);
  edited();
  return Ok{};
}

Status ChainModel::save(const std::string& path) {
  effect::ChainWriteOptions options;
  options.description = description_;
  if (Status st = effect::writeChainFile(chain_, path, library_, options); !st) return st;
  if (path == file()) rebase();
  return Ok{};
}

Result<json::Document> ChainModel::document() {
  effect::ChainWriteOptions options;
  options.description = description_;
  auto value = effect::chainToJson(chain_, file(), library_, options);
  if (!value) return value.errors();
  return json::Document::parse(json::dumpPretty(value.value()), file());
}

void ChainModel::rebase() {
  auto doc = document();
  if (!doc) return;
  source_ = std::move(doc.value());
  origin_.resize(chain_.entries.size());
  std::iota(origin_.begin(), origin_.end(), 0);
}

SourceLoc ChainModel::userLoc(const SourceLoc& loc, const json::Document& written) const {
  if (!source_) return loc;
  return originalLoc(loc, written, *source_, origin_);
}

Status ChainModel::add(const std::string& effect, int at) {
  auto desc = library_.find(effect, {chain_.file, 0, 0});
  if (!desc) return desc.errors();
  effect::ChainEntry entry;
  entry.effect = effect;
  // A second instance needs a name of its own (instance names are unique in a chain).
  if (std::any_of(chain_.entries.begin(), chain_.entries.end(),
                  [&](const effect::ChainEntry& e) { return e.effect == effect; }))
    entry.name = uniqueName(effect);
  const int index = (at < 0 || at > size()) ? size() : at;
  chain_.entries.insert(chain_.entries.begin() + index, std::move(entry));
  origin_.insert(origin_.begin() + index, -1);
  edited();
  return Ok{};
}

bool ChainModel::remove(int index) {
  if (!valid(index)) return false;
  chain_.entries.erase(chain_.entries.begin() + index);
  origin_.erase(origin_.begin() + index);
  edited();
  return true;
}

bool ChainModel::move(int from, int to) {
  if (!valid(from) || !valid(to) || from == to) return false;
  effect::ChainEntry entry = std::move(chain_.entries[size_t(from)]);
  chain_.entries.erase(chain_.entries.begin() + from);
  chain_.entries.insert(chain_.entries.begin() + to, std::move(entry));
  const int origin = origin_[size_t(from)];
  origin_.erase(origin_.begin() + from);
  origin_.insert(origin_.begin() + to, origin);
  edited();
  return true;
}

bool ChainModel::duplicate(int index) {
  if (!valid(index)) return false;
  effect::ChainEntry copy = chain_.entries[size_t(index)];
  copy.name = uniqueName(copy.name.empty() ? copy.effect : copy.name);
  chain_.entries.insert(chain_.entries.begin() + index + 1, std::move(copy));
  origin_.insert(origin_.begin() + index + 1, -1);  // the file has no such entry yet
  edited();
  return true;
}

bool ChainModel::setEnabled(int index, bool enabled) {
  if (!valid(index)) return false;
  chain_.entries[size_t(index)].enabled = enabled;
  edited();
  return true;
}

bool ChainModel::setMask(int index, const std::string& mask) {
  if (!valid(index)) return false;
  chain_.entries[size_t(index)].mask = mask;
  chain_.entries[size_t(index)].area.reset();
  edited();
  return true;
}

bool ChainModel::setArea(int index, const effect::ChainArea& area) {
  if (!valid(index)) return false;
  chain_.entries[size_t(index)].mask.clear();
  chain_.entries[size_t(index)].area = area;
  edited();
  return true;
}

bool ChainModel::setParam(int index, const std::string& param, const effect::ParamValue& value) {
  const effect::EffectDesc* desc = effectOf(index);
  if (!desc || !desc->findParam(param)) return false;
  chain_.entries[size_t(index)].params[param] = value;
  edited();
  return true;
}

bool ChainModel::resetParam(int index, const std::string& param) {
  if (!valid(index) || chain_.entries[size_t(index)].params.erase(param) == 0) return false;
  edited();
  return true;
}

const effect::ParamValue* ChainModel::param(int index, const std::string& name) {
  const effect::EffectDesc* desc = effectOf(index);
  if (!desc) return nullptr;
  const auto& params = chain_.entries[size_t(index)].params;
  if (auto it = params.find(name); it != params.end()) return &it->second;
  const effect::ParamDesc* p = desc->findParam(name);
  return p ? &p->defaultValue : nullptr;
}

const effect::EffectDesc* ChainModel::effectOf(int index) {
  if (!valid(index)) return nullptr;
  auto desc = library_.find(chain_.entries[size_t(index)].effect, {});
  return desc ? desc.value() : nullptr;
}

std::string ChainModel::uniqueName(const std::string& base) const {
  std::set<std::string> taken;
  for (const effect::ChainEntry& e : chain_.entries)
    taken.insert(e.name.empty() ? e.effect : e.name);
  for (int n = 2;; ++n) {
    std::string name = base + "_" + std::to_string(n);
    if (!taken.count(name)) return name;
  }
}

}  // namespace fx::viewer
