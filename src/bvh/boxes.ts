/**
 * Trees over many boxes `[cx, cy, cz, ex, ey, ez]` (centre and half-extent, as `batch.cullBoxes`
 * reads them): `buildBoxes`, `refitBoxes`, `cullBoxes` (whole subtrees culled or accepted at
 * once, the same 0s and 1s as `batch.cullBoxes`) and `raycastBoxes` (the nearest box a ray
 * enters, as `geometry.rayAABB` gives each box's t).
 *
 * A box's bounds in the tree are `c ∓ |e|` (in float64) rounded outward to float32; a box with
 * a NaN (or an infinite centre with an infinite extent, whose bounds would be ∞ − ∞) gets the
 * infinite box, so that no subtree decision passes over it (batch.cullBoxes keeps it, and no ray
 * enters it).
 * @module
 */
import { objectCount } from "../batch/counts.js";
import { boxVisible, planeScales, slabEntry } from "../box-tests.js";
import type { ReadonlyVec3, vec4 } from "../types.js";
import { allocateItemBounds, type BuildOptions, buildTree } from "./build.js";
import { CHILD_WORDS, EMPTY, isTree, LEAF, NODE_WORDS, type Tree } from "./layout.js";
import { cullBoxesResident, residentBoxesOf } from "./wasm.js";

const float32 = /* @__PURE__ */ new Float32Array(1);
const float32Bits = /* @__PURE__ */ new Int32Array(float32.buffer);

/** The largest float32 at most v (NaN for NaN). */
export function floorToFloat32(v: number): number {
  const f = Math.fround(v);
  if (!(f > v)) return f;
  // rounded up: the float32 below it (one step of the bits, towards −∞)
  if (f === 0) return -(2 ** -149);
  float32[0] = f;
  float32Bits[0] = float32Bits[0]! + (f > 0 ? -1 : 1);
  return float32[0]!;
}

/** The smallest float32 at least v (NaN for NaN). */
export function ceilToFloat32(v: number): number {
  const f = Math.fround(v);
  if (!(f < v)) return f;
  if (f === 0) return 2 ** -149;
  float32[0] = f;
  float32Bits[0] = float32Bits[0]! + (f > 0 ? 1 : -1);
  return float32[0]!;
}

/** Writes box b's bounds in the tree's terms into `out` at `o`: the minimum at `o`, the maximum at `o + 4` (the builder's item layout; see the module comment). */
function boxBounds(boxes: Float32Array, b: number, out: Float32Array, o: number): void {
  const q = 6 * b;
  const cx = boxes[q]!;
  const cy = boxes[q + 1]!;
  const cz = boxes[q + 2]!;
  const ex = Math.abs(boxes[q + 3]!);
  const ey = Math.abs(boxes[q + 4]!);
  const ez = Math.abs(boxes[q + 5]!);
  const x0 = cx - ex;
  const y0 = cy - ey;
  const z0 = cz - ez;
  const x1 = cx + ex;
  const y1 = cy + ey;
  const z1 = cz + ez;
  // a NaN, also from ∞ − ∞ (an infinite centre and extent): the infinite box
  if (
    Number.isNaN(x0) ||
    Number.isNaN(y0) ||
    Number.isNaN(z0) ||
    Number.isNaN(x1) ||
    Number.isNaN(y1) ||
    Number.isNaN(z1)
  ) {
    out[o] = out[o + 1] = out[o + 2] = Number.NEGATIVE_INFINITY;
    out[o + 4] = out[o + 5] = out[o + 6] = Number.POSITIVE_INFINITY;
    return;
  }
  out[o] = floorToFloat32(x0);
  out[o + 1] = floorToFloat32(y0);
  out[o + 2] = floorToFloat32(z0);
  out[o + 4] = ceilToFloat32(x1);
  out[o + 5] = ceilToFloat32(y1);
  out[o + 6] = ceilToFloat32(z1);
}

/** Whether `tree` is a box tree over at most these boxes. */
function fitsBoxes(tree: Tree, boxes: Float32Array): boolean {
  return isTree(tree, "boxes") && boxes.length >= 6 * tree.itemCount;
}

/**
 * Builds a tree over boxes `[cx, cy, cz, ex, ey, ez]` (see src/bvh/layout.ts; the same builder
 * as `buildMesh`). The boxes are not changed; queries report boxes by their number.
 *
 * Degenerate input: no boxes give a tree of one empty node; a negative extent counts by its
 * absolute value; a box with a NaN is kept under an infinite box (culling keeps it, rays miss it).
 * @param boxes `[cx, cy, cz, ex, ey, ez]` per box
 * @param count how many boxes (default: all whole boxes)
 * @param options `leafSize` (1 … 15, default 9) and `strategy` (`"sah"`, default, or `"center"`)
 * @returns the tree
 * @throws RangeError for a leafSize or strategy outside those, or more than 2²⁷ boxes
 */
export function buildBoxes(boxes: Float32Array, count?: number, options?: BuildOptions): Tree {
  // batch.cullBoxes' count of boxes (the development build reads it too)
  const n = objectCount(Number.POSITIVE_INFINITY, boxes, 6, count);
  const items = allocateItemBounds(n);
  for (let b = 0; b < n; b++) {
    boxBounds(boxes, b, items.f, 8 * b);
    items.i[8 * b + 3] = b;
  }
  return buildTree(items, "boxes", 0, options);
}

/** Per tree: the leaf of each box (leaves numbered from the last node's first slot on), computed once. */
const leafOfBox = /* @__PURE__ */ new WeakMap<Tree, { map: Uint32Array; leaves: number }>();
let leafBoxes: Float32Array | null = null;
const itemBox = /* @__PURE__ */ new Float32Array(8);

function leavesOf(tree: Tree): { map: Uint32Array; leaves: number } {
  const known = leafOfBox.get(tree);
  if (known !== undefined && known.map.length === tree.itemCount) return known;
  const n = tree.itemCount;
  const map = new Uint32Array(n);
  const { nodes, links, items } = tree;
  let leaves = 0;
  for (let o = nodes.length - NODE_WORDS; o >= 0; o -= NODE_WORDS) {
    for (let k = 0; k < 4; k++) {
      const w = links[o + CHILD_WORDS + k]!;
      if (w < LEAF || w === EMPTY) continue;
      const first = w & 0x7ffffff;
      const end = Math.min(first + ((w >>> 27) & 15), items.length);
      for (let i = first; i < end; i++) if (items[i]! < n) map[items[i]!] = leaves;
      leaves++;
    }
  }
  const entry = { map, leaves };
  leafOfBox.set(tree, entry);
  return entry;
}

/**
 * Recomputes a box tree's bounds for moved boxes (the same number of boxes, in the same order):
 * each leaf's box from its boxes, each inner box the union of its node's, in place. The first
 * refit of a tree maps boxes to leaves (4 bytes a box, kept while the tree is).
 *
 * Degenerate input: as {@link buildBoxes}. Fewer boxes than the tree holds change nothing and
 * give false.
 * @param tree a tree from `buildBoxes`
 * @param boxes the moved boxes `[cx, cy, cz, ex, ey, ez]`
 * @returns true, or false if the boxes do not fit the tree
 */
export function refitBoxes(tree: Tree, boxes: Float32Array): boolean {
  if (!fitsBoxes(tree, boxes)) return false;
  const { map, leaves } = leavesOf(tree);
  if (leafBoxes === null || leafBoxes.length < 6 * leaves) leafBoxes = new Float32Array(Math.max(6 * leaves, 6144));
  const acc = leafBoxes;
  for (let l = 0; l < 6 * leaves; l += 6) {
    acc[l] = acc[l + 1] = acc[l + 2] = Number.POSITIVE_INFINITY;
    acc[l + 3] = acc[l + 4] = acc[l + 5] = Number.NEGATIVE_INFINITY;
  }
  // boxes front to back, each widening its leaf's box
  const n = tree.itemCount;
  const bb = itemBox;
  for (let b = 0; b < n; b++) {
    boxBounds(boxes, b, bb, 0);
    const l = 6 * map[b]!;
    acc[l] = Math.min(acc[l]!, bb[0]!);
    acc[l + 1] = Math.min(acc[l + 1]!, bb[1]!);
    acc[l + 2] = Math.min(acc[l + 2]!, bb[2]!);
    acc[l + 3] = Math.max(acc[l + 3]!, bb[4]!);
    acc[l + 4] = Math.max(acc[l + 4]!, bb[5]!);
    acc[l + 5] = Math.max(acc[l + 5]!, bb[6]!);
  }
  const { nodes, links } = tree;
  const count = nodes.length / NODE_WORDS;
  let l = 0;
  for (let node = count - 1; node >= 0; node--) {
    const o = NODE_WORDS * node;
    for (let k = 0; k < 4; k++) {
      const w = links[o + CHILD_WORDS + k]!;
      if (w === EMPTY) continue;
      if (w >= LEAF) {
        for (let a = 0; a < 6; a++) nodes[o + 4 * a + k] = acc[l + a]!;
        l += 6;
      } else if (w > node && w < count) {
        const c = NODE_WORDS * w;
        for (let a = 0; a < 3; a++) {
          const lo = c + 4 * a;
          nodes[o + 4 * a + k] = Math.min(nodes[lo]!, nodes[lo + 1]!, nodes[lo + 2]!, nodes[lo + 3]!);
          nodes[o + 12 + 4 * a + k] = Math.max(nodes[lo + 12]!, nodes[lo + 13]!, nodes[lo + 14]!, nodes[lo + 15]!);
        }
      }
    }
  }
  return true;
}

/** The decision margin relative to the magnitudes (2⁻⁴⁰, far above the per-box test's rounding and widening, 2⁻⁴⁸). */
const MARGIN = 2 ** -40;
const STACK = 512;
const stack = /* @__PURE__ */ new Int32Array(STACK);
/** Per plane: the word offsets of its positive vertex's coordinates in a node (x, y, z), then of its negative vertex's. */
const vertexOffsets = /* @__PURE__ */ new Int32Array(36);
/** Per plane: a, b, c, d. */
const planeScratch = /* @__PURE__ */ new Float64Array(24);

/**
 * Writes 1 into `out` at every box below the child word `w` (a leaf or a whole subtree), for the
 * boxes below n; returns how many it wrote.
 */
function acceptAll(tree: Tree, w: number, out: Uint8Array, n: number): number {
  const { links, items } = tree;
  const count = links.length / NODE_WORDS;
  let written = 0;
  let sp = 0;
  let word = w | 0;
  for (;;) {
    if (word < 0) {
      const first = word & 0x7ffffff;
      const end = Math.min(first + ((word >>> 27) & 15), items.length);
      for (let i = first; i < end; i++) {
        const b = items[i]!;
        if (b < n) {
          out[b] = 1;
          written++;
        }
      }
    } else {
      const o = NODE_WORDS * word + CHILD_WORDS;
      for (let k = 0; k < 4; k++) {
        const c = links[o + k]! | 0;
        if (c === (EMPTY | 0)) continue;
        if (c >= 0 && !(c > word && c < count)) continue;
        if (sp < STACK) stack[sp++] = c;
      }
    }
    if (sp === 0) return written;
    word = stack[--sp]!;
  }
}

const walk = /* @__PURE__ */ new Int32Array(STACK);
const walkMasks = /* @__PURE__ */ new Int32Array(STACK);

/** Whether every used slot of the root is wholly inside all six planes (by the margin). */
function rootAccepted(tree: Tree, P: Float64Array, V: Int32Array): boolean {
  const { nodes, links } = tree;
  for (let k = 0; k < 4; k++) {
    if (links[CHILD_WORDS + k] === EMPTY) continue;
    const mx = Math.max(Math.abs(nodes[k]!), Math.abs(nodes[12 + k]!));
    const my = Math.max(Math.abs(nodes[4 + k]!), Math.abs(nodes[16 + k]!));
    const mz = Math.max(Math.abs(nodes[8 + k]!), Math.abs(nodes[20 + k]!));
    for (let j = 0; j < 6; j++) {
      const a = P[4 * j]!;
      const b = P[4 * j + 1]!;
      const c = P[4 * j + 2]!;
      const d = P[4 * j + 3]!;
      const m = MARGIN * (Math.abs(a) * mx + Math.abs(b) * my + Math.abs(c) * mz + Math.abs(d));
      const inner = a * nodes[V[6 * j + 3]! + k]! + b * nodes[V[6 * j + 4]! + k]! + c * nodes[V[6 * j + 5]! + k]! + d;
      if (!(inner > m)) return false;
    }
  }
  return true;
}

/**
 * Culls the tree's boxes against frustum planes: `outVisible[i]` = 1 where box i may be visible,
 * 0 where it is wholly outside some plane: the same 0s and 1s, and the same count, as
 * `batch.cullBoxes(outVisible, boxes, planes, tree.itemCount)` on its js backend, bit for bit.
 * A child box of a node is culled with everything below it when, by a margin of 2⁻⁴⁰ of the
 * magnitudes involved (far above the per-box test's rounding), its positive vertex is outside
 * a plane; it is accepted whole when its negative vertex is inside all six; otherwise it is
 * opened, down to the leaves' boxes, each tested as batch.cullBoxes tests it.
 *
 * Degenerate input: as batch.cullBoxes (NaN keeps a box; a plane `[0, 0, 0, 1]` keeps all);
 * boxes past `outVisible.length` are not written; a tree not built over these boxes (more boxes
 * than the array holds) gives 0 and writes nothing.
 * @param outVisible receives 1 or 0 per box
 * @param tree a tree from `buildBoxes` over these boxes
 * @param boxes `[cx, cy, cz, ex, ey, ez]` per box
 * @param planes 24 numbers: six planes `[a, b, c, d]`, as `mat4.getFrustumPlanesNO/ZO` writes
 * @returns the number visible
 */
export function cullBoxes(outVisible: Uint8Array, tree: Tree, boxes: Float32Array, planes: ArrayLike<number>): number {
  // arrays from bvh.placeBoxes: the wasm cull (src/bvh/wasm.ts), the same 0s and 1s
  const r = residentBoxesOf(tree, boxes);
  if (r !== undefined) return cullBoxesResident(r, outVisible, planes);
  if (!fitsBoxes(tree, boxes)) return 0;
  const n = Math.min(outVisible.length, tree.itemCount);
  if (n === 0) return 0;
  outVisible.fill(0, 0, n);
  const { nodes, links, items } = tree;
  const count = nodes.length / NODE_WORDS;
  for (let j = 0; j < 6; j++) {
    const a = planes[4 * j] as number;
    const b = planes[4 * j + 1] as number;
    const c = planes[4 * j + 2] as number;
    planeScratch[4 * j] = a;
    planeScratch[4 * j + 1] = b;
    planeScratch[4 * j + 2] = c;
    planeScratch[4 * j + 3] = planes[4 * j + 3] as number;
    vertexOffsets[6 * j] = a >= 0 ? 12 : 0;
    vertexOffsets[6 * j + 1] = 4 + (b >= 0 ? 12 : 0);
    vertexOffsets[6 * j + 2] = 8 + (c >= 0 ? 12 : 0);
    vertexOffsets[6 * j + 3] = a >= 0 ? 0 : 12;
    vertexOffsets[6 * j + 4] = 4 + (b >= 0 ? 0 : 12);
    vertexOffsets[6 * j + 5] = 8 + (c >= 0 ? 0 : 12);
  }
  const P = planeScratch;
  const V = vertexOffsets;
  // the margins from the root's magnitudes, once per call, where they are finite
  let rx = 0;
  let ry = 0;
  let rz = 0;
  for (let k = 0; k < 4; k++) {
    if (links[CHILD_WORDS + k] === EMPTY) continue;
    rx = Math.max(rx, Math.abs(nodes[k]!), Math.abs(nodes[12 + k]!));
    ry = Math.max(ry, Math.abs(nodes[4 + k]!), Math.abs(nodes[16 + k]!));
    rz = Math.max(rz, Math.abs(nodes[8 + k]!), Math.abs(nodes[20 + k]!));
  }
  // one margin for all planes, from the scales of the leaves' widened test (src/box-tests.ts),
  // so that a subtree culled holds only boxes that test culls too
  const [N, D] = planeScales(planes);
  const rootMargin = MARGIN * (N * (rx + ry + rz) + D);
  const rootMargins = Number.isFinite(rootMargin);
  if (rootAccepted(tree, P, V)) {
    // the whole tree inside: every box visible, written front to back
    outVisible.fill(1, 0, n);
    return n;
  }
  let visible = 0;
  let sp = 0;
  // each entry: a node and the planes it is not yet wholly inside of (bit j: plane j)
  walk[sp] = 0;
  walkMasks[sp] = 63;
  sp++;
  let visits = 0;
  while (sp > 0) {
    sp--;
    const node = walk[sp]!;
    const mask = walkMasks[sp]!;
    if (++visits > count) break;
    const o = NODE_WORDS * node;
    for (let k = 0; k < 4; k++) {
      const w = links[o + CHILD_WORDS + k]!;
      if (w === EMPTY) continue;
      // the margins: the root's (every coordinate, centre ± extent, of a box is within the root
      // box), or where those are not finite (a box with a NaN or an ∞ somewhere), the slot's own
      let m = rootMargin;
      if (!rootMargins) {
        const mx = Math.max(Math.abs(nodes[o + k]!), Math.abs(nodes[o + 12 + k]!));
        const my = Math.max(Math.abs(nodes[o + 4 + k]!), Math.abs(nodes[o + 16 + k]!));
        const mz = Math.max(Math.abs(nodes[o + 8 + k]!), Math.abs(nodes[o + 20 + k]!));
        m = MARGIN * (N * (mx + my + mz) + D);
      }
      // planes the slot's box is wholly outside of (then all below is culled) or wholly inside
      // of (then no box below needs it), by the margin; NaN or ∞ (a box with a NaN below, a NaN
      // plane) fails both tests, so the plane stays to be tested
      let left = mask;
      let culled = false;
      for (let j = 0; j < 6; j++) {
        if (((mask >> j) & 1) === 0) continue;
        const a = P[4 * j]!;
        const b = P[4 * j + 1]!;
        const c = P[4 * j + 2]!;
        const d = P[4 * j + 3]!;
        const outer =
          a * nodes[o + V[6 * j]! + k]! + b * nodes[o + V[6 * j + 1]! + k]! + c * nodes[o + V[6 * j + 2]! + k]! + d;
        if (outer < -m) {
          culled = true;
          break;
        }
        const inner =
          a * nodes[o + V[6 * j + 3]! + k]! + b * nodes[o + V[6 * j + 4]! + k]! + c * nodes[o + V[6 * j + 5]! + k]! + d;
        if (inner > m) left &= ~(1 << j);
      }
      if (culled) continue;
      if (left === 0) {
        visible += acceptAll(tree, w, outVisible, n);
      } else if (w >= LEAF) {
        // each box as batch.cullBoxes tests it, over the planes that remain (the others keep it)
        const first = w & 0x7ffffff;
        const end = Math.min(first + ((w >>> 27) & 15), items.length);
        for (let i = first; i < end; i++) {
          const bx = items[i]!;
          if (bx >= n) continue;
          const q = 6 * bx;
          const v = boxVisible(
            planes,
            left,
            N,
            D,
            boxes[q]!,
            boxes[q + 1]!,
            boxes[q + 2]!,
            boxes[q + 3]!,
            boxes[q + 4]!,
            boxes[q + 5]!,
          );
          outVisible[bx] = v;
          visible += v;
        }
      } else if (w > node && w < count && sp < STACK) {
        walk[sp] = w;
        walkMasks[sp] = left;
        sp++;
      }
    }
  }
  return visible;
}

/** The box widening of the rays, relative to their scale (as the mesh rays'). */
const WIDEN = 2 ** -40;
const raySlots = /* @__PURE__ */ new Int32Array(4);
const rayNear = /* @__PURE__ */ new Float64Array(4);
const rayStack = /* @__PURE__ */ new Int32Array(STACK);
const rayStackNear = /* @__PURE__ */ new Float64Array(STACK);
/** Per axis: inverse direction, the widened origin for the near plane, for the far plane. */
const raySlab = /* @__PURE__ */ new Float64Array(9);
const rayPlanes = /* @__PURE__ */ new Int32Array(6);
const rayBest = /* @__PURE__ */ new Float64Array(1);
let rayBestBox = -1;

/** Tests the boxes `items[first … first + count)` with the slab test of geometry.rayAABB. */
function leafNearestBox(
  items: Uint32Array,
  first: number,
  count: number,
  boxes: Float32Array,
  n: number,
  ray: Float64Array,
): void {
  const end = Math.min(first + count, items.length);
  for (let i = first; i < end; i++) {
    const b = items[i]!;
    if (b >= n) continue;
    const q = 6 * b;
    const cx = boxes[q]!;
    const cy = boxes[q + 1]!;
    const cz = boxes[q + 2]!;
    const ex = boxes[q + 3]!;
    const ey = boxes[q + 4]!;
    const ez = boxes[q + 5]!;
    const t = slabEntry(
      ray[0]!,
      ray[1]!,
      ray[2]!,
      ray[3]!,
      ray[4]!,
      ray[5]!,
      cx - ex,
      cy - ey,
      cz - ez,
      cx + ex,
      cy + ey,
      cz + ez,
    );
    // a box at infinity (t = +∞) is not entered
    if (t >= 0 && t < Number.POSITIVE_INFINITY && (t < rayBest[0]! || (t === rayBest[0]! && b < rayBestBox))) {
      rayBest[0] = t;
      rayBestBox = b;
    }
  }
}

const rayQuery = /* @__PURE__ */ new Float64Array(6);

/**
 * The nearest box the ray `origin + t · direction` (t ≥ 0) enters: writes `[t, x, y, z]` into
 * `outHit` (t as `geometry.rayAABB` gives it for that box, `[cx − ex, …, cx + ex, …]`, and the
 * point `origin + t · direction`) and returns the box's number, or returns −1 and writes
 * nothing. A ray that starts inside boxes gives t = 0 and the lowest-numbered of them; among
 * equal t, the lowest number. The same box and t as rayAABB over every box, bit for bit.
 *
 * Degenerate input: a zero direction gives the lowest-numbered box holding the origin (t = 0),
 * as rayAABB does; a box with a NaN, or one at infinity, is never entered; a tree not built
 * over these boxes gives −1.
 * @param outHit receives `[t, x, y, z]`
 * @param origin the ray origin
 * @param direction the ray direction (t is in its units)
 * @param tree a tree from `buildBoxes` over these boxes
 * @param boxes `[cx, cy, cz, ex, ey, ez]` per box
 * @returns the nearest box's number, or −1
 */
export function raycastBoxes(
  outHit: vec4,
  origin: ReadonlyVec3,
  direction: ReadonlyVec3,
  tree: Tree,
  boxes: Float32Array,
): number {
  if (!fitsBoxes(tree, boxes)) return -1;
  const n = tree.itemCount;
  const ox = origin[0];
  const oy = origin[1];
  const oz = origin[2];
  const dx = direction[0];
  const dy = direction[1];
  const dz = direction[2];
  const R = rayQuery;
  R[0] = ox;
  R[1] = oy;
  R[2] = oz;
  R[3] = dx;
  R[4] = dy;
  R[5] = dz;
  rayBest[0] = Number.POSITIVE_INFINITY;
  rayBestBox = -1;
  const { nodes, links, items } = tree;
  let m = Math.max(Math.abs(ox), Math.abs(oy), Math.abs(oz));
  for (let k = 0; k < 24; k++) if (links[CHILD_WORDS + (k & 3)] !== EMPTY) m = Math.max(m, Math.abs(nodes[k]!));
  if (!(m <= 1e300) || !Number.isFinite(dx + dy + dz)) {
    // brute force: not finite
    for (let first = 0; first < items.length; first += 15) leafNearestBox(items, first, 15, boxes, n, R);
  } else {
    const w = WIDEN * m;
    for (let a = 0; a < 3; a++) {
      const o = R[a]!;
      const inv = 1 / R[3 + a]!;
      raySlab[3 * a] = inv;
      raySlab[3 * a + 1] = inv >= 0 ? o + w : o - w;
      raySlab[3 * a + 2] = inv >= 0 ? o - w : o + w;
      rayPlanes[a] = 4 * a + (inv >= 0 ? 0 : 12);
      rayPlanes[3 + a] = 4 * a + (inv >= 0 ? 12 : 0);
    }
    const count = nodes.length / NODE_WORDS;
    let sp = 0;
    rayStack[sp] = 0;
    rayStackNear[sp] = 0;
    sp++;
    let visits = 0;
    while (sp > 0) {
      sp--;
      if (rayStackNear[sp]! > rayBest[0]!) continue;
      const word = rayStack[sp]!;
      if (word < 0) {
        leafNearestBox(items, word & 0x7ffffff, (word >>> 27) & 15, boxes, n, R);
        continue;
      }
      if (++visits > count) break;
      const o = NODE_WORDS * word;
      let found = 0;
      for (let k = 0; k < 4; k++) {
        let near = 0;
        let far = Number.POSITIVE_INFINITY;
        for (let a = 0; a < 3; a++) {
          const t0 = (nodes[o + rayPlanes[a]! + k]! - raySlab[3 * a + 1]!) * raySlab[3 * a]!;
          const t1 = (nodes[o + rayPlanes[3 + a]! + k]! - raySlab[3 * a + 2]!) * raySlab[3 * a]!;
          // a NaN slab (0 · ∞ on the widened boundary) constrains nothing: either answer is right there
          if (t0 > near) near = t0;
          if (t1 < far) far = t1;
        }
        if (!(near <= far) || near > rayBest[0]!) continue;
        const c = links[o + CHILD_WORDS + k]! | 0;
        if (c === (EMPTY | 0) || (c >= 0 && !(c > word && c < count))) continue;
        let j = found++;
        while (j > 0 && rayNear[j - 1]! < near) {
          rayNear[j] = rayNear[j - 1]!;
          raySlots[j] = raySlots[j - 1]!;
          j--;
        }
        rayNear[j] = near;
        raySlots[j] = c;
      }
      if (sp + found > STACK) break;
      for (let j = 0; j < found; j++) {
        rayStack[sp] = raySlots[j]!;
        rayStackNear[sp] = rayNear[j]!;
        sp++;
      }
    }
  }
  if (rayBestBox < 0) return -1;
  const t = rayBest[0]!;
  outHit[0] = t;
  outHit[1] = ox + t * dx;
  outHit[2] = oy + t * dy;
  outHit[3] = oz + t * dz;
  return rayBestBox;
}
