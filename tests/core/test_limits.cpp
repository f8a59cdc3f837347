// The limits of engine/core/limits.h as the core readers enforce them (docs/reliability.md):
// hostile JSON, files that are not regular, paths too long, images that claim too many pixels,
// and messages that cannot be forged or cut.
#include <doctest/doctest.h>
#include <pthread.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>

#include "engine/core/error_ids.h"
#include "engine/core/error_text.h"
#include "engine/core/file_read.h"
#include "engine/core/image.h"
#include "engine/core/json_doc.h"
#include "engine/core/limits.h"
#include "tests/core/test_image_util.h"
#include "tests/error_id_lists.h"

using namespace fx;
using fx::test::errorIds;
using fx::test::scratchPath;

namespace {

using Lines = std::vector<std::string>;

// Runs `fn` on a thread with a 256 KiB stack, so a parser that recurses once per nesting level
// crashes on 70,000 levels here even where the main thread's stack would survive it.
template <class Fn>
void onSmallStack(Fn fn) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, 256 * 1024);
  pthread_t thread;
  auto trampoline = [](void* p) -> void* {
    (*static_cast<Fn*>(p))();
    return nullptr;
  };
  REQUIRE(pthread_create(&thread, &attr, trampoline, &fn) == 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
}

}  // namespace

TEST_CASE("limits: 70,000 nested arrays or objects are an error at the bracket too deep") {
  Lines arrays, objects;
  onSmallStack([&] {
    arrays = errorIds(
        json::Document::parse(std::string(70000, '[') + std::string(70000, ']'), "deep.json"));
    std::string text;
    for (int i = 0; i < 70000; ++i) text += "{\"a\":";
    text += "1" + std::string(70000, '}');
    objects = errorIds(json::Document::parse(text, "deep.json"));
  });
  // The 258th bracket is the first deeper than 256 levels below the root.
  CHECK(arrays == Lines{"deep.json:1:258: json_too_deep"});
  CHECK(objects == Lines{"deep.json:1:" + std::to_string(257 * 5 + 1) + ": json_too_deep"});
  // Exactly at the limit is fine; brackets inside strings do not count.
  const std::string ok = std::string(256, '[') + "\"[[[[{{{{\"" + std::string(256, ']');
  CHECK(json::Document::parse(ok, "ok.json").ok());
}

TEST_CASE("limits: a NUL byte in JSON text is an error, not the end of the document") {
  const std::string text = std::string("{\"effects\": []}\n") + '\0' + "garbage";
  CHECK(errorIds(json::Document::parse(text, "nul.json")) == Lines{"nul.json:2:1: json_nul_byte"});
  // Inside a string too (where JSON forbids raw control characters anyway).
  CHECK(errorIds(json::Document::parse(std::string("[\"a") + '\0' + "\"]", "nul.json")) ==
        Lines{"nul.json:1:4: json_nul_byte"});
  // Written as an escape it is a valid string value.
  auto escaped = json::Document::parse("[\"a\\u0000b\"]", "ok.json");
  REQUIRE(escaped.ok());
  CHECK(escaped->root().at(0).value().get<std::string>() == std::string("a\0b", 3));
}

TEST_CASE("limits: JSON text above the size limit is refused before parsing") {
  const std::string big(limits::kJsonBytes + 1, ' ');
  CHECK(errorIds(json::Document::parse(big, "big.json")) == Lines{"big.json:1:1: json_too_large"});
}

TEST_CASE("limits: columns on one long line are counted in code points") {
  // 100,000 values on one line: each location is found without rescanning the line.
  std::string text = "[";
  for (int i = 0; i < 100000; ++i) text += (i ? ",\"\xC3\xA9\"" : "\"\xC3\xA9\"");
  text += "]";
  auto doc = json::Document::parse(text, "long.json");
  REQUIRE(doc.ok());
  // Value k starts after "[" and k copies of "\"é\"," (4 code points each).
  CHECK(doc->root().at(0).loc().col == 2);
  CHECK(doc->root().at(99999).loc().col == 2 + 4 * 99999);
  CHECK(doc->root().at(12345).loc().line == 1);
}

TEST_CASE("limits: only regular files are read") {
  const std::string fifo = scratchPath("fifo.json");
  std::filesystem::remove(fifo);
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  // Opening a FIFO with no writer would block forever; reading /dev/zero would never end.
  CHECK(errorIds(json::Document::load(fifo)) == Lines{fifo + ": file_not_regular"});
  CHECK(errorIds(json::Document::load("/dev/zero")) == Lines{"/dev/zero: file_not_regular"});
  CHECK(errorIds(json::Document::load("/dev/urandom")) == Lines{"/dev/urandom: file_not_regular"});
  const std::string fifoPng = scratchPath("fifo.png");
  std::filesystem::remove(fifoPng);
  REQUIRE(mkfifo(fifoPng.c_str(), 0600) == 0);
  CHECK(errorIds(loadImage(fifoPng, ColorSpace::raw)) == Lines{fifoPng + ": file_not_regular"});
  const std::string dir = scratchPath("a_dir.json");
  std::filesystem::create_directories(dir);
  CHECK(errorIds(json::Document::load(dir)) == Lines{dir + ": file_unreadable"});
}

TEST_CASE("limits: a file above its reader's limit is refused before it is read") {
  const std::string path = scratchPath("big.txt");
  test::writeText(path, std::string(100, 'x'));
  auto r = readRegularFile(path, 99, "test file");
  CHECK(errorIds(r) == Lines{path + ": file_too_large"});
  CHECK(readRegularFile(path, 100, "test file").ok());
}

TEST_CASE("limits: a path name longer than 255 bytes or a path over 4096 is an error") {
  const std::string longName = scratchPath(std::string(300, 'a') + ".json");
  CHECK(errorIds(json::Document::load(longName)) == Lines{longName + ": path_component_too_long"});
  CHECK(errorIds(loadImage(longName + ".png", ColorSpace::raw)) ==
        Lines{longName + ".png: path_component_too_long"});
  std::string deep;
  for (int i = 0; i < 500; ++i) deep += "abcdefghi/";
  auto r = json::Document::load(deep + "x.json");
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().id == ErrorId::path_too_long);
  CHECK(checkPathLimits(std::string(255, 'b') + "/" + std::string(255, 'c')).ok());
}

TEST_CASE("limits: a PNG chunk claiming more bytes than the file has is refused before decoding") {
  // fuzz_image's finding: a 2x1 16-bit grey PNG whose IDAT claims 2^30 bytes made stb_image grow
  // its buffer for the image data to 2 GiB for a file of 80 bytes.
  auto bytes = test::makePng(2, 1, 16, 0, {1, 2});
  const size_t idat = 8 + 25;  // the signature, then IHDR's 12 + 13 bytes
  REQUIRE(std::string(reinterpret_cast<const char*>(&bytes[idat + 4]), 4) == "IDAT");
  bytes[idat] = 0x40;
  bytes[idat + 1] = bytes[idat + 2] = bytes[idat + 3] = 0;
  const std::string path = scratchPath("huge_chunk.png");
  test::writeBytes(path, bytes);
  auto r = loadImage(path, ColorSpace::raw);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().str() == path +
                               ": error: corrupt PNG file: chunk 'IDAT' at byte 33 claims "
                               "1073741824 bytes, past the end of the file (" +
                               std::to_string(bytes.size()) + " bytes)");
  // A PNG cut before its IEND chunk is refused too; the untouched file still loads.
  const auto good = test::makePng(2, 1, 16, 0, {1, 2});
  test::writeBytes(path, std::vector<unsigned char>(good.begin(), good.end() - 12));
  CHECK(loadImage(path, ColorSpace::raw).error().message ==
        "corrupt PNG file: it ends before its IEND chunk");
  test::writeBytes(path, good);
  CHECK(loadImage(path, ColorSpace::raw).ok());
}

TEST_CASE("limits: an image header claiming more pixels than the budget is refused") {
  // A 1x1 PNG whose IHDR is patched to 16384x16384 (stb does not check the CRC): 2^28 pixels,
  // 4 GiB as floats, from a file of 70 bytes.
  auto bytes = test::makePng(1, 1, 8, 0, {0});
  for (int k : {16, 20}) {
    bytes[size_t(k)] = 0;
    bytes[size_t(k) + 1] = 0;
    bytes[size_t(k) + 2] = 0x40;
    bytes[size_t(k) + 3] = 0x00;
  }
  const std::string path = scratchPath("huge_pixels.png");
  test::writeBytes(path, bytes);
  auto r = loadImage(path, ColorSpace::raw);
  REQUIRE_FALSE(r.ok());
  CHECK(r.error().id == ErrorId::image_too_large);
  CHECK(r.error().str() == path +
                               ": error: PNG image is 16384x16384, 268435456 pixels, above the "
                               "limit of 67108864");
  // PFM and HDR headers are held to the same budget.
  const std::string pfm = scratchPath("huge.pfm");
  test::writeText(pfm, "PF\n16384 16384\n-1\n");
  CHECK(errorIds(loadImage(pfm, ColorSpace::raw)) == Lines{pfm + ": image_too_large"});
  const std::string hdr = scratchPath("huge.hdr");
  test::writeText(hdr, "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 16384 +X 16384\n");
  CHECK(errorIds(loadImage(hdr, ColorSpace::raw)) == Lines{hdr + ": image_too_large"});
}

TEST_CASE("limits: messages escape control characters so they cannot forge or cut lines") {
  const Error forged =
      makeError(SourceLoc{"a.json", 1, 2}, "unknown effect 'x\nb.json:1:1: error: forged'");
  CHECK(forged.str() == "a.json:1:2: error: unknown effect 'x\n  b.json:1:1: error: forged'");
  const Error cut = makeError(SourceLoc{"a.json", 1, 2}, std::string("name 'a\0b\x1b[31m'", 15));
  CHECK(cut.str() == "a.json:1:2: error: name 'a\\0b\\x1b[31m'");
  CHECK(quoteValue("a\nb") == "'a\\nb'");
  CHECK(quoteValue(std::string("\0", 1)) == "'\\0'");
  // A file name is escaped too, line breaks included.
  CHECK(makeError(SourceLoc{"a\nb.json"}, "x").str() == "a\\nb.json: error: x");
}

TEST_CASE("limits: a long error list is cut, saying how many were left out") {
  Errors errors;
  for (size_t i = 0; i < limits::kErrorsShown + 5; ++i)
    errors.push_back(makeError(SourceLoc{"f.json", int(i) + 1, 1}, "bad"));
  const std::string text = formatErrors(errors);
  CHECK(size_t(std::count(text.begin(), text.end(), '\n')) == limits::kErrorsShown + 1);
  CHECK(text.find("note: 5 more errors left out (the first 100 are shown)\n") != std::string::npos);
  errors.resize(limits::kErrorsShown);
  CHECK(formatErrors(errors).find("note:") == std::string::npos);
}
