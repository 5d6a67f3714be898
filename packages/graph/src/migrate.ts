import { migrateV1 } from './migrations/v1.js';
import type { Diagnostic } from './types.js';

/** The format version this build writes (2 added definitions, lights, materials and animation). */
export const CURRENT_VERSION = 2;

/** A pure function that turns a document of version N into one of version N+1. */
export type Migration = (doc: Record<string, unknown>) => Record<string, unknown>;

/** Migrations indexed by the version they upgrade *from*: `MIGRATIONS[1]` turns v1 into v2. */
export const MIGRATIONS: Readonly<Record<number, Migration>> = { 1: migrateV1 };

/**
 * Brings a parsed document up to `target`, one version at a time.
 * Documents from a newer version are refused rather than guessed at.
 */
export function migrateDocument(
  doc: Record<string, unknown>,
  migrations: Readonly<Record<number, Migration>> = MIGRATIONS,
  target = CURRENT_VERSION,
): { ok: true; doc: Record<string, unknown> } | { ok: false; error: Diagnostic } {
  const version = doc.version;
  if (typeof version !== 'number' || !Number.isInteger(version) || version < 1) {
    return {
      ok: false,
      error: {
        severity: 'error',
        code: 'bad-version',
        path: 'version',
        message: 'The file has no valid format version (expected a whole number such as 1).',
      },
    };
  }
  if (version > target) {
    return {
      ok: false,
      error: {
        severity: 'error',
        code: 'newer-version',
        path: 'version',
        message:
          `This file was written by a newer sdfgraph (format version ${version}); this build reads versions up to ` +
          `${target}. Update sdfgraph to open it.`,
      },
    };
  }
  let current = doc;
  for (let v = version; v < target; v++) {
    const step = migrations[v];
    if (!step) {
      return {
        ok: false,
        error: {
          severity: 'error',
          code: 'no-migration',
          path: 'version',
          message: `No migration from format version ${v} to ${v + 1} exists.`,
        },
      };
    }
    current = { ...step(current), version: v + 1 };
  }
  return { ok: true, doc: current };
}
