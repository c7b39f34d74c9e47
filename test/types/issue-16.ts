// biome-ignore-all format: the repro of issue 16, verbatim
// biome-ignore-all assist/source/organizeImports: the repro of issue 16, verbatim
// Type fixture: the repro of issue 16, verbatim (each marked line failed with TS2493 when
// glmx's results were the plain type parameter). Compiled by test/package.test.ts, strict,
// against the installed glmx (bundler, node16, node10) and, with "glmx" replaced, against gl-matrix.
import { mat4, quat, vec3 } from "glmx";
const a = vec3.transformQuat([], [1, 0, 0], quat.create());
const x: number = a[0];                                  // TS2493 with glmx
const m = mat4.multiply([], mat4.create(), mat4.create());
const w: number = m[15];                                 // TS2493 with glmx
export { w, x };
