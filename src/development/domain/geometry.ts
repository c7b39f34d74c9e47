/**
 * Domain checks for picking and visibility (vec3 projection, mat4 frustum planes, glmx/geometry,
 * batch culling), for the development build (see the convention in src/development/): each
 * returns a message where production gives a meaningless result, `undefined` otherwise. They
 * never reject what production computes meaningfully: a null for collinear points or a false
 * for no screen ray is a documented answer, not an error.
 * @module
 */
import { pointCount } from "../../internal.js";
import { all, type Check, isArrayLike } from "../domain-kit.js";
import { readExtents as batchReads } from "./batch-reads.js";

/** A viewport `[x, y, width, height]` that unprojecting divides by. */
function viewportCheck(at: number): Check {
  return (args) => {
    const v = args[at];
    if (!isArrayLike(v) || v.length < 4) return undefined;
    const w = v[2] as number;
    const h = v[3] as number;
    if (w === 0 || h === 0) {
      return `viewport [${Array.from(v).slice(0, 4).join(", ")}] has a zero ${w === 0 ? "width" : "height"}: window coordinates are divided by it`;
    }
    return undefined;
  };
}

/** A ray direction that is the zero vector: no ray, so "no hit" would be a silent lie. */
function directionCheck(at: number): Check {
  return (args) => {
    const d = args[at];
    if (!isArrayLike(d) || d.length < 3) return undefined;
    if (d[0] === 0 && d[1] === 0 && d[2] === 0) return "direction is the zero vector: a ray needs a direction";
    return undefined;
  };
}

/** A typed-array out too short for six planes (a plain Array grows, as in production). */
const planesOut: Check = (args) => {
  const out = args[0];
  if (ArrayBuffer.isView(out) && isArrayLike(out) && out.length < 24)
    return `out has ${out.length} elements: six planes need 24, and a typed array cannot grow`;
  return undefined;
};

const sphereRadius: Check = (args) => {
  const s = args[2];
  if (isArrayLike(s) && s.length >= 4 && (s[3] as number) < 0) return `sphere radius ${s[3]} is negative`;
  return undefined;
};

/** Planes for culling: 24 numbers, as mat4.getFrustumPlanes* writes, where the call tests objects (it reads them then). */
function cullPlanes(key: string, at: number): Check {
  return (args) => {
    const p = args[at];
    if (isArrayLike(p) && p.length < 24 && (batchReads[key]?.(args)[at]?.length ?? 0) > 0)
      return `planes has ${p.length} elements: six planes need 24 (mat4.getFrustumPlanesNO/ZO)`;
    return undefined;
  };
}

export const domainChecks: Readonly<Record<string, Check>> = {
  "vec3.unprojectNO": viewportCheck(3),
  "vec3.unprojectZO": viewportCheck(3),
  "vec3.unproject": viewportCheck(3),
  "mat4.getFrustumPlanesNO": planesOut,
  "mat4.getFrustumPlanesZO": planesOut,
  "geometry.rayPlane": directionCheck(1),
  "geometry.raySphere": all(directionCheck(1), sphereRadius),
  "geometry.rayTriangle": directionCheck(2),
  "batch.cullSpheres": cullPlanes("batch.cullSpheres", 2),
  "batch.cullBoxes": cullPlanes("batch.cullBoxes", 2),
  "batch.cullSpheresToIndices": cullPlanes("batch.cullSpheresToIndices", 2),
  "batch.cullBoxesToIndices": cullPlanes("batch.cullBoxesToIndices", 2),
  "batch.cullSpheresWorld": cullPlanes("batch.cullSpheresWorld", 3),
  "batch.cullBoxesWorld": cullPlanes("batch.cullBoxesWorld", 3),
};

/**
 * The packed points that the bounds read: production's own count of them (the whole points, or
 * `count` if fewer), so that an array may hold anything past them, as production ignores it.
 */
const points = (args: readonly unknown[]) => {
  const n = pointCount(args[1] as ArrayLike<number>, args[2] as number | undefined);
  return [undefined, n > 0 ? [0, 3, 3, n] : []];
};

/** The elements that calls read, where a count decides (see src/development/check.ts, ReadExtents). */
export const readExtents: Readonly<Record<string, (args: readonly unknown[]) => ReadonlyArray<number[] | undefined>>> =
  {
    "geometry.aabbFromPoints": points,
    "geometry.boundingSphereFromPoints": points,
  };
