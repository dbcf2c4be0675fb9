// Cross-check with a third-party reader: Foxglove's @mcap/core (npm). Reads an uncompressed
// MCAP file written by coopnav twice, once streaming every record with CRC validation and once
// through the summary and indexes, and checks both agree with what the caller expects.
// Then decodes one message by its ros2msg schema (@foxglove/rosmsg, rosmsg2-serialization).
// Usage: node mcap_core_check.js FILE.mcap TOPIC TYPE COUNT   (NODE_PATH finds the packages;
// tests/recording/mcap_core_check.sh installs them)
"use strict";
const fs = require("fs");
const { McapStreamReader, McapIndexedReader } = require("@mcap/core");

function fail(msg) {
  console.error("mcap_core_check: " + msg);
  process.exit(1);
}

async function main() {
  const [file, topic, type, countText] = process.argv.slice(2);
  const expected = BigInt(countText);
  const bytes = fs.readFileSync(file);

  const stream = new McapStreamReader({ validateCrcs: true });
  stream.append(bytes);
  const counts = new Map();
  const schemas = new Map();
  const channels = new Map();
  let sawFooter = false;
  let sawDataEnd = false;
  for (let rec; (rec = stream.nextRecord()); ) {
    if (rec.type === "Schema") schemas.set(rec.id, rec);
    if (rec.type === "Channel") channels.set(rec.id, rec);
    if (rec.type === "Message") counts.set(rec.channelId, (counts.get(rec.channelId) || 0n) + 1n);
    if (rec.type === "DataEnd") sawDataEnd = true;
    if (rec.type === "Footer") sawFooter = true;
  }
  if (!stream.done()) fail("stream reader did not reach the end");
  if (!sawFooter || !sawDataEnd) fail("no Footer or DataEnd record");
  const channel = [...channels.values()].find((c) => c.topic === topic);
  if (!channel) fail("no channel " + topic);
  const schema = schemas.get(channel.schemaId);
  if (schema.name !== type || schema.encoding !== "ros2msg") fail("schema " + schema.name + " " + schema.encoding);
  if (channel.messageEncoding !== "cdr") fail("message encoding " + channel.messageEncoding);
  if (counts.get(channel.id) !== expected) fail("stream reader counted " + counts.get(channel.id));

  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => new Uint8Array(bytes.buffer, bytes.byteOffset + Number(offset), Number(size)),
  };
  const indexed = await McapIndexedReader.Initialize({ readable });
  if (indexed.statistics.messageCount !== expected) fail("statistics say " + indexed.statistics.messageCount);
  if (indexed.chunkIndexes.length === 0) fail("no chunk indexes");
  let n = 0n;
  let last = 0n;
  for await (const m of indexed.readMessages({ topics: [topic] })) {
    if (m.logTime < last) fail("indexed reader returned messages out of log-time order");
    last = m.logTime;
    n += 1n;
  }
  if (n !== expected) fail("indexed reader read " + n);

  // Decode one message by its ros2msg schema with Foxglove's parser and CDR reader.
  const { parse } = require("@foxglove/rosmsg");
  const { MessageReader } = require("@foxglove/rosmsg2-serialization");
  const reader = new MessageReader(parse(new TextDecoder().decode(schema.data), { ros2: true }));
  let decoded = 0;
  for await (const m of indexed.readMessages({ topics: [topic] })) {
    const msg = reader.readMessage(m.data);
    const stampNs = BigInt(msg.header.stamp.sec) * 1000000000n + BigInt(msg.header.stamp.nanosec);
    if (stampNs !== m.logTime) fail("decoded header stamp " + stampNs + " != log time " + m.logTime);
    if (typeof msg.header.frame_id !== "string" || msg.header.frame_id.length === 0)
      fail("decoded message has no header.frame_id");
    console.log("decoded one message: frame " + msg.header.frame_id + ", stamp " + stampNs);
    decoded += 1;
    break;
  }
  if (decoded !== 1) fail("no message to decode");
  console.log("ok: " + n + " messages on " + topic + " (" + type + "), streamed with CRCs and read by index");
}

main().catch((e) => fail(e.stack || String(e)));
