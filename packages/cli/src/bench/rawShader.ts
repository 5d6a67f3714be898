import type { Page } from 'playwright-core';
import type { Rgba } from './stats.js';

/**
 * Shadertoy-style shaders (a `mainImage`) drawn in the harness page on a WebGL2 canvas of their own,
 * next to the renderer's: the shadertoy export and the hand-written references of bench/reference/.
 * Timed like the renderer's frames (page.ts): each frame drawn and finished by a one-pixel readPixels.
 */

/**
 * The WebGL2 wrapper a Shadertoy Image shader needs outside Shadertoy: its inputs as uniforms
 * (iResolution, iTime, iFrame; the harness sets them to the size, 0 and 0) and a `main` that calls
 * `mainImage`. `nonce` makes the program text unique, so that no cache of the browser or the driver
 * can answer a compile that a benchmark round measures: a branch on iTime against -1 - nonce, never
 * taken (iTime is 0), which every compiler must keep as a comparison with that constant.
 */
export function shadertoyWebgl2(source: string, nonce = 0): string {
  return [
    '#version 300 es',
    'precision highp float;',
    'precision highp int;',
    'uniform vec3 iResolution;',
    'uniform float iTime;',
    'uniform int iFrame;',
    'out vec4 sg_shadertoyColor;',
    source,
    'void main() {',
    '  vec4 color;',
    '  mainImage(color, gl_FragCoord.xy);',
    `  sg_shadertoyColor = iTime < ${(-1 - nonce).toFixed(1)} ? vec4(0.0) : color;`,
    '}',
    '',
  ].join('\n');
}

/** The vertex shader: one triangle that covers the viewport, from gl_VertexID (no buffers). */
const VERTEX =
  '#version 300 es\nvoid main() {\n  vec2 p = vec2(float((gl_VertexID & 1) << 2) - 1.0, float((gl_VertexID & 2) ' +
  '<< 1) - 1.0);\n  gl_Position = vec4(p, 0.0, 1.0);\n}\n';

/** A new program's first frame (compile, link, the driver's pipeline, draw, finish) and the same frame again, ms. */
export interface FirstFrame {
  firstMs: number;
  againMs: number;
}

/** The few WebGL2 calls used here (the CLI is compiled without the DOM library). */
interface Gl2 {
  readonly VERTEX_SHADER: number;
  readonly FRAGMENT_SHADER: number;
  readonly COMPILE_STATUS: number;
  readonly LINK_STATUS: number;
  readonly TRIANGLES: number;
  readonly RGBA: number;
  readonly UNSIGNED_BYTE: number;
  createShader(type: number): object;
  shaderSource(s: object, src: string): void;
  compileShader(s: object): void;
  getShaderParameter(s: object, p: number): unknown;
  getShaderInfoLog(s: object): string | null;
  createProgram(): object;
  attachShader(p: object, s: object): void;
  linkProgram(p: object): void;
  getProgramParameter(p: object, q: number): unknown;
  getProgramInfoLog(p: object): string | null;
  deleteShader(s: object): void;
  deleteProgram(p: object): void;
  useProgram(p: object | null): void;
  getUniformLocation(p: object, name: string): object | null;
  uniform3f(l: object | null, x: number, y: number, z: number): void;
  uniform1f(l: object | null, x: number): void;
  uniform1i(l: object | null, x: number): void;
  viewport(x: number, y: number, w: number, h: number): void;
  drawArrays(mode: number, first: number, count: number): void;
  readPixels(x: number, y: number, w: number, h: number, format: number, type: number, out: Uint8Array): void;
}
interface RawState {
  gl: Gl2;
  canvas: { width: number; height: number };
  program: object | null;
}
interface RawWindow {
  sgRaw?: RawState;
  document: {
    createElement(tag: 'canvas'): {
      width: number;
      height: number;
      getContext(kind: 'webgl2', attrs: object): Gl2 | null;
    };
  };
}

/**
 * Compiles `fragment` (a full WebGL2 fragment shader) on the page's raw canvas at `size` and draws
 * its first frame, then the same frame again; throws with the driver's log if it does not compile.
 */
export async function rawFirstFrame(page: Page, fragment: string, size: [number, number]): Promise<FirstFrame> {
  return page.evaluate(
    ({ fragment, vertex, size }) => {
      const w = globalThis as unknown as RawWindow;
      if (!w.sgRaw) {
        const canvas = w.document.createElement('canvas');
        const gl = canvas.getContext('webgl2', { antialias: false, depth: false, preserveDrawingBuffer: false });
        if (!gl) throw new Error('WebGL2 is unavailable for the raw shader canvas');
        w.sgRaw = { gl, canvas, program: null };
      }
      const s = w.sgRaw;
      const gl = s.gl;
      if (s.program) gl.deleteProgram(s.program);
      s.program = null;
      s.canvas.width = size[0];
      s.canvas.height = size[1];
      const one = new Uint8Array(4);
      const draw = () => {
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one);
      };
      const t0 = performance.now();
      const shader = (type: number, src: string) => {
        const sh = gl.createShader(type);
        gl.shaderSource(sh, src);
        gl.compileShader(sh);
        if (!gl.getShaderParameter(sh, gl.COMPILE_STATUS))
          throw new Error(`shader compile failed: ${gl.getShaderInfoLog(sh)}`);
        return sh;
      };
      const vs = shader(gl.VERTEX_SHADER, vertex);
      const fs = shader(gl.FRAGMENT_SHADER, fragment);
      const program = gl.createProgram();
      gl.attachShader(program, vs);
      gl.attachShader(program, fs);
      gl.linkProgram(program);
      gl.deleteShader(vs);
      gl.deleteShader(fs);
      if (!gl.getProgramParameter(program, gl.LINK_STATUS))
        throw new Error(`program link failed: ${gl.getProgramInfoLog(program)}`);
      s.program = program;
      gl.useProgram(program);
      gl.uniform3f(gl.getUniformLocation(program, 'iResolution'), size[0], size[1], 1);
      gl.uniform1f(gl.getUniformLocation(program, 'iTime'), 0);
      gl.uniform1i(gl.getUniformLocation(program, 'iFrame'), 0);
      gl.viewport(0, 0, size[0], size[1]);
      draw();
      const firstMs = performance.now() - t0;
      const t1 = performance.now();
      draw();
      return { firstMs, againMs: performance.now() - t1 };
    },
    { fragment, vertex: VERTEX, size },
  );
}

/** Times `frames` frames of the raw canvas's program (after rawFirstFrame): each draw finished by a one-pixel read. */
export async function rawTimeFrames(page: Page, frames: number): Promise<number[]> {
  return page.evaluate((n) => {
    const s = (globalThis as unknown as RawWindow).sgRaw;
    if (!s?.program) throw new Error('rawFirstFrame first');
    const gl = s.gl;
    const one = new Uint8Array(4);
    const out: number[] = [];
    for (let i = 0; i < n; i++) {
      const t0 = performance.now();
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, one);
      out.push(performance.now() - t0);
    }
    return out;
  }, frames);
}

/** Draws the raw canvas's program once more and reads the whole image (RGBA, top row first, as the harness returns). */
export async function rawImage(page: Page): Promise<Rgba> {
  const r = await page.evaluate(() => {
    const s = (globalThis as unknown as RawWindow).sgRaw;
    if (!s?.program) throw new Error('rawFirstFrame first');
    const gl = s.gl;
    const { width, height } = s.canvas;
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    const px = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, px);
    // GL's rows run bottom up; the harness's images top down.
    const flipped = new Uint8Array(px.length);
    const row = width * 4;
    for (let y = 0; y < height; y++) flipped.set(px.subarray((height - 1 - y) * row, (height - y) * row), y * row);
    let bin = '';
    for (let i = 0; i < flipped.length; i += 0x8000) bin += String.fromCharCode(...flipped.subarray(i, i + 0x8000));
    return { width, height, pixels: btoa(bin) };
  });
  return { width: r.width, height: r.height, data: new Uint8Array(Buffer.from(r.pixels, 'base64')) };
}
