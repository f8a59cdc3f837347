// The one size reader (engine/graph/size_read.h), shared by graph-file resources and effect
// passes: each shape, "of" kept as written with its location, and each rule's message.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "engine/graph/size_read.h"

using namespace fx;
using namespace fx::graph;

namespace {

Result<SizeSpec> read(const std::string& size) {
  auto doc = json::Document::parse("{\"size\": " + size + "}", "s.json");
  REQUIRE_MESSAGE(doc.ok(), errorText(doc));
  return readSize(*doc->root().find("size"), "size of pass 'p'");
}

std::string error(const std::string& size) {
  auto r = read(size);
  REQUIRE_FALSE(r.ok());
  return formatErrors(r.errors());
}

}  // namespace

TEST_CASE("size read: the shapes") {
  auto viewport = read(R"({"scale": [1, 0.25]})");
  REQUIRE_MESSAGE(viewport.ok(), errorText(viewport));
  CHECK(viewport->mode == SizeSpec::Mode::viewport);
  CHECK(viewport->scaleX == 1.0);
  CHECK(viewport->scaleY == 0.25);
  CHECK(viewport->relativeTo.empty());

  auto relative = read(R"({"scale": 0.5, "of": "src"})");
  REQUIRE_MESSAGE(relative.ok(), errorText(relative));
  CHECK(relative->mode == SizeSpec::Mode::relative);
  CHECK(relative->scaleX == 0.5);
  CHECK(relative->scaleY == 0.5);
  CHECK(relative->relativeTo == "src");  // kept as written: the caller knows what it names
  CHECK(relative->relativeLoc.line == 1);
  CHECK(relative->relativeLoc.col == 31);  // the value of "of"

  auto same = read(R"({"of": "src"})");
  REQUIRE_MESSAGE(same.ok(), errorText(same));
  CHECK(same->mode == SizeSpec::Mode::relative);
  CHECK(same->scaleX == 1.0);

  auto absolute = read(R"({"width": 64, "height": 36})");
  REQUIRE_MESSAGE(absolute.ok(), errorText(absolute));
  CHECK(absolute->mode == SizeSpec::Mode::absolute);
  CHECK(absolute->width == 64);
  CHECK(absolute->height == 36);
}

TEST_CASE("size read: one rule, one message, named by the caller's `what`") {
  CHECK(error("{}") ==
        "s.json:1:10: error: size of pass 'p' needs 'scale' (with an optional 'of') or 'width' "
        "and 'height'\n");
  CHECK(error(R"({"of": "a", "width": 4, "height": 4})") ==
        "s.json:1:10: error: size of pass 'p' mixes 'scale'/'of' with 'width'/'height'; use one "
        "or the other\n");
  CHECK(error(R"({"scale": 20, "width": 4})") ==
        "s.json:1:10: error: size of pass 'p' mixes 'scale'/'of' with 'width'/'height'; use one "
        "or the other\n");
  CHECK(error(R"({"height": 4})") ==
        "s.json:1:10: error: size of pass 'p' is missing required key 'width'\n");
  CHECK(error(R"({"scale": [0.5]})") ==
        "s.json:1:20: error: expected [sx, sy] for 'scale', got an array of 1 values\n");
  CHECK(error(R"({"scale": -1})") ==
        "s.json:1:20: error: 'scale' must be greater than 0, got -1\n");
  CHECK(error(R"({"scael": 1})") ==
        "s.json:1:11: error: unknown key 'scael' in size of pass 'p'; did you mean 'scale'?\n");
  CHECK(error("0.5") ==
        "s.json:1:10: error: expected an object ({\"scale\": s}, {\"scale\": s, \"of\": name} or "
        "{\"width\": w, \"height\": h}) for 'size', got a number (0.5)\n");
}

TEST_CASE("size read: scales have no upper bound here; the compiler checks resolved sizes") {
  auto big = read(R"({"scale": 100})");
  REQUIRE_MESSAGE(big.ok(), errorText(big));
  CHECK(big->scaleX == 100.0);
}
