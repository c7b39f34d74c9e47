/**
 * The glmx playground: a list of the lecture's transforms, composed with glmx
 * into M = Sₙ · … · S₁, drawn with WebGPU where the browser has it (else WebGL),
 * written out as the lecture writes matrices, and kept in the URL hash.
 */
import * as glMatrix from "../../../src/common.js";
import * as mat4 from "../../../src/mat4.js";
import * as quat from "../../../src/quat.js";
import type { mat4 as Mat4, ReadonlyMat4, ReadonlyQuat, ReadonlyVec3, vec3 as Vec3 } from "../../../src/types.js";
import * as vec3 from "../../../src/vec3.js";
import { mountAnimationStep } from "./animation.js";
import { mountBvhStep } from "./bvh-step.js";
import { drawDepthView } from "./depth-view.js";
import { mountPickingStep } from "./picking.js";
import { drawSpeedPlot } from "./plot.js";
import { createRenderer } from "./renderer.js";
import { COLORS, type Frame, type Renderer, type RGB, SIZE } from "./scene.js";
import { GpuScene } from "./scene-webgpu.js";
import {
  compose,
  decode,
  defaults,
  encode,
  eulerLockDistance,
  eulerSequence,
  fmt,
  formula,
  KIND_BY_ID,
  KINDS,
  num,
  PRESETS,
  program,
  type Step,
  type StepKind,
  sub,
} from "./steps.js";

const $ = <T extends HTMLElement>(selector: string): T => {
  const el = document.querySelector<T>(selector);
  if (!el) throw new Error(`playground: missing ${selector}`);
  return el;
};

const DEFAULT_HASH = "T:1.5,0,0/Ry:45";
const YELLOW: RGB = [1, 0.84, 0.3];
const SLERP: RGB = [0.36, 0.56, 1];
const LERP: RGB = [0.94, 0.63, 0.24];
const ORANGE: RGB = [0.94, 0.63, 0.24];

const state: { steps: Step[]; selected: number; playing: boolean } = {
  steps: decode(location.hash.length > 1 ? location.hash : DEFAULT_HASH),
  selected: 0,
  playing: false,
};

const ui = {
  steps: $<HTMLOListElement>("#steps"),
  addKind: $<HTMLSelectElement>("#add-kind"),
  add: $<HTMLButtonElement>("#add"),
  preset: $<HTMLSelectElement>("#preset"),
  clear: $<HTMLButtonElement>("#clear"),
  canvas: $<HTMLCanvasElement>("#gl"),
  stage: $<HTMLDivElement>("#stage"),
  labels: $<HTMLDivElement>("#labels"),
  noWebgl: $<HTMLDivElement>("#no-webgl"),
  banner: $<HTMLDivElement>("#banner"),
  plotBox: $<HTMLDivElement>("#plot-box"),
  plot: $<HTMLCanvasElement>("#plot"),
  play: $<HTMLButtonElement>("#play"),
  formula: $<HTMLParagraphElement>("#formula"),
  matrix: $<HTMLTableElement>("#matrix"),
  stepTitle: $<HTMLHeadingElement>("#step-title"),
  stepMatrix: $<HTMLTableElement>("#step-matrix"),
  quat: $<HTMLDivElement>("#quat"),
  code: $<HTMLElement>("#code"),
  copy: $<HTMLButtonElement>("#copy"),
  copyLink: $<HTMLButtonElement>("#copy-link"),
  renderer: $<HTMLParagraphElement>("#renderer"),
  depthBox: $<HTMLDetailsElement>("#depth-box"),
  depthPlot: $<HTMLCanvasElement>("#depth-plot"),
  depthCaption: $<HTMLParagraphElement>("#depth-caption"),
};

let scene: Renderer | null = null;
try {
  scene = await createRenderer(ui.canvas);
} catch (error) {
  ui.noWebgl.querySelector(".detail")!.textContent = `(${String(error)})`;
}
if (!scene) {
  ui.canvas.hidden = true;
  ui.noWebgl.hidden = false;
  document.querySelector(".legend")?.setAttribute("hidden", "");
  document.body.dataset.webgl = "missing";
  document.body.dataset.renderer = "none";
} else {
  document.body.dataset.renderer = scene.backend;
  if (scene.backend !== "webgpu") document.body.dataset.webgl = scene.backend === "webgl2" ? "2" : "1";
  ui.renderer.textContent = scene.label;
  ui.renderer.hidden = false;
  if (scene instanceof GpuScene) document.body.dataset.presentation = scene.presentation;
  document.addEventListener("renderer-changed", () => {
    ui.renderer.textContent = scene?.label ?? "";
  });
  // For the browser tests: the renderer, e.g. to read a WebGPU frame back.
  Object.assign(window, { glmxPlayground: { scene } });
  ui.canvas.addEventListener("webglcontextlost", (e) => {
    e.preventDefault();
    ui.noWebgl.hidden = false;
    ui.noWebgl.querySelector("strong")!.textContent = "The WebGL context was lost.";
  });
}

// ---------------------------------------------------------------- the step list

function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  props: Partial<HTMLElementTagNameMap[K]> & { dataset?: Record<string, string> } = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  const { dataset, ...rest } = props;
  Object.assign(node, rest);
  if (dataset) Object.assign(node.dataset, dataset);
  node.append(...children);
  return node;
}

function renderSteps(): void {
  ui.steps.replaceChildren();
  paramInputs.clear();
  state.steps.forEach((step, index) => {
    const kind = KIND_BY_ID.get(step.kind);
    if (!kind) return;
    const selected = index === state.selected;
    const li = el("li", { className: selected ? "step selected" : "step", dataset: { index: String(index) } });
    const head = el(
      "div",
      { className: "step-head" },
      el("span", { className: "factor" }, `S${sub(index + 1)}`),
      el("span", { className: "label", textContent: kind.label(step.values), title: kind.label(step.values) }),
    );
    const select = () => {
      state.selected = index;
      renderSteps();
      update();
      ui.steps.querySelector<HTMLElement>(`li[data-index="${index}"] .step-head`)?.focus();
    };
    head.tabIndex = 0;
    head.setAttribute("role", "button");
    head.setAttribute("aria-expanded", String(selected));
    head.addEventListener("click", select);
    head.addEventListener("keydown", (e) => {
      if (e.target === head && (e.key === "Enter" || e.key === " ")) {
        e.preventDefault();
        select();
      }
    });
    const tools = el("span", { className: "tools" });
    const tool = (text: string, title: string, action: () => void, disabled = false) => {
      const b = el("button", { type: "button", textContent: text, title, disabled, className: "icon" });
      b.setAttribute("aria-label", title);
      b.addEventListener("click", (e) => {
        e.stopPropagation();
        action();
        renderSteps();
        update();
      });
      tools.append(b);
    };
    tool("↑", "Move up (apply earlier)", () => move(index, -1), index === 0);
    tool("↓", "Move down (apply later)", () => move(index, 1), index === state.steps.length - 1);
    tool("✕", "Remove this step", () => {
      state.steps.splice(index, 1);
      state.selected = Math.min(state.selected, state.steps.length - 1);
    });
    head.append(tools);
    li.append(head);
    if (selected) li.append(controls(kind, step));
    ui.steps.append(li);
  });
  if (!state.steps.length) {
    ui.steps.append(el("li", { className: "empty", textContent: "No steps: M is the identity. Add one below." }));
  }
}

function move(index: number, by: number): void {
  const to = index + by;
  const [step] = state.steps.splice(index, 1);
  state.steps.splice(to, 0, step);
  if (state.selected === index) state.selected = to;
  else if (state.selected === to) state.selected = index;
}

function controls(kind: StepKind, step: Step): HTMLElement {
  const box = el("div", { className: "controls" });
  box.append(el("div", { className: "kind-title" }, `${kind.title} `, el("span", { className: "eq" }, kind.eq)));
  kind.params.forEach((p, i) => {
    const id = `param-${p.key}`;
    const row = el("div", { className: "param" });
    row.append(el("label", { htmlFor: id, textContent: p.label }));
    if (p.choices) {
      const select = el("select", { id, dataset: { key: p.key } });
      p.choices.forEach((c, j) => {
        select.append(el("option", { value: String(j), textContent: c, selected: j === step.values[i] }));
      });
      select.addEventListener("change", () => {
        step.values[i] = Number(select.value);
        refreshLabel();
        update();
      });
      select.classList.add("wide");
      row.append(select);
    } else {
      const range = el("input", {
        type: "range",
        min: String(p.min),
        max: String(p.max),
        step: String(p.step),
        value: String(step.values[i]),
        tabIndex: -1,
      });
      range.setAttribute("aria-label", `${p.label} slider`);
      const number = el("input", {
        id,
        type: "number",
        step: String(p.step),
        value: String(step.values[i]),
        dataset: { key: p.key },
      });
      const set = (text: string, from: HTMLInputElement) => {
        const x = Number(text);
        if (text.trim() === "" || !Number.isFinite(x)) return;
        step.values[i] = x;
        if (from !== range) range.value = text;
        if (from !== number) number.value = text;
        refreshLabel();
        update();
      };
      range.addEventListener("input", () => set(range.value, range));
      number.addEventListener("input", () => set(number.value, number));
      row.append(range, number);
      if (p.unit) row.append(el("span", { className: "unit", textContent: p.unit }));
      paramInputs.set(p.key, [range, number]);
    }
    box.append(row);
  });
  if (kind.id === "Q") {
    const play = el("button", { type: "button", className: "play", textContent: state.playing ? "Pause" : "Play t" });
    play.addEventListener("click", togglePlay);
    box.append(play);
  }
  if (kind.id === "E" || kind.id === "Eu") box.append(el("p", { className: "extracted" }));
  const warn = el("p", { className: "warning", hidden: true });
  box.append(warn);
  return box;
}

/** Inputs of the selected step, by parameter key (for the animation). */
const paramInputs = new Map<string, [HTMLInputElement, HTMLInputElement]>();

function refreshLabel(): void {
  const li = ui.steps.querySelector(`li[data-index="${state.selected}"] .label`);
  const step = state.steps[state.selected];
  const kind = step && KIND_BY_ID.get(step.kind);
  if (li && kind) li.textContent = kind.label(step.values);
}

// ---------------------------------------------------------------- output

function writeMatrix(table: HTMLTableElement, m: ReadonlyMat4): void {
  table.replaceChildren();
  for (let i = 0; i < 4; i++) {
    const tr = el("tr");
    // The lecture writes rows; glmx stores columns: entry (i, j) is m[4j + i].
    for (let j = 0; j < 4; j++) {
      const x = m[4 * j + i];
      const td = el("td", { textContent: fmt(x) });
      td.title = `m[${4 * j + i}] = ${x}`;
      if (Math.abs(x) < 5e-7) td.className = "zero";
      tr.append(td);
    }
    table.append(tr);
  }
  // Full precision, −0 kept (JSON would drop its sign): what the tests compare bit for bit.
  table.dataset.values = JSON.stringify(Array.from(m, num));
}

function isRotation(m: ReadonlyMat4): boolean {
  if (Math.abs(m[12]) + Math.abs(m[13]) + Math.abs(m[14]) > 1e-6) return false;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      const d = m[4 * i] * m[4 * j] + m[4 * i + 1] * m[4 * j + 1] + m[4 * i + 2] * m[4 * j + 2];
      if (Math.abs(d - (i === j ? 1 : 0)) > 1e-5) return false;
    }
  }
  const det =
    m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) + m[8] * (m[1] * m[6] - m[2] * m[5]);
  return det > 0;
}

function quatBlock(title: string, q: ReadonlyQuat): HTMLElement {
  const axis = vec3.create();
  const angle = quat.getAxisAngle(axis, q);
  const v = `(${fmt(q[0], 4)}, ${fmt(q[1], 4)}, ${fmt(q[2], 4)})`;
  return el(
    "div",
    { className: "quat" },
    el("div", { className: "quat-title", textContent: title }),
    el("code", { textContent: `q = (s, v) = (${fmt(q[3], 4)}, ${v})` }),
    el("div", {
      className: "quat-note",
      textContent:
        `stored [x, y, z, w] = [${Array.from(q, (x) => fmt(x, 4)).join(", ")}]; ` +
        (angle < 1e-6
          ? "no rotation"
          : `${fmt((angle * 180) / Math.PI, 2)}° about (${fmt(axis[0])}, ${fmt(axis[1])}, ${fmt(axis[2])})`),
    }),
  );
}

function renderQuaternions(M: ReadonlyMat4): void {
  ui.quat.replaceChildren();
  const step = state.steps[state.selected];
  const kind = step && KIND_BY_ID.get(step.kind);
  if (step && kind?.quaternion) {
    const q = kind.quaternion(quat.create(), step.values);
    ui.quat.append(quatBlock(`S${sub(state.selected + 1)}, ${kind.title.toLowerCase()}`, q));
    ui.quat.dataset.values = JSON.stringify(Array.from(q, num));
  } else {
    delete ui.quat.dataset.values;
    ui.quat.append(
      el("p", {
        className: "muted",
        textContent: step ? "The selected step is not a rotation, so it has no quaternion." : "No step selected.",
      }),
    );
  }
  if (state.steps.length > 1 && isRotation(M)) {
    ui.quat.append(quatBlock("M as a whole (mat4.getRotation)", mat4.getRotation(quat.create(), M)));
  }
}

const tmp = mat4.create();

function update(options: { hash?: boolean } = {}): void {
  const M = compose(state.steps);
  ui.formula.textContent = formula(state.steps);
  writeMatrix(ui.matrix, M);

  const step = state.steps[state.selected];
  const kind = step && KIND_BY_ID.get(step.kind);
  if (step && kind) {
    ui.stepTitle.textContent = `S${sub(state.selected + 1)} = ${kind.label(step.values)}`;
    writeMatrix(ui.stepMatrix, kind.matrix(tmp, step.values));
    ui.stepMatrix.hidden = false;
  } else {
    ui.stepTitle.textContent = "Selected step";
    ui.stepMatrix.hidden = true;
  }
  renderQuaternions(M);
  ui.code.textContent = program(state.steps);

  const warnings = state.steps.flatMap((s, i) => {
    const w = KIND_BY_ID.get(s.kind)?.warning?.(s.values);
    if (!w) return [];
    if (s.kind === "E") {
      return [
        `S${sub(i + 1)}: gimbal lock. The heading ring and the roll ring (yellow) lie in one plane: ` +
          "turning h or r now turns the object about the same axis.",
      ];
    }
    return [`S${sub(i + 1)}: ${w}`];
  });
  ui.banner.hidden = warnings.length === 0;
  ui.banner.textContent = warnings.join("\n");
  const warn = ui.steps.querySelector<HTMLElement>(".selected .warning");
  const own = kind?.warning?.(step.values) ?? null;
  if (warn) {
    warn.hidden = !own;
    warn.textContent = own ?? "";
  }

  const extracted = ui.steps.querySelector<HTMLElement>(".selected .extracted");
  if (extracted && step) {
    const d = (x: number) => `${fmt((x * 180) / Math.PI, 1)}°`;
    if (step.kind === "Eu") {
      // Back from the matrix; at the lock a3 = 0 and a1 carries the whole turn (docs/euler.md).
      const s = eulerSequence(step.values);
      const a = mat4.getEulerAngles(vec3.create(), tmp, s);
      extracted.textContent = `read back (${s}): a1 ${d(a[0])}, a2 ${d(a[1])}, a3 ${d(a[2])}`;
    } else {
      // Back from the matrix by eq. 31; at the lock h = 0 and r takes r ± h (eq. 30).
      const hpr = mat4.getHeadingPitchRoll(vec3.create(), tmp);
      extracted.textContent = `read back (eq. 31): h ${d(hpr[0])}, p ${d(hpr[1])}, r ${d(hpr[2])}`;
    }
  }

  const q = slerpStep();
  ui.plotBox.hidden = !q;
  if (q) drawSpeedPlot(ui.plot, q.values, q.values[1]);

  if (options.hash !== false) scheduleHash();
  requestFrame(M);
}

let hashTimer = 0;

/** Writes the state into the URL hash, at most every 150 ms (browsers throttle history calls). */
function scheduleHash(): void {
  clearTimeout(hashTimer);
  hashTimer = window.setTimeout(() => {
    const hash = `#${encode(state.steps)}`;
    if (location.hash !== hash) history.replaceState(null, "", hash);
  }, 150);
}

/** The slerp step the plot and the animation follow: the selected one, else the first. */
function slerpStep(): Step | undefined {
  const selected = state.steps[state.selected];
  return selected?.kind === "Q" ? selected : state.steps.find((s) => s.kind === "Q");
}

// ---------------------------------------------------------------- the 3D frame

let pending: Mat4 | null = null;
let frames = 0;

function requestFrame(M: Mat4): void {
  if (!scene) {
    document.body.dataset.frame = String(++frames);
    return;
  }
  if (pending === null) requestAnimationFrame(drawFrame);
  pending = M;
}

function rot(out: Mat4, axis: ReadonlyVec3, degrees: number): Mat4 {
  return mat4.rotate(out, out, glMatrix.toRadian(degrees), axis) ?? out;
}

/** Radii of the gimbal rings: heading (innermost), pitch, roll. */
const [R1, R2, R3] = [1.9 * SIZE, 2.05 * SIZE, 2.2 * SIZE];

/**
 * The three gimbal rings of E(h, p, r) = Rz(r)·Rx(−p)·Ry(−h) (matrix 29), each a unit
 * ring in the xy plane placed in its own plane: roll outermost, heading innermost.
 */
function gimbals(v: readonly number[]): [Mat4, Mat4, Mat4] {
  const roll = rot(mat4.create(), [0, 0, 1], v[2]);
  const pitch = rot(mat4.clone(roll), [1, 0, 0], -v[1]);
  const heading = rot(mat4.clone(pitch), [0, 1, 0], -v[0]);
  mat4.scale(roll, roll, [R3, R3, R3]);
  mat4.scale(pitch, rot(pitch, [0, 1, 0], 90), [R2, R2, R2]);
  mat4.scale(heading, rot(heading, [1, 0, 0], 90), [R1, R1, R1]);
  return [roll, pitch, heading];
}

/** Turns a unit ring in the xy plane into the plane normal to coordinate axis `axis`. */
const RING_PLANE = [(m: Mat4) => rot(m, [0, 1, 0], 90), (m: Mat4) => rot(m, [1, 0, 0], 90), (m: Mat4) => m] as const;

/**
 * The gimbal rings of an "Eu" step, outermost first, each with the angle it turns by: the
 * intrinsic form R_I(α1)·R_J(α2)·R_K(α3) (an extrinsic sequence reversed), each ring normal to
 * its axis in the frame of the rings outside it.
 */
function eulerGimbals(v: readonly number[]): [Mat4, string][] {
  const s = eulerSequence(v);
  const extrinsic = s === s.toLowerCase();
  const letters = [...s.toLowerCase()];
  const names = ["a1", "a2", "a3"];
  const angles = [v[2], v[3], v[4]];
  if (extrinsic) {
    letters.reverse();
    names.reverse();
    angles.reverse();
  }
  const frame = mat4.create();
  return letters.map((letter, i) => {
    const axis = "xyz".indexOf(letter);
    const unit: Vec3 = [0, 0, 0];
    unit[axis] = 1;
    rot(frame, unit, angles[i]);
    const r = [R3, R2, R1][i];
    const ring = mat4.scale(mat4.create(), RING_PLANE[axis](mat4.clone(frame)), [r, r, r]);
    return [ring, names[i]];
  });
}

function buildFrame(M: Mat4): Frame {
  const frame: Frame = { model: M, ghosts: [], rods: [], markers: [], rings: [], planes: [] };
  state.steps.forEach((step, i) => {
    const v = step.values;
    const active = i === state.selected;
    switch (step.kind) {
      case "Ra":
        frame.rods.push({ a: [v[0], v[1], v[2]], b: [v[3], v[4], v[5]], color: active ? YELLOW : ORANGE });
        frame.markers.push({ p: [v[0], v[1], v[2]], color: COLORS.WHITE }, { p: [v[3], v[4], v[5]], color: YELLOW });
        break;
      case "Sf":
        frame.markers.push({ p: [v[3], v[4], v[5]], color: YELLOW });
        break;
      case "Rp": {
        const p: Vec3 = [v[1], v[2], v[3]];
        const b: Vec3 = [v[1], v[2], v[3]];
        b[v[0]] += 1;
        frame.rods.push({ a: p, b, color: active ? YELLOW : ORANGE });
        frame.markers.push({ p, color: YELLOW });
        break;
      }
      case "M": {
        const m = mat4.create();
        if (v[0] === 1) mat4.fromYRotation(m, Math.PI / 2);
        if (v[0] === 2) mat4.fromXRotation(m, Math.PI / 2);
        frame.planes.push({ model: m, color: [0.6, 0.75, 1] });
        break;
      }
      case "Hz":
        frame.planes.push({ model: mat4.fromTranslation(mat4.create(), [0, 0, v[2]]), color: [1, 0.8, 0.5] });
        break;
      case "E": {
        // Gimbals of matrix (29) = Rz(r)·Rx(−p)·Ry(−h): roll outermost, heading innermost.
        const locked = Math.abs(v[1]) >= 89.5;
        const [roll, pitch, heading] = gimbals(v);
        frame.rings.push(
          { model: roll, color: locked ? YELLOW : COLORS.BLUE },
          { model: pitch, color: COLORS.RED },
          { model: heading, color: locked ? YELLOW : COLORS.GREEN },
        );
        break;
      }
      case "Eu": {
        // outer and inner rings yellow when they lie in one plane (within 0.5° of the lock)
        const locked = eulerLockDistance(v) < 0.5;
        const [outer, middle, inner] = eulerGimbals(v);
        frame.rings.push(
          { model: outer[0], color: locked ? YELLOW : COLORS.BLUE },
          { model: middle[0], color: COLORS.RED },
          { model: inner[0], color: locked ? YELLOW : COLORS.GREEN },
        );
        break;
      }
      case "Q": {
        const at = (t: number, mode: number) => {
          const steps = state.steps.map((s, j) => (j === i ? { kind: s.kind, values: [mode, t, ...v.slice(2)] } : s));
          return compose(steps);
        };
        frame.ghosts.push(at(0, 0), at(1, 0));
        // The nose's path: slerp's dots evenly spaced, lerp's bunched at the ends.
        for (let k = 0; k <= 20; k++) {
          const t = k / 20;
          frame.markers.push(
            { p: vec3.transformMat4(vec3.create(), [0, 0, -1.45 * SIZE], at(t, 0)), color: SLERP, size: 0.05 },
            { p: vec3.transformMat4(vec3.create(), [0, 0, -1.75 * SIZE], at(t, 1)), color: LERP, size: 0.05 },
          );
        }
        break;
      }
    }
  });
  return frame;
}

function placeLabels(frame: Frame): void {
  if (!scene) return;
  const labels: [string, ReadonlyVec3, string][] = [
    ["x", [4.8, 0, 0], "axis-x"],
    ["y", [0, 4.3, 0], "axis-y"],
    ["z", [0, 0, 4.8], "axis-z"],
  ];
  const local = (x: number, y: number, z: number): Vec3 => vec3.transformMat4(vec3.create(), [x, y, z], frame.model);
  labels.push(
    ["x′", local(1.55 * SIZE, 0, 0), "obj-x"],
    ["y′", local(0, 1.55 * SIZE, 0), "obj-y"],
    ["z′", local(0, 0, 1.55 * SIZE), "obj-z"],
  );
  for (const step of state.steps) {
    const v = step.values;
    if (step.kind === "Ra") labels.push(["p1", [v[0], v[1], v[2]], "point"], ["p2", [v[3], v[4], v[5]], "point"]);
    if (step.kind === "Sf") labels.push(["f", [v[3], v[4], v[5]], "point"]);
    if (step.kind === "Rp") labels.push(["p", [v[1], v[2], v[3]], "point"]);
    if (step.kind === "Eu") {
      for (const [ring, name] of eulerGimbals(v)) {
        labels.push([name, vec3.transformMat4(vec3.create(), [0.8, 0.6, 0], ring), "ring"]);
      }
    }
    if (step.kind === "E") {
      const [roll, pitch, heading] = gimbals(v);
      const at = (m: Mat4, r: number): Vec3 => vec3.transformMat4(vec3.create(), [r * 0.8, r * 0.6, 0], m);
      labels.push(
        ["roll r", at(roll, 1), "ring"],
        ["pitch p", at(pitch, 1), "ring"],
        ["heading h", at(heading, 1), "ring"],
      );
    }
  }
  ui.labels.replaceChildren();
  for (const [text, p, cls] of labels) {
    const at = scene.project(p);
    if (!at) continue;
    const span = el("span", { className: `tag ${cls}`, textContent: text });
    span.style.transform = `translate(${at.x.toFixed(1)}px, ${at.y.toFixed(1)}px)`;
    ui.labels.append(span);
  }
}

function drawFrame(): void {
  const M = pending;
  pending = null;
  if (!scene || !M) return;
  const frame = buildFrame(M);
  scene.render(frame);
  if (ui.depthBox.open) drawDepthView(ui.depthPlot, ui.depthCaption, scene.camera.distance);
  placeLabels(frame);
  document.body.dataset.frame = String(++frames);
}

// ---------------------------------------------------------------- animation

let last = 0;
let direction = 1;

function togglePlay(): void {
  state.playing = !state.playing;
  ui.play.textContent = state.playing ? "Pause" : "Play t";
  const button = ui.steps.querySelector<HTMLButtonElement>(".play");
  if (button) button.textContent = state.playing ? "Pause" : "Play t";
  if (state.playing) {
    last = performance.now();
    requestAnimationFrame(tick);
  } else {
    update();
  }
}

function tick(now: number): void {
  const step = slerpStep();
  if (!state.playing || !step) {
    state.playing = false;
    ui.play.textContent = "Play t";
    return;
  }
  let t = step.values[1] + (direction * (now - last)) / 3000;
  last = now;
  if (t >= 1) [t, direction] = [1, -1];
  if (t <= 0) [t, direction] = [0, 1];
  step.values[1] = Math.round(t * 1000) / 1000;
  if (state.steps[state.selected] === step) {
    const inputs = paramInputs.get("t");
    if (inputs) for (const input of inputs) input.value = String(step.values[1]);
    refreshLabel();
  }
  update({ hash: false });
  requestAnimationFrame(tick);
}

// ---------------------------------------------------------------- wiring

for (const kind of KINDS)
  ui.addKind.append(el("option", { value: kind.id, textContent: `${kind.title} (${kind.eq})` }));
ui.add.addEventListener("click", () => {
  const kind = KIND_BY_ID.get(ui.addKind.value);
  if (!kind) return;
  state.steps.push({ kind: kind.id, values: defaults(kind) });
  state.selected = state.steps.length - 1;
  renderSteps();
  update();
});
ui.preset.append(el("option", { value: "", textContent: "Examples…" }));
for (const p of PRESETS) ui.preset.append(el("option", { value: p.hash, textContent: p.name }));
ui.preset.addEventListener("change", () => {
  if (!ui.preset.value) return;
  load(ui.preset.value);
  ui.preset.value = "";
});
ui.clear.addEventListener("click", () => {
  state.steps = [];
  state.selected = -1;
  renderSteps();
  update();
});
ui.play.addEventListener("click", togglePlay);

function load(hash: string): void {
  state.steps = decode(hash);
  state.selected = state.steps.length ? 0 : -1;
  renderSteps();
  update();
}

window.addEventListener("hashchange", () => {
  if (location.hash !== `#${encode(state.steps)}`) load(location.hash);
});

async function copy(text: string, button: HTMLButtonElement): Promise<void> {
  const label = button.textContent;
  try {
    await navigator.clipboard.writeText(text);
    button.textContent = "Copied";
  } catch {
    button.textContent = "Select and press Ctrl+C";
    const range = document.createRange();
    range.selectNodeContents(ui.code);
    getSelection()?.removeAllRanges();
    getSelection()?.addRange(range);
  }
  setTimeout(() => {
    button.textContent = label;
  }, 1500);
}
ui.copy.addEventListener("click", () => copy(ui.code.textContent ?? "", ui.copy));
ui.copyLink.addEventListener("click", () => copy(location.href, ui.copyLink));

// Orbit: drag to turn, wheel to zoom, double-click to reset.
let drag: { x: number; y: number } | null = null;
ui.canvas.addEventListener("pointerdown", (e) => {
  drag = { x: e.clientX, y: e.clientY };
  ui.canvas.setPointerCapture(e.pointerId);
});
ui.canvas.addEventListener("pointermove", (e) => {
  if (!drag || !scene) return;
  const c = scene.camera;
  c.azimuth -= (e.clientX - drag.x) * 0.008;
  c.elevation = Math.max(-1.45, Math.min(1.45, c.elevation + (e.clientY - drag.y) * 0.008));
  drag = { x: e.clientX, y: e.clientY };
  requestFrame(compose(state.steps));
});
ui.canvas.addEventListener("pointerup", () => {
  drag = null;
});
ui.canvas.addEventListener(
  "wheel",
  (e) => {
    if (!scene) return;
    e.preventDefault();
    scene.camera.distance = Math.max(4, Math.min(40, scene.camera.distance * Math.exp(e.deltaY * 0.001)));
    requestFrame(compose(state.steps));
  },
  { passive: false },
);
ui.canvas.addEventListener("dblclick", () => {
  if (!scene) return;
  Object.assign(scene.camera, { azimuth: 0.95, elevation: 0.4, distance: 11.5 });
  requestFrame(compose(state.steps));
});
new ResizeObserver(() => update({ hash: false })).observe(ui.stage);
ui.depthBox.addEventListener("toggle", () => requestFrame(compose(state.steps)));
mountPickingStep();
mountBvhStep();

state.selected = state.steps.length ? 0 : -1;
renderSteps();
update();

mountAnimationStep();
