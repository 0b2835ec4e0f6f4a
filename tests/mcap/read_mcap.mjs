// Reads an MCAP file with the MCAP reference reader (@mcap/core's stream reader) and decodes every
// message with its channel's schema (ros2msg, CDR: @foxglove/rosmsg and
// @foxglove/rosmsg2-serialization). Prints one JSON object: per topic the message count, how many
// failed to decode, the decoded first message, and the stamps' order. Exit 1 on any failure.
//   node read_mcap.mjs FILE.mcap
import { McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { readFileSync } from "node:fs";

const file = process.argv[2];
const reader = new McapStreamReader();
reader.append(readFileSync(file));
const schemas = new Map(), channels = new Map(), topics = {};
let header = null, footer = false, failures = 0;
for (let rec; (rec = reader.nextRecord()); ) {
  if (rec.type === "Header") header = { profile: rec.profile, library: rec.library };
  else if (rec.type === "Schema") schemas.set(rec.id, rec);
  else if (rec.type === "Channel") {
    const schema = schemas.get(rec.schemaId);
    if (!schema || schema.encoding !== "ros2msg" || rec.messageEncoding !== "cdr") {
      console.error(`channel ${rec.topic}: expected a ros2msg schema and cdr, got ${schema?.encoding} / ${rec.messageEncoding}`);
      failures++;
      continue;
    }
    const defs = parse(new TextDecoder().decode(schema.data), { ros2: true });
    channels.set(rec.id, { topic: rec.topic, schema: schema.name, reader: new MessageReader(defs) });
    topics[rec.topic] = { schema: schema.name, messages: 0, undecodable: 0, stamps_ordered: true, first: null };
  } else if (rec.type === "Message") {
    const ch = channels.get(rec.channelId);
    const t = topics[ch.topic];
    t.messages++;
    try {
      const msg = ch.reader.readMessage(rec.data);
      if (t.first === null) t.first = msg;
      const s = msg.header?.stamp;
      if (s) {
        const ns = BigInt(s.sec) * 1000000000n + BigInt(s.nanosec);
        if (t.last_ns !== undefined && ns < BigInt(t.last_ns)) t.stamps_ordered = false;
        t.last_ns = ns.toString();
      }
    } catch (e) {
      t.undecodable++;
      failures++;
      if (t.undecodable === 1) console.error(`${ch.topic}: ${e.message}`);
    }
  } else if (rec.type === "Footer") footer = true;
}
if (!reader.done()) { console.error("the stream reader did not reach the end magic"); failures++; }
if (!footer) { console.error("no footer"); failures++; }
const replacer = (k, v) => (typeof v === "bigint" ? v.toString() : ArrayBuffer.isView(v) ? Array.from(v) : v);
console.log(JSON.stringify({ file, header, topics, failures }, replacer));
process.exit(failures === 0 ? 0 : 1);
