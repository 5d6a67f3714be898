import type { Backend, BackendProgram, CompileOutcome, GpuFence, PendingCompile } from './backend/types.js';
import { ProgramCache } from './programCache.js';

const now = () => (typeof performance !== 'undefined' ? performance.now() : Date.now());

/** A program wanted for `code`; `settle` gets the outcome (`cached`: no compile was needed) and says whether it was used. */
export interface ProgramJob {
  code: string;
  settle(outcome: CompileOutcome, info: { ms: number; cached: boolean }): boolean;
}

/**
 * Where programs come from: the cache when the exact source was compiled before, else the driver.
 * In background mode a compile runs while the last good program keeps drawing; `poll` (called
 * every animation frame) finishes it once COMPLETION_STATUS_KHR says the driver is done, so the
 * status query that follows does not wait. Without the extension the status query waits for the
 * driver, so it is put off until the animation frame after the one that started the compile, for
 * the page to show that a compile is running. A newer job drops the one in flight.
 */
export class Programs {
  /** Shader programs handed to the driver since construction (cache answers do not count). */
  compiles = 0;
  private readonly cache: ProgramCache;
  private pending: {
    job: ProgramJob;
    handle: PendingCompile;
    since: number;
    polls: number;
    linked?: { outcome: CompileOutcome; warm: GpuFence };
  } | null = null;

  constructor(
    private readonly backend: Backend,
    private readonly background: boolean,
  ) {
    this.cache = new ProgramCache((p) => backend.release(p));
  }

  /**
   * Asks for `job.code`: settles at once from the cache, or in foreground mode after compiling now
   * (returning what settle returned); in background mode starts the compile and returns null.
   */
  request(job: ProgramJob, inUse: BackendProgram | null): boolean | null {
    if (this.pending?.job.code === job.code) {
      // The same source again (a newer edit that compiles to it): the compile in flight serves it.
      this.pending.job = job;
      return null;
    }
    this.cancel();
    const hit = this.cache.get(job.code);
    if (hit) return job.settle(hit, { ms: 0, cached: true });
    const handle = this.backend.startCompile(job.code);
    this.compiles++;
    this.pending = { job, handle, since: now(), polls: 0 };
    return this.background ? null : this.finish(inUse);
  }

  /** Finishes the compile in flight if the driver is done with it (see the class comment). */
  poll(inUse: BackendProgram | null): void {
    const p = this.pending;
    if (!p) return;
    p.polls++;
    if (p.linked) {
      if (p.linked.warm.done()) this.settle(p.linked.outcome);
      return;
    }
    if (p.polls < 2 || !this.backend.compileDone(p.handle)) return;
    const outcome = this.backend.finishCompile(p.handle);
    this.cache.put(p.job.code, outcome, inUse);
    const warm = outcome.ok ? this.backend.warmUp(outcome.program) : null;
    if (warm) p.linked = { outcome, warm };
    else this.settle(outcome);
  }

  private finish(inUse: BackendProgram | null): boolean {
    const outcome = this.backend.finishCompile(this.pending!.handle);
    this.cache.put(this.pending!.job.code, outcome, inUse);
    return this.settle(outcome);
  }

  private settle(outcome: CompileOutcome): boolean {
    const { job, since } = this.pending!;
    this.pending = null;
    return job.settle(outcome, { ms: now() - since, cached: false });
  }

  /** When the compile in flight started (performance.now()), or null. */
  get compilingSince(): number | null {
    return this.pending?.since ?? null;
  }

  /** Drops the compile in flight, if any. */
  cancel(): void {
    // A linked program stays in the cache; only a compile still under way is dropped.
    if (this.pending && !this.pending.linked) this.backend.cancelCompile(this.pending.handle);
    this.pending = null;
  }

  /** After a context loss: every program and the compile in flight died with the context. */
  forget(): void {
    this.pending = null;
    this.cache.forget();
  }

  dispose(): void {
    this.cancel();
    this.cache.dispose();
  }
}
