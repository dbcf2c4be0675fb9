// Typed readers and writers over our own value types (common/messages.h). The generated IDL
// types never appear here: conversions live in transport/convert.cc, the only place that knows
// both. Supported message types are instantiated explicitly in typed.cc.
//
// Readers do not run application code in Fast DDS callbacks: each reader owns one thread that
// waits on a WaitSet (the reader's data-available condition plus a GuardCondition for
// shutdown), takes every sample, converts it and hands it over through a latest-value mailbox
// (Delivery::kLatest) or a bounded queue (Delivery::kQueue, when every sample matters).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/mailbox.h"
#include "common/time.h"
#include "transport/participant.h"
#include "transport/qos.h"

namespace coopnav::transport {

// A sample as handed to the application, stamped with its arrival on the reader's clock.
template <typename Msg>
struct Received {
  Msg msg;
  Time arrival;  // on the clock given to the reader (steady by default)
};

// The registered DDS type name of Msg, e.g. "sensor_msgs::msg::dds_::LaserScan_".
template <typename Msg>
std::string RegisteredTypeName();

// CDR encoding exactly as on the wire (4-byte encapsulation header + payload), which is also
// what ROS 2 bags store for message encoding "cdr". For recording, replay and fuzzing.
template <typename Msg>
bool SerializeCdr(const Msg& msg, std::vector<uint8_t>* out);
// Returns false (never throws, never crashes) on truncated or malformed input.
template <typename Msg>
bool DeserializeCdr(const uint8_t* data, size_t size, Msg* out);

template <typename Msg>
class Writer {
 public:
  // Aborts on failure to create the entities only through `error` being set; check ok().
  Writer(const Participant& participant, const std::string& topic, TopicKind kind);
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  bool ok() const;
  const std::string& error() const;

  // Converts and publishes. Not thread safe: one writing thread per writer. Reuses one sample
  // buffer, so it does not allocate once sequences have reached their steady-state sizes.
  bool Write(const Msg& msg);

  int matched_readers() const;
  // Blocks up to `timeout` until at least `count` readers matched (start-up and tests only).
  bool WaitForReaders(int count, Duration timeout) const;
  // Reliable topics: blocks until every matched reader acknowledged every sample (shutdown).
  bool WaitForAcknowledgments(Duration timeout) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

enum class Delivery { kLatest, kQueue };

struct ReaderOptions {
  TopicKind kind = TopicKind::kSensor;
  Delivery delivery = Delivery::kLatest;
  size_t queue_capacity = 64;        // kQueue only; oldest dropped (and counted) when full
  const Clock* clock = nullptr;      // arrival stamps; null = steady clock
};

template <typename Msg>
class Reader {
 public:
  Reader(const Participant& participant, const std::string& topic, const ReaderOptions& options);
  ~Reader();  // stops the thread, then deletes the entities
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  bool ok() const;
  const std::string& error() const;

  // Delivery::kLatest: the newest sample.
  const LatestValueMailbox<Received<Msg>>& latest() const;
  // Delivery::kQueue: every sample, in order of arrival.
  BoundedQueue<Received<Msg>>& queue();

  // Samples delivered since creation.
  uint64_t received_count() const;
  int matched_writers() const;
  // Blocks until received_count() > after or timeout (tools and tests, never the loop).
  bool WaitForSamples(uint64_t after, Duration timeout) const;
  bool WaitForWriters(int count, Duration timeout) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace coopnav::transport
