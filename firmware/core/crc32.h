// CRC-32 of the integrity layer's lines (docs/protocol.md): the IEEE 802.3 / zlib CRC-32
// (reflected polynomial 0xEDB88320, initial value and final XOR 0xFFFFFFFF; "123456789" gives
// 0xCBF43926). Header-only so that the firmware and the host compute it with the very same code.
//
// Why not Marlin's 8-bit XOR: at a few percent of damaged bytes a job has thousands of damaged
// lines, and two faults in one line cancel in an XOR often enough to pass a changed move. A
// CRC-32 finds every error of up to 3 bits and every burst up to 32 bits in a line, and any other
// damage (lost, doubled or shifted bytes) with a chance of 1 in 2^32 of a miss.
// Bitwise, without a table: 8 shifts per byte is a few microseconds per line on a Cortex-M0+, and
// saves the 1 KB table's flash and cache.
#pragma once
#include <stddef.h>
#include <stdint.h>

namespace fw {

constexpr uint32_t crc32_update(uint32_t crc, const char* data, size_t len) {
  crc = ~crc;
  for (size_t i = 0; i < len; ++i) {
    crc ^= static_cast<uint8_t>(data[i]);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

constexpr uint32_t crc32(const char* data, size_t len) {
  return crc32_update(0, data, len);
}

static_assert(crc32("123456789", 9) == 0xCBF43926u, "the standard CRC-32 check value");

// The checksum field of a numbered line is the CRC as exactly 8 hex digits.
constexpr size_t kCrcDigits = 8;

}  // namespace fw
