// Type fixture: TypeScript written against gl-matrix 3.4.4's own types, the way its users
// write it. test/package.test.ts compiles this file, strict, against the installed glmx
// (moduleResolution bundler, node16 and node10) and, with "glmx" replaced by "gl-matrix",
// against gl-matrix itself: the same text must compile against both.
import {
  glMatrix,
  mat2,
  mat2d,
  mat3,
  mat4,
  quat,
  quat2,
  type ReadonlyMat2,
  type ReadonlyMat2d,
  type ReadonlyMat3,
  type ReadonlyMat4,
  type ReadonlyQuat,
  type ReadonlyQuat2,
  type ReadonlyVec2,
  type ReadonlyVec3,
  type ReadonlyVec4,
  vec2,
  vec3,
  vec4,
} from "glmx";

// glMatrix
glMatrix.setMatrixArrayType(Array);
glMatrix.setMatrixArrayType(Float32Array);
export const epsilon: number = glMatrix.EPSILON;
export const fov: number = glMatrix.toRadian(60);
export const deg: number = glMatrix.toDegree(Math.PI);
export const close: boolean = glMatrix.equals(1, 1 + 1e-7) && glMatrix.equals(1, 1.1, 0.2);
export const rounded: number = glMatrix.round(-1.5);
export const random: () => number = glMatrix.RANDOM;
export const arrayType = glMatrix.ARRAY_TYPE;

// mat4, vec3, quat, mat3: a model-view-projection matrix and its normal matrix
export function modelViewProjection(eye: ReadonlyVec3, target: ReadonlyVec3, rotation: ReadonlyQuat): mat4 {
  const model: mat4 = mat4.create();
  mat4.fromRotationTranslation(model, quat.clone(rotation), [1, 2, 3]);
  mat4.scale(model, model, [2, 2, 2]);
  const view: mat4 = mat4.lookAt(mat4.create(), eye, target, [0, 1, 0]);
  const projection: mat4 = mat4.perspective(mat4.create(), fov, 16 / 9, 0.1, 100);
  const modelView = mat4.multiply(mat4.create(), view, model);
  return mat4.mul(mat4.create(), projection, modelView);
}

export function normalMatrix(modelView: ReadonlyMat4): mat3 {
  const normal: mat3 = mat3.normalFromMat4(mat3.create(), modelView);
  return normal;
}

export function invertOrIdentity(m: ReadonlyMat4): mat4 {
  const out = mat4.create();
  return mat4.invert(out, m) ?? mat4.identity(out);
}

export function spin(m: mat4, angle: number, axis: ReadonlyVec3): mat4 {
  const rotated: mat4 = mat4.rotate(m, m, angle, axis);
  mat4.rotateY(rotated, rotated, angle);
  return mat4.fromRotation(mat4.create(), angle, axis);
}

export function transformPoint(out: vec3, v: ReadonlyVec3, m: ReadonlyMat4): vec3 {
  return vec3.transformMat4(out, v, m);
}

export function decompose(m: ReadonlyMat4): [quat, vec3, vec3] {
  const r = quat.create();
  const t = vec3.create();
  const s = vec3.create();
  mat4.decompose(r, t, s, m);
  mat4.getTranslation(t, m);
  mat4.getScaling(s, m);
  mat4.getRotation(r, m);
  return [r, t, s];
}

const tuple: vec3 = [1, 2, 3];
const f32: vec3 = new Float32Array(3);
const f64: vec3 = new Float64Array([0, 1, 0]);
const plain: number[] = [0, 0, 1];
export const sum: vec3 = vec3.add(vec3.create(), tuple, f64);
vec3.cross(f32, tuple, plain);
vec3.normalize(f32, f32);
vec3.scaleAndAdd(f32, f32, tuple, 0.5);
vec3.transformQuat(f32, f32, quat.create());
vec3.lerp(f32, f32, tuple, 0.25);
vec3.random(f32);
vec3.random(f32, 2);
export const lengths: number[] = [vec3.length(tuple), vec3.len(tuple), vec3.sqrLen(tuple), vec3.dist(tuple, f32)];
export const dot: number = vec3.dot(tuple, f64);
export const same: boolean = vec3.equals(tuple, f32) || vec3.exactEquals(tuple, f64);
export const text: string = vec3.str(tuple) + mat4.str(mat4.create()) + quat.str(quat.create());
vec3.forEach(new Float32Array(30), 0, 0, 0, vec3.normalize, undefined);
vec3.forEach([1, 2, 3, 4, 5, 6], 3, 0, 2, vec3.transformMat4, mat4.create());

export function readonlyInputs(v: ReadonlyVec3, m: ReadonlyMat4, q: ReadonlyQuat): vec3 {
  // @ts-expect-error a string is not a vector: the parameters are typed, not `any`
  vec3.add(vec3.create(), "abc", v);
  return vec3.transformQuat(vec3.create(), vec3.transformMat4(vec3.create(), v, m), q);
}

// quat
const q: quat = quat.setAxisAngle(quat.create(), [0, 1, 0], Math.PI / 2);
quat.multiply(q, q, quat.fromEuler(quat.create(), 10, 20, 30));
quat.fromEuler(q, 10, 20, 30, "xyz");
quat.normalize(q, q);
quat.slerp(q, q, quat.identity(quat.create()), 0.5);
quat.rotationTo(q, [1, 0, 0], [0, 1, 0]);
quat.fromMat3(q, mat3.fromMat4(mat3.create(), mat4.create()));
export const axis: vec3 = vec3.create();
export const angle: number = quat.getAxisAngle(axis, q) + quat.getAngle(q, quat.create());
export const conj: quat = quat.conjugate(quat.create(), q);
export const qinv: quat = quat.invert(quat.create(), q);

// mat3
export const m3: mat3 = mat3.fromQuat(mat3.create(), q);
mat3.translate(m3, m3, [1, 2]);
mat3.rotate(m3, m3, 0.5);
export const m3inv: mat3 | null = mat3.invert(mat3.create(), m3);
export function det3(a: ReadonlyMat3): number {
  return mat3.determinant(a);
}

// quat2 (dual quaternions)
export const dq: quat2 = quat2.fromRotationTranslation(quat2.create(), q, [1, 2, 3]);
quat2.multiply(dq, dq, quat2.fromMat4(quat2.create(), mat4.create()));
quat2.normalize(dq, dq);
export const dqt: vec3 = quat2.getTranslation(vec3.create(), dq);
export function dualInverse(a: ReadonlyQuat2): quat2 {
  return quat2.invert(quat2.create(), a);
}

// mat2 and mat2d
export const m2: mat2 = mat2.rotate(mat2.create(), mat2.identity(mat2.create()), 0.5);
export const m2inv: mat2 | null = mat2.invert(mat2.create(), m2);
export const ldu: ReadonlyMat2[] = mat2.LDU(mat2.create(), mat2.create(), mat2.create(), m2);
export const m2d: mat2d = mat2d.fromTranslation(mat2d.create(), [3, 4]);
mat2d.rotate(m2d, m2d, 0.25);
mat2d.scale(m2d, m2d, [2, 2]);
export function determinants(a: ReadonlyMat2, b: ReadonlyMat2d): number {
  return mat2.determinant(a) + mat2d.determinant(b);
}

// vec2 and vec4
export const p2: vec2 = vec2.transformMat2d(vec2.create(), [1, 1], m2d);
vec2.transformMat3(p2, p2, m3);
vec2.rotate(p2, p2, [0, 0], Math.PI);
export function angleBetween(a: ReadonlyVec2, b: ReadonlyVec2): number {
  return vec2.angle(a, b);
}
export const clip: vec4 = vec4.transformMat4(vec4.create(), vec4.fromValues(1, 2, 3, 1), mat4.create());
vec4.transformQuat(clip, clip, q);
export function homogeneous(v: ReadonlyVec4): vec3 {
  const w = v[3];
  return vec3.fromValues(v[0] / w, v[1] / w, v[2] / w);
}
