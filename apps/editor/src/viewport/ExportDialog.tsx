import { useEffect, useRef, useState } from 'react';
import { useEditor } from '../useEditor';
import { Modal } from '../shared/Modal';
import { downloadBlob, fileNameFor } from '../store/fileIo';
import { effectiveOptions } from './renderOptions';
import { createExporter, exportImage, type Exporter, type OffscreenJob } from './offscreen';

const SIZES: [number, number][] = [
  [640, 360],
  [1280, 720],
  [1920, 1080],
  [2048, 2048],
  [3840, 2160],
];

/**
 * Exports the current view (camera and options) as a PNG at a chosen size. The image renders a
 * sample at a time in short tiles (exportImage), so the page answers meanwhile, the bar shows the
 * samples done, and Cancel stops the render.
 */
export function ExportDialog() {
  const editor = useEditor();
  const renderer = editor.view.getState().renderer;
  const [width, setWidth] = useState(1280);
  const [height, setHeight] = useState(720);
  const [frames, setFrames] = useState(16);
  const [busy, setBusy] = useState(false);
  const [done, setDone] = useState(0);
  const [error, setError] = useState<string | null>(null);
  const abort = useRef<AbortController | null>(null);
  const exporter = useRef<Exporter | null>(null);
  const jobFor = (w: number, h: number, n: number): OffscreenJob | null => {
    if (!renderer) return null;
    // What the view shows: the keyframes at the timeline's playhead, Time nodes at the view's time.
    const doc = editor.animator.frameOf(editor.docs.getState().doc);
    return {
      doc,
      time: renderer.getTime(),
      options: effectiveOptions(doc, editor.ui.getState().viewer),
      camera: renderer.getCamera(),
      width: w,
      height: h,
      frames: n,
      // The live view's compile of this structure, so the export compiles nothing on the page's thread.
      compiled: editor.live.resultFor(doc),
    };
  };
  useEffect(() => {
    // Compile while the user picks a size; a scene that does not compile says so on export.
    const job = jobFor(width, height, frames);
    try {
      if (job) exporter.current = createExporter(job);
    } catch {
      exporter.current = null;
    }
    // Closing the dialog (Cancel, Escape, the close button) stops a render under way.
    return () => {
      abort.current?.abort();
      exporter.current?.renderer.dispose();
      exporter.current = null;
    };
    // Once, when the dialog opens: the sizes picked later are read when the export starts.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, []);
  const close = () => {
    abort.current?.abort();
    editor.ui.getState().openDialog(null);
  };
  const valid = (n: number) => Number.isInteger(n) && n >= 16 && n <= 8192;

  const run = async () => {
    const job = jobFor(width, height, frames);
    if (!job) return setError('The 3D view is not available.');
    const controller = new AbortController();
    abort.current = controller;
    setBusy(true);
    setDone(0);
    setError(null);
    const doc = job.doc;
    try {
      exporter.current ??= createExporter(job);
      const canvas = await exportImage(exporter.current, job, { signal: controller.signal, onProgress: setDone });
      const blob = await new Promise<Blob | null>((resolve) => canvas.toBlob(resolve, 'image/png'));
      if (controller.signal.aborted) return;
      if (!blob) throw new Error('The browser could not encode the image (it may be too large).');
      downloadBlob(fileNameFor(doc.name, `-${width}x${height}.png`), blob);
      close();
    } catch (e) {
      if (!controller.signal.aborted) setError((e as Error).message);
    } finally {
      if (abort.current === controller) abort.current = null;
      setBusy(false);
    }
  };

  return (
    <Modal title="Export PNG" onClose={close}>
      <form
        onSubmit={(e) => {
          e.preventDefault();
          void run();
        }}
      >
        <div className="sg-preset-sizes" role="group" aria-label="Common sizes">
          {SIZES.map(([w, h]) => (
            <button
              key={`${w}x${h}`}
              type="button"
              aria-pressed={w === width && h === height}
              onClick={() => {
                setWidth(w);
                setHeight(h);
              }}
            >
              {w}×{h}
            </button>
          ))}
        </div>
        <label className="sg-field">
          <span className="sg-field-name">width</span>
          <input
            type="number"
            min={16}
            max={8192}
            value={width}
            onChange={(e) => setWidth(Math.round(Number(e.target.value)))}
            aria-label="Image width"
          />
        </label>
        <label className="sg-field">
          <span className="sg-field-name">height</span>
          <input
            type="number"
            min={16}
            max={8192}
            value={height}
            onChange={(e) => setHeight(Math.round(Number(e.target.value)))}
            aria-label="Image height"
          />
        </label>
        <label className="sg-field">
          <span className="sg-field-name">samples</span>
          <input
            type="number"
            min={1}
            max={256}
            value={frames}
            onChange={(e) => setFrames(Math.max(1, Math.min(256, Math.round(Number(e.target.value)))))}
            aria-label="Samples per pixel"
          />
        </label>
        {busy && (
          <progress className="sg-export-progress" max={frames} value={done} aria-label="Export progress">
            {Math.round((done / frames) * 100)}%
          </progress>
        )}
        {error && (
          <p className="sg-error-text" role="alert">
            {error}
          </p>
        )}
        <div className="sg-dialog-actions">
          <button type="submit" disabled={busy || !valid(width) || !valid(height)}>
            {busy ? 'Rendering…' : 'Export image'}
          </button>
          <button type="button" onClick={close}>
            Cancel
          </button>
        </div>
      </form>
    </Modal>
  );
}
