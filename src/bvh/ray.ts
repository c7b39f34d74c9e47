/**
 * Rays against a triangle tree: `raycast` (nearest hit), `raycastAny` (any hit within tMax) and
 * `raycastMany`. Each triangle is tested by src/watertight.ts, the code of `batch.raycastMesh`'s
 * js backend, so the triangle, t and weights are brute force's bit for bit; the traversal only
 * has to reach every triangle brute force could report, and it does:
 *
 * - a reported hit means the ray's sheared origin lies in the triangle's sheared vertices, each
 *   rounded once (src/watertight.ts), so the ray's line passes within 2⁻⁵⁰·M of the triangle,
 *   M the largest coordinate of the mesh and the origin (its "scale");
 * - the box test widens every box by `2⁻⁴⁰·M` on each side before a float64 slab test (Ize,
 *   "Robust BVH ray traversal", JCGT 2(2), 2013: the slab test then never rejects a box the exact
 *   line meets), with zero direction components through ±∞ slopes (a NaN slab, from 0 · ∞, is
 *   no constraint);
 * - a box is passed over for t only by its slab on the major axis (the one the ray is sheared
 *   onto): a triangle's t is a weighted mean of its vertices' distances along that axis, so it
 *   lies in the box's range there, where the entry point of a thin triangle seen edge-on need not;
 * - a ray that is not finite, or a scale outside 1e-100 … 1e140 (where products would under- or
 *   overflow), is cast at every triangle in order: brute force itself, with no copy.
 *
 * Ties: the lowest triangle number among equal t, as brute force's order gives.
 * @module
 */
import type { ReadonlyVec3, vec4 } from "../types.js";
import { hitWeights, ray, shearedHit, shearRay } from "../watertight.js";
import { CHILD_WORDS, NODE_WORDS, type Tree } from "./layout.js";
import { fitsMesh, type TriangleIndices } from "./mesh.js";

/** The box widening, relative to the ray's scale: 2⁻⁴⁰, far above the 2⁻⁵⁰ the triangle test can stray. */
const WIDEN = 2 ** -40;
/** The scale range where the edge functions' products neither under- nor overflow. */
const SCALE_MIN = 1e-100;
const SCALE_MAX = 1e140;
/** Stack entries: three per level of a 4-wide tree (the builder's depth is at most 75) and room to spare. */
const STACK = 512;

/** The traversal's stack: child words (a leaf's is negative as an int32) and their entry t. */
const stackWords = /* @__PURE__ */ new Int32Array(STACK);
const stackNear = /* @__PURE__ */ new Float64Array(STACK);
/** One node's slots that the ray enters, sorted farthest first. */
const slotWords = /* @__PURE__ */ new Int32Array(4);
const slotNear = /* @__PURE__ */ new Float64Array(4);
const slotOrder = /* @__PURE__ */ new Float64Array(4);
/**
 * Per-ray box test constants for the axes kx, ky, kz: the inverse direction, the widened origin
 * to subtract from a box's near plane, and from its far plane; and the word offsets in a node of
 * each axis's near planes, then of its far planes.
 */
const slab = /* @__PURE__ */ new Float64Array(9);
const planes = /* @__PURE__ */ new Int32Array(6);
/** The query's tMax (a typed array: a number argument of a function V8 does not inline would be boxed at each call). */
const limit = /* @__PURE__ */ new Float64Array(1);
/** Whether the query is for any hit (the first found within tMax ends it). */
let anyHit = false;
/** The nearest hit so far: `[t, u, v, w]`, and its triangle (or −1). */
const best = /* @__PURE__ */ new Float64Array(4);
let bestTriangle = -1;

/**
 * The largest magnitude of the tree's root box and the origin, over the three axes: a bound on
 * every vertex coordinate relative to the origin (NaN or ∞ for a mesh with infinite vertices).
 */
function rayScale(nodes: Float32Array, ox: number, oy: number, oz: number): number {
  let m = 0;
  for (let a = 0; a < 3; a++) {
    const o = a === 0 ? ox : a === 1 ? oy : oz;
    let lo = Number.POSITIVE_INFINITY;
    let hi = Number.NEGATIVE_INFINITY;
    for (let k = 0; k < 4; k++) {
      const l = nodes[4 * a + k]!;
      const h = nodes[12 + 4 * a + k]!;
      if (l < lo) lo = l;
      if (h > hi) hi = h;
    }
    // an empty root (no triangle can be hit) leaves the scale to the origin
    const s = lo <= hi ? Math.abs(o) + Math.max(Math.abs(lo), Math.abs(hi)) : Math.abs(o);
    if (!(s <= m)) m = s;
  }
  return m;
}

/**
 * Sets up the box test for the ray, its axes in the sheared order (kx, ky, then the major axis
 * kz); returns false where the ray must be cast by brute force (not finite, or a scale outside
 * the safe range).
 */
function setSlabs(
  nodes: Float32Array,
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
): boolean {
  if (!(Number.isFinite(ox) && Number.isFinite(oy) && Number.isFinite(oz))) return false;
  if (!(Number.isFinite(dx) && Number.isFinite(dy) && Number.isFinite(dz))) return false;
  const m = rayScale(nodes, ox, oy, oz);
  if (!(m >= SCALE_MIN && m <= SCALE_MAX)) return false;
  const w = WIDEN * m;
  for (let lane = 0; lane < 3; lane++) {
    const axis = ray[lane]! | 0;
    const o = axis === 0 ? ox : axis === 1 ? oy : oz;
    const inv = 1 / (axis === 0 ? dx : axis === 1 ? dy : dz);
    slab[lane] = inv;
    // the widened box's min plane min − w is at t = (min − (o + w)) · inv, its max plane max + w
    // at (max − (o − w)) · inv; the near plane is the min one where inv ≥ 0
    slab[3 + lane] = inv >= 0 ? o + w : o - w;
    slab[6 + lane] = inv >= 0 ? o - w : o + w;
    planes[lane] = 4 * axis + (inv >= 0 ? 0 : 12);
    planes[3 + lane] = 4 * axis + (inv >= 0 ? 12 : 0);
  }
  return true;
}

/** Tests triangles `items[first … first + count)`, keeping the nearest in `best`. */
function leafNearest(
  items: Uint32Array,
  first: number,
  count: number,
  positions: Float32Array,
  indices: TriangleIndices | undefined,
  nv: number,
  nt: number,
): void {
  const p = positions;
  const kx = ray[0]! | 0;
  const ky = ray[1]! | 0;
  const kz = ray[2]! | 0;
  const sx = ray[3]!;
  const sy = ray[4]!;
  const sz = ray[5]!;
  const ox = ray[6]!;
  const oy = ray[7]!;
  const oz = ray[8]!;
  const end = Math.min(first + count, items.length);
  for (let k = first; k < end; k++) {
    const tri = items[k]!;
    if (tri >= nt) continue;
    const ia = 3 * (indices === undefined ? 3 * tri : indices[3 * tri]!);
    const ib = 3 * (indices === undefined ? 3 * tri + 1 : indices[3 * tri + 1]!);
    const ic = 3 * (indices === undefined ? 3 * tri + 2 : indices[3 * tri + 2]!);
    if (ia >= 3 * nv || ib >= 3 * nv || ic >= 3 * nv) continue;
    const az = p[ia + kz]! - oz;
    const bz = p[ib + kz]! - oz;
    const cz = p[ic + kz]! - oz;
    const t = shearedHit(
      p[ia + kx]! - ox - sx * az,
      p[ia + ky]! - oy - sy * az,
      az,
      p[ib + kx]! - ox - sx * bz,
      p[ib + ky]! - oy - sy * bz,
      bz,
      p[ic + kx]! - ox - sx * cz,
      p[ic + ky]! - oy - sy * cz,
      cz,
      sz,
    );
    if (t >= 0 && t <= limit[0]! && (t < best[0]! || (t === best[0]! && tri < bestTriangle))) {
      best[0] = t;
      best[1] = hitWeights[0]!;
      best[2] = hitWeights[1]!;
      best[3] = hitWeights[2]!;
      bestTriangle = tri;
      if (anyHit) return;
    }
  }
}

/** Brute force over every triangle, for the rays the traversal does not take. */
function bruteNearest(positions: Float32Array, indices: TriangleIndices | undefined, nt: number): void {
  const nv = Math.floor(positions.length / 3);
  const all = allItems(nt);
  for (let first = 0; first < nt; first += 4096)
    leafNearest(all, first, Math.min(4096, nt - first), positions, indices, nv, nt);
}

let identity: Uint32Array | null = null;
/** 0, 1, 2, … (at least n of them), for brute force through the leaf loop. */
function allItems(n: number): Uint32Array {
  if (identity === null || identity.length < n) {
    identity = new Uint32Array(Math.max(n, 1024));
    for (let i = 0; i < identity.length; i++) identity[i] = i;
  }
  return identity;
}

/**
 * Depth-first traversal for the nearest hit: at each node the four boxes are tested, the ones
 * entered pushed farthest first, so that the nearest (a leaf or a node) is visited next; a popped
 * entry whose box starts (on the major axis) beyond the nearest hit so far is passed over.
 */
function traverseNearest(tree: Tree, positions: Float32Array, indices: TriangleIndices | undefined, nt: number): void {
  const tMax = limit[0]!;
  const nodes = tree.nodes;
  const links = tree.links;
  const items = tree.items;
  const nodeCount = nodes.length / NODE_WORDS;
  const nv = Math.floor(positions.length / 3);
  const ia = slab[0]!;
  const ib = slab[1]!;
  const ic = slab[2]!;
  const na = slab[3]!;
  const nb = slab[4]!;
  const nc = slab[5]!;
  const fa = slab[6]!;
  const fb = slab[7]!;
  const fc = slab[8]!;
  const pna = planes[0]!;
  const pnb = planes[1]!;
  const pnc = planes[2]!;
  const pfa = planes[3]!;
  const pfb = planes[4]!;
  const pfc = planes[5]!;
  let sp = 0;
  stackWords[sp] = 0;
  stackNear[sp] = Number.NEGATIVE_INFINITY;
  sp++;
  let visits = 0;
  while (sp > 0) {
    sp--;
    if (stackNear[sp]! > best[0]!) continue;
    const word = stackWords[sp]!;
    if (word < 0) {
      leafNearest(items, word & 0x7ffffff, (word >>> 27) & 15, positions, indices, nv, nt);
      if (anyHit && bestTriangle >= 0) return;
      continue;
    }
    // a tree whose links do not lead down (not one this module built) ends the query
    if (++visits > nodeCount) break;
    const o = NODE_WORDS * word;
    const zn = o + pnc;
    const zf = o + pfc;
    const an = o + pna;
    const af = o + pfa;
    const bn = o + pnb;
    const bf = o + pfb;
    const bestT = Math.min(best[0]!, tMax);
    // the slots entered, sorted by their entry t, farthest first
    let n = 0;
    for (let k = 0; k < 4; k++) {
      // the major axis first: its slab bounds the t of every triangle inside
      const zNear = (nodes[zn + k]! - nc) * ic;
      if (zNear > bestT) continue;
      const zFar = (nodes[zf + k]! - fc) * ic;
      if (zFar < 0) continue;
      // the line's interval in the widened box (a NaN slab, from 0 · ∞ on the widened box's
      // boundary, is at least 2⁻⁴⁰·M from any hit: either answer is right)
      const a = (nodes[an + k]! - na) * ia;
      const b = (nodes[af + k]! - fa) * ia;
      const c = (nodes[bn + k]! - nb) * ib;
      const d = (nodes[bf + k]! - fb) * ib;
      let near = zNear;
      if (a > near) near = a;
      if (c > near) near = c;
      let far = zFar;
      if (b < far) far = b;
      if (d < far) far = d;
      if (near > far) continue;
      const w = links[o + CHILD_WORDS + k]! | 0;
      // a link that does not lead down is dropped
      if (w >= 0 && !(w > word && w < nodeCount)) continue;
      // sorted by the entry t (the nearest box is likely to hold the nearest hit), kept with the
      // major axis's bound that the popped entry is checked against
      let j = n++;
      while (j > 0 && slotOrder[j - 1]! < near) {
        slotOrder[j] = slotOrder[j - 1]!;
        slotNear[j] = slotNear[j - 1]!;
        slotWords[j] = slotWords[j - 1]!;
        j--;
      }
      slotOrder[j] = near;
      slotNear[j] = zNear;
      slotWords[j] = w;
    }
    if (sp + n > STACK) break;
    for (let j = 0; j < n; j++) {
      stackWords[sp] = slotWords[j]!;
      stackNear[sp] = slotNear[j]!;
      sp++;
    }
  }
}

/**
 * Casts the ray into `best` / `bestTriangle` (reset first), for a tree already checked against
 * the positions; `any`: stop at the first hit within tMax. False if the direction gives no ray.
 */
function cast(
  ox: number,
  oy: number,
  oz: number,
  dx: number,
  dy: number,
  dz: number,
  tree: Tree,
  positions: Float32Array,
  indices: TriangleIndices | undefined,
  nt: number,
  tMax: number,
  any: boolean,
): boolean {
  best[0] = Number.POSITIVE_INFINITY;
  bestTriangle = -1;
  limit[0] = tMax;
  anyHit = any;
  if (!shearRay(ox, oy, oz, dx, dy, dz)) return false;
  if (setSlabs(tree.nodes, ox, oy, oz, dx, dy, dz)) traverseNearest(tree, positions, indices, nt);
  else bruteNearest(positions, indices, nt);
  return true;
}

/**
 * The nearest hit of the ray `origin + t · direction` (0 ≤ t ≤ tMax) on the mesh the tree was
 * built over: writes `[t, u, v, w]` into `outHit` (u, v, w the weights of the triangle's three
 * vertices in index order) and returns the triangle's number, or returns −1 and writes nothing.
 * Exactly `batch.raycastMesh`'s hit on its js backend (the same triangle, t and weights; the
 * lowest triangle number among equal t), found through the tree. Both facings are hit.
 *
 * Degenerate input: a zero or NaN direction gives −1; degenerate triangles, a triangle with an
 * index past the positions' end or a NaN coordinate are never hit. A tree that was not built
 * over positions with this many vertices and this many triangles (see `refit`) gives −1. A ray
 * that is not finite is cast at every triangle (brute force, as slow).
 * @param outHit receives `[t, u, v, w]`
 * @param origin the ray origin
 * @param direction the ray direction (need not be unit; t is in its units)
 * @param tree a tree from `buildMesh` over these positions and indices
 * @param positions packed vertex positions `[x0, y0, z0, x1, …]`
 * @param indices three vertex indices per triangle (as given to `buildMesh`)
 * @param tMax the farthest t that counts (default +∞)
 * @returns the hit triangle's number, or −1
 */
export function raycast(
  outHit: vec4,
  origin: ReadonlyVec3,
  direction: ReadonlyVec3,
  tree: Tree,
  positions: Float32Array,
  indices?: TriangleIndices,
  tMax: number = Number.POSITIVE_INFINITY,
): number {
  if (!fitsMesh(tree, positions, indices)) return -1;
  const nt = tree.itemCount;
  cast(
    origin[0],
    origin[1],
    origin[2],
    direction[0],
    direction[1],
    direction[2],
    tree,
    positions,
    indices,
    nt,
    tMax,
    false,
  );
  if (bestTriangle < 0) return -1;
  outHit[0] = best[0]!;
  outHit[1] = best[1]!;
  outHit[2] = best[2]!;
  outHit[3] = best[3]!;
  return bestTriangle;
}

/**
 * Whether the ray `origin + t · direction` hits the mesh at some 0 ≤ t ≤ tMax (shadow and
 * occlusion rays): the traversal stops at the first hit found, in no particular order. True
 * exactly when `raycast` with the same tMax finds a hit.
 *
 * Degenerate input: as {@link raycast} (false where it gives −1); a NaN tMax gives false.
 * @param origin the ray origin
 * @param direction the ray direction (t is in its units)
 * @param tree a tree from `buildMesh` over these positions and indices
 * @param positions packed vertex positions
 * @param indices three vertex indices per triangle (as given to `buildMesh`)
 * @param tMax the farthest t that counts (the distance to the light, in direction units; default +∞)
 * @returns whether a triangle is hit within tMax
 */
export function raycastAny(
  origin: ReadonlyVec3,
  direction: ReadonlyVec3,
  tree: Tree,
  positions: Float32Array,
  indices?: TriangleIndices,
  tMax: number = Number.POSITIVE_INFINITY,
): boolean {
  if (!fitsMesh(tree, positions, indices)) return false;
  cast(
    origin[0],
    origin[1],
    origin[2],
    direction[0],
    direction[1],
    direction[2],
    tree,
    positions,
    indices,
    tree.itemCount,
    tMax,
    true,
  );
  return bestTriangle >= 0;
}

/**
 * The nearest hits of many rays, each as {@link raycast} gives it: ray `i` from
 * `origins[3i … 3i + 2]` along `directions[3i … 3i + 2]` writes `[t, u, v, w]` into
 * `outHits[4i … 4i + 3]` and its triangle into `outTriangles[i]`, or −1 there (and nothing into
 * outHits) where it hits nothing. The rays are those that fit in all four arrays.
 *
 * Degenerate input: per ray as {@link raycast}; a tree not built over these positions gives −1
 * for every ray (and 0).
 * @param outHits receives `[t, u, v, w]` per ray that hits
 * @param outTriangles receives the hit triangle's number per ray, or −1
 * @param origins packed ray origins
 * @param directions packed ray directions
 * @param tree a tree from `buildMesh` over these positions and indices
 * @param positions packed vertex positions
 * @param indices three vertex indices per triangle (as given to `buildMesh`)
 * @returns how many rays hit
 */
export function raycastMany(
  outHits: Float32Array | Float64Array,
  outTriangles: Int32Array,
  origins: Float32Array | Float64Array,
  directions: Float32Array | Float64Array,
  tree: Tree,
  positions: Float32Array,
  indices?: TriangleIndices,
): number {
  const n = Math.min(
    Math.floor(origins.length / 3),
    Math.floor(directions.length / 3),
    Math.floor(outHits.length / 4),
    outTriangles.length,
  );
  if (!fitsMesh(tree, positions, indices)) {
    outTriangles.fill(-1, 0, Math.max(n, 0));
    return 0;
  }
  const nt = tree.itemCount;
  let hits = 0;
  for (let r = 0; r < n; r++) {
    cast(
      origins[3 * r]!,
      origins[3 * r + 1]!,
      origins[3 * r + 2]!,
      directions[3 * r]!,
      directions[3 * r + 1]!,
      directions[3 * r + 2]!,
      tree,
      positions,
      indices,
      nt,
      Number.POSITIVE_INFINITY,
      false,
    );
    outTriangles[r] = bestTriangle;
    if (bestTriangle >= 0) {
      outHits[4 * r] = best[0]!;
      outHits[4 * r + 1] = best[1]!;
      outHits[4 * r + 2] = best[2]!;
      outHits[4 * r + 3] = best[3]!;
      hits++;
    }
  }
  return hits;
}
