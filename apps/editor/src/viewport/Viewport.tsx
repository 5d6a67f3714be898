import { useEffect, useRef, useState, type PointerEvent } from 'react';
import { RaymarchRenderer } from '@sdfgraph/renderer';
import { useEditor, useSlice } from '../useEditor';
import { attachRenderer } from './attachRenderer';
import { StatsOverlay } from './StatsOverlay';
import { ResultNotice } from './ResultNotice';
import { ModeLegend } from './ModeLegend';
import { EmptySceneHint } from '../shared/EmptySceneHint';
import { emptySceneHint } from '../shared/emptyScene';
import { ViewportBar } from './ViewportBar';
import { LightHandles } from './LightHandles';
import { orbitByKey } from './keyboardOrbit';

/**
 * The live 3D view. Drag orbits (a turntable by default: up stays up, the camera stays above the
 * ground; the paper's trackball on request, in the viewport bar), click selects the node under the
 * pointer, double-click focuses depth of field there. The last good image stays while a new shader
 * compiles or fails.
 */
export function Viewport() {
  const editor = useEditor();
  const canvasRef = useRef<HTMLCanvasElement>(null);
  const hostRef = useRef<HTMLDivElement>(null);
  const error = useSlice(editor.view, (s) => s.error);
  const renderer = useSlice(editor.view, (s) => s.renderer);
  const [lost, setLost] = useState(false);
  // Bumped by "Restart the 3D view": a new canvas gets a new WebGL context.
  const [generation, setGeneration] = useState(0);
  const failing = useSlice(
    editor.live.state,
    (s) => s.diagnostics.find((d) => d.severity === 'error')?.message ?? null,
  );
  const shaderFailure = useSlice(editor.live.state, (s) => s.shaderErrors[0] ?? null);
  const hasImage = useSlice(editor.live.state, (s) => s.result !== null);
  // Nothing reaches the output: the hint says what to do, instead of the compile error over the old image.
  const empty = useSlice(editor.docs, (s) => emptySceneHint(s.doc) !== null);
  const down = useRef<{ x: number; y: number } | null>(null);

  useEffect(() => {
    const canvas = canvasRef.current;
    const host = hostRef.current;
    if (!canvas || !host) return;
    let r: RaymarchRenderer;
    try {
      // Live: compiles run in the background and frames are drawn in short tiles, so the page never waits on the GPU.
      r = new RaymarchRenderer(canvas, { live: true });
    } catch (e) {
      editor.view.setState({ renderer: null, error: (e as Error).message });
      return;
    }
    const rect = host.getBoundingClientRect();
    r.setSize(Math.max(1, rect.width), Math.max(1, rect.height));
    const detach = attachRenderer(editor, r);
    const offLost = r.on('contextlost', () => setLost(true));
    const offRestored = r.on('contextrestored', () => setLost(false));
    const ro = new ResizeObserver(([entry]) => {
      const { width, height } = entry.contentRect;
      if (width > 0 && height > 0) r.setSize(width, height);
    });
    ro.observe(host);
    r.start();
    setLost(false);
    return () => {
      ro.disconnect();
      offLost();
      offRestored();
      detach();
      r.dispose();
    };
  }, [editor, generation]);

  const point = (e: { clientX: number; clientY: number }) => {
    const rect = canvasRef.current!.getBoundingClientRect();
    return { x: e.clientX - rect.left, y: e.clientY - rect.top };
  };
  const onPointerDown = (e: PointerEvent) => {
    down.current = { x: e.clientX, y: e.clientY };
  };
  const onPointerUp = (e: PointerEvent) => {
    const start = down.current;
    down.current = null;
    if (!start || !renderer || e.button !== 0) return;
    // A drag moved the camera; only a click (no movement) picks.
    if (Math.hypot(e.clientX - start.x, e.clientY - start.y) > 4) return;
    const p = point(e);
    const hit = renderer.pick(p.x, p.y);
    if (hit?.nodeId) editor.docs.getState().select([hit.nodeId]);
    else if (!hit) editor.docs.getState().select([]);
  };
  const onDoubleClick = (e: { clientX: number; clientY: number }) => {
    if (!renderer) return;
    const p = point(e);
    const d = renderer.focusAt(p.x, p.y);
    if (d !== null) editor.ui.getState().toast(`Focus distance set to ${d.toFixed(2)}.`);
  };

  return (
    <section className="sg-viewport" aria-label="3D viewport">
      <ViewportBar />
      <div className="sg-viewport-host" ref={hostRef}>
        <canvas
          key={generation}
          ref={canvasRef}
          className="sg-viewport-canvas"
          data-testid="viewport-canvas"
          aria-label="Rendered scene: drag or arrow keys to rotate, wheel or +/- to zoom, click a surface to select its node"
          tabIndex={0}
          onPointerDown={onPointerDown}
          onPointerUp={onPointerUp}
          onDoubleClick={onDoubleClick}
          onContextMenu={(e) => e.preventDefault()}
          onKeyDown={(e) => {
            if (!renderer || e.ctrlKey || e.metaKey || e.altKey) return;
            const next = orbitByKey(renderer.getCamera(), e.key, renderer.getOptions().controls, renderer.getGround());
            if (!next) return;
            e.preventDefault();
            e.stopPropagation();
            renderer.setCamera(next);
          }}
        />
        <LightHandles hostRef={hostRef} />
        <StatsOverlay />
        <ResultNotice suppressed={empty || !!error || !!failing} />
        <ModeLegend />
        {empty && !error && <EmptySceneHint place="viewport" />}
        {error && (
          <div className="sg-viewport-message" role="alert">
            The 3D view is unavailable: {error}
          </div>
        )}
        {failing && !error && !empty && (
          <div className="sg-viewport-message is-stale" role="status">
            {hasImage ? 'Showing the last good image — the graph does not compile: ' : 'Nothing to draw yet — '}
            {failing}
          </div>
        )}
        {shaderFailure && !failing && !error && !lost && (
          <div className="sg-viewport-message is-stale" role="status" data-testid="shader-failure">
            Showing the last good image — the GPU rejected the shader
            {shaderFailure.nodeId ? ` at node ${shaderFailure.nodeId}` : ''}:{' '}
            {shaderFailure.message.replace(/^Shader: /, '')}
          </div>
        )}
        {lost && (
          <div className="sg-viewport-paused" role="alert" data-testid="view-paused">
            <strong>3D view paused</strong>
            <span>
              The graphics context was lost (the GPU was reset or is busy). Keep editing: nothing is lost, and the view
              comes back when the browser restores the context.
            </span>
            <button type="button" onClick={() => setGeneration((g) => g + 1)}>
              Restart the 3D view
            </button>
          </div>
        )}
      </div>
    </section>
  );
}
