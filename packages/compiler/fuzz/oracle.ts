import { LIMITS, loadDocument, parseDocument, type Diagnostic, type Result, type SceneDocument } from '@sdfgraph/graph';
import { CATALOG, compileGraph, type CompileResult } from '@sdfgraph/compiler';
import { glslangErrors } from '../testing/glslang.js';
import type { FuzzCase, FuzzInput } from './cases.js';

/*
 * The fuzz oracle: every case is either accepted and compiles to GLSL that glslangValidator accepts, or
 * rejected with diagnostics that are readable sentences pointing into the document; never an
 * exception, never too slow, never a polluted Object.prototype.
 */

/** How runCase runs one case. */
export interface CaseOptions {
  /** Run glslangValidator on the webgl2 shader of an accepted case (about 50 ms). */
  glslang: boolean;
  /** Compile with baked values instead of uniforms. */
  bake: boolean;
  /** Longest a case may take (validation and compilation, not glslang). */
  limitMs: number;
}

/** The outcome of one case. */
export interface CaseReport {
  fault: string;
  note: string;
  accepted: boolean;
  /** The slowest single call (parse or load, compile). */
  ms: number;
  glslang: boolean;
  /** Empty when the case passed. */
  problems: string[];
}

const NO_RAW = Symbol('unparsable');

/** Runs one case through parseDocument / loadDocument and compileGraph and checks every outcome. */
export function runCase(c: FuzzCase, options: CaseOptions): CaseReport {
  const problems: string[] = [];
  const protoBefore = Object.getOwnPropertyNames(Object.prototype).join();
  let loaded: Result<SceneDocument> | undefined;
  let compiled: CompileResult | undefined;
  let direct: CompileResult | undefined;
  // Each call is timed on its own: an object case makes three (load, compile it, compile what loaded).
  // A call over the limit is timed once more and the faster run counts: the calls are pure, a blowup is
  // slow every time, and on a shared machine one run can lose the CPU for a while.
  let ms = 0;
  const timed = <T>(stage: string, run: () => T): T => {
    const time = () => {
      const start = performance.now();
      const result = run();
      return { result, took: performance.now() - start };
    };
    let { result, took } = time();
    if (took > options.limitMs)
      ({ result, took } = [{ result, took }, time()].reduce((a, b) => (b.took < a.took ? b : a)));
    ms = Math.max(ms, took);
    if (took > options.limitMs) problems.push(`${stage} took ${Math.round(took)} ms (limit ${options.limitMs} ms)`);
    return result;
  };
  const compile = (stage: string, v: unknown) =>
    timed(stage, () => compileGraph(v, { target: 'webgl2', bake: options.bake }));
  try {
    if (c.input.type === 'object') {
      const value = c.input.value;
      loaded = timed('loadDocument', () => loadDocument(value, CATALOG));
      direct = compile('compileGraph(object)', value);
    } else {
      const file = c.input.type === 'text' ? c.input.text : c.input.bytes;
      loaded = timed('parseDocument', () => parseDocument(file, CATALOG));
    }
    if (loaded.ok) compiled = compile('compileGraph', loaded.value);
  } catch (e) {
    problems.push(`threw ${describeError(e)}`);
  }

  const raw = c.throwsOnRead ? undefined : rawValue(c.input);
  const check = (stage: string, diags: readonly Diagnostic[], mustFail: boolean) => {
    if (mustFail && !diags.some((d) => d.severity === 'error'))
      problems.push(`${stage} failed without an error diagnostic`);
    if (diags.length > LIMITS.diagnostics + 1)
      problems.push(`${stage} listed ${diags.length} diagnostics (cap ${LIMITS.diagnostics})`);
    for (const d of diags.slice(0, 20)) {
      for (const p of diagnosticProblems(d, raw, c.input.type))
        problems.push(`${stage}: ${p}: ${JSON.stringify(d).slice(0, 300)}`);
      if (d.code === 'unreadable' && !c.throwsOnRead)
        problems.push(`${stage}: "unreadable" for plain data: ${d.message}`);
    }
  };
  if (loaded)
    check(
      c.input.type === 'object' ? 'loadDocument' : 'parseDocument',
      loaded.ok ? loaded.warnings : loaded.errors,
      !loaded.ok,
    );
  if (compiled) check('compileGraph', compiled.diagnostics, !compiled.ok);
  if (direct) check('compileGraph(object)', direct.diagnostics, !direct.ok);
  if (compiled && direct && compiled.ok !== direct.ok)
    problems.push(
      `compileGraph(value) ${direct.ok ? 'accepts' : 'rejects'} what compileGraph(loadDocument(value)) ${compiled.ok ? 'accepts' : 'rejects'}`,
    );

  const accepted = compiled?.ok === true;
  let glslang = false;
  if (compiled?.ok) {
    if (!compiled.code.startsWith('#version 300 es') || !compiled.code.includes('float sdScene(vec3 p)'))
      problems.push('accepted, but the webgl2 code is not a full shader');
    else if (options.glslang) {
      glslang = true;
      const err = glslangErrors(compiled.code);
      if (err) problems.push(`glslangValidator rejects the webgl2 shader: ${err.slice(0, 400)}`);
    }
  }
  if (c.expect) {
    const errors = [...(loaded && !loaded.ok ? loaded.errors : []), ...(compiled?.diagnostics ?? [])].filter(
      (d) => d.severity === 'error',
    );
    if (c.expect.ok !== accepted)
      problems.push(
        `expected ${c.expect.ok ? 'acceptance' : 'rejection'}, got ${accepted ? 'acceptance' : `rejection: ${errors[0]?.message ?? '(no diagnostic)'}`}`,
      );
    else if (c.expect.message && !errors.some((d) => d.message.includes(c.expect!.message!)))
      problems.push(`expected a diagnostic saying "${c.expect.message}", got: ${errors[0]?.message ?? '(none)'}`);
  }
  if (
    Object.getOwnPropertyNames(Object.prototype).join() !== protoBefore ||
    ({} as Record<string, unknown>).polluted !== undefined
  )
    problems.push('Object.prototype was changed');
  return { fault: c.fault, note: c.note, accepted, ms, glslang, problems };
}

function describeError(e: unknown): string {
  if (!(e instanceof Error)) return String(e);
  return `${e.name}: ${e.message.slice(0, 200)} ${(e.stack ?? '')
    .split('\n')
    .slice(1, 5)
    .map((l) => l.trim())
    .join(' | ')}`;
}

/** The value a diagnostic path refers to: the object itself, or the file parsed as JSON (NO_RAW when it is not JSON). */
function rawValue(input: FuzzInput): unknown {
  if (input.type === 'object') return input.value;
  try {
    const text = input.type === 'text' ? input.text : new TextDecoder('utf-8', { fatal: true }).decode(input.bytes);
    return JSON.parse(text.replace(/^\uFEFF/, ''));
  } catch {
    return NO_RAW;
  }
}

/** Phrases that mean a message was not written for a user (zod or JS leaking through). */
const JARGON = new RegExp(
  [
    /Invalid input|Invalid key|Invalid option|Invalid element|Too big|Too small|received|\[object |undefined/,
    /(?<!found )\bNaN\b(?! or Infinity)|function |Error:|\bat [\w.]+ \(| a (object|array|int|record)\b/,
  ]
    .map((part) => part.source)
    .join('|'),
);

/** What is wrong with one diagnostic (empty when nothing is). `raw` is the document, undefined when its paths cannot be checked. */
export function diagnosticProblems(d: Diagnostic, raw: unknown, inputType: FuzzInput['type']): string[] {
  const out: string[] = [];
  const { message: msg, path } = d;
  if (typeof msg !== 'string' || typeof path !== 'string' || typeof d.code !== 'string')
    return ['a field of the diagnostic is not a string'];
  if (d.severity !== 'error' && d.severity !== 'warning') out.push(`severity ${String(d.severity)}`);
  if (msg.length < 10 || msg.length > 400) out.push(`message of ${msg.length} characters`);
  if (!/^[A-Z"(]/.test(msg) && !msg.startsWith(path)) out.push('message does not start a sentence');
  if (!msg.endsWith('.')) out.push('message does not end with a full stop');
  // eslint-disable-next-line no-control-regex -- control characters are exactly what this check looks for
  if (/[\u0000-\u001f\u007f-\u009f]/.test(msg) || /[\u0000-\u001f]/.test(path))
    out.push('control characters in the message or path');
  // Quoted text comes from the file (a JSON error quotes it), so only the words around it are checked.
  const words = msg.replace(/"(?:[^"\\]|\\.)*"|'[^']*'/g, '""');
  if (JARGON.test(words)) out.push(`jargon in the message (${JARGON.exec(words)![0]})`);
  if (path.length > 300) out.push(`path of ${path.length} characters`);
  else if (path === '(file)') {
    if (inputType === 'object') out.push('path (file) for a value that is no file');
  } else if (path !== '(document)' && raw !== undefined) {
    if (raw === NO_RAW) out.push(`path ${path} in a file that is not JSON`);
    else if (!pathResolves(raw, path)) out.push(`path ${path} does not point into the document`);
  }
  return out;
}

/** Splits `nodes[3].params.radius` or `render["a b"]` into segments; null when it is not such a path. */
export function parsePath(path: string): (string | number)[] | null {
  const segments: (string | number)[] = [];
  const token = /\.?([A-Za-z_$][A-Za-z0-9_$-]*)|\[(\d+)\]|\[("(?:[^"\\]|\\.)*")\]/y;
  for (let at = 0; at < path.length;) {
    token.lastIndex = at;
    const m = token.exec(path);
    if (!m || (at === 0 && m[0].startsWith('.'))) return null;
    segments.push(m[1] ?? (m[2] !== undefined ? Number(m[2]) : (JSON.parse(m[3]) as string)));
    at = token.lastIndex;
  }
  return segments;
}

/** Whether every segment but the last exists, and the last exists or names a field of an object (a missing field). */
function pathResolves(raw: unknown, path: string): boolean {
  const segments = parsePath(path);
  if (!segments || segments.length === 0) return false;
  let v: unknown = raw;
  for (let i = 0; i < segments.length; i++) {
    if (v === null || typeof v !== 'object') return false;
    const key = segments[i];
    const has = Object.prototype.hasOwnProperty.call(v, key);
    if (i === segments.length - 1) return has || (typeof key === 'string' && !Array.isArray(v));
    if (!has) return false;
    v = (v as Record<string | number, unknown>)[key];
  }
  return true;
}
