import { useEffect, useState } from 'react';
import { cameraFromDocument, RENDER_MODES, RENDER_OPTION_TABLE } from '@sdfgraph/renderer';
import { useEditor, useSlice } from '../useEditor';
import { effectiveOptions } from './renderOptions';

/** The pointer controls a viewer can pick here (the `controls` option, less 'none', which the options panel offers). */
const CAMERA_CONTROLS: Record<string, string> = { turntable: 'Turntable', trackball: 'Trackball', orbit: 'Orbit' };
const CONTROLS_DEFAULT = String(RENDER_OPTION_TABLE.find((d) => d.key === 'controls')?.default ?? 'turntable');

const round = (v: number[]) => v.map((c) => Math.round(c * 1000) / 1000) as [number, number, number];

/** Camera and time controls above the viewport. */
export function ViewportBar() {
  const editor = useEditor();
  const { docs, ui } = editor;
  const renderer = useSlice(editor.view, (s) => s.renderer);
  const usesTime = useSlice(editor.live.state, (s) => !!s.result?.usesTime);
  const mode = useSlice(docs, (s) => effectiveOptions(s.doc, {}).mode);
  const controls = useSlice(ui, (s) => String(s.viewer.controls ?? CONTROLS_DEFAULT));
  const [playing, setPlaying] = useState(false);
  useEffect(() => {
    if (!renderer) return;
    if (usesTime && playing) renderer.play();
    else renderer.pause();
  }, [renderer, usesTime, playing]);

  const reset = () => renderer?.setCamera(cameraFromDocument(docs.getState().doc));
  const store = () => {
    if (!renderer) return;
    const c = renderer.getCamera();
    const problem = docs
      .getState()
      .setCamera({ eye: round(c.eye), target: round(c.target), up: round(c.up), fov: Math.round(c.fov * 10) / 10 });
    if (problem)
      ui.getState().toast(
        `This view was not stored as the scene camera, since a scene file could not hold it: ${problem} Zoom in and try again.`,
        'error',
      );
    else ui.getState().toast('The scene now opens with this view.');
  };
  return (
    <div className="sg-panel-bar sg-viewport-bar" role="toolbar" aria-label="Viewport">
      <button type="button" disabled={!renderer} onClick={reset} title="Back to the scene's camera">
        Reset camera
      </button>
      <button
        type="button"
        disabled={!renderer}
        onClick={store}
        title="Store this view as the camera the scene opens with (undoable)"
      >
        Use view as scene camera
      </button>
      <span className="sg-grow" />
      {usesTime && (
        <button type="button" onClick={() => setPlaying(!playing)} aria-pressed={playing}>
          {playing ? 'Pause' : 'Play'}
        </button>
      )}
      <label className="sg-inline">
        <select
          aria-label="Camera controls"
          title={
            'Turntable: up stays up and the camera stays above the ground plane. ' +
            "Trackball: the paper's free rotation, which can roll and go below the ground. Kept in this browser."
          }
          value={controls}
          onChange={(e) => ui.getState().setViewerOption('controls', e.target.value)}
        >
          {Object.entries(CAMERA_CONTROLS).map(([value, label]) => (
            <option key={value} value={value}>
              {label}
            </option>
          ))}
          {!(controls in CAMERA_CONTROLS) && <option value={controls}>{controls}</option>}
        </select>
      </label>
      <label className="sg-inline">
        <select
          aria-label="View mode"
          value={mode}
          onChange={(e) => docs.getState().setRenderOption('mode', e.target.value)}
        >
          {RENDER_MODES.map((m) => (
            <option key={m} value={m}>
              {m}
            </option>
          ))}
        </select>
      </label>
    </div>
  );
}
