import {
  AddEquation,
  ConstantAlphaFactor,
  CustomBlending,
  GLSL3,
  HalfFloatType,
  LinearFilter,
  Mesh,
  NoBlending,
  OneMinusConstantAlphaFactor,
  OrthographicCamera,
  PlaneGeometry,
  RawShaderMaterial,
  RGBAFormat,
  Scene,
  WebGLRenderer,
  WebGLRenderTarget,
  type IUniform,
} from 'three';
import { GpuTimer } from './gpuTimer.js';
import { readCanvas, waitForCanvas } from './readCanvas.js';
import { syncFence } from './fence.js';
import type {
  Backend,
  BackendProgram,
  CompileOutcome,
  DrawSize,
  GpuFence,
  PendingCompile,
  Pixels,
  Rect,
  UniformValues,
} from './types.js';

/** Full-screen quad: the march runs per pixel in the fragment shader (paper 3.2). */
const QUAD_VERTEX = 'in vec3 position;\nvoid main() { gl_Position = vec4(position.xy, 0.0, 1.0); }\n';

const PRESENT_FRAGMENT = `precision highp float;
uniform sampler2D sg_accum;
uniform vec2 sg_uvScale;
uniform vec2 sg_canvasSize;
out vec4 sg_out;
void main() { sg_out = vec4(texture(sg_accum, gl_FragCoord.xy / sg_canvasSize * sg_uvScale).rgb, 1.0); }
`;

interface ThreeProgram extends BackendProgram {
  material: RawShaderMaterial;
}

interface ThreePending extends PendingCompile {
  material: RawShaderMaterial;
  /** Passed once the GPU process has handled the link (see compileDone). */
  linked: GpuFence;
}

/** What three keeps for a material: the program, whose isReady polls COMPLETION_STATUS_KHR, and the uniforms it uploads. */
interface MaterialProgram {
  currentProgram?: { getUniforms(): unknown; isReady(): boolean };
  uniformsList: unknown;
}

/** Strips the `#version` line: three.js adds its own for glslVersion GLSL3. */
function withoutVersion(code: string): string {
  return code.startsWith('#version') ? code.slice(code.indexOf('\n') + 1) : code;
}

/**
 * WebGL2 through three.js: an orthographic camera and one full-screen quad with a RawShaderMaterial
 * (a ShaderMaterial that adds no three.js prelude, so the assembled shader is compiled as written),
 * rendered into half-float accumulation targets (one for the pass being drawn, one for the last
 * complete pass) that a second quad copies to the canvas.
 */
export class ThreeBackend implements Backend {
  readonly target = 'webgl2' as const;
  readonly renderer: WebGLRenderer;
  readonly gl: WebGL2RenderingContext;
  readonly gpuTimer: boolean;
  private timer: GpuTimer;
  private readonly camera = new OrthographicCamera(-1, 1, 1, -1, 0, 1);
  private readonly geometry = new PlaneGeometry(2, 2);
  private readonly marchScene = new Scene();
  private readonly marchQuad: Mesh;
  private readonly presentScene = new Scene();
  private readonly presentMaterial: RawShaderMaterial;
  /** The last complete pass (what present shows) and the pass being drawn. */
  private shown: WebGLRenderTarget;
  private work: WebGLRenderTarget;
  /** One pixel of the accumulation format, for first draws of new programs (warmUp). */
  private scratch: WebGLRenderTarget;
  private width = 1;
  private height = 1;
  private nextId = 1;
  private shaderError: { log: string; source: string } | null = null;
  private readonly parallel: boolean;

  /** `context` is a WebGL2 context already created on `canvas` (see contextAttributes). */
  constructor(canvas: HTMLCanvasElement | OffscreenCanvas, context: WebGL2RenderingContext) {
    this.renderer = new WebGLRenderer({ canvas, context });
    this.renderer.autoClear = false;
    this.renderer.setPixelRatio(1);
    // Report compile failures to us instead of console.error, and keep the log and the source the
    // driver saw so that line numbers can be mapped back to the assembled shader.
    this.renderer.debug.onShaderError = (gl, program, _vs, fs) => {
      const log = [gl.getProgramInfoLog(program), gl.getShaderInfoLog(fs)].filter(Boolean).join('\n');
      this.shaderError = { log, source: gl.getShaderSource(fs) ?? '' };
    };
    this.gl = this.renderer.getContext() as WebGL2RenderingContext;
    this.parallel = !!this.gl.getExtension('KHR_parallel_shader_compile');
    this.timer = new GpuTimer(this.gl);
    this.gpuTimer = this.timer.available;
    this.marchQuad = new Mesh(this.geometry);
    this.marchQuad.frustumCulled = false;
    this.marchScene.add(this.marchQuad);
    this.presentMaterial = new RawShaderMaterial({
      glslVersion: GLSL3,
      vertexShader: QUAD_VERTEX,
      fragmentShader: PRESENT_FRAGMENT,
      uniforms: { sg_accum: { value: null }, sg_uvScale: { value: [1, 1] }, sg_canvasSize: { value: [1, 1] } },
      depthTest: false,
      depthWrite: false,
      blending: NoBlending,
    });
    const presentQuad = new Mesh(this.geometry, this.presentMaterial);
    presentQuad.frustumCulled = false;
    this.presentScene.add(presentQuad);
    this.shown = this.makeTarget();
    this.work = this.makeTarget();
    this.scratch = this.makeTarget();
    this.scratch.setSize(1, 1);
  }

  private makeTarget(): WebGLRenderTarget {
    return new WebGLRenderTarget(this.width, this.height, {
      type: HalfFloatType,
      format: RGBAFormat,
      depthBuffer: false,
      stencilBuffer: false,
      minFilter: LinearFilter,
      magFilter: LinearFilter,
      generateMipmaps: false,
    });
  }

  startCompile(code: string): ThreePending {
    const body = withoutVersion(code);
    const material = new RawShaderMaterial({
      glslVersion: GLSL3,
      vertexShader: QUAD_VERTEX,
      fragmentShader: body,
      uniforms: {},
      depthTest: false,
      depthWrite: false,
    });
    // Progressive accumulation: result = a * new + (1 - a) * old, a = material.blendAlpha.
    material.blending = CustomBlending;
    material.blendEquation = AddEquation;
    material.blendSrc = ConstantAlphaFactor;
    material.blendDst = OneMinusConstantAlphaFactor;
    this.marchQuad.material = material;
    // Compiles and links without asking for the status (three checks it on first use).
    this.renderer.compile(this.marchScene, this.camera);
    return { code, material, linked: syncFence(this.gl) };
  }

  /**
   * With KHR_parallel_shader_compile, three's isReady (COMPLETION_STATUS_KHR). Without it the
   * driver links when the GPU process reaches the link command, and a status query waits for that
   * (the page froze for the whole link); a fence after the link passes once it is done, and is
   * polled without waiting. In SwiftShader (ANGLE) the first status query after the fence still
   * waited 300-2800 ms under load, with or without a validateProgram before the fence: that wait
   * is the one left in the editor's long tasks (tests/e2e/longTasks.spec.ts).
   */
  compileDone(pending: PendingCompile): boolean {
    const p = pending as ThreePending;
    if (!this.parallel) return p.linked.done();
    return this.programOf(p.material)?.isReady() ?? true;
  }

  finishCompile(pending: PendingCompile): CompileOutcome {
    const { material, code } = pending as ThreePending;
    const body = withoutVersion(code);
    this.shaderError = null;
    // three checks programs lazily on first use; getUniforms() runs that check now.
    this.programOf(material)?.getUniforms();
    const failure = this.shaderError as { log: string; source: string } | null;
    if (failure) {
      const { log, source } = failure;
      material.dispose();
      const firstBodyLine = body.slice(0, body.indexOf('\n'));
      const at = source.split('\n').indexOf(firstBodyLine);
      // Driver line (at + 1) holds assembled line 2 (line 1, #version, was replaced by three's).
      return { ok: false, log, lineShift: at >= 0 ? at + 1 - 2 : 0 };
    }
    const program: ThreeProgram = { id: this.nextId++, material };
    return { ok: true, program };
  }

  cancelCompile(pending: PendingCompile): void {
    (pending as ThreePending).material.dispose();
  }

  warmUp(program: BackendProgram): GpuFence {
    const material = (program as ThreeProgram).material;
    // The same target format and blending as real passes: the driver's code depends on both.
    material.blendAlpha = 1;
    this.marchQuad.material = material;
    this.scratch.viewport.set(0, 0, 1, 1);
    this.renderer.setRenderTarget(this.scratch);
    this.renderer.render(this.marchScene, this.camera);
    this.renderer.setRenderTarget(null);
    // three lists the uniforms to upload on a material's first draw, and this one had none yet.
    (this.renderer.properties.get(material) as MaterialProgram).uniformsList = null;
    return syncFence(this.gl);
  }

  private programOf(material: RawShaderMaterial): MaterialProgram['currentProgram'] {
    return (this.renderer.properties.get(material) as MaterialProgram).currentProgram;
  }

  release(program: BackendProgram): void {
    (program as ThreeProgram).material.dispose();
  }

  setSize(width: number, height: number): void {
    this.width = Math.max(1, Math.floor(width));
    this.height = Math.max(1, Math.floor(height));
    this.renderer.setSize(this.width, this.height, false);
    this.shown.setSize(this.width, this.height);
    this.work.setSize(this.width, this.height);
  }

  beginPass(size: DrawSize, weight: number): void {
    if (weight >= 1) return;
    // The pass blends onto the last complete one: copy that into the work target first.
    this.copy(this.shown, this.work, size);
  }

  endPass(): void {
    [this.shown, this.work] = [this.work, this.shown];
  }

  /** Copies the lower-left `size` rectangle of `from` into `to`, texel for texel. */
  private copy(from: WebGLRenderTarget, to: WebGLRenderTarget | null, size: DrawSize): void {
    const u = this.presentMaterial.uniforms;
    u.sg_accum.value = from.texture;
    u.sg_uvScale.value = [1, 1];
    u.sg_canvasSize.value = [this.width, this.height];
    this.presentMaterial.uniformsNeedUpdate = true;
    if (to) {
      to.viewport.set(0, 0, this.width, this.height);
      to.scissor.set(0, 0, size.width, size.height);
      to.scissorTest = true;
    }
    this.renderer.setRenderTarget(to);
    this.renderer.render(this.presentScene, this.camera);
    this.renderer.setRenderTarget(null);
  }

  draw(program: BackendProgram, uniforms: UniformValues, size: DrawSize, weight: number, tile?: Rect): void {
    const material = (program as ThreeProgram).material;
    const slots = material.uniforms as Record<string, IUniform>;
    for (const [k, v] of Object.entries(uniforms)) {
      if (slots[k]) slots[k].value = v;
      else slots[k] = { value: v };
    }
    material.uniformsNeedUpdate = true;
    material.blendAlpha = Math.min(1, Math.max(0, weight));
    this.marchQuad.material = material;
    const t = tile ?? { x: 0, y: 0, ...size };
    this.work.viewport.set(0, 0, size.width, size.height);
    this.work.scissor.set(t.x, t.y, t.width, t.height);
    this.work.scissorTest = true;
    this.renderer.setRenderTarget(this.work);
    this.timer.begin();
    this.renderer.render(this.marchScene, this.camera);
    this.timer.end();
    this.renderer.setRenderTarget(null);
  }

  present(size: DrawSize): void {
    const u = this.presentMaterial.uniforms;
    u.sg_accum.value = this.shown.texture;
    u.sg_uvScale.value = [size.width / this.width, size.height / this.height];
    u.sg_canvasSize.value = [this.width, this.height];
    this.presentMaterial.uniformsNeedUpdate = true;
    this.renderer.setRenderTarget(null);
    this.renderer.render(this.presentScene, this.camera);
  }

  fence(): GpuFence {
    return syncFence(this.gl);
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
    // three.js rebuilt its own state on webglcontextrestored; our target and timer start afresh.
    this.timer = new GpuTimer(this.gl);
    for (const target of [this.shown, this.work, this.scratch]) target.dispose();
    this.shown = this.makeTarget();
    this.work = this.makeTarget();
    this.scratch = this.makeTarget();
    this.scratch.setSize(1, 1);
    this.shown.setSize(this.width, this.height);
    this.work.setSize(this.width, this.height);
  }

  dispose(): void {
    for (const target of [this.shown, this.work, this.scratch]) target.dispose();
    this.presentMaterial.dispose();
    this.geometry.dispose();
    this.renderer.dispose();
  }
}
