// Strict TypeScript written against gl-matrix 4.0.0-beta.2's declarations ("gl-matrix" is
// mapped to beta.2's, then to glmx/classes, by test/classes-types.test.ts): it must compile
// against both.
import { EnableSwizzles, Mat2, Mat2d, Mat3, Mat4, mat4, Quat, Quat2, Vec2, Vec3, Vec4, vec3 } from "gl-matrix";

// Constructors: values, one value, an array, a buffer and offset.
const buffer = new ArrayBuffer(Mat4.BYTE_LENGTH * 2);
const views: Mat4[] = [
  new Mat4(),
  new Mat4(buffer, Mat4.BYTE_LENGTH),
  new Mat4([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]),
];
const v: Vec3 = new Vec3(1, 2, 3);
const filled: Vec4 = new Vec4(0.5);
const fromArray: Vec2 = new Vec2([1, 2]);
const q: Quat = new Quat();
const dq: Quat2 = new Quat2();

// Statics as the 3.x functions, with typed arrays, instances and tuples.
const m: Mat4 = Mat4.create();
Mat4.perspectiveNO(m, Math.PI / 3, 1.5, 0.1, 100);
Mat4.multiply(m, m, views[1] as Mat4);
const out = Mat4.translate(new Float32Array(16), m, [1, 2, 3]);
const rotated = Mat4.rotate(m, m, 0.5, v);
const inverse = Mat4.invert(Mat4.create(), m);
const normal = Mat3.normalFromMat4(Mat3.create(), m);
Mat4.lookAt(m, [0, 0, 5], [0, 0, 0], [0, 1, 0]);
Mat4.fromRotationTranslationScale(m, q, v, [1, 1, 1]);
const t: Vec3 = new Vec3();
Mat4.getTranslation(t, m);
Quat.setAxisAngle(q, [0, 1, 0], 0.7);
Quat.fromEuler(q, 10, 20, 30, "xyz");
const angle: number = Quat.getAxisAngle(t, q);
Quat2.fromRotationTranslation(dq, q, t);
Vec3.transformMat4(t, t, m);
Vec3.transformQuat(t, t, q);
const d: number = Vec3.distance(t, v) + Vec2.dot(fromArray, [1, 1]) + Vec4.length(filled);
const same: boolean = Vec3.equals(t, v) || Mat2.exactEquals(new Mat2(), Mat2.create());
Mat2d.translate(new Mat2d(), new Mat2d(), [1, 2]);
const s: string = Mat4.str(m) + vec3.str(v) + mat4.str(m);

// Instance methods change `this` and chain.
const chained: Mat4 = new Mat4().translate([1, 2, 3]).rotateY(0.3).scale([2, 2, 2]).multiply(m);
const w: Vec3 = new Vec3(1, 0, 0).add([0, 1, 0]).scale(2).normalize();
const qq: Quat = new Quat().rotateX(0.1).multiply(q).invert();
const dot: number = w.dot(v) + qq.dot(q) + w.distance(v);

// Accessors.
w.x = 3;
w.g = w.y + w.z + w.r + w.b;
const lengths: number = w.magnitude + w.mag + w.squaredMagnitude + w.sqrMag + qq.w + filled.a;
const text: string = w.str + chained.str;

// Swizzles exist after EnableSwizzles, untyped in beta.2's declarations too.
EnableSwizzles();

export const used = [views, filled, out, rotated, inverse, normal, angle, d, same, s, dot, lengths, text, dq];
