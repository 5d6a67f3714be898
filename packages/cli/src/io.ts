import { closeSync, fstatSync, openSync, readSync, writeFileSync } from 'node:fs';
import { formatDiagnostics, LIMITS, parseDocument, type SceneDocument } from '@sdfgraph/graph';
import { CATALOG } from '@sdfgraph/compiler';

/** A user-facing failure: printed without a stack trace, exit code 1. */
export class UserError extends Error {}

function cannotRead(file: string, e: unknown): UserError {
  const err = e as NodeJS.ErrnoException;
  const why = err.code === 'ENOENT' ? 'no such file' : err.code === 'EISDIR' ? 'it is a directory' : err.message;
  return new UserError(`cannot read ${file}: ${why}`);
}

function tooLarge(file: string, bytes?: number): UserError {
  const limit = `${LIMITS.fileBytes / 1024 / 1024} MB (${LIMITS.fileBytes} bytes)`;
  return new UserError(
    `cannot read ${file}: ${bytes === undefined ? 'it has more than' : `it has ${bytes} bytes, more than`} ${limit}, the limit for a scene file`,
  );
}

/**
 * Reads a file's bytes, or throws a UserError saying why it cannot be read. Never holds more than
 * LIMITS.fileBytes + 1 bytes: a regular file's size is checked first, and since /dev/zero, pipes
 * and FIFOs report size 0, the read itself stops one byte past the limit.
 */
export function readBytes(file: string): Uint8Array {
  let fd: number;
  try {
    fd = openSync(file, 'r');
  } catch (e) {
    throw cannotRead(file, e);
  }
  try {
    const stat = fstatSync(fd);
    if (stat.isDirectory()) throw cannotRead(file, { code: 'EISDIR' });
    if (stat.isFile() && stat.size > LIMITS.fileBytes) throw tooLarge(file, stat.size);
    const buf = Buffer.allocUnsafe(LIMITS.fileBytes + 1);
    let n = 0;
    while (n < buf.length) {
      const got = readSync(fd, buf, n, buf.length - n, null);
      if (got === 0) break;
      n += got;
    }
    if (n > LIMITS.fileBytes) throw tooLarge(file);
    return buf.subarray(0, n);
  } catch (e) {
    throw e instanceof UserError ? e : cannotRead(file, e);
  } finally {
    closeSync(fd);
  }
}

/** Reads and validates a scene file, or throws a UserError listing every problem. */
export function readScene(file: string): SceneDocument {
  const r = parseDocument(readBytes(file), CATALOG);
  if (!r.ok) throw new UserError(`${file} is not a valid scene:\n${formatDiagnostics(r.errors)}`);
  return r.value;
}

/** Writes text to a file or stdout. */
export function writeOut(text: string, out?: string): void {
  if (out) {
    try {
      writeFileSync(out, text);
    } catch (e) {
      throw new UserError(`cannot write ${out}: ${(e as Error).message}`);
    }
  } else process.stdout.write(text);
}
