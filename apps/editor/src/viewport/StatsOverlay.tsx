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
      setShown({ fps, ms: s.frameTimeMs, timer: s.timer, scale: s.scale, frames: s.accumulatedFrames, compiles: s.compiles, compilingMs: s.compilingMs });
    }, REFRESH_MS);
    return () => clearInterval(id);
  }, [renderer]);
  if (!shown) return null;
  return (
    <div className="sg-stats" aria-label="Render statistics" data-testid="stats">
      <span>{shown.fps > 0 ? `${shown.fps.toFixed(0)} fps` : 'idle'}</span>
      <span>{shown.ms === null ? '— ms' : `${shown.ms.toFixed(1)} ms ${shown.timer}`}</span>
      <span>{Math.round(shown.scale * 100)}%</span>
      <span title="Progressive frames accumulated">{shown.frames}×</span>
      <span title="Shader compiles">{shown.compiles}c</span>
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
