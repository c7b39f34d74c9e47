/**
 * Trees over a mesh's triangles: `buildMesh`, and what every mesh query checks first (that the
 * tree was built over these positions and indices).
 * @module
 */
import { put, span } from "../batch/backend.js";
import { allocateItemBounds, type BuildOptions, buildTree, type ItemBounds, WASM_ITEMS } from "./build.js";
import { isTree, type Tree } from "./layout.js";

/** Triangle vertex indices: 2 or 4 bytes each, three per triangle. */
export type TriangleIndices = Uint16Array | Uint32Array;

/** The number of triangles: whole triples of `indices`, or of vertices when there are none. */
export function triangleCount(positions: Float32Array, indices: TriangleIndices | undefined): number {
  return Math.floor((indices === undefined ? Math.floor(positions.length / 3) : indices.length) / 3);
}

/**
 * Whether `tree` is a triangle tree built over positions with this many vertices and this many
 * triangles: what every mesh query requires (otherwise it answers as if nothing were hit).
 */
export function fitsMesh(tree: Tree, positions: Float32Array, indices: TriangleIndices | undefined): boolean {
  return (
    isTree(tree, "triangles") &&
    tree.vertexCount === Math.floor(positions.length / 3) &&
    tree.itemCount === triangleCount(positions, indices)
  );
}

/**
 * Builds a tree over a mesh's triangles (see docs/bvh.md and src/bvh/layout.ts): binned SAH into
 * a binary tree, collapsed to 4-wide nodes. The inputs are not changed; the tree reports
 * triangles by their number in `indices` (triangle `k` is `indices[3k … 3k + 2]`, or vertices
 * `3k … 3k + 2` without indices).
 *
 * Degenerate input: no triangles give a tree of one empty node (every query misses); a
 * triangle with an index past the positions' end or a NaN coordinate is kept (so that `refit`
 * can give it a box later) under an empty box, as it can never be hit; zero-area triangles are
 * kept as any other; triangles that all share one point are split at the median of their order.
 * @param positions packed vertex positions `[x0, y0, z0, x1, …]`
 * @param indices three vertex indices per triangle (default: every three vertices)
 * @param options `leafSize` (1 … 15, default 9) and `strategy` (`"sah"`, default, or `"center"`)
 * @returns the tree
 * @throws RangeError for a leafSize or strategy outside those, or more than 2²⁷ triangles
 */
export function buildMesh(positions: Float32Array, indices?: TriangleIndices, options?: BuildOptions): Tree {
  return buildTree(triangleBounds(positions, indices), "triangles", Math.floor(positions.length / 3), options);
}

/** The builder's item bounds of every triangle: its vertices' bounds, the empty box for one never hit. */
export function triangleBounds(positions: Float32Array, indices: TriangleIndices | undefined): ItemBounds {
  const nv = Math.floor(positions.length / 3);
  const n = triangleCount(positions, indices);
  // on wasm: the positions (16 bytes readable past the last vertex) and indices after the tree
  const positionBytes = Math.ceil((12 * nv + 16) / 16) * 16;
  const items = allocateItemBounds(n, positionBytes + (indices === undefined ? 0 : indices.BYTES_PER_ELEMENT * 3 * n));
  const wasm = items.wasm;
  if (wasm !== null) {
    const buffer = wasm.memory.buffer;
    put(new Float32Array(buffer, wasm.extra, 3 * nv), span(positions, 0, 3 * nv), 0);
    const at = wasm.extra + positionBytes;
    if (indices instanceof Uint16Array) new Uint16Array(buffer, at, 3 * n).set(indices.subarray(0, 3 * n));
    else if (indices !== undefined) put(new Uint32Array(buffer, at, 3 * n), span(indices, 0, 3 * n), 0);
    wasm.kernels.triangleBounds(n, nv, wasm.extra, at, indices?.BYTES_PER_ELEMENT ?? 0, WASM_ITEMS);
    return items;
  }
  const f = items.f;
  const w = items.i;
  const p = positions;
  for (let t = 0; t < n; t++) {
    const o = 8 * t;
    const ia = indices === undefined ? 3 * t : indices[3 * t]!;
    const ib = indices === undefined ? 3 * t + 1 : indices[3 * t + 1]!;
    const ic = indices === undefined ? 3 * t + 2 : indices[3 * t + 2]!;
    w[o + 3] = t;
    if (ia < nv && ib < nv && ic < nv) {
      const ax = p[3 * ia]!;
      const ay = p[3 * ia + 1]!;
      const az = p[3 * ia + 2]!;
      const bx = p[3 * ib]!;
      const by = p[3 * ib + 1]!;
      const bz = p[3 * ib + 2]!;
      const cx = p[3 * ic]!;
      const cy = p[3 * ic + 1]!;
      const cz = p[3 * ic + 2]!;
      // Math.min and Math.max give NaN for a NaN coordinate: such a triangle gets the empty box below
      const x0 = Math.min(ax, bx, cx);
      const y0 = Math.min(ay, by, cy);
      const z0 = Math.min(az, bz, cz);
      const x1 = Math.max(ax, bx, cx);
      const y1 = Math.max(ay, by, cy);
      const z1 = Math.max(az, bz, cz);
      if (
        !(
          Number.isNaN(x0) ||
          Number.isNaN(y0) ||
          Number.isNaN(z0) ||
          Number.isNaN(x1) ||
          Number.isNaN(y1) ||
          Number.isNaN(z1)
        )
      ) {
        f[o] = x0;
        f[o + 1] = y0;
        f[o + 2] = z0;
        f[o + 4] = x1;
        f[o + 5] = y1;
        f[o + 6] = z1;
        continue;
      }
    }
    f[o] = f[o + 1] = f[o + 2] = Number.POSITIVE_INFINITY;
    f[o + 4] = f[o + 5] = f[o + 6] = Number.NEGATIVE_INFINITY;
  }
  return items;
}
