#include "recording/compression.h"

#include <lz4frame.h>
#include <zstd.h>

#include <cstring>

namespace coopnav::recording {
namespace {

// A chunk's declared size comes from the file; refuse absurd values before allocating so a
// corrupt length cannot exhaust memory. Our writer's chunks are a few MiB.
constexpr uint64_t kMaxUncompressedChunk = uint64_t{1} << 31;
// Largest expansions the formats allow: a zstd RLE block turns 4 bytes into 128 KiB; an lz4
// sequence encodes at most 255 bytes of match length per byte.
constexpr uint64_t kMaxZstdRatio = 32768;
constexpr uint64_t kMaxLz4Ratio = 256;

// zstd level 3: its default, the usual speed/size balance for logs written in real time.
constexpr int kZstdLevel = 3;

}  // namespace

std::string_view CompressionName(Compression c) {
  switch (c) {
    case Compression::kNone:
      return "";
    case Compression::kZstd:
      return "zstd";
    case Compression::kLz4:
      return "lz4";
  }
  return "";
}

std::optional<Compression> ParseCompression(std::string_view name) {
  if (name.empty() || name == "none") return Compression::kNone;
  if (name == "zstd") return Compression::kZstd;
  if (name == "lz4") return Compression::kLz4;
  return std::nullopt;
}

bool Compress(Compression c, const uint8_t* data, size_t size, std::vector<uint8_t>* out,
              std::string* error) {
  switch (c) {
    case Compression::kNone:
      out->assign(data, data + size);
      return true;
    case Compression::kZstd: {
      out->resize(ZSTD_compressBound(size));
      const size_t n = ZSTD_compress(out->data(), out->size(), data, size, kZstdLevel);
      if (ZSTD_isError(n)) {
        *error = std::string("zstd compression failed: ") + ZSTD_getErrorName(n);
        return false;
      }
      out->resize(n);
      return true;
    }
    case Compression::kLz4: {
      LZ4F_preferences_t prefs;
      std::memset(&prefs, 0, sizeof(prefs));
      prefs.frameInfo.contentSize = size;
      out->resize(LZ4F_compressFrameBound(size, &prefs));
      const size_t n = LZ4F_compressFrame(out->data(), out->size(), data, size, &prefs);
      if (LZ4F_isError(n)) {
        *error = std::string("lz4 compression failed: ") + LZ4F_getErrorName(n);
        return false;
      }
      out->resize(n);
      return true;
    }
  }
  *error = "unknown compression";
  return false;
}

bool Decompress(std::string_view compression, const uint8_t* data, size_t size,
                uint64_t uncompressed_size, std::vector<uint8_t>* out, std::string* error) {
  if (uncompressed_size > kMaxUncompressedChunk) {
    *error = "chunk declares " + std::to_string(uncompressed_size) +
             " uncompressed bytes, more than the 2 GiB this reader accepts";
    return false;
  }
  const auto want = static_cast<size_t>(uncompressed_size);
  if (compression.empty()) {
    if (size != want) {
      *error = "uncompressed chunk holds " + std::to_string(size) + " bytes but declares " +
               std::to_string(want);
      return false;
    }
    out->assign(data, data + size);
    return true;
  }
  // The declared size comes from the file: check it against what the compressed bytes can
  // possibly hold before allocating it, or a 1 kB file makes the reader allocate and clear
  // 2 GiB (found by fuzz/mcap_fuzzer.cc; fuzz/regressions/mcap/).
  if (compression == "zstd") {
    if (ZSTD_findFrameCompressedSize(data, size) == size) {  // one frame: its header knows
      const unsigned long long content = ZSTD_getFrameContentSize(data, size);
      if (content != ZSTD_CONTENTSIZE_UNKNOWN && content != ZSTD_CONTENTSIZE_ERROR &&
          content != uncompressed_size) {
        *error = "zstd chunk frame holds " + std::to_string(content) + " bytes, declared " +
                 std::to_string(want);
        return false;
      }
    }
    if (want / kMaxZstdRatio > size) {
      *error = "chunk declares " + std::to_string(want) + " uncompressed bytes from " +
               std::to_string(size) + " zstd bytes, beyond zstd's maximum ratio";
      return false;
    }
  } else if (compression == "lz4") {
    if (want / kMaxLz4Ratio > size) {
      *error = "chunk declares " + std::to_string(want) + " uncompressed bytes from " +
               std::to_string(size) + " lz4 bytes, beyond lz4's maximum ratio";
      return false;
    }
  } else {
    *error = "unsupported chunk compression \"" + std::string(compression) + "\"";
    return false;
  }
  out->resize(want);
  if (compression == "zstd") {
    const size_t n = ZSTD_decompress(out->data(), want, data, size);
    if (ZSTD_isError(n)) {
      *error = std::string("zstd decompression failed: ") + ZSTD_getErrorName(n);
      return false;
    }
    if (n != want) {
      *error = "zstd chunk decompressed to " + std::to_string(n) + " bytes, declared " +
               std::to_string(want);
      return false;
    }
    return true;
  }
  if (compression == "lz4") {
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION))) {
      *error = "cannot create lz4 decompression context";
      return false;
    }
    size_t produced = 0, consumed = 0;
    size_t hint = 1;
    // Feed the whole frame; LZ4F_decompress may need several calls to drain it.
    while (hint != 0 && consumed < size) {
      size_t dst_size = want - produced;
      size_t src_size = size - consumed;
      hint = LZ4F_decompress(ctx, out->data() + produced, &dst_size, data + consumed, &src_size,
                             nullptr);
      if (LZ4F_isError(hint)) {
        *error = std::string("lz4 decompression failed: ") + LZ4F_getErrorName(hint);
        LZ4F_freeDecompressionContext(ctx);
        return false;
      }
      produced += dst_size;
      consumed += src_size;
      if (dst_size == 0 && src_size == 0) break;  // no progress: output full or input stuck
    }
    LZ4F_freeDecompressionContext(ctx);
    if (hint != 0 || produced != want) {
      *error = "lz4 chunk is truncated or decompressed to " + std::to_string(produced) +
               " bytes, declared " + std::to_string(want);
      return false;
    }
    return true;
  }
  *error = "unsupported chunk compression \"" + std::string(compression) + "\"";
  return false;
}

}  // namespace coopnav::recording
