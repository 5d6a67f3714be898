import { useEffect, useState, type PointerEvent, type RefObject } from 'react';
import type { Vec3 } from '@sdfgraph/graph';
import { useEditor, useSlice } from '../useEditor';
import { movePointLight, projectPoint, unprojectPoint } from './lightHandle';

/** What a drag keeps: the light, and its depth along the view (it moves in the plane facing the camera). */
interface Drag {
  index: number;
  depth: number;
}

/**
 * A handle over the viewport at each point light of the scene: drag it to move the light in the plane
 * that faces the camera through it (one undo step a drag). Hidden where the light is behind the camera.
 */
export function LightHandles({ hostRef }: { hostRef: RefObject<HTMLDivElement | null> }) {
  const editor = useEditor();
  const { docs } = editor;
  const renderer = useSlice(editor.view, (s) => s.renderer);
  const lights = useSlice(docs, (s) => s.doc.lights);
  const [, redraw] = useState(0);
  const [drag, setDrag] = useState<Drag | null>(null);
  // The handles follow the camera (orbit, zoom) and the viewport's size.
  useEffect(() => renderer?.on('camera', () => redraw((n) => n + 1)), [renderer]);
  useEffect(() => {
    const host = hostRef.current;
    if (!host || typeof ResizeObserver === 'undefined') return;
    const observer = new ResizeObserver(() => redraw((n) => n + 1));
    observer.observe(host);
    return () => observer.disconnect();
  }, [hostRef]);
  const host = hostRef.current;
  if (!renderer || !host || !lights?.some((l) => l.type === 'point')) return null;
  const camera = renderer.getCamera();
  const { clientWidth: width, clientHeight: height } = host;

  const pointerAt = (e: PointerEvent) => {
    const box = host.getBoundingClientRect();
    return { x: e.clientX - box.left, y: e.clientY - box.top };
  };
  const onMove = (e: PointerEvent) => {
    const current = docs.getState().doc.lights;
    if (!drag || !current) return;
    const { x, y } = pointerAt(e);
    const position = unprojectPoint(camera, x, y, drag.depth, width, height);
    // Millimetre steps keep the saved file readable.
    const rounded = position.map((c) => Math.round(c * 1000) / 1000) as Vec3;
    docs.getState().setLights(movePointLight(current, drag.index, rounded));
  };
  const onEnd = () => {
    if (!drag) return;
    setDrag(null);
    docs.getState().endGesture();
  };

  return (
    <>
      {lights.map((l, i) => {
        if (l.type !== 'point') return null;
        const at = projectPoint(camera, l.position, width, height);
        if (!at || at.x < 0 || at.y < 0 || at.x > width || at.y > height) return null;
        const rgb = l.color.map((c) => Math.round(255 * Math.min(1, c))).join(', ');
        return (
          <button
            key={i}
            type="button"
            className="sg-light-handle"
            aria-label={`Move light ${i + 1} (point light)`}
            title={`Light ${i + 1}: drag to move it`}
            data-testid={`light-handle-${i + 1}`}
            style={{ left: at.x, top: at.y, background: `rgb(${rgb})` }}
            onPointerDown={(e) => {
              if (e.button !== 0) return;
              e.stopPropagation();
              e.currentTarget.setPointerCapture(e.pointerId);
              docs.getState().beginGesture();
              setDrag({ index: i, depth: at.depth });
            }}
            onPointerMove={onMove}
            onPointerUp={onEnd}
            onPointerCancel={onEnd}
          />
        );
      })}
    </>
  );
}
