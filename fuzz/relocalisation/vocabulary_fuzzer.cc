// Fuzzes Vocabulary::Parse (the vocabulary file shipped in config/vocabulary/): any bytes must be refused
// with a message or parsed into a vocabulary that round-trips and whose descent terminates. Inputs whose
// first byte is odd get a valid CRC-32 patched in, so that the structural checks behind the checksum are
// reached too.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <zlib.h>

#include "core/relocalisation/vocabulary.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (size > 4 && (data[0] & 1u) != 0) {
    const std::uint32_t crc = static_cast<std::uint32_t>(
        crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uInt>(size - 4)));
    for (std::size_t i = 0; i < 4; ++i) bytes[size - 4 + i] = static_cast<char>((crc >> (8 * i)) & 0xffu);
    bytes[0] = 'W';  // keep the magic reachable
  }
  wsdf::Vocabulary vocabulary;
  std::string error;
  if (!wsdf::Vocabulary::Parse(bytes, &vocabulary, &error)) {
    if (error.empty()) std::abort();
    return 0;
  }
  if (vocabulary.Serialize() != bytes) std::abort();
  wsdf::OrbDescriptor d{};
  for (std::size_t i = 0; i < d.size(); ++i) d[i] = static_cast<std::uint8_t>(i * 37u);
  if (!vocabulary.empty() && vocabulary.WordOf(d) >= vocabulary.num_words()) std::abort();
  return 0;
}
