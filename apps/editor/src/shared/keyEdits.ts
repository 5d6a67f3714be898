import {
  findTrack,
  moveKey,
  removeKey,
  setKey,
  setKeyEase,
  type Animation,
  type AnimationEase,
  type AnimationEdit,
  type AnimationTarget,
  type AnimationValue,
  type CameraChannel,
  type ParamValue,
} from '@sdfgraph/graph';
import type { Editor } from '../editor';
import type { KeyRef } from '../store/playback';

/**
 * The timeline's edits as editor actions: each builds the new `animation` block with the graph's pure
 * ops and hands it to the document store (checked like a file, one undo step). A refusal is toasted.
 */

const round3 = (v: number) => Math.round(v * 1000) / 1000;

function commit(editor: Editor, edit: AnimationEdit): boolean {
  const problem = edit.ok ? editor.docs.getState().setAnimation(edit.animation) : edit.reason;
  if (problem) editor.ui.getState().toast(problem, 'error');
  return !problem;
}

/** Whether a value can be a key (numbers and three-number lists; bools and options cannot). */
export const isKeyValue = (v: ParamValue): v is AnimationValue =>
  typeof v === 'number' || (Array.isArray(v) && v.length === 3);

/**
 * Sets (adds or replaces) the key of `target` at the playhead; returns null or why it was refused.
 * `round` (an int param) makes a new track round its values to whole numbers.
 */
export function keyAtPlayhead(
  editor: Editor,
  target: AnimationTarget,
  value: AnimationValue,
  round = false,
): string | null {
  const { time } = editor.playback.getState();
  const edit = setKey(editor.docs.getState().doc.animation, target, time, value, undefined, round);
  return edit.ok ? editor.docs.getState().setAnimation(edit.animation) : edit.reason;
}

/** Keys the camera's eye, target and fov at the playhead from the viewport's current view (one undo step). */
export function keyCamera(editor: Editor): void {
  const r = editor.view.getState().renderer;
  if (!r) return;
  const c = r.getCamera();
  const values: Record<CameraChannel, AnimationValue> = {
    eye: c.eye.map(round3) as [number, number, number],
    target: c.target.map(round3) as [number, number, number],
    fov: Math.round(c.fov * 10) / 10,
  };
  const { docs } = editor;
  docs.getState().beginGesture();
  try {
    // Camera tracks start from the scene's camera block: keying the first view also stores it there.
    if (!docs.getState().doc.camera) {
      const problem = docs
        .getState()
        .setCamera({ eye: values.eye as [number, number, number], target: values.target as [number, number, number] });
      if (problem) return void editor.ui.getState().toast(problem, 'error');
    }
    const time = editor.playback.getState().time;
    let animation = docs.getState().doc.animation;
    for (const channel of ['eye', 'target', 'fov'] as const) {
      const edit = setKey(animation, { camera: channel }, time, values[channel]);
      if (!edit.ok) return void editor.ui.getState().toast(edit.reason, 'error');
      animation = edit.animation;
    }
    commit(editor, { ok: true, animation: animation! });
  } finally {
    docs.getState().endGesture();
  }
}

/** Deletes a key (and its track when it was the last one); the selection goes. */
export function deleteKey(editor: Editor, ref: KeyRef): void {
  const animation = editor.docs.getState().doc.animation;
  if (!animation) return;
  if (commit(editor, { ok: true, animation: removeKey(animation, ref.track, ref.key) }))
    editor.playback.getState().select(null);
}

/** Moves a key to time `t`; the selection follows it. */
export function moveKeyTo(editor: Editor, ref: KeyRef, t: number): void {
  const animation = editor.docs.getState().doc.animation;
  if (!animation) return;
  const edit = moveKey(animation, ref.track, ref.key, t);
  if (commit(editor, edit) && edit.key !== undefined)
    editor.playback.getState().select({ track: ref.track, key: edit.key });
}

/** Sets how a key eases into the next one. */
export function easeKey(editor: Editor, ref: KeyRef, ease: AnimationEase): void {
  const animation = editor.docs.getState().doc.animation;
  if (animation) commit(editor, { ok: true, animation: setKeyEase(animation, ref.track, ref.key, ease) });
}

/** Whether `target` has a track, and whether one of its keys lies at the playhead time `t`. */
export function keyState(
  animation: Animation | undefined,
  target: AnimationTarget,
  t: number,
): 'none' | 'track' | 'key' {
  const index = findTrack(animation, target);
  if (index < 0) return 'none';
  return animation!.tracks[index].keys.some((k) => Math.abs(k.t - t) < 1e-6) ? 'key' : 'track';
}
