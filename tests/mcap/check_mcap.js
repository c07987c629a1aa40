#!/usr/bin/env node
// Reads MCAP files that rhap wrote with the MCAP project's own TypeScript reader (@mcap/core) and
// checks them against Foxglove's message schemas (@foxglove/schemas):
//   - McapStreamReader (CRCs validated) reads every record from magic to magic: header, schemas,
//     channels, chunks and the messages inside them, message indexes, data end, the summary
//     (schemas, channels, statistics, chunk indexes), summary offsets and footer;
//   - McapIndexedReader opens the file through its footer and summary, and reads every message
//     back through the chunk and message indexes: all of them, per topic and in a time window;
//     counts agree with the statistics; the data section CRC matches the bytes before DataEnd;
//   - every schema is a Foxglove schema (its name a @foxglove/schemas title, encoding
//     "jsonschema"), and its text describes the same properties, types, titles, enumerations and
//     base64 fields as that package's definition; every channel's encoding is "json";
//   - every message is JSON that validates against the package's full schema (required fields,
//     no field the schema lacks, types, enumeration values, integer bounds, base64), and Grids
//     and RawImages hold as many bytes as their strides say.
// Usage: node check_mcap.js [--topics /a,/b] [--min-messages N] FILE.mcap …
//   --topics: these topics must be present (others are allowed).
// Prints one line per file; exit status 1 when anything is wrong.
"use strict";

const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { crc32 } = require("@foxglove/crc");
const zstd = require("@foxglove/wasm-zstd");
const foxgloveSchemas = require("@foxglove/schemas/jsonschema");

const byTitle = new Map(Object.values(foxgloveSchemas).map((s) => [s.title, s]));

// --- schema text vs @foxglove/schemas ------------------------------------------------------------

function compareSchema(ours, theirs, path, errors) {
  if (theirs.oneOf) {
    const want = theirs.oneOf.map((o) => `${o.title}=${o.const}`).join(",");
    const got = (ours.oneOf || []).map((o) => `${o.title}=${o.const}`).join(",");
    if (want !== got) errors.push(`${path}: enumeration ${got} (Foxglove: ${want})`);
    if (ours.title !== theirs.title) errors.push(`${path}: title ${ours.title} (Foxglove: ${theirs.title})`);
    return;
  }
  if (ours.type !== theirs.type) {
    errors.push(`${path}: type ${ours.type} (Foxglove: ${theirs.type})`);
    return;
  }
  if (theirs.type === "object" && ours.title !== theirs.title)
    errors.push(`${path}: title ${ours.title} (Foxglove: ${theirs.title})`);
  if (ours.contentEncoding !== theirs.contentEncoding)
    errors.push(`${path}: contentEncoding ${ours.contentEncoding} (Foxglove: ${theirs.contentEncoding})`);
  if (theirs.type === "object") {
    const mine = Object.keys(ours.properties || {});
    const want = Object.keys(theirs.properties || {});
    for (const k of want) if (!mine.includes(k)) errors.push(`${path}.${k}: missing`);
    for (const k of mine) if (!want.includes(k)) errors.push(`${path}.${k}: not a Foxglove field`);
    for (const k of want)
      if (mine.includes(k)) compareSchema(ours.properties[k], theirs.properties[k], `${path}.${k}`, errors);
  }
  if (theirs.type === "array") compareSchema(ours.items || {}, theirs.items, `${path}[]`, errors);
}

// --- a message vs the full Foxglove schema -------------------------------------------------------

const BASE64 = /^(?:[A-Za-z0-9+/]{4})*(?:[A-Za-z0-9+/]{2}==|[A-Za-z0-9+/]{3}=)?$/;

function validate(value, schema, path, errors) {
  if (errors.length > 20) return;
  if (schema.oneOf) {
    if (!schema.oneOf.some((o) => o.const === value))
      errors.push(`${path}: ${JSON.stringify(value)} is not a ${schema.title} value`);
    return;
  }
  switch (schema.type) {
    case "object": {
      if (typeof value !== "object" || value === null || Array.isArray(value)) {
        errors.push(`${path}: not an object`);
        return;
      }
      for (const k of schema.required || []) if (!(k in value)) errors.push(`${path}.${k}: missing`);
      for (const k of Object.keys(value)) {
        if (!(k in (schema.properties || {}))) errors.push(`${path}.${k}: not in ${schema.title}`);
        else validate(value[k], schema.properties[k], `${path}.${k}`, errors);
      }
      return;
    }
    case "array":
      if (!Array.isArray(value)) errors.push(`${path}: not an array`);
      else value.forEach((v, i) => validate(v, schema.items, `${path}[${i}]`, errors));
      return;
    case "number":
      if (typeof value !== "number" || !Number.isFinite(value)) errors.push(`${path}: ${value} is not a finite number`);
      return;
    case "integer":
      if (!Number.isInteger(value)) errors.push(`${path}: ${value} is not an integer`);
      else if (schema.minimum !== undefined && value < schema.minimum) errors.push(`${path}: ${value} < ${schema.minimum}`);
      else if (schema.maximum !== undefined && value > schema.maximum) errors.push(`${path}: ${value} > ${schema.maximum}`);
      return;
    case "string":
      if (typeof value !== "string") errors.push(`${path}: not a string`);
      else if (schema.contentEncoding === "base64" && !BASE64.test(value)) errors.push(`${path}: not base64`);
      return;
    case "boolean":
      if (typeof value !== "boolean") errors.push(`${path}: not a boolean`);
      return;
    default:
      errors.push(`${path}: schema type ${schema.type} not handled by this checker`);
  }
}

const NUMERIC_SIZE = { 1: 1, 2: 1, 3: 2, 4: 2, 5: 4, 6: 4, 7: 4, 8: 8 };
const PIXEL_SIZE = { rgb8: 3, bgr8: 3, rgba8: 4, mono8: 1, mono16: 2, "16UC1": 2, "32FC1": 4 };

// What the schemas cannot say: byte counts of Grids and RawImages, unique entity ids.
function checkSemantics(schemaName, m, where, errors) {
  if (schemaName === "foxglove.Grid") {
    const n = Buffer.from(m.data, "base64").length;
    if (m.row_stride < m.column_count * m.cell_stride) errors.push(`${where}: row_stride < column_count × cell_stride`);
    if (m.row_stride <= 0 || n % m.row_stride !== 0 || n === 0) errors.push(`${where}: ${n} data bytes, row_stride ${m.row_stride}`);
    for (const f of m.fields)
      if (f.offset + (NUMERIC_SIZE[f.type] || 99) > m.cell_stride) errors.push(`${where}: field ${f.name} beyond cell_stride`);
  } else if (schemaName === "foxglove.RawImage") {
    const n = Buffer.from(m.data, "base64").length;
    if (n !== m.height * m.step) errors.push(`${where}: ${n} data bytes, height × step = ${m.height * m.step}`);
    if (!(m.encoding in PIXEL_SIZE)) errors.push(`${where}: encoding ${m.encoding}`);
    else if (m.step < m.width * PIXEL_SIZE[m.encoding]) errors.push(`${where}: step < width × pixel size`);
  } else if (schemaName === "foxglove.SceneUpdate") {
    const ids = m.entities.map((e) => e.id);
    if (new Set(ids).size !== ids.length) errors.push(`${where}: duplicate entity ids`);
  }
}

// --- one file -------------------------------------------------------------------------------------

const decompressHandlers = { zstd: (buffer, size) => zstd.decompress(buffer, Number(size)) };

async function checkFile(file, options) {
  const errors = [];
  const bytes = new Uint8Array(fs.readFileSync(file));

  // Every record, in file order, CRCs validated.
  const stream = new McapStreamReader({ includeChunks: true, decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  const kinds = {};
  let streamMessages = 0;
  for (let r; (r = stream.nextRecord()); ) {
    kinds[r.type] = (kinds[r.type] || 0) + 1;
    if (r.type === "Message") ++streamMessages;
  }
  if (!stream.done()) errors.push("the stream reader did not reach the footer");
  for (const k of ["Header", "Schema", "Channel", "Message", "Chunk", "MessageIndex", "ChunkIndex",
                   "Statistics", "SummaryOffset", "DataEnd", "Footer"])
    if (!kinds[k]) errors.push(`no ${k} record`);

  // Through the footer, summary and indexes.
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const stats = reader.statistics;
  if (!stats) throw new Error("no Statistics record in the summary");
  if (reader.chunkIndexes.length !== stats.chunkCount || stats.chunkCount !== kinds.Chunk)
    errors.push(`chunks: ${reader.chunkIndexes.length} indexed, ${stats.chunkCount} in the statistics, ${kinds.Chunk} in the file`);
  for (const op of [3, 4, 8, 11])
    if (!reader.summaryOffsetsByOpcode.has(op)) errors.push(`no summary offset for opcode ${op}`);
  const dataEnd = Number(reader.footer.summaryStart) - 13;
  if (bytes[dataEnd] !== 0x0f) errors.push("no DataEnd record just before the summary");
  else if (reader.dataSectionCrc !== crc32(bytes.subarray(0, dataEnd)))
    errors.push(`data section CRC ${reader.dataSectionCrc} != CRC of the bytes before DataEnd`);

  // Schemas and channels.
  const schemaOf = new Map();
  for (const [id, s] of reader.schemasById) {
    const theirs = byTitle.get(s.name);
    if (!theirs) {
      errors.push(`schema ${id} '${s.name}' is not a Foxglove schema`);
      continue;
    }
    if (s.encoding !== "jsonschema") errors.push(`schema ${s.name}: encoding ${s.encoding}`);
    const schemaErrors = [];
    compareSchema(JSON.parse(new TextDecoder().decode(s.data)), theirs, s.name, schemaErrors);
    errors.push(...schemaErrors.slice(0, 10));
  }
  const topics = new Map();
  for (const [id, c] of reader.channelsById) {
    const s = reader.schemasById.get(c.schemaId);
    if (!s) errors.push(`channel ${c.topic} has no schema`);
    if (c.messageEncoding !== "json") errors.push(`channel ${c.topic}: message encoding ${c.messageEncoding}`);
    schemaOf.set(id, s ? s.name : "");
    topics.set(c.topic, { id, schema: s ? s.name : "", count: 0 });
  }

  // Every message through the indexes, in log-time order.
  let count = 0, last = -1n;
  const times = [];
  const perChannel = new Map();
  for await (const m of reader.readMessages()) {
    ++count;
    if (m.logTime < last) errors.push("messages not in log-time order");
    last = m.logTime;
    times.push(m.logTime);
    perChannel.set(m.channelId, (perChannel.get(m.channelId) || 0) + 1);
    const name = schemaOf.get(m.channelId);
    const schema = byTitle.get(name);
    if (!schema) continue;
    let msg;
    try {
      msg = JSON.parse(new TextDecoder().decode(m.data));
    } catch (e) {
      errors.push(`message on channel ${m.channelId}: not JSON (${e.message})`);
      continue;
    }
    const where = `${reader.channelsById.get(m.channelId).topic}@${m.logTime}`;
    const msgErrors = [];
    validate(msg, schema, `${where} ${name}`, msgErrors);
    checkSemantics(name, msg, where, msgErrors);
    errors.push(...msgErrors.slice(0, 5));
    if (errors.length > 40) break;
  }
  if (BigInt(count) !== stats.messageCount || count !== streamMessages)
    errors.push(`messages: ${count} through the indexes, ${stats.messageCount} in the statistics, ${streamMessages} in the file`);
  for (const [id, n] of stats.channelMessageCounts)
    if ((perChannel.get(id) || 0) !== Number(n)) errors.push(`channel ${id}: ${perChannel.get(id) || 0} read, ${n} counted`);

  // Per topic and in a time window, through the message indexes again.
  for (const [topic, t] of topics) {
    for await (const m of reader.readMessages({ topics: [topic] })) {
      if (m.channelId !== t.id) errors.push(`topic ${topic}: message of channel ${m.channelId}`);
      ++t.count;
    }
    if (t.count !== (perChannel.get(t.id) || 0)) errors.push(`topic ${topic}: ${t.count} by topic, ${perChannel.get(t.id) || 0} in all`);
  }
  if (times.length > 2) {
    const lo = times[Math.floor(times.length / 3)], hi = times[Math.floor((2 * times.length) / 3)];
    let window = 0;
    for await (const m of reader.readMessages({ startTime: lo, endTime: hi })) {
      if (m.logTime < lo || m.logTime > hi) errors.push("a message outside the time window");
      ++window;
    }
    const want = times.filter((t) => t >= lo && t <= hi).length;
    if (window !== want) errors.push(`time window: ${window} messages, ${want} expected`);
  }

  for (const t of options.topics) if (!topics.has(t)) errors.push(`topic ${t} missing`);
  if (count < options.minMessages) errors.push(`${count} messages, at least ${options.minMessages} expected`);
  const listing = [...topics].map(([topic, t]) => `${topic}:${t.schema.replace("foxglove.", "")}×${t.count}`).join(" ");
  return { errors, line: `${count} messages, ${stats.chunkCount} chunks, ${topics.size} topics: ${listing}` };
}

async function main() {
  const options = { topics: [], minMessages: 1 };
  const files = [];
  const args = process.argv.slice(2);
  for (let i = 0; i < args.length; ++i) {
    if (args[i] === "--topics") options.topics = args[++i].split(",").filter(Boolean);
    else if (args[i] === "--min-messages") options.minMessages = Number(args[++i]);
    else files.push(args[i]);
  }
  if (files.length === 0) {
    console.error("usage: node check_mcap.js [--topics /a,/b] [--min-messages N] FILE.mcap …");
    process.exit(2);
  }
  await zstd.isLoaded;
  let failed = false;
  for (const file of files) {
    try {
      const { errors, line } = await checkFile(file, options);
      if (errors.length) {
        failed = true;
        console.log(`FAIL: ${file}: ${line}`);
        for (const e of errors.slice(0, 30)) console.log(`  ${e}`);
      } else {
        console.log(`ok: ${file}: ${line}`);
      }
    } catch (e) {
      failed = true;
      console.log(`FAIL: ${file}: ${e.message}`);
    }
  }
  process.exit(failed ? 1 : 0);
}

main();
