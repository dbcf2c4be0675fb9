#include "recording/mcap_writer.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "recording/crc32.h"

namespace coopnav::recording {

McapWriter::~McapWriter() { Close(); }

bool McapWriter::Fail(const std::string& what) {
  error_ = what;
  return false;
}

bool McapWriter::Open(const std::string& path, const McapWriterOptions& options) {
  if (file_ != nullptr) return Fail("writer already open on " + path_);
  options_ = options;
  path_ = path;
  position_ = 0;
  data_crc_ = 0;
  summary_crc_ = 0;
  in_summary_ = false;
  schemas_.clear();
  channels_.clear();
  chunk_indexes_.clear();
  stats_ = {};
  chunk_.clear();
  chunk_index_.clear();
  chunk_has_messages_ = false;
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) return Fail("cannot create " + path + ": " + std::strerror(errno));
  std::vector<uint8_t> head(mcap::kMagic, mcap::kMagic + sizeof(mcap::kMagic));
  mcap::EncodeHeader({options.profile, options.library}, &head);
  return WriteOut(head);
}

bool McapWriter::WriteOut(const uint8_t* data, size_t size) {
  if (size == 0) return true;
  if (std::fwrite(data, 1, size, file_) != size) {
    return Fail("write to " + path_ + " failed: " + std::strerror(errno));
  }
  if (in_summary_) {
    summary_crc_ = Crc32(data, size, summary_crc_);
  } else {
    data_crc_ = Crc32(data, size, data_crc_);
  }
  position_ += size;
  return true;
}

void McapWriter::AddToDataOrChunk(const std::vector<uint8_t>& record) {
  chunk_.insert(chunk_.end(), record.begin(), record.end());
}

uint16_t McapWriter::AddSchema(const std::string& name, const std::string& encoding,
                               const std::string& data) {
  if (file_ == nullptr) return Fail("writer not open"), 0;
  if (schemas_.size() >= 0xFFFF) return Fail("too many schemas"), 0;
  mcap::Schema s{static_cast<uint16_t>(schemas_.size() + 1), name, encoding, data};
  schemas_.push_back(s);
  scratch_.clear();
  mcap::EncodeSchema(s, &scratch_);
  if (options_.chunked) {
    AddToDataOrChunk(scratch_);
  } else if (!WriteOut(scratch_)) {
    return 0;
  }
  return s.id;
}

uint16_t McapWriter::AddChannel(uint16_t schema_id, const std::string& topic,
                                const std::string& message_encoding,
                                const std::map<std::string, std::string>& metadata) {
  if (file_ == nullptr) return Fail("writer not open"), 0;
  if (schema_id > schemas_.size()) return Fail("unknown schema id " + std::to_string(schema_id)), 0;
  if (channels_.size() >= 0xFFFF) return Fail("too many channels"), 0;
  mcap::Channel c{static_cast<uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding,
                  metadata};
  channels_.push_back(c);
  scratch_.clear();
  mcap::EncodeChannel(c, &scratch_);
  if (options_.chunked) {
    AddToDataOrChunk(scratch_);
  } else if (!WriteOut(scratch_)) {
    return 0;
  }
  return c.id;
}

bool McapWriter::WriteMessage(uint16_t channel_id, uint32_t sequence, uint64_t log_time,
                              uint64_t publish_time, const uint8_t* data, size_t size) {
  if (file_ == nullptr) return Fail("writer not open");
  if (channel_id == 0 || channel_id > channels_.size()) {
    return Fail("unknown channel id " + std::to_string(channel_id));
  }
  if (stats_.message_count == 0 || log_time < stats_.message_start_time) {
    stats_.message_start_time = log_time;
  }
  if (stats_.message_count == 0 || log_time > stats_.message_end_time) {
    stats_.message_end_time = log_time;
  }
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];
  scratch_.clear();
  mcap::EncodeMessage({channel_id, sequence, log_time, publish_time}, data, size, &scratch_);
  if (!options_.chunked) return WriteOut(scratch_);

  if (!chunk_has_messages_ || log_time < chunk_start_time_) chunk_start_time_ = log_time;
  if (!chunk_has_messages_ || log_time > chunk_end_time_) chunk_end_time_ = log_time;
  chunk_has_messages_ = true;
  auto& index = chunk_index_[channel_id];
  index.channel_id = channel_id;
  index.records.emplace_back(log_time, chunk_.size());
  chunk_.insert(chunk_.end(), scratch_.begin(), scratch_.end());
  if (chunk_.size() >= options_.chunk_size_bytes) return FlushChunk();
  return true;
}

bool McapWriter::FlushChunk() {
  if (chunk_.empty()) return true;
  mcap::ChunkHeader header;
  header.message_start_time = chunk_has_messages_ ? chunk_start_time_ : 0;
  header.message_end_time = chunk_has_messages_ ? chunk_end_time_ : 0;
  header.uncompressed_size = chunk_.size();
  header.uncompressed_crc = Crc32(chunk_.data(), chunk_.size());
  header.compression = std::string(CompressionName(options_.compression));
  const bool compress = options_.compression != Compression::kNone;
  if (compress &&
      !Compress(options_.compression, chunk_.data(), chunk_.size(), &compressed_, &error_)) {
    return false;
  }
  const std::vector<uint8_t>& records = compress ? compressed_ : chunk_;
  mcap::ChunkIndex ci;
  ci.message_start_time = header.message_start_time;
  ci.message_end_time = header.message_end_time;
  ci.chunk_start_offset = position_;
  ci.compression = header.compression;
  ci.compressed_size = records.size();
  ci.uncompressed_size = chunk_.size();
  scratch_.clear();
  mcap::EncodeChunkPrefix(header, records.size(), &scratch_);
  ci.chunk_length = scratch_.size() + records.size();
  if (!WriteOut(scratch_) || !WriteOut(records)) return false;

  // One MessageIndex per channel with messages in the chunk, in channel id order.
  const uint64_t index_start = position_;
  scratch_.clear();
  for (const auto& [id, index] : chunk_index_) {
    ci.message_index_offsets[id] = index_start + scratch_.size();
    mcap::EncodeMessageIndex(index, &scratch_);
  }
  ci.message_index_length = scratch_.size();
  if (!WriteOut(scratch_)) return false;
  chunk_indexes_.push_back(std::move(ci));
  ++stats_.chunk_count;
  chunk_.clear();
  chunk_index_.clear();
  chunk_has_messages_ = false;
  return true;
}

bool McapWriter::Flush() {
  if (file_ == nullptr) return Fail("writer not open");
  if (!FlushChunk()) return false;
  if (std::fflush(file_) != 0)
    return Fail("flush of " + path_ + " failed: " + std::strerror(errno));
  return true;
}

bool McapWriter::Close() {
  if (file_ == nullptr) return error_.empty();
  bool ok = FlushChunk();

  std::vector<uint8_t> out;
  mcap::EncodeDataEnd(data_crc_, &out);
  ok = ok && WriteOut(out);

  // Summary: groups by opcode, each remembered for its SummaryOffset record.
  const uint64_t summary_start = position_;
  in_summary_ = true;
  summary_crc_ = 0;
  std::vector<mcap::SummaryOffset> offsets;
  auto group = [&](mcap::Op op, auto encode_all) {
    out.clear();
    encode_all(&out);
    if (out.empty()) return;
    offsets.push_back({static_cast<uint8_t>(op), position_, out.size()});
    ok = ok && WriteOut(out);
  };
  group(mcap::Op::kSchema, [&](std::vector<uint8_t>* o) {
    for (const auto& s : schemas_) mcap::EncodeSchema(s, o);
  });
  group(mcap::Op::kChannel, [&](std::vector<uint8_t>* o) {
    for (const auto& c : channels_) mcap::EncodeChannel(c, o);
  });
  stats_.schema_count = static_cast<uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<uint32_t>(channels_.size());
  group(mcap::Op::kStatistics, [&](std::vector<uint8_t>* o) { mcap::EncodeStatistics(stats_, o); });
  group(mcap::Op::kChunkIndex, [&](std::vector<uint8_t>* o) {
    for (const auto& ci : chunk_indexes_) mcap::EncodeChunkIndex(ci, o);
  });

  const uint64_t summary_offset_start = position_;
  out.clear();
  for (const auto& so : offsets) mcap::EncodeSummaryOffset(so, &out);
  ok = ok && WriteOut(out);

  // The summary CRC covers the summary and summary offset sections and the footer up to (not
  // including) the CRC field itself.
  mcap::Footer footer{summary_start, summary_offset_start, 0};
  out.clear();
  mcap::EncodeFooter(footer, &out);
  footer.summary_crc = Crc32(out.data(), out.size() - 4, summary_crc_);
  out.resize(out.size() - 4);
  mcap::ByteWriter(&out).U32(footer.summary_crc);
  out.insert(out.end(), mcap::kMagic, mcap::kMagic + sizeof(mcap::kMagic));
  ok = ok && WriteOut(out);
  if (std::fflush(file_) != 0) ok = Fail("flush of " + path_ + " failed: " + std::strerror(errno));
  std::fclose(file_);
  file_ = nullptr;
  return ok;
}

}  // namespace coopnav::recording
