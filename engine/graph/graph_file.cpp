// The raw graph file loader: structure and types per key, then every resource name checked
// against the declared and imported ones, so a typo is reported where it was typed.
#include "engine/graph/graph_file.h"

#include <map>
#include <set>

#include "engine/core/error_ids.h"
#include "engine/core/limits.h"
#include "engine/core/names.h"
#include "engine/graph/graph_file_internal.h"
#include "engine/graph/plan.h"
#include "engine/graph/subresource.h"

namespace fx::graph {
namespace {

using detail::NameRef;
using json::Collector;
using json::Node;

const std::vector<std::string_view> kGraphKeys = {"$schema", "description", "viewport", "resources",
                                                  "imports", "passes",      "outputs"};
const std::vector<std::string_view> kPassKeys = {"name",   "kind",     "effect",     "reads",
                                                 "writes", "modifies", "side_effect"};
const std::vector<std::string_view> kPassKinds = {"scene", "mask", "fullscreen", "masked"};

// The elements of an array of names, each with its node for later checks.
std::vector<std::pair<std::string, Node>> readNames(const Node& array, Collector& c) {
  std::vector<std::pair<std::string, Node>> out;
  if (!array.isArray()) {
    c.add(json::typeError(array, "an array of resource names"));
    return out;
  }
  for (const Node& element : array.children())
    if (auto name = c.take(json::get<std::string>(element))) out.emplace_back(*name, element);
  return out;
}

void readViewport(const Node& node, Graph& g, Collector& c) {
  if (!node.isArray() || node.size() != 2) {
    c.add(json::typeError(node, "[width, height]"));
    return;
  }
  const auto w = c.take(json::getInt(node.at(0), 1, kMaxTextureSide));
  const auto h = c.take(json::getInt(node.at(1), 1, kMaxTextureSide));
  if (w && h) {
    g.viewportWidth = *w;
    g.viewportHeight = *h;
  }
}

// Checks resource names against the known ones: the standard imports and every declared
// resource, all known once "resources" is read, so a pass's names are checked as they are read
// (no list of references kept for 100,000 passes). A suggestion ("did you mean") compares the
// name with every known one, so only the first limits::kErrorsShown unknown names get one: a
// file of 100,000 typos must not cost 100,000 searches of 100,000 names.
//
// A name of a level or layer (`pyramid.mip[2]`, engine/graph/subresource.h) of a known texture
// is checked against the counts the texture declares, in `counts` (textures without levels or
// layers are absent): a bad index or a texture without levels is reported at the name.
class NameCheck {
 public:
  using Counts = std::map<std::string, std::pair<int, int>, std::less<>>;  // (levels, layers)
  NameCheck(const std::set<std::string>& known, const Counts& counts)
      : known_(known), counts_(counts) {}

  // `role` and `list` make the message's start: "pass 'blur'" + " " + "reads".
  void operator()(const std::string& name, const Node& node, std::string_view role,
                  std::string_view list, Collector& c) {
    if (known_.count(name)) return;
    std::string start(role);
    if (!list.empty()) start += " " + std::string(list);
    if (const auto leaf = parseSubresourceName(name);
        leaf && known_.count(std::string(leaf->base))) {
      const auto it = counts_.find(leaf->base);
      const auto [levels, layers] = it == counts_.end() ? std::pair{1, 1} : it->second;
      if (auto problem = leafProblem(*leaf, levels, layers))
        c.add(node.error(problem->id, start + " '" + name + "', but " + problem->text));
      return;
    }
    std::string hint;
    if (unknown_++ < limits::kErrorsShown) {
      if (candidates_.empty()) candidates_.assign(known_.begin(), known_.end());
      hint = didYouMean(name, candidates_);
    }
    c.add(node.error(ErrorId::graph_unknown_resource,
                     start + " unknown resource '" + name + "'" + hint));
  }

 private:
  const std::set<std::string>& known_;
  const Counts& counts_;
  std::vector<std::string> candidates_;  // the known names, made at the first unknown one
  size_t unknown_ = 0;
};

std::optional<PassDesc> readPass(const Node& node, Collector& c, NameCheck& check) {
  if (!node.isObject()) {
    c.add(json::typeError(node, "a pass object"));
    return std::nullopt;
  }
  PassDesc p;
  p.loc = node.loc();
  const size_t before = c.errors().size();
  if (auto name = c.take(json::getRequired<std::string>(node, "name", "pass"))) {
    p.name = *name;
    if (p.name.empty())
      c.add(node.find("name")->error(ErrorId::graph_empty_name, "pass name must not be empty"));
  }
  const std::string what = p.name.empty() ? "pass" : "pass '" + p.name + "'";
  c.check(json::checkKeys(node, kPassKeys, what));
  if (auto kind = node.find("kind")) {
    if (auto index = c.take(json::getChoice(*kind, kPassKinds, "pass kind")))
      p.kind = PassKind(*index);
  }
  if (auto effect = c.take(json::getOr<std::string>(node, "effect", ""))) p.effect = *effect;
  if (auto side = c.take(json::getOr(node, "side_effect", false))) p.sideEffect = *side;
  for (auto [key, names] : {std::pair{"reads", &p.reads}, std::pair{"writes", &p.writes},
                            std::pair{"modifies", &p.modifies}}) {
    const auto list = node.find(key);
    if (!list) continue;
    for (auto& [name, element] : readNames(*list, c)) {
      check(name, element, what, key, c);
      names->push_back(std::move(name));
    }
  }
  if (c.errors().size() != before) return std::nullopt;
  return p;
}

// Imports come first in Graph::resources, in the file's order; a declaration overrides the
// standard descriptor of a scene buffer. Standard imports used but not listed are added by
// compile() after the declared resources. Returns the names imported.
std::set<std::string> readImports(const Node& root, const std::vector<ResourceDesc>& declared,
                                  const std::set<std::string>& known, Graph& g, Collector& c) {
  std::map<std::string, size_t> declaredAt;  // name -> index in `declared`
  for (size_t i = 0; i < declared.size(); ++i) declaredAt.emplace(declared[i].name, i);
  std::set<std::string> imported;
  auto imports = root.find("imports");
  if (!imports) return imported;
  for (auto& [name, element] : readNames(*imports, c)) {
    if (!imported.insert(name).second) {
      c.add(element.error(ErrorId::graph_duplicate_import, "duplicate import '" + name + "'"));
      continue;
    }
    if (const auto decl = declaredAt.find(name); decl != declaredAt.end()) {
      ResourceDesc r = declared[decl->second];
      r.imported = true;
      g.resources.push_back(r);
    } else if (const ResourceDesc* standard = importedDefault(name)) {
      ResourceDesc r = *standard;
      r.loc = element.loc();
      g.resources.push_back(r);
    } else if (!known.count(name)) {  // declared but invalid: already reported
      std::vector<std::string> standards;
      for (const ResourceDesc& r : importedDefaults()) standards.push_back(r.name);
      c.add(element.error(ErrorId::graph_unknown_import,
                          "import '" + name + "' is neither a standard import (" +
                              joinNames(standards) + ") nor declared in 'resources'" +
                              didYouMean(name, standards)));
    }
  }
  return imported;
}

}  // namespace

Result<Graph> graphFromDocument(const json::Document& doc) {
  const Node root = doc.root();
  if (!root.isObject()) return json::typeError(root, "a graph object");
  Collector c;
  Graph g;
  g.file = doc.file();
  c.check(json::checkKeys(root, kGraphKeys, "graph"));
  c.take(json::getOr<std::string>(root, "description", ""));
  if (auto viewport = root.find("viewport")) readViewport(*viewport, g, c);

  // Known names: the standard imports (usable without listing them, as compile() allows) and
  // every declared resource, even one with errors, so a bad descriptor causes no follow-ups.
  std::vector<NameRef> refs;
  std::vector<ResourceDesc> declared;
  std::set<std::string> known;
  for (const ResourceDesc& r : importedDefaults()) known.insert(r.name);
  if (auto resources = root.find("resources");
      resources && c.check(json::expectObject(*resources))) {
    declared.reserve(resources->size());
    for (const Node& member : resources->children()) {
      known.insert(member.key());
      if (auto r = detail::readResource(member, c, refs)) declared.push_back(std::move(*r));
    }
  }

  const std::set<std::string> imported = readImports(root, declared, known, g, c);
  g.resources.reserve(g.resources.size() + declared.size());
  for (ResourceDesc& r : declared)
    if (!imported.count(r.name)) g.resources.push_back(std::move(r));

  NameCheck::Counts counts;
  for (const ResourceDesc& r : g.resources)
    if (r.levels > 1 || r.layers > 1) counts.emplace(r.name, std::pair{r.levels, r.layers});
  NameCheck check(known, counts);
  if (auto passes = c.take(json::require(root, "passes", "graph"));
      passes && c.check(json::expectArray(*passes))) {
    g.passes.reserve(passes->size());
    for (const Node& node : passes->children())
      if (auto p = readPass(node, c, check)) g.passes.push_back(std::move(*p));
  }

  if (auto outputs = c.take(json::require(root, "outputs", "graph"))) {
    std::set<std::string> seen;
    for (auto& [name, element] : readNames(*outputs, c)) {
      if (!seen.insert(name).second) {
        c.add(element.error(ErrorId::graph_duplicate_output, "duplicate output '" + name + "'"));
        continue;
      }
      check(name, element, "'outputs' names", "", c);
      g.outputs.push_back(name);
    }
  }

  for (const NameRef& ref : refs) check(ref.name, ref.node, ref.role, "", c);
  if (!c.ok()) return c.release();
  return g;
}

Result<Graph> parseGraph(const std::string& text, const std::string& file) {
  if (std::optional<Graph> fast = readGraphFast(text, file)) return std::move(*fast);
  Result<json::Document> doc = json::Document::parse(text, file);
  if (!doc) return doc.errors();
  return graphFromDocument(doc.value());
}

Result<Graph> loadGraphFile(const std::string& path) {
  Result<std::string> text = json::readTextFile(path);
  if (!text) return text.errors();
  return parseGraph(text.value(), path);
}

Result<Plan> compileGraphFile(const std::string& path, const CompileOptions& options) {
  Result<Graph> graph = loadGraphFile(path);
  if (!graph) return graph.errors();
  return compile(graph.value(), options);
}

}  // namespace fx::graph
