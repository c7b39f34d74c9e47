// glmx/bvh against three-mesh-bvh 0.9.17, the measured module of bench/bvh.mjs: no Node imports,
// so the same bundle runs in Node and in a page (the shared bench harness's `run(options)` shape:
// options and result are JSON). On each mesh (a 100k-triangle TorusKnot(1, 0.3, 1000, 50), a
// scanned-looking height field of 109k uneven and long thin triangles, a 1M-triangle
// TorusKnot(1, 0.3, 5000, 100)): the build with default options, the SAH cost of both trees by
// one formula, memory per triangle, one nearest-hit ray per call, 10k rays in one call, refit
// after skinning, closest point; then 1M instance boxes culled (2% and all visible) and picked.
// Seeded inputs, results summed into a sink, the variants in rotating order, each figure the
// median over the rounds.
import { BufferGeometry, DoubleSide, Float32BufferAttribute, Ray, TorusKnotGeometry, Vector3 } from "three";
import { MeshBVH, SAH } from "three-mesh-bvh";
import * as batch from "../src/batch.ts";
import { binarySahCost } from "../src/bvh/build.ts";
import { triangleBounds } from "../src/bvh/mesh.ts";
import * as bvh from "../src/bvh.ts";
import * as geometry from "../src/geometry.ts";
import * as mat4 from "../src/mat4.ts";
import { scanned } from "../test/harness/meshes.ts";

/** three-mesh-bvh's SAH constants (src/core/Constants.js), for both trees' costs. */
const TRAVERSAL_COST = 1;
const TRIANGLE_COST = 1.25;

let seed = 2525;
const random = () => {
  seed = (Math.imul(seed, 1103515245) + 12345) >>> 0;
  return seed / 4294967296;
};

/**
 * Times each variant in rotating order: a sample is one call when the call is long, else as many
 * as fill minMs; `prepare[name]` runs untimed before each call. Returns the medians (ms a call).
 */
function timeRounds(variants, { rounds, minMs, prepare = {} }) {
  const names = Object.keys(variants);
  const samples = Object.fromEntries(names.map((n) => [n, []]));
  let sink = 0;
  for (const n of names) {
    prepare[n]?.();
    sink += variants[n]();
  }
  for (let r = 0; r < rounds; r++) {
    for (let j = 0; j < names.length; j++) {
      const n = names[(r + j) % names.length];
      let calls = 0;
      let spent = 0;
      while (spent < minMs || calls === 0) {
        prepare[n]?.();
        const t0 = performance.now();
        sink += variants[n]();
        spent += performance.now() - t0;
        calls++;
      }
      samples[n].push(spent / calls);
    }
  }
  const med = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
  return { ms: Object.fromEntries(names.map((n) => [n, med(samples[n])])), sink };
}

/** Their SAH cost, by the formula of binarySahCost: their nodes are binary, 32 bytes each. */
function theirCost(tree) {
  const buf = tree._roots[0];
  const f = new Float32Array(buf);
  const u16 = new Uint16Array(buf);
  const area = (o) => {
    const dx = f[o + 3] - f[o];
    const dy = f[o + 4] - f[o + 1];
    const dz = f[o + 5] - f[o + 2];
    return dx * dy + dy * dz + dz * dx;
  };
  const root = area(0);
  let cost = 0;
  for (let i = 0; i < buf.byteLength / 32; i++) {
    const a = area(8 * i) / root;
    cost += u16[16 * i + 15] === 0xffff ? TRIANGLE_COST * u16[16 * i + 14] * a : TRAVERSAL_COST * a;
  }
  return cost;
}

function theirBytes(tree) {
  return (
    tree._roots.reduce((s, r) => s + r.byteLength, 0) + (tree._indirectBuffer ? tree._indirectBuffer.byteLength : 0)
  );
}

function meshes(quick) {
  const fromThree = (name, g) => ({
    name,
    positions: new Float32Array(g.getAttribute("position").array),
    indices: new Uint32Array(g.index.array),
  });
  const list = [fromThree("TorusKnot(1, 0.3, 1000, 50), 100k triangles", new TorusKnotGeometry(1, 0.3, 1000, 50))];
  const s = scanned(250, 220, 11);
  list.push({
    name: `scanned height field, ${((s.indices.length / 3) | 0).toLocaleString("en")} triangles`,
    positions: s.positions,
    indices: s.indices,
  });
  if (!quick)
    list.push(fromThree("TorusKnot(1, 0.3, 5000, 100), 1M triangles", new TorusKnotGeometry(1, 0.3, 5000, 100)));
  return list;
}

function geometryOf(m) {
  const g = new BufferGeometry();
  g.setAttribute("position", new Float32BufferAttribute(m.positions.slice(), 3));
  g.setIndex(Array.from(m.indices));
  return g;
}

/** Rays from around the mesh's box at random points near it (most hit), and points near the surface and in the box. */
function queries(m, count) {
  const p = m.positions;
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3)
    for (let k = 0; k < 3; k++) {
      lo[k] = Math.min(lo[k], p[i + k]);
      hi[k] = Math.max(hi[k], p[i + k]);
    }
  const size = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  const origins = new Float64Array(3 * count);
  const directions = new Float64Array(3 * count);
  const near = [];
  const inBox = [];
  for (let r = 0; r < count; r++) {
    const v = Math.floor(random() * (p.length / 3));
    for (let k = 0; k < 3; k++) {
      const target = p[3 * v + k] + (random() - 0.5) * 0.02 * size;
      const o = (lo[k] + hi[k]) / 2 + (random() - 0.5) * 2 * size;
      origins[3 * r + k] = o;
      directions[3 * r + k] = target - o;
    }
    near.push([0, 1, 2].map((k) => p[3 * v + k] + (random() - 0.5) * 0.05 * size));
    inBox.push([0, 1, 2].map((k) => lo[k] + random() * (hi[k] - lo[k])));
  }
  return { origins, directions, near, inBox };
}

function meshRows(m, { quick }) {
  const rounds = quick ? 3 : 7;
  const big = m.positions.length / 3 > 2e5;
  const rows = [];
  const ratio = (a, b) => b / a;
  const n = m.indices.length / 3;

  // build: default options against default options, on a fresh index each time (theirs
  // reorders the index in place)
  const geo = geometryOf(m);
  const original = geo.index.array.slice();
  const build = timeRounds(
    {
      "glmx buildMesh": () => bvh.buildMesh(m.positions, m.indices).nodes.length,
      "glmx buildMesh center": () => bvh.buildMesh(m.positions, m.indices, { strategy: "center" }).nodes.length,
      "three-mesh-bvh new MeshBVH": () => new MeshBVH(geo)._roots.length,
    },
    {
      rounds: big ? 2 : rounds,
      minMs: 0,
      prepare: { "three-mesh-bvh new MeshBVH": () => geo.index.array.set(original) },
    },
  );
  rows.push({
    what: "build, default options (ms)",
    glmx: build.ms["glmx buildMesh"],
    three: build.ms["three-mesh-bvh new MeshBVH"],
    ratio: ratio(build.ms["glmx buildMesh"], build.ms["three-mesh-bvh new MeshBVH"]),
    note: `center ${build.ms["glmx buildMesh center"].toFixed(1)} ms`,
  });

  // tree quality and memory
  geo.index.array.set(original);
  const ours = bvh.buildMesh(m.positions, m.indices);
  const theirsSah = new MeshBVH(geometryOf(m), { strategy: SAH, indirect: true });
  const theirsDefault = new MeshBVH(geometryOf(m), { indirect: true });
  const ourCost = binarySahCost(triangleBounds(m.positions, m.indices), undefined, TRAVERSAL_COST, TRIANGLE_COST);
  rows.push({
    what: "SAH cost, binary trees, their constants (lower is better)",
    glmx: ourCost,
    three: theirCost(theirsSah),
    ratio: theirCost(theirsSah) / ourCost,
    note: `theirs with strategy SAH; their default (CENTER): ${theirCost(theirsDefault).toFixed(1)}`,
  });
  const ourBytes = ours.nodes.byteLength + ours.items.byteLength;
  rows.push({
    what: "memory (bytes per triangle)",
    glmx: ourBytes / n,
    three: theirBytes(theirsDefault) / n,
    ratio: theirBytes(theirsDefault) / ourBytes,
    note: `theirs: indirect: true (_roots + indirect buffer); SAH tree ${(theirBytes(theirsSah) / n).toFixed(2)}`,
  });

  // rays: the default trees, DoubleSide as glmx hits both facings
  const q = queries(m, 10000);
  const R = q.origins.length / 3;
  const threeRays = [];
  for (let r = 0; r < R; r++) {
    const d = new Vector3(q.directions[3 * r], q.directions[3 * r + 1], q.directions[3 * r + 2]).normalize();
    threeRays.push(new Ray(new Vector3(q.origins[3 * r], q.origins[3 * r + 1], q.origins[3 * r + 2]), d));
  }
  const dirs = new Float64Array(q.directions.length);
  for (let r = 0; r < R; r++) {
    const d = threeRays[r].direction;
    dirs.set([d.x, d.y, d.z], 3 * r);
  }
  const theirs = new MeshBVH(geometryOf(m));
  const out = new Float64Array(4);
  const o3 = new Float64Array(3);
  const d3 = new Float64Array(3);
  let k = 0;
  const single = timeRounds(
    {
      "glmx raycast": () => {
        k = (k + 1) % R;
        o3.set(q.origins.subarray(3 * k, 3 * k + 3));
        d3.set(dirs.subarray(3 * k, 3 * k + 3));
        return bvh.raycast(out, o3, d3, ours, m.positions, m.indices);
      },
      "three-mesh-bvh raycastFirst": () => {
        k = (k + 1) % R;
        return theirs.raycastFirst(threeRays[k], DoubleSide) ? 1 : 0;
      },
    },
    { rounds, minMs: quick ? 40 : 150 },
  );
  rows.push({
    what: "nearest hit, one ray per call (µs)",
    glmx: 1000 * single.ms["glmx raycast"],
    three: 1000 * single.ms["three-mesh-bvh raycastFirst"],
    ratio: ratio(single.ms["glmx raycast"], single.ms["three-mesh-bvh raycastFirst"]),
  });
  const hits = new Float64Array(4 * R);
  const tris = new Int32Array(R);
  const many = timeRounds(
    {
      "glmx raycastMany": () => bvh.raycastMany(hits, tris, q.origins, dirs, ours, m.positions, m.indices),
      "three-mesh-bvh raycastFirst loop": () => {
        let h = 0;
        for (let r = 0; r < R; r++) if (theirs.raycastFirst(threeRays[r], DoubleSide)) h++;
        return h;
      },
    },
    { rounds, minMs: 0 },
  );
  rows.push({
    what: `nearest hit, ${R.toLocaleString("en")} rays in one call (ms)`,
    glmx: many.ms["glmx raycastMany"],
    three: many.ms["three-mesh-bvh raycastFirst loop"],
    ratio: ratio(many.ms["glmx raycastMany"], many.ms["three-mesh-bvh raycastFirst loop"]),
  });

  // refit after skinning: two poses (a twist and the rest pose) alternate, so that every box changes
  const twisted = m.positions.slice();
  for (let i = 0; i < twisted.length; i += 3) {
    const a = twisted[i + 1] * 0.3;
    const c = Math.cos(a);
    const s = Math.sin(a);
    const x = twisted[i];
    const z = twisted[i + 2];
    twisted[i] = c * x - s * z;
    twisted[i + 2] = s * x + c * z;
  }
  const refitTree = bvh.buildMesh(m.positions, m.indices);
  const attr = theirs.geometry.getAttribute("position");
  let ourPose = 0;
  let theirPose = 0;
  const refit = timeRounds(
    {
      "glmx refit": () => {
        ourPose = 1 - ourPose;
        return bvh.refit(refitTree, ourPose ? twisted : m.positions, m.indices) ? 1 : 0;
      },
      "three-mesh-bvh refit": () => {
        theirs.refit();
        return 1;
      },
    },
    {
      rounds,
      minMs: 0,
      prepare: {
        "three-mesh-bvh refit": () => {
          theirPose = 1 - theirPose;
          attr.array.set(theirPose ? twisted : m.positions);
        },
      },
    },
  );
  rows.push({
    what: "refit after skinning (ms)",
    glmx: refit.ms["glmx refit"],
    three: refit.ms["three-mesh-bvh refit"],
    ratio: ratio(refit.ms["glmx refit"], refit.ms["three-mesh-bvh refit"]),
  });
  attr.array.set(m.positions);
  theirs.refit();

  // closest point: near the surface (snapping) and anywhere in the box
  const target = { point: new Vector3(), distance: 0, faceIndex: 0 };
  const threePoint = new Vector3();
  for (const [label, points] of [
    ["near the surface", q.near],
    ["in the box", q.inBox],
  ]) {
    let i = 0;
    const cp = timeRounds(
      {
        "glmx closestPoint": () => {
          i = (i + 1) % points.length;
          return bvh.closestPoint(out, points[i], ours, m.positions, m.indices);
        },
        "three-mesh-bvh closestPointToPoint": () => {
          i = (i + 1) % points.length;
          const p = points[i];
          threePoint.set(p[0], p[1], p[2]);
          return theirs.closestPointToPoint(threePoint, target).faceIndex;
        },
      },
      { rounds, minMs: quick ? 40 : 150 },
    );
    rows.push({
      what: `closest point, ${label} (µs)`,
      glmx: 1000 * cp.ms["glmx closestPoint"],
      three: 1000 * cp.ms["three-mesh-bvh closestPointToPoint"],
      ratio: ratio(cp.ms["glmx closestPoint"], cp.ms["three-mesh-bvh closestPointToPoint"]),
    });
  }
  return { mesh: m.name, rows };
}

function instanceRows({ quick }) {
  const rounds = quick ? 3 : 7;
  const N = 1_000_000;
  const boxes = new Float32Array(6 * N);
  for (let i = 0; i < N; i++) {
    for (let k = 0; k < 3; k++) {
      boxes[6 * i + k] = (random() - 0.5) * 1000;
      boxes[6 * i + 3 + k] = random();
    }
  }
  const t0 = performance.now();
  const tree = bvh.buildBoxes(boxes);
  const buildMs = performance.now() - t0;
  const view = mat4.lookAt(new Float64Array(16), [0, 0, 0], [1, 0, 0], [0, 1, 0]);
  const narrow = mat4.getFrustumPlanesNO(
    new Float64Array(24),
    mat4.multiply(new Float64Array(16), mat4.perspectiveNO(new Float64Array(16), 0.7, 1, 0.1, 1000), view),
  );
  const all = new Float64Array([1, 0, 0, 600, -1, 0, 0, 600, 0, 1, 0, 600, 0, -1, 0, 600, 0, 0, 1, 600, 0, 0, -1, 600]);
  const visible = new Uint8Array(N);
  const rows = [];
  for (const [label, planes] of [
    ["2% visible", narrow],
    ["all visible", all],
  ]) {
    const share = bvh.cullBoxes(visible, tree, boxes, planes) / N;
    const r = timeRounds(
      {
        "glmx bvh.cullBoxes": () => bvh.cullBoxes(visible, tree, boxes, planes),
        "glmx batch.cullBoxes auto": () => {
          batch.setBackend("auto");
          return batch.cullBoxes(visible, boxes, planes);
        },
        "glmx batch.cullBoxes js": () => {
          batch.setBackend("js");
          const c = batch.cullBoxes(visible, boxes, planes);
          batch.setBackend("auto");
          return c;
        },
      },
      { rounds, minMs: 0 },
    );
    rows.push({
      what: `1M boxes culled, ${label} (${(100 * share).toFixed(1)}%) (ms)`,
      glmx: r.ms["glmx bvh.cullBoxes"],
      three: r.ms["glmx batch.cullBoxes auto"],
      ratio: r.ms["glmx batch.cullBoxes auto"] / r.ms["glmx bvh.cullBoxes"],
      note: `against batch.cullBoxes (auto: wasm); its js backend ${r.ms["glmx batch.cullBoxes js"].toFixed(1)} ms`,
    });
  }
  // picking among the boxes: the tree against rayAABB over every box
  const out = new Float64Array(4);
  const aabb = new Float64Array(6);
  const rays = Array.from({ length: 64 }, () => [
    [(random() - 0.5) * 1200, (random() - 0.5) * 1200, 700],
    [(random() - 0.5) * 0.5, (random() - 0.5) * 0.5, -1],
  ]);
  let k = 0;
  const pick = timeRounds(
    {
      "glmx raycastBoxes": () => {
        k = (k + 1) % rays.length;
        return bvh.raycastBoxes(out, rays[k][0], rays[k][1], tree, boxes);
      },
      "rayAABB over every box": () => {
        k = (k + 1) % rays.length;
        let best = -1;
        let bestT = Infinity;
        for (let b = 0; b < N; b++) {
          for (let a = 0; a < 3; a++) {
            aabb[a] = boxes[6 * b + a] - boxes[6 * b + 3 + a];
            aabb[a + 3] = boxes[6 * b + a] + boxes[6 * b + 3 + a];
          }
          const t = geometry.rayAABB(rays[k][0], rays[k][1], aabb);
          if (t !== null && t < bestT) {
            bestT = t;
            best = b;
          }
        }
        return best;
      },
    },
    { rounds: quick ? 2 : 3, minMs: 0 },
  );
  rows.push({
    what: "1M boxes, pick one ray (ms)",
    glmx: pick.ms["glmx raycastBoxes"],
    three: pick.ms["rayAABB over every box"],
    ratio: pick.ms["rayAABB over every box"] / pick.ms["glmx raycastBoxes"],
    note: `against geometry.rayAABB over every box; buildBoxes ${buildMs.toFixed(0)} ms`,
  });
  return { mesh: "instances: 1M boxes [cx, cy, cz, ex, ey, ez] in a 1000-unit cube", rows };
}

/** Runs every row; prints the tables; returns them. Options: { quick, only }. */
export function run(options = {}) {
  const quick = options.quick === true;
  const results = [];
  for (const m of meshes(quick)) {
    if (options.only !== undefined && !new RegExp(options.only).test(m.name)) continue;
    results.push(meshRows(m, { quick }));
    print(results.at(-1));
  }
  if (options.only === undefined || new RegExp(options.only).test("instances")) {
    results.push(instanceRows({ quick }));
    print(results.at(-1));
  }
  return results;
}

function print({ mesh, rows }) {
  console.log(`\n${mesh}`);
  console.log("| what | glmx | three-mesh-bvh (or the reference) | ratio (> 1: glmx ahead) | note |");
  console.log("|---|--:|--:|--:|---|");
  for (const r of rows)
    console.log(
      `| ${r.what} | ${r.glmx.toFixed(2)} | ${r.three.toFixed(2)} | ${r.ratio.toFixed(2)}× | ${r.note ?? ""} |`,
    );
}
