// The measured part of glmx/bvh's wasm rows (bench/bvh-wasm.mjs bundles it with esbuild for Node
// or for a page in Chromium; bench/bvh.mjs can import it). No Node imports.
//
// Per mesh (the 100k-triangle TorusKnotGeometry(1, 0.3, 1000, 50), a 1M-triangle torus knot and
// a 1M-triangle scanned-looking height field from test/harness/meshes.ts), against three-mesh-bvh
// 0.9.17 (`new MeshBVH(geometry, { indirect: true })`, its mode that leaves the index alone) in
// the same run:
// - nearest hit, one ray per call: `raycastFirst(ray, DoubleSide)` / bvh.raycast on ordinary
//   arrays (js) / bvh.raycast on arrays from bvh.placeMesh (wasm);
// - nearest hit, 10k rays in one call: a loop of raycastFirst / bvh.raycastMany (js, wasm);
// - any hit within the distance to the target (shadow rays): raycastFirst with `far` /
//   bvh.raycastAny (js, wasm);
// - closest point: `closestPointToPoint` / bvh.closestPoint (js, wasm), points uniform in the
//   mesh's box grown by half its size;
// - refit after the vertices moved (skinning's output written into the positions): three's
//   `refit()` / bvh.refit (js, once the module has it) / the wasm refit on the resident mesh;
// - "leafTriangles": the wasm path on a mesh placed with that option (each triangle's vertices
//   kept in the tree's leaf order);
// - the floors: a wasm call whose ray misses the root box (the call, the copy of one ray, the
//   ray's set-up), and the wasm kernel alone on 10k rays (no copy out).
// Then instances: 1M boxes, bvh.cullBoxes (js, and wasm on boxes from bvh.placeBoxes) against
// batch.cullBoxes, about 2% and 99% visible; × = batch.cullBoxes' time / this row's.
// Rays from a sphere around the mesh (twice its bounding radius) at random points of random
// triangles, normalized, seeded; every result summed into a sink; the variants in rotating order,
// each figure the median over the rounds; × = three-mesh-bvh's time / this row's.
import { BufferAttribute, BufferGeometry, DoubleSide, Ray, Vector3 } from "three";
import { MeshBVH } from "three-mesh-bvh";
import * as batch from "../src/batch.ts";
import { castResident, refitResident, residentOf } from "../src/bvh/wasm.ts";
import * as bvh from "../src/bvh.ts";
import * as mat4 from "../src/mat4.ts";
import { scanned, torusKnot } from "../test/harness/meshes.ts";
import { seeded } from "../test/harness/seeded.ts";

/** Runs each variant for at least `minMs` per round in rotating order; the median ms per call. */
function timeRounds(variants, rounds, minMs, now) {
  const names = Object.keys(variants);
  const samples = Object.fromEntries(names.map((n) => [n, []]));
  let sink = 0;
  for (const n of names) for (let i = 0; i < 2; i++) sink += variants[n]();
  for (let r = 0; r < rounds; r++) {
    for (let j = 0; j < names.length; j++) {
      const n = names[(r + j) % names.length];
      let calls = 0;
      const t0 = now();
      let t1 = t0;
      while (t1 - t0 < minMs) {
        sink += variants[n]();
        calls++;
        t1 = now();
      }
      samples[n].push((t1 - t0) / calls);
    }
  }
  const med = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
  return { ms: Object.fromEntries(names.map((n) => [n, med(samples[n])])), sink };
}

/** Rays at the mesh: origins on a sphere of twice its bounding radius, aimed at random points of random triangles. */
function makeRays(positions, indices, count, seed) {
  const rnd = seeded(seed);
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3], positions[i]);
    hi[i % 3] = Math.max(hi[i % 3], positions[i]);
  }
  const c = [0, 1, 2].map((k) => (lo[k] + hi[k]) / 2);
  const radius = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  const origins = new Float64Array(3 * count);
  const directions = new Float64Array(3 * count);
  const distances = new Float64Array(count);
  const nt = indices.length / 3;
  for (let r = 0; r < count; r++) {
    const z = 2 * rnd() - 1;
    const a = 2 * Math.PI * rnd();
    const s = Math.sqrt(1 - z * z);
    const o = [c[0] + radius * s * Math.cos(a), c[1] + radius * s * Math.sin(a), c[2] + radius * z];
    const t = Math.floor(rnd() * nt);
    let u = rnd();
    let v = rnd();
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const p = (i, k) => positions[3 * indices[3 * t + i] + k];
    const target = [0, 1, 2].map((k) => p(0, k) + u * (p(1, k) - p(0, k)) + v * (p(2, k) - p(0, k)));
    const d = [target[0] - o[0], target[1] - o[1], target[2] - o[2]];
    const len = Math.hypot(d[0], d[1], d[2]);
    origins.set(o, 3 * r);
    directions.set([d[0] / len, d[1] / len, d[2] / len], 3 * r);
    distances[r] = len;
  }
  return { origins, directions, distances };
}

/** Query points for closestPoint: uniform in the mesh's bounding box grown by half its size on each side. */
function closestQueries(positions, count, seed) {
  const rnd = seeded(seed);
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3], positions[i]);
    hi[i % 3] = Math.max(hi[i % 3], positions[i]);
  }
  const out = new Float64Array(3 * count);
  for (let i = 0; i < 3 * count; i++) {
    const k = i % 3;
    const size = hi[k] - lo[k];
    out[i] = lo[k] - size / 2 + 2 * size * rnd();
  }
  return out;
}

function makeMeshes(quick) {
  const knot = (tubular, radial) => {
    const m = torusKnot(tubular, radial);
    return { name: `TorusKnot(1, 0.3, ${tubular}, ${radial})`, positions: m.positions, indices: m.indices };
  };
  const field = (columns, rows) => {
    const m = scanned(columns, rows);
    return { name: `scanned ${columns}×${rows}`, positions: m.positions, indices: m.indices };
  };
  return quick ? [knot(1000, 50)] : [knot(1000, 50), knot(5000, 100), field(708, 708)];
}

/**
 * Runs the rows; `now` is the clock (ms), `log` prints a line. Returns the rows: per mesh,
 * `{ mesh, triangles, rows: [{ what, three, js, wasm, copied }] }` in ms per call (per ray for rays).
 */
export function runBvhWasm({ quick = false, now = () => performance.now(), log = console.log } = {}) {
  const rounds = quick ? 3 : 7;
  const minMs = quick ? 40 : 120;
  const out = [];
  let sink = 0;
  for (const mesh of makeMeshes(quick)) {
    const { positions, indices } = mesh;
    const nt = indices.length / 3;
    const geometry = new BufferGeometry();
    geometry.setAttribute("position", new BufferAttribute(positions.slice(), 3));
    geometry.setIndex(new BufferAttribute(indices.slice(), 1));
    const three = new MeshBVH(geometry, { indirect: true });
    const tree = bvh.buildMesh(positions, indices);
    const placed = bvh.placeMesh(tree, positions, indices);
    const copied = bvh.placeMesh(tree, positions, indices, { leafTriangles: true });
    const resident = residentOf(placed.tree, placed.positions, placed.indices);
    const copiedResident = residentOf(copied.tree, copied.positions, copied.indices);
    const N = 10_000;
    const { origins, directions, distances } = makeRays(positions, indices, N, nt);
    const threeRays = Array.from(
      { length: N },
      (_, i) =>
        new Ray(
          new Vector3(origins[3 * i], origins[3 * i + 1], origins[3 * i + 2]),
          new Vector3(directions[3 * i], directions[3 * i + 1], directions[3 * i + 2]),
        ),
    );
    const hit = new Float64Array(4);
    const outHits = new Float64Array(4 * N);
    const outTriangles = new Int32Array(N);
    const POOL = 4096;
    const o3 = new Float64Array(3);
    const d3 = new Float64Array(3);
    const ray = (i) => {
      o3[0] = origins[3 * i];
      o3[1] = origins[3 * i + 1];
      o3[2] = origins[3 * i + 2];
      d3[0] = directions[3 * i];
      d3[1] = directions[3 * i + 1];
      d3[2] = directions[3 * i + 2];
    };
    // one ray per call: a pool of rays, a block of them per sample
    const BLOCK = 256;
    let next = 0;
    const rows = [];
    const one = timeRounds(
      {
        three: () => {
          let s = 0;
          for (let b = 0; b < BLOCK; b++, next = (next + 1) % POOL)
            s += three.raycastFirst(threeRays[next], DoubleSide)?.faceIndex ?? -1;
          return s;
        },
        js: () => {
          let s = 0;
          for (let b = 0; b < BLOCK; b++, next = (next + 1) % POOL) {
            ray(next);
            s += bvh.raycast(hit, o3, d3, tree, positions, indices);
          }
          return s;
        },
        wasm: () => {
          let s = 0;
          for (let b = 0; b < BLOCK; b++, next = (next + 1) % POOL) {
            ray(next);
            s += bvh.raycast(hit, o3, d3, placed.tree, placed.positions, placed.indices);
          }
          return s;
        },
        copied: () => {
          let s = 0;
          for (let b = 0; b < BLOCK; b++, next = (next + 1) % POOL) {
            ray(next);
            s += bvh.raycast(hit, o3, d3, copied.tree, copied.positions, copied.indices);
          }
          return s;
        },
      },
      rounds,
      minMs,
      now,
    );
    sink += one.sink;
    rows.push({ what: "nearest hit, one ray per call (per ray)", ...perRay(one.ms, BLOCK) });
    const many = timeRounds(
      {
        three: () => {
          let s = 0;
          for (let i = 0; i < N; i++) s += three.raycastFirst(threeRays[i], DoubleSide)?.faceIndex ?? -1;
          return s;
        },
        js: () => bvh.raycastMany(outHits, outTriangles, origins, directions, tree, positions, indices),
        wasm: () =>
          bvh.raycastMany(outHits, outTriangles, origins, directions, placed.tree, placed.positions, placed.indices),
        copied: () =>
          bvh.raycastMany(outHits, outTriangles, origins, directions, copied.tree, copied.positions, copied.indices),
      },
      rounds,
      minMs,
      now,
    );
    sink += many.sink;
    rows.push({ what: "nearest hit, 10k rays in one call (per ray)", ...perRay(many.ms, N) });
    const any = timeRounds(
      {
        three: () => {
          let s = 0;
          for (let b = 0; b < BLOCK; b++, next = (next + 1) % POOL)
            s += three.raycastFirst(threeRays[next], DoubleSide, 0, distances[next]) ? 1 : 0;
          return s;
        },
        js: () => {
          let s = 0;
          for (let b = 0; b < BLOCK; b++, next = (next + 1) % POOL) {
            ray(next);
            s += bvh.raycastAny(o3, d3, tree, positions, indices, distances[next]) ? 1 : 0;
          }
          return s;
        },
        wasm: () => {
          let s = 0;
          for (let b = 0; b < BLOCK; b++, next = (next + 1) % POOL) {
            ray(next);
            s += bvh.raycastAny(o3, d3, placed.tree, placed.positions, placed.indices, distances[next]) ? 1 : 0;
          }
          return s;
        },
        copied: () => {
          let s = 0;
          for (let b = 0; b < BLOCK; b++, next = (next + 1) % POOL) {
            ray(next);
            s += bvh.raycastAny(o3, d3, copied.tree, copied.positions, copied.indices, distances[next]) ? 1 : 0;
          }
          return s;
        },
      },
      rounds,
      minMs,
      now,
    );
    sink += any.sink;
    rows.push({ what: "any hit within the target's distance, one ray per call (per ray)", ...perRay(any.ms, BLOCK) });
    // closest point: points in the mesh's box grown by half its size
    const queries = closestQueries(positions, POOL, nt + 1);
    const threePoints = Array.from(
      { length: POOL },
      (_, i) => new Vector3(queries[3 * i], queries[3 * i + 1], queries[3 * i + 2]),
    );
    const target = {};
    const q3 = new Float64Array(3);
    const point = (i) => {
      q3[0] = queries[3 * i];
      q3[1] = queries[3 * i + 1];
      q3[2] = queries[3 * i + 2];
    };
    const CLOSEST_BLOCK = 64;
    const closest = timeRounds(
      {
        three: () => {
          let s = 0;
          for (let b = 0; b < CLOSEST_BLOCK; b++, next = (next + 1) % POOL)
            s += three.closestPointToPoint(threePoints[next], target)?.faceIndex ?? -1;
          return s;
        },
        js: () => {
          let s = 0;
          for (let b = 0; b < CLOSEST_BLOCK; b++, next = (next + 1) % POOL) {
            point(next);
            s += bvh.closestPoint(hit, q3, tree, positions, indices);
          }
          return s;
        },
        wasm: () => {
          let s = 0;
          for (let b = 0; b < CLOSEST_BLOCK; b++, next = (next + 1) % POOL) {
            point(next);
            s += bvh.closestPoint(hit, q3, placed.tree, placed.positions, placed.indices);
          }
          return s;
        },
        copied: () => {
          let s = 0;
          for (let b = 0; b < CLOSEST_BLOCK; b++, next = (next + 1) % POOL) {
            point(next);
            s += bvh.closestPoint(hit, q3, copied.tree, copied.positions, copied.indices);
          }
          return s;
        },
      },
      rounds,
      minMs,
      now,
    );
    sink += closest.sink;
    rows.push({
      what: "closest point, a point in the box grown by half (per query)",
      ...perRay(closest.ms, CLOSEST_BLOCK),
    });
    // refit: the vertices moved by a wave (skinning's output), the same positions for everyone
    const moved = positions.map((x, i) => (i % 3 === 1 ? x + 0.05 * Math.sin(7 * positions[i - 1]) : x));
    const threePositions = geometry.getAttribute("position");
    let phase = 0;
    /** The moved positions and the original ones in turn, so that every refit has work. */
    const flip = () => {
      phase ^= 1;
      return phase ? moved : positions;
    };
    const refitVariants = {
      three: () => {
        threePositions.array.set(flip());
        three.refit();
        return three._roots.length;
      },
      wasm: () => {
        placed.positions.set(flip());
        refitResident(resident);
        return placed.tree.nodes[0];
      },
      copied: () => {
        copied.positions.set(flip());
        refitResident(copiedResident);
        return copied.tree.nodes[0];
      },
    };
    // bvh.refit (js), once the module has it
    const jsRefit = Reflect.get(bvh, "refit");
    if (typeof jsRefit === "function") {
      const jsTree = bvh.buildMesh(positions, indices);
      const jsPositions = positions.slice();
      refitVariants.js = () => {
        jsPositions.set(flip());
        jsRefit(jsTree, jsPositions, indices);
        return jsTree.nodes[0];
      };
    }
    const copyOnly = timeRounds(
      {
        copy: () => {
          placed.positions.set(flip());
          return placed.positions[0];
        },
      },
      rounds,
      minMs,
      now,
    );
    const refit = timeRounds(refitVariants, rounds, minMs, now);
    sink += refit.sink + copyOnly.sink;
    rows.push({
      what: "refit after the vertices moved (per call; the copy of the positions, the same for all, subtracted)",
      three: refit.ms.three - copyOnly.ms.copy,
      js: refit.ms.js === undefined ? undefined : refit.ms.js - copyOnly.ms.copy,
      wasm: refit.ms.wasm - copyOnly.ms.copy,
      copied: refit.ms.copied - copyOnly.ms.copy,
    });
    // floors
    const away = new Float64Array([1e3, 1e3, 1e3]);
    const awayDir = new Float64Array([1, 0, 0]);
    const floors = timeRounds(
      {
        setup: () => {
          let s = 0;
          for (let b = 0; b < BLOCK; b++)
            s += bvh.raycast(hit, away, awayDir, placed.tree, placed.positions, placed.indices);
          return s;
        },
        kernel: () => {
          for (let i = 0; i < N; i += 256)
            castResident(resident, origins, directions, i, Math.min(256, N - i), Infinity, 0);
          return resident.hits[0];
        },
      },
      rounds,
      minMs,
      now,
    );
    sink += floors.sink;
    rows.push({ what: "floor: a wasm call whose ray misses the root box (per ray)", wasm: floors.ms.setup / BLOCK });
    rows.push({
      what: "floor: the wasm kernel alone on 10k rays, nothing copied out (per ray)",
      wasm: floors.ms.kernel / N,
    });
    out.push({ mesh: mesh.name, triangles: nt, rows });
    printMesh(log, mesh.name, nt, rows);
  }
  const boxes = runBoxes(quick ? 200_000 : 1_000_000, rounds, minMs, now, log);
  return { meshes: out, boxes, rounds, sink: sink + boxes.sink };
}

function perRay(ms, n) {
  return Object.fromEntries(Object.entries(ms).map(([k, v]) => [k, v / n]));
}

const us = (ms) => (ms === undefined ? "—" : `${(ms * 1000).toFixed(3)} µs`);
const times = (a, b) => (a === undefined || b === undefined ? "" : ` (${(a / b).toFixed(2)}×)`);

function printMesh(log, name, nt, rows) {
  log(`\n${name}: ${nt} triangles`);
  log("| what | three-mesh-bvh | glmx js | glmx wasm | glmx wasm, leafTriangles |");
  log("|---|--:|--:|--:|--:|");
  for (const r of rows)
    log(
      `| ${r.what} | ${us(r.three)} | ${us(r.js)}${times(r.three, r.js)} | ${us(r.wasm)}${times(r.three, r.wasm)} | ${us(r.copied)}${times(r.three, r.copied)} |`,
    );
}

/**
 * Instances: `n` boxes uniform in a 1000-unit cube (half-extents 0.5–1.5), culled against a
 * narrow frustum (about 2% visible) and a wide one (about 99%): batch.cullBoxes (its default
 * backend, wasm where available, copying the boxes in) against bvh.cullBoxes on the js path and on
 * boxes from bvh.placeBoxes (wasm), the variants in rotating order (so each finds the others'
 * data in the caches).
 */
function runBoxes(n, rounds, minMs, now, log) {
  const rnd = seeded(1);
  const boxes = new Float32Array(6 * n);
  for (let i = 0; i < n; i++) {
    for (let a = 0; a < 3; a++) boxes[6 * i + a] = rnd() * 1000 - 500;
    for (let a = 3; a < 6; a++) boxes[6 * i + a] = 0.5 + rnd();
  }
  const tree = bvh.buildBoxes(boxes);
  const placed = bvh.placeBoxes(tree, boxes);
  const out = new Uint8Array(n);
  const planesFor = (fov, far) => {
    const proj = mat4.perspectiveNO(new Float32Array(16), fov, 1, 1, far);
    const view = mat4.lookAt(new Float32Array(16), [0, 0, 600], [0, 0, 0], [0, 1, 0]);
    return mat4.getFrustumPlanesNO(new Float32Array(24), mat4.multiply(new Float32Array(16), proj, view));
  };
  const rows = [];
  let sink = 0;
  log(`\n${n} boxes (instances)`);
  log("| view | visible | batch.cullBoxes | bvh.cullBoxes js | bvh.cullBoxes wasm (placeBoxes) |");
  log("|---|--:|--:|--:|--:|");
  for (const [what, planes] of [
    ["narrow", planesFor(0.25, 1200)],
    ["wide", planesFor(2.6, 3000)],
  ]) {
    const r = timeRounds(
      {
        batch: () => batch.cullBoxes(out, boxes, planes),
        js: () => bvh.cullBoxes(out, tree, boxes, planes),
        wasm: () => bvh.cullBoxes(out, placed.tree, placed.boxes, planes),
      },
      rounds,
      minMs,
      now,
    );
    sink += r.sink;
    const visible = batch.cullBoxes(out, boxes, planes);
    rows.push({ what, visible, ...r.ms });
    const ms = (x) => `${x.toFixed(3)} ms`;
    log(
      `| ${what} | ${((100 * visible) / n).toFixed(1)}% | ${ms(r.ms.batch)} | ${ms(r.ms.js)} (${(r.ms.batch / r.ms.js).toFixed(2)}×) | ${ms(r.ms.wasm)} (${(r.ms.batch / r.ms.wasm).toFixed(2)}×) |`,
    );
  }
  return { rows, sink };
}
