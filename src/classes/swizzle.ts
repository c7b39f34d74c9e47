import { Vec2 } from "./vec2.js";
import { Vec3 } from "./vec3.js";
import { Vec4 } from "./vec4.js";

let swizzlesEnabled = false;

/** Every word of 2 to 4 letters drawn from `letters` (repeats allowed). */
function words(letters: string): string[] {
  let level = [""];
  const out: string[] = [];
  for (let length = 1; length <= 4; length++) {
    level = level.flatMap((w) => [...letters].map((c) => w + c));
    if (length >= 2) out.push(...level);
  }
  return out;
}

/** A getter returning a new Vec2, Vec3 or Vec4 of the components at `indices`. */
function swizzleGetter(indices: number[]): (this: Float32Array) => Vec2 | Vec3 | Vec4 {
  const [i, j, k, l] = indices as [number, number, number?, number?];
  if (k === undefined)
    return function (this: Float32Array) {
      return new Vec2(this[i] as number, this[j] as number);
    };
  if (l === undefined)
    return function (this: Float32Array) {
      return new Vec3(this[i] as number, this[j] as number, this[k] as number);
    };
  return function (this: Float32Array) {
    return new Vec4(this[i] as number, this[j] as number, this[k] as number, this[l] as number);
  };
}

/**
 * Adds swizzle getters to Vec2, Vec3 and Vec4, as gl-matrix 4's `EnableSwizzles`: every
 * combination of 2 to 4 component names from `xyzw` or from `rgba` (not mixed), up to the
 * vector's size, returns a new vector of those components (`new Vec3(1, 2, 3).zyx` is
 * `Vec3(3, 2, 1)`). The getters are defined on the prototypes once; later calls do nothing.
 */
export function EnableSwizzles(): void {
  if (swizzlesEnabled) return;
  swizzlesEnabled = true;
  const targets: Array<[number, object]> = [
    [2, Vec2.prototype],
    [3, Vec3.prototype],
    [4, Vec4.prototype],
  ];
  for (const [size, prototype] of targets) {
    for (const set of ["xyzw", "rgba"]) {
      const letters = set.slice(0, size);
      for (const word of words(letters)) {
        const indices = [...word].map((c) => letters.indexOf(c));
        Object.defineProperty(prototype, word, { get: swizzleGetter(indices), configurable: true });
      }
    }
  }
}
