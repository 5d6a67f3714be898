import type { AssembledShader, CompileResult, GroundPlane, PackedUniforms } from '@sdfgraph/compiler';
import type { SceneDocument } from '@sdfgraph/graph';
import { FrameCost, STILL_PASS_MS } from './adaptive.js';
import { Gl1Backend } from './backend/gl1Backend.js';
import { ThreeBackend } from './backend/threeBackend.js';
import {
  contextAttributes,
  type Backend,
  type BackendProgram,
  type CompileOutcome,
  type DrawSize,
  type GpuFence,
  type Pixels,
} from './backend/types.js';
import type { CameraState } from './camera.js';
import { Emitter } from './events.js';
import { frameUniforms } from './frameUniforms.js';
import {
  DEFAULT_RENDER_OPTIONS,
  featuresDiffer,
  featuresOf,
  normalizeOptions,
  withCodeOptionsOf,
  type RenderOptions,
} from './options.js';
import { Pass } from './pass.js';
import { Picker, type PickResult } from './picking.js';
import { Programs } from './programs.js';
import { mapShaderLog, type ShaderErrorReport } from './shaderErrors.js';
import { ViewController } from './viewController.js';

/** Constructor options. */
export interface RendererInit {
  /** Use the WebGL1 path even where WebGL2 exists. */
  webgl1?: boolean;
  /** Keep the drawing buffer between frames (screenshots at any time; slower on some GPUs). */
  preserveDrawingBuffer?: boolean;
  /**
   * For a page the user works in: shaders compile in the background while the last good program
   * keeps drawing (setScene and setOptions return before the driver is done), and scene, option
   * and camera changes all count as movement (interactive frames) until the view is still.
   */
  live?: boolean;
}

/** Per-frame numbers, also sent with every `frame` event. */
export interface FrameStats {
  /** Time of the last complete pass drawn by the loop (its tiles, each from draw until the GPU finished it), in ms. */
  frameTimeMs: number | null;
  timer: 'gpu' | 'cpu';
  /** How long the shader compile in flight has been running, in ms, or null. */
  compilingMs: number | null;
  /** Current render scale (adaptive resolution). */
  scale: number;
  /** Frames blended into the image shown (progressive accumulation). */
  accumulatedFrames: number;
  /** Shader programs compiled since construction (a slider must not change this, nor a variant compiled before). */
  compiles: number;
  /** Frames drawn since construction. */
  frames: number;
}

export interface RendererEvents extends Record<string, unknown> {
  /** A compile failed; the previous program keeps rendering. */
  error: ShaderErrorReport;
  /** A program is ready (or failed); `cached`: the exact source was compiled before, nothing compiled now. */
  compile: { ok: boolean; ms: number; compiles: number; cached: boolean };
  frame: FrameStats;
  /** The user moved the camera with the controls. */
  camera: CameraState;
  contextlost: undefined;
  contextrestored: undefined;
}

const EMPTY_PACKED: PackedUniforms = {
  params: new Float32Array(4),
  bounds: new Float32Array(4),
  sceneBound: null,
  stepFactor: 1,
};
/** How long after the last camera movement (or, live, the last edit) the view counts as still. */
const STILL_AFTER_MS = 200;
/** How often a tile's fence is polled between animation frames. */
const FENCE_POLL_MS = 1;
const now = () => (typeof performance !== 'undefined' ? performance.now() : Date.now());
const nextTask = (ms = 0) => new Promise<void>((resolve) => setTimeout(resolve, ms));

/** A tile drawn and not yet known to be finished by the GPU. */
interface InFlight {
  fence: GpuFence;
  pass: Pass;
  pixels: number;
  whole: boolean;
  startedAt: number;
  /** The FrameCost generation it was drawn in (a tile of an older program or options is not timed). */
  epoch: number;
}

/** Options of renderFrames (the export path). */
export interface RenderFramesOptions {
  signal?: AbortSignal;
  /** Called after each tile with the frames done so far (fractional inside a frame). */
  onProgress?: (framesDone: number) => void;
}

function samePacked(a: PackedUniforms, b: PackedUniforms): boolean {
  const same = (x: Float32Array, y: Float32Array) => x.length === y.length && x.every((v, i) => Object.is(v, y[i]));
  return (
    same(a.params, b.params) &&
    same(a.bounds, b.bounds) &&
    a.stepFactor === b.stepFactor &&
    JSON.stringify(a.sceneBound) === JSON.stringify(b.sceneBound)
  );
}

/**
 * Ray-marches a compiled scene graph on a canvas (paper 3.2: an orthographic camera and one
 * full-screen quad whose fragment shader marches every pixel; the view comes from three's
 * TrackballControls). Params are uniforms: updateParams never compiles; only setScene and
 * code-changing options (featuresDiffer) do, and a source compiled before comes from the program
 * cache. The animation loop draws each pass in tiles sized to keep every draw short (FrameCost),
 * into a work buffer that is shown only once the pass is complete.
 *
 * @example
 * const r = new RaymarchRenderer(canvas);
 * r.setScene(compileGraph(doc), doc);
 * r.setCamera(cameraFromDocument(doc));
 * r.start();
 */
export class RaymarchRenderer {
  readonly canvas: HTMLCanvasElement | OffscreenCanvas;
  /** The WebGL version in use. */
  readonly api: 'webgl2' | 'webgl1';
  private readonly backend: Backend;
  private readonly live: boolean;
  private readonly programs: Programs;
  private readonly events = new Emitter<RendererEvents>();
  private readonly view: ViewController;
  private readonly cost = new FrameCost();
  private readonly picker = new Picker();
  private result: CompileResult | null = null;
  private doc: SceneDocument | null = null;
  private shader: AssembledShader | null = null;
  private program: BackendProgram | null = null;
  /** The scene whose program is compiling (its document follows updateParams meanwhile). */
  private incoming: { result: CompileResult; doc: SceneDocument } | null = null;
  private packed: PackedUniforms = EMPTY_PACKED;
  private options: RenderOptions = { ...DEFAULT_RENDER_OPTIONS };
  private cssSize: { width: number; height: number };
  private width = 1;
  private height = 1;
  private time = 0;
  private playing = false;
  private dirty = true;
  private lastChange = -Infinity;
  private accumulated = 0;
  private scale = 1;
  private lastSize: DrawSize = { width: 1, height: 1 };
  private lastInteractive = false;
  private pass: Pass | null = null;
  private inFlight: InFlight | null = null;
  private costEpoch = 0;
  private frames = 0;
  private frameMs: number | null = null;
  /** Scale and time of the last pass drawn in tiles. */
  private lastPass: { scale: number; ms: number } | null = null;
  private rafId: number | null = null;
  private pollId: ReturnType<typeof setTimeout> | null = null;
  private lastTick: number | null = null;
  private lost = false;
  private disposed = false;
  private error: ShaderErrorReport | null = null;
  private readonly onLost = (e: Event) => {
    e.preventDefault();
    this.lost = true;
    this.programs.forget();
    this.pass = null;
    this.inFlight = null;
    this.events.emit('contextlost', undefined);
  };
  private readonly onRestored = () => this.restore();

  constructor(canvas: HTMLCanvasElement | OffscreenCanvas, init: RendererInit = {}) {
    this.canvas = canvas;
    const attrs = contextAttributes(!!init.preserveDrawingBuffer);
    // WebGL2 through three.js when available; otherwise the raw WebGL1 path.
    const gl2 = init.webgl1 ? null : (canvas.getContext('webgl2', attrs) as WebGL2RenderingContext | null);
    if (gl2) {
      this.backend = new ThreeBackend(canvas, gl2);
    } else {
      const gl1 = canvas.getContext('webgl', attrs) as WebGLRenderingContext | null;
      if (!gl1)
        throw new Error(
          'WebGL is not available: neither a WebGL2 nor a WebGL1 context could be created on this canvas',
        );
      this.backend = new Gl1Backend(gl1);
    }
    this.api = this.backend.target;
    this.live = !!init.live;
    this.programs = new Programs(this.backend, this.live);
    canvas.addEventListener('webglcontextlost', this.onLost as EventListener, false);
    canvas.addEventListener('webglcontextrestored', this.onRestored, false);
    this.cssSize = { width: canvas.width || 1, height: canvas.height || 1 };
    this.view = new ViewController(canvas, (camera) => {
      this.dirty = true;
      this.events.emit('camera', camera);
    });
    this.view.setControls(this.options.controls);
    this.applySize();
  }

  // ---- scene -----------------------------------------------------------------------------------

  /**
   * Uses a compiled scene: assembles it for this backend and gets its program (from the cache when
   * the exact source was compiled before). On a compile error the last good program and frame
   * stay, the `error` event fires with problems mapped to nodes, and this returns false. Live, the
   * compile runs in the background: this returns true, the old scene draws until the new program
   * links, and a later setScene or setOptions drops a compile it makes obsolete.
   */
  setScene(result: CompileResult, doc: SceneDocument | null): boolean {
    if (!result.ok) {
      const log = result.diagnostics.map((d) => `${d.severity}: ${d.message}`).join('\n');
      this.fail({
        kind: 'compile',
        log,
        problems: result.diagnostics.map((d) => ({
          message: d.message,
          line: null,
          sceneLine: null,
          nodeId: d.nodeId ?? null,
        })),
      });
      return false;
    }
    const shader = result.assemble(this.backend.target, featuresOf(this.options, doc?.lights));
    if (this.lost || this.backend.isContextLost()) {
      // Nothing compiles on a lost context: keep the newest scene so that restore() compiles it.
      this.programs.forget();
      this.incoming = null;
      this.program = null;
      this.result = result;
      this.shader = shader;
      this.doc = doc;
      this.packed = this.pack();
      return true;
    }
    return this.want(shader, result, doc as SceneDocument, null);
  }

  /**
   * New param values for the current scene's structure: re-packs uniforms only, never compiles, unless
   * the document's lights now need other code (a light added or removed, shadows on or off: lightFeatures).
   */
  updateParams(doc: SceneDocument): void {
    const scene = this.incoming ?? (this.result ? { result: this.result, doc: this.doc } : null);
    if (scene && featuresDiffer(this.options, this.options, scene.doc?.lights, doc.lights)) {
      this.setScene(scene.result, doc);
      return;
    }
    if (this.incoming) {
      // The document belongs to the scene compiling; the old scene keeps its values till then.
      this.incoming.doc = doc;
      return;
    }
    if (!this.result) return;
    this.doc = doc;
    this.packed = this.pack();
    this.changed();
  }

  /** Raw uniform values for a scene without a document (hand-written scene code, tests). */
  setPackedUniforms(packed: PackedUniforms): void {
    this.packed = packed;
    this.changed();
  }

  /** The last compile failure since the last successful setScene, or null. */
  get lastError(): ShaderErrorReport | null {
    return this.error;
  }

  /** The assembled shader in use (for "show shader" and tests). */
  get assembled(): AssembledShader | null {
    return this.shader;
  }

  // ---- options and camera ----------------------------------------------------------------------

  /**
   * Changes options (clamped, see RENDER_OPTION_TABLE). Returns true when a new program was asked
   * for, which happens only for options that change code (featuresDiffer). If its compile fails the
   * code-changing options keep their old values.
   */
  setOptions(partial: Partial<RenderOptions>): boolean {
    const prev = this.options;
    const next = normalizeOptions(partial, prev);
    this.options = next;
    if (JSON.stringify(next) !== JSON.stringify(prev)) {
      this.changed();
      this.cost.suspect();
    }
    if (next.controls !== prev.controls) this.view.setControls(next.controls);
    if (next.pixelRatio !== prev.pixelRatio) this.applySize();
    const scene = this.incoming ?? (this.result ? { result: this.result, doc: this.doc as SceneDocument } : null);
    if (!scene || !featuresDiffer(prev, next, scene.doc?.lights, scene.doc?.lights)) return false;
    const shader = scene.result.assemble(this.backend.target, featuresOf(next, scene.doc?.lights));
    if (this.lost || this.backend.isContextLost()) {
      // Compiled by restore(), like a scene set while the context is lost.
      this.shader = shader;
      return true;
    }
    const shown = this.shader && this.result ? prev : null;
    return this.want(shader, scene.result, scene.doc, shown) !== false;
  }

  getOptions(): RenderOptions {
    return { ...this.options };
  }

  /** Sets the view (partial: the rest stays). */
  setCamera(camera: Partial<CameraState>): void {
    this.view.set(camera);
    this.changed();
  }

  getCamera(): CameraState {
    return this.view.get();
  }

  /** The ground plane of the scene drawn (split off by the compiler), which the turntable keeps the eye above; null when there is none. */
  getGround(): GroundPlane | null {
    return this.view.getGround();
  }

  /** Drawing-buffer size from a CSS size (times the pixelRatio option). */
  setSize(width: number, height: number): void {
    this.cssSize = { width: Math.max(1, width), height: Math.max(1, height) };
    this.applySize();
  }

  // ---- time ------------------------------------------------------------------------------------

  /** Scene time in seconds (sg_time; value.time nodes read it). */
  setTime(t: number): void {
    this.time = Number.isFinite(t) ? t : 0;
    if (this.result?.usesTime) {
      this.packed = this.pack();
      this.dirty = true;
    }
  }

  getTime(): number {
    return this.time;
  }

  play(): void {
    this.playing = true;
  }

  pause(): void {
    this.playing = false;
  }

  get isPlaying(): boolean {
    return this.playing;
  }

  // ---- frames ----------------------------------------------------------------------------------

  /**
   * Draws one whole pass now. While the view is still and `accumulate` is on, successive calls
   * blend jittered frames (up to maxFrames); any change restarts from a single frame. Returns false
   * when nothing was drawn (no scene, context lost, or already converged).
   */
  render(): boolean {
    if (this.lost || this.disposed) return false;
    this.programs.poll(this.program);
    if (!this.program) return false;
    this.pass = null;
    this.inFlight = null;
    const pass = this.beginPass(false);
    if (!pass) {
      this.backend.present(this.lastSize);
      return false;
    }
    this.backend.draw(this.program, pass.uniforms, pass.size, pass.weight);
    this.endPass(pass, false);
    return true;
  }

  /**
   * Draws `frames` still passes tile by tile, yielding to the event loop between tiles (each tile
   * waits for the GPU through a fence polled from later tasks), so that a long export never blocks
   * the page; `signal` cancels (the promise rejects with an AbortError). Waits for a compile in
   * flight first. The last pass is presented.
   */
  async renderFrames(frames: number, { signal, onProgress }: RenderFramesOptions = {}): Promise<void> {
    const check = () => {
      if (signal?.aborted) throw new DOMException('The render was cancelled.', 'AbortError');
      if (this.lost) throw new Error('The graphics context was lost while rendering.');
    };
    for (this.programs.poll(this.program); this.programs.compilingSince !== null; this.programs.poll(this.program)) {
      check();
      await nextTask(5);
    }
    if (!this.program) throw new Error(this.error?.log || 'The scene shader did not compile.');
    this.pass = null;
    this.inFlight = null;
    // From the first sample, whatever an earlier (cancelled) call accumulated.
    this.dirty = true;
    for (let i = 0; i < frames; i++) {
      const pass = this.beginPass(true);
      if (!pass) break;
      this.pass = pass;
      while (!pass.done) {
        check();
        this.drawTile(pass);
        while (!this.inFlight!.fence.done()) await nextTask(FENCE_POLL_MS);
        this.tileFinished();
        onProgress?.(i + Math.min(1, pass.covered / pass.pixels));
        await nextTask();
      }
    }
    this.backend.present(this.lastSize);
  }

  /**
   * Begins the next pass, or returns null when accumulation has converged. The scale is chosen at
   * the start of an accumulation and kept to its end (a change of scale would restart it); `still`
   * treats the view as still whatever moved last.
   */
  private beginPass(still: boolean): Pass | null {
    const t = now();
    const interactive = !still && this.isInteractive(t);
    const exact = this.options.countEvals;
    const progressive = this.options.accumulate && !exact && !interactive;
    const adaptive = this.options.adaptiveResolution && !exact;
    if (this.dirty || !progressive || this.lastInteractive) this.accumulated = 0;
    this.dirty = false;
    const keep = progressive && this.accumulated > 0;
    if (!adaptive) this.scale = 1;
    else if (!keep || this.sharperFits()) this.scale = this.scaleFor(interactive);
    const size = this.scaledSize(this.scale);
    if (size.width !== this.lastSize.width || size.height !== this.lastSize.height) this.accumulated = 0;
    if (progressive && this.accumulated >= this.options.maxFrames) return null;
    const frame = progressive ? this.accumulated : 0;
    const pass = new Pass(
      size,
      frame,
      this.uniformsFor(size, frame),
      this.scale,
      interactive,
      adaptive && frame === 0 && !this.cost.trusted,
    );
    this.backend.beginPass(size, pass.weight);
    return pass;
  }

  private scaleFor(interactive: boolean, current = this.scale): number {
    return this.cost.scale({
      interactive,
      width: this.width,
      height: this.height,
      budgetMs: this.options.frameBudgetMs,
      minScale: this.options.minScale,
      current,
    });
  }

  /**
   * Whether a still view drawn below full scale could now be drawn sharper: the cost is known
   * better than when its scale was chosen, and the last whole pass, scaled up, fits. Only ever upwards (each step restarts accumulation, at
   * most one per 1/16 of scale), so the view cannot cycle between sharp and blurry.
   */
  private sharperFits(): boolean {
    const last = this.lastPass;
    if (!this.options.adaptiveResolution || this.options.countEvals || this.scale >= 1 || !this.cost.trusted || !last)
      return false;
    const next = this.scaleFor(false);
    // Judged by the last whole pass too, scaled by area: the tiles' average can be flattered by cheap regions.
    return next > this.scale && last.ms * (next / last.scale) ** 2 <= STILL_PASS_MS;
  }

  /** Draws the pass's next tile (sized by FrameCost) and fences it; a completed pass is shown at once (the GPU runs it in order). */
  private drawTile(pass: Pass): void {
    const startedAt = now();
    const tile = pass.nextTile(this.cost.tilePixels());
    this.backend.draw(this.program!, pass.uniforms, pass.size, pass.weight, tile);
    const pixels = tile.width * tile.height;
    this.inFlight = {
      fence: this.backend.fence(),
      pass,
      pixels,
      whole: pixels === pass.pixels,
      startedAt,
      epoch: this.costEpoch,
    };
    if (pass.done) this.endPass(pass, true);
  }

  /**
   * The tile in flight finished: time it; a pass's last tile means its picture is on screen (the
   * `frame` event); a provisional pass whose scale turned out wrong begins again.
   */
  private tileFinished(): void {
    const f = this.inFlight!;
    this.inFlight = null;
    const ms = now() - f.startedAt;
    f.pass.ms += ms;
    const current = f.epoch === this.costEpoch;
    if (current) this.cost.observe(f.pixels, ms, f.whole);
    if (f.pass.done) {
      this.frameMs = f.pass.ms;
      this.lastPass = { scale: f.pass.scale, ms: f.pass.ms };
      this.events.emit('frame', this.stats);
      return;
    }
    if (!current || this.pass !== f.pass || !f.pass.provisional || !this.cost.trusted) return;
    f.pass.provisional = false;
    if (this.scaleFor(f.pass.interactive, f.pass.scale) === f.pass.scale) return;
    // Begun at a scale the cost does not allow: begin again (the frame not yet shown).
    this.pass = null;
    this.dirty = true;
  }

  /** Shows a complete pass; `tiled`: its last tile is still in flight, and tileFinished sends the `frame` event. */
  private endPass(pass: Pass, tiled: boolean): void {
    this.backend.endPass();
    this.backend.present(pass.size);
    this.lastSize = pass.size;
    this.accumulated = pass.frame + 1;
    this.lastInteractive = pass.interactive;
    this.frames++;
    if (this.pass === pass) this.pass = null;
    if (!tiled) this.events.emit('frame', this.stats);
  }

  private scaledSize(scale: number): DrawSize {
    return { width: Math.max(1, Math.round(this.width * scale)), height: Math.max(1, Math.round(this.height * scale)) };
  }

  private uniformsFor(size: DrawSize, frame: number) {
    return frameUniforms({
      options: this.options,
      camera: this.view.get(),
      packed: this.packed,
      bounded: !!this.result?.bounded,
      width: size.width,
      height: size.height,
      frame,
      time: this.time,
      lights: this.doc?.lights,
    });
  }

  /** Whether the loop has anything left to draw or compile. */
  needsFrame(): boolean {
    if (this.lost) return false;
    if (this.programs.compilingSince !== null || this.pass || this.inFlight) return true;
    if (!this.program) return false;
    const t = now();
    if (this.dirty || this.isInteractive(t) || this.lastInteractive) return true;
    if (this.sharperFits()) return true;
    return this.options.accumulate && !this.options.countEvals && this.accumulated < this.options.maxFrames;
  }

  /** Starts the animation loop (requestAnimationFrame): controls, time, compiles, tiles of progressive frames. */
  start(): void {
    if (this.rafId !== null || this.disposed) return;
    const tick = (ts: number) => {
      this.rafId = requestAnimationFrame(tick);
      this.step(ts);
    };
    this.lastTick = null;
    this.rafId = requestAnimationFrame(tick);
  }

  stop(): void {
    if (this.rafId !== null) cancelAnimationFrame(this.rafId);
    this.rafId = null;
    if (this.pollId !== null) clearTimeout(this.pollId);
    this.pollId = null;
  }

  private step(ts: number): void {
    const dt = this.lastTick === null ? 0 : Math.min(0.25, (ts - this.lastTick) / 1000);
    this.lastTick = ts;
    if (this.playing) this.setTime(this.time + dt);
    this.view.update();
    this.pump();
  }

  /**
   * One turn of the loop: finish a compile the driver is done with, then, unless the GPU is still
   * on the last tile, draw the next one. A still pass that a change made stale is dropped (the last
   * complete image stays); a moving one is finished, so that something is shown while moving.
   */
  private pump(): void {
    if (this.lost || this.disposed) return;
    this.programs.poll(this.program);
    if (this.inFlight) {
      if (!this.inFlight.fence.done()) return this.pollSoon();
      this.tileFinished();
    }
    if (!this.program) return;
    if (this.pass && !this.pass.interactive && (this.dirty || this.isInteractive(now()))) this.pass = null;
    this.pass ??= this.needsFrame() ? this.beginPass(false) : null;
    if (!this.pass) return;
    this.drawTile(this.pass);
    this.pollSoon();
  }

  /** Polls the tile's fence again before the next animation frame. */
  private pollSoon(): void {
    if (this.pollId !== null || this.rafId === null) return;
    this.pollId = setTimeout(() => {
      this.pollId = null;
      this.pump();
    }, FENCE_POLL_MS);
  }

  get stats(): FrameStats {
    const since = this.programs.compilingSince;
    return {
      frameTimeMs: this.frameMs,
      timer: this.backend.gpuTimer ? 'gpu' : 'cpu',
      compilingMs: since === null ? null : now() - since,
      scale: this.scale,
      accumulatedFrames: this.accumulated,
      compiles: this.programs.compiles,
      frames: this.frames,
    };
  }

  /** The canvas pixels (RGBA, top row first) of the last complete pass. */
  readPixels(): Pixels {
    this.backend.present(this.lastSize);
    return this.backend.readPixels();
  }

  // ---- picking ---------------------------------------------------------------------------------

  /** What is under canvas point (x, y) in CSS pixels, traced on the CPU; null on a miss or without a document. */
  pick(x: number, y: number): PickResult | null {
    const o = this.options;
    return this.picker.pick(
      this.doc,
      this.time,
      this.view.get(),
      x / this.cssSize.width,
      y / this.cssSize.height,
      this.width / this.height,
      { maxSteps: o.maxSteps, maxDistance: o.maxDistance, epsilon: o.epsilon },
    );
  }

  /** Click to focus: sets focusDistance to the depth under (x, y); returns it, or null on a miss. */
  focusAt(x: number, y: number): number | null {
    const hit = this.pick(x, y);
    if (!hit) return null;
    this.setOptions({ focusDistance: Math.max(1e-3, hit.depth) });
    return this.options.focusDistance;
  }

  // ---- events and lifetime ---------------------------------------------------------------------

  on<K extends keyof RendererEvents>(name: K, fn: (payload: RendererEvents[K]) => void): () => void {
    return this.events.on(name, fn);
  }

  /** The WebGL context (tests use it for WEBGL_lose_context). */
  get gl(): WebGL2RenderingContext | WebGLRenderingContext {
    return this.backend.gl;
  }

  dispose(): void {
    if (this.disposed) return;
    this.stop();
    this.view.dispose();
    if (!this.lost) this.programs.dispose();
    this.program = null;
    this.backend.dispose();
    this.canvas.removeEventListener('webglcontextlost', this.onLost as EventListener, false);
    this.canvas.removeEventListener('webglcontextrestored', this.onRestored, false);
    this.events.clear();
    this.disposed = true;
  }

  // ---- internals -------------------------------------------------------------------------------

  /**
   * Asks for the program of `shader` and, once it is there, draws `result` with it. `revert`: the
   * options whose code-choosing values to go back to if the compile fails (an option change). Returns what Programs.request
   * does: true or false when settled now, null while compiling.
   */
  private want(
    shader: AssembledShader,
    result: CompileResult,
    doc: SceneDocument,
    revert: RenderOptions | null,
  ): boolean {
    this.incoming = { result, doc };
    const settle = (outcome: CompileOutcome, info: { ms: number; cached: boolean }): boolean => {
      const scene = this.incoming ?? { result, doc };
      this.incoming = null;
      this.events.emit('compile', {
        ok: outcome.ok,
        ms: info.ms,
        compiles: this.programs.compiles,
        cached: info.cached,
      });
      if (!outcome.ok) {
        if (revert) this.options = withCodeOptionsOf(this.options, revert);
        this.fail({
          kind: 'driver',
          log: outcome.log,
          problems: mapShaderLog(outcome.log, outcome.lineShift, shader.sceneLineOffset, scene.result.lineMap),
        });
        return false;
      }
      this.use(outcome.program, shader, scene.result, scene.doc);
      return true;
    };
    return this.programs.request({ code: shader.code, settle }, this.program) ?? true;
  }

  /** Draws with `program` from now on; the same program as before (same source) restarts nothing unless the uniforms changed. */
  private use(program: BackendProgram, shader: AssembledShader, result: CompileResult, doc: SceneDocument): void {
    const same = program === this.program;
    this.program = program;
    this.shader = shader;
    this.result = result;
    this.doc = doc;
    this.error = null;
    const packed = this.pack();
    const moved = !samePacked(packed, this.packed);
    this.packed = packed;
    if (same && !moved) return;
    if (!same) {
      this.cost.reset();
      this.costEpoch++;
      this.pass = null;
      this.lastPass = null;
    }
    this.changed();
  }

  /** Something drawn changed: accumulation restarts, and live, the view counts as moving for a moment. */
  private changed(): void {
    this.dirty = true;
    if (this.live) this.lastChange = now();
  }

  /**
   * Uniform values of the current scene (a result without a document, e.g. hand-written scene code,
   * packs its own). If packing fails (a document whose structure no longer matches) the previous
   * values stay and the error is reported.
   */
  private pack(): PackedUniforms {
    // The ground plane's values are params too: the controls keep the eye above where it is now.
    this.view.setGround(this.result && this.doc ? (this.result.groundPlane?.(this.doc, this.time) ?? null) : null);
    if (!this.result) return EMPTY_PACKED;
    try {
      return this.result.packUniforms(this.doc as SceneDocument, this.time);
    } catch (e) {
      const message = `cannot pack uniforms: ${(e as Error).message}`;
      this.fail({ kind: 'compile', log: message, problems: [{ message, line: null, sceneLine: null, nodeId: null }] });
      return this.packed;
    }
  }

  private fail(report: ShaderErrorReport): void {
    this.error = report;
    this.events.emit('error', report);
  }

  private isInteractive(t: number): boolean {
    return (
      t - Math.max(this.view.lastMove, this.lastChange) < STILL_AFTER_MS || (this.playing && !!this.result?.usesTime)
    );
  }

  private applySize(): void {
    const r = this.options.pixelRatio;
    this.width = Math.max(1, Math.round(this.cssSize.width * r));
    this.height = Math.max(1, Math.round(this.cssSize.height * r));
    this.backend.setSize(this.width, this.height);
    this.view.handleResize();
    // The buffers were reallocated: a pass under way lost what it drew.
    this.pass = null;
    this.dirty = true;
  }

  /** Context restored: rebuild GL resources and the program from what we kept; nothing else is lost. */
  private restore(): void {
    this.lost = false;
    this.backend.restore();
    this.backend.setSize(this.width, this.height);
    // The old program died with the context; compile the same shader again.
    this.program = null;
    this.pass = null;
    this.inFlight = null;
    this.programs.forget();
    if (this.shader && this.result) this.want(this.shader, this.result, this.doc as SceneDocument, null);
    this.dirty = true;
    this.events.emit('contextrestored', undefined);
    if (this.rafId === null) this.render();
  }
}
