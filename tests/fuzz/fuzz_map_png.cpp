// A map file as escort-world and escort-map load it (loadMapPng): the input is the file's bytes.
// Bad input must end as an InputError (exit 2, naming the file); a map that loads must be one the
// robots accept: every terrain tile the world makes of it passes their validator, and the tiles
// assemble back to the same map.
#include <unistd.h>
#include <zlib.h>

#include <fstream>
#include <string>

#include "escort/app/map_png.hpp"
#include "escort/core/error.hpp"
#include "escort/wire/convert.hpp"
#include "fuzz_common.hpp"

using namespace escort;

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t max_size);

// libpng refuses a chunk whose CRC is wrong: after each mutation the CRCs are made right again, so
// that mutated sizes, bit depths and compressed rows reach the decoder instead of its CRC check.
extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t max_size,
                                               unsigned int /*seed*/) {
  size = LLVMFuzzerMutate(data, size, max_size);
  const auto be32 = [&](std::size_t at) {
    return static_cast<std::uint32_t>(data[at]) << 24 | data[at + 1] << 16 | data[at + 2] << 8 | data[at + 3];
  };
  for (std::size_t at = 8; at + 12 <= size;) {  // chunks after the 8-byte signature: length, type, data, CRC
    const std::size_t len = be32(at);
    if (len > size - at - 12) break;
    const auto crc = static_cast<std::uint32_t>(crc32(0, data + at + 4, static_cast<uInt>(len + 4)));
    for (int i = 0; i < 4; ++i) data[at + 8 + len + i] = static_cast<std::uint8_t>(crc >> (24 - 8 * i));
    at += len + 12;
  }
  return size;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/escort-fuzz-map-" + std::to_string(::getpid()) + ".png";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) fuzz::finding("cannot write " + path);
  }
  TerrainMap map;
  try {
    map = app::loadMapPng(path);
  } catch (const InputError&) {
    return 0;
  }
  const auto limits = wire::limitsFor(fuzz::params(), map.width(), map.height());
  wire::TerrainAssembler assembler;
  for (const auto& t : wire::toTiles(map)) {
    if (const auto r = wire::validate(t, &limits); r != wire::Reason::OK)
      fuzz::finding(std::string("a loaded map's tile fails the validator: ") + wire::toString(r));
    assembler.add(t);
  }
  const auto back = assembler.map();
  if (!(back.cells == map.cells) || back.start != map.start || back.goal != map.goal)
    fuzz::finding("the tiles do not assemble back to the loaded map");
  return 0;
}
