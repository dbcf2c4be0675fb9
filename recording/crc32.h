// CRC-32 as MCAP uses it (the zlib/PNG CRC: reflected polynomial 0xEDB88320, initial value and
// final xor 0xFFFFFFFF), table-driven, computable incrementally over pieces of a stream.
#pragma once

#include <cstddef>
#include <cstdint>

namespace coopnav::recording {

// Continues `crc` (the value returned for the preceding bytes; 0 to start) over [data, data+size).
// Crc32(b, n1 + n2) == Crc32(b + n1, n2, Crc32(b, n1)).
uint32_t Crc32(const void* data, size_t size, uint32_t crc = 0);

}  // namespace coopnav::recording
