// The GLSL include resolver and the compile-log mapper (engine/effect/glsl_source.h).
//
// The input is up to four GLSL files and a driver log, separated by lines "#--": a.glsl,
// b.glsl, c.glsl and d.glsl in a scratch folder (which is the only folder includes may reach),
// then the log. a.glsl is loaded with its includes, and the log is mapped back onto it, as
// a failed compile would be.
#include <string>
#include <vector>

#include "engine/effect/glsl_source.h"
#include "tests/fuzz/fuzz_util.h"

namespace {

std::vector<std::string> split(const std::string& input) {
  std::vector<std::string> parts;
  const std::string separator = "\n#--\n";
  size_t start = 0;
  for (size_t at; (at = input.find(separator, start)) != std::string::npos && parts.size() < 4;
       start = at + separator.size())
    parts.push_back(input.substr(start, at - start));
  parts.push_back(input.substr(start));
  return parts;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& dir = fx::fuzz::scratchDir();
  const std::vector<std::string> parts = split(fx::fuzz::text(data, size));
  const char* names[] = {"a.glsl", "b.glsl", "c.glsl", "d.glsl"};
  for (size_t i = 0; i < 4; ++i) {
    const std::string& part = i < parts.size() && i < 4 ? parts[i] : std::string();
    fx::fuzz::writeFile(dir + "/" + names[i], reinterpret_cast<const uint8_t*>(part.data()),
                        part.size());
  }
  auto source = fx::effect::loadGlsl(dir + "/a.glsl", {dir});
  fx::fuzz::consume(source);
  if (!source) return 0;
  (void)fx::effect::driverText(source.value());
  const std::string log = parts.size() > 4 ? parts[4] : std::string();
  const fx::Errors mapped =
      fx::effect::mapCompileLog(log, source.value(), {dir + "/a.glsl"}, {{"FX_COMPUTE", "1"}});
  (void)fx::formatErrors(mapped);
  return 0;
}
