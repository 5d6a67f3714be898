/**
 * A field sampler on the GPU for mesh export: the scene's distance function (the compiler's scene
 * GLSL) drawn into a float render target, a stack of z-slices per draw, read back with readPixels.
 * Raw WebGL2 (no three.js), so it runs in a worker on an OffscreenCanvas, on a page, and in the
 * CLI's headless Chromium alike. Structurally a `FieldSampler` of @sdfgraph/mesh (the renderer does
 * not depend on that package).
 */
import { compileGraph } from '@sdfgraph/compiler';
import type { SceneDocument } from '@sdfgraph/graph';
import {
  fieldFragmentShader,
  FIELD_VERTEX_SHADER,
  LANES,
  pointsFragmentShader,
  POINTS_PER_ROW,
} from './fieldShader.js';
import { GpuSamplerError } from './samplerError.js';
import { contextOn, createTarget, drawAndRead, makeCanvas, sceneProgram } from './webgl.js';

export { GpuSamplerError };

/** A point or grid size (x, y, z). */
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

/** A FieldSampler whose samples come from the GPU. */
export interface GpuFieldSampler {
  /**
   * Distances on the grid origin + step * (i, j, k), 0 <= i, j, k < n, written to `out` with x
   * fastest, then y, then z (out.length >= n[0] * n[1] * n[2]).
   */
  sample(origin: Vec3, step: number, n: Vec3, out: Float32Array): void;
  /** Distances at scattered points: out[i] at (points[3i], points[3i+1], points[3i+2]), taken as float32. */
  samplePoints(points: Float64Array, out: Float64Array): void;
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
export function gpuFieldInput(
  doc: SceneDocument,
  options: { time?: number; objectsOnly?: boolean } = {},
): GpuFieldInput {
  const result = compileGraph(doc, { target: 'snippet' });
  if (!result.ok) {
    const first = result.diagnostics.find((d) => d.severity === 'error');
    throw new GpuSamplerError(
      'invalid',
      `The scene does not compile: ${first ? `${first.path}: ${first.message}` : 'unknown problem'}`,
    );
  }
  const time = options.time ?? 0;
  const packed = result.packUniforms(doc, time);
  const hasGround = result.sceneCode.includes('float sdObjects(vec3 p)');
  return {
    sceneCode: result.sceneCode,
    params: packed.params,
    bounds: packed.bounds,
    time,
    objectsOnly: hasGround && (options.objectsOnly ?? true),
  };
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
export function createGpuSampler(
  scene: SceneDocument | GpuFieldInput,
  options: GpuSamplerOptions = {},
  field: { time?: number; objectsOnly?: boolean } = {},
): GpuFieldSampler {
  const input = 'sceneCode' in scene ? scene : gpuFieldInput(scene, field);
  const owned = !options.gl;
  const gl = options.gl ?? contextOn(options.canvas ?? makeCanvas());
  if (!gl.getExtension('EXT_color_buffer_float'))
    throw new GpuSamplerError(
      'float-target',
      'This browser cannot render to float targets (EXT_color_buffer_float), which the GPU mesh sampler needs.',
    );
  const grid = sceneProgram(
    gl,
    FIELD_VERTEX_SHADER,
    fieldFragmentShader(input.sceneCode, input.objectsOnly),
    input,
    LANES,
  );
  const loc = { origin: grid.at('sg_gridOrigin'), step: grid.at('sg_gridStep'), grid: grid.at('sg_grid') };
  // Linked on the first call: a mesher may never ask for scattered points.
  let points: { program: WebGLProgram; texture: WebGLTexture } | null = null;
  const target = createTarget(gl);
  const maxRows = Math.min(
    gl.getParameter(gl.MAX_RENDERBUFFER_SIZE) as number,
    (gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array)[1],
  );
  const budget = options.samplesPerDraw ?? 1 << 20;
  let draws = 0;
  let scratch = new Float32Array(0);
  const alive = () => {
    if (gl.isContextLost())
      throw new GpuSamplerError('context-lost', 'The GPU context was lost while sampling the field.');
  };

  const sample = (origin: Vec3, step: number, n: Vec3, out: Float32Array) => {
    const [nx, ny, nz] = n;
    if (![nx, ny, nz].every((v) => Number.isInteger(v) && v > 0) || !(step > 0) || out.length < nx * ny * nz) {
      throw new GpuSamplerError(
        'invalid',
        `Bad sample grid: n = ${n.join('x')}, step ${step}, output of ${out.length} values.`,
      );
    }
    alive();
    // Each pixel holds LANES neighbouring x samples (RGBA), each row one y of one slice.
    const width = Math.ceil(nx / LANES);
    if (ny > maxRows)
      throw new GpuSamplerError(
        'invalid',
        `A slice of ${ny} rows exceeds this GPU's render target height (${maxRows}).`,
      );
    const slicesPerDraw = Math.max(
      1,
      Math.min(nz, Math.floor(maxRows / ny), Math.floor(budget / (width * LANES * ny))),
    );
    const direct = width * LANES === nx;
    gl.useProgram(grid.program);
    gl.uniform3f(loc.origin, origin[0], origin[1], origin[2]);
    gl.uniform1f(loc.step, step);
    for (let z0 = 0; z0 < nz; z0 += slicesPerDraw) {
      const rows = Math.min(slicesPerDraw, nz - z0) * ny;
      const count = width * LANES * rows;
      const start = z0 * nx * ny;
      gl.uniform3i(loc.grid, nx, ny, z0);
      // Rows of exactly nx values land in `out` as they are; otherwise through a scratch buffer.
      if (direct) drawAndRead(gl, target, width, rows, out.subarray(start, start + count));
      else {
        if (scratch.length < count) scratch = new Float32Array(count);
        drawAndRead(gl, target, width, rows, scratch.subarray(0, count));
        for (let r = 0; r < rows; r++)
          out.set(scratch.subarray(r * width * LANES, r * width * LANES + nx), start + r * nx);
      }
      draws++;
    }
    alive();
  };

  const samplePoints = (xyz: Float64Array, out: Float64Array) => {
    const count = Math.floor(xyz.length / 3);
    if (out.length < count) throw new GpuSamplerError('invalid', `Output of ${out.length} values for ${count} points.`);
    if (count === 0) return;
    alive();
    if (!points) {
      const p = sceneProgram(
        gl,
        FIELD_VERTEX_SHADER,
        pointsFragmentShader(input.sceneCode, input.objectsOnly),
        input,
        LANES,
      );
      gl.uniform1i(p.at('sg_points'), 0);
      points = { program: p.program, texture: gl.createTexture()! };
    }
    const rowsPerDraw = Math.max(1, Math.min(maxRows, Math.floor(budget / POINTS_PER_ROW)));
    const width = POINTS_PER_ROW / LANES;
    gl.useProgram(points.program);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, points.texture);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    for (let first = 0; first < count; first += rowsPerDraw * POINTS_PER_ROW) {
      const n = Math.min(count - first, rowsPerDraw * POINTS_PER_ROW);
      const rows = Math.ceil(n / POINTS_PER_ROW);
      const texels = new Float32Array(rows * POINTS_PER_ROW * 4);
      for (let i = 0; i < n; i++)
        texels.set([xyz[3 * (first + i)], xyz[3 * (first + i) + 1], xyz[3 * (first + i) + 2]], 4 * i);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, POINTS_PER_ROW, rows, 0, gl.RGBA, gl.FLOAT, texels);
      if (scratch.length < rows * POINTS_PER_ROW) scratch = new Float32Array(rows * POINTS_PER_ROW);
      drawAndRead(gl, target, width, rows, scratch.subarray(0, rows * POINTS_PER_ROW));
      for (let i = 0; i < n; i++) out[first + i] = scratch[i];
      draws++;
    }
    alive();
  };

  return {
    sample,
    samplePoints,
    get draws() {
      return draws;
    },
    dispose() {
      target.dispose();
      gl.deleteProgram(grid.program);
      if (points) {
        gl.deleteProgram(points.program);
        gl.deleteTexture(points.texture);
      }
      if (owned) gl.getExtension('WEBGL_lose_context')?.loseContext();
    },
  };
}
