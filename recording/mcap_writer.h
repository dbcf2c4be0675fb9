// A writer of MCAP files (https://mcap.dev/spec): Header, Schema/Channel/Message records either
// in Chunks (zstd, lz4 or uncompressed) followed by their MessageIndex records, or directly in
// the data section; then DataEnd with the data-section CRC, a summary section (Schemas,
// Channels, Statistics, ChunkIndexes) grouped by opcode, SummaryOffset records, Footer (with the
// summary CRC) and the closing magic. Every CRC is filled.
//
// Not thread safe: one writing thread. Close() (or the destructor) finalises the file; until
// then the file is a valid prefix that the reader can recover messages from.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "recording/compression.h"
#include "recording/mcap_format.h"

namespace coopnav::recording {

struct McapWriterOptions {
  std::string profile = "ros2";
  std::string library = "coopnav_recording";
  bool chunked = true;  // false: records straight in the data section, no chunk indexes
  Compression compression = Compression::kZstd;
  uint64_t chunk_size_bytes = 1 << 20;  // uncompressed records per chunk before it is flushed
};

class McapWriter {
 public:
  McapWriter() = default;
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Creates (truncates) the file and writes the magic and Header.
  bool Open(const std::string& path, const McapWriterOptions& options);

  // Returns the new id (1, 2, ...); 0 on failure (see error()).
  uint16_t AddSchema(const std::string& name, const std::string& encoding, const std::string& data);
  // schema_id 0 means "no schema". Returns the new id (1, 2, ...); 0 on failure.
  uint16_t AddChannel(uint16_t schema_id, const std::string& topic,
                      const std::string& message_encoding,
                      const std::map<std::string, std::string>& metadata = {});

  // Times are nanoseconds (UNIX epoch for our recordings). Messages need not arrive in log-time
  // order; readers sort.
  bool WriteMessage(uint16_t channel_id, uint32_t sequence, uint64_t log_time,
                    uint64_t publish_time, const uint8_t* data, size_t size);

  // Flushes the open chunk to the file and the OS (a crash after this loses nothing before it).
  bool Flush();
  // Writes everything after the data section and closes the file. Idempotent.
  bool Close();

  bool is_open() const { return file_ != nullptr; }
  const std::string& error() const { return error_; }
  uint64_t message_count() const { return stats_.message_count; }
  uint64_t bytes_written() const { return position_; }

 private:
  // Append to the file, updating the running CRC and the position.
  bool WriteOut(const std::vector<uint8_t>& bytes) { return WriteOut(bytes.data(), bytes.size()); }
  bool WriteOut(const uint8_t* data, size_t size);
  bool FlushChunk();
  void AddToDataOrChunk(const std::vector<uint8_t>& record);
  bool Fail(const std::string& what);

  McapWriterOptions options_;
  std::FILE* file_ = nullptr;
  std::string path_;
  std::string error_;
  uint64_t position_ = 0;
  uint32_t data_crc_ = 0;  // over everything written before DataEnd
  bool in_summary_ = false;
  uint32_t summary_crc_ = 0;  // from the summary start on

  std::vector<mcap::Schema> schemas_;
  std::vector<mcap::Channel> channels_;
  std::vector<mcap::ChunkIndex> chunk_indexes_;
  mcap::Statistics stats_;

  // The open chunk: uncompressed records, time range and per-channel message index.
  std::vector<uint8_t> chunk_;
  uint64_t chunk_start_time_ = 0;
  uint64_t chunk_end_time_ = 0;
  bool chunk_has_messages_ = false;
  std::map<uint16_t, mcap::MessageIndex> chunk_index_;
  std::vector<uint8_t> scratch_;     // reused record buffer
  std::vector<uint8_t> compressed_;  // reused compression output
};

}  // namespace coopnav::recording
