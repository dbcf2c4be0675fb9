#include "recording/mcap_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <queue>
#include <set>

#include "recording/compression.h"
#include "recording/crc32.h"

namespace coopnav::recording {

namespace {

std::string At(uint64_t offset) { return " at byte " + std::to_string(offset); }

std::string OpName(uint8_t op) {
  char buf[8];
  std::snprintf(buf, sizeof(buf), "0x%02x", op);
  return buf;
}

}  // namespace

McapReader::~McapReader() {
  if (data_ != nullptr) munmap(const_cast<uint8_t*>(data_), size_);
}

bool McapReader::Fail(const std::string& what) {
  error_ = what;
  return false;
}

const mcap::Schema* McapReader::SchemaOf(const mcap::Channel& channel) const {
  auto it = schemas_.find(channel.schema_id);
  return it == schemas_.end() ? nullptr : &it->second;
}

bool McapReader::Open(const std::string& path, const McapReaderOptions& options) {
  if (data_ != nullptr) return Fail("reader already open");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Fail("cannot open " + path + ": " + std::strerror(errno));
  struct stat st {};
  if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return Fail(path + " is not a regular file");
  }
  size_ = static_cast<uint64_t>(st.st_size);
  if (size_ < sizeof(mcap::kMagic) + mcap::kRecordPrefixSize) {
    ::close(fd);
    return Fail(path + ": " + std::to_string(size_) + " bytes is too short for an MCAP file");
  }
  void* map = mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (map == MAP_FAILED) return Fail("cannot map " + path + ": " + std::strerror(errno));
  data_ = static_cast<const uint8_t*>(map);
  const std::span<const uint8_t> file(data_, size_);

  if (std::memcmp(data_, mcap::kMagic, sizeof(mcap::kMagic)) != 0) {
    return Fail(path + ": not an MCAP file (bad leading magic)");
  }
  mcap::RecordView rec;
  if (!mcap::ReadRecord(file.subspan(8), &rec) ||
      rec.opcode != static_cast<uint8_t>(mcap::Op::kHeader) ||
      !mcap::ParseHeader(rec.content, &header_)) {
    return Fail(path + ": missing or malformed Header record" + At(8));
  }
  data_start_ = 8 + rec.size();

  // The end: Footer then magic. Anything wrong here means the file was not finalised.
  std::string end_problem;
  mcap::Footer footer;
  const uint64_t footer_pos = size_ - 8 - mcap::kFooterRecordSize;
  if (size_ < data_start_ + mcap::kFooterRecordSize + 8) {
    end_problem = "file ends before a Footer could fit";
  } else if (std::memcmp(data_ + size_ - 8, mcap::kMagic, 8) != 0) {
    end_problem = "no trailing magic (truncated or not finalised)";
  } else if (!mcap::ReadRecord(file.subspan(footer_pos), &rec) ||
             rec.opcode != static_cast<uint8_t>(mcap::Op::kFooter) ||
             !mcap::ParseFooter(rec.content, &footer)) {
    end_problem = "malformed Footer" + At(footer_pos);
  } else if (!OpenSummary(footer_pos, footer)) {
    end_problem = error_;
  }
  if (end_problem.empty()) return true;

  if (!options.recover) return Fail(path + ": " + end_problem);
  // Recovery: forget any partial summary and rebuild what we need from the data section.
  error_.clear();
  schemas_.clear();
  channels_.clear();
  chunk_indexes_.clear();
  statistics_ = {};
  data_end_ = size_;
  recovery_note_ = end_problem;
  const bool scanned = Scan(
      [&](const mcap::RecordView& r, bool) {
        if (r.opcode == static_cast<uint8_t>(mcap::Op::kSchema)) {
          mcap::Schema s;
          if (mcap::ParseSchema(r.content, &s) && s.id != 0) schemas_[s.id] = s;
        } else if (r.opcode == static_cast<uint8_t>(mcap::Op::kChannel)) {
          mcap::Channel c;
          if (mcap::ParseChannel(r.content, &c)) channels_[c.id] = c;
        }
        return true;
      },
      false);
  if (!scanned) {
    recovery_note_ += "; data readable up to the malformed record: " + error_;
    error_.clear();
  }
  // Statistics of what is readable (ReadLinear tolerates the damage of a recovered file).
  return ReadLinear({}, [&](const McapMessageView& m) {
    auto& s = statistics_;
    if (s.message_count == 0 || m.log_time < s.message_start_time)
      s.message_start_time = m.log_time;
    if (s.message_count == 0 || m.log_time > s.message_end_time) s.message_end_time = m.log_time;
    ++s.message_count;
    ++s.channel_message_counts[m.channel->id];
    return true;
  });
}

bool McapReader::OpenSummary(uint64_t footer_pos, const mcap::Footer& footer) {
  const std::span<const uint8_t> file(data_, size_);
  if (footer.summary_start == 0) {
    // No summary: everything comes from a scan of the data section.
    data_end_ = footer_pos;
    statistics_ = {};
    bool stats_ok = Scan(
        [&](const mcap::RecordView& r, bool) {
          if (r.opcode == static_cast<uint8_t>(mcap::Op::kSchema)) {
            mcap::Schema s;
            if (!mcap::ParseSchema(r.content, &s)) return Fail("malformed Schema record");
            if (s.id != 0) schemas_[s.id] = s;
          } else if (r.opcode == static_cast<uint8_t>(mcap::Op::kChannel)) {
            mcap::Channel c;
            if (!mcap::ParseChannel(r.content, &c)) return Fail("malformed Channel record");
            channels_[c.id] = c;
          } else if (r.opcode == static_cast<uint8_t>(mcap::Op::kMessage)) {
            mcap::MessageHeader h;
            std::span<const uint8_t> payload;
            if (!mcap::ParseMessage(r.content, &h, &payload))
              return Fail("malformed Message record");
            auto& s = statistics_;
            if (s.message_count == 0 || h.log_time < s.message_start_time)
              s.message_start_time = h.log_time;
            if (s.message_count == 0 || h.log_time > s.message_end_time)
              s.message_end_time = h.log_time;
            ++s.message_count;
            ++s.channel_message_counts[h.channel_id];
          } else if (r.opcode == static_cast<uint8_t>(mcap::Op::kChunk)) {
            ++statistics_.chunk_count;
          }
          return true;
        },
        false);
    statistics_.schema_count = static_cast<uint16_t>(schemas_.size());
    statistics_.channel_count = static_cast<uint32_t>(channels_.size());
    return stats_ok;
  }

  const uint64_t summary_end =
      footer.summary_offset_start != 0 ? footer.summary_offset_start : footer_pos;
  if (footer.summary_start < data_start_ || footer.summary_start > footer_pos ||
      summary_end < footer.summary_start || summary_end > footer_pos) {
    return Fail("Footer points at a summary outside the file (summary_start " +
                std::to_string(footer.summary_start) + ")");
  }
  if (footer.summary_crc != 0) {
    // From the summary start through the Footer's summary_offset_start field.
    const uint64_t crc_end = footer_pos + mcap::kRecordPrefixSize + 16;
    const uint32_t crc = Crc32(data_ + footer.summary_start, crc_end - footer.summary_start);
    if (crc != footer.summary_crc) {
      return Fail("summary CRC mismatch (file says " + std::to_string(footer.summary_crc) +
                  ", content gives " + std::to_string(crc) + ")");
    }
  }
  data_end_ = footer.summary_start;
  bool have_stats = false;
  uint64_t pos = footer.summary_start;
  while (pos < summary_end) {
    mcap::RecordView r;
    if (!mcap::ReadRecord(file.subspan(pos, summary_end - pos), &r)) {
      return Fail("truncated summary record" + At(pos));
    }
    bool ok = true;
    switch (static_cast<mcap::Op>(r.opcode)) {
      case mcap::Op::kSchema: {
        mcap::Schema s;
        ok = mcap::ParseSchema(r.content, &s);
        if (ok && s.id != 0) schemas_[s.id] = s;
        break;
      }
      case mcap::Op::kChannel: {
        mcap::Channel c;
        ok = mcap::ParseChannel(r.content, &c);
        if (ok) channels_[c.id] = c;
        break;
      }
      case mcap::Op::kStatistics:
        ok = mcap::ParseStatistics(r.content, &statistics_);
        have_stats = ok;
        break;
      case mcap::Op::kChunkIndex: {
        mcap::ChunkIndex ci;
        ok = mcap::ParseChunkIndex(r.content, &ci);
        if (ok && (ci.chunk_start_offset < data_start_ || ci.chunk_length > data_end_ ||
                   ci.chunk_start_offset > data_end_ - ci.chunk_length)) {
          return Fail("Chunk Index points outside the data section" + At(pos));
        }
        if (ok) chunk_indexes_.push_back(std::move(ci));
        break;
      }
      default:
        break;  // other summary records (attachment/metadata indexes) are not used
    }
    if (!ok) return Fail("malformed summary record " + OpName(r.opcode) + At(pos));
    pos += r.size();
  }
  for (const auto& [id, c] : channels_) {
    if (c.schema_id != 0 && !schemas_.contains(c.schema_id)) {
      return Fail("channel " + std::to_string(id) + " refers to missing schema " +
                  std::to_string(c.schema_id));
    }
  }
  if (!have_stats) {
    // Count from the indexes: cheap, no decompression.
    statistics_ = {};
    statistics_.schema_count = static_cast<uint16_t>(schemas_.size());
    statistics_.channel_count = static_cast<uint32_t>(channels_.size());
    statistics_.chunk_count = static_cast<uint32_t>(chunk_indexes_.size());
    if (chunk_indexes_.empty()) {
      return ReadLinear({}, [&](const McapMessageView& m) {
        auto& s = statistics_;
        if (s.message_count == 0 || m.log_time < s.message_start_time)
          s.message_start_time = m.log_time;
        if (s.message_count == 0 || m.log_time > s.message_end_time)
          s.message_end_time = m.log_time;
        ++s.message_count;
        ++s.channel_message_counts[m.channel->id];
        return true;
      });
    }
    return ReadIndexed({}, [&](const McapMessageView& m) {
      auto& s = statistics_;
      if (s.message_count == 0 || m.log_time < s.message_start_time)
        s.message_start_time = m.log_time;
      if (s.message_count == 0 || m.log_time > s.message_end_time) s.message_end_time = m.log_time;
      ++s.message_count;
      ++s.channel_message_counts[m.channel->id];
      return true;
    });
  }
  return true;
}

bool McapReader::Scan(const RecordFn& on_record, bool check_data_crc) {
  const std::span<const uint8_t> file(data_, size_);
  uint64_t pos = data_start_;
  std::vector<uint8_t> records;
  while (pos < data_end_) {
    mcap::RecordView r;
    if (!mcap::ReadRecord(file.subspan(pos, data_end_ - pos), &r)) {
      return Fail("truncated record" + At(pos));
    }
    if (r.opcode == 0 || r.opcode == static_cast<uint8_t>(mcap::Op::kHeader) ||
        r.opcode == static_cast<uint8_t>(mcap::Op::kFooter)) {
      return Fail("unexpected record " + OpName(r.opcode) + " in the data section" + At(pos));
    }
    if (r.opcode == static_cast<uint8_t>(mcap::Op::kDataEnd)) {
      uint32_t crc_in_file;
      if (!mcap::ParseDataEnd(r.content, &crc_in_file)) return Fail("malformed DataEnd" + At(pos));
      if (check_data_crc && crc_in_file != 0) {
        const uint32_t crc = Crc32(data_, pos);
        if (crc != crc_in_file) {
          return Fail("data section CRC mismatch (file says " + std::to_string(crc_in_file) +
                      ", content gives " + std::to_string(crc) + ")");
        }
      }
      return true;
    }
    if (r.opcode == static_cast<uint8_t>(mcap::Op::kChunk)) {
      if (!LoadChunk(pos, &records)) return false;
      uint64_t inner = 0;
      while (inner < records.size()) {
        mcap::RecordView ir;
        if (!mcap::ReadRecord(std::span<const uint8_t>(records).subspan(inner), &ir)) {
          return Fail("truncated record inside the chunk" + At(pos));
        }
        if (!on_record(ir, true)) {
          if (error_.empty()) error_ = "stopped";
          error_ += " (inside the chunk" + At(pos) + ")";
          return false;
        }
        inner += ir.size();
      }
    } else if (!on_record(r, false)) {
      error_ += At(pos);
      return false;
    }
    pos += r.size();
  }
  return true;
}

bool McapReader::LoadChunk(uint64_t offset, std::vector<uint8_t>* records) {
  const std::span<const uint8_t> file(data_, size_);
  mcap::RecordView r;
  mcap::ChunkHeader ch;
  std::span<const uint8_t> compressed;
  if (offset >= data_end_ || !mcap::ReadRecord(file.subspan(offset, data_end_ - offset), &r) ||
      r.opcode != static_cast<uint8_t>(mcap::Op::kChunk) ||
      !mcap::ParseChunk(r.content, &ch, &compressed)) {
    return Fail("malformed Chunk record" + At(offset));
  }
  std::string why;
  ++chunks_decompressed_;
  if (!Decompress(ch.compression, compressed.data(), compressed.size(), ch.uncompressed_size,
                  records, &why)) {
    return Fail(why + At(offset));
  }
  if (ch.uncompressed_crc != 0) {
    const uint32_t crc = Crc32(records->data(), records->size());
    if (crc != ch.uncompressed_crc) {
      return Fail("chunk CRC mismatch" + At(offset) + " (file says " +
                  std::to_string(ch.uncompressed_crc) + ", content gives " + std::to_string(crc) +
                  ")");
    }
  }
  return true;
}

bool McapReader::WantChannel(const McapReadRange& range, uint16_t channel_id) const {
  if (range.topics.empty()) return true;
  auto it = channels_.find(channel_id);
  if (it == channels_.end()) return false;
  return std::find(range.topics.begin(), range.topics.end(), it->second.topic) !=
         range.topics.end();
}

bool McapReader::ReadMessages(const McapReadRange& range, const Visitor& visit) {
  if (data_ == nullptr) return Fail("reader not open");
  error_.clear();
  if (range.start_time >= range.end_time) return true;
  return indexed() ? ReadIndexed(range, visit) : ReadLinear(range, visit);
}

bool McapReader::ReadLinear(const McapReadRange& range, const Visitor& visit) {
  // Unindexed: collect, then sort by log time (stable, so ties stay in file order).
  struct Owned {
    uint16_t channel_id;
    uint32_t sequence;
    uint64_t log_time;
    uint64_t publish_time;
    std::vector<uint8_t> data;
  };
  std::vector<Owned> messages;
  std::map<uint16_t, mcap::Channel> seen_channels = channels_;
  const bool scanned = Scan(
      [&](const mcap::RecordView& r, bool) {
        if (r.opcode == static_cast<uint8_t>(mcap::Op::kChannel)) {
          mcap::Channel c;
          if (!mcap::ParseChannel(r.content, &c)) return Fail("malformed Channel record");
          seen_channels.emplace(c.id, c);
          return true;
        }
        if (r.opcode != static_cast<uint8_t>(mcap::Op::kMessage)) return true;
        mcap::MessageHeader h;
        std::span<const uint8_t> payload;
        if (!mcap::ParseMessage(r.content, &h, &payload)) return Fail("malformed Message record");
        if (!seen_channels.contains(h.channel_id)) {
          return Fail("message on unknown channel " + std::to_string(h.channel_id));
        }
        if (h.log_time < range.start_time || h.log_time >= range.end_time) return true;
        if (!WantChannel(range, h.channel_id)) return true;
        messages.push_back({h.channel_id, h.sequence, h.log_time, h.publish_time,
                            std::vector<uint8_t>(payload.begin(), payload.end())});
        return true;
      },
      false);
  if (!scanned && !recovered()) return false;
  // A recovered file delivers what was readable before the damage.
  error_.clear();
  std::stable_sort(messages.begin(), messages.end(),
                   [](const Owned& a, const Owned& b) { return a.log_time < b.log_time; });
  for (const auto& m : messages) {
    auto it = channels_.find(m.channel_id);
    if (it == channels_.end())
      it = channels_.emplace(m.channel_id, seen_channels[m.channel_id]).first;
    McapMessageView v{&it->second, m.sequence, m.log_time, m.publish_time, m.data};
    if (!visit(v)) return true;
  }
  return true;
}

bool McapReader::ReadIndexed(const McapReadRange& range, const Visitor& visit) {
  const std::span<const uint8_t> file(data_, size_);
  std::set<uint16_t> wanted;
  for (const auto& [id, c] : channels_) {
    if (WantChannel(range, id)) wanted.insert(id);
  }
  // Chunks that can hold a wanted message, in order of their first log time.
  std::vector<const mcap::ChunkIndex*> chunks;
  for (const auto& ci : chunk_indexes_) {
    if (ci.message_end_time < range.start_time || ci.message_start_time >= range.end_time) continue;
    bool has_channel = ci.message_index_offsets.empty();  // no index: cannot tell, must look
    for (const auto& [id, off] : ci.message_index_offsets)
      has_channel = has_channel || wanted.contains(id);
    if (has_channel) chunks.push_back(&ci);
  }
  std::stable_sort(chunks.begin(), chunks.end(), [](const auto* a, const auto* b) {
    return a->message_start_time < b->message_start_time;
  });

  struct Entry {
    uint64_t log_time;
    size_t chunk;  // position in `chunks`
    uint64_t offset;
    bool operator>(const Entry& o) const {
      if (log_time != o.log_time) return log_time > o.log_time;
      if (chunks_offset != o.chunks_offset) return chunks_offset > o.chunks_offset;
      return offset > o.offset;
    }
    uint64_t chunks_offset;  // file offset of the chunk: ties in file order
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  std::map<size_t, std::pair<std::vector<uint8_t>, size_t>> open;  // chunk -> (records, pending)
  size_t next = 0;

  auto open_chunk = [&](size_t k) -> bool {
    const mcap::ChunkIndex& ci = *chunks[k];
    std::vector<uint8_t> records;
    if (!LoadChunk(ci.chunk_start_offset, &records)) return false;
    std::vector<Entry> entries;
    if (!ci.message_index_offsets.empty()) {
      for (const auto& [id, off] : ci.message_index_offsets) {
        if (!wanted.contains(id)) continue;
        mcap::RecordView r;
        mcap::MessageIndex mi;
        if (off >= data_end_ || !mcap::ReadRecord(file.subspan(off, data_end_ - off), &r) ||
            r.opcode != static_cast<uint8_t>(mcap::Op::kMessageIndex) ||
            !mcap::ParseMessageIndex(r.content, &mi) || mi.channel_id != id) {
          return Fail("malformed Message Index record" + At(off));
        }
        for (const auto& [t, o] : mi.records) {
          if (t >= range.start_time && t < range.end_time) {
            entries.push_back({t, k, o, ci.chunk_start_offset});
          }
        }
      }
    } else {
      // Chunk without message indexes: find its messages by walking it.
      uint64_t pos = 0;
      while (pos < records.size()) {
        mcap::RecordView r;
        if (!mcap::ReadRecord(std::span<const uint8_t>(records).subspan(pos), &r)) {
          return Fail("truncated record inside the chunk" + At(ci.chunk_start_offset));
        }
        mcap::MessageHeader h;
        std::span<const uint8_t> payload;
        if (r.opcode == static_cast<uint8_t>(mcap::Op::kMessage) &&
            mcap::ParseMessage(r.content, &h, &payload) && wanted.contains(h.channel_id) &&
            h.log_time >= range.start_time && h.log_time < range.end_time) {
          entries.push_back({h.log_time, k, pos, ci.chunk_start_offset});
        }
        pos += r.size();
      }
    }
    for (const auto& e : entries) heap.push(e);
    if (!entries.empty()) open[k] = {std::move(records), entries.size()};
    return true;
  };

  while (true) {
    // Open every chunk that could hold a message earlier than the earliest one we have.
    while (next < chunks.size() &&
           (heap.empty() || chunks[next]->message_start_time <= heap.top().log_time)) {
      if (!open_chunk(next)) return false;
      ++next;
    }
    if (heap.empty()) return true;
    const Entry e = heap.top();
    heap.pop();
    auto& [records, pending] = open[e.chunk];
    mcap::RecordView r;
    mcap::MessageHeader h;
    std::span<const uint8_t> payload;
    if (e.offset >= records.size() ||
        !mcap::ReadRecord(std::span<const uint8_t>(records).subspan(e.offset), &r) ||
        r.opcode != static_cast<uint8_t>(mcap::Op::kMessage) ||
        !mcap::ParseMessage(r.content, &h, &payload) || h.log_time != e.log_time) {
      return Fail("Message Index entry does not point at its message (chunk" +
                  At(chunks[e.chunk]->chunk_start_offset) + ", offset " + std::to_string(e.offset) +
                  ")");
    }
    auto ch = channels_.find(h.channel_id);
    if (ch == channels_.end())
      return Fail("message on unknown channel " + std::to_string(h.channel_id));
    const McapMessageView v{&ch->second, h.sequence, h.log_time, h.publish_time, payload};
    if (!visit(v)) return true;
    if (--pending == 0) open.erase(e.chunk);
  }
}

bool McapReader::Verify() {
  if (data_ == nullptr) return Fail("reader not open");
  error_.clear();
  std::set<uint16_t> channel_ids;
  bool saw_data_end = false;
  const bool ok = Scan(
      [&](const mcap::RecordView& r, bool in_chunk) {
        switch (static_cast<mcap::Op>(r.opcode)) {
          case mcap::Op::kSchema: {
            mcap::Schema s;
            return mcap::ParseSchema(r.content, &s) || Fail("malformed Schema record");
          }
          case mcap::Op::kChannel: {
            mcap::Channel c;
            if (!mcap::ParseChannel(r.content, &c)) return Fail("malformed Channel record");
            channel_ids.insert(c.id);
            return true;
          }
          case mcap::Op::kMessage: {
            mcap::MessageHeader h;
            std::span<const uint8_t> p;
            if (!mcap::ParseMessage(r.content, &h, &p)) return Fail("malformed Message record");
            return channel_ids.contains(h.channel_id) ||
                   Fail("message before its channel " + std::to_string(h.channel_id));
          }
          case mcap::Op::kMessageIndex: {
            mcap::MessageIndex mi;
            return (!in_chunk && mcap::ParseMessageIndex(r.content, &mi)) ||
                   Fail("malformed Message Index record");
          }
          default:
            return true;
        }
      },
      true);
  if (!ok) return false;
  // Scan returns true at DataEnd or at the end of the data section; a finalised file with a
  // summary must have had a DataEnd (the spec requires it as the last data record).
  const std::span<const uint8_t> file(data_, size_);
  uint64_t pos = data_start_;
  while (pos < data_end_) {
    mcap::RecordView r;
    if (!mcap::ReadRecord(file.subspan(pos, data_end_ - pos), &r)) break;
    if (r.opcode == static_cast<uint8_t>(mcap::Op::kDataEnd)) saw_data_end = true;
    pos += r.size();
  }
  if (!saw_data_end && !recovered())
    return Fail("no DataEnd record at the end of the data section");
  return true;
}

}  // namespace coopnav::recording
