#!/usr/bin/env node
// Reference LAZ -> LAS decoder built on laz-perf 0.0.7 (LAZperf compiled to WASM).
// Benchmark / test-fixture tool only; not part of Trestle.
//
//   node decode.mjs IN.laz OUT.las [--time]     (OUT.las "-": decode only, write nothing)
//
// Output layout: the input's public header (header-size bytes), every VLR except the
// LASzip one (user id "laszip encoded", record id 22204), the decoded point records,
// then the input's EVLRs (LAS 1.4). Fixed up in the header: VLR count, offset to point
// data, point-format byte (compression bits 7 and 6 cleared) and the EVLR start.
// Any bytes between the last VLR and the point data (e.g. the 0xDD 0xCC signature some
// old writers leave there) are not copied.

import fs from 'node:fs';
import lazPerfPkg from 'laz-perf'; // CommonJS package: default import is its exports object

const args = process.argv.slice(2);
const wantTime = args.includes('--time');
const [inPath, outPath] = args.filter((a) => a !== '--time');
if (!inPath || !outPath) {
  console.error('usage: node decode.mjs IN.laz OUT.las [--time]');
  process.exit(2);
}

function fail(msg) {
  console.error(`decode.mjs: ${inPath}: ${msg}`);
  process.exit(1);
}

const src = fs.readFileSync(inPath);
if (src.length < 227 || src.toString('latin1', 0, 4) !== 'LASF') fail('not a LAS/LAZ file');

// --- Parse the parts of the public header we need (little-endian). ---
const versionMinor = src[25];
const headerSize = src.readUInt16LE(94);
const pointOffset = src.readUInt32LE(96);
const vlrCount = src.readUInt32LE(100);
const formatByte = src[104];
const format = formatByte & 0x3f;
const recordLength = src.readUInt16LE(105);
const is14 = versionMinor >= 4 && headerSize >= 375;
// LAS 1.4 keeps the authoritative 64-bit count at 247; older files only have 107.
const count = is14 ? Number(src.readBigUInt64LE(247)) : src.readUInt32LE(107);
const evlrStart = is14 ? Number(src.readBigUInt64LE(235)) : 0;
const evlrCount = is14 ? src.readUInt32LE(243) : 0;

if ((formatByte & 0xc0) === 0) fail('point format byte has no compression bit: not LAZ');
if (![0, 1, 2, 3, 6, 7, 8].includes(format)) {
  fail(`point format ${format} is not supported by laz-perf 0.0.7 (only 0-3, 6-8)`);
}

// --- Walk the VLRs: keep all but the LASzip one. ---
const keptVlrs = [];
let p = headerSize;
let sawLaszip = false;
for (let i = 0; i < vlrCount; i++) {
  if (p + 54 > pointOffset) fail('VLRs run past the offset to point data');
  const userId = src.toString('latin1', p + 2, p + 18).replace(/\0.*$/s, '');
  const recordId = src.readUInt16LE(p + 18);
  const end = p + 54 + src.readUInt16LE(p + 20);
  if (userId === 'laszip encoded' && recordId === 22204) sawLaszip = true;
  else keptVlrs.push(src.subarray(p, end));
  p = end;
}
if (!sawLaszip) fail('no LASzip VLR');

// --- Measure the EVLRs (each: 60-byte header whose uint64 at +20 is the payload length). ---
let evlrBytes = 0;
for (let i = 0; i < evlrCount; i++) {
  const q = evlrStart + evlrBytes;
  if (q + 60 > src.length) fail('EVLR runs past end of file');
  evlrBytes += 60 + Number(src.readBigUInt64LE(q + 20));
}
if (evlrStart + evlrBytes > src.length) fail('EVLR runs past end of file');

// --- Preallocate the whole output file and write header + kept VLRs. ---
const vlrBytes = keptVlrs.reduce((n, v) => n + v.length, 0);
const outPointOffset = headerSize + vlrBytes;
const pointBytes = count * recordLength;
const out = Buffer.allocUnsafe(outPointOffset + pointBytes + evlrBytes);
src.copy(out, 0, 0, headerSize);
let o = headerSize;
for (const v of keptVlrs) o += v.copy(out, o);
out.writeUInt32LE(keptVlrs.length, 100);
out.writeUInt32LE(outPointOffset, 96);
out[104] = formatByte & 0x3f;
if (evlrCount > 0) out.writeBigUInt64LE(BigInt(outPointOffset + pointBytes), 235);

// --- Decode with laz-perf. ---
const lp = await lazPerfPkg.createLazPerf();
// LASZip.open() reads straight from WASM memory, so the whole file lives there while decoding.
const filePtr = lp._malloc(src.length);
lp.HEAPU8.set(src, filePtr);
// One reused WASM buffer for a batch of points; one copy out per batch (no per-point allocation).
const BATCH = 4096;
const batchPtr = lp._malloc(BATCH * recordLength);
const laszip = new lp.LASZip();

let decodeErr = null;
const t0 = process.hrtime.bigint();
try {
  laszip.open(filePtr, src.length);
  if (laszip.getCount() !== count) throw new Error(`laz-perf count ${laszip.getCount()} != header count ${count}`);
  if (laszip.getPointLength() !== recordLength) throw new Error(`laz-perf record length ${laszip.getPointLength()} != header ${recordLength}`);
  for (let done = 0; done < count; ) {
    const n = Math.min(BATCH, count - done);
    for (let i = 0, dst = batchPtr; i < n; i++, dst += recordLength) laszip.getPoint(dst);
    // HEAPU8 is re-read each batch: a WASM memory growth would detach the old view.
    out.set(lp.HEAPU8.subarray(batchPtr, batchPtr + n * recordLength), outPointOffset + done * recordLength);
    done += n;
  }
} catch (e) {
  // This laz-perf build has C++ exception catching disabled: a decode error (corrupt or
  // truncated file) arrives as a string holding only a pointer, not the C++ message.
  decodeErr = e instanceof Error ? e.message : `laz-perf threw ${String(e)}`;
}
const t1 = process.hrtime.bigint();
laszip.delete();
lp._free(batchPtr);
lp._free(filePtr);
if (decodeErr) fail(decodeErr);

// --- EVLRs go after the points, unchanged. ---
src.copy(out, outPointOffset + pointBytes, evlrStart, evlrStart + evlrBytes);
if (outPath !== '-') fs.writeFileSync(outPath, out);

if (wantTime) console.log(JSON.stringify({ points: count, seconds: Number(t1 - t0) / 1e9 }));
