// The raw graph loader's fast path: a graph file read straight from the parser's events into a
// Graph, with no json::Document in between.
//
// A Document keeps every value with its location, so that any error can be reported where it
// is; for a 100,000-pass file building it cost more than the rest of `fxgraph plan` together
// (docs/benchmarks.md, "Loading and planning large graph files"). This reader keeps only what a
// Graph holds, and gives up at the first thing that is not plainly valid: any error, and the
// constructs it leaves to the general reader (a resource's "size", an integer written as 8.0, a
// "$schema" that is not a string). The caller then reads the text through a Document, which
// finds and reports every problem. So this path reports no error of its own, and a file it
// reads gives the same Graph as the general reader: tests/graph/test_graph_file_fast.cpp checks
// that on every graph file in the repository, and fuzz_graph on mutated ones.
#include <algorithm>
#include <cstdint>
#include <iterator>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "engine/core/json_doc.h"
#include "engine/core/json_scan.h"
#include "engine/graph/graph_file.h"
#include "engine/graph/subresource.h"

namespace fx::graph {
namespace {

using Value = json::Value;

// What the value after the last key is, and the objects and arrays that hold values.
enum class Field : uint8_t {
  none,
  schema,
  description,
  viewport,
  resources,
  imports,
  passes,
  outputs,  // the graph's
  format,
  history,
  levels,
  layers,  // a resource's
  name,
  kind,
  effect,
  sideEffect,
  reads,
  writes,
  modifies,  // a pass's
  resource,  // the value of a member of "resources"
};
enum class Scope : uint8_t {
  root,
  viewport,
  resources,
  resource,
  imports,
  passes,
  pass,
  names,
  outputs
};

struct FieldName {
  std::string_view key;
  Field field;
};
constexpr FieldName kRootFields[] = {
    {"$schema", Field::schema},    {"description", Field::description},
    {"viewport", Field::viewport}, {"resources", Field::resources},
    {"imports", Field::imports},   {"passes", Field::passes},
    {"outputs", Field::outputs}};
constexpr FieldName kResourceFields[] = {{"format", Field::format},
                                         {"history", Field::history},
                                         {"levels", Field::levels},
                                         {"layers", Field::layers}};
constexpr FieldName kPassFields[] = {
    {"name", Field::name},        {"kind", Field::kind},
    {"effect", Field::effect},    {"side_effect", Field::sideEffect},
    {"reads", Field::reads},      {"writes", Field::writes},
    {"modifies", Field::modifies}};

template <size_t N>
Field lookUp(const FieldName (&table)[N], std::string_view key) {
  for (const FieldName& f : table)
    if (f.key == key) return f.field;
  return Field::none;
}

// A name in "imports" with where it is written (a standard import's descriptor is located there).
struct ImportName {
  std::string name;
  SourceLoc loc;
};

// What the events build: the parts of the Graph in the file's order, before they are joined.
struct Parts {
  std::vector<ResourceDesc> declared;
  std::unordered_set<std::string> declaredNames;
  std::vector<ImportName> imports;
  std::vector<PassDesc> passes;
  std::vector<std::string> outputs;
  int viewport[2] = {0, 0};
  int viewportCount = -1;  // elements read; -1 when the file has no viewport
  bool hasPasses = false, hasOutputs = false;
};

// The SAX handler. Every event either fits a valid graph file or returns false, which stops the
// parse: the general reader takes over.
class FastReader {
 public:
  using string_t = Value::string_t;

  FastReader(std::string_view text, const std::string& file)
      : cursor_(text), file_(file), lines_(text) {}

  bool null() { return false; }
  bool binary(Value::binary_t& /*bytes*/) { return false; }
  bool number_float(Value::number_float_t /*n*/, const string_t& /*text*/) { return false; }
  bool number_integer(Value::number_integer_t n) { return integer(n); }
  bool number_unsigned(Value::number_unsigned_t n) {
    return n <= uint64_t(INT64_MAX) && integer(int64_t(n));
  }
  bool boolean(bool b);
  bool string(string_t& s);
  bool key(string_t& k);
  bool start_object(size_t /*elements*/);
  bool start_array(size_t /*elements*/);
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool parse_error(size_t /*position*/, const std::string& /*token*/,
                   const nlohmann::detail::exception& /*e*/) {
    return false;
  }

  Parts parts;

 private:
  struct Open {
    Scope scope;
    uint32_t seen = 0;  // the fields given so far, one bit each: a repeated key is an error
  };

  bool integer(int64_t n);
  bool close();
  bool scalarDone() {
    cursor_.skipScalar();
    field_ = Field::none;
    return true;
  }
  bool open(Scope scope) {
    cursor_.skipBracket();
    stack_.push_back(Open{scope});
    field_ = Field::none;
    return true;
  }
  [[nodiscard]] Scope top() const { return stack_.back().scope; }
  // Values are met in the text's order, so their locations are counted as the reader goes.
  [[nodiscard]] SourceLoc locAt(size_t offset) { return lines_.at(offset, file_); }

  json::TokenCursor cursor_;
  const std::string& file_;
  json::LineCounter lines_;
  std::vector<Open> stack_;
  Field field_ = Field::none;
  std::vector<std::string>* names_ = nullptr;  // the pass's list an open "names" array fills
};

bool FastReader::key(string_t& k) {
  const size_t at = cursor_.next();
  cursor_.skipString();
  Open& o = stack_.back();
  if (o.scope == Scope::resources) {
    if (k.empty() || !parts.declaredNames.insert(k).second) return false;
    ResourceDesc r;
    r.name = std::move(k);
    r.loc = locAt(at);  // a resource is located at its key
    parts.declared.push_back(std::move(r));
    field_ = Field::resource;
    return true;
  }
  field_ = o.scope == Scope::root       ? lookUp(kRootFields, k)
           : o.scope == Scope::resource ? lookUp(kResourceFields, k)
           : o.scope == Scope::pass     ? lookUp(kPassFields, k)
                                        : Field::none;
  const uint32_t bit = 1u << unsigned(field_);
  if (field_ == Field::none || (o.seen & bit)) return false;
  o.seen |= bit;
  return true;
}

bool FastReader::string(string_t& s) {
  if (stack_.empty()) return false;  // a document that is a lone scalar
  const size_t at = cursor_.next();
  cursor_.skipString();
  const Field field = field_;
  field_ = Field::none;
  switch (top()) {
    case Scope::root: return field == Field::schema || field == Field::description;
    case Scope::resource: {
      if (field != Field::format) return false;
      const auto& names = allFormatNames();
      for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == s) {
          parts.declared.back().format = Format(i);
          return true;
        }
      return false;
    }
    case Scope::pass: {
      PassDesc& p = parts.passes.back();
      if (field == Field::name) {
        p.name = std::move(s);
        return !p.name.empty();
      }
      if (field == Field::effect) {
        p.effect = std::move(s);
        return true;
      }
      if (field != Field::kind) return false;
      for (const PassKind k :
           {PassKind::scene, PassKind::mask, PassKind::fullscreen, PassKind::masked})
        if (passKindName(k) == s) {
          p.kind = k;
          return true;
        }
      return false;
    }
    case Scope::names: names_->push_back(std::move(s)); return true;
    case Scope::imports: parts.imports.push_back({std::move(s), locAt(at)}); return true;
    case Scope::outputs: parts.outputs.push_back(std::move(s)); return true;
    default: return false;
  }
}

bool FastReader::integer(int64_t n) {
  if (stack_.empty()) return false;  // a document that is a lone scalar
  cursor_.next();
  const Field field = field_;
  if (top() == Scope::viewport) {
    if (parts.viewportCount >= 2 || n < 1 || n > kMaxTextureSide) return false;
    parts.viewport[parts.viewportCount++] = int(n);
    return scalarDone();
  }
  if (top() != Scope::resource) return false;
  ResourceDesc& r = parts.declared.back();
  if (field == Field::levels && n >= 1 && n <= kMaxTextureLevels) {
    r.levels = int(n);
  } else if (field == Field::layers && n >= 1 && n <= kMaxTextureLayers) {
    r.layers = int(n);
  } else {
    return false;
  }
  return scalarDone();
}

bool FastReader::boolean(bool b) {
  if (stack_.empty()) return false;  // a document that is a lone scalar
  cursor_.next();
  if (top() == Scope::resource && field_ == Field::history) {
    parts.declared.back().history = b;
  } else if (top() == Scope::pass && field_ == Field::sideEffect) {
    parts.passes.back().sideEffect = b;
  } else {
    return false;
  }
  return scalarDone();
}

bool FastReader::start_object(size_t /*elements*/) {
  const size_t at = cursor_.next();
  if (stack_.empty()) return open(Scope::root);
  const Scope scope = top();
  if (scope == Scope::root && field_ == Field::resources) return open(Scope::resources);
  if (scope == Scope::resources && field_ == Field::resource) return open(Scope::resource);
  if (scope == Scope::passes) {
    PassDesc p;
    p.loc = locAt(at);
    parts.passes.push_back(std::move(p));
    return open(Scope::pass);
  }
  return false;
}

bool FastReader::start_array(size_t /*elements*/) {
  cursor_.next();
  if (stack_.empty()) return false;
  const Scope scope = top();
  if (scope == Scope::pass) {
    PassDesc& p = parts.passes.back();
    names_ = field_ == Field::reads      ? &p.reads
             : field_ == Field::writes   ? &p.writes
             : field_ == Field::modifies ? &p.modifies
                                         : nullptr;
    return names_ && open(Scope::names);
  }
  if (scope != Scope::root) return false;
  switch (field_) {
    case Field::viewport: parts.viewportCount = 0; return open(Scope::viewport);
    case Field::imports: return open(Scope::imports);
    case Field::passes: parts.hasPasses = true; return open(Scope::passes);
    case Field::outputs: parts.hasOutputs = true; return open(Scope::outputs);
    default: return false;
  }
}

// What an object or array must hold once it closes: a resource its format, a pass its name, a
// viewport two sizes.
bool FastReader::close() {
  cursor_.close();
  const Open o = stack_.back();
  stack_.pop_back();
  field_ = Field::none;
  switch (o.scope) {
    case Scope::resource: return (o.seen & (1u << unsigned(Field::format))) != 0;
    case Scope::pass: return (o.seen & (1u << unsigned(Field::name))) != 0;
    case Scope::viewport: return parts.viewportCount == 2;
    default: return true;
  }
}

// Joins the parts as graphFromDocument does: imports first, in the file's order, then the other
// declared resources; every name a pass or "outputs" uses is a known resource or a valid level
// or layer of one. Nullopt where the general reader would report an error.
std::optional<Graph> join(Parts& parts, const std::string& file) {
  Graph g;
  g.file = file;
  if (parts.viewportCount == 2) {
    g.viewportWidth = parts.viewport[0];
    g.viewportHeight = parts.viewport[1];
  }
  // The declared list becomes Graph::resources in place, with the imports moved to its front:
  // a copy would touch as many pages again.
  std::unordered_set<std::string_view> imported;
  std::vector<ResourceDesc> front;
  for (const ImportName& i : parts.imports) {
    if (!imported.insert(i.name).second) return std::nullopt;
    if (parts.declaredNames.count(i.name)) {
      for (const ResourceDesc& r : parts.declared)  // a few imports: a scan is enough
        if (r.name == i.name) front.push_back(r);
      front.back().imported = true;
    } else if (const ResourceDesc* standard = importedDefault(i.name)) {
      front.push_back(*standard);
      front.back().loc = i.loc;
    } else {
      return std::nullopt;
    }
  }
  g.resources = std::move(parts.declared);
  if (!front.empty()) {
    g.resources.erase(std::remove_if(g.resources.begin(), g.resources.end(),
                                     [&](const ResourceDesc& r) { return imported.count(r.name); }),
                      g.resources.end());
    g.resources.insert(g.resources.begin(), std::make_move_iterator(front.begin()),
                       std::make_move_iterator(front.end()));
  }

  const auto known = [&](const std::string& name) {
    if (parts.declaredNames.count(name) || importedDefault(name)) return true;
    const auto leaf = parseSubresourceName(name);
    if (!leaf) return false;
    for (const ResourceDesc& r : g.resources)  // rare: only names with a level or layer
      if (r.name == leaf->base) return !leafProblem(*leaf, r.levels, r.layers);
    return false;
  };
  for (const PassDesc& p : parts.passes)
    for (const auto* list : {&p.reads, &p.writes, &p.modifies})
      for (const std::string& name : *list)
        if (!known(name)) return std::nullopt;
  std::unordered_set<std::string_view> outputs;
  for (const std::string& name : parts.outputs)
    if (!outputs.insert(name).second || !known(name)) return std::nullopt;
  g.passes = std::move(parts.passes);
  g.outputs = std::move(parts.outputs);
  return g;
}

}  // namespace

std::optional<Graph> readGraphFast(std::string_view text, const std::string& file) {
  if (!json::precheckText(text, file)) return std::nullopt;
  FastReader reader(text, file);
  // Every pass and every resource is an object, so the file's '{' count bounds both lists.
  // Reserving that much costs address space only (pages are touched when used) and spares the
  // copies and first touches of growing lists of 200-300-byte entries (a third of the load).
  const size_t objects = size_t(std::count(text.begin(), text.end(), '{'));
  reader.parts.passes.reserve(objects);
  reader.parts.declared.reserve(objects);
  reader.parts.declaredNames.reserve(objects);
  if (!Value::sax_parse(text.data(), text.data() + text.size(), &reader)) return std::nullopt;
  if (!reader.parts.hasPasses || !reader.parts.hasOutputs) return std::nullopt;
  return join(reader.parts, file);
}

}  // namespace fx::graph
