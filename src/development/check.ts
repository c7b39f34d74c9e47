/**
 * The checks of glmx's development build (docs/debugging.md). Only the generated
 * development modules (dist/…/development/, written by scripts/build-development.mjs
 * from the declarations in src/) import this file; the production modules never do.
 *
 * {@link checkedFunctions} wraps each production function of a namespace in a function
 * that checks the arguments against the signature table, calls the production function
 * (so results are the production bits) and looks at the result for NaN and ±Infinity.
 * @internal
 * @module development/check
 */

/**
 * What one parameter takes, as the generator writes it:
 * - `"number"`, `"number|null"`, `"string"` (any string, or `"a|b|c"` for those values),
 *   `"function"`, `"any"`;
 * - an array kind (`"vec3"`, `"mat4"`, …) for an array the function reads, `"out:vec3"`,
 *   … for one it writes; `"numbers"` for an array of numbers of any length that it reads
 *   and writes (forEach), `"in:numbers"` for one it only reads; `"f32"` / `"out:f32"` for
 *   a Float32Array of any length (batch);
 * - `"typed:Uint8Array|Uint16Array"` for one of those typed arrays (any length);
 * - `"object:p,q"` for an object whose properties p, q are numbers, `"object"` for any
 *   object; `"boolean"`.
 */
export type ParamKind = string;

/** One parameter: its name, what it takes, and whether it may be left out. */
export type Param = readonly [name: string, kind: ParamKind, optional?: 1];

/** A function's entry in the table: its parameters, and 1 if it may return `null`. */
export type Entry = readonly [params: readonly Param[], nullable?: 1];

/** How the development build reports a NaN or ±Infinity result, and whether `null` returns are reported. */
export interface DevelopmentOptions {
  /** `"warn"` (the default): console.warn, once per call site; `"throw"`: an Error; `"silent"`: nothing. */
  nonFinite?: "warn" | "throw" | "silent";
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

/** One checked function per production function, so aliases stay one object (mul === multiply). */
const checkedOf = new Map<AnyFunction, AnyFunction>();
/** Call sites that have already had their NaN warning. */
const warned = new Set<string>();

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

function describeValue(x: unknown): string {
  if (x === null) return "null";
  if (x === undefined) return "undefined";
  if (typeof x === "string") return `the string ${JSON.stringify(x.length > 20 ? `${x.slice(0, 20)}…` : x)}`;
  if (typeof x === "number") return String(x);
  if (Array.isArray(x)) return `an array of ${x.length}`;
  if (isArrayLike(x)) return `a ${x.constructor.name} of ${x.length}`;
  if (typeof x === "function") return "a function";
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

/** A frame of glmx itself: this file, the dist/ folder around it, or an installed glmx. */
function insideGlmx(file: string): boolean {
  if (ownFile === undefined) {
    const first = (new Error().stack ?? "").split("\n").find((l) => frameLocation(l) !== undefined);
    ownFile = first ? frameLocation(first)?.file : "";
  }
  if (file === ownFile) return true;
  const dist = /^(.*[\\/])development[\\/]check\.js$/.exec(ownFile ?? "");
  if (dist && file.startsWith(dist[1] as string)) return true;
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

// --- source maps: a browser's stack names the line of the code it runs, and a dev server
// such as Vite's serves TypeScript compiled, its lines moved (types and blank lines gone) ---

/** Each served file's decoded mappings (by generated line: [column, original line] pairs), or null. */
const mappingsOf = new Map<string, Array<Array<[number, number]>> | null>();
const BASE64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/** The source map's `mappings` (base64 VLQ), as generated column → original line, per generated line. */
function decodeMappings(mappings: string): Array<Array<[number, number]>> {
  const lines: Array<Array<[number, number]>> = [];
  const fields = [0, 0, 0, 0, 0]; // column, source, original line, original column, name
  for (const lineText of mappings.split(";")) {
    const segments: Array<[number, number]> = [];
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
      if (field >= 4) segments.push([fields[0] as number, fields[2] as number]);
    }
    lines.push(segments);
  }
  return lines;
}

/**
 * The original line of a position in an http(s) module whose source map is inline (a data:
 * URL, as Vite's dev server serves every transformed module), fetched once per module by a
 * synchronous request; undefined elsewhere (Node maps stacks itself where asked to).
 */
function originalLine(file: string, line: number, column: number): number | undefined {
  if (!/^https?:/.test(file) || typeof XMLHttpRequest !== "function") return undefined;
  let mappings = mappingsOf.get(file);
  if (mappings === undefined) {
    mappings = null;
    try {
      const request = new XMLHttpRequest();
      request.open("GET", file, false);
      request.send();
      const inline =
        /\/\/# sourceMappingURL=data:application\/json;(?:charset=utf-8;)?base64,([A-Za-z0-9+/=]+)\s*$/.exec(
          request.responseText,
        );
      if (inline) mappings = decodeMappings(JSON.parse(atob(inline[1] as string)).mappings);
    } catch {
      // no map: the served line stands
    }
    mappingsOf.set(file, mappings);
  }
  const segments = mappings?.[line - 1];
  if (!segments || segments.length === 0) return undefined;
  let best = segments[0] as [number, number];
  for (const segment of segments) if (segment[0] <= column - 1) best = segment;
  return best[1] + 1;
}

/** V8's extensions of Error (Chrome, Node, Deno); other engines lack them. */
const V8Error = Error as ErrorConstructor & {
  stackTraceLimit?: number;
  captureStackTrace?: (holder: object, below: AnyFunction) => void;
};

/** `file:line` of the first stack frame outside glmx below the checked function `fn`, or undefined. */
function callSite(fn: AnyFunction): string | undefined {
  const holder: { stack?: string } = {};
  const limit = V8Error.stackTraceLimit;
  V8Error.stackTraceLimit = 50;
  if (typeof V8Error.captureStackTrace === "function") V8Error.captureStackTrace(holder, fn);
  else holder.stack = new Error().stack;
  V8Error.stackTraceLimit = limit;
  for (const line of (holder.stack ?? "").split("\n")) {
    const at = frameLocation(line);
    if (at && !insideGlmx(at.file))
      return `${shorten(at.file)}:${originalLine(at.file, at.line, at.column) ?? at.line}`;
  }
  return undefined;
}

// --- reports ---

/** A mistake that makes the result meaningless: always a TypeError. */
function fail(fn: AnyFunction, title: string, problem: string): never {
  const site = callSite(fn);
  throw new TypeError(`glmx: ${title}: ${problem}${site ? `, at ${site}` : ""}`);
}

/** A NaN, ±Infinity or null result: warned once per call site, thrown or silenced as the options say. */
function report(fn: AnyFunction, title: string, problem: string): void {
  const mode = options().nonFinite ?? "warn";
  if (mode === "silent") return;
  const site = callSite(fn);
  const message = `glmx: ${title}: ${problem}${site ? `, at ${site}` : ""}`;
  if (mode === "throw") throw new Error(message);
  const key = site ?? message;
  if (warned.has(key)) return;
  warned.add(key);
  console.warn(message);
}

// --- the checks ---

/** Where a non-finite value was, for the message. */
interface Found {
  value: number;
  where: string;
}

/**
 * Checks one array argument: an array or typed array, at least `need` elements (0: any),
 * holding numbers if the function reads it (`input`; an out's old contents do not matter);
 * returns the first NaN or ±Infinity among its first `need` elements (all, for need 0) if `scan`.
 */
function checkArray(
  fn: AnyFunction,
  title: string,
  name: string,
  x: unknown,
  need: number,
  kind: string,
  f32: boolean,
  input: boolean,
  scan: boolean,
): Found | undefined {
  if (f32 ? !(x instanceof Float32Array) : !isArrayLike(x)) {
    const what = f32
      ? "a Float32Array"
      : need > 0
        ? `an array or typed array of ${need} numbers (a ${kind})`
        : "an array";
    fail(fn, title, `${name} must be ${what}, got ${describeValue(x)}`);
  }
  const a = x as ArrayLike<unknown>;
  if (a.length < need) {
    const likely = LIKELY[a.length];
    fail(fn, title, `${name} has ${a.length} elements, a ${kind} needs ${need}${likely ? ` (${likely}?)` : ""}`);
  }
  const n = need > 0 ? need : a.length;
  // A typed array holds numbers by construction; anything else is checked element by element.
  if (input && !ArrayBuffer.isView(a)) {
    for (let i = 0; i < n; i++) {
      if (typeof a[i] !== "number") fail(fn, title, `${name}[${i}] must be a number, got ${describeValue(a[i])}`);
    }
  }
  if (!scan) return undefined;
  for (let i = 0; i < n; i++) {
    const v = a[i] as number;
    if (nonFinite(v)) return { value: v, where: `argument \`${name}\`[${i}]` };
  }
  return undefined;
}

/** The first NaN or ±Infinity in an array result (its first `n` elements; all for n = 0). */
function scanResult(a: ArrayLike<unknown>, n: number, name: string): Found | undefined {
  const end = n > 0 && n < a.length ? n : a.length;
  for (let i = 0; i < end; i++) {
    const v = a[i];
    if (typeof v === "number" && nonFinite(v)) return { value: v, where: `${name}[${i}]` };
  }
  return undefined;
}

/** A parameter, parsed once from the table. */
interface ParsedParam {
  name: string;
  optional: boolean;
  /** "number", "string", "function", "object", "any", "array", "typed", "boolean" */
  type: string;
  /** array: the kind's name ("mat4", "numbers", "f32") */
  kind: string;
  need: number;
  /** written by the function (its out), scanned after the call */
  out: boolean;
  /** read by the function, scanned for NaN before the call */
  input: boolean;
  nullable: boolean;
  f32: boolean;
  /** string: the allowed values, if listed; typed: the typed-array names */
  choices: readonly string[] | undefined;
  fields: readonly string[];
}

function parse([name, kind, optional]: Param): ParsedParam {
  const p: ParsedParam = {
    name,
    optional: optional === 1,
    type: kind,
    kind,
    need: 0,
    out: false,
    input: true,
    nullable: false,
    f32: false,
    choices: undefined,
    fields: [],
  };
  const base = kind.replace(/^(out|in):/, "");
  if (base in LENGTHS || base === "numbers" || base === "f32") {
    p.type = "array";
    p.kind = base;
    p.need = LENGTHS[base] ?? 0;
    p.f32 = base === "f32";
    p.out = kind.startsWith("out:") || kind === "numbers";
    p.input = !kind.startsWith("out:");
  } else if (kind === "number|null") {
    p.type = "number";
    p.nullable = true;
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

/** Wraps one production function; `title` is `ns.name(p, q)` for the messages. */
function wrap(production: AnyFunction, title: string, entry: Entry): AnyFunction {
  const params = entry[0].map(parse);
  const required = params.filter((p) => !p.optional).length;
  const reportNull = entry[1] === 1;
  // A rest parameter (Function.length is set below): a plain array, cheaper than `arguments`.
  const checked = function (this: unknown, ...args: unknown[]): unknown {
    let inputNaN: Found | undefined;
    for (let i = 0; i < params.length; i++) {
      const p = params[i] as ParsedParam;
      const x = args[i];
      if (x === undefined && (p.optional || p.type === "any")) continue;
      if (i >= args.length || x === undefined) {
        fail(checked, title, `${p.name} is missing (${args.length} arguments given, ${required} needed)`);
      }
      let found: Found | undefined;
      if (p.type === "array") {
        found = checkArray(
          checked,
          title,
          p.name,
          x,
          p.need,
          p.kind,
          p.f32,
          p.input,
          p.input && inputNaN === undefined,
        );
      } else if (p.type === "number") {
        if (typeof x !== "number" && !(p.nullable && x === null)) {
          fail(checked, title, `${p.name} must be a number, got ${describeValue(x)}`);
        }
        if (typeof x === "number" && nonFinite(x)) found = { value: x, where: `argument \`${p.name}\`` };
      } else if (p.type === "string") {
        if (typeof x !== "string" || (p.choices && !p.choices.includes(x))) {
          const expected = p.choices ? `one of ${p.choices.map((c) => `"${c}"`).join(", ")}` : "a string";
          fail(checked, title, `${p.name} must be ${expected}, got ${describeValue(x)}`);
        }
      } else if (p.type === "typed") {
        const names = p.choices as readonly string[];
        const constructors = globalThis as unknown as Record<string, abstract new () => unknown>;
        if (!names.some((n) => typeof constructors[n] === "function" && x instanceof constructors[n])) {
          fail(checked, title, `${p.name} must be a ${names.join(" or ")}, got ${describeValue(x)}`);
        }
      } else if (p.type === "boolean") {
        if (typeof x !== "boolean") fail(checked, title, `${p.name} must be true or false, got ${describeValue(x)}`);
      } else if (p.type === "function") {
        if (typeof x !== "function") fail(checked, title, `${p.name} must be a function, got ${describeValue(x)}`);
      } else if (p.type === "object") {
        if (typeof x !== "object" || x === null)
          fail(checked, title, `${p.name} must be an object, got ${describeValue(x)}`);
        for (const field of p.fields) {
          const v = (x as Record<string, unknown>)[field];
          if (typeof v !== "number")
            fail(checked, title, `${p.name}.${field} must be a number, got ${describeValue(v)}`);
          if (found === undefined && nonFinite(v)) found = { value: v, where: `argument \`${p.name}\`.${field}` };
        }
      }
      if (inputNaN === undefined) inputNaN = found;
    }
    const result = production.apply(this, args);
    // The result: every array the function wrote, and a returned number or new array.
    let bad: Found | undefined;
    if (typeof result === "number") {
      if (nonFinite(result)) bad = { value: result, where: "the result" };
    } else if (result === null) {
      if (reportNull && options().reportNull) report(checked, title, "returned null");
      return result;
    } else if (typeof result === "object" && !args.includes(result) && isArrayLike(result)) {
      bad = scanResult(result, 0, "the result");
    }
    for (let i = 0; i < params.length && bad === undefined; i++) {
      const p = params[i] as ParsedParam;
      if (p.out && args[i] !== undefined) bad = scanResult(args[i] as ArrayLike<unknown>, p.need, p.name);
    }
    if (bad !== undefined) {
      const value = String(bad.value);
      report(
        checked,
        title,
        inputNaN
          ? `${inputNaN.value} in ${inputNaN.where}, so ${bad.where} is ${value}`
          : `${bad.where} is ${value} from finite arguments`,
      );
    }
    return result;
  };
  Object.defineProperty(checked, "length", { value: production.length });
  Object.defineProperty(checked, "name", { value: production.name });
  return checked;
}

/**
 * The checked version of each function of a production namespace that the table lists,
 * by export name. A function already wrapped under another name (an alias, or a function
 * shared with another namespace such as quat.normalize = vec4.normalize) gets the same
 * checked function, so aliases stay identical.
 * @param namespace the namespace's name in messages (`mat4`, `glMatrix`, …)
 * @param production the production module
 * @param table each function's parameters, from the declarations
 * @returns the checked functions, by name
 */
export function checkedFunctions(
  namespace: string,
  production: Record<string, unknown>,
  table: Record<string, Entry>,
): Record<string, AnyFunction> {
  const out: Record<string, AnyFunction> = {};
  for (const [name, entry] of Object.entries(table)) {
    const fn = production[name];
    if (typeof fn !== "function") throw new Error(`glmx development build: ${namespace}.${name} is not a function`);
    let checked = checkedOf.get(fn as AnyFunction);
    if (checked === undefined) {
      // An alias is named by the function it stands for (mat4.multiply, not mat4.mul), except
      // that perspectiveNO and orthoNO go by gl-matrix's documented names perspective and ortho.
      let own = production[fn.name] === fn ? fn.name : name;
      if (own.endsWith("NO") && production[own.slice(0, -2)] === fn) own = own.slice(0, -2);
      const title = `${namespace}.${own}(${entry[0].map((p) => p[0]).join(", ")})`;
      checked = wrap(fn as AnyFunction, title, entry);
      checkedOf.set(fn as AnyFunction, checked);
    }
    out[name] = checked;
  }
  return out;
}
