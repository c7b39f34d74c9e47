/**
 * Refitting a triangle tree to moved vertices (`refit`): the topology stays, every box is
 * recomputed bottom-up, in one pass from the last node to the first (children come after their
 * parents, src/bvh/layout.ts).
 *
 * A leaf's box is the bounds of its triangles' vertices, and neighbouring triangles share most
 * of them (a leaf of 9 grid triangles has about 8 distinct vertices for 27 references): the
 * first refit of a tree lists each leaf's distinct vertices (kept with the tree and its indices
 * in a WeakMap, about 6 bytes a triangle), and every refit reads those, with no index and no
 * triangle in between. A leaf whose list meets a NaN coordinate, or that has an index past the
 * positions' end, is recomputed triangle by triangle instead, leaving those triangles out as the
 * builder does (measured on the 100k TorusKnot: reading triangle by triangle in the tree's order
 * was slower than three-mesh-bvh's refit, and in the caller's order with a scattered leaf box per
 * triangle about 1.5x faster than it; the vertex lists are faster than both, see docs/bvh.md).
 * @module
 */
import { CHILD_WORDS, EMPTY, LEAF, NODE_WORDS, type Tree } from "./layout.js";
import { fitsMesh, type TriangleIndices } from "./mesh.js";
import { refitResident, residentOf } from "./wasm.js";

/**
 * Per tree: for each leaf (numbered as the pass from the last node's first slot meets them), its
 * distinct vertices, `vertices[start[l] … start[l + 1])` (three coordinates' offsets, 3 × the
 * vertex number), and whether it has an index past the end (then it is always recomputed by
 * triangles); for the indices they were made from.
 */
interface LeafVertices {
  readonly indices: TriangleIndices | undefined;
  readonly start: Uint32Array;
  readonly vertices: Uint32Array;
  readonly byTriangle: Uint8Array;
}

const leafVertices = /* @__PURE__ */ new WeakMap<Tree, LeafVertices>();

/** Lists each leaf's distinct vertices (a leaf holds at most 15 triangles, 45 references). */
function listVertices(tree: Tree, indices: TriangleIndices | undefined): LeafVertices {
  const known = leafVertices.get(tree);
  if (known !== undefined && known.indices === indices) return known;
  const { nodes, links, items } = tree;
  const nv3 = 3 * tree.vertexCount;
  const nt = tree.itemCount;
  let leaves = 0;
  for (let o = nodes.length - NODE_WORDS; o >= 0; o -= NODE_WORDS)
    for (let k = 0; k < 4; k++) {
      const w = links[o + CHILD_WORDS + k]!;
      if (w >= LEAF && w !== EMPTY) leaves++;
    }
  const start = new Uint32Array(leaves + 1);
  const byTriangle = new Uint8Array(leaves);
  let vertices = new Uint32Array(Math.max(16, 2 * nt));
  let count = 0;
  let l = 0;
  for (let o = nodes.length - NODE_WORDS; o >= 0; o -= NODE_WORDS) {
    for (let k = 0; k < 4; k++) {
      const w = links[o + CHILD_WORDS + k]!;
      if (w < LEAF || w === EMPTY) continue;
      start[l] = count;
      const first = w & 0x7ffffff;
      const end = Math.min(first + ((w >>> 27) & 15), items.length);
      for (let i = first; i < end; i++) {
        const t = items[i]!;
        if (t >= nt) continue;
        for (let v = 0; v < 3; v++) {
          const j = 3 * (indices === undefined ? 3 * t + v : indices[3 * t + v]!);
          if (!(j < nv3)) {
            byTriangle[l] = 1;
            continue;
          }
          let seen = false;
          for (let q = start[l]!; q < count && !seen; q++) seen = vertices[q] === j;
          if (seen) continue;
          if (count === vertices.length) {
            const grown = new Uint32Array(2 * count);
            grown.set(vertices);
            vertices = grown;
          }
          vertices[count++] = j;
        }
      }
      l++;
    }
  }
  start[leaves] = count;
  const entry = { indices, start, vertices: vertices.slice(0, count), byTriangle };
  leafVertices.set(tree, entry);
  return entry;
}

/**
 * Recomputes the tree's boxes for new positions of the same vertices (a skinned or morphed mesh
 * after `batch.skinPoints`, or any edit that keeps the vertex count and the triangles): each
 * leaf's box becomes the exact bounds of its triangles' vertices, each inner box the union of
 * its node's. Every query stays exact on the new positions (the tree may be slower than a
 * rebuild's where the mesh moved far). The tree's arrays are written in place; the first refit
 * of a tree (and of other indices) lists each leaf's distinct vertices (about 6 bytes a
 * triangle, kept while the tree is), assuming the indices keep their values.
 *
 * Degenerate input: a triangle with a NaN coordinate or an index past the positions' end is
 * left out of the boxes (it is never hit), as `buildMesh` leaves it out; a leaf of such
 * triangles only gets the empty box. Positions or indices the tree was not built over (another
 * vertex or triangle count) change nothing and give false.
 * @param tree a tree from `buildMesh`
 * @param positions the moved vertex positions, as many vertices as at build
 * @param indices three vertex indices per triangle (as given to `buildMesh`)
 * @returns true, or false if the positions do not fit the tree
 */
export function refit(tree: Tree, positions: Float32Array, indices?: TriangleIndices): boolean {
  // arrays from bvh.placeMesh: the wasm refit (src/bvh/wasm.ts), the same boxes
  const r = residentOf(tree, positions, indices);
  if (r !== undefined) return refitResident(r);
  if (!fitsMesh(tree, positions, indices)) return false;
  const list = listVertices(tree, indices);
  const { nodes, links } = tree;
  const count = nodes.length / NODE_WORDS;
  let l = 0;
  for (let n = count - 1; n >= 0; n--) {
    const o = NODE_WORDS * n;
    for (let k = 0; k < 4; k++) {
      const w = links[o + CHILD_WORDS + k]!;
      if (w === EMPTY) continue;
      if (w >= LEAF) {
        if (
          list.byTriangle[l] === 1 ||
          !leafFromVertices(nodes, o + k, positions, list.vertices, list.start[l]!, list.start[l + 1]!)
        )
          leafFromTriangles(tree, nodes, o + k, positions, indices, w);
        l++;
      } else if (w > n && w < count) unionOf(nodes, o, k, NODE_WORDS * w);
    }
  }
  return true;
}

/**
 * The bounds of vertices `list[from … to)` into the slot at word `at` of a node; false (nothing
 * written) if a coordinate is NaN, whose triangles the leaf's box must leave out.
 */
function leafFromVertices(
  nodes: Float32Array,
  at: number,
  p: Float32Array,
  list: Uint32Array,
  from: number,
  to: number,
): boolean {
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = x0;
  let z0 = x0;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = x1;
  let z1 = x1;
  // NaN fails every comparison below, so it would never enter the bounds: the sum carries it
  // (and ∞ − ∞; either sends the leaf to the exact path)
  let sum = 0;
  // biome-ignore-start lint/complexity/useMathMinMax: conditional expressions compile without branches, if statements and Math.min do not (measured)
  for (let q = from; q < to; q++) {
    const j = list[q]!;
    const x = p[j]!;
    const y = p[j + 1]!;
    const z = p[j + 2]!;
    sum += x + y + z;
    x0 = x < x0 ? x : x0;
    y0 = y < y0 ? y : y0;
    z0 = z < z0 ? z : z0;
    x1 = x > x1 ? x : x1;
    y1 = y > y1 ? y : y1;
    z1 = z > z1 ? z : z1;
  }
  // biome-ignore-end lint/complexity/useMathMinMax: as above
  if (Number.isNaN(sum)) return false;
  nodes[at] = x0;
  nodes[at + 4] = y0;
  nodes[at + 8] = z0;
  nodes[at + 12] = x1;
  nodes[at + 16] = y1;
  nodes[at + 20] = z1;
  return true;
}

/**
 * The leaf's box triangle by triangle (the slot at word `at`, child word `w`): the bounds of the
 * triangles with every index in range and no NaN coordinate, as the builder takes them.
 */
function leafFromTriangles(
  tree: Tree,
  nodes: Float32Array,
  at: number,
  p: Float32Array,
  indices: TriangleIndices | undefined,
  w: number,
): void {
  const items = tree.items;
  const nv3 = 3 * tree.vertexCount;
  const nt = tree.itemCount;
  const first = w & 0x7ffffff;
  const end = Math.min(first + ((w >>> 27) & 15), items.length);
  let x0 = Number.POSITIVE_INFINITY;
  let y0 = x0;
  let z0 = x0;
  let x1 = Number.NEGATIVE_INFINITY;
  let y1 = x1;
  let z1 = x1;
  for (let i = first; i < end; i++) {
    const t = items[i]!;
    if (t >= nt) continue;
    const a = 3 * (indices === undefined ? 3 * t : indices[3 * t]!);
    const b = 3 * (indices === undefined ? 3 * t + 1 : indices[3 * t + 1]!);
    const c = 3 * (indices === undefined ? 3 * t + 2 : indices[3 * t + 2]!);
    if (!(a < nv3 && b < nv3 && c < nv3)) continue;
    // Math.min and Math.max carry a NaN through: then the triangle is left out
    const tx0 = Math.min(p[a]!, p[b]!, p[c]!);
    const ty0 = Math.min(p[a + 1]!, p[b + 1]!, p[c + 1]!);
    const tz0 = Math.min(p[a + 2]!, p[b + 2]!, p[c + 2]!);
    const tx1 = Math.max(p[a]!, p[b]!, p[c]!);
    const ty1 = Math.max(p[a + 1]!, p[b + 1]!, p[c + 1]!);
    const tz1 = Math.max(p[a + 2]!, p[b + 2]!, p[c + 2]!);
    if (Number.isNaN(tx0) || Number.isNaN(ty0) || Number.isNaN(tz0)) continue;
    x0 = Math.min(x0, tx0);
    y0 = Math.min(y0, ty0);
    z0 = Math.min(z0, tz0);
    x1 = Math.max(x1, tx1);
    y1 = Math.max(y1, ty1);
    z1 = Math.max(z1, tz1);
  }
  nodes[at] = x0;
  nodes[at + 4] = y0;
  nodes[at + 8] = z0;
  nodes[at + 12] = x1;
  nodes[at + 16] = y1;
  nodes[at + 20] = z1;
}

/** Slot k of the node at word o: the union of the four boxes of the node at word c. */
function unionOf(nodes: Float32Array, o: number, k: number, c: number): void {
  for (let a = 0; a < 3; a++) {
    const lo = c + 4 * a;
    const hi = lo + 12;
    // biome-ignore-start lint/complexity/useMathMinMax: conditional expressions compile without branches, Math.min does not
    const l01 = nodes[lo]! < nodes[lo + 1]! ? nodes[lo]! : nodes[lo + 1]!;
    const l23 = nodes[lo + 2]! < nodes[lo + 3]! ? nodes[lo + 2]! : nodes[lo + 3]!;
    const h01 = nodes[hi]! > nodes[hi + 1]! ? nodes[hi]! : nodes[hi + 1]!;
    const h23 = nodes[hi + 2]! > nodes[hi + 3]! ? nodes[hi + 2]! : nodes[hi + 3]!;
    nodes[o + 4 * a + k] = l01 < l23 ? l01 : l23;
    nodes[o + 12 + 4 * a + k] = h01 > h23 ? h01 : h23;
    // biome-ignore-end lint/complexity/useMathMinMax: as above
  }
}
