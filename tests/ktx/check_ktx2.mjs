// SPDX-License-Identifier: MIT
// Reads the KTX2 files ktx2_samples wrote with ktx-parse 2.0.0, an independent reader, and checks
// each against expected.json and against the KTX 2.0 facts below (shared/docs/ktx2.md): format,
// sizes, level index, every DFD field and sample, the key/value entries, the level data as numbers,
// and that write(read(file), {keepWriter: true}) gives the file back byte for byte. The ue4
// preset's PreIntegratedGF.ktx2 must be VK_FORMAT_R16G16_UNORM (77), as UE4 stores it.
// Usage: node check_ktx2.mjs DIR
import { read, write } from 'ktx-parse';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { isDeepStrictEqual } from 'node:util';

// vkFormat by precision and stored channel count (§3.2; 3-channel tables are padded to 4).
const VK_FORMAT = {
  half: { 1: 76, 2: 83, 4: 97 }, float: { 1: 100, 2: 103, 4: 109 },
  unorm16: { 1: 70, 2: 77, 4: 91 }, unorm8: { 1: 9, 2: 16, 4: 37 },
};
const TYPE_SIZE = { half: 2, float: 4, unorm16: 2, unorm8: 1 };
const CHANNEL_ID = [0, 1, 2, 15]; // KDF RGBSDA: R, G, B, A
const MINUS_ONE = -1082130432; // -1.0f (0xBF800000) as ktx-parse reads it for signed channels (Int32)
const PLUS_ONE = 1065353216; // 1.0f (0x3F800000)
// KDF §5.15-5.17 per precision: channelType qualifiers (FLOAT | SIGNED for the floats, none for
// UNORM) and sampleLower/Upper (-1.0f, 1.0f; UNORM: 0 and 2^bits - 1, the integers of 0.0 and 1.0).
const SAMPLE = {
  half: { qualifiers: 0xc0, lower: MINUS_ONE, upper: PLUS_ONE },
  float: { qualifiers: 0xc0, lower: MINUS_ONE, upper: PLUS_ONE },
  unorm16: { qualifiers: 0, lower: 0, upper: 65535 },
  unorm8: { qualifiers: 0, lower: 0, upper: 255 },
};
const UE4_FILE = 'PreIntegratedGF.ktx2';

/// IEEE 754 binary16 to a number (Node 20 has no Float16Array).
function fromHalf(bits) {
  const sign = bits & 0x8000 ? -1 : 1;
  const exponent = (bits >> 10) & 0x1f;
  const mantissa = bits & 0x3ff;
  if (exponent === 0) return sign * mantissa * 2 ** -24;
  if (exponent === 31) return mantissa ? NaN : sign * Infinity;
  return sign * (1 + mantissa / 1024) * 2 ** (exponent - 15);
}

/// Problems found in one file, as lines "field: got X, want Y".
function check(sample, bytes, version) {
  const problems = [];
  const expect = (what, got, want) => {
    if (!isDeepStrictEqual(got, want)) problems.push(`${what}: got ${JSON.stringify(got)}, want ${JSON.stringify(want)}`);
  };
  const c = read(bytes);
  const stored = sample.components; // the channels, 3 padded to 4, or as the recipe's ktx2_format says
  const typeSize = TYPE_SIZE[sample.precision];
  const texelBytes = stored * typeSize;
  const oneByOne = sample.size.length === 1 && sample.ktx2_1d === '2d'; // ktx2_1d = "2d": N x 1
  const [width, height = oneByOne ? 1 : 0, depth = 0] = sample.size;
  const texels = sample.size.reduce((a, b) => a * b, 1);

  expect('vkFormat', c.vkFormat, VK_FORMAT[sample.precision][stored]);
  if (sample.file === UE4_FILE) expect('ue4 vkFormat (VK_FORMAT_R16G16_UNORM, UE4\'s G16R16)', c.vkFormat, 77);
  expect('typeSize', c.typeSize, typeSize);
  expect('pixelWidth, pixelHeight, pixelDepth', [c.pixelWidth, c.pixelHeight, c.pixelDepth], [width, height, depth]);
  expect('layerCount, faceCount, levelCount', [c.layerCount, c.faceCount, c.levelCount], [0, 1, 1]);
  expect('supercompressionScheme', c.supercompressionScheme, 0);
  expect('levels', c.levels.length, 1);
  expect('level 0 byteLength', c.levels[0].levelData.byteLength, texels * texelBytes);
  expect('level 0 uncompressedByteLength', c.levels[0].uncompressedByteLength, texels * texelBytes);
  // §3.13.2: lcm(texel size, 4), which for these power-of-two texel sizes is the larger of the two.
  expect('level 0 byteOffset % lcm(texel, 4)', c.levels[0].levelData.byteOffset % Math.max(texelBytes, 4), 0);

  expect('DFD blocks', c.dataFormatDescriptor.length, 1);
  const d = c.dataFormatDescriptor[0];
  expect('DFD vendorId, descriptorType, versionNumber', [d.vendorId, d.descriptorType, d.versionNumber], [0, 0, 2]);
  expect('DFD colorModel (RGBSDA)', d.colorModel, 1);
  expect('DFD colorPrimaries (UNSPECIFIED: data, not colour)', d.colorPrimaries, 0);
  expect('DFD transferFunction (LINEAR)', d.transferFunction, 1);
  expect('DFD flags', d.flags, 0);
  expect('DFD texelBlockDimension', d.texelBlockDimension, [0, 0, 0, 0]);
  expect('DFD bytesPlane', d.bytesPlane, [texelBytes, 0, 0, 0, 0, 0, 0, 0]);
  expect('DFD sample count', d.samples.length, stored);
  d.samples.forEach((s, i) => {
    expect(`DFD sample ${i}`, s, {
      bitOffset: i * 8 * typeSize, bitLength: 8 * typeSize - 1, channelType: SAMPLE[sample.precision].qualifiers | CHANNEL_ID[i],
      samplePosition: [0, 0, 0, 0], sampleLower: SAMPLE[sample.precision].lower, sampleUpper: SAMPLE[sample.precision].upper,
    });
  });
  const raw = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  expect('dfdTotalSize', raw.getUint32(raw.getUint32(48, true), true), 28 + 16 * stored);

  const keys = Object.keys(c.keyValue);
  expect('key order', keys, [...keys].sort());
  const want = { KTXorientation: 'rdi'.slice(0, oneByOne ? 2 : sample.size.length), KTXwriter: `brdfbake ${version}`, ...sample.description };
  const got = {};
  for (const key of keys) {
    const v = c.keyValue[key];
    if (typeof v === 'string') { got[key] = v; continue; } // ktx-parse decodes KTX* values itself
    const text = new TextDecoder().decode(v);
    if (!text.endsWith('\0')) problems.push(`${key}: value has no terminating NUL`);
    got[key] = text.replace(/\0$/, '');
  }
  if (stored > sample.channels) { // the padded components, named: "A: ...", "G: ...", "B, A: ..."
    const names = ['R', 'G', 'B', 'A'].slice(sample.channels, stored).join(', ');
    if (!String(got['brdfbake:padding']).startsWith(`${names}:`)) problems.push(`brdfbake:padding: got ${got['brdfbake:padding']}, want "${names}: ..."`);
    delete got['brdfbake:padding'];
  }
  for (const key of new Set([...Object.keys(want), ...Object.keys(got)])) expect(`key ${key}`, got[key], want[key]);

  const level = c.levels[0].levelData;
  const view = new DataView(level.buffer, level.byteOffset, level.byteLength);
  let wrong = 0;
  for (let i = 0; i < texels && level.byteLength === texels * texelBytes; ++i) {
    for (let ch = 0; ch < stored; ++ch) {
      const at = i * texelBytes + ch * typeSize;
      const value = {
        half: () => fromHalf(view.getUint16(at, true)), float: () => view.getFloat32(at, true),
        unorm16: () => view.getUint16(at, true) / 65535, unorm8: () => view.getUint8(at) / 255,
      }[sample.precision]();
      const table = ch < sample.channels ? sample.values[i * sample.channels + ch] : 0;
      if (value !== table && wrong++ < 5) problems.push(`texel ${i} channel ${ch}: got ${value}, want ${table}`);
    }
  }
  if (wrong > 5) problems.push(`... ${wrong} values differ in all`);

  const again = write(c, { keepWriter: true });
  const first = again.findIndex((b, i) => b !== bytes[i]);
  if (again.length !== bytes.length || first >= 0) {
    problems.push(`write(read(file)) differs: ${again.length} bytes for ${bytes.length}, first difference at byte ${first < 0 ? Math.min(again.length, bytes.length) : first}`);
  }
  return problems;
}

const dir = process.argv[2];
if (!dir) {
  console.error('usage: node check_ktx2.mjs DIR');
  process.exit(2);
}
const expected = JSON.parse(readFileSync(join(dir, 'expected.json'), 'utf8'));
let failed = 0;
for (const sample of expected.samples) {
  let problems;
  try {
    problems = check(sample, new Uint8Array(readFileSync(join(dir, sample.file))), expected.version);
  } catch (e) {
    problems = [`ktx-parse failed: ${e.message}`];
  }
  console.log(`${problems.length ? 'FAIL' : 'ok  '} ${sample.file}`);
  for (const p of problems) console.log(`     ${p}`);
  failed += problems.length ? 1 : 0;
}
console.log(`${expected.samples.length - failed} of ${expected.samples.length} files read back as written by ktx-parse`);
const ue4 = expected.samples.some((s) => s.file === UE4_FILE);
if (!ue4) console.log(`FAIL no ${UE4_FILE} among the samples`);
process.exit(failed || expected.samples.length !== 41 || !ue4 ? 1 : 0);
