// The MCAP record layouts (https://mcap.dev/spec, major version 0), as plain structs with an
// encoder and a bounds-checked parser each. Shared by the writer, the reader and the tests; no
// I/O here. All integers little-endian; strings/bytes/maps/arrays carry a uint32 byte length.
//
// Parsers never read past the span they are given and return false on any inconsistency, so a
// malformed file can only produce an error, never a crash.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace coopnav::recording::mcap {

inline constexpr uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
inline constexpr size_t kRecordPrefixSize = 9;  // opcode (1) + content length (8)
// Footer content: summary_start (8) + summary_offset_start (8) + summary_crc (4).
inline constexpr size_t kFooterContentSize = 20;
inline constexpr size_t kFooterRecordSize = kRecordPrefixSize + kFooterContentSize;

enum class Op : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

struct Header {
  std::string profile;
  std::string library;
};

struct Footer {
  uint64_t summary_start = 0;
  uint64_t summary_offset_start = 0;
  uint32_t summary_crc = 0;
};

struct Schema {
  uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::string data;
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
};

// Message header fields; the payload is the rest of the record.
struct MessageHeader {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;
  uint64_t publish_time = 0;
};
inline constexpr size_t kMessageHeaderSize = 2 + 4 + 8 + 8;

struct ChunkHeader {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t uncompressed_size = 0;
  uint32_t uncompressed_crc = 0;
  std::string compression;
};

struct MessageIndex {
  uint16_t channel_id = 0;
  std::vector<std::pair<uint64_t, uint64_t>> records;  // (log_time, offset in uncompressed chunk)
};

struct ChunkIndex {
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  uint64_t chunk_start_offset = 0;
  uint64_t chunk_length = 0;  // whole record, opcode and length prefix included
  std::map<uint16_t, uint64_t> message_index_offsets;
  uint64_t message_index_length = 0;
  std::string compression;
  uint64_t compressed_size = 0;
  uint64_t uncompressed_size = 0;
};

struct Statistics {
  uint64_t message_count = 0;
  uint16_t schema_count = 0;
  uint32_t channel_count = 0;
  uint32_t attachment_count = 0;
  uint32_t metadata_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time = 0;
  uint64_t message_end_time = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

struct SummaryOffset {
  uint8_t group_opcode = 0;
  uint64_t group_start = 0;
  uint64_t group_length = 0;
};

// Appends little-endian primitives and length-prefixed fields to a byte vector.
class ByteWriter {
 public:
  explicit ByteWriter(std::vector<uint8_t>* out) : out_(out) {}
  void U8(uint8_t v) { out_->push_back(v); }
  void U16(uint16_t v) { Le(v, 2); }
  void U32(uint32_t v) { Le(v, 4); }
  void U64(uint64_t v) { Le(v, 8); }
  void Raw(const void* data, size_t size);
  void String(const std::string& s);  // uint32 length + bytes
  size_t size() const { return out_->size(); }
  std::vector<uint8_t>* out() { return out_; }

 private:
  void Le(uint64_t v, int bytes);
  std::vector<uint8_t>* out_;
};

// Reads little-endian primitives from a span; after the first failure every read fails and
// ok() is false, so parsers can read a whole record and check once.
class ByteReader {
 public:
  explicit ByteReader(std::span<const uint8_t> data) : data_(data) {}
  bool U8(uint8_t* v);
  bool U16(uint16_t* v);
  bool U32(uint32_t* v);
  bool U64(uint64_t* v);
  bool String(std::string* s);
  // A sub-span of `size` bytes (fails without moving if fewer remain).
  bool Span(size_t size, std::span<const uint8_t>* out);
  bool ok() const { return ok_; }
  size_t remaining() const { return ok_ ? data_.size() - pos_ : 0; }
  size_t position() const { return pos_; }
  std::span<const uint8_t> rest() const { return data_.subspan(ok_ ? pos_ : data_.size()); }

 private:
  bool Le(uint64_t* v, int bytes);
  std::span<const uint8_t> data_;
  size_t pos_ = 0;
  bool ok_ = true;
};

// Each Encode* appends a complete record (opcode, length, content) to `out`.
void EncodeHeader(const Header& h, std::vector<uint8_t>* out);
void EncodeFooter(const Footer& f, std::vector<uint8_t>* out);
void EncodeSchema(const Schema& s, std::vector<uint8_t>* out);
void EncodeChannel(const Channel& c, std::vector<uint8_t>* out);
void EncodeMessage(const MessageHeader& m, const uint8_t* data, size_t size,
                   std::vector<uint8_t>* out);
// The chunk record around already-compressed `records`.
void EncodeChunk(const ChunkHeader& c, const uint8_t* records, size_t size,
                 std::vector<uint8_t>* out);
// Everything of the chunk record before its `records` bytes (which the caller writes next), so
// large chunks need not be copied into one buffer.
void EncodeChunkPrefix(const ChunkHeader& c, uint64_t records_size, std::vector<uint8_t>* out);
void EncodeMessageIndex(const MessageIndex& m, std::vector<uint8_t>* out);
void EncodeChunkIndex(const ChunkIndex& c, std::vector<uint8_t>* out);
void EncodeStatistics(const Statistics& s, std::vector<uint8_t>* out);
void EncodeSummaryOffset(const SummaryOffset& s, std::vector<uint8_t>* out);
void EncodeDataEnd(uint32_t data_section_crc, std::vector<uint8_t>* out);

// One record located in a byte range: its opcode and content.
struct RecordView {
  uint8_t opcode = 0;
  std::span<const uint8_t> content;
  size_t size() const { return kRecordPrefixSize + content.size(); }
};
// Reads the record starting at data[0]; false if the prefix or the content is truncated.
bool ReadRecord(std::span<const uint8_t> data, RecordView* out);

// Each Parse* takes a record's content. Extra trailing bytes are allowed (the spec lets records
// grow new fields at the end), except for Footer and Message, which have fixed layouts.
bool ParseHeader(std::span<const uint8_t> c, Header* out);
bool ParseFooter(std::span<const uint8_t> c, Footer* out);
bool ParseSchema(std::span<const uint8_t> c, Schema* out);
bool ParseChannel(std::span<const uint8_t> c, Channel* out);
// `payload` points into `c`.
bool ParseMessage(std::span<const uint8_t> c, MessageHeader* out,
                  std::span<const uint8_t>* payload);
// `records` points into `c` (compressed bytes).
bool ParseChunk(std::span<const uint8_t> c, ChunkHeader* out, std::span<const uint8_t>* records);
bool ParseMessageIndex(std::span<const uint8_t> c, MessageIndex* out);
bool ParseChunkIndex(std::span<const uint8_t> c, ChunkIndex* out);
bool ParseStatistics(std::span<const uint8_t> c, Statistics* out);
bool ParseSummaryOffset(std::span<const uint8_t> c, SummaryOffset* out);
bool ParseDataEnd(std::span<const uint8_t> c, uint32_t* data_section_crc);

}  // namespace coopnav::recording::mcap
