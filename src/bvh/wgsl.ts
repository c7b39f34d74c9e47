/**
 * glmx/bvh on the GPU: a WGSL traversal of a triangle tree (docs/bvh.md, "On the GPU"). The
 * tree's own arrays go to storage buffers as they are (`tree.nodes` is already an array of the
 * WGSL struct `BvhNode`, 112 bytes each; `tree.items` an `array<u32>`), with the caller's
 * positions (`array<f32>`, packed xyz) and indices (`array<u32>`; Uint16 indices uploaded as they
 * are and read two per word). {@link WGSL_RAYCAST} is the code to put in a shader: the structs,
 * `bvhRaycast` (nearest hit) and `bvhRaycastAny` (any hit within tMax); {@link wgslBindings}
 * declares the four buffers it reads, at the group and bindings the caller picks.
 *
 * The triangle test is the watertight one of src/watertight.ts in float32: each vertex sheared
 * once, each edge function's sign exact (float32 where its error bound shows the sign is right,
 * integer arithmetic on the float32 values otherwise, so WGSL's faithful rounding, fusion and
 * reassociation cannot change it), the same tie-break for zero edges. So an edge shared by two
 * triangles goes to exactly one of them. The box test widens every box by 2⁻¹⁹ of its largest
 * coordinate relative to the origin, more than the triangle test and the slab arithmetic can
 * stray (Ize, "Robust BVH ray traversal", JCGT 2013), so no hit is lost to rounding; boxes are
 * passed over for t by their slab on the ray's major axis only, where a triangle's t lies. No
 * arithmetic sees an infinity or a NaN (WGSL lets an implementation assume there are none): empty
 * slots are skipped by their child word, NaN and infinite vertices by their bits.
 * @module
 */

import type { Tree } from "./layout.js";
import { fitsMesh, type TriangleIndices } from "./mesh.js";

/** Stack entries of the traversal (3 per level); deeper trees fall back to a linear scan of the subtree, still exact. */
export const WGSL_STACK_SIZE = 32;

/**
 * How far `bvhRaycast`'s t may be from `bvh.raycast`'s (float64) when both report the same
 * triangle, in float32 ulps (2⁻²⁴) of the ray's scale: with δ = this · 2⁻²⁴ · L, L = ‖origin‖∞ +
 * the triangle's largest |coordinate|, |Δt| ≤ δ / (‖direction‖∞ · cos), cos the cosine between the
 * ray and the triangle's normal less δ / h (the angle the normal of a triangle of least height h can
 * turn by), and never more than (longest edge + 2δ) / ‖direction‖ (a near-degenerate triangle's t
 * is known only to its size). test/browser/bvh-webgpu.test.ts measures it.
 */
export const WGSL_RAYCAST_MAX_ULPS = 8;

/** The four arrays to upload for {@link WGSL_RAYCAST}, and the `bvhIndexFormat` to set. */
export interface WgslArrays {
  /** `tree.nodes` itself: `array<BvhNode>`. */
  readonly nodes: Float32Array;
  /** `tree.items` itself, or one 0 for a tree of no triangles (a binding holds at least 4 bytes). */
  readonly items: Uint32Array;
  /** The positions themselves (`array<f32>`), or one 0 for none. */
  readonly positions: Float32Array;
  /**
   * The indices themselves (a Uint32Array, or a Uint16Array of even length), or a copy of a
   * Uint16Array of odd length with one 0 added (`writeBuffer` takes multiples of 4 bytes), or one
   * 0 (a Uint32Array) for a mesh without indices or with none.
   */
  readonly indices: Uint32Array | Uint16Array;
  /** The pipeline constant `bvhIndexFormat`: 32, 16, or 0 without indices. */
  readonly indexFormat: 0 | 16 | 32;
}

/**
 * What to upload to the four storage buffers of {@link WGSL_RAYCAST} (docs/bvh-webgpu.md): the
 * tree's and the mesh's own arrays, copied only where WebGPU needs a multiple of 4 bytes, and at
 * least 4 (a binding cannot be empty); each array's `byteLength` is the size of its buffer
 * (`device.queue.writeBuffer(buffer, 0, array)`).
 * @param tree a tree from `buildMesh` over these positions and indices
 * @param positions packed vertex positions `[x0, y0, z0, x1, …]`
 * @param indices three vertex indices per triangle (as given to `buildMesh`), or none
 * @returns the arrays and the index format
 * @throws TypeError if `tree` is not a triangle tree built over this many vertices and triangles
 */
export function wgslArrays(tree: Tree, positions: Float32Array, indices?: TriangleIndices): WgslArrays {
  if (!fitsMesh(tree, positions, indices))
    throw new TypeError("bvh.wgslArrays: tree is not a triangle tree built over these positions and indices");
  let index: Uint32Array | Uint16Array = indices === undefined || indices.length === 0 ? new Uint32Array(1) : indices;
  if (index instanceof Uint16Array && index.length % 2 === 1) {
    const padded = new Uint16Array(index.length + 1);
    padded.set(index);
    index = padded;
  }
  return {
    nodes: tree.nodes,
    items: tree.items.length > 0 ? tree.items : new Uint32Array(1),
    positions: positions.length > 0 ? positions : new Float32Array(1),
    indices: index,
    indexFormat: indices === undefined ? 0 : indices instanceof Uint16Array ? 16 : 32,
  };
}

/**
 * Declarations of the four storage buffers {@link WGSL_RAYCAST} reads, from binding `binding` on:
 * `bvhNodes` (`tree.nodes`), `bvhItems` (`tree.items`), `bvhPositions` (the positions) and
 * `bvhIndices` (the indices: a Uint32Array, or a Uint16Array's bytes padded to a multiple of 4,
 * or any 4 bytes for a mesh without indices), all `read`.
 * @param group the bind group (default 0)
 * @param binding the first of four consecutive bindings (default 0)
 * @returns WGSL source
 * @throws RangeError for a group or binding that is not an integer ≥ 0
 */
export function wgslBindings(group = 0, binding = 0): string {
  if (!(Number.isInteger(group) && group >= 0)) throw new RangeError(`bvh.wgslBindings: group ${group}`);
  if (!(Number.isInteger(binding) && binding >= 0)) throw new RangeError(`bvh.wgslBindings: binding ${binding}`);
  const at = (k: number) => `@group(${group}) @binding(${binding + k})`;
  return `${at(0)} var<storage, read> bvhNodes: array<BvhNode>;
${at(1)} var<storage, read> bvhItems: array<u32>;
${at(2)} var<storage, read> bvhPositions: array<f32>;
${at(3)} var<storage, read> bvhIndices: array<u32>;
`;
}

/**
 * WGSL for casting rays at a glmx/bvh triangle tree (layout version 1, src/bvh/layout.ts), to add
 * to a shader that declares the buffers ({@link wgslBindings}, or the same four names by hand):
 *
 * - `override bvhIndexFormat: u32 = 32u;` 32 for Uint32 indices, 16 for Uint16, 0 for none (every
 *   three vertices a triangle); set it in the pipeline's `constants`;
 * - `struct BvhHit { t: f32, u: f32, v: f32, w: f32, triangle: i32 }`: as `bvh.raycast` gives it,
 *   `triangle` −1 for no hit (then t, u, v, w are 0);
 * - `fn bvhRaycast(origin: vec3f, direction: vec3f, tMax: f32) -> BvhHit`: the nearest hit with
 *   0 ≤ t ≤ tMax, t in the direction's units, the lowest triangle number among equal t;
 * - `fn bvhRaycastAny(origin: vec3f, direction: vec3f, tMax: f32) -> bool`: whether any triangle is
 *   hit with 0 ≤ t ≤ tMax; it stops at the first;
 * - `const BVH_NO_LIMIT = 0x1.fffffep+127f;` the largest float32, for "no tMax" (WGSL has no ∞);
 * - `struct BvhNode`, and the parts for a loop of one's own: `fn bvhMakeRay(origin, direction,
 *   tMax) -> BvhRay` and `fn bvhIntersect(ray: BvhRay, triangle: u32) -> vec4f` (the watertight
 *   test of one triangle: `(t, u, v, w)` with t in units of `ray.scale`, so the hit's t is
 *   `t · ray.scale`, or t = −1 for no hit). Other names start with `bvh_`.
 *
 * Degenerate input, as `bvh.raycast` (a miss) except where float32 cannot follow: a zero, NaN or
 * infinite direction or origin, a NaN tMax, or a direction whose largest component is outside
 * 2⁻⁶⁰ … 2⁶⁰ gives no hit; triangles with an index past the positions' end, or a NaN or infinite
 * coordinate, are never hit; degenerate triangles are never hit. Exact signs (hence watertight)
 * while coordinates relative to the origin stay within about 2⁻⁴⁰ … 2⁴⁰ (float32 products neither
 * under- nor overflow). A tree deeper than the stack allows (more than about 10 levels with three
 * children entered at each) is still traversed exactly: the subtree where the stack would overflow
 * is scanned node by node. A buffer that is not such a tree gives wrong hits but no hang: every
 * child index must lie inside its parent's subtree, and loops are bounded by the buffers' lengths.
 */
export const WGSL_RAYCAST = `// glmx/bvh WGSL_RAYCAST: rays against a glmx/bvh triangle tree (layout version 1). Generated by
// glmx (src/bvh/wgsl.ts); reads bvhNodes, bvhItems, bvhPositions and bvhIndices (bvh.wgslBindings).

const BVH_STACK_SIZE = ${WGSL_STACK_SIZE}u;
const BVH_NO_LIMIT = 0x1.fffffep+127f;
const BVH_LEAF = 0x80000000u;
const BVH_EMPTY = 0x80000000u;
const BVH_LINEAR = 0x40000000u;
const BVH_NODE = 0x07ffffffu;
// the box widening, relative to the box's largest |coordinate − origin|: 32 float32 roundings
const BVH_BOX_PAD = 0x1p-19f;
// a direction component below this (of the largest, scaled to 1 … 2) is taken as parallel
const BVH_PARALLEL = 0x1p-40f;
// beyond this times |a| + |b|, the float32 a − b has the exact sign of px·qy − py·qx
const BVH_EDGE_BOUND = 0x1p-21f;
// the value of an edge function that is not 0 but rounded to 0 or the wrong sign
const BVH_TINY = 0x1p-126f;
// t limit after scaling: beyond every t of coordinates within 2^40
const BVH_T_CAP = 0x1p64f;

override bvhIndexFormat: u32 = 32u;

struct BvhNode {
  minX: vec4f, minY: vec4f, minZ: vec4f,
  maxX: vec4f, maxY: vec4f, maxZ: vec4f,
  child: vec4u,
}

struct BvhHit { t: f32, u: f32, v: f32, w: f32, triangle: i32 }

struct BvhRay {
  valid: bool,
  origin: vec3f,
  // the direction times scale (a power of two): its largest |component| in [1, 2)
  direction: vec3f,
  // 1 / direction, 0 on a parallel axis
  inverse: vec3f,
  parallel: vec3<bool>,
  // kx, ky, kz: kz the major axis (the first of the largest), kx and ky swapped if it is negative
  axes: vec3u,
  // d[kx] / d[kz], d[ky] / d[kz], 1 / d[kz]
  shear: vec3f,
  // t = t' · scale, where t' is in units of the scaled direction
  scale: f32,
  // tMax in units of the scaled direction
  limit: f32,
}

fn bvh_finite(x: f32) -> bool {
  return (bitcast<u32>(x) & 0x7f800000u) != 0x7f800000u;
}

fn bvh_finite3(v: vec3f) -> bool {
  return bvh_finite(v.x) && bvh_finite(v.y) && bvh_finite(v.z);
}

fn bvhMakeRay(origin: vec3f, direction: vec3f, tMax: f32) -> BvhRay {
  var r: BvhRay;
  r.valid = false;
  if (!bvh_finite3(origin) || !bvh_finite3(direction) || !bvh_finite(tMax) || !(tMax >= 0.0)) {
    return r;
  }
  let a = abs(direction);
  let e = (bitcast<u32>(max(a.x, max(a.y, a.z))) >> 23u) & 0xffu;
  if (e < 67u || e > 187u) {
    return r;
  }
  // scale = 2^(127 − e), exactly; its inverse 2^(e − 127)
  let scale = bitcast<f32>((254u - e) << 23u);
  let unscale = bitcast<f32>(e << 23u);
  let d = direction * scale;
  let ad = abs(d);
  var kz = 2u;
  if (ad.x >= ad.y && ad.x >= ad.z) {
    kz = 0u;
  } else if (ad.y >= ad.z) {
    kz = 1u;
  }
  var kx = (kz + 1u) % 3u;
  var ky = (kx + 1u) % 3u;
  if (d[kz] < 0.0) {
    let k = kx;
    kx = ky;
    ky = k;
  }
  r.valid = true;
  r.origin = origin;
  r.direction = d;
  r.parallel = ad < vec3f(BVH_PARALLEL);
  r.inverse = select(vec3f(1.0) / select(d, vec3f(1.0), r.parallel), vec3f(0.0), r.parallel);
  r.axes = vec3u(kx, ky, kz);
  r.shear = vec3f(d[kx] / d[kz], d[ky] / d[kz], 1.0 / d[kz]);
  r.scale = scale;
  r.limit = min(tMax, BVH_T_CAP * scale) * unscale;
  return r;
}

// the position of vertex i
fn bvh_vertex(i: u32) -> vec3f {
  return vec3f(bvhPositions[3u * i], bvhPositions[3u * i + 1u], bvhPositions[3u * i + 2u]);
}

// the index at k of the index buffer, in bvhIndexFormat
fn bvh_index(k: u32) -> u32 {
  if (bvhIndexFormat == 16u) {
    return (bvhIndices[k >> 1u] >> ((k & 1u) * 16u)) & 0xffffu;
  }
  if (bvhIndexFormat == 32u) {
    return bvhIndices[k];
  }
  return k;
}

// p relative to the origin, sheared onto the ray: (x − sx·z, y − sy·z, z)
fn bvh_shear(r: BvhRay, p: vec3f) -> vec3f {
  let q = p - r.origin;
  let z = q[r.axes.z];
  return vec3f(q[r.axes.x] - r.shear.x * z, q[r.axes.y] - r.shear.y * z, z);
}

// |x| as (significand, biased exponent): |x| = m · 2^(e − 150), subnormals exactly
fn bvh_magnitude(x: f32) -> vec2u {
  let bits = bitcast<u32>(x);
  let e = (bits >> 23u) & 0xffu;
  let m = bits & 0x7fffffu;
  if (e == 0u) {
    return vec2u(m, 1u);
  }
  return vec2u(m | 0x800000u, e);
}

// the product of two 24-bit significands, exactly, as 24-bit limbs (high, low)
fn bvh_product(a: u32, b: u32) -> vec2u {
  let ah = a >> 12u;
  let al = a & 0xfffu;
  let bh = b >> 12u;
  let bl = b & 0xfffu;
  let mid = ah * bl + al * bh;
  let low = al * bl + ((mid & 0xfffu) << 12u);
  return vec2u(ah * bh + (mid >> 12u) + (low >> 24u), low & 0xffffffu);
}

// the bit length of a 48-bit (high, low) value
fn bvh_bits(p: vec2u) -> u32 {
  if (p.x != 0u) {
    return 56u - countLeadingZeros(p.x);
  }
  return 32u - countLeadingZeros(p.y);
}

// p · 2^s for s < 48 where the result stays below 2^48
fn bvh_shift(p: vec2u, s: u32) -> vec2u {
  var high = p.x;
  var low = p.y;
  var k = s;
  if (k >= 24u) {
    high = low;
    low = 0u;
    k = k - 24u;
  }
  if (k == 0u) {
    return vec2u(high, low);
  }
  return vec2u(((high << k) | (low >> (24u - k))) & 0xffffffu, (low << k) & 0xffffffu);
}

// the sign of x (−1, 0, 1), read from its bits (a subnormal is not 0)
fn bvh_sign(x: f32) -> i32 {
  let bits = bitcast<u32>(x);
  if ((bits & 0x7fffffffu) == 0u) {
    return 0;
  }
  return select(1, -1, (bits >> 31u) != 0u);
}

// the exact sign of a·b − c·d for finite float32 values, in integer arithmetic
fn bvh_exact_sign(a: f32, b: f32, c: f32, d: f32) -> i32 {
  let sp = bvh_sign(a) * bvh_sign(b);
  let sq = bvh_sign(c) * bvh_sign(d);
  if (sq == 0 || sp == -sq) {
    return sp;
  }
  if (sp == 0) {
    return -sq;
  }
  let ma = bvh_magnitude(a);
  let mb = bvh_magnitude(b);
  let mc = bvh_magnitude(c);
  let md = bvh_magnitude(d);
  var p = bvh_product(ma.x, mb.x);
  var q = bvh_product(mc.x, md.x);
  let pe = ma.y + mb.y;
  let qe = mc.y + md.y;
  let pt = pe + bvh_bits(p);
  let qt = qe + bvh_bits(q);
  var order = 0;
  if (pt != qt) {
    order = select(-1, 1, pt > qt);
  } else {
    if (pe > qe) {
      p = bvh_shift(p, pe - qe);
    } else if (qe > pe) {
      q = bvh_shift(q, qe - pe);
    }
    if (p.x != q.x) {
      order = select(-1, 1, p.x > q.x);
    } else if (p.y != q.y) {
      order = select(-1, 1, p.y > q.y);
    }
  }
  return sp * order;
}

// the edge function px·qy − py·qx with its exact sign; edge(q, p) has the opposite sign
fn bvh_edge(px: f32, py: f32, qx: f32, qy: f32) -> f32 {
  let a = px * qy;
  let b = py * qx;
  let e = a - b;
  if (abs(e) > BVH_EDGE_BOUND * (abs(a) + abs(b))) {
    return e;
  }
  let s = bvh_exact_sign(px, qy, py, qx);
  if (s > 0) {
    return select(BVH_TINY, e, e > 0.0);
  }
  if (s < 0) {
    return select(-BVH_TINY, e, e < 0.0);
  }
  return 0.0;
}

// the order of x and y: 1, 0 or −1
fn bvh_compare(x: f32, y: f32) -> f32 {
  return select(0.0, 1.0, x > y) - select(0.0, 1.0, x < y);
}

// whether a zero edge from p to q is kept by the tie-break (src/watertight.ts, ownsZeroEdges):
// the ray moved by the infinitesimal (ε, ε²) crosses it inward
fn bvh_owns(orientation: f32, p: vec3f, q: vec3f) -> bool {
  var d = bvh_compare(q.y, p.y);
  if (d == 0.0) {
    d = bvh_compare(p.x, q.x);
  }
  return orientation * d > 0.0;
}

// whether the index buffer holds triangle t's three indices
fn bvh_indexed(t: u32) -> bool {
  if (bvhIndexFormat == 16u) {
    return 3u * t + 2u < 2u * arrayLength(&bvhIndices);
  }
  return bvhIndexFormat != 32u || 3u * t + 2u < arrayLength(&bvhIndices);
}

fn bvhIntersect(r: BvhRay, triangle: u32) -> vec4f {
  let miss = vec4f(-1.0, 0.0, 0.0, 0.0);
  let nv = arrayLength(&bvhPositions) / 3u;
  if (triangle >= 0x20000000u || !bvh_indexed(triangle)) {
    return miss;
  }
  let ia = bvh_index(3u * triangle);
  let ib = bvh_index(3u * triangle + 1u);
  let ic = bvh_index(3u * triangle + 2u);
  if (ia >= nv || ib >= nv || ic >= nv) {
    return miss;
  }
  let pa = bvh_vertex(ia);
  let pb = bvh_vertex(ib);
  let pc = bvh_vertex(ic);
  if (!bvh_finite3(pa) || !bvh_finite3(pb) || !bvh_finite3(pc)) {
    return miss;
  }
  let a = bvh_shear(r, pa);
  let b = bvh_shear(r, pb);
  let c = bvh_shear(r, pc);
  // u weighs a (edge b → c), v weighs b (edge c → a), w weighs c (edge a → b)
  let u = bvh_edge(c.x, c.y, b.x, b.y);
  let v = bvh_edge(a.x, a.y, c.x, c.y);
  if ((u < 0.0 && v > 0.0) || (u > 0.0 && v < 0.0)) {
    return miss;
  }
  let w = bvh_edge(b.x, b.y, a.x, a.y);
  if ((u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0)) {
    return miss;
  }
  let det = u + v + w;
  if (det == 0.0) {
    return miss;
  }
  let orientation = select(-1.0, 1.0, det > 0.0);
  if (u == 0.0 && !bvh_owns(orientation, b, c)) {
    return miss;
  }
  if (v == 0.0 && !bvh_owns(orientation, c, a)) {
    return miss;
  }
  if (w == 0.0 && !bvh_owns(orientation, a, b)) {
    return miss;
  }
  let ts = r.shear.z * (u * a.z + v * b.z + w * c.z);
  if ((det > 0.0 && !(ts >= 0.0)) || (det < 0.0 && !(ts <= 0.0))) {
    return miss;
  }
  return vec4f(ts / det, u / det, v / det, w / det);
}

struct bvh_Span { near: vec4f, far: vec4f }

// one axis of the slab test: lo, hi the widened box relative to the origin
fn bvh_span(lo: vec4f, hi: vec4f, inverse: f32, parallel: bool) -> bvh_Span {
  if (parallel) {
    let inside = (lo <= vec4f(0.0)) & (hi >= vec4f(0.0));
    return bvh_Span(vec4f(0.0), select(vec4f(-1.0), vec4f(BVH_NO_LIMIT), inside));
  }
  let a = lo * inverse;
  let b = hi * inverse;
  return bvh_Span(min(a, b), max(a, b));
}

// the four children's boxes against the ray up to t' = limit: each entered child's entry t' on
// the major axis (a lower bound of every t' in it), −1 for the others (not checked: empty slots)
fn bvh_slabs(n: BvhNode, r: BvhRay, limit: f32) -> vec4f {
  let lx = n.minX - vec4f(r.origin.x);
  let ly = n.minY - vec4f(r.origin.y);
  let lz = n.minZ - vec4f(r.origin.z);
  let hx = n.maxX - vec4f(r.origin.x);
  let hy = n.maxY - vec4f(r.origin.y);
  let hz = n.maxZ - vec4f(r.origin.z);
  let m = max(max(max(abs(lx), abs(hx)), max(abs(ly), abs(hy))), max(abs(lz), abs(hz)));
  let pad = m * BVH_BOX_PAD;
  let x = bvh_span(lx - pad, hx + pad, r.inverse.x, r.parallel.x);
  let y = bvh_span(ly - pad, hy + pad, r.inverse.y, r.parallel.y);
  let z = bvh_span(lz - pad, hz + pad, r.inverse.z, r.parallel.z);
  let near = max(max(x.near, y.near), max(z.near, vec4f(0.0)));
  let far = min(min(x.far, y.far), z.far);
  var major = z.near;
  if (r.axes.z == 0u) {
    major = x.near;
  } else if (r.axes.z == 1u) {
    major = y.near;
  }
  major = max(major, vec4f(0.0));
  let entered = (near <= far) & (major <= vec4f(limit));
  return select(vec4f(-1.0), major, entered);
}

// tests the leaf with child word c, keeping the nearest hit in best (t', u, v, w) and triangle
// (any: stops at the first hit); returns whether a hit was found
fn bvh_leaf(r: BvhRay, c: u32, best: ptr<function, vec4f>, triangle: ptr<function, i32>) -> bool {
  let count = (c >> 27u) & 15u;
  let first = c & BVH_NODE;
  var found = false;
  if (first + count > arrayLength(&bvhItems)) {
    return false;
  }
  for (var k = first; k < first + count; k = k + 1u) {
    let tri = bvhItems[k];
    let h = bvhIntersect(r, tri);
    if (h.x >= 0.0 && (h.x < (*best).x || (h.x == (*best).x && (*triangle < 0 || i32(tri) < *triangle)))) {
      *best = h;
      *triangle = i32(tri);
      found = true;
    }
  }
  return found;
}

fn bvh_traverse(r: BvhRay, stopAtFirst: bool) -> BvhHit {
  var best = vec4f(r.limit, 0.0, 0.0, 0.0);
  var triangle = -1;
  var stackWord: array<u32, BVH_STACK_SIZE>;
  var stackEnd: array<u32, BVH_STACK_SIZE>;
  var stackNear: array<f32, BVH_STACK_SIZE>;
  var sp = 0u;
  let count = arrayLength(&bvhNodes);
  // the current entry: a child word (an inner node, a leaf, or BVH_LINEAR | node: the nodes from
  // there to end scanned in order), and the end of its subtree
  var word = 0u;
  var end = count;
  loop {
    if ((word & BVH_LEAF) != 0u) {
      if (bvh_leaf(r, word, &best, &triangle) && stopAtFirst) {
        break;
      }
    } else if ((word & BVH_LINEAR) != 0u) {
      let at = word & BVH_NODE;
      let node = bvhNodes[at];
      let near = bvh_slabs(node, r, best.x);
      var found = false;
      for (var k = 0u; k < 4u; k = k + 1u) {
        let c = node.child[k];
        if ((c & BVH_LEAF) != 0u && c != BVH_EMPTY && near[k] >= 0.0) {
          found = bvh_leaf(r, c, &best, &triangle) || found;
        }
      }
      if (found && stopAtFirst) {
        break;
      }
      if (at + 1u < end) {
        word = BVH_LINEAR | (at + 1u);
        continue;
      }
    } else if (word < end) {
      let node = bvhNodes[word];
      let near = bvh_slabs(node, r, best.x);
      // the children to enter, with the end of each inner one's subtree (the next inner sibling)
      var key = array<f32, 4>(0.0, 0.0, 0.0, 0.0);
      var slot = array<u32, 4>(0u, 0u, 0u, 0u);
      var hits = 0u;
      for (var k = 0u; k < 4u; k = k + 1u) {
        let c = node.child[k];
        let inner = (c & BVH_LEAF) == 0u;
        if (c == BVH_EMPTY || (inner && !(c > word && c < end)) || near[k] < 0.0) {
          continue;
        }
        // insertion by entry t', nearest first
        var j = hits;
        while (j > 0u && key[j - 1u] > near[k]) {
          key[j] = key[j - 1u];
          slot[j] = slot[j - 1u];
          j = j - 1u;
        }
        key[j] = near[k];
        slot[j] = k;
        hits = hits + 1u;
      }
      if (hits > 0u) {
        if (sp + hits - 1u > BVH_STACK_SIZE) {
          // no room for the children: scan this subtree's nodes in order instead
          word = BVH_LINEAR | word;
          continue;
        }
        var ends = vec4u(end);
        for (var k = 0u; k < 4u; k = k + 1u) {
          let c = node.child[k];
          if ((c & BVH_LEAF) != 0u || !(c > word && c < end)) {
            continue;
          }
          for (var j = 0u; j < 4u; j = j + 1u) {
            let s = node.child[j];
            if ((s & BVH_LEAF) == 0u && s > c && s < ends[k]) {
              ends[k] = s;
            }
          }
        }
        for (var j = hits - 1u; j > 0u; j = j - 1u) {
          stackWord[sp] = node.child[slot[j]];
          stackEnd[sp] = ends[slot[j]];
          stackNear[sp] = key[j];
          sp = sp + 1u;
        }
        word = node.child[slot[0]];
        end = ends[slot[0]];
        continue;
      }
    }
    // the next entry that may still hold a nearer hit
    var next = false;
    while (sp > 0u) {
      sp = sp - 1u;
      if (stackNear[sp] <= best.x) {
        word = stackWord[sp];
        end = stackEnd[sp];
        next = true;
        break;
      }
    }
    if (!next) {
      break;
    }
  }
  if (triangle < 0) {
    return BvhHit(0.0, 0.0, 0.0, 0.0, -1);
  }
  return BvhHit(best.x * r.scale, best.y, best.z, best.w, triangle);
}

fn bvhRaycast(origin: vec3f, direction: vec3f, tMax: f32) -> BvhHit {
  let r = bvhMakeRay(origin, direction, tMax);
  if (!r.valid) {
    return BvhHit(0.0, 0.0, 0.0, 0.0, -1);
  }
  return bvh_traverse(r, false);
}

fn bvhRaycastAny(origin: vec3f, direction: vec3f, tMax: f32) -> bool {
  let r = bvhMakeRay(origin, direction, tMax);
  return r.valid && bvh_traverse(r, true).triangle >= 0;
}
`;
