import { useEffect, useState } from 'react';
import { useEditor, useSlice } from '../useEditor';

interface Shown {
  fps: number;
  ms: number | null;
  timer: string;
  scale: number;
  frames: number;
  compiles: number;
  /** How long the shader compile in flight has run, or null. */
  compilingMs: number | null;
}

/** Refresh period: quick enough for the compile timer to count tenths of a second. */
const REFRESH_MS = 250;

/**
 * FPS, frame time, scale, accumulated frames and compiles in the viewport corner, and while a shader
 * compiles (the last good image stays meanwhile) how long it has been compiling.
 */
export function StatsOverlay() {
  const editor = useEditor();
  const renderer = useSlice(editor.view, (s) => s.renderer);
  const pending = useSlice(editor.live.state, (s) => s.pending);
  const [shown, setShown] = useState<Shown | null>(null);
  useEffect(() => {
    if (!renderer) return;
    let last = { frames: renderer.stats.frames, t: performance.now() };
    const id = setInterval(() => {
      const s = renderer.stats;
      const t = performance.now();
      const fps = ((s.frames - last.frames) * 1000) / Math.max(1, t - last.t);
      last = { frames: s.frames, t };
      setShown({
        fps,
        ms: s.frameTimeMs,
        timer: s.timer,
        scale: s.scale,
        frames: s.accumulatedFrames,
        compiles: s.compiles,
        compilingMs: s.compilingMs,
      });
    }, REFRESH_MS);
    return () => clearInterval(id);
  }, [renderer]);
  if (!shown) return null;
  const fps = shown.fps > 0 ? `${shown.fps.toFixed(0)} fps` : 'idle';
  const ms = shown.ms === null ? '— ms' : `${shown.ms.toFixed(1)} ms ${shown.timer}`;
  const scale = `${Math.round(shown.scale * 100)}%`;
  return (
    <div className="sg-stats" role="group" aria-label="Render statistics" data-testid="stats">
      <Stat
        label={`Frame rate: ${fps}`}
        tip="Frames drawn per second. Idle: nothing changed, so nothing is being redrawn."
      >
        {fps}
      </Stat>
      <Stat
        label={`Frame time: ${ms}`}
        tip={
          `Time to draw the last frame, measured on the ` +
          `${shown.timer === 'gpu' ? 'GPU (a timer query)' : 'CPU (no GPU timer here, so it includes waiting)'}.`
        }
      >
        {ms}
      </Stat>
      <Stat
        label={`Render scale: ${scale}`}
        tip="Resolution the view draws at, as a share of its size; lowered while you drag so the view keeps up, raised again when you stop."
      >
        {scale}
      </Stat>
      <Stat
        label={`Frames accumulated: ${shown.frames}`}
        tip="Frames added up for the still picture (anti-aliasing and soft effects sharpen as they accumulate)."
      >
        {`${shown.frames}×`}
      </Stat>
      <Stat
        label={`Shader compiles: ${shown.compiles}`}
        tip="Shaders compiled so far: structure changes recompile, param changes never do."
      >
        {`${shown.compiles}c`}
      </Stat>
      {shown.compilingMs !== null ? (
        <span className="sg-stats-pending" role="status" data-testid="compiling">
          compiling {(shown.compilingMs / 1000).toFixed(1)} s
        </span>
      ) : (
        pending && <span className="sg-stats-pending">compiling…</span>
      )}
    </div>
  );
}

/** One figure: its tooltip says what it measures, its accessible name says it in words. */
function Stat({ label, tip, children }: { label: string; tip: string; children: string }) {
  return (
    <span role="img" aria-label={label} title={`${label}. ${tip}`}>
      {children}
    </span>
  );
}
