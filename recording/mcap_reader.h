// A reader of MCAP files that validates what it reads: both magics, the Footer, the summary CRC,
// every chunk's uncompressed CRC, the data-section CRC (Verify), and every length against the
// bytes that are really there. Malformed input gives false and a message naming the problem and
// its byte offset; it never crashes (the reader is meant to be fuzzed).
//
// Indexed files (Chunk Index records in the summary) are read through the indexes: only chunks
// that overlap the requested time range and contain a requested channel are decompressed, and
// the Message Index records locate the messages inside them. Other files are scanned linearly.
// Either way messages are delivered in log-time order (ties in file order).
//
// The file is memory-mapped read-only; truncating it while a reader has it open is not supported.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "recording/mcap_format.h"

namespace coopnav::recording {

struct McapReaderOptions {
  // A file without a valid end (recording killed, disk full, truncated copy) is normally
  // rejected. With recover = true it opens anyway: the data section is scanned up to the first
  // malformed record and everything before it is readable; recovery_note() says what was cut.
  bool recover = false;
};

struct McapMessageView {
  const mcap::Channel* channel = nullptr;
  uint32_t sequence = 0;
  uint64_t log_time = 0;
  uint64_t publish_time = 0;
  std::span<const uint8_t> data;  // valid only during the visit
};

struct McapReadRange {
  std::vector<std::string> topics;                           // empty = every topic
  uint64_t start_time = 0;                                   // log time, inclusive
  uint64_t end_time = std::numeric_limits<uint64_t>::max();  // log time, exclusive
};

class McapReader {
 public:
  McapReader() = default;
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  bool Open(const std::string& path, const McapReaderOptions& options = {});
  const std::string& error() const { return error_; }

  const mcap::Header& header() const { return header_; }
  const std::map<uint16_t, mcap::Schema>& schemas() const { return schemas_; }
  const std::map<uint16_t, mcap::Channel>& channels() const { return channels_; }
  // From the summary; computed by a scan when the file has none (or was recovered).
  const mcap::Statistics& statistics() const { return statistics_; }
  const std::vector<mcap::ChunkIndex>& chunk_indexes() const { return chunk_indexes_; }
  bool indexed() const { return !chunk_indexes_.empty(); }
  bool recovered() const { return !recovery_note_.empty(); }
  const std::string& recovery_note() const { return recovery_note_; }
  uint64_t file_size() const { return size_; }
  const mcap::Schema* SchemaOf(const mcap::Channel& channel) const;
  // Chunks decompressed so far (shows how much of the file a ranged read had to touch).
  uint64_t chunks_decompressed() const { return chunks_decompressed_; }

  // Visits the messages in `range` in log-time order. `visit` returns false to stop early (not
  // an error). Returns false with error() set on malformed data met on the way.
  using Visitor = std::function<bool(const McapMessageView&)>;
  bool ReadMessages(const McapReadRange& range, const Visitor& visit);
  bool ReadMessages(const Visitor& visit) { return ReadMessages(McapReadRange{}, visit); }

  // Checks the whole file: every record's structure, every chunk CRC and the data-section CRC.
  bool Verify();

 private:
  bool Fail(const std::string& what);
  bool OpenSummary(uint64_t footer_pos, const mcap::Footer& footer);
  // Walks the data section from after the Header; calls `on_record` for every top-level record
  // and every record inside a chunk (in_chunk true). Stops at DataEnd (checking its CRC when
  // check_data_crc) or at data_end_. Returns false on malformed data.
  using RecordFn = std::function<bool(const mcap::RecordView&, bool in_chunk)>;
  bool Scan(const RecordFn& on_record, bool check_data_crc);
  bool LoadChunk(uint64_t chunk_offset, std::vector<uint8_t>* records);
  bool ReadIndexed(const McapReadRange& range, const Visitor& visit);
  bool ReadLinear(const McapReadRange& range, const Visitor& visit);
  bool WantChannel(const McapReadRange& range, uint16_t channel_id) const;

  std::string error_;
  const uint8_t* data_ = nullptr;
  uint64_t size_ = 0;
  uint64_t data_start_ = 0;  // first record after the Header
  uint64_t data_end_ = 0;    // where the data section ends (DataEnd, summary, footer, EOF)
  mcap::Header header_;
  std::map<uint16_t, mcap::Schema> schemas_;
  std::map<uint16_t, mcap::Channel> channels_;
  mcap::Statistics statistics_;
  std::vector<mcap::ChunkIndex> chunk_indexes_;
  std::string recovery_note_;
  uint64_t chunks_decompressed_ = 0;
};

}  // namespace coopnav::recording
