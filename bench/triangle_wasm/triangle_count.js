#!/usr/bin/env node
/* triangle_count.js: run Shewchuk's Triangle (the npm package triangle-wasm, a
 * WebAssembly build) on a Triangle .node or .poly file and print one JSON line
 *
 *   node triangle_count.js INPUT.{node,poly} SWITCHES
 *   -> {"input":..., "switches":..., "triangles":N, "vertices":M, ...}
 *
 * Bench-only (bench/economy.sh): triangle-wasm is installed into this directory by
 * the bench script (npm install, node_modules is git-ignored) and is never a
 * dependency of qtmesh or of its tests. Counts only: WebAssembly times are not
 * comparable with native qtmesh.
 *
 * SWITCHES are Triangle's command line switches without the dash, e.g. "zQq20" for
 * a point set (Triangle meshes its convex hull) or "pzQq20" for a .poly. Indices
 * are always passed zero-based, so "z" is added if it is missing; "Q" is added
 * too (Triangle's chatter would otherwise go to stdout). The switches actually
 * used are reported.
 *
 * Reader: '#' starts a comment anywhere on a line; blank lines are skipped;
 * numbering may start at 0 or 1 (the first vertex's number, as Triangle does);
 * attribute and boundary-marker columns are read and ignored; a .poly with 0
 * vertices takes them from the .node of the same base name (as Triangle does);
 * holes are passed to Triangle; the optional regional-attributes section is
 * parsed and passed on (Triangle uses it only with -A or -a).
 *
 * Output fields: triangles = Triangle's numberoftriangles; vertices = its
 * numberofpoints (input + Steiner; with -j duplicate or hole-eaten input
 * vertices are dropped); vertices_used = distinct vertices of the triangles.
 * On failure prints {"input":..., "switches":..., "error":"..."} and exits 1.
 *
 * Memory: the package's wasm is built with a fixed 16 MB memory (no growth).
 * We load the package's own .wasm bytes with the declared limits of its memory
 * import raised to TRIANGLE_WASM_MB megabytes (default 1000, at most ~1 GB: see
 * patchMemoryLimits; the code itself is unchanged). Counts do not depend on it;
 * only whether Triangle runs out of memory ("OOM" error) does.
 */
'use strict';

const fs = require('fs');
const path = require('path');

function fail(msg) {
  const e = new Error(msg);
  e.isInputError = true;
  throw e;
}

/* Tokenised non-empty lines, comments stripped. */
function readLines(file) {
  const text = fs.readFileSync(file, 'utf8');
  const out = [];
  for (const raw of text.split(/\r?\n/)) {
    const hash = raw.indexOf('#');
    const line = (hash >= 0 ? raw.slice(0, hash) : raw).trim();
    if (line === '') continue;
    out.push(line.split(/[\s,]+/));
  }
  return out;
}

function num(tok, what) {
  if (tok === undefined) fail(`missing ${what}`);
  const v = Number(tok);
  if (!Number.isFinite(v)) fail(`bad number '${tok}' for ${what}`);
  return v;
}

function int(tok, what) {
  const v = num(tok, what);
  if (!Number.isInteger(v)) fail(`'${tok}' is not an integer (${what})`);
  return v;
}

/* Reads a vertex block starting at lines[pos]; returns {n, xy, first, pos}. */
function readVertices(lines, pos, file) {
  if (pos >= lines.length) fail(`${file}: missing vertex header`);
  const h = lines[pos++];
  const n = int(h[0], 'number of vertices');
  const dim = h.length > 1 ? int(h[1], 'dimension') : 2;
  if (n < 0) fail(`${file}: negative vertex count`);
  if (n > 0 && dim !== 2) fail(`${file}: dimension ${dim}, expected 2`);
  const xy = new Float64Array(2 * n);
  let first = 0;
  for (let i = 0; i < n; i++) {
    if (pos >= lines.length) fail(`${file}: only ${i} of ${n} vertices`);
    const t = lines[pos++];
    const id = int(t[0], `vertex ${i} number`);
    if (i === 0) {
      first = id;
      if (first !== 0 && first !== 1) fail(`${file}: first vertex number ${first}, expected 0 or 1`);
    } else if (id !== first + i) {
      fail(`${file}: vertex number ${id}, expected ${first + i} (numbers must be consecutive)`);
    }
    xy[2 * i] = num(t[1], `vertex ${id} x`);
    xy[2 * i + 1] = num(t[2], `vertex ${id} y`);
  }
  return { n, xy, first, pos };
}

function readInput(file) {
  const lines = readLines(file);
  const ext = path.extname(file).toLowerCase();
  let v = readVertices(lines, 0, file);
  let pos = v.pos;
  const res = { xy: v.xy, segs: null, holes: null, regions: null };
  if (ext !== '.poly') return res;

  if (v.n === 0) {
    /* Triangle: a .poly with no vertices takes them from BASE.node. */
    const nodeFile = file.slice(0, file.length - ext.length) + '.node';
    const nl = readLines(nodeFile);
    v = readVertices(nl, 0, nodeFile);
    res.xy = v.xy;
  }
  if (pos >= lines.length) fail(`${file}: missing segment header`);
  const ns = int(lines[pos++][0], 'number of segments');
  const segs = new Int32Array(2 * ns);
  for (let i = 0; i < ns; i++) {
    if (pos >= lines.length) fail(`${file}: only ${i} of ${ns} segments`);
    const t = lines[pos++];
    for (let k = 0; k < 2; k++) {
      const e = int(t[1 + k], `segment ${t[0]} endpoint`) - v.first;
      if (e < 0 || e >= v.n) fail(`${file}: segment ${t[0]} endpoint ${t[1 + k]} out of range`);
      segs[2 * i + k] = e;
    }
  }
  res.segs = segs;

  if (pos < lines.length) {
    const nh = int(lines[pos++][0], 'number of holes');
    const holes = new Float64Array(2 * nh);
    for (let i = 0; i < nh; i++) {
      if (pos >= lines.length) fail(`${file}: only ${i} of ${nh} holes`);
      const t = lines[pos++];
      holes[2 * i] = num(t[1], 'hole x');
      holes[2 * i + 1] = num(t[2], 'hole y');
    }
    res.holes = holes;
  }
  if (pos < lines.length) {
    const nr = int(lines[pos++][0], 'number of regions');
    const regions = new Float64Array(4 * nr);
    for (let i = 0; i < nr; i++) {
      if (pos >= lines.length) fail(`${file}: only ${i} of ${nr} regions`);
      const t = lines[pos++];
      regions[4 * i] = num(t[1], 'region x');
      regions[4 * i + 1] = num(t[2], 'region y');
      regions[4 * i + 2] = t.length > 3 ? num(t[3], 'region attribute') : 0;
      regions[4 * i + 3] = t.length > 4 ? num(t[4], 'region max area') : -1;
    }
    res.regions = regions;
  }
  return res;
}

/* The package's module imports its memory with limits min = max = 256 pages
 * (16 MB) and cannot grow, which is too small for the larger inputs. Rewrite the
 * two LEB128 numbers of that import entry in place, with the same byte lengths
 * (so no section size changes and the code is untouched), to `want` pages,
 * capped by what those lengths can hold (2 bytes: 16383 pages, ~1 GB). Returns
 * the page count set. */
function readLeb(buf, pos) {
  let v = 0, shift = 0, b;
  const start = pos;
  do {
    b = buf[pos++];
    v += (b & 0x7f) * Math.pow(2, shift);
    shift += 7;
  } while (b & 0x80);
  return { v, len: pos - start, next: pos };
}
function writeLebPadded(buf, pos, len, v) {
  for (let i = 0; i < len; i++) {
    let b = v & 0x7f;
    v = Math.floor(v / 128);
    if (i < len - 1) b |= 0x80;
    buf[pos + i] = b;
  }
}
function patchMemoryLimits(buf, want) {
  if (buf.readUInt32LE(0) !== 0x6d736100) throw new Error('not a wasm module');
  let pos = 8;
  while (pos < buf.length) {
    const id = buf[pos++];
    const size = readLeb(buf, pos);
    pos = size.next;
    const end = pos + size.v;
    if (id === 2) {
      const count = readLeb(buf, pos);
      let p = count.next;
      for (let i = 0; i < count.v; i++) {
        for (let k = 0; k < 2; k++) { const l = readLeb(buf, p); p = l.next + l.v; }
        const kind = buf[p++];
        if (kind === 0) { p = readLeb(buf, p).next; }
        else if (kind === 1) { p++; const f = buf[p++]; p = readLeb(buf, p).next; if (f & 1) p = readLeb(buf, p).next; }
        else if (kind === 3) { p += 2; }
        else if (kind === 2) {
          const flags = buf[p++];
          const mn = readLeb(buf, p);
          const cap = Math.pow(2, 7 * mn.len) - 1;
          let pagesSet = Math.max(mn.v, Math.min(want, cap));
          if (flags & 1) {
            const mx = readLeb(buf, mn.next);
            pagesSet = Math.max(mn.v, Math.min(want, cap, Math.pow(2, 7 * mx.len) - 1));
            writeLebPadded(buf, mx.next - mx.len, mx.len, pagesSet);
          }
          writeLebPadded(buf, p, mn.len, pagesSet);
          return pagesSet;
        } else throw new Error(`unknown import kind ${kind}`);
      }
      throw new Error('no memory import in the module');
    }
    pos = end;
  }
  throw new Error('no import section in the module');
}

/* struct triangulateio in wasm32: 23 four-byte fields (see triangle.h). */
const F = {
  pointlist: 0, pointattributelist: 1, pointmarkerlist: 2, numberofpoints: 3,
  numberofpointattributes: 4, trianglelist: 5, triangleattributelist: 6,
  trianglearealist: 7, neighborlist: 8, numberoftriangles: 9, numberofcorners: 10,
  numberoftriangleattributes: 11, segmentlist: 12, segmentmarkerlist: 13,
  numberofsegments: 14, holelist: 15, numberofholes: 16, regionlist: 17,
  numberofregions: 18, edgelist: 19, edgemarkerlist: 20, normlist: 21, numberofedges: 22,
};
const NFIELDS = 23;

async function main() {
  const argv = process.argv.slice(2);
  if (argv.length !== 2 || argv[0] === '-h' || argv[0] === '--help') {
    process.stderr.write('usage: node triangle_count.js INPUT.{node,poly} SWITCHES  (e.g. pzQq20)\n');
    process.exit(2);
  }
  const file = argv[0];
  let sw = argv[1].replace(/^-/, '');
  if (!sw.includes('z')) sw += 'z';
  if (!sw.includes('Q')) sw += 'Q';
  const report = { input: file, switches: sw };

  let data;
  try {
    data = readInput(file);
  } catch (e) {
    report.error = `read: ${e.message}`;
    process.stdout.write(JSON.stringify(report) + '\n');
    process.exit(1);
  }

  const modDir = path.join(__dirname, 'node_modules', 'triangle-wasm');
  let createModule;
  try {
    createModule = require(path.join(modDir, 'triangle.out.js'));
  } catch (e) {
    report.error = `triangle-wasm not installed in ${modDir} (run npm install in bench/triangle_wasm): ${e.message}`;
    process.stdout.write(JSON.stringify(report) + '\n');
    process.exit(1);
  }
  let wasmBytes, pages;
  try {
    wasmBytes = fs.readFileSync(path.join(modDir, 'triangle.out.wasm'));
    const want = Math.floor((Number(process.env.TRIANGLE_WASM_MB || 1000) * 1024 * 1024) / 65536);
    pages = patchMemoryLimits(wasmBytes, want);
  } catch (e) {
    report.error = `wasm: ${e.message}`;
    process.stdout.write(JSON.stringify(report) + '\n');
    process.exit(1);
  }
  report.wasm_memory_mb = (pages * 65536) / (1024 * 1024);
  const tri_out = [];
  const M = await createModule({
    INITIAL_MEMORY: pages * 65536,
    locateFile: (f) => path.join(modDir, f),
    /* Given the bytes, the loader skips fetch() (which in node >= 18 fails on
     * a file path). */
    wasmBinary: wasmBytes,
    print: (s) => tri_out.push(s),
    printErr: (s) => tri_out.push(s),
    /* Triangle's triexit() -> exit() -> quit: throw instead of ending node. */
    quit: (status, toThrow) => { throw toThrow; },
    onAbort: () => {},
  });

  const toHeapF64 = (arr) => {
    if (!arr || arr.length === 0) return 0;
    const p = M._malloc(arr.length * 8);
    if (!p) fail('wasm malloc failed for input');
    M.HEAPF64.set(arr, p >> 3);
    return p;
  };
  const toHeapI32 = (arr) => {
    if (!arr || arr.length === 0) return 0;
    const p = M._malloc(arr.length * 4);
    if (!p) fail('wasm malloc failed for input');
    M.HEAP32.set(arr, p >> 2);
    return p;
  };
  const newIO = () => {
    const p = M._malloc(NFIELDS * 4);
    M.HEAP32.fill(0, p >> 2, (p >> 2) + NFIELDS);
    return p;
  };
  const get = (io, f) => M.HEAP32[(io >> 2) + F[f]];
  const set = (io, f, v) => { M.HEAP32[(io >> 2) + F[f]] = v; };

  const inp = newIO();
  const out = newIO();
  set(inp, 'pointlist', toHeapF64(data.xy));
  set(inp, 'numberofpoints', data.xy.length / 2);
  if (data.segs) {
    set(inp, 'segmentlist', toHeapI32(data.segs));
    set(inp, 'numberofsegments', data.segs.length / 2);
  }
  if (data.holes) {
    set(inp, 'holelist', toHeapF64(data.holes));
    set(inp, 'numberofholes', data.holes.length / 2);
  }
  if (data.regions) {
    set(inp, 'regionlist', toHeapF64(data.regions));
    set(inp, 'numberofregions', data.regions.length / 4);
  }
  const swLen = M.lengthBytesUTF8(sw) + 1;
  const swPtr = M._malloc(swLen);
  M.stringToUTF8(sw, swPtr, swLen);

  try {
    M._triangulate(swPtr, inp, out, 0);
  } catch (e) {
    const msg = tri_out.filter((s) => s.trim() !== '').join(' | ');
    if (/OOM/.test(String(e)) || /OOM/.test(msg)) {
      report.error = `out of memory (the ${report.wasm_memory_mb} MB wasm heap is full)`;
      process.stdout.write(JSON.stringify(report) + '\n');
      process.exit(1);
    }
    report.error = `triangle failed (${e && e.status !== undefined ? 'exit ' + e.status : String(e)})` +
      (msg ? `: ${msg}` : '');
    process.stdout.write(JSON.stringify(report) + '\n');
    process.exit(1);
  }

  const nt = get(out, 'numberoftriangles');
  const nc = get(out, 'numberofcorners');
  const tl = get(out, 'trianglelist') >> 2;
  const np = get(out, 'numberofpoints');
  const used = new Uint8Array(np);
  let nused = 0;
  for (let i = 0; i < nt * nc; i++) {
    const k = M.HEAP32[tl + i];
    if (k >= 0 && k < np && !used[k]) { used[k] = 1; nused++; }
  }
  report.triangles = nt;
  report.vertices = np;
  report.vertices_used = nused;
  report.input_points = data.xy.length / 2;
  report.input_segments = data.segs ? data.segs.length / 2 : 0;
  report.holes = data.holes ? data.holes.length / 2 : 0;
  if (tri_out.length) report.triangle_messages = tri_out.slice(0, 20).join(' | ');
  process.stdout.write(JSON.stringify(report) + '\n');
}

main().catch((e) => {
  process.stdout.write(JSON.stringify({ input: process.argv[2], switches: process.argv[3],
    error: String(e && e.message ? e.message : e) }) + '\n');
  process.exit(1);
});
