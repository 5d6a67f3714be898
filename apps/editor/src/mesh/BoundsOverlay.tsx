import { useEffect, useState } from 'react';
import type { Box } from '@sdfgraph/mesh';
import type { ViewportRenderer } from '../viewport/rendererTypes';
import { projectBox, type Segment } from './projectBox';

/**
 * The export bounds as a wireframe box over the 3D view, projected with the view's camera. Drawn in
 * the dialog (the top layer, above the modal backdrop), fixed over the viewport's canvas, and redrawn
 * when the bounds, the camera or the canvas size change. Clicks pass through.
 */
export function BoundsOverlay({ box, renderer }: { box: Box | null; renderer: ViewportRenderer | null }) {
  const canvas = renderer?.canvas instanceof HTMLCanvasElement ? renderer.canvas : null;
  const [rect, setRect] = useState<DOMRect | null>(() => canvas?.getBoundingClientRect() ?? null);
  const [camera, setCamera] = useState(() => renderer?.getCamera() ?? null);
  useEffect(() => {
    if (!canvas || !renderer) return;
    const ro = new ResizeObserver(() => setRect(canvas.getBoundingClientRect()));
    ro.observe(canvas);
    const off = renderer.on('camera', () => setCamera(renderer.getCamera()));
    return () => {
      ro.disconnect();
      off();
    };
  }, [canvas, renderer]);
  if (!box || !rect || !camera || rect.width < 1 || rect.height < 1) return null;
  const segments: Segment[] = projectBox(box, camera, rect.width, rect.height);
  return (
    <svg
      className="sg-bounds-overlay"
      data-testid="mesh-bounds-overlay"
      style={{ left: rect.left, top: rect.top, width: rect.width, height: rect.height }}
      viewBox={`0 0 ${rect.width} ${rect.height}`}
      aria-hidden="true"
    >
      {segments.map((s, i) => (
        <line key={i} x1={s.x1} y1={s.y1} x2={s.x2} y2={s.y2} />
      ))}
    </svg>
  );
}
