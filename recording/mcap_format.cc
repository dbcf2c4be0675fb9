#include "recording/mcap_format.h"

#include <cstring>

namespace coopnav::recording::mcap {

void ByteWriter::Le(uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out_->push_back(static_cast<uint8_t>(v >> (8 * i)));
}

void ByteWriter::Raw(const void* data, size_t size) {
  const auto* p = static_cast<const uint8_t*>(data);
  out_->insert(out_->end(), p, p + size);
}

void ByteWriter::String(const std::string& s) {
  U32(static_cast<uint32_t>(s.size()));
  Raw(s.data(), s.size());
}

bool ByteReader::Le(uint64_t* v, int bytes) {
  if (!ok_ || data_.size() - pos_ < static_cast<size_t>(bytes)) return ok_ = false;
  uint64_t r = 0;
  for (int i = 0; i < bytes; ++i) r |= static_cast<uint64_t>(data_[pos_ + i]) << (8 * i);
  pos_ += bytes;
  *v = r;
  return true;
}

bool ByteReader::U8(uint8_t* v) {
  uint64_t r;
  if (!Le(&r, 1)) return false;
  *v = static_cast<uint8_t>(r);
  return true;
}
bool ByteReader::U16(uint16_t* v) {
  uint64_t r;
  if (!Le(&r, 2)) return false;
  *v = static_cast<uint16_t>(r);
  return true;
}
bool ByteReader::U32(uint32_t* v) {
  uint64_t r;
  if (!Le(&r, 4)) return false;
  *v = static_cast<uint32_t>(r);
  return true;
}
bool ByteReader::U64(uint64_t* v) { return Le(v, 8); }

bool ByteReader::Span(size_t size, std::span<const uint8_t>* out) {
  if (!ok_ || data_.size() - pos_ < size) return ok_ = false;
  *out = data_.subspan(pos_, size);
  pos_ += size;
  return true;
}

bool ByteReader::String(std::string* s) {
  uint32_t n;
  std::span<const uint8_t> bytes;
  if (!U32(&n) || !Span(n, &bytes)) return false;
  s->assign(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  return true;
}

namespace {

// Writes the opcode and a placeholder length; returns where the content starts.
size_t Begin(Op op, std::vector<uint8_t>* out) {
  out->push_back(static_cast<uint8_t>(op));
  out->insert(out->end(), 8, 0);
  return out->size();
}

void End(size_t content_start, std::vector<uint8_t>* out) {
  const uint64_t len = out->size() - content_start;
  for (int i = 0; i < 8; ++i) (*out)[content_start - 8 + i] = static_cast<uint8_t>(len >> (8 * i));
}

// A uint32 byte-length prefix patched once the elements are written (maps and arrays).
size_t BeginLength32(ByteWriter* w) {
  w->U32(0);
  return w->size();
}

void EndLength32(size_t start, ByteWriter* w) {
  const uint32_t len = static_cast<uint32_t>(w->size() - start);
  auto& v = *w->out();
  for (int i = 0; i < 4; ++i) v[start - 4 + i] = static_cast<uint8_t>(len >> (8 * i));
}

template <typename Fn>
bool ForEachInLength32(ByteReader* r, Fn fn) {
  uint32_t len;
  std::span<const uint8_t> body;
  if (!r->U32(&len) || !r->Span(len, &body)) return false;
  ByteReader inner(body);
  while (inner.ok() && inner.remaining() > 0) {
    if (!fn(&inner)) return false;
  }
  return inner.ok();
}

}  // namespace

void EncodeHeader(const Header& h, std::vector<uint8_t>* out) {
  const size_t s = Begin(Op::kHeader, out);
  ByteWriter w(out);
  w.String(h.profile);
  w.String(h.library);
  End(s, out);
}

void EncodeFooter(const Footer& f, std::vector<uint8_t>* out) {
  const size_t s = Begin(Op::kFooter, out);
  ByteWriter w(out);
  w.U64(f.summary_start);
  w.U64(f.summary_offset_start);
  w.U32(f.summary_crc);
  End(s, out);
}

void EncodeSchema(const Schema& sc, std::vector<uint8_t>* out) {
  const size_t s = Begin(Op::kSchema, out);
  ByteWriter w(out);
  w.U16(sc.id);
  w.String(sc.name);
  w.String(sc.encoding);
  w.String(sc.data);  // uint32 length-prefixed bytes: same layout as a string
  End(s, out);
}

void EncodeChannel(const Channel& c, std::vector<uint8_t>* out) {
  const size_t s = Begin(Op::kChannel, out);
  ByteWriter w(out);
  w.U16(c.id);
  w.U16(c.schema_id);
  w.String(c.topic);
  w.String(c.message_encoding);
  const size_t m = BeginLength32(&w);
  for (const auto& [k, v] : c.metadata) {
    w.String(k);
    w.String(v);
  }
  EndLength32(m, &w);
  End(s, out);
}

void EncodeMessage(const MessageHeader& m, const uint8_t* data, size_t size,
                   std::vector<uint8_t>* out) {
  const size_t s = Begin(Op::kMessage, out);
  ByteWriter w(out);
  w.U16(m.channel_id);
  w.U32(m.sequence);
  w.U64(m.log_time);
  w.U64(m.publish_time);
  w.Raw(data, size);
  End(s, out);
}

void EncodeChunkPrefix(const ChunkHeader& c, uint64_t records_size, std::vector<uint8_t>* out) {
  ByteWriter w(out);
  w.U8(static_cast<uint8_t>(Op::kChunk));
  w.U64(8 + 8 + 8 + 4 + 4 + c.compression.size() + 8 + records_size);
  w.U64(c.message_start_time);
  w.U64(c.message_end_time);
  w.U64(c.uncompressed_size);
  w.U32(c.uncompressed_crc);
  w.String(c.compression);
  w.U64(records_size);
}

void EncodeChunk(const ChunkHeader& c, const uint8_t* records, size_t size,
                 std::vector<uint8_t>* out) {
  EncodeChunkPrefix(c, size, out);
  out->insert(out->end(), records, records + size);
}

void EncodeMessageIndex(const MessageIndex& m, std::vector<uint8_t>* out) {
  const size_t s = Begin(Op::kMessageIndex, out);
  ByteWriter w(out);
  w.U16(m.channel_id);
  w.U32(static_cast<uint32_t>(m.records.size() * 16));
  for (const auto& [t, off] : m.records) {
    w.U64(t);
    w.U64(off);
  }
  End(s, out);
}

void EncodeChunkIndex(const ChunkIndex& c, std::vector<uint8_t>* out) {
  const size_t s = Begin(Op::kChunkIndex, out);
  ByteWriter w(out);
  w.U64(c.message_start_time);
  w.U64(c.message_end_time);
  w.U64(c.chunk_start_offset);
  w.U64(c.chunk_length);
  w.U32(static_cast<uint32_t>(c.message_index_offsets.size() * 10));
  for (const auto& [id, off] : c.message_index_offsets) {
    w.U16(id);
    w.U64(off);
  }
  w.U64(c.message_index_length);
  w.String(c.compression);
  w.U64(c.compressed_size);
  w.U64(c.uncompressed_size);
  End(s, out);
}

void EncodeStatistics(const Statistics& st, std::vector<uint8_t>* out) {
  const size_t s = Begin(Op::kStatistics, out);
  ByteWriter w(out);
  w.U64(st.message_count);
  w.U16(st.schema_count);
  w.U32(st.channel_count);
  w.U32(st.attachment_count);
  w.U32(st.metadata_count);
  w.U32(st.chunk_count);
  w.U64(st.message_start_time);
  w.U64(st.message_end_time);
  w.U32(static_cast<uint32_t>(st.channel_message_counts.size() * 10));
  for (const auto& [id, n] : st.channel_message_counts) {
    w.U16(id);
    w.U64(n);
  }
  End(s, out);
}

void EncodeSummaryOffset(const SummaryOffset& so, std::vector<uint8_t>* out) {
  const size_t s = Begin(Op::kSummaryOffset, out);
  ByteWriter w(out);
  w.U8(so.group_opcode);
  w.U64(so.group_start);
  w.U64(so.group_length);
  End(s, out);
}

void EncodeDataEnd(uint32_t data_section_crc, std::vector<uint8_t>* out) {
  const size_t s = Begin(Op::kDataEnd, out);
  ByteWriter w(out);
  w.U32(data_section_crc);
  End(s, out);
}

bool ReadRecord(std::span<const uint8_t> data, RecordView* out) {
  ByteReader r(data);
  uint64_t len;
  if (!r.U8(&out->opcode) || !r.U64(&len)) return false;
  if (len > r.remaining()) return false;
  return r.Span(static_cast<size_t>(len), &out->content);
}

bool ParseHeader(std::span<const uint8_t> c, Header* out) {
  ByteReader r(c);
  r.String(&out->profile);
  r.String(&out->library);
  return r.ok();
}

bool ParseFooter(std::span<const uint8_t> c, Footer* out) {
  if (c.size() != kFooterContentSize) return false;
  ByteReader r(c);
  r.U64(&out->summary_start);
  r.U64(&out->summary_offset_start);
  r.U32(&out->summary_crc);
  return r.ok();
}

bool ParseSchema(std::span<const uint8_t> c, Schema* out) {
  ByteReader r(c);
  r.U16(&out->id);
  r.String(&out->name);
  r.String(&out->encoding);
  r.String(&out->data);
  return r.ok();
}

bool ParseChannel(std::span<const uint8_t> c, Channel* out) {
  ByteReader r(c);
  r.U16(&out->id);
  r.U16(&out->schema_id);
  r.String(&out->topic);
  r.String(&out->message_encoding);
  out->metadata.clear();
  if (!r.ok()) return false;
  return ForEachInLength32(&r, [&](ByteReader* in) {
    std::string k, v;
    if (!in->String(&k) || !in->String(&v)) return false;
    out->metadata[k] = v;
    return true;
  });
}

bool ParseMessage(std::span<const uint8_t> c, MessageHeader* out,
                  std::span<const uint8_t>* payload) {
  ByteReader r(c);
  r.U16(&out->channel_id);
  r.U32(&out->sequence);
  r.U64(&out->log_time);
  r.U64(&out->publish_time);
  if (!r.ok()) return false;
  *payload = r.rest();
  return true;
}

bool ParseChunk(std::span<const uint8_t> c, ChunkHeader* out, std::span<const uint8_t>* records) {
  ByteReader r(c);
  uint64_t size = 0;
  r.U64(&out->message_start_time);
  r.U64(&out->message_end_time);
  r.U64(&out->uncompressed_size);
  r.U32(&out->uncompressed_crc);
  r.String(&out->compression);
  r.U64(&size);
  if (!r.ok() || size > r.remaining()) return false;
  return r.Span(static_cast<size_t>(size), records);
}

bool ParseMessageIndex(std::span<const uint8_t> c, MessageIndex* out) {
  ByteReader r(c);
  r.U16(&out->channel_id);
  out->records.clear();
  if (!r.ok()) return false;
  return ForEachInLength32(&r, [&](ByteReader* in) {
    uint64_t t, off;
    if (!in->U64(&t) || !in->U64(&off)) return false;
    out->records.emplace_back(t, off);
    return true;
  });
}

bool ParseChunkIndex(std::span<const uint8_t> c, ChunkIndex* out) {
  ByteReader r(c);
  r.U64(&out->message_start_time);
  r.U64(&out->message_end_time);
  r.U64(&out->chunk_start_offset);
  r.U64(&out->chunk_length);
  out->message_index_offsets.clear();
  if (!r.ok()) return false;
  const bool map_ok = ForEachInLength32(&r, [&](ByteReader* in) {
    uint16_t id;
    uint64_t off;
    if (!in->U16(&id) || !in->U64(&off)) return false;
    out->message_index_offsets[id] = off;
    return true;
  });
  if (!map_ok) return false;
  r.U64(&out->message_index_length);
  r.String(&out->compression);
  r.U64(&out->compressed_size);
  r.U64(&out->uncompressed_size);
  return r.ok();
}

bool ParseStatistics(std::span<const uint8_t> c, Statistics* out) {
  ByteReader r(c);
  r.U64(&out->message_count);
  r.U16(&out->schema_count);
  r.U32(&out->channel_count);
  r.U32(&out->attachment_count);
  r.U32(&out->metadata_count);
  r.U32(&out->chunk_count);
  r.U64(&out->message_start_time);
  r.U64(&out->message_end_time);
  out->channel_message_counts.clear();
  if (!r.ok()) return false;
  return ForEachInLength32(&r, [&](ByteReader* in) {
    uint16_t id;
    uint64_t n;
    if (!in->U16(&id) || !in->U64(&n)) return false;
    out->channel_message_counts[id] = n;
    return true;
  });
}

bool ParseSummaryOffset(std::span<const uint8_t> c, SummaryOffset* out) {
  ByteReader r(c);
  r.U8(&out->group_opcode);
  r.U64(&out->group_start);
  r.U64(&out->group_length);
  return r.ok();
}

bool ParseDataEnd(std::span<const uint8_t> c, uint32_t* data_section_crc) {
  ByteReader r(c);
  return r.U32(data_section_crc);
}

}  // namespace coopnav::recording::mcap
