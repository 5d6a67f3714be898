import { createEvaluator } from '@sdfgraph/compiler';
import { animationFrame, formatDiagnostics, type Vec3 } from '@sdfgraph/graph';
import { readScene, UserError } from '../io.js';

/** Parses "x,y,z" into a point, or throws a UserError naming the bad argument. */
export function parsePoint(text: string): Vec3 {
  const parts = text.split(',').map((s) => s.trim());
  const nums = parts.map(Number);
  if (parts.length !== 3 || parts.some((s) => s === '') || nums.some((n) => !Number.isFinite(n))) {
    throw new UserError(`"${text}" is not a point; write X,Y,Z with three finite numbers, e.g. 0,1.5,-2`);
  }
  return nums as Vec3;
}

/** `sdfgraph eval FILE X,Y,Z ...`: the distance at each point, one per line. */
export function evalCommand(file: string, points: string[], opts: { time?: string }): number {
  const doc = readScene(file);
  const pts = points.map(parsePoint);
  const time = opts.time === undefined ? 0 : Number(opts.time);
  if (!Number.isFinite(time)) throw new UserError(`--time must be a finite number (got "${opts.time}")`);
  // The scene as its keyframes have it at --time; Time nodes read the animation's (looped) time.
  const frame = animationFrame(doc, time);
  const ev = createEvaluator(frame.doc, frame.time);
  if (!ev.ok) throw new UserError(`cannot evaluate ${file}:\n${formatDiagnostics(ev.diagnostics)}`);
  for (const p of pts) process.stdout.write(`${ev.value.distance(p)}\n`);
  return 0;
}
