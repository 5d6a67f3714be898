import { LIMITS } from './limits.js';
import type { Diagnostic } from './types.js';

/** Builds an error diagnostic; `nodeId` and `definition` are left out when absent. */
export const error = (
  code: string,
  path: string,
  message: string,
  nodeId?: string,
  definition?: string,
): Diagnostic => ({
  severity: 'error',
  code,
  path,
  message,
  ...(nodeId !== undefined ? { nodeId } : {}),
  ...(definition !== undefined ? { definition } : {}),
});

/** Quotes text from the file for a message: escaped (no newlines or control characters) and cut to 64 characters. */
export const quote = (text: string): string => JSON.stringify(text.length > 64 ? `${text.slice(0, 64)}…` : text);

/** Collects diagnostics up to LIMITS.diagnostics, then one note that more were left out. */
export class Report {
  readonly list: Diagnostic[] = [];
  full = false;
  add(d: Diagnostic): void {
    if (this.list.length < LIMITS.diagnostics) this.list.push(d);
    else this.full = true;
  }
  done(): Diagnostic[] {
    if (!this.full) return this.list;
    const note = error(
      'too-many-problems',
      '(document)',
      `Only the first ${LIMITS.diagnostics} problems are listed; fix them and check the file again to see the rest.`,
    );
    return [...this.list, note];
  }
}
