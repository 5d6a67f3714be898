import type { BackendProgram, CompileOutcome } from './backend/types.js';

/** How many compiled variants stay: a few modes and effects flipped back and forth, without holding every scene edited. */
export const PROGRAM_CACHE_SIZE = 8;

/**
 * Compile outcomes by the exact source compiled: a least-recently-used map (a JS Map keeps
 * insertion order, so re-inserting on use puts the newest last). Failures are kept too, so a
 * rejected variant is not handed to the driver again. The program in use is never evicted.
 */
export class ProgramCache {
  private readonly entries = new Map<string, CompileOutcome>();

  /**
   * `release` frees an evicted program's GL objects; `capacity` counts entries, failures
   * included.
   */
  constructor(
    private readonly release: (program: BackendProgram) => void,
    private readonly capacity = PROGRAM_CACHE_SIZE,
  ) {}

  /** The outcome for `code`, marked as the most recently used, or undefined when never compiled. */
  get(code: string): CompileOutcome | undefined {
    const hit = this.entries.get(code);
    if (hit) {
      this.entries.delete(code);
      this.entries.set(code, hit);
    }
    return hit;
  }

  /** Keeps an outcome, evicting the least recently used entries beyond the capacity (never this one nor `inUse`). */
  put(code: string, outcome: CompileOutcome, inUse: BackendProgram | null): void {
    this.entries.delete(code);
    this.entries.set(code, outcome);
    for (const [key, old] of this.entries) {
      if (this.entries.size <= this.capacity) break;
      if (key === code || (old.ok && old.program === inUse)) continue;
      this.entries.delete(key);
      if (old.ok) this.release(old.program);
    }
  }

  get size(): number {
    return this.entries.size;
  }

  /** Forgets every entry without releasing (after a context loss the programs are gone already). */
  forget(): void {
    this.entries.clear();
  }

  /** Releases every program and forgets them. */
  dispose(): void {
    for (const outcome of this.entries.values()) if (outcome.ok) this.release(outcome.program);
    this.entries.clear();
  }
}
