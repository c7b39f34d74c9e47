/**
 * Domain checks of `glmx/bvh` for the development build (the convention of issue 19: keyed by
 * public name, each returns a message naming the argument, or undefined). They reject what
 * production answers meaninglessly: a tree used with other positions, indices or boxes than it
 * was built over, or of the other kind (production answers "no hit", "nothing visible" or does
 * not refit), a value that is not a tree, NaN coordinates and indices past the positions' end
 * (such triangles are silently never hit), NaN in boxes, a zero direction of a mesh ray, a NaN
 * tMax or maxDistance, and planes of fewer than 24 numbers. Empty meshes, single triangles and zero-area triangles are
 * meaningful input, answered as documented, and pass.
 * @internal
 * @module development/domain/bvh
 */
import { objectCount } from "../../batch/counts.js";
import { all, type Check, isArrayLike } from "../domain-kit.js";

interface TreeLike {
  format?: unknown;
  version?: unknown;
  kind?: unknown;
  itemCount?: unknown;
  vertexCount?: unknown;
  nodes?: unknown;
  links?: unknown;
  items?: unknown;
}

/** The tree at `at`: a message unless it is a glmx tree of `kind`. */
function treeMessage(value: unknown, kind: "triangles" | "boxes"): string | undefined {
  const t = value as TreeLike;
  if (value === null || typeof value !== "object" || t.format !== "glmx-bvh") {
    return 'tree is not a tree of glmx/bvh (no format "glmx-bvh"): make it with bvh.buildMesh or bvh.buildBoxes';
  }
  if (t.version !== 1) return `tree has layout version ${String(t.version)}; this glmx reads version 1: rebuild it`;
  if (!(t.nodes instanceof Float32Array && t.links instanceof Uint32Array && t.items instanceof Uint32Array)) {
    return "tree's nodes, links or items are not the typed arrays bvh.build* made (Float32Array, Uint32Array, Uint32Array)";
  }
  if (t.kind !== kind) {
    return kind === "triangles"
      ? "tree is a tree of boxes (bvh.buildBoxes): the mesh queries need one from bvh.buildMesh"
      : "tree is a tree of triangles (bvh.buildMesh): the box queries need one from bvh.buildBoxes";
  }
  return undefined;
}

/** The mesh arguments (tree, positions, indices at these positions): a message where they do not fit together. */
function meshFits(tree: number, positions: number, indices: number): Check {
  return (args) => {
    const bad = treeMessage(args[tree], "triangles");
    if (bad !== undefined) return bad;
    const t = args[tree] as TreeLike;
    const p = args[positions];
    const idx = args[indices];
    if (!isArrayLike(p)) return undefined;
    const nv = Math.floor(p.length / 3);
    if (nv !== t.vertexCount) {
      return `positions has ${nv} vertices, the tree was built over ${String(t.vertexCount)}: a tree built for other positions (bvh.refit needs the same vertices; rebuild with bvh.buildMesh)`;
    }
    const nt = Math.floor((idx === undefined ? nv : isArrayLike(idx) ? idx.length : 0) / 3);
    if (nt !== t.itemCount) {
      return idx === undefined
        ? `indices is missing, but the tree was built over ${String(t.itemCount)} triangles of indices (pass the indices given to bvh.buildMesh)`
        : `indices holds ${nt} triangles, the tree was built over ${String(t.itemCount)}: pass the indices given to bvh.buildMesh`;
    }
    return undefined;
  };
}

/**
 * The vertices that buildMesh and refit read, as runs `[start, 3, 3, vertices]` of the positions
 * (src/development/check.ts, ReadExtents): those of the triangles whose three indices are within
 * the positions (src/bvh/mesh.ts, triangleBounds), or every vertex of a whole triangle without
 * indices. A position no triangle reads may hold anything, as production ignores it.
 */
function verticesRead(p: ArrayLike<unknown>, idx: unknown): number[] {
  const nv = Math.floor(p.length / 3);
  if (!isArrayLike(idx)) {
    const n = 3 * Math.floor(nv / 3);
    return n > 0 ? [0, 3, 3, n] : [];
  }
  const used = new Uint8Array(nv);
  const nt = Math.floor(idx.length / 3);
  for (let t = 0; t < nt; t++) {
    const a = idx[3 * t] as number;
    const b = idx[3 * t + 1] as number;
    const c = idx[3 * t + 2] as number;
    if (a < nv && b < nv && c < nv) used[a] = used[b] = used[c] = 1;
  }
  const runs: number[] = [];
  for (let v = 0; v < nv; v++) {
    if (!used[v]) continue;
    let end = v + 1;
    while (end < nv && used[end]) end++;
    runs.push(3 * v, 3, 3, end - v);
    v = end;
  }
  return runs;
}

/** NaN in the positions that the triangles read, or an index past the positions' end. */
function meshValues(positions: number, indices: number): Check {
  return (args) => {
    const p = args[positions];
    const idx = args[indices];
    if (!isArrayLike(p)) return undefined;
    const nv = Math.floor(p.length / 3);
    const runs = verticesRead(p, idx);
    for (let r = 0; r < runs.length; r += 4) {
      for (let i = runs[r]!; i < runs[r]! + 3 * runs[r + 3]!; i++) {
        if (Number.isNaN(p[i]))
          return `positions[${i}] (vertex ${Math.floor(i / 3)}) is NaN: its triangles would never be hit`;
      }
    }
    if (isArrayLike(idx)) {
      const n = 3 * Math.floor(idx.length / 3);
      for (let i = 0; i < n; i++) {
        if ((idx[i] as number) >= nv) {
          return `indices[${i}] = ${idx[i]} is past the positions' end (${nv} vertices): triangle ${Math.floor(i / 3)} would never be hit`;
        }
      }
    }
    return undefined;
  };
}

/** A ray direction that is the zero vector. */
function direction(at: number): Check {
  return (args) => {
    const d = args[at];
    if (isArrayLike(d) && d.length >= 3 && d[0] === 0 && d[1] === 0 && d[2] === 0) {
      return "direction is the zero vector: a ray needs a direction";
    }
    return undefined;
  };
}

/** A number argument that is NaN. */
function notNaN(at: number, name: string, what: string): Check {
  return (args) => (typeof args[at] === "number" && Number.isNaN(args[at]) ? `${name} is NaN: ${what}` : undefined);
}

/** Boxes at `boxes` shorter than the box tree at `tree` needs. */
function boxesFit(tree: number, boxes: number): Check {
  return (args) => {
    const bad = treeMessage(args[tree], "boxes");
    if (bad !== undefined) return bad;
    const b = args[boxes];
    const n = (args[tree] as TreeLike).itemCount as number;
    if (isArrayLike(b) && b.length < 6 * n) {
      return `boxes holds ${Math.floor(b.length / 6)} boxes, the tree was built over ${n}: a tree built for other boxes (rebuild with bvh.buildBoxes)`;
    }
    return undefined;
  };
}

/** The boxes a call reads: buildBoxes' count (`countAt`), or the tree's (`treeAt`). */
function boxesRead(args: readonly unknown[], b: ArrayLike<unknown>, countAt?: number, treeAt?: number): number {
  if (treeAt !== undefined) {
    const n = (args[treeAt] as TreeLike | undefined)?.itemCount;
    return typeof n === "number" ? Math.min(n, Math.floor(b.length / 6)) : 0;
  }
  return objectCount(Number.POSITIVE_INFINITY, b, 6, countAt === undefined ? undefined : (args[countAt] as number));
}

/**
 * NaN in the boxes at `at` that the call reads (such a box is kept by culling and missed by
 * rays: no meaning); boxes past them may hold anything, as production ignores them.
 */
function boxValues(at: number, read: { countAt?: number; treeAt?: number }): Check {
  return (args) => {
    const b = args[at];
    if (!isArrayLike(b)) return undefined;
    const end = 6 * boxesRead(args, b, read.countAt, read.treeAt);
    for (let i = 0; i < end; i++) {
      if (Number.isNaN(b[i])) return `boxes[${i}] (box ${Math.floor(i / 6)}) is NaN`;
    }
    return undefined;
  };
}

function planes(at: number): Check {
  return (args) => {
    const p = args[at];
    if (isArrayLike(p) && p.length < 24)
      return `planes has ${p.length} elements: six planes need 24 (mat4.getFrustumPlanesNO/ZO)`;
    return undefined;
  };
}

export const domainChecks: Readonly<Record<string, Check>> = {
  "bvh.buildMesh": meshValues(0, 1),
  "bvh.raycast": all(meshFits(3, 4, 5), direction(2), notNaN(6, "tMax", "no t would count")),
  "bvh.raycastAny": all(meshFits(2, 3, 4), direction(1), notNaN(5, "tMax", "no t would count")),
  "bvh.raycastMany": meshFits(4, 5, 6),
  "bvh.refit": all(meshFits(0, 1, 2), meshValues(1, 2)),
  "bvh.closestPoint": all(meshFits(2, 3, 4), notNaN(5, "maxDistance", "no distance would count")),
  "bvh.buildBoxes": boxValues(0, { countAt: 1 }),
  "bvh.refitBoxes": all(boxesFit(0, 1), boxValues(1, { treeAt: 0 })),
  "bvh.cullBoxes": all(boxesFit(1, 2), planes(3)),
  "bvh.raycastBoxes": boxesFit(3, 4),
};

/** The elements that calls read, where a count decides (see src/development/check.ts, ReadExtents). */
export const readExtents: Readonly<Record<string, (args: readonly unknown[]) => ReadonlyArray<number[] | undefined>>> =
  {
    "bvh.buildMesh": (args) => [isArrayLike(args[0]) ? verticesRead(args[0], args[1]) : undefined],
    "bvh.refit": (args) => [undefined, isArrayLike(args[1]) ? verticesRead(args[1], args[2]) : undefined],
    // handed on for upload as they are: no element read
    "bvh.wgslArrays": () => [undefined, []],
    "bvh.buildBoxes": (args) => {
      const b = args[0];
      const n = isArrayLike(b) ? boxesRead(args, b, 1) : 0;
      return [n > 0 ? [0, 6, 6, n] : []];
    },
  };
