import { Vector3, type PerspectiveCamera } from 'three';
import type { GroundPlane } from '@sdfgraph/compiler';
import type { Vec3 } from '@sdfgraph/graph';
import type { CameraState } from './camera.js';
import type { ViewControls } from './controls.js';
import { dollyTurntable, orbitTurntable, panTurntable } from './turntable.js';

/** Radians of orbit per pixel of drag, as a share of the element's height: a full height turns half a circle. */
const ORBIT_PER_HEIGHT = Math.PI;
/** Dolly factor per wheel "line" (deltaY of 100 pixels in Chromium). */
const WHEEL_FACTOR = 1.1;

/**
 * Pointer controls for the turntable (turntable.ts): left drag orbits, right or middle drag (or
 * shift + left) pans, the wheel dollies; one finger orbits, two pinch and pan. Each event moves the
 * three.js camera at once (no damping), so the view stops where the pointer stops.
 */
export class TurntableControls implements ViewControls {
  readonly target = new Vector3();
  private readonly listeners = new Set<() => void>();
  private readonly pointers = new Map<number, { x: number; y: number }>();
  private mode: 'orbit' | 'pan' = 'orbit';

  constructor(
    private readonly camera: PerspectiveCamera,
    private readonly element: HTMLElement,
    private readonly ground: () => GroundPlane | null,
  ) {
    // Touch drags must reach the handlers instead of scrolling the page.
    element.style.touchAction = 'none';
    element.addEventListener('pointerdown', this.onDown);
    element.addEventListener('pointermove', this.onMove);
    element.addEventListener('pointerup', this.onUp);
    element.addEventListener('pointercancel', this.onUp);
    element.addEventListener('wheel', this.onWheel, { passive: false });
  }

  addEventListener(_type: 'change', fn: () => void): void {
    this.listeners.add(fn);
  }

  /** Nothing to do per frame: every movement is applied by its event. */
  update(): void {}

  dispose(): void {
    const el = this.element;
    el.removeEventListener('pointerdown', this.onDown);
    el.removeEventListener('pointermove', this.onMove);
    el.removeEventListener('pointerup', this.onUp);
    el.removeEventListener('pointercancel', this.onUp);
    el.removeEventListener('wheel', this.onWheel);
    this.pointers.clear();
    this.listeners.clear();
  }

  private readonly onDown = (e: PointerEvent): void => {
    if (this.pointers.size === 0) this.mode = e.button === 0 && !e.shiftKey ? 'orbit' : 'pan';
    this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    // Drags that leave the canvas keep moving the view until the button is released.
    this.element.setPointerCapture?.(e.pointerId);
  };

  private readonly onMove = (e: PointerEvent): void => {
    const last = this.pointers.get(e.pointerId);
    if (!last) return;
    if (this.pointers.size >= 2) return this.pinch(e);
    const dx = e.clientX - last.x;
    const dy = e.clientY - last.y;
    this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    if (dx === 0 && dy === 0) return;
    const h = this.element.clientHeight || 1;
    const view = this.view();
    // Dragging right turns the scene to the right (the eye goes left); dragging down raises the eye.
    this.apply(
      this.mode === 'orbit'
        ? orbitTurntable(view, (-dx / h) * ORBIT_PER_HEIGHT, (dy / h) * ORBIT_PER_HEIGHT, this.ground())
        : panTurntable(view, dx, dy, h, this.ground()),
    );
  };

  /** Two pointers: the change in their spread dollies, the move of their midpoint pans. */
  private pinch(e: PointerEvent): void {
    const [a, b] = [...this.pointers.values()];
    const before = { mid: { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2 }, spread: Math.hypot(a.x - b.x, a.y - b.y) };
    this.pointers.set(e.pointerId, { x: e.clientX, y: e.clientY });
    const [c, d] = [...this.pointers.values()];
    const spread = Math.hypot(c.x - d.x, c.y - d.y);
    const mid = { x: (c.x + d.x) / 2, y: (c.y + d.y) / 2 };
    let view = this.view();
    if (spread > 0 && before.spread > 0) view = dollyTurntable(view, before.spread / spread, this.ground());
    this.apply(
      panTurntable(view, mid.x - before.mid.x, mid.y - before.mid.y, this.element.clientHeight || 1, this.ground()),
    );
  }

  private readonly onUp = (e: PointerEvent): void => {
    this.pointers.delete(e.pointerId);
    this.element.releasePointerCapture?.(e.pointerId);
  };

  private readonly onWheel = (e: WheelEvent): void => {
    e.preventDefault();
    // deltaMode 1 is lines, 2 pages; pixels otherwise.
    const lines = e.deltaMode === 1 ? e.deltaY : e.deltaMode === 2 ? e.deltaY * 10 : e.deltaY / 100;
    if (lines === 0) return;
    this.apply(dollyTurntable(this.view(), Math.pow(WHEEL_FACTOR, Math.max(-10, Math.min(10, lines))), this.ground()));
  };

  /** The view the three.js camera holds now (ViewController keeps it in step with the renderer's). */
  private view(): CameraState {
    const p = this.camera.position;
    const u = this.camera.up;
    const t = this.target;
    return { eye: [p.x, p.y, p.z], target: [t.x, t.y, t.z], up: [u.x, u.y, u.z], fov: this.camera.fov };
  }

  private apply(next: CameraState): void {
    const v = (x: Vec3) => x.every(Number.isFinite);
    if (!v(next.eye) || !v(next.target)) return;
    this.camera.position.set(...next.eye);
    this.camera.up.set(...next.up);
    this.target.set(...next.target);
    this.camera.lookAt(this.target);
    for (const fn of this.listeners) fn();
  }
}
