// Chunk compression with the two well-known MCAP formats: "zstd" (a Zstandard frame) and "lz4"
// (an LZ4 *frame*, not a raw block), plus "" for none.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace coopnav::recording {

enum class Compression { kNone, kZstd, kLz4 };

// The name stored in Chunk records: "", "zstd" or "lz4".
std::string_view CompressionName(Compression c);
// Also accepts "none" for "" (command-line spelling).
std::optional<Compression> ParseCompression(std::string_view name);

// Replaces *out with the compressed bytes. False (with *error) only on a library failure.
bool Compress(Compression c, const uint8_t* data, size_t size, std::vector<uint8_t>* out,
              std::string* error);

// Decompresses exactly `uncompressed_size` bytes into *out. Rejects unknown formats, corrupt
// input and size mismatches with an error; never writes past what it allocated.
bool Decompress(std::string_view compression, const uint8_t* data, size_t size,
                uint64_t uncompressed_size, std::vector<uint8_t>* out, std::string* error);

}  // namespace coopnav::recording
