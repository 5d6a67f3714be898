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

/**
 * What a grown tile may take even if all of the last one's time turns out to be drawing, so that a
 * wrong split of a tile's time into wait and drawing (see FrameCost.observe) does not make a draw
 * that holds the GPU past a long task's 50 ms.
 */
export const TILE_LIMIT_MS = 48;

/** The first tiles after a cost change: this many pixels, then at most TILE_GROWTH times the last. */
export const FIRST_TILE_PIXELS = 64;
export const MIN_TILE_PIXELS = 16;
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
 * the last, counting as drawing only the time beyond the quickest tile's, see observe); passes are
 * scaled from the average over recent tiles (total time over total pixels,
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
  /** The quickest timed tile since the reset: what a tile costs whatever its size (see observe). */
  private waitMs = Infinity;
  /** A grown tile's time grew with it: tiles now grow only as far as TILE_LIMIT_MS allows. */
  private drawBound = false;
  private last: { n: number; t: number } | null = null;
  private sumMs = 0;
  private sumPixels = 0;

  /** A new shader: what was learnt says nothing about the next draws. */
  reset(): void {
    this.perPixelMs = null;
    this.trusted = false;
    this.tile = FIRST_TILE_PIXELS;
    this.warm = false;
    this.waitMs = Infinity;
    this.drawBound = false;
    this.last = null;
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

  /**
   * A tile of `pixels` took `ms` from draw to finish; `wholePass` when it was a whole pass.
   *
   * The time of a tile is a wait plus its drawing: the fence is polled from later tasks, the draw
   * queues behind other contexts' work (the live view's tiles while an export runs, a read of the
   * last frame), and none of that grows with the tile. Counted as drawing, a wait of TILE_MS or more
   * would shrink every tile to MIN_TILE_PIXELS and a frame to hundreds of tiles, each paying the
   * wait again. So the quickest tile since the reset stands for the wait (tiles start small, so it
   * holds little drawing), only the time beyond it counts as drawing (an affine cost model, wait +
   * pixels x cost), and a tile grows to what TILE_MS of drawing allows, by at most TILE_GROWTH, and
   * to at most TILE_LIMIT_MS if all of its time were drawing after all. A wait past TILE_LIMIT_MS
   * would forbid all growth, so a tile may still double (a probe) until one that grew took as much
   * longer as it grew (drawBound): a wrong split then costs one draw of twice the last.
   */
  observe(pixels: number, ms: number, wholePass: boolean): void {
    if (!this.warm) {
      this.warm = true;
      return;
    }
    const t = Math.max(ms, 0.05);
    const n = Math.max(1, pixels);
    this.waitMs = Math.min(this.waitMs, t);
    const drawMs = Math.max(t - this.waitMs, 0.05);
    const fits = Math.max((TILE_MS * n) / drawMs, (TILE_MS * n) / t);
    const last = this.last;
    // A tile that doubled and took about twice as long: its time is drawing, not the wait.
    this.drawBound ||= !!last && n >= 1.5 * last.n && t >= 0.75 * (n / last.n) * last.t;
    const probe = this.drawBound ? 0 : 2;
    const bound = this.tile * Math.min(TILE_GROWTH, Math.max(probe, TILE_LIMIT_MS / t));
    this.tile = Math.round(Math.max(MIN_TILE_PIXELS, Math.min(fits, bound)));
    this.last = { n, t };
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
