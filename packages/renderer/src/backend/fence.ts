import { waitForCanvas } from './readCanvas.js';
import type { GpuFence } from './types.js';

/**
 * A WebGL2 sync object after the commands issued so far. Its status is read without waiting
 * (getSyncParameter), and only changes between tasks, so callers poll it from later tasks
 * (WebGL 2.0 spec 5.15, "Sync objects' results must not be made available in the current frame").
 */
export function syncFence(gl: WebGL2RenderingContext): GpuFence {
  let sync = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  // Without a flush the fence may never reach the GPU and never signal.
  gl.flush();
  return {
    done() {
      if (!sync) return true;
      if (gl.isContextLost() || gl.getSyncParameter(sync, gl.SYNC_STATUS) === gl.SIGNALED) {
        gl.deleteSync(sync);
        sync = null;
        return true;
      }
      return false;
    },
  };
}

/**
 * WebGL1 has no sync objects: wait for the GPU now with a one-pixel read of the canvas (a read
 * submits and waits for every command before it; callers keep what they draw before a fence small,
 * so the wait is short).
 */
export function blockingFence(gl: WebGLRenderingContext): GpuFence {
  waitForCanvas(gl);
  return { done: () => true };
}
