/**
 * The checks of glmx's development build (docs/debugging.md). Only the generated
 * development modules (dist/…/development/, written by scripts/build-development.mjs
 * from the declarations in src/) import this file; the production modules never do.
 *
 * {@link checkedFunctions} wraps each production function of a namespace in a function
 * that checks the arguments against the signature table (of an array of any length, the
 * elements the call reads, where its {@link ReadExtents} say), calls the production function
 * (so results are the production bits) and looks at the result for NaN and ±Infinity;
 * {@link checkedClasses} does the same for the classes' constructors, static and instance
 * methods and setters, from the same table.
 *
 * The rule (docs/debugging.md): a call throws only where production gives a meaningless
 * result — an input array too short or not an array, a non-numeric value where a number is
 * read, a typed-array out too short to hold the result, a required argument missing. It
 * warns, once per call site, where production computes but the call is probably a mistake
 * (a numeric string where a number is read). Everything else passes silently: a plain Array
 * out of any length, longer inputs, extra arguments, and null, undefined or 0 where
 * gl-matrix treats a parameter as optional or falsy.
 * @internal
 * @module development/check
 */

/**
 * What one parameter takes, as the generator writes it:
 * - `"number"`, `"number|null"` (null allowed), `"number|falsy"` (null, undefined, false
 *   and 0 allowed: gl-matrix reads the parameter as `if (!stride)`), `"string"` (any
 *   string, or `"string:a|b|c"` for those values), `"function"`, `"any"`;
 * - an array kind (`"vec3"`, `"mat4"`, …) for an array the function reads, `"out:vec3"`,
 *   … for one it writes; `"strided:3"` for forEach's array of vectors of 3 (the elements
 *   its stride, offset and count select are read and written); `"numbers"` / `"in:numbers"`
 *   for an array of numbers of any length written and read / only read; `"f32"` /
 *   `"out:f32"` for a buffer declared Float32Array (batch), of any length: production reads
 *   any array of numbers there, so any array passes (its elements checked if plain: those the
 *   call reads, where its {@link ReadExtents} say, else all);
 * - `"typed:Uint8Array|Uint16Array"` for an integer array declared as one of those typed arrays
 *   (batch): any array of numbers passes, of any length, as production reads any there (the wasm
 *   backend copies it into its integer type); the indices a call reads are checked by its
 *   domain check (src/development/domain/batch-indices.ts), which knows how many it reads;
 * - `"object:p,q"` for an object whose properties p, q are numbers, `"object"` for any
 *   object; `"boolean"`; `"rest:number"` for a rest parameter of numbers.
 */
export type ParamKind = string;

/** One parameter: its name, what it takes, and whether it may be left out. */
export type Param = readonly [name: string, kind: ParamKind, optional?: 1];

/** A function's entry in the table: its parameters, and 1 if it may return `null`. */
export type Entry = readonly [params: readonly Param[], nullable?: 1];

/**
 * A class's entry in the table (gl-matrix 4's classes): its name, the array kind it holds (`"mat4"`),
 * and the entries of its static methods, instance methods and setters, by name.
 */
export interface ClassEntry {
  /** The class's name as declared (a bundler may rename the class itself). */
  name: string;
  kind: string;
  statics: Record<string, Entry>;
  methods: Record<string, Entry>;
  setters: Record<string, Entry>;
}

/**
 * Domain checks (src/development/domain/*.ts, docs/debugging.md), by public name
 * (`"vec3.projectNO"`): each gets the call's arguments and returns a message (thrown), or
 * undefined; `warn` reports a call that production computes but that is probably a mistake
 * (once per call site, as `suspicious` says).
 */
export type DomainChecks = Readonly<Record<string, DomainCheck>>;
/** One domain check (see {@link DomainChecks}). */
export type DomainCheck = (args: readonly unknown[], warn: (problem: string) => void) => string | undefined;

/**
 * What calls read of their array arguments, by public name (`"batch.transformPoints"`,
 * src/development/domain/batch-reads.ts): for a call's arguments, per argument position, the
 * elements it reads (an input) or writes (an out) as runs `[start, stride, width, items, …]` (item
 * i of a run at `start + i·stride`, `width` elements from there); undefined where not described.
 * The generic checks look at those elements only: a plain Array may hold anything past them.
 */
export type ReadExtents = Readonly<Record<string, ReadExtent>>;
/** One function's entry in {@link ReadExtents}. */
export type ReadExtent = (args: readonly unknown[]) => ReadonlyArray<readonly number[] | undefined>;

/**
 * What a function reads and writes of one array argument where that differs from its declaration
 * (src/development/reads.generated.json, found by scripts/gen-reads.mjs on the production build):
 * `reads`, the elements read before the call writes them, as ranges (`"0-2,4-6,8-10"`; `""`: none,
 * an out of kind `"numbers"` that is only written); `writes`, the elements an out writes;
 * `varies`, what is read depends on the values or the lengths (`reads` is then the union over
 * every call probed).
 */
export interface ParamReads {
  readonly reads?: string;
  readonly writes?: string;
  readonly varies?: boolean;
}
/** A function's {@link ParamReads}, by parameter name. */
export type FunctionReads = Readonly<Record<string, ParamReads>>;
/** A class's {@link FunctionReads}: of its static and instance methods, by name. */
export interface ClassReads {
  readonly statics?: Readonly<Record<string, FunctionReads>>;
  readonly methods?: Readonly<Record<string, FunctionReads>>;
}

/** What a src/development/domain/*.ts file exports: domain checks, read extents, or both. */
export interface DomainModule {
  domainChecks?: DomainChecks;
  readExtents?: ReadExtents;
}

/** How the development build reports what it finds, through the global `glmxDevelopment`. */
export interface DevelopmentOptions {
  /** A NaN or ±Infinity result: `"warn"` (the default): console.warn, once per call site; `"throw"`: an Error; `"silent"`: nothing. */
  nonFinite?: "warn" | "throw" | "silent";
  /**
   * A call production computes but that is probably a mistake (a numeric string, null or a
   * boolean where a number is read; constructor arguments a class ignores): `"warn"` (the
   * default), once per call site; `"throw"`: an Error; `"silent"`.
   */
  suspicious?: "warn" | "throw" | "silent";
  /** Report the documented `null` returns (a singular matrix in `invert`, …), as nonFinite says; default false. */
  reportNull?: boolean;
}

/** The elements each array kind needs. */
const LENGTHS: Record<string, number> = {
  vec2: 2,
  vec3: 3,
  vec4: 4,
  quat: 4,
  quat2: 8,
  mat2: 4,
  mat2d: 6,
  mat3: 9,
  mat4: 16,
};

/** What an array of a given length probably is, for the hint in a length message. */
const LIKELY: Record<number, string> = {
  2: "a vec2",
  3: "a vec3",
  4: "a vec4, quat or mat2",
  6: "a mat2d",
  8: "a quat2",
  9: "a mat3",
  16: "a mat4",
};

// biome-ignore lint/suspicious/noExplicitAny: wraps functions of every signature
type AnyFunction = (...args: any[]) => unknown;

/**
 * One checked function per production function, so that aliases and functions shared by
 * namespaces stay one object (mat4.mul === mat4.multiply, quat.add === vec4.add), with the
 * owners it is registered under (each namespace object, or class, and its title there).
 */
const checkedOf = new Map<AnyFunction, { checked: AnyFunction; owners: Owner[] }>();
/** Call sites (and what was reported there) that have already had their warning. */
const warned = new Set<string>();
/** Domain checks by public name (`"vec3.projectNO"`), from src/development/domain/*.ts. */
const domainChecks = new Map<string, DomainCheck[]>();
/** Read extents by public name, from src/development/domain/*.ts. */
const readExtents = new Map<string, ReadExtent>();

/** Where a checked function is exported: the namespace object (or class) and the title to report there. */
interface Owner {
  /** The module namespace object or class, as `this` of a call `vec4.fromValues(…)`; undefined if unknown. */
  self: unknown;
  /** `vec4.fromValues(x, y, z, w)` */
  title: string;
  /** The public names to look domain checks up by (`vec4.fromValues`, and aliases). */
  keys: string[];
  /** Messages name class kinds (`a Mat4 needs 16`), as in a class's static method. */
  classes: boolean;
}

/** The user's options, read when there is something to report (never on the fast path). */
function options(): DevelopmentOptions {
  const o = (globalThis as { glmxDevelopment?: DevelopmentOptions }).glmxDevelopment;
  return typeof o === "object" && o !== null ? o : {};
}

/** `x` is NaN or ±Infinity (x − x is NaN exactly then). */
const nonFinite = (x: number): boolean => x - x !== 0;

/**
 * An array, a typed array, or any other indexed collection (an object with a numeric
 * `length`, which the types and gl-matrix accept too). Float32Array and Float64Array first:
 * V8 inlines those tests, not isView.
 */
function isArrayLike(x: unknown): x is ArrayLike<unknown> {
  return (
    x instanceof Float32Array ||
    x instanceof Float64Array ||
    Array.isArray(x) ||
    (ArrayBuffer.isView(x) && !(x instanceof DataView)) ||
    (typeof x === "object" && x !== null && typeof (x as { length?: unknown }).length === "number")
  );
}

/** What a value reads as where a number is read: 0 a number; 1 production converts it (a numeric string, null, a boolean); 2 it gives NaN. */
function numberish(x: unknown): 0 | 1 | 2 {
  if (typeof x === "number") return 0;
  if (x === undefined || typeof x === "symbol") return 2;
  try {
    return Number.isNaN(Number(x)) ? 2 : 1;
  } catch {
    return 2; // an object whose valueOf throws
  }
}

function describeValue(x: unknown): string {
  if (x === null) return "null";
  if (x === undefined) return "undefined";
  if (typeof x === "string") return `the string ${JSON.stringify(x.length > 20 ? `${x.slice(0, 20)}…` : x)}`;
  if (typeof x === "number") return String(x);
  if (Array.isArray(x)) return `an array of ${x.length}`;
  if (isArrayLike(x)) return `a ${x.constructor.name} of ${x.length}`;
  if (typeof x === "function") return "a function";
  if (typeof x === "boolean") return String(x);
  if (x instanceof ArrayBuffer) return `an ArrayBuffer of ${x.byteLength} bytes`;
  return `a ${typeof x}`;
}

// --- call sites ---

/** The file of this module as stack traces name it (a bundler may have renamed it). */
let ownFile: string | undefined;
const FRAME = /(?:^|[\s(@])([^\s(@]+):(\d+):(\d+)\)?\s*$/;

function frameLocation(line: string): { file: string; line: number; column: number } | undefined {
  const m = FRAME.exec(line);
  return m ? { file: m[1] as string, line: Number(m[2]), column: Number(m[3]) } : undefined;
}

/** The folder of glmx's dist/ as this module's file names it, or undefined where a bundler put this module into a bundle. */
let distFolder: string | undefined;

/**
 * A frame of glmx itself: this file, the dist/ folder around it, or an installed glmx.
 * `below`: the stack starts below the checked function (V8), so this file's frames there
 * are the caller's where a bundle holds this module and the caller's code in one file.
 */
function insideGlmx(file: string, below: boolean): boolean {
  if (ownFile === undefined) {
    const first = (new Error().stack ?? "").split("\n").find((l) => frameLocation(l) !== undefined);
    ownFile = first ? frameLocation(first)?.file : "";
    distFolder = /^(.*[\\/])development[\\/]check\.js(\?.*)?$/.exec(ownFile ?? "")?.[1];
  }
  if (file === ownFile) return !below || distFolder !== undefined;
  if (distFolder !== undefined && file.startsWith(distFolder)) return true;
  return /[\\/]node_modules[\\/]glmx[\\/]|[\\/]glmx[\\/]dist[\\/]/.test(file);
}

/** A file name as the user wrote it: without origin, query, or the working directory. */
function shorten(file: string): string {
  let f = file.replace(/[?#].*$/, "");
  f = f.replace(/^webpack-internal:\/\/\/(\.\/)?/, "").replace(/^webpack:\/\/[^/]*\/(\.\/)?/, "");
  f = f.replace(/^[a-z][\w+.-]*:\/\/[^/]*\//i, (prefix) => (prefix.startsWith("file:") ? "/" : ""));
  const node = (globalThis as { process?: { cwd?: () => string } }).process;
  const cwd = typeof node?.cwd === "function" ? `${node.cwd()}/` : "";
  if (cwd && f.startsWith(cwd)) f = f.slice(cwd.length);
  return f;
}

// --- source maps: a browser's stack names the line of the code it runs: a dev server such
// as Vite's serves TypeScript compiled, its lines moved (types and blank lines gone), and a
// bundle (webpack's "source-map" devtools) holds many modules in one file ---

/** One source map: by generated line, [generated column, source index, original line] segments; its sources, resolved. */
interface SourceMap {
  lines: Array<Array<[number, number, number]>>;
  sources: string[];
}
/** Each served file's source map, or null where it has none (fetched once per file). */
const mapOf = new Map<string, SourceMap | null>();
const BASE64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/** The source map's `mappings` (base64 VLQ), as [generated column, source, original line] per generated line. */
function decodeMappings(mappings: string): Array<Array<[number, number, number]>> {
  const lines: Array<Array<[number, number, number]>> = [];
  const fields = [0, 0, 0, 0, 0]; // column, source, original line, original column, name
  for (const lineText of mappings.split(";")) {
    const segments: Array<[number, number, number]> = [];
    fields[0] = 0; // the generated column restarts on each line; the other fields run on
    for (const segment of lineText.split(",")) {
      if (segment === "") continue;
      let field = 0;
      let value = 0;
      let shift = 0;
      for (const char of segment) {
        const digit = BASE64.indexOf(char);
        value += (digit & 31) << shift;
        if (digit & 32) {
          shift += 5;
          continue;
        }
        fields[field] = (fields[field] as number) + (value & 1 ? -(value >>> 1) : value >>> 1);
        field++;
        value = 0;
        shift = 0;
      }
      if (field >= 4) segments.push([fields[0] as number, fields[1] as number, fields[2] as number]);
    }
    lines.push(segments);
  }
  return lines;
}

/** A synchronous GET (the report is synchronous); undefined where it fails. */
function fetchText(url: string): string | undefined {
  const request = new XMLHttpRequest();
  request.open("GET", url, false);
  request.send();
  return request.status >= 200 && request.status < 300 ? request.responseText : undefined;
}

/** The source map of a served file: inline (a data: URL, as Vite serves modules) or beside it (`main.js.map`). */
function loadMap(file: string): SourceMap | null {
  const text = fetchText(file);
  const url = text && /\/\/[#@] sourceMappingURL=(\S+)\s*$/.exec(text)?.[1];
  if (!url) return null;
  const inline = /^data:application\/json;(?:charset=utf-8;)?base64,([A-Za-z0-9+/=]+)$/.exec(url);
  const mapUrl = inline ? file : new URL(url, file).href;
  const json = inline ? atob(inline[1] as string) : fetchText(mapUrl);
  if (json === undefined) return null;
  const map = JSON.parse(json) as { mappings: string; sources?: string[]; sourceRoot?: string };
  const sources = (map.sources ?? []).map((s) => {
    if (/^[a-z][\w+.-]*:/i.test(s)) return s; // webpack://app/./src/scene.js
    try {
      return new URL((map.sourceRoot ?? "") + s, mapUrl).href;
    } catch {
      return s;
    }
  });
  return { lines: decodeMappings(map.mappings), sources };
}

/**
 * The original position of a position in an http(s) file with a source map, fetched once
 * per file by a synchronous request: the line, and the source file where the map has more
 * than one (a bundle); undefined elsewhere (Node maps stacks itself where asked to:
 * `--enable-source-maps`).
 */
function originalPosition(file: string, line: number, column: number): { file?: string; line: number } | undefined {
  if (!/^https?:/.test(file) || typeof XMLHttpRequest !== "function") return undefined;
  let map = mapOf.get(file);
  if (map === undefined) {
    map = null;
    try {
      map = loadMap(file);
    } catch {
      // no map: the served line stands
    }
    mapOf.set(file, map);
  }
  const segments = map?.lines[line - 1];
  if (!map || !segments || segments.length === 0) return undefined;
  let best = segments[0] as [number, number, number];
  for (const segment of segments) if (segment[0] <= column - 1) best = segment;
  return { file: map.sources.length > 1 ? map.sources[best[1]] : undefined, line: best[2] + 1 };
}

/** V8's extensions of Error (Chrome, Node, Deno); other engines lack them. */
const V8Error = Error as ErrorConstructor & {
  stackTraceLimit?: number;
  captureStackTrace?: (holder: object, below: AnyFunction) => void;
};

/** A stack is being read: a report from inside a user's Error.prepareStackTrace names no site. */
let readingStack = false;

/** `file:line` of the first stack frame outside glmx below the checked function `fn`, or undefined. */
function callSite(fn: AnyFunction): string | undefined {
  if (readingStack) return undefined;
  readingStack = true;
  const holder: { stack?: string } = {};
  const limit = V8Error.stackTraceLimit;
  try {
    V8Error.stackTraceLimit = 50;
    const below = typeof V8Error.captureStackTrace === "function";
    if (below) V8Error.captureStackTrace?.(holder, fn);
    else holder.stack = new Error().stack;
    // read here, inside try: a user's prepareStackTrace runs now, and may throw
    const stack = String(holder.stack ?? "");
    for (const line of stack.split("\n")) {
      const at = frameLocation(line);
      if (at && !insideGlmx(at.file, below)) {
        const original = originalPosition(at.file, at.line, at.column);
        return `${shorten(original?.file ?? at.file)}:${original?.line ?? at.line}`;
      }
    }
    return undefined;
  } catch {
    return undefined; // no site rather than no report
  } finally {
    V8Error.stackTraceLimit = limit;
    readingStack = false;
  }
}

// --- reports ---

/** A checked function (or class) and the owners it is registered under. */
interface Wrapper {
  checked: AnyFunction;
  owners: Owner[];
}

/** Objects that hold a namespace's functions under another identity (the script-tag files' `glMatrix.vec4`), by the namespace they stand for. */
const namespaceAliases = new WeakMap<object, object>();

/** Calls made through `alias`, an object holding a namespace's checked functions, report as calls through `namespace`. */
export function aliasNamespace(alias: object, namespace: object): void {
  namespaceAliases.set(alias, namespace);
}

/** The owner a call was made through: `this` is its namespace object (or an alias of it) or class (or the only owner). */
function ownerOf(owners: readonly Owner[], self: unknown): Owner | undefined {
  const through = (typeof self === "object" && self !== null && namespaceAliases.get(self)) || self;
  for (const o of owners) if (o.self === through) return o;
  return owners.length === 1 ? owners[0] : undefined;
}

/**
 * The title of a report: `vec4.fromValues(x, y, z, w)` when the call came through the vec4
 * namespace object; every owner's name (`quat.fromValues or vec4.fromValues(…)`) where `this`
 * does not say (a bare call of an imported function, or a bundler that inlined the namespace).
 */
function titleOf(w: Wrapper, self: unknown): string {
  const o = ownerOf(w.owners, self);
  if (o !== undefined) return o.title;
  const first = w.owners[0] as Owner;
  const params = first.title.slice(first.title.indexOf("("));
  const names = [...new Set(w.owners.map((x) => x.title.slice(0, x.title.indexOf("("))))].sort();
  return `${names.join(" or ")}${params}`;
}

/** Messages name class kinds (`a Mat4 needs 16 (a Mat3?)`) for the owner the call came through. */
function classStyle(w: Wrapper, self: unknown): boolean {
  return ownerOf(w.owners, self)?.classes ?? false;
}

/** A mistake that makes the result meaningless: always a TypeError. */
function fail(w: Wrapper, self: unknown, problem: string): never {
  const site = callSite(w.checked);
  throw new TypeError(`glmx: ${titleOf(w, self)}: ${problem}${site ? `, at ${site}` : ""}`);
}

/** Something production computes on but that is worth saying: warned once per call site (and kind of report), or thrown or silenced. */
function report(w: Wrapper, self: unknown, problem: string, mode: "warn" | "throw" | "silent", category: string): void {
  if (mode === "silent") return;
  const site = callSite(w.checked);
  const message = `glmx: ${titleOf(w, self)}: ${problem}${site ? `, at ${site}` : ""}`;
  if (mode === "throw") throw new Error(message);
  const key = `${category} ${site ?? message}`;
  if (warned.has(key)) return;
  warned.add(key);
  console.warn(message);
}

/** A value production converts to a number, or arguments it ignores: probably a mistake. */
function suspicious(w: Wrapper, self: unknown, problem: string): void {
  report(w, self, problem, options().suspicious ?? "warn", "suspicious");
}

// --- the checks ---

/** Where a non-finite value was, for the message. */
interface Found {
  value: number;
  where: string;
}

/** The names of the array kinds as the classes call them, and what a length probably is. */
const CLASS_NAMES: Record<string, string> = {
  vec2: "Vec2",
  vec3: "Vec3",
  vec4: "Vec4",
  quat: "Quat",
  quat2: "Quat2",
  mat2: "Mat2",
  mat2d: "Mat2d",
  mat3: "Mat3",
  mat4: "Mat4",
};
const LIKELY_CLASS: Record<number, string> = {
  2: "a Vec2",
  3: "a Vec3",
  4: "a Vec4, Quat or Mat2",
  6: "a Mat2d",
  8: "a Quat2",
  9: "a Mat3",
  16: "a Mat4",
};

/** `b has 9 elements, a mat4 needs 16 (a mat3?)`, in the namespaces' or the classes' words. */
function lengthProblem(name: string, length: number, kind: string, need: number, classes: boolean): string {
  const likely = (classes ? LIKELY_CLASS : LIKELY)[length];
  const kindName = classes ? (CLASS_NAMES[kind] ?? kind) : kind;
  return `${name} has ${length} elements, a ${kindName} needs ${need}${likely ? ` (${likely}?)` : ""}`;
}

/**
 * Checks the elements `from` … `to` − 1 of a plain array or collection that the function
 * reads: a non-numeric one throws, a converted one (a numeric string) is warned about.
 */
function checkElements(w: Wrapper, self: unknown, name: string, a: ArrayLike<unknown>, from: number, to: number): void {
  for (let i = from; i < to; i++) {
    const v = a[i];
    if (typeof v === "number") continue;
    const sort = numberish(v);
    if (sort === 2) fail(w, self, `${name}[${i}] must be a number, got ${describeValue(v)}`);
    suspicious(
      w,
      self,
      `${name}[${i}] is ${describeValue(v)}, not a number (production converts it, or joins it as text where it adds)`,
    );
  }
}

/** {@link checkElements} at the elements `at` (sorted) inside `a`. */
function checkElementsAt(w: Wrapper, self: unknown, name: string, a: ArrayLike<unknown>, at: readonly number[]): void {
  for (let k = 0; k < at.length; k++) {
    const i = at[k] as number;
    if (i >= a.length) break;
    if (typeof a[i] !== "number") checkElements(w, self, name, a, i, i + 1);
  }
}

/** The first NaN or ±Infinity among the elements `at` (sorted) inside `a`, named as `where(i)` says (an input: converted). */
function firstNonFiniteAt(
  a: ArrayLike<unknown>,
  at: readonly number[],
  where: (i: number) => string,
): Found | undefined {
  for (let k = 0; k < at.length; k++) {
    const i = at[k] as number;
    if (i >= a.length) break;
    const v = a[i] as number;
    if (nonFinite(v)) return { value: v, where: where(i) };
  }
  return undefined;
}

/** Checks a number argument: a numeric value passes, a converted one is warned about, others throw. */
function checkNumber(w: Wrapper, self: unknown, name: string, x: unknown): void {
  const sort = numberish(x);
  if (sort === 2) fail(w, self, `${name} must be a number, got ${describeValue(x)}`);
  if (sort === 1) {
    suspicious(
      w,
      self,
      `${name} is ${describeValue(x)}, not a number (production converts it, or joins it as text where it adds)`,
    );
  }
}

/**
 * Calls `range(from, to)` for each stretch of consecutive elements of `runs` (see {@link ReadExtents})
 * that lies inside an array of `length`, until it returns something, which is returned.
 */
function eachRange<T>(
  runs: readonly number[],
  length: number,
  range: (from: number, to: number) => T | undefined,
): T | undefined {
  for (let r = 0; r < runs.length; r += 4) {
    const start = runs[r] as number;
    const stride = runs[r + 1] as number;
    const width = runs[r + 2] as number;
    const items = runs[r + 3] as number;
    // packed items: one stretch
    const [step, size, count] = stride === width ? [0, width * items, 1] : [stride, width, items];
    for (let i = 0; i < count; i++) {
      const from = start + i * step;
      if (from >= length) break;
      const found = range(from, Math.min(from + size, length));
      if (found !== undefined) return found;
    }
  }
  return undefined;
}

/**
 * The first NaN or ±Infinity among `a[from … to − 1]`, named as `where(i)` says: among its numbers
 * (a result), or among its values as production converts them (`converted`: an input, where a
 * numeric string "Infinity" counts).
 */
function firstNonFinite(
  a: ArrayLike<unknown>,
  from: number,
  to: number,
  where: (i: number) => string,
  converted = false,
): Found | undefined {
  if (ArrayBuffer.isView(a)) {
    // numbers only, and a loop of its own: a typed array's elements load fast only where no Array's do
    for (let i = from; i < to; i++) {
      const v = a[i] as number;
      if (v - v !== 0) return { value: v, where: where(i) };
    }
    return undefined;
  }
  for (let i = from; i < to; i++) {
    const v = a[i];
    if ((converted || typeof v === "number") && nonFinite(v as number)) return { value: v as number, where: where(i) };
  }
  return undefined;
}

/**
 * Checks one array argument against its kind: an array, typed array or indexed collection;
 * an input long enough for the elements the call reads (`need`, or fewer where the reads table
 * says: mat3.fromMat4 reads 11 of a mat4), holding numbers there; an out of any length if it can
 * grow (a plain Array), long enough for its writes if it cannot (a typed array, whose writes past
 * the end are lost). The elements checked: those the call reads (`runs`, where its read extents
 * say, else those of the reads table), or all `need` (all of an array of any length). Returns the
 * first NaN or ±Infinity among them if `scan`.
 */
function checkArray(
  w: Wrapper,
  self: unknown,
  p: ParsedParam,
  x: unknown,
  scan: boolean,
  runs: readonly number[] | undefined,
): Found | undefined {
  const { name, need, kind } = p;
  if (!isArrayLike(x)) {
    const what =
      need > 0
        ? `an array or typed array of ${need} numbers (a ${classStyle(w, self) ? (CLASS_NAMES[kind] ?? kind) : kind})`
        : "an array";
    fail(w, self, `${name} must be ${what}, got ${describeValue(x)}`);
  }
  const a = x as ArrayLike<unknown>;
  const typed = ArrayBuffer.isView(a);
  // too short where the call reads (or, a typed out, writes) past the end: the kind's length, in words
  if (a.length < p.least && (p.input || typed)) {
    const problem = lengthProblem(name, a.length, kind, need, classStyle(w, self));
    fail(
      w,
      self,
      p.input ? problem : `${problem}: a typed array cannot grow, so the writes past its end would be lost`,
    );
  }
  if (!p.input) return undefined;
  const where = (i: number) => `argument \`${name}\`[${i}]`;
  if (runs !== undefined) {
    let found: Found | undefined;
    eachRange(runs, a.length, (from, to) => {
      if (!typed) checkElements(w, self, name, a, from, to);
      if (scan && found === undefined) found = firstNonFinite(a, from, to, where, true);
      return undefined;
    });
    return found;
  }
  if (p.at !== undefined) {
    // the elements the reads table says the call reads (those inside an array of any length)
    if (!typed) checkElementsAt(w, self, name, a, p.at);
    return scan ? firstNonFiniteAt(a, p.at, where) : undefined;
  }
  const n = need > 0 ? need : a.length;
  // A typed array holds numbers by construction; anything else is checked element by element.
  if (!typed) checkElements(w, self, name, a, 0, n);
  return scan ? firstNonFinite(a, 0, n, where, true) : undefined;
}

/** forEach's layout as gl-matrix computes it: a falsy stride is the vector size, a falsy count all of the array. */
function stridedLayout(size: number, length: number, args: readonly unknown[], at: number) {
  const stride = Number(args[at + 1]) || size;
  const offset = Number(args[at + 2]) || 0;
  const count = Number(args[at + 3]) || 0;
  const end = count ? Math.min(count * stride + offset, length) : length;
  return { stride, offset, count, end };
}

/**
 * forEach's array: the vectors that stride, offset and count select must hold numbers where
 * they lie inside it; the rest of the array is not read. A last vector that runs past the end
 * (a buffer padded to 16 bytes: 32 floats as vec3s) is computed as gl-matrix computes it, so it
 * is warned about (once per call site), not rejected: see {@link partialVector}. Returns the
 * first NaN or ±Infinity among the elements read if `scan`.
 */
function checkStrided(
  w: Wrapper,
  self: unknown,
  p: ParsedParam,
  x: unknown,
  args: readonly unknown[],
  at: number,
  scan: boolean,
): Found | undefined {
  if (!isArrayLike(x)) fail(w, self, `${p.name} must be an array, got ${describeValue(x)}`);
  const size = p.need;
  const { stride, offset, count, end } = stridedLayout(size, x.length, args, at);
  const typed = ArrayBuffer.isView(x);
  const where = (i: number) => `argument \`${p.name}\`[${i}]`;
  let found: Found | undefined;
  // stride ≥ 1 here (a negative or fractional one loops as production does, up to the end)
  for (let i = offset; i < end && stride > 0; i += stride) {
    const inside = Math.min(i + size, x.length);
    if (!typed) checkElements(w, self, p.name, x, i, inside);
    if (scan && found === undefined) found = firstNonFinite(x, i, inside, where, true);
    if (inside < i + size) {
      partialVector(
        w,
        self,
        p.name,
        x,
        i,
        size,
        `stride ${stride}, offset ${offset}, count ${count}`,
        (i - offset) / stride,
      );
    }
  }
  return found;
}

/**
 * The whole vectors forEach writes, as runs (see {@link ReadExtents}): what its result scan
 * covers (a vector past the end gets NaN from gl-matrix, warned by {@link partialVector}).
 */
function wholeVectors(size: number, a: ArrayLike<unknown>, args: readonly unknown[], at: number): number[] {
  const { stride, offset, end } = stridedLayout(size, a.length, args, at);
  const visited = stride > 0 && end > offset ? Math.max(1, Math.ceil((end - offset) / stride)) : 0;
  const room = a.length - size - offset;
  const whole = room < 0 ? 0 : Math.floor(room / stride) + 1;
  return [offset, stride, size, Math.min(visited, whole)];
}

/**
 * The warning for forEach's vector at `i` that runs past the end of `a` (after `whole` whole
 * ones): as in gl-matrix, fn gets NaN for the missing elements (read as undefined into the
 * scratch vector), the elements inside the array get fn's result, and the writes past the end
 * are lost (a typed array) or lengthen the array (a plain Array).
 */
function partialVector(
  w: Wrapper,
  self: unknown,
  name: string,
  a: ArrayLike<unknown>,
  i: number,
  size: number,
  layout: string,
  whole: number,
): void {
  const n = a.length;
  const last = i + size - 1;
  const missing = n === last ? `${name}[${n}]` : `${name}[${n}] … ${name}[${last}]`;
  const writes = ArrayBuffer.isView(a)
    ? `its ${n === last ? "write there is" : "writes there are"} lost`
    : `its writes there ${Array.isArray(a) ? `lengthen ${name} to ${last + 1} elements` : `add ${missing}`}`;
  const hint = whole >= 1 && Number.isInteger(whole) ? `; count ${whole} takes the whole vectors only` : "";
  report(
    w,
    self,
    `${name} has ${n} elements: the vector at ${i} reads ${name}[${i}] … ${name}[${last}], past its end (${layout}): fn gets NaN for ${missing} and ${writes}, as in gl-matrix${hint}`,
    options().suspicious ?? "warn",
    "partial vector",
  );
}

/**
 * The first NaN or ±Infinity in an array result: the elements the call wrote (`runs` of its read
 * extents, or `written` of the reads table), or its first `n` (all for n = 0).
 */
function scanResult(
  a: ArrayLike<unknown>,
  n: number,
  name: string,
  runs?: readonly number[],
  written?: readonly number[],
): Found | undefined {
  const where = (i: number) => `${name}[${i}]`;
  if (runs !== undefined) return eachRange(runs, a.length, (from, to) => firstNonFinite(a, from, to, where));
  if (written !== undefined) {
    for (let k = 0; k < written.length; k++) {
      const i = written[k] as number;
      if (i >= a.length) break;
      const v = a[i];
      if (typeof v === "number" && nonFinite(v)) return { value: v, where: where(i) };
    }
    return undefined;
  }
  return firstNonFinite(a, 0, n > 0 && n < a.length ? n : a.length, where);
}

/** A parameter, parsed once from the table. */
interface ParsedParam {
  name: string;
  optional: boolean;
  /** "number", "string", "function", "object", "any", "array", "strided", "typed", "boolean", "rest" */
  type: string;
  /** array: the kind's name ("mat4", "numbers", "f32") */
  kind: string;
  need: number;
  /** written by the function (its out), scanned after the call */
  out: boolean;
  /** read by the function, scanned for NaN before the call */
  input: boolean;
  /** array: the elements read, where the reads table narrows them (else the kind's `need`, or all of any length) */
  at: readonly number[] | undefined;
  /** array: the elements an out writes, where the reads table narrows them */
  written: readonly number[] | undefined;
  /** array: the length below which a read (an input) or a write (an out) falls past the end: `need`, or 1 + the last */
  least: number;
  /** number: null allowed (perspective's far) */
  nullable: boolean;
  /** number: null, undefined, false and 0 allowed (forEach's stride, offset, count) */
  falsy: boolean;
  /** string: the allowed values, if listed; typed: the typed-array names */
  choices: readonly string[] | undefined;
  fields: readonly string[];
}

/** The indices of ranges `"0-2,4"` ({@link ParamReads}). */
function indices(ranges: string): number[] {
  if (ranges === "") return [];
  return ranges.split(",").flatMap((part) => {
    const [from, to = from] = part.split("-").map(Number) as [number, number?];
    return Array.from({ length: to - from + 1 }, (_, k) => from + k);
  });
}

function parse([name, kind, optional]: Param, reads?: ParamReads): ParsedParam {
  const p: ParsedParam = {
    name,
    optional: optional === 1,
    type: kind,
    kind,
    need: 0,
    out: false,
    input: true,
    at: undefined,
    written: undefined,
    least: 0,
    nullable: false,
    falsy: false,
    choices: undefined,
    fields: [],
  };
  const base = kind.replace(/^(out|in):/, "");
  if (base in LENGTHS || base === "numbers" || base === "f32") {
    p.type = "array";
    p.kind = base;
    p.need = LENGTHS[base] ?? 0;
    p.out = kind.startsWith("out:") || kind === "numbers";
    p.input = !kind.startsWith("out:");
    if (reads?.reads !== undefined && p.input) p.at = indices(reads.reads);
    if (reads?.writes !== undefined && p.out) p.written = indices(reads.writes);
    // an out of any length that is only written (mat4.getFrustumPlanesNO's): not read, so not checked
    if (p.out && p.at?.length === 0) [p.input, p.at] = [false, undefined];
    const last = p.input ? p.at : p.written;
    p.least = last === undefined ? p.need : last.length > 0 ? (last[last.length - 1] as number) + 1 : 0;
  } else if (kind.startsWith("strided:")) {
    p.type = "strided";
    p.need = Number(kind.slice(8));
    p.out = true;
  } else if (kind === "number|null" || kind === "number|falsy") {
    p.type = "number";
    p.nullable = true;
    p.falsy = kind === "number|falsy";
  } else if (kind === "rest:number") {
    p.type = "rest";
    p.optional = true;
  } else if (kind.startsWith("string")) {
    p.type = "string";
    p.choices = kind.length > 6 ? kind.slice(7).split("|") : undefined;
  } else if (kind.startsWith("object")) {
    p.type = "object";
    p.fields = kind.length > 6 ? kind.slice(7).split(",") : [];
  } else if (kind.startsWith("typed:")) {
    p.type = "typed";
    p.choices = kind.slice(6).split("|");
  } else if (kind !== "number" && kind !== "function" && kind !== "any" && kind !== "boolean") {
    throw new Error(`glmx development build: unknown parameter kind ${kind}`);
  }
  return p;
}

/** The call's read extents (see {@link ReadExtents}) from the first entry registered under a name it was made by. */
function readExtentOf(w: Wrapper, self: unknown): ReadExtent | undefined {
  const owner = ownerOf(w.owners, self);
  for (const o of owner ? [owner] : w.owners) {
    for (const key of o.keys) {
      const extent = readExtents.get(key);
      if (extent !== undefined) return extent;
    }
  }
  return undefined;
}

/** What one call reads and writes of each array argument (see {@link ReadExtents}), or undefined: every element counts. */
type Extents = ReadonlyArray<readonly number[] | undefined>;

/**
 * The call's {@link Extents}, where its function has read extents and every array argument is an
 * array (else the generic checks look at whole arrays, and report the one that is not).
 */
function extentsOf(
  w: Wrapper,
  self: unknown,
  params: readonly ParsedParam[],
  args: readonly unknown[],
): Extents | undefined {
  const extent = readExtentOf(w, self);
  if (extent === undefined) return undefined;
  for (let i = 0; i < params.length; i++) {
    const p = params[i] as ParsedParam;
    const x = args[i];
    const arrays = p.type === "array" || p.type === "typed" || p.type === "strided";
    if (arrays && !isArrayLike(x) && !(x === undefined && p.optional)) return undefined;
  }
  try {
    return extent(args);
  } catch {
    return undefined; // an argument production's own count cannot read (it throws there too)
  }
}

/** Checks every argument against the parameters; returns the first NaN or ±Infinity among the inputs. */
function checkArguments(
  w: Wrapper,
  self: unknown,
  params: readonly ParsedParam[],
  required: number,
  args: readonly unknown[],
  extents: Extents | undefined,
): Found | undefined {
  let inputNaN: Found | undefined;
  for (let i = 0; i < params.length; i++) {
    const p = params[i] as ParsedParam;
    const x = args[i];
    if (p.type === "rest") {
      for (let k = i; k < args.length; k++) checkNumber(w, self, `${p.name}[${k - i}]`, args[k]);
      break;
    }
    if (x === undefined && (p.optional || p.falsy || p.type === "any")) continue;
    if (x === undefined) {
      fail(w, self, `${p.name} is missing (${args.length} arguments given, ${required} needed)`);
    }
    let found: Found | undefined;
    if (p.type === "array") {
      found = checkArray(w, self, p, x, inputNaN === undefined, extents?.[i]);
    } else if (p.type === "strided") {
      found = checkStrided(w, self, p, x, args, i, inputNaN === undefined);
    } else if (p.type === "number") {
      if (x === null && p.nullable) continue;
      if (p.falsy && !x) continue;
      checkNumber(w, self, p.name, x);
      if (typeof x === "number" && nonFinite(x)) found = { value: x, where: `argument \`${p.name}\`` };
    } else if (p.type === "string") {
      if (typeof x !== "string" || (p.choices && !p.choices.includes(x))) {
        const expected = p.choices ? `one of ${p.choices.map((c) => `"${c}"`).join(", ")}` : "a string";
        fail(w, self, `${p.name} must be ${expected}, got ${describeValue(x)}`);
      }
    } else if (p.type === "typed") {
      // any array of numbers, as production takes (its elements: the domain check of batch-indices.ts)
      if (!isArrayLike(x)) {
        const names = (p.choices as readonly string[]).join(" or ");
        fail(w, self, `${p.name} must be an array of integers (declared ${names}), got ${describeValue(x)}`);
      }
    } else if (p.type === "boolean") {
      if (typeof x !== "boolean") suspicious(w, self, `${p.name} is ${describeValue(x)}, not true or false`);
    } else if (p.type === "function") {
      if (typeof x !== "function") fail(w, self, `${p.name} must be a function, got ${describeValue(x)}`);
    } else if (p.type === "object") {
      if (typeof x !== "object" || x === null) fail(w, self, `${p.name} must be an object, got ${describeValue(x)}`);
      for (const field of p.fields) {
        const v = (x as Record<string, unknown>)[field];
        checkNumber(w, self, `${p.name}.${field}`, v);
        if (found === undefined && typeof v === "number" && nonFinite(v))
          found = { value: v, where: `argument \`${p.name}\`.${field}` };
      }
    }
    if (inputNaN === undefined) inputNaN = found;
  }
  return inputNaN;
}

/** Runs the domain checks registered under the names the call was made by (after the generic checks). */
function checkDomain(w: Wrapper, self: unknown, args: readonly unknown[]): void {
  const owner = ownerOf(w.owners, self);
  for (const o of owner ? [owner] : w.owners) {
    for (const key of o.keys) {
      for (const check of domainChecks.get(key) ?? []) {
        const problem = check(args, (warning) => report(w, self, warning, options().suspicious ?? "warn", "domain"));
        if (problem !== undefined) fail(w, self, problem);
      }
    }
  }
}

/**
 * Adds the domain checks of one src/development/domain/*.ts file (the generated
 * development modules register every file there); several files may check one name.
 * @param checks the file's `domainChecks`, by public name (`"vec3.projectNO"`)
 */
export function registerDomainChecks(checks: DomainChecks): void {
  for (const [key, check] of Object.entries(checks)) {
    const list = domainChecks.get(key);
    if (list === undefined) domainChecks.set(key, [check]);
    else if (!list.includes(check)) list.push(check);
  }
}

/**
 * Adds the read extents of one src/development/domain/*.ts file, by public name; one name has
 * one entry (the last registered).
 * @param extents the file's `readExtents`
 */
export function registerReadExtents(extents: ReadExtents): void {
  for (const [key, extent] of Object.entries(extents)) readExtents.set(key, extent);
}

/** Registers what each src/development/domain/*.ts file exports. */
function registerDomains(domains: readonly DomainModule[]): void {
  for (const d of domains) {
    if (d.domainChecks !== undefined) registerDomainChecks(d.domainChecks);
    if (d.readExtents !== undefined) registerReadExtents(d.readExtents);
  }
}

/** Production prototypes of the classes, to their development prototypes and element counts (see {@link adopt}). */
const adoptable = new Map<object, { prototype: object; need: number }>();

/**
 * Gives a new instance that a production class method made (`Mat4.create()`, `clone`, a
 * swizzle) the development class's prototype, so that its methods are checked too. Its
 * elements, length and buffer are untouched. Returns the class's element count (0: no class
 * instance): a clone of a longer array copies it whole, the elements past are no result.
 */
function adopt(result: unknown): number {
  if (typeof result === "object" && result !== null) {
    const dev = adoptable.get(Object.getPrototypeOf(result));
    if (dev !== undefined) {
      Object.setPrototypeOf(result, dev.prototype);
      return dev.need;
    }
  }
  return 0;
}

/**
 * Wraps one production function (or method, as `this` passes through) in the checks of its entry,
 * narrowed to the elements it reads and writes where its reads (see {@link ParamReads}) say.
 */
function wrap(production: AnyFunction, entry: Entry, owners: Owner[], reads?: FunctionReads): Wrapper {
  const params = entry[0].map((param) => parse(param, reads?.[param[0]]));
  // the arguments a call needs: up to the last required parameter (forEach's fn is its fifth)
  let required = 0;
  params.forEach((p, i) => {
    if (!p.optional && p.type !== "any") required = i + 1;
  });
  const reportNull = entry[1] === 1;
  const syncs = production.name === "EnableSwizzles";
  // arrays of any length, whose elements the call's read extents may narrow
  const extended = params.some((p) => p.type === "array" && p.need === 0);
  const strided = params.findIndex((p) => p.type === "strided");
  const w: Wrapper = { checked: production, owners };
  // A rest parameter (Function.length is set below): a plain array, cheaper than `arguments`.
  const checked = function (this: unknown, ...args: unknown[]): unknown {
    const extents = extended && readExtents.size > 0 ? extentsOf(w, this, params, args) : undefined;
    const inputNaN = checkArguments(w, this, params, required, args, extents);
    if (domainChecks.size > 0) checkDomain(w, this, args);
    // forEach's whole vectors, counted before the call lengthens a plain Array
    const vectors =
      strided >= 0 && isArrayLike(args[strided])
        ? wholeVectors((params[strided] as ParsedParam).need, args[strided] as ArrayLike<unknown>, args, strided)
        : undefined;
    // finite inputs: an out's NaN or ±Infinity is the call's only where it changed the element (a
    // batch inverse keeps a singular matrix's out, raycastMesh its out on a miss)
    let kept: Array<ArrayLike<unknown> | undefined> | undefined;
    for (let i = 0; i < params.length && inputNaN === undefined; i++) {
      const p = params[i] as ParsedParam;
      const a = args[i] as ArrayLike<unknown>;
      if (p.out && isArrayLike(a) && scanResult(a, p.need, p.name, i === strided ? vectors : extents?.[i], p.written)) {
        kept ??= [];
        kept[i] = Array.from(a);
      }
    }
    const result = production.apply(this, args);
    if (syncs) syncAccessors();
    // The result: every array the function wrote, and a returned number or new array.
    let bad: Found | undefined;
    if (typeof result === "number") {
      if (nonFinite(result)) bad = { value: result, where: "the result" };
    } else if (result === null) {
      if (reportNull && options().reportNull) report(w, this, "returned null", options().nonFinite ?? "warn", "null");
      return result;
    } else if (typeof result === "object" && result !== this && !args.includes(result)) {
      const need = adoptable.size > 0 ? adopt(result) : 0;
      if (isArrayLike(result)) bad = scanResult(result, need, "the result");
    }
    for (let i = 0; i < params.length && bad === undefined; i++) {
      const p = params[i] as ParsedParam;
      const a = args[i] as ArrayLike<unknown>;
      const before = kept?.[i];
      if (p.out && isArrayLike(a))
        bad = scanResult(
          before === undefined ? a : Array.from(a, (v, k) => (Object.is(v, before[k]) ? 0 : v)),
          p.need,
          p.name,
          i === strided ? vectors : extents?.[i],
          p.written,
        );
    }
    // a class's instance method writes `this` (a typed array; a namespace object is none)
    if (bad === undefined && ArrayBuffer.isView(this))
      bad = scanResult(this as unknown as ArrayLike<unknown>, 0, "this");
    if (bad !== undefined) {
      const value = String(bad.value);
      report(
        w,
        this,
        inputNaN
          ? `${inputNaN.value} in ${inputNaN.where}, so ${bad.where} is ${value}`
          : `${bad.where} is ${value} from finite arguments`,
        options().nonFinite ?? "warn",
        "nonFinite",
      );
    }
    return result;
  };
  Object.defineProperty(checked, "length", { value: production.length });
  Object.defineProperty(checked, "name", { value: production.name });
  w.checked = checked;
  return w;
}

/** The title of a function exported as `name` by `owner` (a module or class): named by the function it stands for. */
function ownName(owner: Record<string, unknown>, fn: AnyFunction, name: string): string {
  // An alias is named by the function it stands for (mat4.multiply, not mat4.mul), except
  // that perspectiveNO and orthoNO go by gl-matrix's documented names perspective and ortho.
  let own = owner[fn.name] === fn ? fn.name : name;
  if (own.endsWith("NO") && owner[own.slice(0, -2)] === fn) own = own.slice(0, -2);
  return own;
}

/** The checked function of `fn`, registered under one more owner (one wrapper per production function). */
function checkedOnce(fn: AnyFunction, entry: Entry, owner: Owner, reads?: FunctionReads): AnyFunction {
  let known = checkedOf.get(fn);
  if (known === undefined) {
    const w = wrap(fn, entry, [owner], reads);
    known = { checked: w.checked, owners: w.owners };
    checkedOf.set(fn, known);
  } else {
    const same = known.owners.find((o) => o.self === owner.self && o.title === owner.title);
    if (same) {
      for (const key of owner.keys) if (!same.keys.includes(key)) same.keys.push(key);
    } else known.owners.push(owner);
  }
  return known.checked;
}

/**
 * The checked version of each function of a production namespace that the table lists,
 * by export name. A function already wrapped under another name (an alias, or a function
 * shared with another namespace such as quat.normalize = vec4.normalize) gets the same
 * checked function, so aliases stay identical; its reports name the namespace the call
 * came through (`this`: `self`), or every namespace that shares it where `this` does not say.
 * @param namespace the namespace's name in messages (`mat4`, `glMatrix`, …)
 * @param production the production module
 * @param table each function's parameters, from the declarations
 * @param self the development module's own namespace object (`this` in `vec4.fromValues(…)`)
 * @param domains the exports of src/development/domain/*.ts: domain checks and read extents (registered once each)
 * @param reads what functions read and write of their arrays, where that differs from their entry (by name)
 * @returns the checked functions, by name
 */
export function checkedFunctions(
  namespace: string,
  production: Record<string, unknown>,
  table: Record<string, Entry>,
  self?: object,
  domains: readonly DomainModule[] = [],
  reads: Readonly<Record<string, FunctionReads>> = {},
): Record<string, AnyFunction> {
  registerDomains(domains);
  const out: Record<string, AnyFunction> = {};
  for (const [name, entry] of Object.entries(table)) {
    const fn = production[name];
    if (typeof fn !== "function") throw new Error(`glmx development build: ${namespace}.${name} is not a function`);
    const own = ownName(production, fn as AnyFunction, name);
    const title = `${namespace}.${own}(${entry[0].map((p) => p[0]).join(", ")})`;
    const keys = Object.keys(table)
      .filter((n) => production[n] === fn)
      .map((n) => `${namespace}.${n}`);
    out[name] = checkedOnce(fn as AnyFunction, entry, { self, title, keys, classes: false }, reads[name]);
  }
  return out;
}

// --- classes ---

/** Production class → development class, so that `Mat4` and its alias `mat4` stay one class. */
const classOf = new Map<AnyFunction, AnyFunction>();

/** Each development class's production prototype (to copy accessors added later, the swizzles). */
const prototypes: Array<[production: object, development: object]> = [];

/**
 * Gives each development prototype the accessors its production prototype gained since
 * (EnableSwizzles adds them at run time), returning adopted instances.
 */
function syncAccessors(): void {
  for (const [prod, dev] of prototypes) {
    for (const key of Object.getOwnPropertyNames(prod)) {
      if (Object.getOwnPropertyDescriptor(dev, key) !== undefined) continue;
      const d = Object.getOwnPropertyDescriptor(prod, key);
      const get = d?.get;
      if (get === undefined || d?.set !== undefined) continue;
      Object.defineProperty(dev, key, {
        configurable: true,
        get(this: unknown) {
          const result = get.call(this);
          adopt(result);
          return result;
        },
      });
    }
  }
}

/**
 * Checks a constructor's arguments as the classes read them: none (the default), one number
 * (a fill value), one array of at least `need` numbers (copied), an ArrayBuffer (viewed),
 * `need` numbers (the values), or a buffer and a byte offset (`x, y` for a Vec2). Other
 * counts give the default in production and gl-matrix 4: warned, as probably a mistake.
 */
function checkConstruct(w: Wrapper, kind: string, need: number, values: readonly unknown[]): void {
  const n = values.length;
  const name = CLASS_NAMES[kind] ?? kind;
  const first = values[0];
  const buffer =
    first instanceof ArrayBuffer || (typeof SharedArrayBuffer === "function" && first instanceof SharedArrayBuffer);
  if (n === need && (need !== 2 || typeof first !== "object")) {
    for (let i = 0; i < n; i++) checkNumber(w, undefined, `values[${i}]`, values[i]);
  } else if (n === 1 || n === 2) {
    if (n === 1 && (typeof first !== "object" || first === null)) {
      checkNumber(w, undefined, "values[0]", first);
    } else if (!buffer) {
      if (!isArrayLike(first)) {
        fail(
          w,
          undefined,
          `values[0] must be a number, an array of ${need} numbers or an ArrayBuffer, got ${describeValue(first)}`,
        );
      }
      if (first.length < need) fail(w, undefined, lengthProblem("values[0]", first.length, kind, need, true));
      if (!ArrayBuffer.isView(first)) checkElements(w, undefined, "values[0]", first, 0, need);
    }
    if (n === 2 && !buffer && need !== 2) checkNumber(w, undefined, "values[1]", values[1]);
  } else if (n !== 0) {
    suspicious(w, undefined, `${n} arguments: a ${name} takes none, 1, 2 or ${need}, so these give the default`);
  }
}

/** One development class over a production class: the same class, checked (see {@link checkedClasses}). */
function checkedClass(exportName: string, production: AnyFunction, entry: ClassEntry, reads?: ClassReads): AnyFunction {
  const known = classOf.get(production);
  if (known !== undefined) return known;
  const name = entry.name || exportName;
  const need = LENGTHS[entry.kind] ?? 0;
  const base = production as unknown as new (...values: unknown[]) => object;
  const w: Wrapper = {
    checked: production,
    owners: [{ self: undefined, title: `new ${name}(...values)`, keys: [], classes: true }],
  };
  const Development = class extends base {
    constructor(...values: unknown[]) {
      checkConstruct(w, entry.kind, need, values);
      super(...values);
    }
  };
  w.checked = Development as unknown as AnyFunction;
  Object.defineProperty(Development, "name", { value: name });
  const statics = production as unknown as Record<string, unknown>;
  for (const [key, e] of Object.entries(entry.statics)) {
    const fn = statics[key];
    if (typeof fn !== "function") continue;
    const title = `${name}.${ownName(statics, fn as AnyFunction, key)}(${e[0].map((p) => p[0]).join(", ")})`;
    const checked = checkedOnce(
      fn as AnyFunction,
      e,
      { self: Development, title, keys: [`${name}.${key}`], classes: true },
      reads?.statics?.[key],
    );
    Object.defineProperty(Development, key, { value: checked, writable: true, configurable: true });
  }
  const proto = production.prototype as Record<string, unknown>;
  for (const [key, e] of Object.entries(entry.methods)) {
    const fn = proto[key];
    if (typeof fn !== "function") continue;
    const title = `${name}#${key}(${e[0].map((p) => p[0]).join(", ")})`;
    const { checked } = wrap(
      fn as AnyFunction,
      e,
      [{ self: undefined, title, keys: [`${name}#${key}`], classes: true }],
      reads?.methods?.[key],
    );
    Object.defineProperty(Development.prototype, key, { value: checked, writable: true, configurable: true });
  }
  for (const [key, e] of Object.entries(entry.setters)) {
    const d = Object.getOwnPropertyDescriptor(proto, key);
    if (d?.set === undefined) continue;
    const param = e[0][0]?.[0] ?? "value";
    const { checked } = wrap(d.set as AnyFunction, e, [
      { self: undefined, title: `${name}#${key} = ${param}`, keys: [`${name}#${key}`], classes: true },
    ]);
    Object.defineProperty(Development.prototype, key, {
      get: d.get,
      set: checked as (v: unknown) => void,
      configurable: true,
      enumerable: d.enumerable ?? false,
    });
  }
  adoptable.set(production.prototype, { prototype: Development.prototype, need });
  prototypes.push([production.prototype, Development.prototype]);
  classOf.set(production, Development as unknown as AnyFunction);
  syncAccessors();
  return Development as unknown as AnyFunction;
}

/**
 * The development version of each class that a production module exports (gl-matrix 4's
 * classes): a subclass whose constructor, static methods, instance methods and setters
 * check their arguments by the table, under the same rule as the functions, and that
 * otherwise is the production class (the same bits, `this` returned, species, statics
 * such as BYTE_LENGTH inherited). Instances the production statics create (`Mat4.create()`)
 * get the development prototype. An alias (`mat4` for `Mat4`) gets the same class.
 * @param production the production module
 * @param table each class export's entry, by export name
 * @param domains the exports of src/development/domain/*.ts: domain checks and read extents (registered once each)
 * @param reads what the classes' methods read and write of their arrays, where that differs from their entries
 * @returns the development classes, by export name
 */
export function checkedClasses(
  production: Record<string, unknown>,
  table: Record<string, ClassEntry>,
  domains: readonly DomainModule[] = [],
  reads: Readonly<Record<string, ClassReads>> = {},
): Record<string, AnyFunction> {
  registerDomains(domains);
  const out: Record<string, AnyFunction> = {};
  for (const [name, entry] of Object.entries(table)) {
    const cls = production[name];
    if (typeof cls !== "function") throw new Error(`glmx development build: class ${name} is not a function`);
    out[name] = checkedClass(name, cls as AnyFunction, entry, reads[name]);
  }
  return out;
}
