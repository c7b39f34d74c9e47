/**
 * A real glTF: a skinned, animated file built with @gltf-transform/core 4.5.1 (a joint tree,
 * inverse bind matrices, a skinned mesh, LINEAR / STEP / CUBICSPLINE channels on rotation,
 * translation and scale), written as a GLB, read back, and played through glmx's batch pipeline
 * (packClip → sampleClip → worldMatricesFromTRS → multiplyMatrices by the inverse binds). three.js
 * 0.187 plays the same GLB (GLTFLoader.parse, AnimationMixer, updateMatrixWorld, bone.matrixWorld ·
 * boneInverse) and every joint matrix is compared at many times.
 */
import { Document, NodeIO } from "@gltf-transform/core";
import * as gl from "gl-matrix";
import { AnimationMixer, type Bone, LoopOnce, type SkinnedMesh } from "three";
import { GLTFLoader } from "three/examples/jsm/loaders/GLTFLoader.js";
import { beforeAll, describe, expect, it } from "vitest";
import * as batch from "../src/batch.js";
import { seeded } from "./harness/seeded.js";

const rand = seeded(5);
const JOINTS = 12;
const parentOf = (j: number) => (j === 0 ? -1 : (j - 1) >> 1);
const INTERPOLATIONS = ["LINEAR", "STEP", "CUBICSPLINE"] as const;

function unitQuat(spread: number): number[] {
  const axis = [rand() - 0.5, rand() - 0.5, rand() - 0.5];
  const n = Math.hypot(...axis);
  const angle = (rand() - 0.5) * spread;
  const s = Math.sin(angle / 2) / n;
  return [axis[0]! * s, axis[1]! * s, axis[2]! * s, Math.cos(angle / 2)];
}

/** The GLB: joints j0…j11 (a binary tree), a skinned triangle list, one clip of 3 × 12 channels. */
async function buildGlb(): Promise<Uint8Array> {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const f32 = (type: "SCALAR" | "VEC3" | "VEC4" | "MAT4", array: Float32Array) =>
    doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const nodes = [];
  const restWorld: gl.mat4[] = [];
  for (let j = 0; j < JOINTS; j++) {
    const t = [rand() - 0.5, 1, rand() - 0.5] as [number, number, number];
    const q = unitQuat(1) as [number, number, number, number];
    const s = [1, 1, 1] as [number, number, number];
    const node = doc.createNode(`j${j}`).setTranslation(t).setRotation(q).setScale(s);
    if (j > 0) nodes[parentOf(j)]!.addChild(node);
    nodes.push(node);
    // rest world matrices from the float32 values the file stores
    const local = gl.mat4.fromRotationTranslationScale(gl.mat4.create(), new Float32Array(q), new Float32Array(t), s);
    restWorld.push(j === 0 ? local : gl.mat4.multiply(gl.mat4.create(), restWorld[parentOf(j)]!, local));
  }
  const ibm = new Float32Array(16 * JOINTS);
  for (const [j, w] of restWorld.entries()) ibm.set(gl.mat4.invert(gl.mat4.create(), w)!, 16 * j);
  const skin = doc.createSkin("skin").setSkeleton(nodes[0]!).setInverseBindMatrices(f32("MAT4", ibm));
  for (const n of nodes) skin.addJoint(n);
  const V = 30;
  const position = new Float32Array(3 * V).map(() => rand() * 4 - 2);
  const joints = new Uint16Array(4 * V).map(() => Math.floor(rand() * JOINTS));
  const weights = new Float32Array(4 * V).fill(0.25);
  const prim = doc
    .createPrimitive()
    .setAttribute("POSITION", f32("VEC3", position))
    .setAttribute("JOINTS_0", doc.createAccessor().setType("VEC4").setArray(joints).setBuffer(buffer))
    .setAttribute("WEIGHTS_0", f32("VEC4", weights));
  const meshNode = doc.createNode("body").setMesh(doc.createMesh("body").addPrimitive(prim)).setSkin(skin);
  doc.createScene("scene").addChild(nodes[0]!).addChild(meshNode);
  const anim = doc.createAnimation("clip");
  nodes.forEach((node, j) => {
    for (const [p, path] of (["translation", "rotation", "scale"] as const).entries()) {
      const interpolation = INTERPOLATIONS[(j + p) % 3]!;
      const n = 2 + Math.floor(rand() * 8);
      const times = new Float32Array(n);
      let t = rand() * 0.3;
      for (let k = 0; k < n; k++) {
        times[k] = t;
        t += 0.05 + rand() * 0.4;
      }
      const width = path === "rotation" ? 4 : 3;
      const per = interpolation === "CUBICSPLINE" ? 3 : 1;
      const values = new Float32Array(n * per * width);
      for (let k = 0; k < n * per; k++) {
        const tangent = per === 3 && k % 3 !== 1;
        const v =
          path === "rotation"
            ? tangent
              ? [rand() - 0.5, rand() - 0.5, rand() - 0.5, rand() - 0.5].map((x) => x * 0.5)
              : unitQuat(2)
            : path === "scale"
              ? tangent
                ? [rand() - 0.5, rand() - 0.5, rand() - 0.5]
                : [0.8 + rand() * 0.4, 0.8 + rand() * 0.4, 0.8 + rand() * 0.4]
              : tangent
                ? [rand() - 0.5, rand() - 0.5, rand() - 0.5]
                : [rand() - 0.5, 1 + rand() - 0.5, rand() - 0.5];
        values.set(v, k * width);
      }
      const sampler = doc
        .createAnimationSampler()
        .setInput(f32("SCALAR", times))
        .setOutput(f32(width === 4 ? "VEC4" : "VEC3", values))
        .setInterpolation(interpolation);
      anim.addSampler(sampler);
      anim.addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath(path).setSampler(sampler));
    }
  });
  return new NodeIO().writeBinary(doc);
}

let glb: Uint8Array;
beforeAll(async () => {
  glb = await buildGlb();
});

/** glmx: read the GLB back with gltf-transform and set up the batch pipeline from it. */
async function glmxPlayer() {
  const doc = await new NodeIO().readBinary(glb);
  const root = doc.getRoot();
  const skin = root.listSkins()[0]!;
  const joints = skin.listJoints();
  const index = new Map(joints.map((n, j) => [n, j]));
  const n = joints.length;
  const parents = new Int32Array(n);
  const R = new Float32Array(4 * n);
  const T = new Float32Array(3 * n);
  const S = new Float32Array(3 * n);
  joints.forEach((node, j) => {
    const p = node.getParentNode();
    parents[j] = p !== null && index.has(p) ? index.get(p)! : -1;
    R.set(node.getRotation(), 4 * j);
    T.set(node.getTranslation(), 3 * j);
    S.set(node.getScale(), 3 * j);
  });
  const channels: batch.ClipChannel[] = root
    .listAnimations()[0]!
    .listChannels()
    .map((c) => {
      const sampler = c.getSampler()!;
      return {
        target: index.get(c.getTargetNode()!)!,
        path: c.getTargetPath() as "translation" | "rotation" | "scale",
        times: sampler.getInput()!.getArray()!,
        values: sampler.getOutput()!.getArray()!,
        interpolation: sampler.getInterpolation(),
      };
    });
  const clip = batch.packClip(channels);
  const inverseBinds = new Float32Array(skin.getInverseBindMatrices()!.getArray()!);
  const local = new Float32Array(16 * n);
  const world = new Float32Array(16 * n);
  const jointMatrices = new Float32Array(16 * n);
  const cursors = batch.createClipCursors(clip);
  return {
    clip,
    play(t: number): Float32Array {
      batch.sampleClip(clip, t, R, T, S, cursors);
      batch.worldMatricesFromTRS(world, local, parents, R, T, S);
      return batch.multiplyMatrices(jointMatrices, world, inverseBinds);
    },
  };
}

/** three.js: GLTFLoader.parse, an AnimationMixer on the scene, the clip played once and held. */
async function threePlayer() {
  const buffer = glb.buffer.slice(glb.byteOffset, glb.byteOffset + glb.byteLength) as ArrayBuffer;
  const gltf = await new Promise<{ scene: import("three").Group; animations: import("three").AnimationClip[] }>(
    (resolve, reject) => new GLTFLoader().parse(buffer, "", resolve as never, reject),
  );
  let mesh: SkinnedMesh | undefined;
  gltf.scene.traverse((o) => {
    if ((o as SkinnedMesh).isSkinnedMesh) mesh = o as SkinnedMesh;
  });
  const mixer = new AnimationMixer(gltf.scene);
  const action = mixer.clipAction(gltf.animations[0]!);
  action.setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const bones = mesh!.skeleton.bones as Bone[];
  const inverses = mesh!.skeleton.boneInverses;
  return {
    duration: gltf.animations[0]!.duration,
    play(t: number): number[] {
      action.reset(); // a finished LoopOnce action is paused: the times below go back and forth
      mixer.setTime(t);
      gltf.scene.updateMatrixWorld(true);
      return bones.flatMap((b, j) => b.matrixWorld.clone().multiply(inverses[j]!).elements);
    },
  };
}

describe("a skinned, animated glTF through the batch pipeline, against three.js", () => {
  it("every joint matrix at 400 times (keyframe times included) agrees with three.js", async () => {
    const ours = await glmxPlayer();
    const theirs = await threePlayer();
    expect(ours.clip.channels).toBe(3 * JOINTS);
    expect(theirs.duration).toBeCloseTo(ours.clip.end, 6);
    // the keyframe times themselves, and times between and after them
    const keyTimes = Array.from(ours.clip.times);
    const times = [
      ...keyTimes,
      ...Array.from({ length: 400 - keyTimes.length }, (_, i) => (i / (400 - keyTimes.length)) * (ours.clip.end + 0.3)),
    ];
    let worst = 0;
    let worstAt = 0;
    for (const t of times) {
      const a = ours.play(t);
      const b = theirs.play(t);
      expect(b.length).toBe(a.length);
      for (let i = 0; i < a.length; i++) {
        const d = Math.abs(a[i]! - b[i]!);
        if (d > worst) {
          worst = d;
          worstAt = t;
        }
      }
    }
    console.log(
      `glTF joint matrices, glmx batch vs three.js: max |difference| ${worst.toExponential(2)} (t = ${worstAt.toFixed(4)}), ${times.length} times × ${JOINTS} joints × 16`,
    );
    // three.js rounds the sampled values to float32 and slerps with its nlerp shortcut; glmx stores
    // float32 matrices: the difference is a few float32 ulps of the joint matrices' entries (up to ~4; 8.9e-7 seen)
    expect(worst).toBeLessThan(2e-6);
  });
});
