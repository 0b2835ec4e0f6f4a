// Compares one topic of two MCAP files message by message, matched by header stamp: how many of the
// first file's messages the second has, and the largest difference of a numeric array field.
//   node compare_mcap.mjs A.mcap B.mcap TOPIC FIELD      e.g. /joint_states position
import { McapStreamReader } from "@mcap/core";
import { parse } from "@foxglove/rosmsg";
import { MessageReader } from "@foxglove/rosmsg2-serialization";
import { readFileSync } from "node:fs";

function load(file, topic, field) {
  const reader = new McapStreamReader();
  reader.append(readFileSync(file));
  const schemas = new Map(), readers = new Map(), byStamp = new Map();
  for (let rec; (rec = reader.nextRecord()); ) {
    if (rec.type === "Schema") schemas.set(rec.id, rec);
    else if (rec.type === "Channel" && rec.topic === topic)
      readers.set(rec.id, new MessageReader(parse(new TextDecoder().decode(schemas.get(rec.schemaId).data), { ros2: true })));
    else if (rec.type === "Message" && readers.has(rec.channelId)) {
      const m = readers.get(rec.channelId).readMessage(rec.data);
      byStamp.set(`${m.header.stamp.sec}.${m.header.stamp.nanosec}`, Array.from(m[field]));
    }
  }
  return byStamp;
}
const [a, b, topic, field] = process.argv.slice(2);
const A = load(a, topic, field), B = load(b, topic, field);
let matched = 0, maxDiff = 0;
for (const [stamp, va] of A) {
  const vb = B.get(stamp);
  if (!vb) continue;
  matched++;
  for (let i = 0; i < Math.max(va.length, vb.length); i++) maxDiff = Math.max(maxDiff, Math.abs((va[i] ?? NaN) - (vb[i] ?? NaN)) || 0);
  if (va.length !== vb.length) maxDiff = Infinity;
}
console.log(JSON.stringify({ topic, field, first: A.size, second: B.size, matched, max_difference: maxDiff }));
