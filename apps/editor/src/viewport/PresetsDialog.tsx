import { useEffect, useState } from 'react';
import { PRESETS, type Preset } from '@sdfgraph/presets';
import { cameraFromDocument, RaymarchRenderer } from '@sdfgraph/renderer';
import { useEditor } from '../useEditor';
import { openDocument } from '../actions';
import { Modal } from '../shared/Modal';
import { renderOffscreen } from './offscreen';
import { effectiveOptions } from './renderOptions';

const THUMB = { width: 192, height: 108 };

/**
 * The preset gallery. Thumbnails are rendered lazily, one per idle moment, on a small canvas of
 * their own and cached as data URLs. Opening a preset is one undoable step.
 */
export function PresetsDialog() {
  const editor = useEditor();
  const [thumbs, setThumbs] = useState<ReadonlyMap<string, string>>(() => new Map(editor.thumbnails));
  const close = () => editor.ui.getState().openDialog(null);

  useEffect(() => {
    const todo = PRESETS.filter((p) => !editor.thumbnails.has(p.id));
    if (todo.length === 0) return;
    let cancelled = false;
    const canvas = document.createElement('canvas');
    let renderer: RaymarchRenderer | null = null;
    let timer: ReturnType<typeof setTimeout>;
    const next = async () => {
      const preset = todo.shift();
      if (!preset || cancelled) return;
      const doc = preset.document;
      let url = await editor.thumbnailCache.get(preset.id, doc);
      if (cancelled) return;
      if (url === undefined) {
        try {
          renderer ??= new RaymarchRenderer(canvas, { preserveDrawingBuffer: true });
          // Thumbnails are small and many: one sample, at most one reflection bounce.
          const full = effectiveOptions(doc, {});
          const options = { ...full, aaSamples: 1, reflectionBounces: Math.min(1, full.reflectionBounces) };
          renderOffscreen({ doc, options, camera: cameraFromDocument(doc), ...THUMB, frames: 1 }, { canvas, renderer });
          url = canvas.toDataURL('image/png');
          void editor.thumbnailCache.put(preset.id, doc, url);
        } catch {
          url = '';
        }
      }
      editor.thumbnails.set(preset.id, url);
      setThumbs(new Map(editor.thumbnails));
      // One thumbnail per turn of the event loop keeps the dialog responsive while they render.
      timer = setTimeout(() => void next(), 16);
    };
    timer = setTimeout(() => void next(), 50);
    return () => {
      cancelled = true;
      clearTimeout(timer);
      renderer?.dispose();
    };
  }, [editor]);

  const open = (p: Preset) => {
    openDocument(editor, p.document, `the preset “${p.title}”`);
    close();
  };
  return (
    <Modal title="Presets" onClose={close} wide>
      <p className="sg-muted">
        Opening a preset replaces the scene as one undoable step; your current scene is also autosaved.
      </p>
      <ul className="sg-gallery">
        {PRESETS.map((p) => {
          const src = thumbs.get(p.id);
          return (
            <li key={p.id}>
              <button type="button" className="sg-gallery-item" onClick={() => open(p)} aria-label={p.title}>
                {src ? (
                  <img src={src} alt="" width={THUMB.width} height={THUMB.height} />
                ) : (
                  <span className="sg-thumb-wait">{src === '' ? 'no preview' : 'rendering…'}</span>
                )}
                <span className="sg-gallery-title">
                  {p.title}
                  {p.paper && <span className="sg-tag">paper</span>}
                </span>
                <span className="sg-gallery-desc">{p.description}</span>
              </button>
            </li>
          );
        })}
      </ul>
    </Modal>
  );
}
