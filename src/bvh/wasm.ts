/**
 * glmx/bvh on WebAssembly SIMD: a mesh and its tree resident in one wasm memory
 * ({@link placeMesh}), so that a ray costs its traversal and not the mesh's size. The queries of
 * src/bvh/ray.ts take this path when they are given the arrays `placeMesh` returned (the very
 * objects), and the JavaScript path otherwise; both give the same bits (src/bvh/traverse.wat says
 * why: the float64 triangle test is src/watertight.ts operation for operation, and the float32 box
 * test never rejects a box that holds a hit).
 *
 * The memory is made at its final size and never grows (growing detaches its ArrayBuffer, and in
 * V8 one detach slows every typed array from then on: src/batch.ts). Its layout (bytes):
 * 0 the mesh's header, 64 scratch, 128 the traversal stack, {@link RAYS} the rays of one call (up
 * to {@link RAY_CHUNK}), {@link HITS} their results, then {@link DATA} on: the positions, the
 * indices, the nodes and the items, each 16-byte aligned.
 * @module
 */
import { put, requestedBackend, span } from "../batch/backend.js";
import { planeScales } from "../box-tests.js";
import type { ReadonlyVec3, vec4 } from "../types.js";
import { kernelModule } from "./kernels.js";
import { BVH_FORMAT, BVH_VERSION, CHILD_WORDS, EMPTY, isTree, LEAF, NODE_WORDS, type Tree } from "./layout.js";
import { fitsMesh, type TriangleIndices } from "./mesh.js";

/** Rays per kernel call: the size of the ray and result areas. */
export const RAY_CHUNK = 256;
/** Byte address of the rays: RAY_CHUNK origins (three f64), then RAY_CHUNK directions. */
const RAYS = 4224;
/** Byte address of the results: 40 bytes a ray (t, u, v, w as f64; the triangle as i32). */
const HITS = 16512;
/** Byte address where the mesh's arrays start. */
const DATA = 27952;
/** The result's triangle for a ray the kernel leaves to JavaScript (not finite, or a scale float32 cannot hold). */
export const CAST_IN_JS = -2;

/** The exports of src/bvh/traverse.wat. */
interface Kernels {
  cast(count: number, tMax: number, any: number): number;
  refit(): void;
  copyTriangles(): void;
  closest(maxDistance: number): number;
  cullBoxes(n: number, mode: number, scaleN: number, scaleD: number): number;
}

/** Options of {@link placeMesh}. */
export interface PlaceOptions {
  /**
   * Also keep each triangle's three vertices in the tree's leaf order (36 bytes a triangle
   * more; `refit` keeps the copy current): a leaf's triangles are then read from consecutive
   * bytes rather than through the indices, which makes rays on meshes of a million triangles
   * about 1.2–1.4× faster (bench/bvh-wasm.mjs), and on 100k triangles about 1.1×. Default false.
   */
  leafTriangles?: boolean;
}

/** A mesh placed by {@link placeMesh}: its tree, positions and indices, views of one wasm memory. */
export interface ResidentMesh {
  /** The tree, in the wasm memory (a copy of the one given). */
  readonly tree: Tree;
  /** The positions, in the wasm memory: write moved vertices here (then `refit`). */
  readonly positions: Float32Array;
  /** The indices, in the wasm memory, of the type given (undefined for a mesh without indices). */
  readonly indices: TriangleIndices | undefined;
}

/** What the wasm path keeps of a resident mesh. */
interface Resident extends ResidentMesh {
  readonly kernels: Kernels;
  /** The rays' area: origins at 0 … 3·RAY_CHUNK, directions after. */
  readonly rays: Float64Array;
  /** The results' area, 5 f64 a ray (t, u, v, w, and the triangle's word). */
  readonly hits: Float64Array;
  /** The same bytes as i32: the triangle of ray i at 10 i + 8. */
  readonly hitTriangles: Int32Array;
}

/** Resident meshes by their memory's buffer. */
let residents: WeakMap<ArrayBufferLike, Resident> | null = null;

const align16 = (n: number): number => Math.ceil(n / 16) * 16;

/** The first `n` numbers of `a` (a typed array or any array of numbers) in a Float32Array of their own. */
function float32Prefix(a: ArrayLike<number>, n: number): Float32Array {
  const copy = new Float32Array(n);
  put(copy, span(a, 0, n), 0);
  return copy;
}

/**
 * Places a mesh and its tree in one WebAssembly memory of their own, made at its final size:
 * the queries given the returned `tree`, `positions` and `indices` (these very arrays) run on
 * wasm SIMD and copy nothing but their rays, with the same results as on the inputs. The inputs
 * are copied once and left alone. Write moved vertices into the returned `positions` (for
 * instance `batch.skinPoints(mesh.positions, bind, …)`), then `refit(mesh.tree, mesh.positions)`.
 * The memory is freed with the arrays (by the garbage collector). Where WebAssembly SIMD is
 * missing the arrays are ordinary copies and the queries take the JavaScript path.
 *
 * The returned tree is still a plain object of typed arrays, but its arrays are views of the
 * wasm memory, which cannot be transferred: send the tree `buildMesh` gave to a worker.
 * @param tree a tree from `buildMesh` over these positions and indices
 * @param positions packed vertex positions `[x0, y0, z0, x1, …]`
 * @param indices three vertex indices per triangle (as given to `buildMesh`)
 * @param options `leafTriangles` (default false): see {@link PlaceOptions}
 * @returns the resident tree, positions and indices
 * @throws RangeError if the tree was not built over positions and indices of these lengths, or
 *   the memory cannot be had (more than 4 GiB)
 */
export function placeMesh(
  tree: Tree,
  positions: Float32Array,
  indices?: TriangleIndices,
  options?: PlaceOptions,
): ResidentMesh {
  if (!fitsMesh(tree, positions, indices))
    throw new RangeError("bvh.placeMesh: the tree was not built over positions and indices of these lengths");
  const nv = tree.vertexCount;
  const m = kernelModule();
  if (m === null) {
    const copy = (buffer: ArrayBuffer): Tree => ({
      ...tree,
      nodes: new Float32Array(buffer),
      links: new Uint32Array(buffer),
      items: tree.items.slice(),
    });
    return {
      tree: copy(tree.nodes.slice().buffer),
      positions: float32Prefix(positions, 3 * nv),
      indices: indices?.slice(),
    };
  }
  const indexBytes = indices === undefined ? 0 : indices.BYTES_PER_ELEMENT;
  const positionsAt = DATA;
  const indicesAt = positionsAt + align16(12 * nv);
  const nodesAt = indicesAt + align16(indexBytes * (indices?.length ?? 0));
  const itemsAt = nodesAt + align16(tree.nodes.byteLength);
  const copyAt = itemsAt + align16(tree.items.byteLength);
  const end = options?.leafTriangles === true ? copyAt + align16(36 * tree.itemCount) : copyAt;
  const pages = Math.ceil(end / 65536);
  const memory = new WebAssembly.Memory({ initial: pages, maximum: pages });
  const kernels = new WebAssembly.Instance(m, { env: { memory } }).exports as unknown as Kernels;
  const buffer = memory.buffer;
  const p = new Float32Array(buffer, positionsAt, 3 * nv);
  put(p, span(positions, 0, 3 * nv), 0);
  let ix: TriangleIndices | undefined;
  if (indices !== undefined) {
    ix =
      indices instanceof Uint16Array
        ? new Uint16Array(buffer, indicesAt, indices.length)
        : new Uint32Array(buffer, indicesAt, indices.length);
    ix.set(indices);
  }
  const nodes = new Float32Array(buffer, nodesAt, tree.nodes.length);
  nodes.set(tree.nodes);
  const items = new Uint32Array(buffer, itemsAt, tree.items.length);
  items.set(tree.items);
  const placed: Tree = {
    format: BVH_FORMAT,
    version: BVH_VERSION,
    kind: tree.kind,
    nodes,
    links: new Uint32Array(buffer, nodesAt, tree.nodes.length),
    items,
    itemCount: tree.itemCount,
    vertexCount: tree.vertexCount,
  };
  const header = new Int32Array(buffer, 0, 10);
  header.set([
    positionsAt,
    indicesAt,
    indexBytes,
    nv,
    tree.itemCount,
    nodesAt,
    tree.nodes.length / NODE_WORDS,
    itemsAt,
    tree.items.length,
    end > copyAt ? copyAt : 0,
  ]);
  if (end > copyAt) kernels.copyTriangles();
  const r: Resident = {
    tree: placed,
    positions: p,
    indices: ix,
    kernels,
    rays: new Float64Array(buffer, RAYS, 6 * RAY_CHUNK),
    hits: new Float64Array(buffer, HITS, 5 * RAY_CHUNK),
    hitTriangles: new Int32Array(buffer, HITS, 10 * RAY_CHUNK),
  };
  if (residents === null) residents = new WeakMap();
  residents.set(buffer, r);
  return { tree: placed, positions: p, indices: ix };
}

/**
 * The resident mesh of exactly these arrays (those {@link placeMesh} returned), where the wasm
 * path takes the query: not under `batch.setBackend("js")`.
 */
export function residentOf(
  tree: Tree,
  positions: Float32Array,
  indices: TriangleIndices | undefined,
): Resident | undefined {
  if (residents === null) return undefined;
  const r = residents.get(positions.buffer);
  if (
    r === undefined ||
    r.positions !== positions ||
    r.indices !== indices ||
    r.tree.nodes !== tree.nodes ||
    r.tree.links !== tree.links ||
    r.tree.items !== tree.items ||
    requestedBackend() === "js"
  )
    return undefined;
  return r;
}

/**
 * The nearest hit of one ray on a resident mesh, as `raycast`: writes `[t, u, v, w]` and returns
 * the triangle, or returns −1 (writing nothing), or {@link CAST_IN_JS} for a ray the caller must
 * cast in JavaScript.
 */
export function raycastResident(
  r: Resident,
  outHit: vec4,
  origin: ReadonlyVec3,
  direction: ReadonlyVec3,
  tMax: number,
): number {
  const q = r.rays;
  q[0] = origin[0];
  q[1] = origin[1];
  q[2] = origin[2];
  q[3 * RAY_CHUNK] = direction[0];
  q[3 * RAY_CHUNK + 1] = direction[1];
  q[3 * RAY_CHUNK + 2] = direction[2];
  r.kernels.cast(1, tMax, 0);
  const tri = r.hitTriangles[8]!;
  if (tri >= 0) {
    const h = r.hits;
    outHit[0] = h[0]!;
    outHit[1] = h[1]!;
    outHit[2] = h[2]!;
    outHit[3] = h[3]!;
  }
  return tri;
}

/**
 * Whether one ray hits a resident mesh within tMax, as `raycastAny`: 1 or 0, or
 * {@link CAST_IN_JS} for a ray the caller must cast in JavaScript.
 */
export function raycastAnyResident(r: Resident, origin: ReadonlyVec3, direction: ReadonlyVec3, tMax: number): number {
  const q = r.rays;
  q[0] = origin[0];
  q[1] = origin[1];
  q[2] = origin[2];
  q[3 * RAY_CHUNK] = direction[0];
  q[3 * RAY_CHUNK + 1] = direction[1];
  q[3 * RAY_CHUNK + 2] = direction[2];
  r.kernels.cast(1, tMax, 1);
  const tri = r.hitTriangles[8]!;
  return tri >= 0 ? 1 : tri === CAST_IN_JS ? CAST_IN_JS : 0;
}

/**
 * Rays `first … first + count − 1` of `origins` and `directions` (three numbers each) on a
 * resident mesh, at most {@link RAY_CHUNK}: nearest hits (`any` 0) or any hits within tMax (`any`
 * 1) into the result area. The caller reads them with {@link resultTriangle} and {@link results}.
 */
export function castResident(
  r: Resident,
  origins: ArrayLike<number> & { subarray?: unknown },
  directions: ArrayLike<number>,
  first: number,
  count: number,
  tMax: number,
  any: number,
): void {
  const q = r.rays;
  const o = 3 * first;
  if (ArrayBuffer.isView(origins) && ArrayBuffer.isView(directions)) {
    q.set((origins as Float32Array | Float64Array).subarray(o, o + 3 * count));
    q.set((directions as Float32Array | Float64Array).subarray(o, o + 3 * count), 3 * RAY_CHUNK);
  } else {
    for (let k = 0; k < 3 * count; k++) {
      q[k] = origins[o + k]!;
      q[3 * RAY_CHUNK + k] = directions[o + k]!;
    }
  }
  r.kernels.cast(count, tMax, any);
}

/** The triangle of result `i` of the last {@link castResident} (−1 none, {@link CAST_IN_JS}). */
export function resultTriangle(r: Resident, i: number): number {
  return r.hitTriangles[10 * i + 8]!;
}

/** The f64 results (t, u, v, w at 5 i … 5 i + 3) of the last {@link castResident}. */
export function results(r: Resident): Float64Array {
  return r.hits;
}

const rayOrigin = /* @__PURE__ */ new Float64Array(3);
const rayDirection = /* @__PURE__ */ new Float64Array(3);
const rayHit = /* @__PURE__ */ new Float64Array(4);

/**
 * `raycastMany` on a resident mesh: RAY_CHUNK rays a kernel call, the results copied out (`[t,
 * u, v, w]` only for hits, the triangle or −1 for every ray); a ray left to JavaScript is cast by
 * `single` (`raycast` itself, whose wasm path then leaves it to its js path). Returns how many hit.
 */
export function raycastManyResident(
  r: Resident,
  outHits: Float32Array | Float64Array,
  outTriangles: Int32Array,
  origins: Float32Array | Float64Array,
  directions: Float32Array | Float64Array,
  n: number,
  single: (out: vec4, o: ReadonlyVec3, d: ReadonlyVec3, tree: Tree, p: Float32Array, i?: TriangleIndices) => number,
): number {
  const h = r.hits;
  const tris = r.hitTriangles;
  let hits = 0;
  for (let first = 0; first < n; first += RAY_CHUNK) {
    const count = Math.min(RAY_CHUNK, n - first);
    castResident(r, origins, directions, first, count, Number.POSITIVE_INFINITY, 0);
    for (let i = 0; i < count; i++) {
      const ray = first + i;
      let tri = tris[10 * i + 8]!;
      if (tri === CAST_IN_JS) {
        for (let k = 0; k < 3; k++) {
          rayOrigin[k] = origins[3 * ray + k]!;
          rayDirection[k] = directions[3 * ray + k]!;
        }
        tri = single(rayHit, rayOrigin, rayDirection, r.tree, r.positions, r.indices);
        if (tri >= 0) for (let k = 0; k < 4; k++) outHits[4 * ray + k] = rayHit[k]!;
      } else if (tri >= 0) {
        outHits[4 * ray] = h[5 * i]!;
        outHits[4 * ray + 1] = h[5 * i + 1]!;
        outHits[4 * ray + 2] = h[5 * i + 2]!;
        outHits[4 * ray + 3] = h[5 * i + 3]!;
      }
      outTriangles[ray] = tri;
      if (tri >= 0) hits++;
    }
  }
  return hits;
}

/**
 * `refit` on a resident mesh: every box recomputed from the resident positions, children before
 * parents, by the wasm kernel (the exact float32 bounds, as `buildMesh` gives them; triangles with
 * an index past the vertices or a NaN coordinate left out).
 */
export function refitResident(r: Resident): boolean {
  r.kernels.refit();
  return true;
}

/**
 * `closestPoint` on a resident mesh: writes `[x, y, z, distance]` and returns the triangle, or
 * returns −1 (writing nothing) when none is within maxDistance, or {@link CAST_IN_JS} for a
 * point the caller must answer in JavaScript (not finite, or a scale float32 cannot hold).
 */
export function closestResident(r: Resident, out: vec4, point: ReadonlyVec3, maxDistance: number): number {
  const q = r.rays;
  q[0] = point[0];
  q[1] = point[1];
  q[2] = point[2];
  const tri = r.kernels.closest(maxDistance);
  if (tri < 0) return tri;
  const h = r.hits;
  const distance = Math.sqrt(h[0]!);
  if (!(distance <= maxDistance)) return -1;
  out[0] = h[1]!;
  out[1] = h[2]!;
  out[2] = h[3]!;
  out[3] = distance;
  return tri;
}

// --- box trees ---

/** Boxes placed by {@link placeBoxes}: their tree and boxes, views of one wasm memory. */
export interface ResidentBoxes {
  /** The tree, in the wasm memory (a copy of the one given). */
  readonly tree: Tree;
  /** The boxes `[cx, cy, cz, ex, ey, ez]`, in the wasm memory: write moved boxes here (then `refitBoxes`). */
  readonly boxes: Float32Array;
}

/** What the wasm path keeps of resident boxes. */
interface BoxResident extends ResidentBoxes {
  readonly kernels: Kernels;
  /** The planes' area: 24 f64. */
  readonly planes: Float64Array;
  /** The kernel's flags, a byte a box. */
  readonly flags: Uint8Array;
  /** Mode 0's counts (src/bvh/traverse.wat, cullBoxes): boxes in accepted, in culled subtrees. */
  readonly counts: Int32Array;
  /** Whether every box is in exactly one leaf reached once from the root (a tree src/bvh/build.ts built), which mode 2 needs. */
  readonly whole: boolean;
}

let boxResidents: WeakMap<ArrayBufferLike, BoxResident> | null = null;

/**
 * Places a box tree and its boxes in one WebAssembly memory of their own, made at its final size:
 * `cullBoxes` given the returned `tree` and `boxes` (these very arrays) runs on wasm SIMD, with
 * the same 0s and 1s as on the inputs. As {@link placeMesh}: the inputs are copied once and left
 * alone, moved boxes are written into the returned `boxes` (then `refitBoxes`), the tree stays a
 * plain object of typed arrays (but send the one `buildBoxes` gave to a worker), and where
 * WebAssembly SIMD is missing the arrays are ordinary copies.
 * @param tree a tree from `buildBoxes` over these boxes
 * @param boxes `[cx, cy, cz, ex, ey, ez]` per box
 * @returns the resident tree and boxes
 * @throws RangeError if the tree is not a box tree over at most these boxes, or the memory
 *   cannot be had (more than 4 GiB)
 */
export function placeBoxes(tree: Tree, boxes: Float32Array): ResidentBoxes {
  if (!(isTree(tree, "boxes") && boxes.length >= 6 * tree.itemCount))
    throw new RangeError("bvh.placeBoxes: the tree is not a box tree over these boxes");
  const n = tree.itemCount;
  const m = kernelModule();
  if (m === null) {
    const nodes = tree.nodes.slice();
    return {
      tree: { ...tree, nodes, links: new Uint32Array(nodes.buffer), items: tree.items.slice() },
      boxes: float32Prefix(boxes, 6 * n),
    };
  }
  const boxesAt = DATA;
  const nodesAt = boxesAt + align16(24 * n);
  const itemsAt = nodesAt + align16(tree.nodes.byteLength);
  const flagsAt = itemsAt + align16(tree.items.byteLength);
  const sizesAt = flagsAt + align16(n);
  const nodeCount = tree.nodes.length / NODE_WORDS;
  const end = sizesAt + align16(4 * nodeCount);
  const pages = Math.max(1, Math.ceil(end / 65536));
  const memory = new WebAssembly.Memory({ initial: pages, maximum: pages });
  const kernels = new WebAssembly.Instance(m, { env: { memory } }).exports as unknown as Kernels;
  const buffer = memory.buffer;
  const b = new Float32Array(buffer, boxesAt, 6 * n);
  put(b, span(boxes, 0, 6 * n), 0);
  const nodes = new Float32Array(buffer, nodesAt, tree.nodes.length);
  nodes.set(tree.nodes);
  const items = new Uint32Array(buffer, itemsAt, n);
  items.set(tree.items);
  const placed: Tree = {
    format: BVH_FORMAT,
    version: BVH_VERSION,
    kind: "boxes",
    nodes,
    links: new Uint32Array(buffer, nodesAt, tree.nodes.length),
    items,
    itemCount: n,
    vertexCount: 0,
  };
  const header = new Int32Array(buffer, 0, 12);
  header.set([boxesAt, 0, 0, 0, 0, nodesAt, nodeCount, itemsAt, n, 0, flagsAt, sizesAt]);
  const whole = subtreeSizes(tree, new Int32Array(buffer, sizesAt, nodeCount));
  const r: BoxResident = {
    tree: placed,
    boxes: b,
    kernels,
    planes: new Float64Array(buffer, RAYS, 24),
    flags: new Uint8Array(buffer, flagsAt, n),
    counts: new Int32Array(buffer, 96, 2),
    whole,
  };
  if (boxResidents === null) boxResidents = new WeakMap();
  boxResidents.set(buffer, r);
  return { tree: placed, boxes: b };
}

/** The resident boxes of exactly these arrays (those {@link placeBoxes} returned), not under `batch.setBackend("js")`. */
export function residentBoxesOf(tree: Tree, boxes: Float32Array): BoxResident | undefined {
  if (boxResidents === null) return undefined;
  const r = boxResidents.get(boxes.buffer);
  if (
    r === undefined ||
    r.boxes !== boxes ||
    r.tree.nodes !== tree.nodes ||
    r.tree.links !== tree.links ||
    r.tree.items !== tree.items ||
    requestedBackend() === "js"
  )
    return undefined;
  return r;
}

/**
 * `cullBoxes` on resident boxes: the flags of the first `outVisible.length` boxes (at most all)
 * into `outVisible`; returns how many are visible.
 */
export function cullBoxesResident(r: BoxResident, outVisible: Uint8Array, planes: ArrayLike<number>): number {
  const n = Math.min(outVisible.length, r.tree.itemCount);
  const p = r.planes;
  for (let k = 0; k < 24; k++) p[k] = planes[k] as number;
  const [N, D] = planeScales(planes);
  // a view that keeps most boxes writes the 0s of the culled ones into flags of 1s (mode 2), the
  // others the 1s of the kept ones into 0s (mode 1): the scattered writes are the fewer ones
  let mode = 1;
  if (r.whole && n > 0) {
    r.kernels.cullBoxes(n, 0, N, D);
    if (r.counts[0]! > r.counts[1]!) mode = 2;
  }
  const visible = mode === 2 ? n - r.kernels.cullBoxes(n, 2, N, D) : r.kernels.cullBoxes(n, 1, N, D);
  if (n > 0) outVisible.set(n === r.flags.length ? r.flags : r.flags.subarray(0, n));
  return visible;
}

/**
 * Each node's number of boxes below it into `sizes`; returns whether every box is in exactly one
 * leaf that the root reaches once (links leading down, leaves within the items, the items each
 * box once).
 */
function subtreeSizes(tree: Tree, sizes: Int32Array): boolean {
  const { links, items, itemCount } = tree;
  const count = sizes.length;
  const parents = new Int32Array(count).fill(-1);
  let whole = true;
  for (let node = count - 1; node >= 0; node--) {
    let size = 0;
    for (let k = 0; k < 4; k++) {
      const w = links[NODE_WORDS * node + CHILD_WORDS + k]!;
      if (w === EMPTY) continue;
      if (w >= LEAF) {
        const first = w & 0x7ffffff;
        const c = (w >>> 27) & 15;
        if (first + c > itemCount) whole = false;
        size += c;
      } else if (w > node && w < count && parents[w] === -1) {
        parents[w] = node;
        size += sizes[w]!;
      } else whole = false;
    }
    sizes[node] = size;
  }
  for (let node = 1; node < count; node++) if (parents[node] === -1) whole = false;
  if (!whole || sizes[0] !== itemCount) return false;
  const seen = new Uint8Array(itemCount);
  for (let i = 0; i < itemCount; i++) {
    const b = items[i]!;
    if (b >= itemCount || seen[b]) return false;
    seen[b] = 1;
  }
  return true;
}
