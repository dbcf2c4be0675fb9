// Fuzzes the MCAP reader (recording/mcap_reader): the input is a whole .mcap file. It is opened
// strictly and in recovery mode; every message is visited (through the indexes when the file
// has them), a ranged read on one topic is done, and the file is verified.
//
// Oracle: every malformed input gives false and an error message; never a crash, an exception
// or a sanitizer report. A visited message's data lies inside the file or a decompressed chunk
// (ASan checks every byte of it being read here).
#include <cstdint>
#include <cstdlib>
#include <span>

#include "fuzz/fuzz_input.h"
#include "recording/mcap_reader.h"

namespace {

uint64_t Touch(const coopnav::recording::McapMessageView& m) {
  uint64_t sum = m.log_time + m.sequence;
  for (const uint8_t b : m.data) sum += b;
  if (m.channel == nullptr) std::abort();
  return sum;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace coopnav::recording;
  const std::string path =
      coopnav::fuzz::WriteScratch("input.mcap", std::span<const uint8_t>(data, size));
  volatile uint64_t sink = 0;
  for (const bool recover : {false, true}) {
    McapReader reader;
    McapReaderOptions options;
    options.recover = recover;
    if (!reader.Open(path, options)) {
      if (reader.error().empty()) std::abort();
      continue;
    }
    reader.ReadMessages([&](const McapMessageView& m) {
      sink = sink + Touch(m);
      return true;
    });
    if (!reader.channels().empty()) {
      McapReadRange range;
      range.topics = {reader.channels().begin()->second.topic};
      range.start_time = 1;
      range.end_time = 1ull << 62;
      reader.ReadMessages(range, [&](const McapMessageView& m) {
        sink = sink + Touch(m);
        return true;
      });
    }
    reader.Verify();
  }
  return 0;
}
