/**
 * Bounding volume hierarchies (`glmx/bvh`, also `bvh` from the root; docs/bvh.md): a tree over
 * a mesh's triangles for nearest-hit and any-hit rays, closest points and refitting after
 * skinning, and a tree over many boxes for frustum culling and picking. The inputs are the flat
 * arrays the rest of glmx uses (positions `[x0, y0, z0, x1, …]` in a Float32Array, indices in a
 * Uint16Array or Uint32Array, boxes `[cx, cy, cz, ex, ey, ez]`), and they are never changed: the
 * tree keeps its own triangle order and reports triangles by their number in the caller's indices.
 *
 * A tree is a plain object of typed arrays (its layout: src/bvh/layout.ts), so it can go to a
 * worker with `postMessage`, be stored, and be used again without a rebuild.
 * @module bvh
 */

export { buildBoxes, cullBoxes, raycastBoxes, refitBoxes } from "./bvh/boxes.js";
export type { BuildOptions } from "./bvh/build.js";
export { closestPoint } from "./bvh/closest.js";
export { BVH_FORMAT, BVH_VERSION, type Tree, type TreeKind } from "./bvh/layout.js";
export { buildMesh, type TriangleIndices } from "./bvh/mesh.js";
export { raycast, raycastAny, raycastMany } from "./bvh/ray.js";
export { refit } from "./bvh/refit.js";
export {
  type PlaceOptions,
  placeBoxes,
  placeMesh,
  type ResidentBoxes,
  type ResidentMesh,
} from "./bvh/wasm.js";
export {
  WGSL_RAYCAST,
  WGSL_RAYCAST_MAX_ULPS,
  WGSL_STACK_SIZE,
  type WgslArrays,
  wgslArrays,
  wgslBindings,
} from "./bvh/wgsl.js";
