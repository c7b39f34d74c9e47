/**
 * The wasm backend of glmx/batch in one place: the kernel module (compiled from the
 * .wat sources beside this file, embedded by scripts/build-wasm.mjs), its lazy
 * instantiation, the backend choice, the copying memory and its chunking, and the
 * buffers made by {@link allocate}. See src/batch.ts for the design.
 *
 * Relaxed SIMD, for every kernel module: {@link hasRelaxedSimd} detects it once,
 * {@link usesRelaxedSimd} says whether the relaxed builds run now ({@link setRelaxedSimd}
 * turns them off everywhere). A module with its own kernels (such as src/bvh/) makes its two
 * builds from one source with scripts/build-wasm.mjs's `kernelBuilds` and instantiates the
 * relaxed one where {@link usesRelaxedSimd}; glmx/batch's relaxed build holds only the kernels
 * that gain from it and runs beside the SIMD build on the same memory ({@link relaxedKernels}).
 * @module
 */
import { BATCH_RELAXED_WASM_BASE64, BATCH_WASM_BASE64, RELAXED_SIMD_PROBE_BASE64 } from "./wasm.generated.js";

/** A backend choice for {@link setBackend}. */
export type Backend = "auto" | "js" | "wasm";

/** The exports of the kernel module (src/batch/*.wat, one module). */
export interface Kernels {
  // vectors.wat
  pointsAffine(src: number, dst: number, n: number, stride: number): void;
  pointsAffinePacked(p: number, n: number): void;
  pointsProjective(src: number, dst: number, n: number, stride: number): void;
  pointsProjectivePacked(p: number, n: number): void;
  vectors(src: number, dst: number, n: number, stride: number): void;
  vectorsPacked(p: number, n: number): void;
  normals(src: number, dst: number, n: number, stride: number): void;
  vec4s(src: number, dst: number, n: number, stride: number): void;
  // matrices.wat
  multiply(a: number, aStride: number, b: number, bStride: number, out: number, n: number): void;
  compose(q: number, t: number, s: number, sStride: number, out: number, n: number): void;
  world(local: number, parents: number, world: number, first: number, n: number): void;
  worldTRS(q: number, t: number, s: number, local: number, parents: number, world: number, n: number): void;
  // inverse.wat
  invert(a: number, out: number, flags: number, hasFlags: number, n: number): number;
  normalFromMat4(a: number, out: number, flags: number, hasFlags: number, n: number): number;
  normalFromMat4Padded(a: number, out: number, flags: number, hasFlags: number, n: number): number;
  // skinning.wat
  skinPoints(
    src: number,
    joints: number,
    jointBytes: number,
    weights: number,
    influences: number,
    mats: number,
    jointCount: number,
    out: number,
    n: number,
  ): void;
  skinNormals(
    src: number,
    joints: number,
    jointBytes: number,
    weights: number,
    influences: number,
    mats: number,
    jointCount: number,
    out: number,
    n: number,
  ): void;
  // animation.wat
  sampleClip(
    header: number,
    channels: number,
    times: number,
    values: number,
    arcs: number,
    instanceTimes: number,
    instances: number,
    nodes: number,
    cursors: number,
    hinted: number,
    rotations: number,
    rotationFloats: number,
    translations: number,
    translationFloats: number,
    scales: number,
    scaleFloats: number,
  ): void;
  blendPoses(
    rotations: number,
    translations: number,
    scales: number,
    weights: number,
    poses: number,
    n: number,
    norm: number,
    outRotations: number,
    outTranslations: number,
    outScales: number,
  ): void;
}

/** Float index in wasm memory where the data regions start (byte 64; bytes 0..63 hold the matrix). */
export const BASE = 16;
/**
 * Floats per data region (128 KiB): a call runs in chunks of at most this many floats,
 * so that the copy in, the kernel and the copy out stay in the core's L2 cache.
 */
export const CHUNK = 1 << 15;
/** Pages (64 KiB) of the memory for copying through: the matrix and two data regions. */
const PAGES = Math.ceil(((BASE + 2 * CHUNK) * 4) / 65536);

let requested: Backend = "auto";
let simd: boolean | undefined;
let bytes: Uint8Array<ArrayBuffer> | null = null;
let wasmModule: WebAssembly.Module | null = null;
let kernels: Kernels | null = null;
/** The float32 view of the copying memory (created at its final size: it never grows). */
let heap: Float32Array | null = null;

/** The kernel instance and matrix slot of a buffer made by {@link allocate}. */
export interface Owner {
  k: Kernels;
  h: Float32Array;
}
/** Buffers made by {@link allocate} and {@link allocateGroup}, by the array returned. */
let owners: WeakMap<Float32Array, Owner> | null = null;
/** The same owners by the memory's ArrayBuffer (for views of any type and subarrays). */
let memories: WeakMap<ArrayBufferLike, Owner> | null = null;

/** An instance of the kernel on a new memory of `pages` pages; returns its exports and the memory. */
function instantiate(pages: number): [Kernels, ArrayBuffer] {
  const memory = new WebAssembly.Memory({ initial: pages });
  const inst = new WebAssembly.Instance(wasmModule!, { env: { memory } });
  const k = inst.exports as unknown as Kernels;
  memoryObjects.set(k, memory);
  return [k, memory.buffer];
}

/** The bytes of a base64-encoded module. */
function decode(base64: string): Uint8Array<ArrayBuffer> {
  const s = atob(base64);
  const b = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) b[i] = s.charCodeAt(i);
  return b;
}

function wasmBytes(): Uint8Array<ArrayBuffer> {
  if (bytes === null) bytes = decode(BATCH_WASM_BASE64);
  return bytes;
}

/**
 * Whether this runtime runs the WebAssembly SIMD kernel: `WebAssembly.validate` accepts
 * it and it compiles (a Content Security Policy without `'wasm-unsafe-eval'` forbids
 * that). Checked once, on first call, which also compiles and instantiates the kernel.
 * @returns true where the wasm backend is available
 */
export function hasWasmSimd(): boolean {
  if (simd === undefined) {
    try {
      simd = typeof WebAssembly === "object" && WebAssembly.validate(wasmBytes());
      if (simd) {
        wasmModule = new WebAssembly.Module(wasmBytes());
        const [k, buffer] = instantiate(PAGES);
        kernels = k;
        heap = new Float32Array(buffer);
      }
    } catch {
      simd = false;
    }
  }
  return simd;
}

/**
 * Chooses the backend for all later calls: `"wasm"`, `"js"`, or `"auto"` (the default:
 * wasm where WebAssembly SIMD is available, else js). The js backend is bit-identical
 * to gl-matrix; the wasm one is faster and within {@link WASM_MAX_ULPS}.
 * @param backend the backend to use
 * @throws Error if `"wasm"` is asked for where WebAssembly SIMD is not available
 */
export function setBackend(backend: Backend): void {
  if (backend === "wasm" && !hasWasmSimd()) {
    throw new Error("glmx/batch: WebAssembly SIMD is not available in this runtime");
  }
  requested = backend;
}

/**
 * The backend that calls use now (`"auto"` resolved).
 * @returns `"wasm"` or `"js"`
 */
export function getBackend(): "js" | "wasm" {
  if (requested === "auto") return hasWasmSimd() ? "wasm" : "js";
  return requested;
}

// --- relaxed SIMD: detected once; kernel modules with a relaxed build choose it by this ---

let relaxedValid: boolean | undefined;
let relaxedEnabled = true;

/**
 * Whether this runtime runs WebAssembly relaxed SIMD (`f32x4.relaxed_madd`, a multiply-add
 * that the engine may fuse): `WebAssembly.validate` of a 37-byte module that uses it, checked
 * once. True in Node 22, 24 and 26 and in the project's Chromium 143 (tested); false in Node 20 and where
 * WebAssembly is missing. For kernel modules other than glmx/batch's (scripts/build-wasm.mjs's
 * `kernelBuilds` makes a module's two builds); glmx/batch's own kernels choose by
 * {@link usesRelaxedSimd}.
 * @returns true where relaxed SIMD validates
 */
export function hasRelaxedSimd(): boolean {
  if (relaxedValid === undefined) {
    try {
      relaxedValid = typeof WebAssembly === "object" && WebAssembly.validate(decode(RELAXED_SIMD_PROBE_BASE64));
    } catch {
      relaxedValid = false;
    }
  }
  return relaxedValid;
}

/**
 * Turns the kernels' relaxed-SIMD builds off (`false`: every kernel runs its SIMD build, whose
 * results do not depend on the machine) or back on (`true`, the default, where
 * {@link hasRelaxedSimd}). A relaxed multiply-add is fused on some machines and not on others,
 * so its last bits may differ between machines; every kernel's stated bound holds either way.
 * Takes effect from the next call.
 * @param enabled whether kernels with a relaxed build may use it
 */
export function setRelaxedSimd(enabled: boolean): void {
  relaxedEnabled = enabled;
}

/**
 * Whether kernels that have a relaxed-SIMD build run it now: {@link hasRelaxedSimd} and not
 * turned off by {@link setRelaxedSimd}. A kernel module picks its build by this on each call
 * (or on instantiation), so that one switch governs every module.
 * @returns true where the relaxed builds run
 */
export function usesRelaxedSimd(): boolean {
  return relaxedEnabled && hasRelaxedSimd();
}

/** The WebAssembly.Memory of each kernel instance (to instantiate the relaxed build beside it). */
const memoryObjects = new WeakMap<Kernels, WebAssembly.Memory>();
/** The kernel instances with the relaxed build's exports in place of the SIMD ones, by SIMD instance. */
const relaxedInstances = new WeakMap<Kernels, Kernels>();
let relaxedModule: WebAssembly.Module | null = null;

/**
 * The kernels of instance `k` with its relaxed build's exports (src/batch/*.wat that use relaxed
 * SIMD) in their place, on the same memory, where {@link usesRelaxedSimd}; else `k` itself.
 * Instantiated on first use per memory.
 */
export function relaxedKernels(k: Kernels): Kernels {
  if (!usesRelaxedSimd()) return k;
  let r = relaxedInstances.get(k);
  if (r === undefined) {
    if (relaxedModule === null) relaxedModule = new WebAssembly.Module(decode(BATCH_RELAXED_WASM_BASE64));
    const inst = new WebAssembly.Instance(relaxedModule, { env: { memory: memoryObjects.get(k)! } });
    r = { ...k, ...(inst.exports as unknown as Partial<Kernels>) };
    relaxedInstances.set(k, r);
  }
  return r;
}

/**
 * The backend asked for by {@link setBackend}, `"auto"` unresolved: for kernel modules that
 * detect WebAssembly SIMD on their own bytes (glmx/bvh), so that one switch governs them all.
 * @returns the choice last given to `setBackend` (default `"auto"`)
 */
export function requestedBackend(): Backend {
  return requested;
}

/**
 * Below this many vectors, `"auto"` takes the js backend: a wasm call costs ~0.2 µs
 * (copies, matrix, call), more than js needs for a few dozen points (measured crossover,
 * points in place: ~60 for an affine matrix, ~32 for a projective one).
 */
const AUTO_MIN = 32;

/** Whether a call on `n` items takes the wasm backend. */
export function useWasm(n: number): boolean {
  return requested === "wasm" || (requested === "auto" && n >= AUTO_MIN && hasWasmSimd());
}

/** Whether a call on `n` items takes the wasm backend, where `"auto"` takes it from `min` items on (a kernel's own crossover). */
export function useWasmFrom(n: number, min: number): boolean {
  return requested === "wasm" || (requested === "auto" && n >= min && hasWasmSimd());
}

/** The kernels on the copying memory (after {@link hasWasmSimd} returned true). */
export function copyingKernels(): Kernels {
  return kernels!;
}

/** The float32 view of the copying memory (after {@link hasWasmSimd} returned true). */
export function copyingHeap(): Float32Array {
  return heap!;
}

/** The kernel instance of a buffer made by {@link allocate}, if `a` is one. */
export function ownerOf(a: Float32Array): Owner | undefined {
  return owners === null ? undefined : owners.get(a);
}

/** The element types a kernel reads arrays in wasm memory as. */
export type ElementType =
  | Float32ArrayConstructor
  | Int32ArrayConstructor
  | Uint32ArrayConstructor
  | Uint16ArrayConstructor
  | Uint8ArrayConstructor;

/**
 * The kernel instance whose memory holds `a` (any view of a buffer made by {@link allocate} or
 * {@link allocateGroup}) where `a` is a `type` (the element type the kernel reads it as), else
 * undefined: a view of another type (a Float64Array over the group's floats, a Float32Array
 * as parents) takes the copying path, which converts it.
 */
export function memoryOf(a: unknown, type: ElementType): Owner | undefined {
  return memories !== null && a instanceof type ? memories.get(a.buffer) : undefined;
}

let scratch: [Kernels, ArrayBuffer] | null = null;

/**
 * A kernel instance on a memory of at least `bytes` bytes, for the calls that cannot run
 * in chunks (scene graphs: a node reads its parent's result): kept for later calls, and
 * replaced by a new one (not grown, which would detach it) when a call needs more.
 */
export function scratchMemory(bytes: number): [Kernels, ArrayBuffer] {
  if (scratch === null || scratch[1].byteLength < bytes) scratch = instantiate(Math.max(1, Math.ceil(bytes / 65536)));
  return scratch;
}

/**
 * Bytes left free after each array in wasm memory, for kernels that read a little past their
 * input's end (culling's last group of four: up to three boxes, 72 bytes).
 */
const SLACK = 128;

/**
 * In each memory of {@link allocate} and {@link allocateGroup}, bytes 0..63 hold a call's matrix
 * (`Owner.h`) and bytes from PARAMETERS to ARRAYS_AT other per-call parameters (culling's
 * planes); the arrays start at ARRAYS_AT.
 */
export const PARAMETERS = 64;
const ARRAYS_AT = 256;

function register(view: Float32Array, o: Owner): void {
  if (owners === null) owners = new WeakMap();
  owners.set(view, o);
}

function newOwner(bytes: number): [Owner, ArrayBuffer] {
  const [k, buffer] = instantiate(Math.max(1, Math.ceil(bytes / 65536)));
  const o: Owner = { k, h: new Float32Array(buffer, 0, 16) };
  if (memories === null) memories = new WeakMap();
  memories.set(buffer, o);
  return [o, buffer];
}

// --- callers' arrays: typed arrays, plain Arrays and other indexed collections of numbers ---

/**
 * An array a batch function writes: a Float32Array as declared, or any other typed array,
 * plain Array or indexed collection of numbers (written element by element, never grown).
 */
export interface Writable {
  [index: number]: number;
  readonly length: number;
}

/** Elements `begin … begin + length − 1` of a caller's array that is not a typed array. */
interface Window {
  readonly source: ArrayLike<number>;
  readonly begin: number;
  readonly length: number;
}

/** A part of a caller's array to copy in: a subarray view of a typed array, or a {@link Window}. */
export type Span = Readonly<Float32Array> | Window;

/** A typed array of the kernels' memory, that {@link put} copies into. */
export interface Destination extends Writable {
  set(array: ArrayLike<number>, offset?: number): void;
}

/** `a[begin … end)`: a subarray view of a typed array (no copy), a window on anything else. */
export function span(a: ArrayLike<number>, begin: number, end: number): Span {
  if (ArrayBuffer.isView(a)) return (a as Float32Array).subarray(begin, end);
  return { source: a, begin, length: Math.max(0, Math.min(end, a.length) - begin) };
}

/**
 * Copies a {@link span} into `dst` from index `at`: by `set` from a typed array; by a loop from
 * a window (a plain Array), which V8 runs ~10× faster than `set` from a plain Array (measured
 * 0.3–1.3 ms against 2.5–7 ms for 300k numbers, Node 24). Values convert as `set` converts them
 * (a hole gives NaN, or 0 in an integer array).
 */
export function put(dst: Destination, s: Span, at: number): void {
  if (ArrayBuffer.isView(s)) {
    dst.set(s as Float32Array, at);
    return;
  }
  const { source, begin, length } = s as Window;
  for (let i = 0; i < length; i++) dst[at + i] = source[begin + i] as number;
}

/**
 * Copies `src` into `dst` from index `at`: by `dst.set` where `dst` is a typed array, element
 * by element where it is not (a plain Array or another indexed collection of numbers).
 */
export function store(dst: Writable, src: ArrayLike<number>, at: number): void {
  if (ArrayBuffer.isView(dst)) (dst as Float32Array).set(src, at);
  else for (let i = 0; i < src.length; i++) dst[at + i] = src[i] as number;
}

/**
 * Copies `n` items of `width` elements, `stride` apart, from `src` (from 0) into `dst` (from
 * `at`), skipping item i where `skip[i]` is 1 (a singular matrix, left as it was). A
 * Float32Array `dst` gets the whole block by `set` where nothing is skipped (its elements
 * between the items were copied in from it, so they come back unchanged); any other array gets
 * only the items' own elements, which a float32 round trip would otherwise round (or turn from
 * holes into NaN).
 */
export function storeItems(
  dst: Writable,
  src: ArrayLike<number>,
  at: number,
  n: number,
  width: number,
  stride: number,
  skip?: Uint8Array,
): void {
  if (skip === undefined && (stride === width || dst instanceof Float32Array)) {
    store(dst, src, at);
    return;
  }
  for (let i = 0; i < n; i++) {
    if (skip !== undefined && skip[i] === 1) continue;
    const s = i * stride;
    for (let k = 0; k < width; k++) dst[at + s + k] = src[s + k] as number;
  }
}

/**
 * Whether every one of `arrays` is a Float32Array: where a wasm path would pass elements it
 * does not compute through float32 memory, only those come back unchanged (others take js).
 */
export function float32Arrays(a: ArrayLike<number>, b: ArrayLike<number>, c: ArrayLike<number>): boolean {
  return a instanceof Float32Array && b instanceof Float32Array && c instanceof Float32Array;
}

interface Chunks {
  length: number;
  offset: number;
  stride: number;
  count: number;
  per: number;
  width: number;
  views: Span[];
}
let chunkCache: WeakMap<ArrayBufferView, Chunks> | null = null;

/**
 * Subarray views of `a` covering chunks of `per` vectors (the last one shorter), made
 * once per array and layout: repeated calls on the same array allocate nothing. An array
 * that is not a typed array (a plain Array) gets windows on it instead ({@link span}), for {@link put}.
 */
export function chunkViews(
  a: ArrayLike<number>,
  width: number,
  stride: number,
  offset: number,
  count: number,
  per: number,
): Span[] {
  const typed = ArrayBuffer.isView(a);
  if (typed) {
    if (chunkCache === null) chunkCache = new WeakMap();
    const c = chunkCache.get(a);
    if (
      c !== undefined &&
      c.length === a.length &&
      c.offset === offset &&
      c.stride === stride &&
      c.count === count &&
      c.per === per &&
      c.width === width
    ) {
      return c.views;
    }
  }
  const views: Span[] = [];
  for (let done = 0; done < count; done += per) {
    const n = Math.min(count - done, per);
    const begin = offset + done * stride;
    const end = begin + (n - 1) * stride + width;
    views.push(typed && begin === 0 && end === a.length ? (a as Float32Array) : span(a, begin, end));
  }
  if (typed) chunkCache!.set(a, { length: a.length, offset, stride, count, per, width, views });
  return views;
}

/** A cached subarray view of the copying memory. */
interface Slot {
  b: number;
  e: number;
  v: Float32Array | null;
}
/** Views of the copying memory to copy results out of: region A or B, a full chunk or the last one. */
const slots: Slot[] = [];

/** A subarray view `[b, e)` of the copying memory `h`, kept in slot `i` while its bounds stay the same. */
export function memView(h: Float32Array, i: number, b: number, e: number): Float32Array {
  while (slots.length <= i) slots.push({ b: 0, e: 0, v: null });
  const s = slots[i]!;
  if (s.v === null || s.b !== b || s.e !== e) {
    s.b = b;
    s.e = e;
    s.v = h.subarray(b, e);
  }
  return s.v;
}

// --- buffers in wasm memory: transforms on them need no copies ---

/**
 * Allocates a zeroed Float32Array of `length` floats in a WebAssembly memory of its own,
 * so that transforms on it in place (`out` and the input both this very array, not a
 * subarray; strides and offsets as usual) copy nothing: 1.3–1.8× faster than copying
 * in bench/ for 100k points and more. The memory is made at its final size and never
 * grows, so the array is never detached; it is freed with the array (by the garbage
 * collector). Where WebAssembly SIMD is missing it is an ordinary Float32Array.
 * @param length number of floats (negative or NaN: 0)
 * @returns the array
 * @throws RangeError if the memory cannot be had (more than 4 GiB)
 */
export function allocate(length: number): Float32Array {
  const n = length > 0 ? Math.floor(length) : 0;
  if (!hasWasmSimd()) return new Float32Array(n);
  const [o, buffer] = newOwner(ARRAYS_AT + n * 4 + SLACK);
  const view = new Float32Array(buffer, ARRAYS_AT, n);
  register(view, o);
  return view;
}

/** The element types {@link allocateGroup} makes besides Float32Array. */
export type GroupArrayType = "int32" | "uint32" | "uint16" | "uint8";

/** A layout for {@link allocateGroup}: per name, a Float32Array length, or an element type and length. */
export type GroupLayout = Record<string, number | readonly [GroupArrayType, number]>;

/** The arrays {@link allocateGroup} returns for a layout. */
export type GroupArrays<L extends GroupLayout> = {
  [K in keyof L]: L[K] extends readonly ["int32", number]
    ? Int32Array<ArrayBuffer>
    : L[K] extends readonly ["uint32", number]
      ? Uint32Array<ArrayBuffer>
      : L[K] extends readonly ["uint16", number]
        ? Uint16Array<ArrayBuffer>
        : L[K] extends readonly ["uint8", number]
          ? Uint8Array<ArrayBuffer>
          : Float32Array<ArrayBuffer>;
};

const ELEMENT = { int32: Int32Array, uint32: Uint32Array, uint16: Uint16Array, uint8: Uint8Array } as const;

/**
 * Allocates several zeroed arrays in one WebAssembly memory of their own, so that the
 * matrix functions (whose inputs and output are several arrays) run the kernel on them
 * directly, with no copies, when every array of a call is in that memory (views of
 * them, such as subarrays, count too, where they have the element type the function reads;
 * a view of another type takes the copying path). Each entry is a Float32Array length, or
 * `["int32" | "uint32" | "uint16" | "uint8", length]` (scene-graph parents, mesh indices,
 * skinning joints, culling flags).
 * Like {@link allocate}: the memory never grows, is freed with the arrays, and where
 * WebAssembly SIMD is missing the arrays are ordinary typed arrays.
 * @param layout the arrays by name, e.g. `{ world: 16 * n, parents: ["int32", n] }`
 * @returns the arrays by the same names
 * @throws RangeError if the memory cannot be had (more than 4 GiB)
 */
export function allocateGroup<const L extends GroupLayout>(layout: L): GroupArrays<L> {
  const entries = Object.entries(layout).map(([name, spec]): [string, GroupArrayType | null, number] => {
    const [type, length] = typeof spec === "number" ? [null, spec] : spec;
    return [name, type, length > 0 ? Math.floor(length) : 0];
  });
  const make = (type: GroupArrayType | null, buffer: ArrayBuffer, at: number, n: number) =>
    type === null ? new Float32Array(buffer, at, n) : new ELEMENT[type](buffer, at, n);
  const result: Record<string, ArrayBufferView> = {};
  if (!hasWasmSimd()) {
    for (const [name, type, n] of entries)
      result[name] = make(type, new ArrayBuffer(n * (type === null ? 4 : ELEMENT[type].BYTES_PER_ELEMENT)), 0, n);
    return result as GroupArrays<L>;
  }
  // each array starts 16-byte aligned, SLACK bytes after the last one
  let end = ARRAYS_AT;
  const at: number[] = [];
  for (const [, type, n] of entries) {
    at.push(end);
    end += Math.ceil((n * (type === null ? 4 : ELEMENT[type].BYTES_PER_ELEMENT)) / 16) * 16 + SLACK;
  }
  const [o, buffer] = newOwner(end);
  entries.forEach(([name, type, n], i) => {
    const view = make(type, buffer, at[i]!, n);
    if (view instanceof Float32Array) register(view, o);
    result[name] = view;
  });
  return result as GroupArrays<L>;
}
