import { useEffect, useRef, useState } from 'react';
import { useEditor } from '../useEditor';
import { Modal } from '../shared/Modal';
import { downloadBlob, fileNameFor } from '../store/fileIo';
import { effectiveOptions } from './renderOptions';
import { createExporter, prepareExporter, type Exporter, type OffscreenJob } from './offscreen';
import {
  animationRange,
  exportAnimation,
  type AnimationFormat,
  type AnimationSettings,
  type VideoModule,
} from './videoExport';

const SIZES: [number, number][] = [
  [640, 360],
  [1280, 720],
  [1920, 1080],
];

const FORMAT_NAMES: Record<AnimationFormat, string> = {
  webm: 'WebM (VP9 or VP8)',
  mp4: 'MP4 (H.264)',
  zip: 'PNG frames (zip)',
};

/** Which video formats this browser can encode (null until checked). */
type Encoders = Record<'webm' | 'mp4', boolean> | null;

/**
 * Exports the animation (keyframes and the Time node) from the current view as a WebM or MP4 video,
 * or as PNG frames in a zip where the browser has no WebCodecs encoder. Frames render offscreen at
 * fixed times (frame i at start + i / fps), in tiles, so the page answers meanwhile, the bar shows
 * the frames done and Cancel stops the export without a download.
 */
export function VideoExportDialog() {
  const editor = useEditor();
  const renderer = editor.view.getState().renderer;
  const [settings, setSettings] = useState<AnimationSettings>(() => {
    const duration = editor.docs.getState().doc.animation?.duration;
    return { format: 'webm', start: 0, end: duration ?? 4, fps: 30, width: 640, height: 360, samples: 1 };
  });
  const [video, setVideo] = useState<VideoModule | null>(null);
  const [encoders, setEncoders] = useState<Encoders>(null);
  const [done, setDone] = useState<number | null>(null);
  const [error, setError] = useState<string | null>(null);
  const abort = useRef<AbortController | null>(null);
  const exporter = useRef<Exporter | null>(null);
  const set = (patch: Partial<AnimationSettings>) => setSettings((s) => ({ ...s, ...patch }));

  const jobFor = (s: AnimationSettings): OffscreenJob | null => {
    if (!renderer) return null;
    const doc = editor.docs.getState().doc;
    const compiled = editor.live.resultFor(doc);
    const options = effectiveOptions(doc, editor.ui.getState().viewer);
    return {
      doc,
      options,
      camera: renderer.getCamera(),
      width: s.width,
      height: s.height,
      frames: s.samples,
      compiled,
    };
  };
  useEffect(() => {
    let open = true;
    void import('@sdfgraph/renderer/video').then(async (mod) => {
      const size = { width: 640, height: 360, fps: 30 };
      const [webm, mp4] = await Promise.all([mod.videoCodecFor('webm', size), mod.videoCodecFor('mp4', size)]);
      if (!open) return;
      setVideo(mod);
      setEncoders({ webm: !!webm, mp4: !!mp4 });
      if (!webm) set({ format: mp4 ? 'mp4' : 'zip' });
    });
    // Compile while the user picks settings (as Export PNG does); a scene that does not compile says so on export.
    const job = jobFor(settings);
    try {
      if (job) exporter.current = createExporter(job);
    } catch {
      exporter.current = null;
    }
    // Closing the dialog (Cancel, Escape, the close button) stops an export under way: no download.
    return () => {
      open = false;
      abort.current?.abort();
      exporter.current?.renderer.dispose();
      exporter.current = null;
    };
    // Once, when the dialog opens: the settings picked later are read when the export starts.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, []);
  const close = () => {
    abort.current?.abort();
    editor.ui.getState().openDialog(null);
  };
  const range = video ? animationRange(video, settings) : null;
  const busy = done !== null;

  const run = async () => {
    const job = jobFor(settings);
    if (!job) return setError('The 3D view is not available.');
    if (!video || !range || typeof range === 'string') return;
    const controller = new AbortController();
    abort.current = controller;
    setDone(0);
    setError(null);
    try {
      const { format, width, height, fps } = settings;
      const codec = format === 'zip' ? null : await video.videoCodecFor(format, { width, height, fps });
      if (format !== 'zip' && !codec)
        throw new Error(
          `This browser cannot encode ${FORMAT_NAMES[format]} at ${width}×${height}; try another size or format.`,
        );
      exporter.current ??= createExporter(job);
      prepareExporter(exporter.current, job);
      const blob = await exportAnimation(
        video,
        exporter.current,
        job,
        { ...settings, range, codec },
        {
          signal: controller.signal,
          onProgress: setDone,
        },
      );
      if (controller.signal.aborted) return;
      downloadBlob(fileNameFor(job.doc.name, format === 'zip' ? '-frames.zip' : `.${format}`), blob);
      close();
    } catch (e) {
      if (!controller.signal.aborted) setError((e as Error).message);
    } finally {
      if (abort.current === controller) abort.current = null;
      if (!controller.signal.aborted) setDone(null);
    }
  };

  const count = range && typeof range !== 'string' ? range.count : 0;
  const number = (label: string, value: number, onChange: (n: number) => void, step: string) => (
    <label className="sg-field">
      <span className="sg-field-name">{label}</span>
      <input
        type="number"
        step={step}
        value={Number.isFinite(value) ? value : ''}
        disabled={busy}
        onChange={(e) => onChange(Number(e.target.value))}
        aria-label={label}
      />
    </label>
  );
  return (
    <Modal title="Export video" onClose={close}>
      <form
        onSubmit={(e) => {
          e.preventDefault();
          void run();
        }}
      >
        <label className="sg-field">
          <span className="sg-field-name">format</span>
          <select
            value={settings.format}
            disabled={busy}
            onChange={(e) => set({ format: e.target.value as AnimationFormat })}
            aria-label="Video format"
          >
            {(Object.keys(FORMAT_NAMES) as AnimationFormat[]).map((f) => (
              <option key={f} value={f} disabled={f !== 'zip' && encoders !== null && !encoders[f]}>
                {FORMAT_NAMES[f]}
                {f !== 'zip' && encoders !== null && !encoders[f] ? ' (not in this browser)' : ''}
              </option>
            ))}
          </select>
        </label>
        {encoders && !encoders.webm && !encoders.mp4 && (
          <p className="sg-muted">
            This browser has no WebCodecs video encoder: the frames are exported as PNGs in a zip.
          </p>
        )}
        {number('Start time (s)', settings.start, (start) => set({ start }), 'any')}
        {number('End time (s)', settings.end, (end) => set({ end }), 'any')}
        {number('Frames per second', settings.fps, (fps) => set({ fps }), '1')}
        <div className="sg-preset-sizes" role="group" aria-label="Common sizes">
          {SIZES.map(([w, h]) => (
            <button
              key={`${w}x${h}`}
              type="button"
              disabled={busy}
              aria-pressed={w === settings.width && h === settings.height}
              onClick={() => set({ width: w, height: h })}
            >
              {w}×{h}
            </button>
          ))}
        </div>
        {number('Video width', settings.width, (width) => set({ width }), '2')}
        {number('Video height', settings.height, (height) => set({ height }), '2')}
        {number('Samples per frame', settings.samples, (samples) => set({ samples }), '1')}
        {typeof range === 'string' ? (
          <p className="sg-error-text">{range}</p>
        ) : (
          count > 0 && (
            <p className="sg-muted" data-testid="video-frames">
              {count} frames, {(count / settings.fps).toFixed(2)} s
            </p>
          )
        )}
        {busy && (
          <>
            <progress className="sg-export-progress" max={count} value={done} aria-label="Export progress" />
            <p className="sg-muted" role="status">
              Frame {Math.min(count, Math.floor(done) + 1)} of {count}
            </p>
          </>
        )}
        {error && (
          <p className="sg-error-text" role="alert">
            {error}
          </p>
        )}
        <div className="sg-dialog-actions">
          <button type="submit" disabled={busy || !video || typeof range === 'string'}>
            {busy ? 'Exporting…' : 'Export video'}
          </button>
          <button type="button" onClick={close}>
            Cancel
          </button>
        </div>
      </form>
    </Modal>
  );
}
