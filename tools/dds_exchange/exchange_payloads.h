// Deterministic message contents for the DDS exchange tools: the publisher fills message n
// from n alone, so the subscriber can check every field of every sample it receives.
#pragma once

#include <cstdint>
#include <optional>

#include "common/messages.h"

namespace coopnav::tools {

// frame_id carries the sequence number ("exchange/<n>"); the stamp is the send time.
void FillTracks(uint64_t n, int num_humans, Time stamp, TrackedHumansMsg* out);
void FillScan(uint64_t n, int num_beams, Time stamp, LaserScanMsg* out);

// The sequence number in a received message's frame_id, if it is one of ours.
std::optional<uint64_t> SequenceOf(const Header& header);

// True when every field of a received message equals what FillX(n, ...) produced, allowing
// for headings passing through quaternions.
bool TracksMatch(const TrackedHumansMsg& got, int num_humans);
bool ScanMatches(const LaserScanMsg& got, int num_beams);

}  // namespace coopnav::tools
