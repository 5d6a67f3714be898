/** WebGL2 plumbing of the GPU field sampler (gpuSampler.ts): context, programs, float targets. */
import { GpuSamplerError } from './samplerError.js';

/** A canvas for a context of the sampler's own: an OffscreenCanvas where there is one (workers). */
export function makeCanvas(): HTMLCanvasElement | OffscreenCanvas {
  if (typeof OffscreenCanvas !== 'undefined') return new OffscreenCanvas(1, 1);
  return document.createElement('canvas');
}

/** A WebGL2 context for computing, not showing: throws GpuSamplerError('webgl') without WebGL2. */
export function contextOn(canvas: HTMLCanvasElement | OffscreenCanvas): WebGL2RenderingContext {
  // Nothing is shown: no antialiasing, depth or preserved drawing buffer to pay for.
  const gl = canvas.getContext('webgl2', {
    antialias: false,
    depth: false,
    stencil: false,
    alpha: true,
    preserveDrawingBuffer: false,
  }) as WebGL2RenderingContext | null;
  if (!gl)
    throw new GpuSamplerError('webgl', 'WebGL2 is not available here, so the field cannot be sampled on the GPU.');
  return gl;
}

/** Compiles and links a program; the driver's log in a GpuSamplerError('shader') when it refuses. */
export function linkProgram(gl: WebGL2RenderingContext, vertex: string, fragment: string): WebGLProgram {
  const shader = (type: number, source: string) => {
    const s = gl.createShader(type)!;
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS))
      throw new GpuSamplerError('shader', `The GPU rejected the field shader: ${gl.getShaderInfoLog(s) ?? 'no log'}`);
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
  if (!gl.getProgramParameter(program, gl.LINK_STATUS))
    throw new GpuSamplerError(
      'shader',
      `The GPU could not link the field shader: ${gl.getProgramInfoLog(program) ?? 'no log'}`,
    );
  return program;
}

/** An RGBA32F renderbuffer behind a framebuffer, grown as draws need (never shrunk: calls repeat sizes). */
export function createTarget(gl: WebGL2RenderingContext) {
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
      if (status !== gl.FRAMEBUFFER_COMPLETE)
        throw new GpuSamplerError(
          'float-target',
          `The float render target of ${size[0]}x${size[1]} is not usable here (framebuffer status 0x${status.toString(16)}).`,
        );
    },
    dispose() {
      gl.deleteFramebuffer(framebuffer);
      gl.deleteRenderbuffer(buffer);
    },
  };
}

/** The scene's inputs a program of the sampler reads (sg_P, sg_B, sg_time), set once at link. */
export interface SceneInputs {
  params: ArrayLike<number>;
  bounds: ArrayLike<number>;
  time: number;
}

/** Links a sampler program and sets the scene's inputs and the lane count, which never change after. */
export function sceneProgram(
  gl: WebGL2RenderingContext,
  vertex: string,
  fragment: string,
  inputs: SceneInputs,
  lanes: number,
) {
  const program = linkProgram(gl, vertex, fragment);
  const at = (name: string) => gl.getUniformLocation(program, name);
  gl.useProgram(program);
  const pl = at('sg_P[0]');
  if (pl) gl.uniform4fv(pl, Float32Array.from(inputs.params));
  const bl = at('sg_B[0]');
  if (bl) gl.uniform4fv(bl, Float32Array.from(inputs.bounds));
  const tl = at('sg_time');
  if (tl) gl.uniform1f(tl, inputs.time);
  gl.uniform1i(at('sg_lanes'), lanes);
  return { program, at };
}

/** Draws the full-screen triangle into `target`'s first width x height pixels and reads them back as RGBA floats. */
export function drawAndRead(
  gl: WebGL2RenderingContext,
  target: ReturnType<typeof createTarget>,
  width: number,
  height: number,
  into: Float32Array,
): void {
  target.ensure(width, height);
  gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
  gl.viewport(0, 0, width, height);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, into);
}
