import type { SceneDocument, Vec3 } from '@sdfgraph/graph';
import { compileProgram } from './compile.js';
import { packBounds } from './plan/pack.js';
import { envFrom } from './plan/env.js';
import { evaluateIr, type CpuSample } from './eval/cpu.js';
import { add, normalize, scale } from './math/glslMath.js';

/** Evaluates a scene on the CPU with the same maths as its GLSL. */
export interface SceneEvaluator {
  /** The signed distance at `p`. */
  distance(p: Vec3): number;
  /** Distance, material and the primitive node nearest to `p`. */
  sample(p: Vec3): CpuSample;
  /** How many primitive distances one evaluation at `p` computes (what the culling bounds let through). */
  primitivesAt(p: Vec3): number;
  /** Sphere-traces a ray; returns the hit distance and node, or null on a miss. */
  raycast(
    origin: Vec3,
    dir: Vec3,
    options?: { maxSteps?: number; maxDistance?: number; epsilon?: number },
  ): { t: number; node: string | null } | null;
}

/**
 * Builds a CPU evaluator for a document at a given time (for tests, bounds, picking and meshing).
 * Returns the compiler's diagnostics instead when the document is invalid.
 *
 * @example
 * const ev = createEvaluator(doc);
 * if (ev.ok) console.log(ev.value.distance([0, 2, 0]));
 */
export function createEvaluator(
  doc: unknown,
  time = 0,
): { ok: true; value: SceneEvaluator } | { ok: false; diagnostics: import('@sdfgraph/graph').Diagnostic[] } {
  const program = compileProgram(doc, { target: 'snippet' });
  if (!program.result.ok) return { ok: false, diagnostics: program.result.diagnostics };
  const env = envFrom(doc as SceneDocument, time);
  const bounds = packBounds(program.culling, env);
  const packed = program.result.packUniforms(doc as SceneDocument, time);
  const sample = (p: Vec3) => {
    env.memo.clear();
    return evaluateIr(program.ir.root, program.culling, bounds, env, p);
  };
  const stepFactor = packed.stepFactor;
  const primitivesAt = (p: Vec3) => {
    const counter = { primitives: 0 };
    env.memo.clear();
    evaluateIr(program.ir.root, program.culling, bounds, env, p, counter);
    return counter.primitives;
  };
  return {
    ok: true,
    value: {
      sample,
      distance: (p) => sample(p).d,
      primitivesAt,
      raycast: (origin, dir, o = {}) => {
        const rd = normalize(dir);
        const maxSteps = o.maxSteps ?? 256;
        const maxDistance = o.maxDistance ?? 200;
        const eps = o.epsilon ?? 1e-4;
        let t = 0;
        for (let i = 0; i < maxSteps && t < maxDistance; i++) {
          const s = sample(add(origin, scale(rd, t)));
          if (Math.abs(s.d) < eps * Math.max(1, t)) return { t, node: s.node };
          t += s.d * stepFactor;
        }
        return null;
      },
    },
  };
}
