/**
 * The watertight ray–triangle test (Woop, Benthin and Wald, "Watertight Ray/Triangle
 * Intersection", JCGT 2(1), 2013), in float64, shared by `geometry.rayTriangle`,
 * `batch.raycastMesh`'s js backend and glmx/bvh's rays: one code, so that their triangles, t and
 * weights agree bit for bit by construction. Not exported from the package.
 *
 * The ray is sheared onto its major axis ({@link shearRay}); each vertex is then sheared the
 * same way by every caller (`x = (p[kx] − ox) − sx·(p[kz] − oz)`, the same for y, and
 * `z = p[kz] − oz`), so a vertex shared by two triangles has the same sheared coordinates in
 * both, and an edge's function is computed from the same values, exactly negated
 * ({@link shearedHit}). Each edge function's sign is exact for those sheared coordinates: the
 * float64 value where its error bound (Shewchuk's ccwerrboundA) shows the sign is right, the
 * exact value (Dekker's products, Shewchuk's expansion difference) rounded once otherwise. So a
 * triangle is hit exactly when the ray's sheared origin is in the sheared triangle (the
 * vertices rounded once each, by at most 2⁻⁵² of the ray's scale, which is what lets a BVH's
 * box test bound them), and a ray through a shared edge or vertex is given to exactly one
 * triangle by a fixed infinitesimal offset of the ray (a tie-break). Both facings are hit.
 * Exact while no product under- or overflows (coordinates relative to the origin within about
 * 1e-140 … 1e140).
 * @module
 */

/**
 * The sheared ray of the last {@link shearRay}: `[kx, ky, kz, sx, sy, sz, ox, oy, oz, dkz]`
 * (the axes, with kx and ky swapped when the direction's kz component is negative; the shear
 * `d[kx] / d[kz]`, `d[ky] / d[kz]`, `1 / d[kz]`; the origin's kx, ky, kz coordinates; `d[kz]`).
 */
export const ray = /* @__PURE__ */ new Float64Array(10);

/** The weights `[u, v, w]` of a, b, c at the last hit {@link shearedHit} reported. */
export const hitWeights = /* @__PURE__ */ new Float64Array(3);

/**
 * Shears the ray into {@link ray}: kz the direction's major axis (the first of the largest),
 * kx and ky the next two. Returns false (and leaves `ray` alone) for a zero or NaN major component.
 */
export function shearRay(ox: number, oy: number, oz: number, dx: number, dy: number, dz: number): boolean {
  const adx = Math.abs(dx);
  const ady = Math.abs(dy);
  const adz = Math.abs(dz);
  let kz = 2;
  if (adx >= ady && adx >= adz) kz = 0;
  else if (ady >= adz) kz = 1;
  let kx = kz === 2 ? 0 : kz + 1;
  let ky = kx === 2 ? 0 : kx + 1;
  const dkz = kz === 0 ? dx : kz === 1 ? dy : dz;
  if (!(dkz !== 0) || Number.isNaN(dkz)) return false;
  if (dkz < 0) {
    const s = kx;
    kx = ky;
    ky = s;
  }
  const r = ray;
  r[0] = kx;
  r[1] = ky;
  r[2] = kz;
  r[3] = (kx === 0 ? dx : kx === 1 ? dy : dz) / dkz;
  r[4] = (ky === 0 ? dx : ky === 1 ? dy : dz) / dkz;
  r[5] = 1 / dkz;
  r[6] = kx === 0 ? ox : kx === 1 ? oy : oz;
  r[7] = ky === 0 ? ox : ky === 1 ? oy : oz;
  r[8] = kz === 0 ? ox : kz === 1 ? oy : oz;
  r[9] = dkz;
  return true;
}

/** Shewchuk's ccwerrboundA, (3 + 16ε)ε with ε = 2⁻⁵³: beyond this times |a| + |b|, fl(a − b) has a − b's sign. */
const ERROR_BOUND = 3.3306690738754716e-16;
/** Veltkamp's splitter for float64: 2²⁷ + 1. */
const SPLITTER = 134217729;

/** The rounding error of the float64 product `a · b` (Dekker's TwoProduct): `a·b − fl(a·b)`, exactly. */
function productError(a: number, b: number, p: number): number {
  let c = SPLITTER * a;
  const ah = c - (c - a);
  const al = a - ah;
  c = SPLITTER * b;
  const bh = c - (c - b);
  const bl = b - bh;
  return al * bl - (p - ah * bh - al * bh - ah * bl);
}

/**
 * `(a + ea) − (b + eb)` rounded once, with the exact sign: Shewchuk's Two_Two_Diff gives it as
 * four non-overlapping components, summed from the least significant (each partial sum keeps
 * the sign of its leading component, which is the sum's); a sum that rounds to 0 although a
 * component is not gives the leading component's sign at the smallest magnitude. Antisymmetric:
 * swapping (a, ea) and (b, eb) negates the result exactly (the pair is taken in one order).
 */
function exactDifference(a: number, ea: number, b: number, eb: number): number {
  if (a < b || (a === b && ea < eb)) return -exactDifference(b, eb, a, ea);
  // Two_One_Diff(a, ea, eb) → (j, z0, x0)
  let x = ea - eb;
  let bv = ea - x;
  let av = x + bv;
  const x0 = ea - av + (bv - eb);
  let i = x;
  x = a + i;
  bv = x - a;
  av = x - bv;
  const z0 = a - av + (i - bv);
  const j = x;
  // Two_One_Diff(j, z0, b) → (x3, x2, x1)
  x = z0 - b;
  bv = z0 - x;
  av = x + bv;
  const x1 = z0 - av + (bv - b);
  i = x;
  x = j + i;
  bv = x - j;
  av = x - bv;
  const x2 = j - av + (i - bv);
  const x3 = x;
  const v = x3 + (x2 + (x1 + x0));
  if (v !== 0) return v;
  const lead = x3 !== 0 ? x3 : x2 !== 0 ? x2 : x1 !== 0 ? x1 : x0;
  return lead > 0 ? Number.MIN_VALUE : lead < 0 ? -Number.MIN_VALUE : 0;
}

/**
 * The 2D edge function `px·qy − py·qx` with its exact sign: the float64 difference where the
 * error bound shows its sign is right, the exact value rounded once where it does not (then
 * also exactly 0 where it is 0). `edge(q, p) = −edge(p, q)` exactly.
 */
export function edge(px: number, py: number, qx: number, qy: number): number {
  const a = px * qy;
  const b = py * qx;
  const e = a - b;
  // |a + b| is |a| + |b| where a and b have one sign; where they do not, e's sign is certain
  return Math.abs(e) > ERROR_BOUND * Math.abs(a + b) ? e : exactEdge(px, py, qx, qy);
}

/** {@link edge}'s exact path, a function of its own so that the fast path stays small enough to inline. */
function exactEdge(px: number, py: number, qx: number, qy: number): number {
  const a = px * qy;
  const b = py * qx;
  return exactDifference(a, productError(px, qy, a), b, productError(py, qx, b));
}

/**
 * The tie-break for zero edge functions: a zero edge counts as inside when the ray moved by the
 * infinitesimal (ε, ε²) in the sheared plane crosses it inward, the same offset for every
 * triangle, so exactly one of the triangles that share the edge owns it. `sign` is the
 * triangle's orientation (the sign of its determinant).
 */
function ownsZeroEdges(
  sign: number,
  u: number,
  v: number,
  w: number,
  ax: number,
  ay: number,
  bx: number,
  by: number,
  cx: number,
  cy: number,
): boolean {
  if (u === 0 && !(sign * (cy - by !== 0 ? cy - by : bx - cx) > 0)) return false;
  if (v === 0 && !(sign * (ay - cy !== 0 ? ay - cy : cx - ax) > 0)) return false;
  if (w === 0 && !(sign * (by - ay !== 0 ? by - ay : ax - bx) > 0)) return false;
  return true;
}

/**
 * The watertight test of one triangle against the sheared ray: `(ax, ay, az)`, … its vertices
 * sheared (relative to the origin), `sz` the ray's `1 / d[kz]`. Returns the hit's t (≥ 0, in
 * the direction's units) and writes its weights into {@link hitWeights}; returns −1 for no hit:
 * the sheared origin outside the triangle (or on an edge it does not own by the tie-break), a
 * degenerate triangle (zero sheared determinant), a hit behind the origin, NaN, or an infinite t.
 */
export function shearedHit(
  ax: number,
  ay: number,
  az: number,
  bx: number,
  by: number,
  bz: number,
  cx: number,
  cy: number,
  cz: number,
  sz: number,
): number {
  // U weighs a (edge b → c), V weighs b (edge c → a), W weighs c (edge a → b)
  const u = edge(cx, cy, bx, by);
  const v = edge(ax, ay, cx, cy);
  // two edges of opposite signs already decide a miss (half the misses, at random)
  if ((u < 0 && v > 0) || (u > 0 && v < 0)) return -1;
  const w = edge(bx, by, ax, ay);
  if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return -1;
  const det = u + v + w;
  if (!(det !== 0) || Number.isNaN(det)) return -1;
  if ((u === 0 || v === 0 || w === 0) && !ownsZeroEdges(det > 0 ? 1 : -1, u, v, w, ax, ay, bx, by, cx, cy)) return -1;
  const tScaled = sz * (u * az + v * bz + w * cz);
  if (det > 0 ? !(tScaled >= 0) : !(tScaled <= 0)) return -1;
  const t = tScaled / det;
  // an infinite coordinate can leave ∞ / ∞: no hit rather than a NaN t
  if (!(t < Number.POSITIVE_INFINITY)) return -1;
  hitWeights[0] = u / det;
  hitWeights[1] = v / det;
  hitWeights[2] = w / det;
  return t;
}
