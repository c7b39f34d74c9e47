// The loops that bench/matrices.mjs times (bundled by it with esbuild, glmx straight
// from src/). Each case builds its seeded inputs once per size and returns one function
// per variant; each function does the whole batch once and returns something of its
// result (consumed by the runner). Peers: the best loop a user can write today with
// gl-matrix 3.4.4 (scratch arrays and `set`, or subarray views made once and reused),
// and three.js where it has the operation.
import * as GL from "gl-matrix";
import * as T from "three";
import * as B from "../src/batch.ts";

export const setBackend = B.setBackend;

/** mulberry32: seeded floats in [0, 1). */
function seeded(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function trs(n, seed) {
  const r = seeded(seed);
  const q = new Float32Array(4 * n);
  const t = new Float32Array(3 * n);
  const s = new Float32Array(3 * n);
  for (let i = 0; i < n; i++) {
    const v = q.subarray(4 * i, 4 * i + 4);
    v.set([r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5]);
    GL.quat.normalize(v, v);
    t.set([20 * r() - 10, 20 * r() - 10, 20 * r() - 10], 3 * i);
    s.set([0.5 + r(), 0.5 + r(), 0.5 + r()], 3 * i);
  }
  return { q, t, s };
}

function matrices(n, seed) {
  const { q, t, s } = trs(n, seed);
  return B.composeMatrices(new Float32Array(16 * n), q, t, s);
}

const views = (a, width, n) => Array.from({ length: n }, (_, i) => a.subarray(width * i, width * (i + 1)));

const vp = GL.mat4.multiply(
  new Float32Array(16),
  GL.mat4.perspective(new Float32Array(16), 1, 1.5, 0.1, 100),
  GL.mat4.lookAt(new Float32Array(16), [3, 4, 5], [0, 0, 0], [0, 1, 0]),
);

/** Copies through a WebAssembly memory in chunks, no kernel: the floor under "glmx wasm" with copies. */
function copiesOnly(inputs, out, perItem, n) {
  const h = new Float32Array(new WebAssembly.Memory({ initial: 5 }).buffer);
  const per = Math.floor((h.length - 128) / perItem / 4) * 4;
  const inViews = inputs.map(([a, w]) => {
    const v = [];
    for (let d = 0; d < n; d += per) v.push(a.subarray(d * w, Math.min(n, d + per) * w));
    return v;
  });
  const outW = out[1];
  return () => {
    for (let c = 0, d = 0; d < n; c++, d += per) {
      let at = 16;
      for (const v of inViews) {
        h.set(v[c], at);
        at += v[c].length + 16;
      }
      const m = Math.min(n - d, per);
      out[0].set(h.subarray(at, at + m * outW), d * outW);
    }
    return out[0][0];
  };
}

/** A random tree: node 0 the root, every other node's parent an earlier node. */
function tree(n, seed) {
  const r = seeded(seed);
  return Int32Array.from({ length: n }, (_, i) => (i === 0 ? -1 : Math.floor(r() * i)));
}

export const cases = {
  /** out[i] = fromRotationTranslationScale(q[i], t[i], s[i]) into an instance buffer */
  compose(n) {
    const { q, t, s } = trs(n, 1);
    const out = new Float32Array(16 * n);
    const g = B.allocateGroup({ q: 4 * n, t: 3 * n, s: 3 * n, out: 16 * n });
    g.q.set(q);
    g.t.set(t);
    g.s.set(s);
    const qs = new Float32Array(4);
    const ts = new Float32Array(3);
    const ss = new Float32Array(3);
    const m = new Float32Array(16);
    const qv = views(q, 4, n);
    const tv = views(t, 3, n);
    const sv = views(s, 3, n);
    const ov = views(out, 16, n);
    const mesh = new T.InstancedMesh(new T.BufferGeometry(), new T.MeshBasicMaterial(), n);
    const pos = Array.from({ length: n }, (_, i) => new T.Vector3(t[3 * i], t[3 * i + 1], t[3 * i + 2]));
    const rot = Array.from(
      { length: n },
      (_, i) => new T.Quaternion(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]),
    );
    const scl = Array.from({ length: n }, (_, i) => new T.Vector3(s[3 * i], s[3 * i + 1], s[3 * i + 2]));
    const tm = new T.Matrix4();
    return {
      "glmx wasm, allocated": [() => B.composeMatrices(g.out, g.q, g.t, g.s)[5], "wasm"],
      "glmx wasm": [() => B.composeMatrices(out, q, t, s)[5], "wasm"],
      "glmx js": [() => B.composeMatrices(out, q, t, s)[5], "js"],
      "gl-matrix, scratch + set": [
        () => {
          for (let i = 0; i < n; i++) {
            qs[0] = q[4 * i];
            qs[1] = q[4 * i + 1];
            qs[2] = q[4 * i + 2];
            qs[3] = q[4 * i + 3];
            ts[0] = t[3 * i];
            ts[1] = t[3 * i + 1];
            ts[2] = t[3 * i + 2];
            ss[0] = s[3 * i];
            ss[1] = s[3 * i + 1];
            ss[2] = s[3 * i + 2];
            GL.mat4.fromRotationTranslationScale(m, qs, ts, ss);
            out.set(m, 16 * i);
          }
          return out[5];
        },
      ],
      "gl-matrix, views": [
        () => {
          for (let i = 0; i < n; i++) GL.mat4.fromRotationTranslationScale(ov[i], qv[i], tv[i], sv[i]);
          return out[5];
        },
      ],
      "three compose + setMatrixAt": [
        () => {
          for (let i = 0; i < n; i++) mesh.setMatrixAt(i, tm.compose(pos[i], rot[i], scl[i]));
          return mesh.instanceMatrix.array[5];
        },
      ],
      "copies only": [
        copiesOnly(
          [
            [q, 4],
            [t, 3],
            [s, 3],
          ],
          [out, 16],
          26,
          n,
        ),
      ],
    };
  },

  /** local[i] = compose(q[i], t[i], s[i]); world[i] = world[parent[i]] · local[i] on a random tree */
  sceneGraph(n) {
    const { q, t, s } = trs(n, 5);
    for (let i = 0; i < s.length; i++) s[i] = 0.9 + 0.2 * (s[i] - 0.5); // scales near 1: bounded down deep paths
    const parents = tree(n, 6);
    const local = new Float32Array(16 * n);
    const world = new Float32Array(16 * n);
    const g = B.allocateGroup({ q: 4 * n, t: 3 * n, s: 3 * n, parents: ["int32", n], local: 16 * n, world: 16 * n });
    g.q.set(q);
    g.t.set(t);
    g.s.set(s);
    g.parents.set(parents);
    const qv = views(q, 4, n);
    const tv = views(t, 3, n);
    const sv = views(s, 3, n);
    const lv = views(local, 16, n);
    const wv = views(world, 16, n);
    const nodes = Array.from({ length: n }, (_, i) => {
      const o = new T.Object3D();
      o.position.set(t[3 * i], t[3 * i + 1], t[3 * i + 2]);
      o.quaternion.set(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
      o.scale.set(s[3 * i], s[3 * i + 1], s[3 * i + 2]);
      return o;
    });
    for (let i = 1; i < n; i++) nodes[parents[i]].add(nodes[i]);
    const copyIn = [q, t, s, parents];
    // the arrays whole in one WebAssembly memory, as the wasm backend copies them
    const mem = new WebAssembly.Memory({ initial: Math.ceil((172 * n + 1024) / 65536) }).buffer;
    let at = 64;
    const place = (C, len) => {
      const v = new C(mem, at, len);
      at += Math.ceil(v.byteLength / 16) * 16 + 64;
      return v;
    };
    const copies = [
      ...copyIn.map((a) => place(a.constructor, a.length)),
      place(Float32Array, 16 * n),
      place(Float32Array, 16 * n),
    ];
    return {
      "glmx wasm, allocated": [
        () => B.worldMatricesFromTRS(g.world, g.local, g.parents, g.q, g.t, g.s)[n * 16 - 4],
        "wasm",
      ],
      "glmx wasm": [() => B.worldMatricesFromTRS(world, local, parents, q, t, s)[n * 16 - 4], "wasm"],
      "glmx js": [() => B.worldMatricesFromTRS(world, local, parents, q, t, s)[n * 16 - 4], "js"],
      "gl-matrix, views": [
        () => {
          for (let i = 0; i < n; i++) {
            GL.mat4.fromRotationTranslationScale(lv[i], qv[i], tv[i], sv[i]);
            const p = parents[i];
            if (p < 0) GL.mat4.copy(wv[i], lv[i]);
            else GL.mat4.multiply(wv[i], wv[p], lv[i]);
          }
          return world[n * 16 - 4];
        },
      ],
      "three updateMatrixWorld": [
        () => {
          nodes[0].updateMatrixWorld(true);
          return nodes[n - 1].matrixWorld.elements[12];
        },
      ],
      "copies only": [
        () => {
          for (let j = 0; j < 4; j++) copies[j].set(copyIn[j]);
          local.set(copies[4]);
          world.set(copies[5]);
          return world[0];
        },
      ],
    };
  },

  /** out[i] = a[i]⁻¹ (rigid transforms with scale: all invertible) */
  invert(n) {
    const a = matrices(n, 8);
    const out = new Float32Array(16 * n);
    const g = B.allocateGroup({ a: 16 * n, out: 16 * n });
    g.a.set(a);
    const as = new Float32Array(16);
    const m = new Float32Array(16);
    const av = views(a, 16, n);
    const ov = views(out, 16, n);
    const ta = Array.from({ length: n }, (_, i) => new T.Matrix4().fromArray(a, 16 * i));
    const tm = new T.Matrix4();
    const tout = new Float32Array(16 * n);
    return {
      "glmx wasm, allocated": [() => B.invertMatrices(g.out, g.a) + g.out[5], "wasm"],
      "glmx wasm": [() => B.invertMatrices(out, a) + out[5], "wasm"],
      "glmx js": [() => B.invertMatrices(out, a) + out[5], "js"],
      "gl-matrix, scratch + set": [
        () => {
          for (let i = 0; i < n; i++) {
            for (let k = 0; k < 16; k++) as[k] = a[16 * i + k];
            if (GL.mat4.invert(m, as)) out.set(m, 16 * i);
          }
          return out[5];
        },
      ],
      "gl-matrix, views": [
        () => {
          for (let i = 0; i < n; i++) GL.mat4.invert(ov[i], av[i]);
          return out[5];
        },
      ],
      "three invert + toArray": [
        () => {
          for (let i = 0; i < n; i++)
            tm.copy(ta[i])
              .invert()
              .toArray(tout, 16 * i);
          return tout[5];
        },
      ],
      "copies only": [copiesOnly([[a, 16]], [out, 16], 32, n)],
    };
  },

  /** skinned positions: 4 influences per vertex (Uint16Array joints), 64 joints */
  skinning(n) {
    const r = seeded(7);
    const nj = 64;
    const src = Float32Array.from({ length: 3 * n }, () => 2 * r() - 1);
    const joints = Uint16Array.from({ length: 4 * n }, () => Math.floor(r() * nj));
    const weights = new Float32Array(4 * n);
    for (let i = 0; i < n; i++) {
      const w = [r(), r(), r(), r()];
      const sum = w[0] + w[1] + w[2] + w[3];
      for (let k = 0; k < 4; k++) weights[4 * i + k] = w[k] / sum;
    }
    // three.js: a skeleton of nj bones under one root, bound with an identity bind matrix, then posed
    const root = new T.Bone();
    const bones = Array.from({ length: nj }, () => {
      const b = new T.Bone();
      b.position.set(r() - 0.5, r() - 0.5, r() - 0.5);
      root.add(b);
      return b;
    });
    root.updateMatrixWorld(true);
    const skeleton = new T.Skeleton(bones);
    const geometry = new T.BufferGeometry();
    geometry.setAttribute("position", new T.BufferAttribute(src, 3));
    geometry.setAttribute("skinIndex", new T.Uint16BufferAttribute(joints, 4));
    geometry.setAttribute("skinWeight", new T.Float32BufferAttribute(weights, 4));
    const mesh = new T.SkinnedMesh(geometry, new T.MeshBasicMaterial());
    mesh.add(root);
    mesh.bind(skeleton, new T.Matrix4());
    for (const b of bones) b.quaternion.setFromEuler(new T.Euler(r(), r(), r()));
    root.updateMatrixWorld(true);
    const v = new T.Vector3();
    const tout = new Float32Array(3 * n);
    // glmx and gl-matrix: the same joint matrices (bone world × bone inverse), computed in each call
    const boneWorld = new Float32Array(16 * nj);
    const boneInverse = new Float32Array(16 * nj);
    bones.forEach((b, j) => {
      boneWorld.set(b.matrixWorld.elements, 16 * j);
      boneInverse.set(skeleton.boneInverses[j].elements, 16 * j);
    });
    const out = new Float32Array(3 * n);
    const jm = new Float32Array(16 * nj);
    const g = B.allocateGroup({
      src: 3 * n,
      out: 3 * n,
      jm: 16 * nj,
      bw: 16 * nj,
      bi: 16 * nj,
      joints: ["uint16", 4 * n],
      weights: 4 * n,
    });
    g.src.set(src);
    g.joints.set(joints);
    g.weights.set(weights);
    g.bw.set(boneWorld);
    g.bi.set(boneInverse);
    const jv = views(jm, 16, nj);
    const bwv = views(boneWorld, 16, nj);
    const biv = views(boneInverse, 16, nj);
    const p = new Float32Array(3);
    const tmp = new Float32Array(3);
    const sum = new Float32Array(3);
    return {
      "glmx wasm, allocated": [
        () => {
          B.multiplyMatrices(g.jm, g.bw, g.bi);
          return B.skinPoints(g.out, g.src, g.jm, g.joints, g.weights)[7];
        },
        "wasm",
      ],
      "glmx wasm": [
        () => {
          B.multiplyMatrices(jm, boneWorld, boneInverse);
          return B.skinPoints(out, src, jm, joints, weights)[7];
        },
        "wasm",
      ],
      "glmx js": [
        () => {
          B.multiplyMatrices(jm, boneWorld, boneInverse);
          return B.skinPoints(out, src, jm, joints, weights)[7];
        },
        "js",
      ],
      "gl-matrix, scratch + set": [
        () => {
          for (let j = 0; j < nj; j++) GL.mat4.multiply(jv[j], bwv[j], biv[j]);
          for (let i = 0; i < n; i++) {
            p[0] = src[3 * i];
            p[1] = src[3 * i + 1];
            p[2] = src[3 * i + 2];
            sum[0] = 0;
            sum[1] = 0;
            sum[2] = 0;
            for (let k = 4 * i; k < 4 * i + 4; k++) {
              GL.vec3.transformMat4(tmp, p, jv[joints[k]]);
              GL.vec3.scaleAndAdd(sum, sum, tmp, weights[k]);
            }
            out.set(sum, 3 * i);
          }
          return out[7];
        },
      ],
      "three applyBoneTransform": [
        () => {
          for (let i = 0; i < n; i++) {
            v.fromArray(src, 3 * i);
            mesh.applyBoneTransform(i, v);
            v.toArray(tout, 3 * i);
          }
          return tout[7];
        },
      ],
      "copies only": [
        copiesOnly(
          [
            [src, 3],
            [weights, 4],
          ],
          [out, 3],
          10,
          n,
        ),
      ],
    };
  },

  /** out[i] = viewProjection · model[i] */
  multiplyLeft(n) {
    const b = matrices(n, 2);
    const out = new Float32Array(16 * n);
    const g = B.allocateGroup({ b: 16 * n, out: 16 * n });
    g.b.set(b);
    const bs = new Float32Array(16);
    const m = new Float32Array(16);
    const bv = views(b, 16, n);
    const ov = views(out, 16, n);
    const tvp = new T.Matrix4().fromArray(vp);
    const models = Array.from({ length: n }, (_, i) => new T.Matrix4().fromArray(b, 16 * i));
    const tm = new T.Matrix4();
    const tout = new Float32Array(16 * n);
    return {
      "glmx wasm, allocated": [() => B.multiplyMatricesLeft(g.out, vp, g.b)[5], "wasm"],
      "glmx wasm": [() => B.multiplyMatricesLeft(out, vp, b)[5], "wasm"],
      "glmx js": [() => B.multiplyMatricesLeft(out, vp, b)[5], "js"],
      "gl-matrix, scratch + set": [
        () => {
          for (let i = 0; i < n; i++) {
            for (let k = 0; k < 16; k++) bs[k] = b[16 * i + k];
            GL.mat4.multiply(m, vp, bs);
            out.set(m, 16 * i);
          }
          return out[5];
        },
      ],
      "gl-matrix, views": [
        () => {
          for (let i = 0; i < n; i++) GL.mat4.multiply(ov[i], vp, bv[i]);
          return out[5];
        },
      ],
      "three multiplyMatrices + toArray": [
        () => {
          for (let i = 0; i < n; i++) tm.multiplyMatrices(tvp, models[i]).toArray(tout, 16 * i);
          return tout[5];
        },
      ],
      "copies only": [copiesOnly([[b, 16]], [out, 16], 32, n)],
    };
  },

  /** out[i] = a[i] · b[i] */
  multiply(n) {
    const a = matrices(n, 3);
    const b = matrices(n, 4);
    const out = new Float32Array(16 * n);
    const g = B.allocateGroup({ a: 16 * n, b: 16 * n, out: 16 * n });
    g.a.set(a);
    g.b.set(b);
    const as = new Float32Array(16);
    const bs = new Float32Array(16);
    const m = new Float32Array(16);
    const av = views(a, 16, n);
    const bv = views(b, 16, n);
    const ov = views(out, 16, n);
    const ta = Array.from({ length: n }, (_, i) => new T.Matrix4().fromArray(a, 16 * i));
    const tb = Array.from({ length: n }, (_, i) => new T.Matrix4().fromArray(b, 16 * i));
    const tm = new T.Matrix4();
    const tout = new Float32Array(16 * n);
    return {
      "glmx wasm, allocated": [() => B.multiplyMatrices(g.out, g.a, g.b)[5], "wasm"],
      "glmx wasm": [() => B.multiplyMatrices(out, a, b)[5], "wasm"],
      "glmx js": [() => B.multiplyMatrices(out, a, b)[5], "js"],
      "gl-matrix, scratch + set": [
        () => {
          for (let i = 0; i < n; i++) {
            for (let k = 0; k < 16; k++) as[k] = a[16 * i + k];
            for (let k = 0; k < 16; k++) bs[k] = b[16 * i + k];
            GL.mat4.multiply(m, as, bs);
            out.set(m, 16 * i);
          }
          return out[5];
        },
      ],
      "gl-matrix, views": [
        () => {
          for (let i = 0; i < n; i++) GL.mat4.multiply(ov[i], av[i], bv[i]);
          return out[5];
        },
      ],
      "three multiplyMatrices + toArray": [
        () => {
          for (let i = 0; i < n; i++) tm.multiplyMatrices(ta[i], tb[i]).toArray(tout, 16 * i);
          return tout[5];
        },
      ],
      "copies only": [
        copiesOnly(
          [
            [a, 16],
            [b, 16],
          ],
          [out, 16],
          48,
          n,
        ),
      ],
    };
  },
};
