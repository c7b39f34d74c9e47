/**
 * Refitting a triangle tree to moved vertices (`refit`): the topology stays, every box is
 * recomputed bottom-up.
 *
 * The leaves' boxes come from one pass over the triangles in the caller's order (the indices
 * and, in most meshes, the positions read front to back, which the memory system streams), each
 * triangle widening the box of the leaf that holds it (24 bytes a leaf, so that scattered part
 * stays in cache). Reading the triangles leaf by leaf instead, as the tree
 * orders them, jumps through the indices and positions at every triangle (measured: about twice
 * the time on a 100k-triangle mesh). Then one pass from the last node to the first (children
 * come after their parents, src/bvh/layout.ts) writes the leaf boxes and the unions.
 * @module
 */
import { CHILD_WORDS, EMPTY, LEAF, NODE_WORDS, type Tree } from "./layout.js";
import { fitsMesh, type TriangleIndices } from "./mesh.js";

/** Per tree: the leaf of each triangle (leaves numbered as {@link writeBoxes} meets them), computed once. */
const leafOfTriangle = /* @__PURE__ */ new WeakMap<Tree, { map: Uint32Array; leaves: number }>();
/** The leaves' boxes during a refit, 6 per leaf. */
let leafBoxes: Float32Array | null = null;

/** The leaf number of each triangle, leaves numbered from the last node's first slot on. */
function leavesOf(tree: Tree): { map: Uint32Array; leaves: number } {
  const known = leafOfTriangle.get(tree);
  if (known !== undefined && known.map.length === tree.itemCount) return known;
  const n = tree.itemCount;
  const map = new Uint32Array(n);
  const nodes = tree.nodes;
  const links = tree.links;
  const items = tree.items;
  let leaves = 0;
  for (let o = nodes.length - NODE_WORDS; o >= 0; o -= NODE_WORDS) {
    for (let k = 0; k < 4; k++) {
      const w = links[o + CHILD_WORDS + k]!;
      if (w < LEAF || w === EMPTY) continue;
      const first = w & 0x7ffffff;
      const end = Math.min(first + ((w >>> 27) & 15), items.length);
      for (let i = first; i < end; i++) {
        const t = items[i]!;
        if (t < n) map[t] = leaves;
      }
      leaves++;
    }
  }
  const entry = { map, leaves };
  leafOfTriangle.set(tree, entry);
  return entry;
}

/**
 * Recomputes the tree's boxes for new positions of the same vertices (a skinned or morphed mesh
 * after `batch.skinPoints`, or any edit that keeps the vertex count and the triangles): each
 * leaf's box becomes the exact bounds of its triangles' vertices, each inner box the union of
 * its node's. Every query stays exact on the new positions (the tree may be slower than a
 * rebuild's where the mesh moved far). The tree's arrays are written in place; the first refit
 * of a tree makes a map from triangles to leaves (4 bytes a triangle, kept while the tree is).
 *
 * Degenerate input: a triangle with a NaN coordinate or an index past the positions' end is
 * left out of the boxes (it is never hit), as `buildMesh` leaves it out; a leaf of such
 * triangles only gets the empty box.
 * Positions or indices the tree was not built over (another vertex or triangle count) change
 * nothing and give false.
 * @param tree a tree from `buildMesh`
 * @param positions the moved vertex positions, as many vertices as at build
 * @param indices three vertex indices per triangle (as given to `buildMesh`)
 * @returns true, or false if the positions do not fit the tree
 */
export function refit(tree: Tree, positions: Float32Array, indices?: TriangleIndices): boolean {
  if (!fitsMesh(tree, positions, indices)) return false;
  const { map, leaves } = leavesOf(tree);
  if (leafBoxes === null || leafBoxes.length < 6 * leaves) leafBoxes = new Float32Array(Math.max(6 * leaves, 6144));
  const boxes = leafBoxes;
  for (let l = 0; l < 6 * leaves; l += 6) {
    boxes[l] = boxes[l + 1] = boxes[l + 2] = Number.POSITIVE_INFINITY;
    boxes[l + 3] = boxes[l + 4] = boxes[l + 5] = Number.NEGATIVE_INFINITY;
  }
  growLeaves(boxes, map, positions, indices, tree.itemCount);
  writeBoxes(tree, boxes);
  return true;
}

/**
 * Widens each triangle's leaf box by the triangle. A triangle with an index past the end or a
 * NaN coordinate is left out (it is never hit, and the builder leaves it out too). The minima
 * and maxima are conditional expressions, which V8 compiles without branches here (measured:
 * 2.7x faster than if statements, 1.6x than Math.min and Math.max, on a 100k-triangle mesh).
 */
function growLeaves(
  boxes: Float32Array,
  map: Uint32Array,
  p: Float32Array,
  indices: TriangleIndices | undefined,
  n: number,
): void {
  const nv3 = 3 * Math.floor(p.length / 3);
  for (let t = 0; t < n; t++) {
    const a = 3 * (indices === undefined ? 3 * t : indices[3 * t]!);
    const b = 3 * (indices === undefined ? 3 * t + 1 : indices[3 * t + 1]!);
    const c = 3 * (indices === undefined ? 3 * t + 2 : indices[3 * t + 2]!);
    if (!(a < nv3 && b < nv3 && c < nv3)) continue;
    const ax = p[a]!;
    const ay = p[a + 1]!;
    const az = p[a + 2]!;
    const bx = p[b]!;
    const by = p[b + 1]!;
    const bz = p[b + 2]!;
    const cx = p[c]!;
    const cy = p[c + 1]!;
    const cz = p[c + 2]!;
    // one test for the usual case: the sum is NaN only for a NaN coordinate (or infinities of both signs)
    if (Number.isNaN(ax + ay + az + bx + by + bz + cx + cy + cz) && hasNaN(ax, ay, az, bx, by, bz, cx, cy, cz))
      continue;
    const l = 6 * map[t]!;
    const x0 = boxes[l]!;
    const y0 = boxes[l + 1]!;
    const z0 = boxes[l + 2]!;
    const x1 = boxes[l + 3]!;
    const y1 = boxes[l + 4]!;
    const z1 = boxes[l + 5]!;
    // biome-ignore-start lint/complexity/useMathMinMax: conditional expressions compile without branches, Math.min does not (measured, see above)
    const mx = ax < bx ? ax : bx;
    const my = ay < by ? ay : by;
    const mz = az < bz ? az : bz;
    const Mx = ax > bx ? ax : bx;
    const My = ay > by ? ay : by;
    const Mz = az > bz ? az : bz;
    const nx = mx < cx ? mx : cx;
    const ny = my < cy ? my : cy;
    const nz = mz < cz ? mz : cz;
    const Nx = Mx > cx ? Mx : cx;
    const Ny = My > cy ? My : cy;
    const Nz = Mz > cz ? Mz : cz;
    boxes[l] = nx < x0 ? nx : x0;
    boxes[l + 1] = ny < y0 ? ny : y0;
    boxes[l + 2] = nz < z0 ? nz : z0;
    boxes[l + 3] = Nx > x1 ? Nx : x1;
    boxes[l + 4] = Ny > y1 ? Ny : y1;
    boxes[l + 5] = Nz > z1 ? Nz : z1;
    // biome-ignore-end lint/complexity/useMathMinMax: as above
  }
}

/**
 * The leaves' boxes into their slots and the unions into the inner slots, from the last node to
 * the first (the order {@link leavesOf} numbers the leaves in).
 */
function writeBoxes(tree: Tree, boxes: Float32Array): void {
  const nodes = tree.nodes;
  const links = tree.links;
  const count = nodes.length / NODE_WORDS;
  let l = 0;
  for (let n = count - 1; n >= 0; n--) {
    const o = NODE_WORDS * n;
    for (let k = 0; k < 4; k++) {
      const w = links[o + CHILD_WORDS + k]!;
      if (w === EMPTY) continue;
      if (w >= LEAF) {
        nodes[o + k] = boxes[l]!;
        nodes[o + 4 + k] = boxes[l + 1]!;
        nodes[o + 8 + k] = boxes[l + 2]!;
        nodes[o + 12 + k] = boxes[l + 3]!;
        nodes[o + 16 + k] = boxes[l + 4]!;
        nodes[o + 20 + k] = boxes[l + 5]!;
        l += 6;
      } else if (w > n && w < count) {
        unionOf(nodes, o, k, NODE_WORDS * w);
      }
    }
  }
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

function hasNaN(...v: number[]): boolean {
  return v.some(Number.isNaN);
}
