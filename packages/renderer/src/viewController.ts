import { PerspectiveCamera } from 'three';
import type { GroundPlane } from '@sdfgraph/compiler';
import { DEFAULT_CAMERA, normalizeCamera, type CameraState } from './camera.js';
import { createControls, type ControlsKind, type ViewControls } from './controls.js';

const now = () => (typeof performance !== 'undefined' ? performance.now() : Date.now());

/**
 * The view: the camera state the shader reads, mirrored on a three.js camera that the mouse
 * controls (the turntable by default; the paper's trackball, 3.2, on request) drive. Remembers when
 * the user last moved it, so the renderer knows when the view is still. Views set from outside
 * (a document's camera) are kept exactly, even below the ground: only the user's moves are held
 * above it.
 */
export class ViewController {
  /** performance.now() of the last user movement. */
  lastMove = -Infinity;
  private readonly view = new PerspectiveCamera();
  private controls: ViewControls | null = null;
  private state: CameraState = normalizeCamera(DEFAULT_CAMERA);
  private ground: GroundPlane | null = null;

  constructor(
    private readonly element: HTMLCanvasElement | OffscreenCanvas,
    private readonly onMove: (camera: CameraState) => void,
  ) {
    this.sync();
  }

  get(): CameraState {
    return normalizeCamera(this.state);
  }

  /** Sets the view (partial: the rest stays). Not a user movement. */
  set(camera: Partial<CameraState>): void {
    this.state = normalizeCamera(camera, this.state);
    this.sync();
  }

  /** Switches controls; 'none' (and an OffscreenCanvas, which has no pointer events) means none. */
  setControls(kind: ControlsKind | 'none'): void {
    this.controls?.dispose();
    this.controls = null;
    const el = this.element;
    if (kind === 'none' || typeof HTMLCanvasElement === 'undefined' || !(el instanceof HTMLCanvasElement)) return;
    this.controls = createControls(
      kind,
      this.view,
      el,
      () => {
        const p = this.view.position;
        const u = this.view.up;
        const t = this.controls!.target;
        this.state = normalizeCamera(
          { eye: [p.x, p.y, p.z], up: [u.x, u.y, u.z], target: [t.x, t.y, t.z] },
          this.state,
        );
        this.lastMove = now();
        this.onMove(this.get());
      },
      () => this.ground,
    );
    this.controls.target.set(...this.state.target);
  }

  /** The scene's ground plane (or null): the turntable keeps the eye above it. */
  setGround(ground: GroundPlane | null): void {
    this.ground = ground;
  }

  /** The scene's ground plane, as last set. */
  getGround(): GroundPlane | null {
    return this.ground;
  }

  /** Per-frame controls update (damping). */
  update(): void {
    this.controls?.update();
  }

  handleResize(): void {
    this.controls?.handleResize?.();
  }

  dispose(): void {
    this.controls?.dispose();
    this.controls = null;
  }

  /** Copies the camera state onto the three.js camera the controls drive. */
  private sync(): void {
    const c = this.state;
    this.view.position.set(...c.eye);
    this.view.up.set(...c.up);
    this.view.fov = c.fov;
    this.view.lookAt(...c.target);
    this.view.updateProjectionMatrix();
    this.controls?.target.set(...c.target);
  }
}
