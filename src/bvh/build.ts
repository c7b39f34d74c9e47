/**
 * Building a tree (src/bvh/layout.ts) from item bounds: a binary tree by binned SAH (Wald, "On
 * fast construction of SAH-based bounding volume hierarchies", 2007) or by centre splits, then
 * collapsed to 4-wide nodes. Shared by `buildMesh` (triangles) and `buildBoxes`.
 * @module
 */
import { requestedBackend } from "../batch/backend.js";
import { kernelModule } from "./kernels.js";
import {
  allocateNodes,
  BVH_FORMAT,
  BVH_VERSION,
  CHILD_WORDS,
  EMPTY,
  leafWord,
  MAX_ITEMS,
  MAX_LEAF_SIZE,
  NODE_WORDS,
  type Tree,
  type TreeKind,
} from "./layout.js";

/** Options of `buildMesh` and `buildBoxes`. */
export interface BuildOptions {
  /**
   * The largest leaf, 1 to 15 (default 9: see docs/bvh.md): a node of more items is split in
   * two, so leaves hold between about half of it and all of it.
   */
  leafSize?: number;
  /**
   * `"sah"` (default): binned surface-area heuristic; `"center"`: split each node at the middle
   * of its longest axis (a faster build, a tree that costs more per ray).
   */
  strategy?: "sah" | "center";
}

/** The default largest leaf (see docs/bvh.md: memory per triangle and ray cost, measured). */
export const DEFAULT_LEAF_SIZE = 9;

/** Bins per node of the SAH build. */
const BINS = 16;
/** From this many items on, a node is binned on its longest axis only (below, on all three). */
const ONE_AXIS_FROM = 128;
/** Beyond this depth a node is split at its median: a bound on the build's work for any input. */
const MAX_DEPTH = 48;

/** Words per item in the build's scratch: the minimum (three float32), the item number, the maximum, one spare. */
const STRIDE = 8;
/** Words per node of the binary tree's bounds: `[minX, minY, minZ, 0, maxX, maxY, maxZ, 0]`, as the items'. */
const BOUNDS_WORDS = 8;

/**
 * Item bounds for the builder: {@link STRIDE} words per item, `[minX, minY, minZ, item, maxX,
 * maxY, maxZ, 0]` (item through the Int32 view; so each bound is one f32x4 for src/bvh/build.wat).
 * An item that can never be hit has the empty box.
 */
export interface ItemBounds {
  readonly f: Float32Array;
  readonly i: Int32Array;
  readonly count: number;
  /** The wasm build's memory the items are in (src/bvh/build.wat's layout), or null: the JavaScript build. */
  readonly wasm: WasmBuild | null;
}

/** A wasm build: its memory and kernels, and where the binary tree goes (byte addresses). */
export interface WasmBuild {
  /** The build's WebAssembly.Memory (typed by what is read of it: its declaration names no WebAssembly type). */
  readonly memory: { readonly buffer: ArrayBuffer };
  readonly kernels: BuildKernels;
  readonly capacity: number;
  readonly bounds: number;
  readonly left: number;
  readonly right: number;
  readonly start: number;
  readonly count: number;
  /** Where the caller's extra bytes start. */
  readonly extra: number;
}

/** The exports of src/bvh/build.wat. */
export interface BuildKernels {
  buildBinary(
    n: number,
    leafSize: number,
    items: number,
    bounds: number,
    left: number,
    right: number,
    start: number,
    count: number,
    center: number,
  ): number;
  triangleBounds(n: number, nv: number, positions: number, indices: number, indexBytes: number, items: number): void;
}

/** Byte address of the items in a wasm build's memory (src/bvh/build.wat: bins, sweep and stack before). */
export const WASM_ITEMS = 8192;
/**
 * From this many items on, the build runs on wasm SIMD (src/bvh/build.wat, the same tree
 * bit for bit), unless `batch.setBackend("js")`; below, a memory of its own costs more than it
 * saves. `batch.setBackend("wasm")` takes it for every count.
 */
const WASM_FROM = 512;

/**
 * The scratch of a build over `count` items: in a wasm build's memory where that build applies
 * (with `extraBytes` more after the tree, at `wasm.extra`, for the caller's inputs), else in an
 * ArrayBuffer.
 */
export function allocateItemBounds(count: number, extraBytes = 0): ItemBounds {
  const capacity = Math.max(1, 2 * count - 1);
  const backend = requestedBackend();
  const m = backend === "js" || (backend === "auto" && count < WASM_FROM) ? null : kernelModule();
  const end = WASM_ITEMS + 32 * Math.max(count, 1) + 48 * capacity + extraBytes;
  if (m !== null && end <= 0x100000000) {
    const pages = Math.ceil(end / 65536);
    const memory = new WebAssembly.Memory({ initial: pages, maximum: pages });
    const kernels = new WebAssembly.Instance(m, { env: { memory } }).exports as unknown as BuildKernels;
    const bounds = WASM_ITEMS + 32 * Math.max(count, 1);
    const left = bounds + 32 * capacity;
    const right = left + 4 * capacity;
    const start = right + 4 * capacity;
    const extra = start + 8 * capacity;
    const wasm = { memory, kernels, capacity, bounds, left, right, start, count: start + 4 * capacity, extra };
    const buffer = memory.buffer;
    return {
      f: new Float32Array(buffer, WASM_ITEMS, STRIDE * count),
      i: new Int32Array(buffer, WASM_ITEMS, STRIDE * count),
      count,
      wasm,
    };
  }
  const buffer = new ArrayBuffer(4 * STRIDE * Math.max(count, 1));
  return { f: new Float32Array(buffer), i: new Int32Array(buffer), count, wasm: null };
}

/** The leafSize option, checked: an integer in 1 … 15. */
function leafSizeOf(options: BuildOptions | undefined): number {
  const s = options?.leafSize;
  if (s === undefined) return DEFAULT_LEAF_SIZE;
  const n = Math.floor(s);
  if (!(n >= 1 && n <= MAX_LEAF_SIZE))
    throw new RangeError(`bvh: leafSize ${s} is not an integer in 1 … ${MAX_LEAF_SIZE}`);
  return n;
}

/** The binary tree: per node its bounds ({@link BOUNDS_WORDS} each), children (or −1), and a leaf's range. */
interface Binary {
  readonly bounds: Float32Array;
  readonly left: Int32Array;
  readonly right: Int32Array;
  readonly start: Int32Array;
  readonly count: Int32Array;
  size: number;
}

function allocateBinary(capacity: number): Binary {
  return {
    bounds: new Float32Array(BOUNDS_WORDS * capacity),
    left: new Int32Array(capacity),
    right: new Int32Array(capacity),
    start: new Int32Array(capacity),
    count: new Int32Array(capacity),
    size: 0,
  };
}

/** The build of src/bvh/build.wat over items in its memory: the same tree as {@link buildBinaryJs}'s. */
function buildBinaryWasm(items: ItemBounds, wasm: WasmBuild, leafSize: number, center: boolean): Binary {
  const size = wasm.kernels.buildBinary(
    items.count,
    leafSize,
    WASM_ITEMS,
    wasm.bounds,
    wasm.left,
    wasm.right,
    wasm.start,
    wasm.count,
    center ? 1 : 0,
  );
  const buffer = wasm.memory.buffer;
  const c = wasm.capacity;
  return {
    bounds: new Float32Array(buffer, wasm.bounds, BOUNDS_WORDS * c),
    left: new Int32Array(buffer, wasm.left, c),
    right: new Int32Array(buffer, wasm.right, c),
    start: new Int32Array(buffer, wasm.start, c),
    count: new Int32Array(buffer, wasm.count, c),
    size,
  };
}

// Bins of the node being split: counts and bounds, and the sweep's areas from the right.
const binCount = /* @__PURE__ */ new Int32Array(3 * BINS);
const binBounds = /* @__PURE__ */ new Float64Array(3 * 6 * BINS);
const rightArea = /* @__PURE__ */ new Float64Array(BINS);

function halfArea(x0: number, y0: number, z0: number, x1: number, y1: number, z1: number): number {
  const dx = x1 - x0;
  const dy = y1 - y0;
  const dz = z1 - z0;
  return dx * dy + dy * dz + dz * dx;
}

/** The bounds of items [s, e) into `out` at `o` (NaN coordinates skipped; none: the empty box). */
function rangeBounds(f: Float32Array, s: number, e: number, out: Float32Array, o: number): void {
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = x0;
  let z0 = x0;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = x1;
  let z1 = x1;
  for (let k = STRIDE * s; k < STRIDE * e; k += STRIDE) {
    if (f[k]! < x0) x0 = f[k]!;
    if (f[k + 1]! < y0) y0 = f[k + 1]!;
    if (f[k + 2]! < z0) z0 = f[k + 2]!;
    if (f[k + 4]! > x1) x1 = f[k + 4]!;
    if (f[k + 5]! > y1) y1 = f[k + 5]!;
    if (f[k + 6]! > z1) z1 = f[k + 6]!;
  }
  out[o] = x0;
  out[o + 1] = y0;
  out[o + 2] = z0;
  out[o + 4] = x1;
  out[o + 5] = y1;
  out[o + 6] = z1;
}

/** Swaps items a and b (their seven used words, as integers: no float canonicalizes them). */
function swap(w: Int32Array, a: number, b: number): void {
  const p = STRIDE * a;
  const q = STRIDE * b;
  for (let k = 0; k < 7; k++) {
    const t = w[p + k]!;
    w[p + k] = w[q + k]!;
    w[q + k] = t;
  }
}

/** Partitions items [s, e): those whose bin (as binItems computes it) is ≤ split first; returns where the rest start. */
function partition(
  items: ItemBounds,
  s: number,
  e: number,
  axis: number,
  lo2: number,
  scale: number,
  last: number,
  split: number,
): number {
  const f = items.f;
  const w = items.i;
  let i = s;
  let j = e - 1;
  for (;;) {
    while (i <= j && (Math.min(last, (f[STRIDE * i + axis]! + f[STRIDE * i + axis + 4]! - lo2) * scale) | 0) <= split)
      i++;
    while (i <= j && (Math.min(last, (f[STRIDE * j + axis]! + f[STRIDE * j + axis + 4]! - lo2) * scale) | 0) > split)
      j--;
    if (i >= j) break;
    swap(w, i, j);
    i++;
    j--;
  }
  return i;
}

/**
 * Widens bin box `q` of `B` by an item's bounds. Conditional expressions compile without
 * branches here, if statements and Math.min do not (measured); V8 inlines this.
 */
function widenBin(
  B: Float64Array,
  q: number,
  x0: number,
  y0: number,
  z0: number,
  x1: number,
  y1: number,
  z1: number,
): void {
  const a0 = B[q]!;
  const a1 = B[q + 1]!;
  const a2 = B[q + 2]!;
  const a3 = B[q + 3]!;
  const a4 = B[q + 4]!;
  const a5 = B[q + 5]!;
  // biome-ignore-start lint/complexity/useMathMinMax: as above
  B[q] = x0 < a0 ? x0 : a0;
  B[q + 1] = y0 < a1 ? y0 : a1;
  B[q + 2] = z0 < a2 ? z0 : a2;
  B[q + 3] = x1 > a3 ? x1 : a3;
  B[q + 4] = y1 > a4 ? y1 : a4;
  B[q + 5] = z1 > a5 ? z1 : a5;
  // biome-ignore-end lint/complexity/useMathMinMax: as above
}

/** Counts items [s, e) into the bins of one axis (bins `axis · BINS …`), and grows each bin's bounds. */
function binItems1(
  f: Float32Array,
  s: number,
  e: number,
  axis: number,
  lo2: number,
  scale: number,
  last: number,
): void {
  const C = binCount;
  const B = binBounds;
  const base = axis * BINS;
  for (let k = STRIDE * s; k < STRIDE * e; k += STRIDE) {
    const x0 = f[k]!;
    const y0 = f[k + 1]!;
    const z0 = f[k + 2]!;
    const x1 = f[k + 4]!;
    const y1 = f[k + 5]!;
    const z1 = f[k + 6]!;
    // the same bin as binItems3 gives on this axis
    const bin = base + (Math.min(last, (f[k + axis]! + f[k + axis + 4]! - lo2) * scale) | 0);
    C[bin]!++;
    widenBin(B, 6 * bin, x0, y0, z0, x1, y1, z1);
  }
}

/** Counts items [s, e) into the bins of all three axes at once, and grows each bin's bounds. */
function binItems3(f: Float32Array, s: number, e: number, lo2: Float64Array, scale: Float64Array, last: number): void {
  const lx = lo2[0]!;
  const ly = lo2[1]!;
  const lz = lo2[2]!;
  const sx = scale[0]!;
  const sy = scale[1]!;
  const sz = scale[2]!;
  const C = binCount;
  const B = binBounds;
  for (let k = STRIDE * s; k < STRIDE * e; k += STRIDE) {
    const x0 = f[k]!;
    const y0 = f[k + 1]!;
    const z0 = f[k + 2]!;
    const x1 = f[k + 4]!;
    const y1 = f[k + 5]!;
    const z1 = f[k + 6]!;
    // each axis's bin by the centre times 2 (min + max); NaN (an item never hit) goes to bin 0
    const bx = Math.min(last, (x0 + x1 - lx) * sx) | 0;
    const by = BINS + (Math.min(last, (y0 + y1 - ly) * sy) | 0);
    const bz = 2 * BINS + (Math.min(last, (z0 + z1 - lz) * sz) | 0);
    C[bx]!++;
    C[by]!++;
    C[bz]!++;
    widenBin(B, 6 * bx, x0, y0, z0, x1, y1, z1);
    widenBin(B, 6 * by, x0, y0, z0, x1, y1, z1);
    widenBin(B, 6 * bz, x0, y0, z0, x1, y1, z1);
  }
}

/**
 * The cheapest split of one axis's bins (bins `axis · BINS …`): its cost (the SAH's, relative
 * to one item, without the node's own terms) and, in `sweepSplit`, the last bin of the left side
 * (−1 where no boundary leaves items on both sides).
 */
function sweepAxis(axis: number, last: number, n: number): number {
  const o = axis * BINS;
  const B = binBounds;
  // biome-ignore-start lint/complexity/useMathMinMax: conditional expressions compile without branches (measured)
  // from the right: the area of bins k … last
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = x0;
  let z0 = x0;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = x1;
  let z1 = x1;
  for (let k = last; k > 0; k--) {
    const q = 6 * (o + k);
    x0 = B[q]! < x0 ? B[q]! : x0;
    y0 = B[q + 1]! < y0 ? B[q + 1]! : y0;
    z0 = B[q + 2]! < z0 ? B[q + 2]! : z0;
    x1 = B[q + 3]! > x1 ? B[q + 3]! : x1;
    y1 = B[q + 4]! > y1 ? B[q + 4]! : y1;
    z1 = B[q + 5]! > z1 ? B[q + 5]! : z1;
    rightArea[k] = halfArea(x0, y0, z0, x1, y1, z1);
  }
  // from the left: the cheapest split after bin k
  x0 = y0 = z0 = Number.POSITIVE_INFINITY;
  x1 = y1 = z1 = Number.NEGATIVE_INFINITY;
  let left = 0;
  let best = Number.POSITIVE_INFINITY;
  sweepSplit = -1;
  for (let k = 0; k < last; k++) {
    const q = 6 * (o + k);
    x0 = B[q]! < x0 ? B[q]! : x0;
    y0 = B[q + 1]! < y0 ? B[q + 1]! : y0;
    z0 = B[q + 2]! < z0 ? B[q + 2]! : z0;
    x1 = B[q + 3]! > x1 ? B[q + 3]! : x1;
    y1 = B[q + 4]! > y1 ? B[q + 4]! : y1;
    z1 = B[q + 5]! > z1 ? B[q + 5]! : z1;
    left += binCount[o + k]!;
    if (left === 0 || left === n) continue;
    const cost = halfArea(x0, y0, z0, x1, y1, z1) * left + rightArea[k + 1]! * (n - left);
    if (cost < best) {
      best = cost;
      sweepSplit = k;
    }
  }
  // biome-ignore-end lint/complexity/useMathMinMax: as above
  return best;
}
let sweepSplit = -1;

/** The union of bins `from … to` of one axis (in that order) into `out` at `o`. */
function binUnion(axis: number, from: number, to: number, out: Float32Array, o: number): void {
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = x0;
  let z0 = x0;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = x1;
  let z1 = x1;
  const B = binBounds;
  // biome-ignore-start lint/complexity/useMathMinMax: as widenBin (and build.wat's f32x4.pmin / pmax, ties included)
  for (let k = from; k <= to; k++) {
    const q = 6 * (axis * BINS + k);
    x0 = B[q]! < x0 ? B[q]! : x0;
    y0 = B[q + 1]! < y0 ? B[q + 1]! : y0;
    z0 = B[q + 2]! < z0 ? B[q + 2]! : z0;
    x1 = B[q + 3]! > x1 ? B[q + 3]! : x1;
    y1 = B[q + 4]! > y1 ? B[q + 4]! : y1;
    z1 = B[q + 5]! > z1 ? B[q + 5]! : z1;
  }
  // biome-ignore-end lint/complexity/useMathMinMax: as above
  out[o] = x0;
  out[o + 1] = y0;
  out[o + 2] = z0;
  out[o + 4] = x1;
  out[o + 5] = y1;
  out[o + 6] = z1;
}

const binLo2 = /* @__PURE__ */ new Float64Array(3);
const binScale = /* @__PURE__ */ new Float64Array(3);

/**
 * Splits node `node` (items [s, e), bounds already in `tree.bounds`): the SAH's cheapest bin
 * boundary over all three axes (16 bins each over the node's extent, fewer for small nodes), or
 * for centre splits the middle of the longest axis; partitions the items and writes the
 * children's bounds; returns the first item of the right child, or −1 to make a leaf.
 */
function splitSAH(
  tree: Binary,
  items: ItemBounds,
  node: number,
  s: number,
  e: number,
  leafSize: number,
  center: boolean,
): number {
  const f = items.f;
  const b = tree.bounds;
  const o = BOUNDS_WORDS * node;
  const n = e - s;
  if (n <= leafSize) return -1;
  // fewer bins for small nodes: their setup and sweeps would cost more than the binning
  const bins = center ? 2 : Math.max(4, Math.min(n, BINS));
  const last = bins - 1;
  for (let a = 0; a < 3; a++) {
    binLo2[a] = 2 * b[o + a]!;
    binScale[a] = bins / (2 * (b[o + a + 4]! - b[o + a]!));
  }
  let axis: number;
  let split: number;
  if (center) {
    const ex = b[o + 4]! - b[o]!;
    const ey = b[o + 5]! - b[o + 1]!;
    const ez = b[o + 6]! - b[o + 2]!;
    axis = ex >= ey && ex >= ez ? 0 : ey >= ez ? 1 : 2;
    split = 0;
  } else {
    for (let a = 0; a < 3; a++) {
      for (let k = a * BINS; k < a * BINS + bins; k++) {
        binCount[k] = 0;
        const q = 6 * k;
        binBounds[q] = binBounds[q + 1] = binBounds[q + 2] = Number.POSITIVE_INFINITY;
        binBounds[q + 3] = binBounds[q + 4] = binBounds[q + 5] = Number.NEGATIVE_INFINITY;
      }
    }
    // large nodes: the longest axis only (the small nodes decide the tree's cost, measured: all
    // three axes from 128 items up changed it by under 0.6%), small ones: all three
    const ex = b[o + 4]! - b[o]!;
    const ey = b[o + 5]! - b[o + 1]!;
    const ez = b[o + 6]! - b[o + 2]!;
    const longest = ex >= ey && ex >= ez ? 0 : ey >= ez ? 1 : 2;
    const oneAxis = n >= ONE_AXIS_FROM;
    if (oneAxis) binItems1(f, s, e, longest, binLo2[longest]!, binScale[longest]!, last);
    else binItems3(f, s, e, binLo2, binScale, last);
    axis = -1;
    split = -1;
    let best = Number.POSITIVE_INFINITY;
    for (let a = 0; a < 3; a++) {
      if (oneAxis && a !== longest) continue;
      const cost = sweepAxis(a, last, n);
      if (cost < best) {
        best = cost;
        axis = a;
        split = sweepSplit;
      }
    }
    if (split < 0) return medianSplit(tree, items, s, e);
  }
  const i = partition(items, s, e, axis, binLo2[axis]!, binScale[axis]!, last, split);
  if (i === s || i === e) return medianSplit(tree, items, s, e);
  const l = tree.size;
  if (center) {
    rangeBounds(f, s, i, b, BOUNDS_WORDS * l);
    rangeBounds(f, i, e, b, BOUNDS_WORDS * (l + 1));
  } else {
    // the children's bounds: the unions of the chosen axis's bins on each side
    binUnion(axis, 0, split, b, BOUNDS_WORDS * l);
    binUnion(axis, split + 1, last, b, BOUNDS_WORDS * (l + 1));
  }
  return i;
}

/** Splits [s, e) at its middle, in the order the items are in; writes both children's bounds. */
function medianSplit(tree: Binary, items: ItemBounds, s: number, e: number): number {
  const m = s + ((e - s) >> 1);
  rangeBounds(items.f, s, m, tree.bounds, BOUNDS_WORDS * tree.size);
  rangeBounds(items.f, m, e, tree.bounds, BOUNDS_WORDS * (tree.size + 1));
  return m;
}

/** Builds the binary tree over all items (reordering them), on wasm where the items are in its memory; node 0 is the root. */
function buildBinary(items: ItemBounds, leafSize: number, center: boolean): Binary {
  return items.wasm !== null
    ? buildBinaryWasm(items, items.wasm, leafSize, center)
    : buildBinaryJs(items, leafSize, center);
}

function buildBinaryJs(items: ItemBounds, leafSize: number, center: boolean): Binary {
  const n = items.count;
  const tree = allocateBinary(Math.max(1, 2 * n - 1));
  rangeBounds(items.f, 0, n, tree.bounds, 0);
  tree.size = 1;
  // explicit stack of (node, first item, end, depth)
  const stack = new Int32Array(4 * (MAX_DEPTH + 2) * 2 + 64);
  let sp = 0;
  stack[sp++] = 0;
  stack[sp++] = 0;
  stack[sp++] = n;
  stack[sp++] = 0;
  while (sp > 0) {
    const depth = stack[--sp]!;
    const e = stack[--sp]!;
    const s = stack[--sp]!;
    const node = stack[--sp]!;
    const m =
      e - s <= leafSize
        ? -1
        : depth >= MAX_DEPTH
          ? medianSplit(tree, items, s, e)
          : splitSAH(tree, items, node, s, e, leafSize, center);
    if (m < 0) {
      tree.left[node] = -1;
      tree.start[node] = s;
      tree.count[node] = e - s;
      continue;
    }
    const l = tree.size;
    tree.size += 2;
    tree.left[node] = l;
    tree.right[node] = l + 1;
    // the right child below the left on the stack: the left subtree is built first
    stack[sp++] = l + 1;
    stack[sp++] = m;
    stack[sp++] = e;
    stack[sp++] = depth + 1;
    stack[sp++] = l;
    stack[sp++] = s;
    stack[sp++] = m;
    stack[sp++] = depth + 1;
  }
  return tree;
}

/** The half surface area of binary node k. */
function nodeArea(b: Float32Array, k: number): number {
  const o = BOUNDS_WORDS * k;
  return halfArea(b[o]!, b[o + 1]!, b[o + 2]!, b[o + 4]!, b[o + 5]!, b[o + 6]!);
}

/**
 * Collapses the binary tree into 4-wide nodes: each node takes its binary node's two children
 * and opens the inner child of largest surface area until it has four (or only leaves).
 */
function collapse(bin: Binary, kind: TreeKind, items: ItemBounds, vertexCount: number): Tree {
  const n = items.count;
  const ids = new Uint32Array(n);
  const iw = items.i;
  for (let k = 0; k < n; k++) ids[k] = iw[STRIDE * k + 3]!;
  // at most one 4-wide node per binary inner node, and at least one node; each node is written
  // whole (empty slots too) as it is made, then the used ones copied out
  let inner = 0;
  const left = bin.left;
  for (let k = 0; k < bin.size; k++) if (left[k]! >= 0) inner++;
  let count = 1;
  const b = bin.bounds;
  if (n === 0 || left[0]! < 0) {
    const { nodes, links } = allocateNodes(1);
    if (n > 0) {
      // the whole tree is one leaf
      for (let a = 0; a < 6; a++) nodes[4 * a] = b[a < 3 ? a : a + 1]!;
      links[CHILD_WORDS] = leafWord(bin.start[0]!, bin.count[0]!);
    }
    return treeOf(kind, nodes, ids, vertexCount);
  }
  const scratch = new ArrayBuffer(4 * NODE_WORDS * inner);
  const nodes = new Float32Array(scratch);
  const links = new Uint32Array(scratch);
  // stack of (binary node, the parent's child word to point at it); a node's number is given
  // when it is taken off the stack: depth-first order, each subtree contiguous
  const stack = new Int32Array(2 * (3 * (MAX_DEPTH + 32) + 8));
  let sp = 0;
  stack[sp++] = 0;
  stack[sp++] = -1;
  const slots = [0, 0, 0, 0];
  const areas = [0, 0, 0, 0];
  count = 0;
  while (sp > 0) {
    const word = stack[--sp]!;
    const from = stack[--sp]!;
    const at = count++;
    if (word >= 0) links[word] = at;
    slots[0] = left[from]!;
    slots[1] = left[from]! + 1;
    areas[0] = left[slots[0]!]! >= 0 ? nodeArea(b, slots[0]!) : LEAF_AREA;
    areas[1] = left[slots[1]!]! >= 0 ? nodeArea(b, slots[1]!) : LEAF_AREA;
    let used = 2;
    while (used < 4) {
      // the inner child of largest area (the first of equal ones; one of NaN area if it is the first)
      let pick = -1;
      let area = Number.NEGATIVE_INFINITY;
      for (let k = 0; k < used; k++) {
        const a = areas[k]!;
        if (a !== LEAF_AREA && (a > area || pick < 0)) {
          area = a;
          pick = k;
        }
      }
      if (pick < 0) break;
      const c = slots[pick]!;
      const l = left[c]!;
      slots[pick] = l;
      slots[used] = l + 1;
      areas[pick] = left[l]! >= 0 ? nodeArea(b, l) : LEAF_AREA;
      areas[used] = left[l + 1]! >= 0 ? nodeArea(b, l + 1) : LEAF_AREA;
      used++;
    }
    const o = NODE_WORDS * at;
    for (let k = 3; k >= used; k--) {
      for (let a = 0; a < 3; a++) {
        nodes[o + 4 * a + k] = Number.POSITIVE_INFINITY;
        nodes[o + 12 + 4 * a + k] = Number.NEGATIVE_INFINITY;
      }
      links[o + CHILD_WORDS + k] = EMPTY;
    }
    for (let k = used - 1; k >= 0; k--) {
      const c = slots[k]!;
      const q = BOUNDS_WORDS * c;
      nodes[o + k] = b[q]!;
      nodes[o + 4 + k] = b[q + 1]!;
      nodes[o + 8 + k] = b[q + 2]!;
      nodes[o + 12 + k] = b[q + 4]!;
      nodes[o + 16 + k] = b[q + 5]!;
      nodes[o + 20 + k] = b[q + 6]!;
      // pushed last to first, so that slot 0's subtree is numbered first
      if (left[c]! >= 0) {
        stack[sp++] = c;
        stack[sp++] = o + CHILD_WORDS + k;
      } else links[o + CHILD_WORDS + k] = leafWord(bin.start[c]!, bin.count[c]!);
    }
  }
  return treeOf(kind, nodes.slice(0, count * NODE_WORDS), ids, vertexCount);
}

/** The area collapse notes for a leaf (no node's half area is negative). */
const LEAF_AREA = -1;

/** The tree over these nodes and items. */
function treeOf(kind: TreeKind, nodes: Float32Array, ids: Uint32Array, vertexCount: number): Tree {
  return {
    format: BVH_FORMAT,
    version: BVH_VERSION,
    kind,
    nodes,
    links: new Uint32Array(nodes.buffer, nodes.byteOffset, nodes.length),
    items: ids,
    itemCount: ids.length,
    vertexCount,
  };
}

/**
 * The SAH cost of the binary tree the builder makes over these items before the collapse to
 * 4-wide nodes (for the bench and the tests, which compare it with three-mesh-bvh's tree by the
 * same formula): `traversal · Σ area(inner) / area(root) + intersection · Σ count · area(leaf) /
 * area(root)`, half areas of the nodes' boxes. The scratch is reordered.
 */
export function binarySahCost(
  items: ItemBounds,
  options: BuildOptions | undefined,
  traversal: number,
  intersection: number,
): number {
  const bin = buildBinary(items, leafSizeOf(options), options?.strategy === "center");
  const root = nodeArea(bin.bounds, 0);
  let cost = 0;
  for (let k = 0; k < bin.size; k++) {
    const a = nodeArea(bin.bounds, k) / root;
    cost += bin.left[k]! >= 0 ? traversal * a : intersection * bin.count[k]! * a;
  }
  return cost;
}

/** Builds a tree over item bounds (the scratch is reordered). */
export function buildTree(
  items: ItemBounds,
  kind: TreeKind,
  vertexCount: number,
  options: BuildOptions | undefined,
): Tree {
  const leafSize = leafSizeOf(options);
  const strategy = options?.strategy ?? "sah";
  if (strategy !== "sah" && strategy !== "center")
    throw new RangeError(`bvh: strategy "${strategy}" is not "sah" or "center"`);
  if (items.count > MAX_ITEMS) throw new RangeError(`bvh: ${items.count} items, a tree holds at most ${MAX_ITEMS}`);
  const bin = buildBinary(items, leafSize, strategy === "center");
  return collapse(bin, kind, items, vertexCount);
}
