/** Scales are multiples of this, so small timing noise does not restart accumulation. */
const QUANTUM = 1 / 16;

/**
 * The lowest scale of all (1/4096 of the pixels). minScale bounds how much sharpness is traded for
 * speed; only a scene so slow that even minScale passes would take too long goes below it, straight
 * to this. Worst-case settings on a software rasteriser cost milliseconds a pixel.
 */
export const GUARD_SCALE = 1 / 64;

/**
 * What one tile of a pass should cost on the GPU. A draw cannot be interrupted, and while it runs
 * the GPU process answers nothing (input waits for the compositor, any status query waits), so
 * tiles stay well under the 50 ms of a long task.
 */
export const TILE_MS = 24;

/** The first tiles after a cost change: this many pixels, then at most TILE_GROWTH times the last. */
export const FIRST_TILE_PIXELS = 64;
const MIN_TILE_PIXELS = 16;
const TILE_GROWTH = 8;

/**
 * The longest a still pass may take. Tiles keep the page answering however long a pass is, but
 * the picture only changes when a pass completes: a still view goes to full scale whenever a full
 * pass fits this, else to the largest scale that does.
 */
export const STILL_PASS_MS = 4000;

/** While the view moves, a pass whose minScale frame exceeds this many budgets goes below minScale. */
export const MOVING_FLOOR_FACTOR = 4;

/** Inputs to one choice of scale, made when a pass begins. */
export interface ScaleInput {
  /** The camera is moving or an animation is playing. */
  interactive: boolean;
  /** Full-scale size in pixels. */
  width: number;
  height: number;
  /** Target time of a whole frame while the view moves. */
  budgetMs: number;
  minScale: number;
  /** The scale of the pass before. */
  current: number;
}

/** Timed work the estimate averages over before halving its sums (older tiles count less). */
const WINDOW_MS = 2000;

/**
 * What drawing costs, learnt from timed tiles (each one fenced: the time from its draw until the
 * GPU finished it, an upper bound of its GPU time). Tiles are sized from the last tile's cost a
 * pixel (about TILE_MS each; parts of a frame cost more than others, and the next tile is most like
 * the last); passes are scaled from the average over recent tiles (total time over total pixels,
 * so that one tile slowed by a busy machine does not decide a whole accumulation). After `reset` (a
 * new shader) tiles start at FIRST_TILE_PIXELS and grow by at most TILE_GROWTH a tile, so no draw of
 * unknown cost keeps the GPU busy for long; the first tile after a reset is not timed, since
 * drivers (SwiftShader among them) finish compiling a program when it is first drawn.
 */
export class FrameCost {
  /** Average milliseconds a pixel over recent tiles, or null until a tile after the reset was timed. */
  perPixelMs: number | null = null;
  /** Whether perPixelMs stands on enough timed work (or a whole pass) that fixed costs and noise do not dominate it. */
  trusted = false;
  private tile = FIRST_TILE_PIXELS;
  private warm = false;
  private sumMs = 0;
  private sumPixels = 0;

  /** A new shader: what was learnt says nothing about the next draws. */
  reset(): void {
    this.perPixelMs = null;
    this.trusted = false;
    this.tile = FIRST_TILE_PIXELS;
    this.warm = false;
    this.sumMs = 0;
    this.sumPixels = 0;
  }

  /**
   * New options of unknown effect on the cost (more steps, say): the estimate stays as a guess,
   * but the next tile is a quarter of the size and the estimate must earn trust again.
   */
  suspect(): void {
    this.trusted = false;
    this.tile = Math.max(MIN_TILE_PIXELS, Math.round(this.tile / 4));
    this.sumMs = 0;
    this.sumPixels = 0;
  }

  /** Pixels for the next tile. */
  tilePixels(): number {
    return this.tile;
  }

  /** A tile of `pixels` took `ms` from draw to finish; `wholePass` when it was a whole pass. */
  observe(pixels: number, ms: number, wholePass: boolean): void {
    if (!this.warm) {
      this.warm = true;
      return;
    }
    const t = Math.max(ms, 0.05);
    const n = Math.max(1, pixels);
    this.tile = Math.round(Math.max(MIN_TILE_PIXELS, Math.min((TILE_MS * n) / t, this.tile * TILE_GROWTH)));
    if (this.sumMs > WINDOW_MS) {
      this.sumMs /= 2;
      this.sumPixels /= 2;
    }
    this.sumMs += t;
    this.sumPixels += n;
    this.perPixelMs = this.sumMs / this.sumPixels;
    this.trusted ||= wholePass || this.sumMs >= 2 * TILE_MS;
  }

  /** Predicted time of a pass at `scale` of a `width` x `height` frame, or null when unknown. */
  passMs(scale: number, width: number, height: number): number | null {
    return this.perPixelMs === null ? null : this.perPixelMs * width * height * scale * scale;
  }

  /**
   * The scale of the next pass. Moving: the largest whose frame fits the budget (dropping at once,
   * climbing one quantum a pass so the scale does not oscillate). Still: full scale when a full pass
   * fits STILL_PASS_MS, else the largest that does. Unknown cost: the current scale while moving,
   * full scale while still (the renderer restarts the pass once the cost is known, see trusted).
   * Below minScale only when even minScale would be too slow; then GUARD_SCALE.
   */
  scale(input: ScaleInput): number {
    const area = input.width * input.height;
    if (this.perPixelMs === null) return input.interactive ? input.current : 1;
    const target = input.interactive ? input.budgetMs : STILL_PASS_MS;
    const limit = input.interactive ? input.budgetMs * MOVING_FLOOR_FACTOR : STILL_PASS_MS;
    const ideal = Math.sqrt(target / (this.perPixelMs * area));
    const next = input.interactive && ideal > input.current ? Math.min(ideal, input.current + QUANTUM) : ideal;
    const floor =
      this.perPixelMs * area * input.minScale ** 2 > limit ? Math.min(GUARD_SCALE, input.minScale) : input.minScale;
    return Math.min(1, Math.max(floor, Math.floor(next / QUANTUM) * QUANTUM));
  }
}
