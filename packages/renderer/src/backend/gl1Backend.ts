import { readCanvas, waitForCanvas } from './readCanvas.js';
import { GpuTimer } from './gpuTimer.js';
import { blockingFence } from './fence.js';
import type {
  Backend,
  BackendProgram,
  CompileOutcome,
  DrawSize,
  GpuFence,
  PendingCompile,
  Pixels,
  Rect,
  UniformValue,
  UniformValues,
} from './types.js';

/** KHR_parallel_shader_compile's one enum. */
const COMPLETION_STATUS_KHR = 0x91b1;

const QUAD_VERTEX = 'attribute vec2 position;\nvoid main() { gl_Position = vec4(position, 0.0, 1.0); }\n';
const PRESENT_FRAGMENT = `precision mediump float;
uniform sampler2D sg_accum;
uniform vec2 sg_uvScale;
uniform vec2 sg_canvasSize;
void main() { gl_FragColor = vec4(texture2D(sg_accum, gl_FragCoord.xy / sg_canvasSize * sg_uvScale).rgb, 1.0); }
`;

interface Gl1Program extends BackendProgram {
  program: WebGLProgram;
  uniforms: { name: string; type: number; size: number; location: WebGLUniformLocation }[];
  /** The source, kept to rebuild after a context restore. */
  code: string;
}

interface Gl1Pending extends PendingCompile {
  program: WebGLProgram;
  vs: WebGLShader;
  fs: WebGLShader;
}

/** One accumulation buffer: a texture and the framebuffer drawing into it. */
interface Target {
  texture: WebGLTexture;
  framebuffer: WebGLFramebuffer;
}

/**
 * WebGL1 fallback without three.js (which dropped WebGL1 in r163): the same two passes, a
 * full-screen triangle pair drawn with the assembled webgl1 shader into accumulation textures
 * (half-float where the extensions allow, else RGBA8; one for the pass being drawn, one for the
 * last complete pass), then copied to the canvas.
 */
export class Gl1Backend implements Backend {
  readonly target = 'webgl1' as const;
  readonly gl: WebGLRenderingContext;
  readonly gpuTimer: boolean;
  private timer: GpuTimer;
  private width = 1;
  private height = 1;
  private nextId = 1;
  private quad!: WebGLBuffer;
  private present_!: WebGLProgram;
  /** The last complete pass (what present shows) and the pass being drawn. */
  private shown!: Target;
  private work!: Target;
  private texelType = 0;
  private parallel = false;

  /** `gl` is a WebGL1 context created on the canvas (see contextAttributes). */
  constructor(gl: WebGLRenderingContext) {
    this.gl = gl;
    this.timer = new GpuTimer(gl);
    this.gpuTimer = this.timer.available;
    this.createResources();
  }

  private createResources(): void {
    const gl = this.gl;
    this.quad = gl.createBuffer()!;
    gl.bindBuffer(gl.ARRAY_BUFFER, this.quad);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, -1, -1, 1, -1, 1, 1, -1, 1, 1]), gl.STATIC_DRAW);
    const p = this.link(PRESENT_FRAGMENT);
    if (!p.program) throw new Error(`present shader failed: ${p.log}`);
    this.present_ = p.program;
    const half = gl.getExtension('OES_texture_half_float');
    const halfRender = gl.getExtension('EXT_color_buffer_half_float');
    gl.getExtension('OES_texture_half_float_linear');
    this.texelType = half && halfRender ? half.HALF_FLOAT_OES : gl.UNSIGNED_BYTE;
    this.parallel = !!gl.getExtension('KHR_parallel_shader_compile');
    this.shown = { texture: gl.createTexture()!, framebuffer: gl.createFramebuffer()! };
    this.work = { texture: gl.createTexture()!, framebuffer: gl.createFramebuffer()! };
    this.allocateTargets();
  }

  private allocateTargets(): void {
    this.allocateTarget(this.shown);
    this.allocateTarget(this.work);
  }

  private allocateTarget(target: Target): void {
    const gl = this.gl;
    gl.bindTexture(gl.TEXTURE_2D, target.texture);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, this.width, this.height, 0, gl.RGBA, this.texelType, null);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target.texture, 0);
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE && this.texelType !== gl.UNSIGNED_BYTE) {
      this.texelType = gl.UNSIGNED_BYTE;
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, this.width, this.height, 0, gl.RGBA, this.texelType, null);
    }
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  /** Compiles and links without asking for the status, which would wait for the driver. */
  private startLink(fragment: string): Omit<Gl1Pending, 'code'> {
    const gl = this.gl;
    const vs = gl.createShader(gl.VERTEX_SHADER)!;
    gl.shaderSource(vs, QUAD_VERTEX);
    gl.compileShader(vs);
    const fs = gl.createShader(gl.FRAGMENT_SHADER)!;
    gl.shaderSource(fs, fragment);
    gl.compileShader(fs);
    const program = gl.createProgram()!;
    gl.attachShader(program, vs);
    gl.attachShader(program, fs);
    gl.bindAttribLocation(program, 0, 'position');
    gl.linkProgram(program);
    return { program, vs, fs };
  }

  /** The link status and log (waits for the driver), deleting what a failed link leaves. */
  private finishLink({ program, vs, fs }: Omit<Gl1Pending, 'code'>): { program: WebGLProgram | null; log: string } {
    const gl = this.gl;
    const ok = gl.getProgramParameter(program, gl.LINK_STATUS) as boolean;
    const log = ok ? '' : [gl.getShaderInfoLog(fs), gl.getProgramInfoLog(program)].filter(Boolean).join('\n');
    gl.deleteShader(vs);
    gl.deleteShader(fs);
    if (!ok) {
      gl.deleteProgram(program);
      return { program: null, log: log || 'link failed' };
    }
    return { program, log };
  }

  private link(fragment: string): { program: WebGLProgram | null; log: string } {
    return this.finishLink(this.startLink(fragment));
  }

  startCompile(code: string): Gl1Pending {
    return { code, ...this.startLink(code) };
  }

  compileDone(pending: PendingCompile): boolean {
    return !this.parallel || !!this.gl.getProgramParameter((pending as Gl1Pending).program, COMPLETION_STATUS_KHR);
  }

  finishCompile(pending: PendingCompile): CompileOutcome {
    const r = this.finishLink(pending as Gl1Pending);
    if (!r.program) return { ok: false, log: r.log, lineShift: 0 };
    const program: Gl1Program = {
      id: this.nextId++,
      program: r.program,
      uniforms: this.uniformsOf(r.program),
      code: pending.code,
    };
    return { ok: true, program };
  }

  cancelCompile(pending: PendingCompile): void {
    const { program, vs, fs } = pending as Gl1Pending;
    for (const shader of [vs, fs]) this.gl.deleteShader(shader);
    this.gl.deleteProgram(program);
  }

  /** WebGL1 has no fence to wait on without blocking: the first real tile (kept small) does it. */
  warmUp(): null {
    return null;
  }

  private uniformsOf(program: WebGLProgram): Gl1Program['uniforms'] {
    const gl = this.gl;
    const out: Gl1Program['uniforms'] = [];
    const n = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS) as number;
    for (let i = 0; i < n; i++) {
      const info = gl.getActiveUniform(program, i);
      if (!info) continue;
      const name = info.name.replace(/\[0\]$/, '');
      const location = gl.getUniformLocation(program, info.name);
      if (location) out.push({ name, type: info.type, size: info.size, location });
    }
    return out;
  }

  release(program: BackendProgram): void {
    this.gl.deleteProgram((program as Gl1Program).program);
  }

  setSize(width: number, height: number): void {
    this.width = Math.max(1, Math.floor(width));
    this.height = Math.max(1, Math.floor(height));
    const canvas = this.gl.canvas;
    canvas.width = this.width;
    canvas.height = this.height;
    this.allocateTargets();
  }

  private upload(u: Gl1Program['uniforms'][number], v: UniformValue): void {
    const gl = this.gl;
    const arr = typeof v === 'number' || typeof v === 'boolean' ? [Number(v)] : v;
    switch (u.type) {
      case gl.FLOAT:
        gl.uniform1fv(u.location, arr instanceof Float32Array ? arr : new Float32Array(arr));
        break;
      case gl.FLOAT_VEC2:
        gl.uniform2fv(u.location, new Float32Array(arr).subarray(0, 2 * u.size));
        break;
      case gl.FLOAT_VEC3:
        gl.uniform3fv(u.location, new Float32Array(arr).subarray(0, 3 * u.size));
        break;
      case gl.FLOAT_VEC4: {
        const data = new Float32Array(4 * u.size);
        data.set(Array.from(arr).slice(0, 4 * u.size));
        gl.uniform4fv(u.location, data);
        break;
      }
      case gl.INT:
      case gl.BOOL:
      case gl.SAMPLER_2D:
        gl.uniform1i(u.location, Math.round(Number(arr[0] ?? 0)));
        break;
    }
  }

  private drawQuad(program: WebGLProgram): void {
    const gl = this.gl;
    gl.useProgram(program);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.quad);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
    gl.drawArrays(gl.TRIANGLES, 0, 6);
  }

  beginPass(size: DrawSize, weight: number): void {
    if (weight >= 1) return;
    // The pass blends onto the last complete one: copy that into the work buffer first.
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.work.framebuffer);
    gl.viewport(0, 0, this.width, this.height);
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(0, 0, size.width, size.height);
    this.drawTexture(this.shown, { width: this.width, height: this.height });
    gl.disable(gl.SCISSOR_TEST);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  endPass(): void {
    [this.shown, this.work] = [this.work, this.shown];
  }

  draw(program: BackendProgram, uniforms: UniformValues, size: DrawSize, weight: number, tile?: Rect): void {
    const gl = this.gl;
    const p = program as Gl1Program;
    const t = tile ?? { x: 0, y: 0, ...size };
    gl.bindFramebuffer(gl.FRAMEBUFFER, this.work.framebuffer);
    gl.viewport(0, 0, size.width, size.height);
    gl.enable(gl.SCISSOR_TEST);
    gl.scissor(t.x, t.y, t.width, t.height);
    gl.disable(gl.DEPTH_TEST);
    // Progressive accumulation: result = a * new + (1 - a) * old.
    gl.enable(gl.BLEND);
    gl.blendEquation(gl.FUNC_ADD);
    gl.blendFunc(gl.CONSTANT_ALPHA, gl.ONE_MINUS_CONSTANT_ALPHA);
    gl.blendColor(0, 0, 0, Math.min(1, Math.max(0, weight)));
    gl.useProgram(p.program);
    for (const u of p.uniforms) {
      const v = uniforms[u.name];
      if (v !== undefined) this.upload(u, v);
    }
    this.timer.begin();
    this.drawQuad(p.program);
    this.timer.end();
    gl.disable(gl.BLEND);
    gl.disable(gl.SCISSOR_TEST);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  present(size: DrawSize): void {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.viewport(0, 0, this.width, this.height);
    this.drawTexture(this.shown, size);
  }

  /** Draws the `size` rectangle of a target's texture over the whole viewport (the present shader). */
  private drawTexture(from: Target, size: DrawSize): void {
    const gl = this.gl;
    gl.useProgram(this.present_);
    gl.activeTexture(gl.TEXTURE0);
    gl.bindTexture(gl.TEXTURE_2D, from.texture);
    gl.uniform1i(gl.getUniformLocation(this.present_, 'sg_accum'), 0);
    gl.uniform2f(
      gl.getUniformLocation(this.present_, 'sg_uvScale'),
      size.width / this.width,
      size.height / this.height,
    );
    gl.uniform2f(gl.getUniformLocation(this.present_, 'sg_canvasSize'), this.width, this.height);
    this.drawQuad(this.present_);
  }

  fence(): GpuFence {
    return blockingFence(this.gl);
  }

  readPixels(): Pixels {
    return readCanvas(this.gl, this.width, this.height);
  }

  waitForGpu(): void {
    waitForCanvas(this.gl);
  }

  pollGpuTime(): number | null {
    return this.timer.poll();
  }

  isContextLost(): boolean {
    return this.gl.isContextLost();
  }

  restore(): void {
    this.timer = new GpuTimer(this.gl);
    this.createResources();
  }

  dispose(): void {
    const gl = this.gl;
    gl.deleteBuffer(this.quad);
    gl.deleteProgram(this.present_);
    for (const target of [this.shown, this.work]) {
      gl.deleteTexture(target.texture);
      gl.deleteFramebuffer(target.framebuffer);
    }
  }
}
