// Chain edits and the save round trip, without a window.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/chain_model.h"
#include "engine/effect/chain_file.h"

namespace fs = std::filesystem;
using fx::viewer::ChainModel;

namespace {

std::vector<std::string> effectPath() { return {std::string(FXGRAPH_SOURCE_DIR) + "/effects"}; }
// The model's edits are tested on the post-processing chain (bloom, grade, tint, tonemap; the
// default chain before the scene-buffer effects), whose four entries and lines they lean on.
std::string defaultChain() {
  return std::string(FXGRAPH_SOURCE_DIR) + "/assets/chains/bench/post_default.json";
}
std::vector<std::string> names(const ChainModel& m) {
  std::vector<std::string> out;
  for (const auto& e : m.chain().entries) out.push_back(e.name.empty() ? e.effect : e.name);
  return out;
}
std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
// Equal as chains: effects, names, flags, masks, typed values, resolved paths.
void checkEqual(const fx::effect::Chain& a, const fx::effect::Chain& b) {
  CHECK(fs::weakly_canonical(a.scene) == fs::weakly_canonical(b.scene));
  CHECK(fs::weakly_canonical(a.input) == fs::weakly_canonical(b.input));
  REQUIRE(a.entries.size() == b.entries.size());
  for (size_t i = 0; i < a.entries.size(); ++i) {
    const auto &x = a.entries[i], &y = b.entries[i];
    CHECK(x.effect == y.effect);
    CHECK(x.name == y.name);
    CHECK(x.enabled == y.enabled);
    CHECK(x.mask == y.mask);
    REQUIRE(x.params.size() == y.params.size());
    for (const auto& [k, v] : x.params) {
      REQUIRE(y.params.count(k));
      const auto& w = y.params.at(k);
      for (int c = 0; c < 4; ++c) CHECK(v.v[c] == doctest::Approx(w.v[c]).epsilon(1e-6));
      if (!v.path.empty()) CHECK(fs::weakly_canonical(v.path) == fs::weakly_canonical(w.path));
    }
  }
}

}  // namespace

TEST_CASE("chain model: load the default chain with typed parameters") {
  ChainModel m(effectPath());
  REQUIRE(m.load(defaultChain()));
  CHECK(names(m) == std::vector<std::string>{"bloom", "color_grade", "tint_gradient", "tonemap"});
  CHECK(m.param(0, "levels")->v[0] == 5);
  CHECK(!m.description().empty());
  CHECK(m.param(0, "nope") == nullptr);
  // And the default chain itself: the scene-buffer effects, then the post-processing.
  REQUIRE(m.load(std::string(FXGRAPH_SOURCE_DIR) + "/assets/chains/default.json"));
  CHECK(names(m) == std::vector<std::string>{"ssao", "depth_of_field", "motion_blur", "bloom",
                                             "color_grade", "tint_gradient", "tonemap"});
  CHECK(m.param(3, "levels")->v[0] == 5);
}

TEST_CASE("chain model: add, remove, reorder, duplicate, enable, mask") {
  ChainModel m(effectPath());
  REQUIRE(m.load(defaultChain()));
  const int r0 = m.revision();
  REQUIRE(m.add("negative", 1));
  CHECK(names(m)[1] == "negative");
  CHECK(m.revision() > r0);
  CHECK(!m.add("no_such_effect"));
  CHECK(m.size() == 5);
  CHECK(m.move(1, 4));
  CHECK(names(m) ==
        std::vector<std::string>{"bloom", "color_grade", "tint_gradient", "tonemap", "negative"});
  CHECK(!m.move(0, 9));
  CHECK(m.duplicate(0));
  CHECK(names(m)[1] == "bloom_2");
  CHECK(m.chain().entries[1].params.at("levels").v[0] == 5);
  REQUIRE(m.add("bloom"));  // a repeat gets a unique instance name
  CHECK(names(m).back() == "bloom_3");
  CHECK(m.remove(1));
  CHECK(!m.remove(42));
  CHECK(m.setEnabled(0, false));
  CHECK(!m.chain().entries[0].enabled);
  CHECK(m.setMask(2, "window"));
  CHECK(m.chain().entries[2].mask == "window");
  fx::effect::ParamValue v;
  v.v[0] = 0.7;
  CHECK(m.setParam(0, "intensity", v));
  CHECK(m.param(0, "intensity")->v[0] == 0.7);
  CHECK(!m.setParam(0, "nope", v));
  CHECK(m.resetParam(0, "intensity"));
  CHECK(m.param(0, "intensity")->v[0] != 0.7);
}

TEST_CASE("chain model: save round trip reloads an equal chain, and saving twice is stable") {
  ChainModel m(effectPath());
  REQUIRE(m.load(defaultChain()));
  REQUIRE(m.duplicate(1));
  REQUIRE(m.setEnabled(2, false));
  REQUIRE(m.setMask(3, "window"));
  fx::effect::ParamValue v;
  v.v[0] = 0.35f;  // a float from a slider is written as 0.35, not 0.3499999940395355
  REQUIRE(m.setParam(0, "intensity", v));
  const fs::path dir = fs::temp_directory_path() / "fxgraph_viewer_test" / "chains";
  fs::create_directories(dir);
  const std::string path = (dir / "saved.json").string();
  REQUIRE(m.save(path));
  const std::string text = readText(path);
  CHECK(text.find("0.35,") != std::string::npos);
  CHECK(text.find("\"enabled\": false") != std::string::npos);
  CHECK(text.find("\"operator\": \"aces_hill\"") != std::string::npos);

  ChainModel back(effectPath());
  REQUIRE(back.load(path));
  checkEqual(m.chain(), back.chain());
  CHECK(back.description() == m.description());
  const std::string again = (dir / "again.json").string();
  REQUIRE(back.save(again));
  CHECK(readText(again) == text);
  fs::remove_all(dir.parent_path());
}

TEST_CASE("chain model: an area replaces a mask, and a mask an area; both survive a save") {
  ChainModel m(effectPath());
  REQUIRE(m.load(defaultChain()));
  REQUIRE(m.setMask(1, "window"));
  fx::effect::ChainArea area;
  area.center = {0.5f, 1.25f, -4.0f};
  area.size = {2.0f, 1.0f, 0.5f};
  const int r0 = m.revision();
  CHECK(m.setArea(1, area));
  CHECK(m.revision() > r0);
  CHECK(m.chain().entries[1].mask.empty());
  REQUIRE(m.chain().entries[1].area);
  CHECK(!m.setArea(42, area));
  area.size = {1.5f, 1.5f, 1.5f};  // a cube: written as one edge length
  REQUIRE(m.setArea(2, area));
  REQUIRE(m.setMask(3, "window"));
  const fs::path dir = fs::temp_directory_path() / "fxgraph_viewer_test_area";
  fs::create_directories(dir);
  const std::string path = (dir / "area.json").string();
  REQUIRE(m.save(path));
  ChainModel back(effectPath());
  REQUIRE_MESSAGE(back.load(path), readText(path));
  for (int i : {1, 2}) {
    REQUIRE(back.chain().entries[size_t(i)].area);
    const fx::effect::ChainArea& a = *back.chain().entries[size_t(i)].area;
    const fx::effect::ChainArea& b = *m.chain().entries[size_t(i)].area;
    for (int k = 0; k < 3; ++k) {
      CHECK(a.center[size_t(k)] == doctest::Approx(b.center[size_t(k)]));
      CHECK(a.size[size_t(k)] == doctest::Approx(b.size[size_t(k)]));
    }
  }
  CHECK(back.chain().entries[3].mask == "window");
  CHECK_FALSE(back.chain().entries[3].area);
  CHECK(m.setMask(1, ""));
  CHECK_FALSE(m.chain().entries[1].area);
  fs::remove_all(dir);
}

TEST_CASE("chain model: a failed load keeps the chain") {
  ChainModel m(effectPath());
  REQUIRE(m.load(defaultChain()));
  const fs::path bad = fs::temp_directory_path() / "fxgraph_viewer_bad.json";
  std::ofstream(bad) << "{\"effects\": [{\"effect\": \"bloom\", \"params\": {\"nope\": 1}}]}";
  auto st = m.load(bad.string());
  CHECK(!st);
  CHECK(m.size() == 4);
  fs::remove(bad);
}

TEST_CASE("chain model: the model's document maps back to the user's lines, entries moved") {
  ChainModel m(effectPath());
  REQUIRE(m.load(defaultChain()));
  REQUIRE(m.move(3, 0));          // tonemap, the file's entry 3 (line 11), first
  REQUIRE(m.add("negative", 1));  // not in the file
  auto doc = m.document();
  REQUIRE_MESSAGE(doc.ok(), fx::errorText(doc));
  CHECK(doc->file() == m.file());
  REQUIRE(doc->text().find("\"tonemap\"") < doc->text().find("\"bloom\""));

  const std::string text = readText(defaultChain());
  size_t lineStart = 0;
  for (int line = 1; line < 11; ++line) lineStart = text.find('\n', lineStart) + 1;
  const std::string line11 = text.substr(lineStart, text.find('\n', lineStart) - lineStart);
  const fx::SourceLoc exposure = m.userLoc(doc->loc("/effects/0/params/exposure"), doc.value());
  CHECK(exposure.file == defaultChain());
  CHECK(exposure.line == 11);
  CHECK(exposure.col == int(line11.find("0.0}}")) + 1);
  CHECK(m.userLoc(doc->loc("/effects/2"), doc.value()).line == 6);  // bloom
  CHECK(m.userLoc(doc->loc("/effects/1"), doc.value()).line == 5);  // new: the "effects" array
  CHECK(m.userLoc(doc->loc("/effects/1/effect"), doc.value()).line == 5);  // inside it, too
  const fx::SourceLoc elsewhere{"/x/effect.json", 3, 4};                   // another file: as it is
  CHECK(m.userLoc(elsewhere, doc.value()).file == elsewhere.file);
  CHECK(m.userLoc(elsewhere, doc.value()).line == 3);

  // Saved to its own file, the file reads as the document: every location maps to itself.
  const fs::path dir = fs::temp_directory_path() / "fxgraph_viewer_test_lines";
  fs::create_directories(dir);
  const fs::path copy = dir / "chain.json";
  {
    std::ofstream(copy, std::ios::binary)
        << "{\"effects\": [\n  {\"effect\": \"bloom\", \"params\": {\"intensity\": 0.35}},\n"
           "  {\"effect\": \"tonemap\", \"params\": {\"exposure\": 0.5}}\n]}\n";
  }
  ChainModel c(effectPath());
  REQUIRE(c.load(copy.string()));
  REQUIRE(c.move(1, 0));
  REQUIRE(c.save(copy.string()));
  auto saved = c.document();
  REQUIRE(saved.ok());
  CHECK(saved->text() == readText(copy.string()));
  const fx::SourceLoc at = saved->loc("/effects/0/params/exposure");
  CHECK(c.userLoc(at, saved.value()).line == at.line);
  CHECK(c.userLoc(at, saved.value()).col == at.col);
  fs::remove_all(dir);
}
