/**
 * The tree layout of glmx/bvh, in one place: what every reader of a tree (the JavaScript
 * queries here, a wasm SIMD traversal, a WGSL traversal) relies on. Changing it changes
 * `BVH_VERSION`.
 *
 * A tree is a plain object of typed arrays and numbers ({@link Tree}), so it can be sent to a
 * worker (`postMessage(tree, [tree.nodes.buffer, tree.items.buffer])`), stored (IndexedDB,
 * `structuredClone`) and used again without a rebuild.
 *
 * **Nodes** (`nodes`, a Float32Array, and `links`, a Uint32Array over the same bytes): a 4-wide
 * BVH, {@link NODE_WORDS} = 28 32-bit words (112 bytes, a multiple of 16) per node; node `i`
 * starts at word `28 i`:
 *
 * | words   | what                                                   |
 * |---------|--------------------------------------------------------|
 * | 0–3     | minX of children 0–3 (float32)                         |
 * | 4–7     | minY of children 0–3                                   |
 * | 8–11    | minZ of children 0–3                                   |
 * | 12–15   | maxX of children 0–3                                   |
 * | 16–19   | maxY of children 0–3                                   |
 * | 20–23   | maxZ of children 0–3                                   |
 * | 24–27   | child words 0–3 (uint32, read through `links`)         |
 *
 * So one f32x4 load (or one WGSL `vec4<f32>`) holds one bound of all four children, and one
 * slab test checks four boxes at once. In WGSL a node is
 * `struct Node { minX: vec4f, minY: vec4f, minZ: vec4f, maxX: vec4f, maxY: vec4f, maxZ: vec4f, child: vec4u }`
 * (size 112, align 16).
 *
 * A **child word** `w`:
 * - `w < 0x80000000`: an inner child, the node with index `w`;
 * - `w ≥ 0x80000000` (bit 31, {@link LEAF}): a leaf of `count = (w >>> 27) & 15` items,
 *   `items[first .. first + count)` with `first = w & 0x7ffffff`;
 * - `w = 0x80000000` (a leaf of 0 items, {@link EMPTY}): an empty slot, whose box is empty
 *   (min = +∞, max = −∞), so that every box test fails on it.
 *
 * Used slots come first in a node, empty ones last. The root is node 0; every child index is
 * greater than its parent's, and nodes are in depth-first order (a subtree is contiguous), so
 * one pass from the last node to the first visits children before parents (refit). An empty
 * tree (no items) is one node of four empty slots; a tree of at most `leafSize` items is a root
 * with one leaf.
 *
 * A child's box contains everything below it: for triangles, the exact minimum and maximum of
 * its triangles' float32 vertex coordinates (a triangle with a NaN coordinate or an index past
 * the positions' end is left out: it is never hit); for boxes `[cx, cy, cz, ex, ey, ez]`,
 * `c ∓ |e|` rounded outward to float32 (a box with a NaN, or NaN bounds from ∞ − ∞, gets the
 * infinite box).
 *
 * **Items** (`items`, a Uint32Array, 4 bytes per item): the triangle (or box) numbers in leaf
 * order. A leaf's items are a range of it; the caller's indices are never reordered.
 * @module
 */

/** The format tag every tree carries. */
export const BVH_FORMAT = "glmx-bvh";
/** The layout's version: a tree of another version is not read. */
export const BVH_VERSION = 1;
/** 32-bit words per node: 24 bounds and 4 child words. */
export const NODE_WORDS = 28;
/** Offset of the child words in a node. */
export const CHILD_WORDS = 24;
/** Bit 31 of a child word: a leaf. */
export const LEAF = 0x80000000;
/** The child word of an empty slot (a leaf of 0 items). */
export const EMPTY = 0x80000000;
/** The largest leaf a child word can hold (4 bits of count). */
export const MAX_LEAF_SIZE = 15;
/** The largest number of items a tree can hold (27 bits of first item). */
export const MAX_ITEMS = 0x8000000;

/** What a tree's leaves hold. */
export type TreeKind = "triangles" | "boxes";

/**
 * A bounding volume hierarchy over a mesh's triangles or over boxes: plain typed arrays, laid
 * out as the module comment of src/bvh/layout.ts says (and docs/bvh.md).
 */
export interface Tree {
  /** Always {@link BVH_FORMAT}. */
  readonly format: typeof BVH_FORMAT;
  /** The layout's version, {@link BVH_VERSION}. */
  readonly version: number;
  /** Triangles of a mesh (`buildMesh`) or boxes (`buildBoxes`). */
  readonly kind: TreeKind;
  /** 28 words per node: 24 float32 child bounds (SoA), then 4 child words. */
  readonly nodes: Float32Array;
  /** The same bytes as `nodes`, for the child words (`links[28 i + 24 + slot]`). */
  readonly links: Uint32Array;
  /** Triangle (or box) numbers in leaf order. */
  readonly items: Uint32Array;
  /** How many triangles (or boxes) the tree was built over: `items.length`. */
  readonly itemCount: number;
  /** For triangles, the vertex count of the positions it was built over (`positions.length / 3`); 0 for boxes. */
  readonly vertexCount: number;
}

/** The child word of a leaf of `count` items from `first`. */
export function leafWord(first: number, count: number): number {
  return (LEAF | (count << 27) | first) >>> 0;
}

/** Allocates the nodes of a tree: both views over one buffer, every slot empty. */
export function allocateNodes(count: number): { nodes: Float32Array; links: Uint32Array } {
  const buffer = new ArrayBuffer(4 * NODE_WORDS * count);
  const nodes = new Float32Array(buffer);
  const links = new Uint32Array(buffer);
  for (let n = 0; n < count; n++) clearNode(nodes, links, n);
  return { nodes, links };
}

/** Makes every slot of node `n` empty. */
export function clearNode(nodes: Float32Array, links: Uint32Array, n: number): void {
  const o = NODE_WORDS * n;
  for (let k = 0; k < 12; k++) nodes[o + k] = Number.POSITIVE_INFINITY;
  for (let k = 12; k < 24; k++) nodes[o + k] = Number.NEGATIVE_INFINITY;
  for (let k = 24; k < 28; k++) links[o + k] = EMPTY;
}

/** Whether `tree` is a tree of this layout and kind (the format tag, version and arrays). */
export function isTree(tree: unknown, kind: TreeKind): tree is Tree {
  if (tree === null || typeof tree !== "object") return false;
  const t = tree as Partial<Tree>;
  return (
    t.format === BVH_FORMAT &&
    t.version === BVH_VERSION &&
    t.kind === kind &&
    t.nodes instanceof Float32Array &&
    t.links instanceof Uint32Array &&
    t.items instanceof Uint32Array &&
    t.nodes.length >= NODE_WORDS &&
    t.links.length === t.nodes.length &&
    t.items.length === t.itemCount
  );
}
