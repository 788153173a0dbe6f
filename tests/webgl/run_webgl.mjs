// SPDX-License-Identifier: MIT
// The real client: a WebGL2 page in headless Chromium (SwiftShader) uploads each baked KTX2 as
// the file says (internal format from its vkFormat, read here with ktx-parse, an independent
// reader; LINEAR, CLAMP_TO_EDGE, no mips) and evaluates the table's generated GLSL lookup
// (NAME.glsl, `T NAME_lookup(sampler, args...)`) at every test point of points.json, rendering
// into an RGBA32F framebuffer read back with readPixels. Each result must lie within the table's
// stated lookup error of the truth there (lookup_error where the GPU interpolates and NoV >= 0.02,
// lookup_error_everywhere elsewhere; relative above 1) plus the GPU's own rounding (gpuRounding).
// Prints per table: points, worst error (and where), stated error; exit 1 if any point fails.
// Usage: node run_webgl.mjs DIR
import { read } from 'ktx-parse';
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

// vkFormat (KTX 2.0 §3.2, Vulkan's VkFormat) -> WebGL2 upload: internal format, format, type, bytes
// per component, and the extension it needs (EXT_texture_norm16 for 16-bit unorm).
const GL = { R16F: 0x822d, RG16F: 0x822f, RGBA16F: 0x881a, R32F: 0x822e, RG32F: 0x8230, RGBA32F: 0x8814,
  R8: 0x8229, RG8: 0x822b, RGBA8: 0x8058, R16_EXT: 0x822a, RG16_EXT: 0x822c, RGBA16_EXT: 0x805b,
  RED: 0x1903, RG: 0x8227, RGBA: 0x1908, HALF_FLOAT: 0x140b, FLOAT: 0x1406, UNSIGNED_BYTE: 0x1401, UNSIGNED_SHORT: 0x1403 };
const UPLOAD = {
  76: ['R16F', 'RED', 'HALF_FLOAT', 2], 83: ['RG16F', 'RG', 'HALF_FLOAT', 2], 97: ['RGBA16F', 'RGBA', 'HALF_FLOAT', 2],
  100: ['R32F', 'RED', 'FLOAT', 4], 103: ['RG32F', 'RG', 'FLOAT', 4], 109: ['RGBA32F', 'RGBA', 'FLOAT', 4],
  9: ['R8', 'RED', 'UNSIGNED_BYTE', 1], 16: ['RG8', 'RG', 'UNSIGNED_BYTE', 1], 37: ['RGBA8', 'RGBA', 'UNSIGNED_BYTE', 1],
  70: ['R16_EXT', 'RED', 'UNSIGNED_SHORT', 2, 'EXT_texture_norm16'], 77: ['RG16_EXT', 'RG', 'UNSIGNED_SHORT', 2, 'EXT_texture_norm16'],
  91: ['RGBA16_EXT', 'RGBA', 'UNSIGNED_SHORT', 2, 'EXT_texture_norm16'],
};

// The GPU's own rounding, beyond the stored values' (which the stated error includes): the
// arguments and the texel position in binary32 (x N carries N 2^-24 of a texel; the shader's
// mapping, e.g. sqrt or the f0-sqrt of the IOR, a few ulps more), the blend in binary32. Filtering
// hardware may also quantise the blend weights (8 bits on many GPUs: 1/512 of a texel step);
// SwiftShader blends in float. Bound: 1e-5, absolute up to 1 and relative above, as the error.
const gpuRounding = 1e-5;

/// The KTX2 file as the page uploads it: dimensions (height 0 of a 1-D file -> 1) and the bytes.
function texture(file) {
  const ktx = read(readFileSync(file));
  const upload = UPLOAD[ktx.vkFormat];
  if (!upload) throw new Error(`${file}: vkFormat ${ktx.vkFormat} has no WebGL2 upload here`);
  const [internal, format, type, bytes, extension] = upload;
  const data = ktx.levels[0].levelData;
  return { name: file, internal: GL[internal], format: GL[format], type: GL[type], bytes, extension: extension ?? '',
    width: ktx.pixelWidth, height: Math.max(ktx.pixelHeight, 1), depth: Math.max(ktx.pixelDepth, 1),
    data: Buffer.from(data.buffer, data.byteOffset, data.byteLength).toString('base64') };
}

/// The GLSL of table t's lookup, as brdfbake generated it (NAME.glsl), or null.
function lookupSource(t) {
  if (t.glsl && existsSync(t.glsl)) return { source: readFileSync(t.glsl, 'utf8'), from: 'generated' };
  return null;
}

/// Runs the page in headless Chromium and returns what it wrote into <pre id="out">.
function runPage(pageFile) {
  const dom = execFileSync('/usr/bin/chromium', ['--headless=new', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--ignore-gpu-blocklist', '--no-sandbox', '--no-first-run', '--disable-extensions', '--allow-file-access-from-files',
    '--virtual-time-budget=120000', '--dump-dom', `file://${pageFile}`], { maxBuffer: 1 << 30, encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] });
  const m = dom.match(/<pre id="out">([\s\S]*?)<\/pre>/);
  if (!m) throw new Error('the page wrote no results: ' + dom.slice(0, 400));
  return JSON.parse(m[1].replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&amp;/g, '&'));
}

/// The worst point of one table and the points beyond their allowed error.
function compare(t, values) {
  let worst = { excess: -Infinity }, worstHeld = 0;
  const failures = [];
  t.points.forEach((p, i) => {
    const stated = p.held ? t.lookup_error : t.lookup_error_everywhere;
    for (let c = 0; c < t.channels; ++c) {
      const got = values[4 * i + c], want = p.truth[c];
      const error = Math.abs(got - want) / Math.max(1, Math.abs(want));
      const allowed = stated + gpuRounding;
      const excess = Number.isFinite(error) ? error - allowed : Infinity;
      const where = { point: i, channel: c, args: p.args, held: p.held, got, want, error, allowed, excess };
      if (excess > worst.excess) worst = where;
      if (p.held) worstHeld = Math.max(worstHeld, error);
      if (!(excess <= 0)) failures.push(where);
    }
  });
  return { worst, worstHeld, failures };
}

function main() {
  const [dir] = process.argv.slice(2);
  const tables = JSON.parse(readFileSync(join(dir, 'points.json'), 'utf8'));
  const jobs = [];
  const skipped = [];
  for (const t of tables) {
    const lookup = lookupSource(t);
    if (!lookup) { skipped.push(`${t.recipe}/${t.name}`); continue; }
    jobs.push({ ...t, lookup, texture: texture(t.ktx2) });
  }
  const page = readFileSync(new URL('./page.html', import.meta.url), 'utf8')
    .replace('/*JOBS*/null', JSON.stringify(jobs.map(j => ({ name: j.name, function: j.function, arguments: j.arguments,
      dimensions: j.dimensions, source: j.lookup.source, texture: j.texture, args: j.points.map(p => p.args) }))));
  const pageFile = join(dir, 'webgl_test.html');
  writeFileSync(pageFile, page);
  const results = runPage(pageFile);
  if (results.error) throw new Error(`WebGL2: ${results.error}`);
  console.log(`WebGL2: ${results.renderer}; extensions ${results.extensions.join(', ')}`);
  for (const note of results.notes) console.log(`note: ${note}`);
  let failed = 0;
  jobs.forEach((t, k) => {
    const r = results.tables[k];
    const label = `${t.recipe}/${t.name} (${t.lookup.from} ${t.function}, ${t.storage})`;
    if (r.error) { console.log(`FAIL ${label}: ${r.error}`); ++failed; return; }
    const { worst: w, worstHeld, failures } = compare(t, r.values);
    const at = t.arguments.map((a, i) => `${a} ${w.args[i].toPrecision(4)}`).join(', ');
    console.log(`${failures.length ? 'FAIL' : 'ok  '} ${label}, ${t.size.join('x')}: ${t.points.length} points; ` +
      `worst error ${worstHeld.toExponential(2)} where held <= stated lookup_error ${t.lookup_error.toExponential(2)}; ` +
      `closest to its bound: ${w.error.toExponential(2)} <= ${w.allowed.toExponential(2)} (channel ${w.channel} at ${at}, ` +
      `${w.held ? 'held' : 'edge/grazing: lookup_error_everywhere'}; got ${w.got.toPrecision(7)}, truth ${w.want.toPrecision(7)})`);
    for (const f of failures.slice(0, 5)) {
      console.log(`     beyond: channel ${f.channel} args ${f.args.map(a => a.toPrecision(6)).join(', ')}: got ${f.got}, truth ${f.want}, ` +
        `error ${f.error.toExponential(3)} > allowed ${f.allowed.toExponential(3)}`);
    }
    if (failures.length) ++failed;
  });
  for (const s of skipped) console.log(`FAIL ${s}: no generated lookup (NAME.glsl)`);
  if (!jobs.length) console.log('FAIL: no table had a lookup to test');
  if (failed || skipped.length || !jobs.length) {
    console.log(`FAIL: ${failed + skipped.length} of ${tables.length} tables`);
    process.exit(1);
  }
  console.log(`all ${jobs.length} tables within their stated lookup error`);
}

main();
