import type { DrawSize, Rect, UniformValues } from './backend/types.js';

/**
 * One pass of progressive accumulation: every pixel of `size` drawn once with the same uniforms
 * (camera, time, jitter frame), in tiles that cover it row band by row band from the bottom. A band
 * narrower than a row is a run of one row, for scenes where even a row is too slow for one draw.
 */
export class Pass {
  private x = 0;
  private y = 0;
  /** Timed tiles' milliseconds, summed (the pass's time when every tile was timed). */
  ms = 0;

  constructor(
    readonly size: DrawSize,
    /** Index of this frame in the accumulation (0 replaces what was there). */
    readonly frame: number,
    readonly uniforms: UniformValues,
    readonly scale: number,
    readonly interactive: boolean,
    /** Begun before the cost was known: the renderer may restart it at another scale. */
    public provisional: boolean,
  ) {}

  /** Blend weight of this frame: the running mean of frame + 1 frames. */
  get weight(): number {
    return 1 / (this.frame + 1);
  }

  get done(): boolean {
    return this.y >= this.size.height;
  }

  /** The next tile of about `pixels` pixels (never empty while the pass is not done). */
  nextTile(pixels: number): Rect {
    const { width, height } = this.size;
    if (this.x === 0 && pixels >= width) {
      const rows = Math.min(height - this.y, Math.max(1, Math.floor(pixels / width)));
      const tile = { x: 0, y: this.y, width, height: rows };
      this.y += rows;
      return tile;
    }
    const run = Math.min(width - this.x, Math.max(1, Math.floor(pixels)));
    const tile = { x: this.x, y: this.y, width: run, height: 1 };
    this.x += run;
    if (this.x >= width) {
      this.x = 0;
      this.y++;
    }
    return tile;
  }

  /** Pixels drawn so far. */
  get covered(): number {
    return this.y * this.size.width + this.x;
  }

  /** Pixels of the whole pass. */
  get pixels(): number {
    return this.size.width * this.size.height;
  }
}
