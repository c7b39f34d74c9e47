// The per-call benchmark list: one entry per gl-matrix function, with the peers'
// equivalents where they have one. `args` name input pools (see POOLS in suite.mjs);
// `$out` is the library's output object, `$0`, `$1`, … the inputs drawn from the pools
// for that library (three.js gets its own objects made from the same numbers).
// `ret: "scalar"` marks functions whose result is the return value.

/** @typedef {{ name: string, out?: string, args: string[], ret?: "scalar", wgpu?: string, three?: string, note?: string, baseline?: boolean }} Case */

/** @type {Case[]} */
export const CASES = [
  // the harness alone: ring index, pool loads and sink around a call that does nothing
  { name: "(harness: empty call)", out: "mat4", args: ["mat4", "mat4b"], baseline: true },
  // mat4
  {
    name: "mat4.multiply",
    out: "mat4",
    args: ["mat4", "mat4b"],
    wgpu: "W.mat4.multiply($0, $1, $out)",
    three: "$out.multiplyMatrices($0, $1)",
  },
  {
    name: "mat4.invert",
    out: "mat4",
    args: ["mat4"],
    wgpu: "W.mat4.inverse($0, $out)",
    three: "$out.copy($0).invert()",
  },
  {
    name: "mat4.transpose",
    out: "mat4",
    args: ["mat4"],
    wgpu: "W.mat4.transpose($0, $out)",
    three: "$out.copy($0).transpose()",
  },
  {
    name: "mat4.determinant",
    args: ["mat4"],
    ret: "scalar",
    wgpu: "W.mat4.determinant($0)",
    three: "$0.determinant()",
  },
  { name: "mat4.translate", out: "mat4", args: ["mat4", "vec3"], wgpu: "W.mat4.translate($0, $1, $out)" },
  {
    name: "mat4.scale",
    out: "mat4",
    args: ["mat4", "vec3"],
    wgpu: "W.mat4.scale($0, $1, $out)",
    three: "$out.copy($0).scale($1)",
  },
  { name: "mat4.rotate", out: "mat4", args: ["mat4", "angle", "axis"], wgpu: "W.mat4.rotate($0, $2, $1, $out)" },
  { name: "mat4.rotateX", out: "mat4", args: ["mat4", "angle"], wgpu: "W.mat4.rotateX($0, $1, $out)" },
  {
    name: "mat4.fromRotation",
    out: "mat4",
    args: ["angle", "axis"],
    wgpu: "W.mat4.axisRotation($1, $0, $out)",
    three: "$out.makeRotationAxis($1, $0)",
  },
  {
    name: "mat4.fromQuat",
    out: "mat4",
    args: ["quat"],
    wgpu: "W.mat4.fromQuat($0, $out)",
    three: "$out.makeRotationFromQuaternion($0)",
  },
  {
    name: "mat4.fromRotationTranslationScale",
    out: "mat4",
    args: ["quat", "vec3", "vec3b"],
    three: "$out.compose($1, $0, $2)",
  },
  {
    name: "mat4.perspective",
    out: "mat4",
    args: ["fovy", "aspect", "near", "far"],
    wgpu: "W.mat4.perspective($0, $1, $2, $3, $out)",
    three: "$out.makePerspective(-@pr, @pr, @pt, -@pt, $2, $3)",
    note: "wgpu-matrix: [0, 1] depth; three.js: from precomputed frustum bounds",
  },
  {
    name: "mat4.ortho",
    out: "mat4",
    args: ["left", "right", "bottom", "top", "near", "far"],
    wgpu: "W.mat4.ortho($0, $1, $2, $3, $4, $5, $out)",
    three: "$out.makeOrthographic($0, $1, $3, $2, $4, $5)",
    note: "wgpu-matrix: [0, 1] depth",
  },
  { name: "mat4.lookAt", out: "mat4", args: ["vec3", "vec3b", "up"], wgpu: "W.mat4.lookAt($0, $1, $2, $out)" },
  { name: "mat4.targetTo", out: "mat4", args: ["vec3", "vec3b", "up"], wgpu: "W.mat4.cameraAim($0, $1, $2, $out)" },
  { name: "mat4.getRotation", out: "quat", args: ["mat4"] },
  {
    name: "mat4.getScaling",
    out: "vec3",
    args: ["mat4"],
    wgpu: "W.mat4.getScaling($0, $out)",
    three: "$out.setFromMatrixScale($0)",
  },
  // mat3
  { name: "mat3.normalFromMat4", out: "mat3", args: ["mat4"], three: "$out.getNormalMatrix($0)" },
  {
    name: "mat3.fromMat4",
    out: "mat3",
    args: ["mat4"],
    wgpu: "W.mat3.fromMat4($0, $out)",
    three: "$out.setFromMatrix4($0)",
  },
  { name: "mat3.fromQuat", out: "mat3", args: ["quat"], wgpu: "W.mat3.fromQuat($0, $out)" },
  {
    name: "mat3.invert",
    out: "mat3",
    args: ["mat3"],
    wgpu: "W.mat3.inverse($0, $out)",
    three: "$out.copy($0).invert()",
  },
  {
    name: "mat3.multiply",
    out: "mat3",
    args: ["mat3", "mat3b"],
    wgpu: "W.mat3.multiply($0, $1, $out)",
    three: "$out.multiplyMatrices($0, $1)",
  },
  // quat
  {
    name: "quat.multiply",
    out: "quat",
    args: ["quat", "quatb"],
    wgpu: "W.quat.multiply($0, $1, $out)",
    three: "$out.multiplyQuaternions($0, $1)",
  },
  {
    name: "quat.slerp",
    out: "quat",
    args: ["quat", "quatb", "t"],
    wgpu: "W.quat.slerp($0, $1, $2, $out)",
    three: "$out.slerpQuaternions($0, $1, $2)",
  },
  {
    name: "quat.fromEuler",
    out: "quat",
    args: ["degX", "degY", "degZ"],
    wgpu: "W.quat.fromEuler($0 * D2R, $1 * D2R, $2 * D2R, 'zyx', $out)",
    three: "$out.setFromEuler($euler)",
    note: "peers take radians",
  },
  {
    name: "quat.rotationTo",
    out: "quat",
    args: ["unit", "unitb"],
    wgpu: "W.quat.rotationTo($0, $1, $out)",
    three: "$out.setFromUnitVectors($0, $1)",
  },
  {
    name: "quat.setAxisAngle",
    out: "quat",
    args: ["axis", "angle"],
    wgpu: "W.quat.fromAxisAngle($0, $1, $out)",
    three: "$out.setFromAxisAngle($0, $1)",
  },
  { name: "quat.getAxisAngle", out: "vec3", args: ["quat"], ret: "scalar", wgpu: "W.quat.toAxisAngle($0, $out).angle" },
  {
    name: "quat.normalize",
    out: "quat",
    args: ["quatn"],
    wgpu: "W.quat.normalize($0, $out)",
    three: "$out.copy($0).normalize()",
  },
  { name: "quat.invert", out: "quat", args: ["quatn"], wgpu: "W.quat.inverse($0, $out)" },
  { name: "quat.fromMat3", out: "quat", args: ["rot3"], wgpu: "W.quat.fromMat($0, $out)" },
  { name: "quat.rotateX", out: "quat", args: ["quat", "angle"], wgpu: "W.quat.rotateX($0, $1, $out)" },
  // quat2
  { name: "quat2.multiply", out: "quat2", args: ["quat2", "quat2b"] },
  // vec3
  {
    name: "vec3.transformMat4",
    out: "vec3",
    args: ["vec3", "mat4"],
    wgpu: "W.vec3.transformMat4($0, $1, $out)",
    three: "$out.copy($0).applyMatrix4($1)",
  },
  {
    name: "vec3.transformQuat",
    out: "vec3",
    args: ["vec3", "quat"],
    wgpu: "W.vec3.transformQuat($0, $1, $out)",
    three: "$out.copy($0).applyQuaternion($1)",
  },
  {
    name: "vec3.transformMat3",
    out: "vec3",
    args: ["vec3", "mat3"],
    wgpu: "W.vec3.transformMat3($0, $1, $out)",
    three: "$out.copy($0).applyMatrix3($1)",
  },
  {
    name: "vec3.normalize",
    out: "vec3",
    args: ["vec3"],
    wgpu: "W.vec3.normalize($0, $out)",
    three: "$out.copy($0).normalize()",
  },
  {
    name: "vec3.cross",
    out: "vec3",
    args: ["vec3", "vec3b"],
    wgpu: "W.vec3.cross($0, $1, $out)",
    three: "$out.crossVectors($0, $1)",
  },
  { name: "vec3.angle", args: ["vec3", "vec3b"], ret: "scalar", wgpu: "W.vec3.angle($0, $1)", three: "$0.angleTo($1)" },
  // vec4
  {
    name: "vec4.transformMat4",
    out: "vec4",
    args: ["vec4", "mat4"],
    wgpu: "W.vec4.transformMat4($0, $1, $out)",
    three: "$out.copy($0).applyMatrix4($1)",
  },
];
