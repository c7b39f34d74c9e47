/**
 * Test meshes for glmx/bvh: a few thousand triangles each, so that brute force stays affordable
 * (torus knot, UV sphere, a scanned-looking mesh with uneven and long thin triangles, one with
 * degenerate triangles), and the bench's larger ones from the same generators.
 */
import { SphereGeometry, TorusKnotGeometry } from "three";
import { seeded } from "./seeded.js";

export interface TestMesh {
  readonly name: string;
  readonly positions: Float32Array;
  readonly indices: Uint32Array;
}

function fromThree(name: string, g: TorusKnotGeometry | SphereGeometry): TestMesh {
  return {
    name,
    positions: new Float32Array(g.getAttribute("position").array),
    indices: new Uint32Array(g.index!.array),
  };
}

export function torusKnot(tubular = 100, radial = 16): TestMesh {
  return fromThree(`torus knot ${tubular}×${radial}`, new TorusKnotGeometry(1, 0.3, tubular, radial));
}

export function uvSphere(width = 48, height = 32): TestMesh {
  return fromThree(`UV sphere ${width}×${height}`, new SphereGeometry(1.5, width, height));
}

/**
 * A scanned-looking surface: a height field on an irregular grid (rows and columns spaced
 * unevenly, some very close, so that many triangles are long and thin), with bumps of several
 * scales and noise, and a region of tiny triangles next to huge ones.
 */
export function scanned(columns = 60, rows = 40, seed = 7): TestMesh {
  const rnd = seeded(seed);
  const xs: number[] = [0];
  for (let i = 1; i < columns; i++) xs.push(xs[i - 1]! + (rnd() < 0.2 ? 0.002 + rnd() * 0.01 : 0.05 + rnd() * 0.4));
  const ys: number[] = [0];
  for (let j = 1; j < rows; j++) ys.push(ys[j - 1]! + (rnd() < 0.15 ? 0.001 + rnd() * 0.005 : 0.1 + rnd() * 0.3));
  const positions = new Float32Array(3 * columns * rows);
  for (let j = 0; j < rows; j++) {
    for (let i = 0; i < columns; i++) {
      const x = xs[i]!;
      const y = ys[j]!;
      const z = 0.6 * Math.sin(x * 0.7) * Math.cos(y * 0.9) + 0.1 * Math.sin(5 * x + 3 * y) + 0.02 * (rnd() - 0.5);
      const k = 3 * (j * columns + i);
      positions[k] = x - xs[columns - 1]! / 2;
      positions[k + 1] = z;
      positions[k + 2] = y - ys[rows - 1]! / 2;
    }
  }
  const indices: number[] = [];
  for (let j = 0; j + 1 < rows; j++) {
    for (let i = 0; i + 1 < columns; i++) {
      const a = j * columns + i;
      const b = a + 1;
      const c = a + columns;
      const d = c + 1;
      // the diagonal flips at random, as a scanner's triangulation does
      if (rnd() < 0.5) indices.push(a, b, d, a, d, c);
      else indices.push(a, b, c, b, d, c);
    }
  }
  return { name: `scanned ${columns}×${rows}`, positions, indices: Uint32Array.from(indices) };
}

/**
 * A UV sphere with degenerate triangles added: zero-area ones (a repeated vertex, three
 * collinear vertices along an edge, three coincident points) interleaved with the sphere's own.
 */
export function withDegenerates(seed = 3): TestMesh {
  const base = uvSphere(32, 20);
  const rnd = seeded(seed);
  const nv = base.positions.length / 3;
  const extra: number[] = [];
  const positions = Array.from(base.positions);
  const indices: number[] = [];
  const tris = base.indices.length / 3;
  for (let t = 0; t < tris; t++) {
    indices.push(base.indices[3 * t]!, base.indices[3 * t + 1]!, base.indices[3 * t + 2]!);
    if (rnd() < 0.3) {
      const a = base.indices[3 * t]!;
      const b = base.indices[3 * t + 1]!;
      const kind = Math.floor(rnd() * 3);
      if (kind === 0) indices.push(a, a, b);
      else if (kind === 1) {
        // the midpoint of an edge (in float32, within rounding of the line)
        const m = nv + extra.length / 3;
        for (let k = 0; k < 3; k++) extra.push((base.positions[3 * a + k]! + base.positions[3 * b + k]!) / 2);
        indices.push(a, m, b);
      } else indices.push(b, b, b);
    }
  }
  positions.push(...extra);
  return {
    name: "sphere with degenerate triangles",
    positions: Float32Array.from(positions),
    indices: Uint32Array.from(indices),
  };
}
