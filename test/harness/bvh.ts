/**
 * Checks of a glmx/bvh tree against its layout (src/bvh/layout.ts), written from the layout's
 * text, not from the builder: used by the build, refit and box tests.
 */
import type { Tree } from "../../src/bvh/layout.js";
import * as mat4 from "../../src/mat4.js";
import { seeded } from "./seeded.js";

/** The bounds `[minX, minY, minZ, maxX, maxY, maxZ]` of one item, exactly as the layout defines them. */
export type ItemBox = (item: number) => readonly number[];

export interface TreeStats {
  nodes: number;
  leaves: number;
  largestLeaf: number;
  depth: number;
}

/**
 * Throws unless `tree` is laid out as documented: every item exactly once; leaves are ranges of
 * `items`; child indices greater than the parent's and depth-first; used slots first; empty slots
 * with empty boxes; each child box equal to the union of what is below it (`itemBox` per item).
 */
export function checkTree(tree: Tree, itemBox: ItemBox, leafSize: number): TreeStats {
  const { nodes, links, items } = tree;
  if (nodes.length % 28 !== 0) throw new Error("nodes is not 28 words a node");
  if (links.buffer !== nodes.buffer || links.byteOffset !== nodes.byteOffset || links.length !== nodes.length)
    throw new Error("links is not a view of nodes' bytes");
  const count = nodes.length / 28;
  const seen = new Uint8Array(tree.itemCount);
  const covered = new Uint8Array(items.length);
  const stats: TreeStats = { nodes: count, leaves: 0, largestLeaf: 0, depth: 0 };
  const reached = new Uint8Array(count);
  // union of the items of [first, first + n)
  const union = (first: number, n: number) => {
    const b = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
    for (let k = first; k < first + n; k++) {
      const box = itemBox(items[k]!);
      for (let a = 0; a < 3; a++) {
        if (box[a]! < b[a]!) b[a] = box[a]!;
        if (box[a + 3]! > b[a + 3]!) b[a + 3] = box[a + 3]!;
      }
    }
    return b;
  };
  // returns the node's bounds (union of its slots); visits depth-first and checks the order
  let expectNext = 0;
  const visit = (n: number, depth: number): number[] => {
    if (n !== expectNext) throw new Error(`node ${n} is not in depth-first order (expected ${expectNext})`);
    expectNext++;
    if (reached[n]) throw new Error(`node ${n} reached twice`);
    reached[n] = 1;
    stats.depth = Math.max(stats.depth, depth);
    const o = 28 * n;
    const total = [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
    let emptySeen = false;
    for (let k = 0; k < 4; k++) {
      const w = links[o + 24 + k]!;
      const box = [0, 1, 2, 3, 4, 5].map((a) => nodes[o + 4 * a + k]!);
      let below: number[];
      if (w === 0x80000000) {
        emptySeen = true;
        if (!box.every((v, a) => v === (a < 3 ? Infinity : -Infinity)))
          throw new Error(`node ${n} slot ${k}: empty slot without the empty box`);
        continue;
      }
      if (emptySeen) throw new Error(`node ${n} slot ${k}: a used slot after an empty one`);
      if (w >= 0x80000000) {
        const c = (w >>> 27) & 15;
        const first = w & 0x7ffffff;
        if (c > leafSize) throw new Error(`node ${n} slot ${k}: leaf of ${c} > leafSize ${leafSize}`);
        if (first + c > items.length) throw new Error(`node ${n} slot ${k}: leaf past the items`);
        for (let i = first; i < first + c; i++) {
          if (covered[i]) throw new Error(`item slot ${i} in two leaves`);
          covered[i] = 1;
          const item = items[i]!;
          if (item >= tree.itemCount || seen[item]) throw new Error(`item ${item} twice or out of range`);
          seen[item] = 1;
        }
        stats.leaves++;
        stats.largestLeaf = Math.max(stats.largestLeaf, c);
        below = union(first, c);
      } else {
        if (w <= n || w >= count) throw new Error(`node ${n} slot ${k}: child ${w} not after it or past the end`);
        below = visit(w, depth + 1);
      }
      for (let a = 0; a < 6; a++) {
        // the empty item box (an item never hit) leaves its leaf's box as the others make it
        if (Math.fround(below[a]!) !== box[a])
          throw new Error(`node ${n} slot ${k}: bound ${a} is ${box[a]}, the union below is ${below[a]}`);
        if (a < 3 ? box[a]! < total[a]! : box[a]! > total[a]!) total[a] = box[a]!;
      }
    }
    return total;
  };
  visit(0, 0);
  if (expectNext !== count) throw new Error(`${count - expectNext} nodes not reached from the root`);
  if (covered.some((c) => c === 0)) throw new Error("an item slot in no leaf");
  if (seen.some((s) => s === 0)) throw new Error("an item in no leaf");
  return stats;
}

/** The layout's box of triangle `t`: the min and max of its vertices, empty if any index is past the end or any coordinate NaN. */
export function triangleBox(positions: Float32Array, indices: ArrayLike<number> | undefined): ItemBox {
  const nv = Math.floor(positions.length / 3);
  return (t) => {
    const v = [0, 1, 2].map((k) => (indices === undefined ? 3 * t + k : indices[3 * t + k]!));
    const coords = v.flatMap((i) => [positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]]);
    if (v.some((i) => i >= nv) || coords.some((x) => Number.isNaN(x)))
      return [Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity];
    const b: number[] = [];
    for (let a = 0; a < 3; a++) b[a] = Math.min(coords[a]!, coords[a + 3]!, coords[a + 6]!);
    for (let a = 0; a < 3; a++) b[a + 3] = Math.max(coords[a]!, coords[a + 3]!, coords[a + 6]!);
    return b;
  };
}

/**
 * Boxes for the js culling band: plane 0 is x + 8 − 2⁻⁴⁵ ≥ 0, and a quarter of the boxes (`inBand`)
 * have their positive vertex at x = −8, outside it by 2⁻⁴⁵ exactly (every operation exact),
 * within the band 2⁻⁴⁸ · (N · M + D) ≥ 2⁻⁴⁴: the plain test culls them, batch.cullBoxes' js
 * backend keeps them. A quarter are culled by far, half visible by far.
 */
export function bandScene(n = 4000): { planes: Float64Array; boxes: Float32Array; inBand: number[] } {
  const planes = new Float64Array([
    1,
    0,
    0,
    8 - 2 ** -45,
    -1,
    0,
    0,
    64,
    0,
    1,
    0,
    64,
    0,
    -1,
    0,
    64,
    0,
    0,
    1,
    64,
    0,
    0,
    -1,
    64,
  ]);
  const rnd = seeded(15);
  const boxes = new Float32Array(6 * n);
  const inBand: number[] = [];
  for (let i = 0; i < n; i++) {
    const q = 6 * i;
    const ex = Math.round(rnd() * 64) / 64;
    if (i % 4 === 0) inBand.push(i);
    boxes[q] = i % 4 === 0 ? -8 - ex : i % 4 === 1 ? -20 - rnd() * 20 : rnd() * 40 - 6;
    boxes[q + 1] = rnd() * 40 - 20;
    boxes[q + 2] = rnd() * 40 - 20;
    boxes[q + 3] = ex;
    boxes[q + 4] = rnd();
    boxes[q + 5] = rnd();
  }
  return { planes, boxes, inBand };
}

/**
 * Boxes `[cx, cy, cz, ex, ey, ez]`: half in clusters, half loners, small and a few large; with
 * `negatives`, 2% of the extents negative (a box is c ∓ |e|).
 */
export function randomBoxes(n: number, seed: number, spread = 100, size = 1, negatives = false): Float32Array {
  const rnd = seeded(seed);
  const boxes = new Float32Array(6 * n);
  for (let i = 0; i < n; i++) {
    const cluster = rnd() < 0.5;
    for (let a = 0; a < 3; a++)
      boxes[6 * i + a] = cluster ? 10 * Math.sin(i * 0.01 + a) + rnd() : (rnd() * 2 - 1) * spread;
    for (let a = 0; a < 3; a++) {
      const e = rnd() < 0.05 ? rnd() * 20 * size : rnd() * size;
      boxes[6 * i + 3 + a] = negatives && rnd() < 0.02 ? -e : e;
    }
  }
  return boxes;
}

/** Frusta, planes NO and ZO: perspective (NO and ZO), reverse-Z with an infinite far plane, orthographic, from several cameras. */
export function frusta(): Float64Array[] {
  const out: Float64Array[] = [];
  const eyes: [number, number, number][] = [
    [0, 0, 150],
    [40, 30, -20],
    [0, 0, 0],
    [-120, 5, 3],
  ];
  for (const eye of eyes) {
    const view = mat4.lookAt(new Float64Array(16), eye, [1, 2, 3], [0, 1, 0]);
    for (const proj of [
      mat4.perspectiveNO(new Float64Array(16), 1, 1.3, 0.1, 1000),
      mat4.perspectiveZO(new Float64Array(16), 0.3, 1, 1, 60),
      mat4.perspectiveReverseZ(new Float64Array(16), 0.8, 1.5, 0.5, Number.POSITIVE_INFINITY),
      mat4.ortho(new Float64Array(16), -30, 30, -20, 20, 0.1, 500),
    ]) {
      const vp = mat4.multiply(new Float64Array(16), proj, view);
      out.push(mat4.getFrustumPlanesNO(new Float64Array(24), vp) as Float64Array);
      out.push(mat4.getFrustumPlanesZO(new Float64Array(24), vp) as Float64Array);
    }
  }
  return out;
}
