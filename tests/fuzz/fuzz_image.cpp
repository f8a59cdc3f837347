// PNG, Radiance HDR and PFM files (engine/core/image.h), decoded from memory as loadImage
// decodes a file: the format is picked from the first byte, as each format's signature starts
// ('P' for PFM, '#' for HDR, anything else is tried as PNG), so each seed's mutations stay with
// its reader.
#include <vector>

#include "engine/core/image.h"
#include "tests/fuzz/fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::vector<unsigned char> bytes(data, data + size);
  const char first = size > 0 ? char(data[0]) : '\0';
  const char* path = first == 'P' ? "fuzz.pfm" : first == '#' ? "fuzz.hdr" : "fuzz.png";
  fx::fuzz::consume(fx::decodeImage(bytes, path, fx::ColorSpace::srgb_to_linear));
  return 0;
}
