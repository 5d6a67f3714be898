import type { PerspectiveCamera, Vector3 } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { TrackballControls } from 'three/examples/jsm/controls/TrackballControls.js';
import type { GroundPlane } from '@sdfgraph/compiler';
import { TurntableControls } from './turntableControls.js';

/** The kinds of pointer controls (the `controls` render option, less 'none'). */
export type ControlsKind = 'turntable' | 'trackball' | 'orbit';

/** What the renderer needs from either control: a target, per-frame update, change events. */
export interface ViewControls {
  readonly target: Vector3;
  update(): void;
  handleResize?(): void;
  addEventListener(type: 'change', fn: () => void): void;
  dispose(): void;
}

/**
 * Mouse/touch camera controls on the canvas: the turntable (turntableControls.ts: up stays up, the
 * eye stays above `ground`), three's TrackballControls (the paper's "Trackball Camera", 3.2: free,
 * it rolls and goes anywhere) or OrbitControls. The camera object only carries the view; the shader
 * reads it back through uniforms.
 */
export function createControls(
  kind: ControlsKind,
  camera: PerspectiveCamera,
  element: HTMLElement,
  onChange: () => void,
  ground: () => GroundPlane | null = () => null,
): ViewControls {
  if (kind === 'turntable') {
    const c = new TurntableControls(camera, element, ground);
    c.addEventListener('change', onChange);
    return c;
  }
  if (kind === 'orbit') {
    const c = new OrbitControls(camera, element);
    c.enableDamping = true;
    c.dampingFactor = 0.12;
    c.addEventListener('change', onChange);
    return c as unknown as ViewControls;
  }
  const c = new TrackballControls(camera, element);
  c.rotateSpeed = 3;
  c.zoomSpeed = 1.2;
  c.panSpeed = 0.8;
  c.staticMoving = false;
  c.dynamicDampingFactor = 0.2;
  c.addEventListener('change', onChange);
  return c as unknown as ViewControls;
}
