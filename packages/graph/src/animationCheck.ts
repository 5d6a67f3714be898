import { loopRange, sameTarget, type AnimationTarget, type AnimationTrack, type AnimationValue } from './animation.js';
import { LIMITS } from './limits.js';
import type { Catalog, ParamSpec } from './signature.js';
import type { Diagnostic, SceneDocument } from './types.js';
import { checkParam } from './checkParam.js';

/** What a track's values must be: a number or three numbers, and the range they must lie in. */
type ValueRule = {
  shape: 'number' | 'vec3';
  check: (v: AnimationValue) => string | null;
  /** The target in words, for messages: `param "radius" of node "ball" (Sphere)`. */
  what: string;
  nodeId?: string;
};

const error = (code: string, path: string, message: string, nodeId?: string): Diagnostic => ({
  severity: 'error',
  code,
  path,
  message,
  ...(nodeId !== undefined ? { nodeId } : {}),
});

const quote = (text: string): string => JSON.stringify(text.length > 64 ? `${text.slice(0, 64)}…` : text);

/**
 * The param types a track may animate: those a uniform carries (bools and enums change shader code). Ints
 * are float uniform slots too (lower.ts); their tracks round, so every frame holds a whole number.
 */
const ANIMATABLE = new Set<ParamSpec['type']>(['float', 'int', 'vec3', 'color']);

/** Whether a param can be keyframed (a float, int, vec3 or colour param: a uniform, so playing never recompiles). */
export function isAnimatable(spec: ParamSpec): boolean {
  return ANIMATABLE.has(spec.type);
}

/**
 * Checks a document's `animation` block (already structurally valid) against the document and the
 * catalog: the loop lies within the duration; each track targets an existing node's float, int, vec3 or
 * colour param (an int's track with `"round": true`), or the camera (which the document must then have), and no two tracks the same one;
 * keys are in increasing time within the duration, and each value has its target's type and range.
 * Every diagnostic has the JSON path of what is wrong, e.g. `animation.tracks[2].keys[1].t`.
 *
 * @example
 * checkAnimation(doc, catalog).map((d) => `${d.path}: ${d.message}`);
 */
export function checkAnimation(doc: SceneDocument, catalog: Catalog): Diagnostic[] {
  const animation = doc.animation;
  if (!animation) return [];
  const out: Diagnostic[] = [];
  const { duration } = animation;
  if (animation.loop) {
    const [start, end] = loopRange(animation);
    if (!(start >= 0 && end <= duration && start < end))
      out.push(
        error(
          'bad-loop',
          'animation.loop',
          `The animation's loop [${start}, ${end}] must have its start before its end, both from 0 to the duration ${duration}.`,
        ),
      );
  }
  const nodes = new Map(doc.nodes.map((n) => [n.id, n]));
  const seen: AnimationTarget[] = [];
  animation.tracks.forEach((track, i) => {
    // A broken file of 20000 keys would otherwise list 20000 problems; validateGraph caps the rest.
    if (out.length >= LIMITS.diagnostics) return;
    const path = `animation.tracks[${i}]`;
    const rule = targetRule(doc, catalog, nodes, track, path, out);
    if (!rule) return;
    const earlier = seen.findIndex((s) => sameTarget(s, track.target));
    if (earlier >= 0) {
      out.push(
        error(
          'duplicate-track',
          `${path}.target`,
          `Track ${i} animates ${rule.what}, as track ${earlier} does.`,
          rule.nodeId,
        ),
      );
      return;
    }
    seen.push(track.target);
    checkKeys(track, rule, duration, path, out);
  });
  return out;
}

/** The rule for a track's values, or null after reporting why its target cannot be animated. */
function targetRule(
  doc: SceneDocument,
  catalog: Catalog,
  nodes: ReadonlyMap<string, SceneDocument['nodes'][number]>,
  track: AnimationTrack,
  path: string,
  out: Diagnostic[],
): ValueRule | null {
  const target = track.target;
  if ('camera' in target) {
    const what = `the camera's ${target.camera}`;
    if (!doc.camera) {
      out.push(
        error(
          'no-camera',
          `${path}.target`,
          `Track animates ${what}, but the scene has no "camera" block to start from.`,
        ),
      );
      return null;
    }
    if (target.camera === 'fov')
      return {
        shape: 'number',
        what,
        check: (v) => (typeof v === 'number' && v >= 10 && v <= 120 ? null : `must be between 10 and 120 degrees`),
      };
    return { shape: 'vec3', what, check: () => null };
  }
  const node = nodes.get(target.node);
  if (!node) {
    out.push(
      error(
        'unknown-track-node',
        `${path}.target.node`,
        `Track animates node ${quote(target.node)}, which does not exist.`,
      ),
    );
    return null;
  }
  const sig = catalog.get(node.kind);
  // A node of unknown kind is reported where it stands; its tracks cannot be checked further.
  if (!sig) return null;
  const spec = sig.params.find((p) => p.name === target.param);
  const what = `param "${target.param}" of node "${node.id}" (${sig.title})`;
  if (!spec) {
    out.push(
      error('unknown-track-param', `${path}.target.param`, `Track animates ${what}, which has no such param.`, node.id),
    );
    return null;
  }
  if (!isAnimatable(spec)) {
    out.push(
      error(
        'not-animatable',
        `${path}.target.param`,
        `Track animates ${what}, ${/^[aeiou]/.test(spec.type) ? 'an' : 'a'} ${spec.type} param; only float, int, vec3 and colour params can be animated.`,
        node.id,
      ),
    );
    return null;
  }
  if (spec.type === 'int' && track.round !== true) {
    // Without rounding, the values between two keys would be fractions, which an int param refuses.
    out.push(
      error(
        'int-track-not-rounded',
        path,
        `Track animates ${what}, an int param: give the track "round": true so that its values between keys are whole numbers.`,
        node.id,
      ),
    );
    return null;
  }
  const shape = spec.type === 'float' || spec.type === 'int' ? 'number' : 'vec3';
  return { shape, what, nodeId: node.id, check: (v) => checkParam(spec, v) };
}

function checkKeys(track: AnimationTrack, rule: ValueRule, duration: number, path: string, out: Diagnostic[]): void {
  let previous = -Infinity;
  track.keys.forEach((key, j) => {
    if (out.length >= LIMITS.diagnostics) return;
    const at = `${path}.keys[${j}]`;
    if (key.t < 0 || key.t > duration)
      out.push(
        error(
          'key-outside',
          `${at}.t`,
          `Key ${j} of ${rule.what} is at ${key.t} s, outside the animation (0 to ${duration} s).`,
          rule.nodeId,
        ),
      );
    else if (key.t <= previous)
      out.push(
        error(
          'keys-out-of-order',
          `${at}.t`,
          `Key ${j} of ${rule.what} is at ${key.t} s, not after key ${j - 1} at ${previous} s: keys must be in increasing time.`,
          rule.nodeId,
        ),
      );
    previous = Math.max(previous, key.t);
    const isNumber = typeof key.value === 'number';
    if (isNumber !== (rule.shape === 'number')) {
      const expected = rule.shape === 'number' ? 'a number' : 'a list of three numbers';
      out.push(
        error('bad-key-value', `${at}.value`, `Key ${j} of ${rule.what}: the value must be ${expected}.`, rule.nodeId),
      );
      return;
    }
    const problem = rule.check(key.value);
    if (problem)
      out.push(error('bad-key-value', `${at}.value`, `Key ${j} of ${rule.what}: the value ${problem}.`, rule.nodeId));
  });
}
