import { useEffect, useRef, useState } from 'react';
import type { Box, MeshFormat } from '@sdfgraph/mesh';
import { useEditor, useSlice } from '../useEditor';
import { Modal } from '../shared/Modal';
import { downloadBlob, fileNameFor } from '../store/fileIo';
import { BoundsFields, boundsText, parseBounds, type BoundsText } from './BoundsFields';
import { BoundsOverlay } from './BoundsOverlay';
import { MeshWorkerClient, type MeshExport } from './meshClient';

const FORMATS: { id: MeshFormat; label: string; mime: string }[] = [
  { id: 'stl', label: 'STL (printing, geometry only)', mime: 'model/stl' },
  { id: 'obj', label: 'OBJ (vertex colours)', mime: 'model/obj' },
  { id: 'ply', label: 'PLY (vertex colours)', mime: 'application/octet-stream' },
  { id: 'glb', label: 'glTF binary (Blender, vertex colours)', mime: 'model/gltf-binary' },
];

/** Resolutions the dialog accepts: cells along the longest side of the bounds. */
const MIN_RES = 8;
const MAX_RES = 1024;

/**
 * Exports the scene as a mesh file: format, resolution (with the mesher's triangle estimate) and
 * bounds (the objects' bound by default, drawn as a box over the 3D view while the dialog is open).
 * The mesh is made in a worker (meshWorker.ts) with a progress bar; Cancel and closing stop it.
 */
export function MeshDialog() {
  const editor = useEditor();
  const doc = useSlice(editor.docs, (s) => s.doc);
  const renderer = useSlice(editor.view, (s) => s.renderer);
  const [format, setFormat] = useState<MeshFormat>('stl');
  const [resolution, setResolution] = useState(128);
  const [colors, setColors] = useState(true);
  // One worker for the dialog: the bounds and estimates take CPU distances that must stay off this thread.
  const client = useRef<MeshWorkerClient | null>(null);
  client.current ??= new MeshWorkerClient();
  // The scene's own bound, or why it has none (an infinite repeat, a lone plane); null while it is computed.
  const [initial, setInitial] = useState<{ box: Box | null; problem: string | null } | null>(null);
  const [text, setText] = useState<BoundsText>(() => boundsText(null));
  const [estimate, setEstimate] = useState<number | null>(null);
  const [busy, setBusy] = useState(false);
  const [progress, setProgress] = useState(0);
  const [error, setError] = useState<string | null>(null);
  const [result, setResult] = useState<(MeshExport & { fileName: string }) | null>(null);
  const abort = useRef<AbortController | null>(null);
  useEffect(() => {
    const worker = client.current!;
    let live = true;
    void worker.bounds(doc, 0).then((b) => {
      if (!live) return;
      setInitial(b);
      if (b.box) setText(boundsText(b.box));
    });
    // Closing the dialog (Escape, the close button) stops an export under way, and the worker.
    return () => {
      live = false;
      abort.current?.abort();
      worker.stop();
    };
    // Once, when the dialog opens: the scene's bounds as it was when export was asked for.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, []);

  const parsed = parseBounds(text);
  const box = 'box' in parsed ? parsed.box : null;
  const resolutionOk = Number.isInteger(resolution) && resolution >= MIN_RES && resolution <= MAX_RES;
  const boxKey = box ? [...box.min, ...box.max].join(' ') : '';
  useEffect(() => {
    if (!box || !resolutionOk) return setEstimate(null);
    let live = true;
    // After a pause in typing: each estimate is thousands of distances.
    const timer = setTimeout(
      () => void client.current!.estimate(doc, resolution, box).then((n) => live && setEstimate(n)),
      150,
    );
    return () => {
      live = false;
      clearTimeout(timer);
    };
    // The box by its numbers (boxKey): a new object of the same box must not start another estimate.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [doc, resolution, boxKey]);

  const close = () => {
    abort.current?.abort();
    editor.ui.getState().openDialog(null);
  };
  const run = async () => {
    if (!box) return;
    const controller = new AbortController();
    abort.current = controller;
    setBusy(true);
    setProgress(0);
    setError(null);
    setResult(null);
    try {
      const out = await client.current!.export(
        { doc, format, resolution, bounds: box, time: 0, colors, gpu: true },
        { signal: controller.signal, onProgress: setProgress },
      );
      const fileName = fileNameFor(doc.name, `.${format}`);
      downloadBlob(
        fileName,
        new Blob([out.bytes as Uint8Array<ArrayBuffer>], { type: FORMATS.find((f) => f.id === format)!.mime }),
      );
      setResult({ ...out, fileName });
    } catch (e) {
      if (!controller.signal.aborted) setError((e as Error).message);
    } finally {
      if (abort.current === controller) abort.current = null;
      setBusy(false);
    }
  };

  return (
    <Modal title="Export mesh" onClose={close}>
      <BoundsOverlay box={box} renderer={renderer} />
      <form
        onSubmit={(e) => {
          e.preventDefault();
          void run();
        }}
      >
        <label className="sg-field">
          <span className="sg-field-name">format</span>
          <select
            value={format}
            disabled={busy}
            onChange={(e) => setFormat(e.target.value as MeshFormat)}
            aria-label="Mesh format"
          >
            {FORMATS.map((f) => (
              <option key={f.id} value={f.id}>
                {f.label}
              </option>
            ))}
          </select>
        </label>
        <label className="sg-field">
          <span className="sg-field-name">resolution</span>
          <input
            type="number"
            min={MIN_RES}
            max={MAX_RES}
            value={resolution}
            disabled={busy}
            onChange={(e) => setResolution(Math.round(Number(e.target.value)))}
            aria-label="Resolution (cells along the longest side)"
          />
        </label>
        <p className="sg-muted" data-testid="mesh-estimate">
          {!resolutionOk
            ? `Resolution must be a whole number from ${MIN_RES} to ${MAX_RES}.`
            : !initial
              ? "Finding the scene's bounds…"
              : estimate !== null
                ? `About ${estimate.toLocaleString('en')} triangles.`
                : box
                  ? 'Estimating the triangle count…'
                  : 'Give the bounds to see the triangle count.'}
        </p>
        <BoundsFields value={text} onChange={setText} disabled={busy} />
        {initial?.problem && !box && (
          <p className="sg-error-text" role="alert">
            {initial.problem}
          </p>
        )}
        {'error' in parsed && text.some((t) => t !== '') && <p className="sg-error-text">{parsed.error}</p>}
        <div className="sg-dialog-actions is-left">
          <button
            type="button"
            disabled={busy || !initial?.box}
            onClick={() => setText(boundsText(initial?.box ?? null))}
            title="The bound of the scene's objects (the ground plane left out)"
          >
            Scene bounds
          </button>
          <label className="sg-inline">
            <input
              type="checkbox"
              checked={colors && format !== 'stl'}
              disabled={busy || format === 'stl'}
              onChange={(e) => setColors(e.target.checked)}
            />{' '}
            vertex colours
          </label>
        </div>
        {busy && (
          <progress className="sg-mesh-progress" max={1} value={progress} aria-label="Mesh export progress">
            {Math.round(progress * 100)}%
          </progress>
        )}
        {error && (
          <p className="sg-error-text" role="alert">
            {error}
          </p>
        )}
        {result && (
          <p className="sg-muted" role="status" data-testid="mesh-result" data-triangles={result.stats.triangles}>
            {result.fileName}: {result.stats.triangles.toLocaleString('en')} triangles,{' '}
            {result.stats.vertices.toLocaleString('en')} vertices, {result.stats.closed ? 'closed' : 'not closed'},{' '}
            {result.stats.seconds.toFixed(2)} s
            {result.sampler.kind === 'gpu'
              ? ' (field on the GPU)'
              : ` (field on the CPU${result.sampler.fallback ? `: ${result.sampler.fallback}` : ''})`}
            .
          </p>
        )}
        <div className="sg-dialog-actions">
          <button type="submit" disabled={busy || !box || !resolutionOk}>
            {busy ? 'Meshing…' : 'Export mesh'}
          </button>
          <button type="button" onClick={busy ? () => abort.current?.abort() : close}>
            {busy ? 'Cancel' : 'Close'}
          </button>
        </div>
      </form>
    </Modal>
  );
}
