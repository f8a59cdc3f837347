#include "engine/effect/chain_check.h"

#include <algorithm>
#include <utility>

#include "engine/effect/chain_file.h"
#include "engine/effect/library.h"
#include "engine/graph/plan.h"

namespace fx::effect {

void ChainReport::add(const Errors& more) {
  for (const Error& e : more)
    if (texts_.insert(e.str()).second) errors.push_back(e);
}

namespace {

// The number of entries the document lists, parsed or not, for the note on what was left out.
size_t listedEntries(const json::Document& doc) {
  const json::Node root = doc.root();
  if (!root.isObject()) return 0;
  const std::optional<json::Node> effects = root.find("effects");
  return effects && effects->isArray() ? effects->size() : 0;
}

std::string plural(size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// The scene stage: its masks into the expansion's options. False when the scene was named but
// could not be read, so that the mask checks would only repeat that error.
bool readScene(const Chain& chain, const ChainCheckOptions& options, ExpandOptions& expand,
               ChainReport& report) {
  const std::string path = options.scenePath ? options.scenePath(chain) : chain.scene;
  if (path.empty() || !options.sceneMasks) return true;
  auto masks = options.sceneMasks(path);
  if (!masks) {
    report.add(masks.errors());
    return false;
  }
  expand.scenePass = true;
  expand.masks = std::move(masks.value());
  return true;
}

}  // namespace

ChainReport checkChain(const ChainSource& source, const std::vector<std::string>& searchPath,
                       const ChainCheckOptions& options) {
  ChainReport report;
  auto doc = source.load();
  if (!doc) {
    report.add(doc.errors());
    return report;
  }
  Chain chain;
  if (auto parsed = parseChain(doc.value(), &chain); parsed)
    chain = std::move(parsed.value());
  else
    report.add(parsed.errors());

  ExpandOptions expand = options.expand;
  const bool sceneRead = readScene(chain, options, expand, report);

  std::vector<std::string> dirs = chain.effectPath;
  dirs.insert(dirs.end(), searchPath.begin(), searchPath.end());
  EffectLibrary library(dirs);
  std::vector<ChainEntry> resolved;
  for (ChainEntry& entry : chain.entries) {
    if (Status st = resolveEntry(entry, chain.dir, library, &report.warnings); st)
      resolved.push_back(std::move(entry));
    else
      report.add(st.errors());
  }
  const size_t listed = std::max(listedEntries(doc.value()), chain.entries.size());
  const size_t left = listed - resolved.size();
  chain.entries = std::move(resolved);

  const std::string note = doc->file() + ": note: ";
  const bool hasMasks = std::any_of(chain.entries.begin(), chain.entries.end(),
                                    [](const ChainEntry& e) { return !e.mask.empty(); });
  if (!sceneRead && hasMasks) {
    report.notes.push_back(note + "the masks were not checked: the scene could not be read");
    return report;
  }
  const bool clean = report.errors.empty();
  auto expanded = expandChain(chain, library, expand);
  if (expanded)
    report.warnings.insert(report.warnings.end(), expanded->warnings.begin(),
                           expanded->warnings.end());
  else
    report.add(expanded.errors());
  if (left > 0)
    report.notes.push_back(note + "the mask and wiring checks left out the " +
                           plural(left, "effect", "effects") + " with errors above");
  if (!clean || !expanded) {
    report.notes.push_back(note + options.laterChecks + " did not run because of the errors above");
    return report;
  }
  if (auto plan = graph::compile(expanded->graph); !plan) report.add(plan.errors());
  return report;
}

}  // namespace fx::effect
