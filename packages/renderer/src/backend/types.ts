/** A uniform value: scalars, booleans, vectors, or flat vec4 arrays (sg_P, sg_B). */
export type UniformValue = number | boolean | readonly number[] | Float32Array;
export type UniformValues = Record<string, UniformValue>;

/** A compiled ray-march program, opaque outside its backend. */
export interface BackendProgram {
  readonly id: number;
}

export type CompileOutcome =
  | { ok: true; program: BackendProgram }
  /** lineShift: lines the driver's source has before line 1 of the code passed in. */
  | { ok: false; log: string; lineShift: number };

/** Size of what one draw renders: the scaled resolution inside the accumulation buffer. */
export interface DrawSize {
  width: number;
  height: number;
}

/** A rectangle of pixels from the lower left (a tile of a pass, drawn with the scissor test). */
export interface Rect {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** A compile the driver may still be working on (KHR_parallel_shader_compile), opaque outside its backend. */
export interface PendingCompile {
  readonly code: string;
}

/** Marks the GPU commands issued so far; `done` never blocks (fenceSync where the context has it). */
export interface GpuFence {
  /** Whether the GPU has finished the commands before the fence (answers change between tasks). */
  done(): boolean;
}

/** RGBA bytes, top row first. */
export interface Pixels {
  width: number;
  height: number;
  data: Uint8Array;
}

/**
 * What the renderer needs from WebGL: compile the assembled fragment shader, draw it into an
 * accumulation buffer (blended with a constant weight for progressive frames), show that buffer on
 * the canvas, read pixels back and time frames. One implementation uses three.js (WebGL2), the other
 * raw WebGL1, since three.js dropped WebGL1 in r163.
 */
export interface Backend {
  /** Which assembled target the backend runs. */
  readonly target: 'webgl2' | 'webgl1';
  /**
   * Hands the fragment shader (a full assembled shader, `#version` line included) to the driver
   * without asking for its status, which would wait for the compile.
   */
  startCompile(code: string): PendingCompile;
  /** Whether the compile has finished (COMPLETION_STATUS_KHR; true at once without the extension). Never blocks with the extension. */
  compileDone(pending: PendingCompile): boolean;
  /** The outcome: queries the link status, so it waits for the driver when compileDone is false. */
  finishCompile(pending: PendingCompile): CompileOutcome;
  /** Drops a compile that is no longer wanted. */
  cancelCompile(pending: PendingCompile): void;
  /**
   * Draws one pixel with a new program where nothing is shown, fenced, or returns null where that
   * would block: drivers (SwiftShader among them) finish compiling on the first draw.
   */
  warmUp(program: BackendProgram): GpuFence | null;
  release(program: BackendProgram): void;
  /** Sets the drawing-buffer size in pixels (also the accumulation buffer's full size). */
  setSize(width: number, height: number): void;
  /**
   * Starts a pass of progressive accumulation into the work buffer: with a weight below 1 the
   * work buffer first takes a copy of the last complete pass, which the pass's draws blend onto.
   */
  beginPass(size: DrawSize, weight: number): void;
  /**
   * Renders `program` into the work buffer's lower-left `size` rectangle, only inside `tile` of it
   * (the whole rectangle when omitted): result = weight * new + (1 - weight) * old (weight 1 replaces).
   */
  draw(program: BackendProgram, uniforms: UniformValues, size: DrawSize, weight: number, tile?: Rect): void;
  /** The pass is complete: the work buffer becomes the image that present shows. */
  endPass(): void;
  /** Copies the `size` rectangle of the last complete pass to the whole canvas. */
  present(size: DrawSize): void;
  /** A fence after the commands issued so far (a blocking one-pixel read where there is no fenceSync). */
  fence(): GpuFence;
  /** The canvas contents (call right after present). */
  readPixels(): Pixels;
  /** Blocks until the GPU has finished every frame presented so far (see waitForCanvas). */
  waitForGpu(): void;
  /** GPU time of the last finished draw in ms, or null (no timer query, or not ready yet). */
  pollGpuTime(): number | null;
  /** Whether draws are GPU-timed (EXT_disjoint_timer_query_webgl2 / EXT_disjoint_timer_query). */
  readonly gpuTimer: boolean;
  isContextLost(): boolean;
  /** Recreates GL resources after a context restore (programs must be compiled again). */
  restore(): void;
  /** The underlying context, for tests (e.g. WEBGL_lose_context). */
  readonly gl: WebGL2RenderingContext | WebGLRenderingContext;
  dispose(): void;
}

/** The context attributes both backends use: no MSAA, depth or alpha (the quad covers every pixel). */
export function contextAttributes(preserveDrawingBuffer: boolean): WebGLContextAttributes {
  return {
    antialias: false,
    alpha: false,
    depth: false,
    stencil: false,
    premultipliedAlpha: false,
    preserveDrawingBuffer,
    powerPreference: 'high-performance',
  };
}
