/**
 * A field sampler on the GPU for mesh export: the scene's distance function (the compiler's scene
 * GLSL) drawn into a float render target, a stack of z-slices per draw, read back with readPixels.
 * Raw WebGL2 (no three.js), so it runs in a worker on an OffscreenCanvas, on a page, and in the
 * CLI's headless Chromium alike. Structurally a `FieldSampler` of @sdfgraph/mesh (the renderer does
 * not depend on that package).
 */
import { compileGraph } from '@sdfgraph/compiler';
import type { SceneDocument } from '@sdfgraph/graph';
import { fieldFragmentShader, FIELD_VERTEX_SHADER, LANES } from './fieldShader.js';

export type Vec3 = [number, number, number];

/** What the sampler's shader needs: the scene GLSL and the values of its inputs. */
export interface GpuFieldInput {
  /** The compiler's `sceneCode` (defines sdScene, and sdObjects where a ground plane is split off). */
  sceneCode: string;
  /** `sg_P` contents (PackedUniforms.params). */
  params: ArrayLike<number>;
  /** `sg_B` contents (PackedUniforms.bounds). */
  bounds: ArrayLike<number>;
  time: number;
  /** Sample sdObjects (the scene without its split-off ground plane) instead of sdScene. */
  objectsOnly: boolean;
}

/** Where the sampler draws: a WebGL2 context, or a canvas to make one on (an OffscreenCanvas by default). */
export interface GpuSamplerOptions {
  gl?: WebGL2RenderingContext;
  canvas?: HTMLCanvasElement | OffscreenCanvas;
  /** Most samples computed by one draw (default 2^20): bounds each GPU submission on slow GPUs. */
  samplesPerDraw?: number;
}

/** Why there is no GPU sampler, or why a sample failed. */
export class GpuSamplerError extends Error {
  constructor(
    readonly code: 'webgl' | 'float-target' | 'shader' | 'invalid' | 'context-lost',
    message: string,
  ) {
    super(message);
    this.name = 'GpuSamplerError';
  }
}

/** A FieldSampler whose samples come from the GPU. */
export interface GpuFieldSampler {
  /**
   * Distances on the grid origin + step * (i, j, k), 0 <= i, j, k < n, written to `out` with x
   * fastest, then y, then z (out.length >= n[0] * n[1] * n[2]).
   */
  sample(origin: Vec3, step: number, n: Vec3, out: Float32Array): void;
  /** How many draws (and readbacks) the sampler has made: for tests and the benchmark. */
  readonly draws: number;
  /** Frees the program and render target (and loses the context it made itself). */
  dispose(): void;
}

/**
 * The sampler's input for a document at a time: its scene GLSL and packed uniforms. The objects alone
 * where the compiler splits off a ground plane (a printed model has no floor), unless `objectsOnly`
 * says otherwise. Throws GpuSamplerError('invalid') with the compiler's first message when the
 * document does not compile.
 */
export function gpuFieldInput(doc: SceneDocument, options: { time?: number; objectsOnly?: boolean } = {}): GpuFieldInput {
  const result = compileGraph(doc, { target: 'snippet' });
  if (!result.ok) {
    const first = result.diagnostics.find((d) => d.severity === 'error');
    throw new GpuSamplerError('invalid', `The scene does not compile: ${first ? `${first.path}: ${first.message}` : 'unknown problem'}`);
  }
  const time = options.time ?? 0;
  const packed = result.packUniforms(doc, time);
  const hasGround = result.sceneCode.includes('float sdObjects(vec3 p)');
  return { sceneCode: result.sceneCode, params: packed.params, bounds: packed.bounds, time, objectsOnly: hasGround && (options.objectsOnly ?? true) };
}

/**
 * Makes a GPU sampler for a document (see gpuFieldInput) or a prepared input. Throws GpuSamplerError
 * when WebGL2 or float render targets are missing, or the driver rejects the shader.
 *
 * @example
 * const sampler = createGpuSampler(doc, {}, { time: 0 });
 * const out = new Float32Array(33 ** 3);
 * sampler.sample([-1, -1, -1], 2 / 32, [33, 33, 33], out);
 */
export function createGpuSampler(scene: SceneDocument | GpuFieldInput, options: GpuSamplerOptions = {}, field: { time?: number; objectsOnly?: boolean } = {}): GpuFieldSampler {
  const input = 'sceneCode' in scene ? scene : gpuFieldInput(scene, field);
  const owned = !options.gl;
  const gl = options.gl ?? contextOn(options.canvas ?? makeCanvas());
  if (!gl.getExtension('EXT_color_buffer_float')) throw new GpuSamplerError('float-target', 'This browser cannot render to float targets (EXT_color_buffer_float), which the GPU mesh sampler needs.');
  const program = linkProgram(gl, FIELD_VERTEX_SHADER, fieldFragmentShader(input.sceneCode, input.objectsOnly));
  const at = (name: string) => gl.getUniformLocation(program, name);
  const loc = { origin: at('sg_gridOrigin'), step: at('sg_gridStep'), grid: at('sg_grid'), lanes: at('sg_lanes') };
  gl.useProgram(program);
  // The scene's inputs do not change between calls: set them once.
  const pl = at('sg_P[0]');
  if (pl) gl.uniform4fv(pl, Float32Array.from(input.params));
  const bl = at('sg_B[0]');
  if (bl) gl.uniform4fv(bl, Float32Array.from(input.bounds));
  const tl = at('sg_time');
  if (tl) gl.uniform1f(tl, input.time);
  gl.uniform1i(loc.lanes, LANES);

  const target = createTarget(gl);
  const maxRows = Math.min(gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number, (gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array)[1]);
  const budget = options.samplesPerDraw ?? 1 << 20;
  let draws = 0;
  let scratch = new Float32Array(0);

  const sample = (origin: Vec3, step: number, n: Vec3, out: Float32Array) => {
    const [nx, ny, nz] = n;
    if (![nx, ny, nz].every((v) => Number.isInteger(v) && v > 0) || !(step > 0) || out.length < nx * ny * nz) {
      throw new GpuSamplerError('invalid', `Bad sample grid: n = ${n.join('x')}, step ${step}, output of ${out.length} values.`);
    }
    if (gl.isContextLost()) throw new GpuSamplerError('context-lost', 'The GPU context was lost while sampling the field.');
    // Each pixel holds LANES neighbouring x samples (RGBA), each row one y of one slice.
    const width = Math.ceil(nx / LANES);
    if (ny > maxRows) throw new GpuSamplerError('invalid', `A slice of ${ny} rows exceeds this GPU's render target height (${maxRows}).`);
    const slicesPerDraw = Math.max(1, Math.min(nz, Math.floor(maxRows / ny), Math.floor(budget / (width * LANES * ny))));
    const direct = width * LANES === nx;
    gl.useProgram(program);
    gl.uniform3f(loc.origin, origin[0], origin[1], origin[2]);
    gl.uniform1f(loc.step, step);
    for (let z0 = 0; z0 < nz; z0 += slicesPerDraw) {
      const slices = Math.min(slicesPerDraw, nz - z0);
      const rows = slices * ny;
      target.ensure(width, rows);
      gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
      gl.viewport(0, 0, width, rows);
      gl.uniform3i(loc.grid, nx, ny, z0);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      draws++;
      const count = width * LANES * rows;
      const start = z0 * nx * ny;
      // Rows of exactly nx values land in `out` as they are; otherwise through a scratch buffer.
      if (direct) {
        gl.readPixels(0, 0, width, rows, gl.RGBA, gl.FLOAT, out.subarray(start, start + count));
      } else {
        if (scratch.length < count) scratch = new Float32Array(count);
        gl.readPixels(0, 0, width, rows, gl.RGBA, gl.FLOAT, scratch.subarray(0, count));
        for (let r = 0; r < rows; r++) out.set(scratch.subarray(r * width * LANES, r * width * LANES + nx), start + r * nx);
      }
    }
    if (gl.isContextLost()) throw new GpuSamplerError('context-lost', 'The GPU context was lost while sampling the field.');
  };

  return {
    sample,
    get draws() {
      return draws;
    },
    dispose() {
      target.dispose();
      gl.deleteProgram(program);
      if (owned) gl.getExtension('WEBGL_lose_context')?.loseContext();
    },
  };
}

function makeCanvas(): HTMLCanvasElement | OffscreenCanvas {
  if (typeof OffscreenCanvas !== 'undefined') return new OffscreenCanvas(1, 1);
  return document.createElement('canvas');
}

function contextOn(canvas: HTMLCanvasElement | OffscreenCanvas): WebGL2RenderingContext {
  // Nothing is shown: no antialiasing, depth or preserved drawing buffer to pay for.
  const gl = canvas.getContext('webgl2', { antialias: false, depth: false, stencil: false, alpha: true, preserveDrawingBuffer: false }) as WebGL2RenderingContext | null;
  if (!gl) throw new GpuSamplerError('webgl', 'WebGL2 is not available here, so the field cannot be sampled on the GPU.');
  return gl;
}

function linkProgram(gl: WebGL2RenderingContext, vertex: string, fragment: string): WebGLProgram {
  const shader = (type: number, source: string) => {
    const s = gl.createShader(type)!;
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new GpuSamplerError('shader', `The GPU rejected the field shader: ${gl.getShaderInfoLog(s) ?? 'no log'}`);
    return s;
  };
  const program = gl.createProgram()!;
  const vs = shader(gl.VERTEX_SHADER, vertex);
  const fs = shader(gl.FRAGMENT_SHADER, fragment);
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.linkProgram(program);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new GpuSamplerError('shader', `The GPU could not link the field shader: ${gl.getProgramInfoLog(program) ?? 'no log'}`);
  return program;
}

/** An RGBA32F renderbuffer behind a framebuffer, grown as draws need (never shrunk: calls repeat sizes). */
function createTarget(gl: WebGL2RenderingContext) {
  const framebuffer = gl.createFramebuffer()!;
  const buffer = gl.createRenderbuffer()!;
  let size: [number, number] = [0, 0];
  return {
    framebuffer,
    ensure(width: number, height: number) {
      if (width <= size[0] && height <= size[1]) return;
      size = [Math.max(width, size[0]), Math.max(height, size[1])];
      gl.bindRenderbuffer(gl.RENDERBUFFER, buffer);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA32F, size[0], size[1]);
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, buffer);
      const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
      if (status !== gl.FRAMEBUFFER_COMPLETE) throw new GpuSamplerError('float-target', `The float render target of ${size[0]}x${size[1]} is not usable here (framebuffer status 0x${status.toString(16)}).`);
    },
    dispose() {
      gl.deleteFramebuffer(framebuffer);
      gl.deleteRenderbuffer(buffer);
    },
  };
}
