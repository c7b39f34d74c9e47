/**
 * Meshes made in code for the playground's BVH step (docs/playground/src/bvh.ts) and its tests:
 * no assets. Positions are float32 `[x0, y0, z0, …]`, three indices per triangle.
 */

/** A mesh as glmx/bvh takes it. */
export interface Mesh {
  positions: Float32Array;
  indices: Uint16Array | Uint32Array;
}

/** A point on the (p, q) torus knot curve at angle u (three.js's TorusKnotGeometry curve). */
function knotCurve(u: number, p: number, q: number, radius: number, out: number[]): void {
  const qu = (q / p) * u;
  const r = radius * (2 + Math.cos(qu)) * 0.5;
  out[0] = r * Math.cos(u);
  out[1] = r * Math.sin(u);
  out[2] = radius * Math.sin(qu) * 0.5;
}

/**
 * A torus knot tube, laid out as three.js's `TorusKnotGeometry(radius, tube, tubular, radial, p,
 * q)`: (tubular + 1) × (radial + 1) vertices (the seams doubled), 2 · tubular · radial triangles.
 * `TorusKnotGeometry(1, 0.3, 1000, 50)` is 100,000 triangles; (1, 0.3, 10000, 50) is 1,000,000.
 * Uint16 indices when the vertices fit, else Uint32.
 */
export function torusKnot(radius: number, tube: number, tubular: number, radial: number, p = 2, q = 3): Mesh {
  const nv = (tubular + 1) * (radial + 1);
  const positions = new Float32Array(3 * nv);
  const p1 = [0, 0, 0];
  const p2 = [0, 0, 0];
  let o = 0;
  for (let i = 0; i <= tubular; i++) {
    const u = (i / tubular) * p * Math.PI * 2;
    knotCurve(u, p, q, radius, p1);
    knotCurve(u + 0.01, p, q, radius, p2);
    // the frame: T along the curve, N and B across it (as three.js: N = (P2 + P1), B = T × N, N = B × T)
    const tx = p2[0]! - p1[0]!;
    const ty = p2[1]! - p1[1]!;
    const tz = p2[2]! - p1[2]!;
    let nx = p2[0]! + p1[0]!;
    let ny = p2[1]! + p1[1]!;
    let nz = p2[2]! + p1[2]!;
    let bx = ty * nz - tz * ny;
    let by = tz * nx - tx * nz;
    let bz = tx * ny - ty * nx;
    nx = by * tz - bz * ty;
    ny = bz * tx - bx * tz;
    nz = bx * ty - by * tx;
    const bl = Math.hypot(bx, by, bz);
    const nl = Math.hypot(nx, ny, nz);
    bx /= bl;
    by /= bl;
    bz /= bl;
    nx /= nl;
    ny /= nl;
    nz /= nl;
    for (let j = 0; j <= radial; j++) {
      const v = (j / radial) * Math.PI * 2;
      const cx = -tube * Math.cos(v);
      const cy = tube * Math.sin(v);
      positions[o++] = p1[0]! + (cx * nx + cy * bx);
      positions[o++] = p1[1]! + (cx * ny + cy * by);
      positions[o++] = p1[2]! + (cx * nz + cy * bz);
    }
  }
  const indices = nv <= 0x10000 ? new Uint16Array(6 * tubular * radial) : new Uint32Array(6 * tubular * radial);
  o = 0;
  for (let j = 1; j <= tubular; j++) {
    for (let i = 1; i <= radial; i++) {
      const a = (radial + 1) * (j - 1) + (i - 1);
      const b = (radial + 1) * j + (i - 1);
      const c = (radial + 1) * j + i;
      const d = (radial + 1) * (j - 1) + i;
      indices[o++] = a;
      indices[o++] = b;
      indices[o++] = d;
      indices[o++] = b;
      indices[o++] = c;
      indices[o++] = d;
    }
  }
  return { positions, indices };
}

/** The centre line of {@link torusKnot}'s tube at angle u: points inside the closed mesh. */
export function knotCentre(radius: number, u: number, p = 2, q = 3): [number, number, number] {
  const out = [0, 0, 0];
  knotCurve(u, p, q, radius, out);
  return [out[0]!, out[1]!, out[2]!];
}

/** A seeded generator of numbers in [0, 1) (mulberry32). */
export function seededRandom(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * A scanned-looking closed surface: a lumpy sphere (a few random bumps) over a grid of `rows` ×
 * `columns` whose spacing is uneven (dense bands and sparse ones, so triangle sizes vary by two
 * orders of magnitude and many are long and thin) with every vertex jittered along the surface.
 * 2 · rows · columns triangles; the poles are fans (a vertex with `columns` triangles).
 */
export function scannedBlob(rows: number, columns: number, seed = 1): Mesh {
  const random = seededRandom(seed);
  const bumps: number[][] = [];
  for (let k = 0; k < 12; k++) {
    const z = 2 * random() - 1;
    const a = 2 * Math.PI * random();
    const s = Math.sqrt(1 - z * z);
    bumps.push([s * Math.cos(a), s * Math.sin(a), z, 0.08 + 0.25 * random(), 2 + 10 * random()]);
  }
  // uneven spacing: a monotone map of [0, 1] with dense and sparse stretches
  const warp = (x: number, f: number, phase: number) =>
    x + (0.9 / (2 * Math.PI * f)) * Math.sin(2 * Math.PI * f * x + phase) - (0.9 / (2 * Math.PI * f)) * Math.sin(phase);
  const phaseU = 2 * Math.PI * random();
  const phaseV = 2 * Math.PI * random();
  const nv = (rows - 1) * columns + 2;
  const positions = new Float32Array(3 * nv);
  const put = (i: number, x: number, y: number, z: number) => {
    let r = 1;
    for (const [bx, by, bz, h, sharp] of bumps) {
      const dot = x * bx! + y * by! + z * bz!;
      r += h! * Math.exp(sharp! * (dot - 1));
    }
    r += 0.01 * (random() - 0.5);
    positions[3 * i] = r * x;
    positions[3 * i + 1] = r * y;
    positions[3 * i + 2] = r * z;
  };
  put(0, 0, 0, 1);
  put(nv - 1, 0, 0, -1);
  for (let i = 1; i < rows; i++) {
    for (let j = 0; j < columns; j++) {
      const jitterU = (random() - 0.5) * 0.6;
      const jitterV = (random() - 0.5) * 0.6;
      const theta = Math.PI * warp((i + jitterU * 0.5) / rows, 3, phaseU);
      const phi = 2 * Math.PI * warp((j + jitterV) / columns, 5, phaseV);
      const s = Math.sin(theta);
      put(1 + (i - 1) * columns + j, s * Math.cos(phi), s * Math.sin(phi), Math.cos(theta));
    }
  }
  const nt = 2 * columns * (rows - 1);
  const indices = nv <= 0x10000 ? new Uint16Array(3 * nt) : new Uint32Array(3 * nt);
  let o = 0;
  const at = (i: number, j: number) => 1 + (i - 1) * columns + (j % columns);
  for (let j = 0; j < columns; j++) {
    indices[o++] = 0;
    indices[o++] = at(1, j);
    indices[o++] = at(1, j + 1);
  }
  for (let i = 1; i < rows - 1; i++) {
    for (let j = 0; j < columns; j++) {
      const a = at(i, j);
      const b = at(i + 1, j);
      const c = at(i + 1, j + 1);
      const d = at(i, j + 1);
      indices[o++] = a;
      indices[o++] = b;
      indices[o++] = d;
      indices[o++] = b;
      indices[o++] = c;
      indices[o++] = d;
    }
  }
  for (let j = 0; j < columns; j++) {
    indices[o++] = nv - 1;
    indices[o++] = at(rows - 1, j + 1);
    indices[o++] = at(rows - 1, j);
  }
  return { positions, indices };
}

/** The same triangles without indices: every three vertices a triangle (a "soup"). */
export function unindexed(mesh: Mesh): Float32Array {
  const { positions, indices } = mesh;
  const out = new Float32Array(3 * indices.length);
  for (let k = 0; k < indices.length; k++) {
    const i = indices[k]!;
    out[3 * k] = positions[3 * i]!;
    out[3 * k + 1] = positions[3 * i + 1]!;
    out[3 * k + 2] = positions[3 * i + 2]!;
  }
  return out;
}
