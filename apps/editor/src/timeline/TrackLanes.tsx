import { useRef, useState, type KeyboardEvent, type PointerEvent } from 'react';
import { loopRange, type AnimationTrack, type SceneDocument } from '@sdfgraph/graph';
import { useEditor, useSlice } from '../useEditor';
import { deleteKey, moveKeyTo } from '../shared/keyEdits';
import { durationOf, type KeyRef } from '../store/playback';

/** A track's name in the timeline: `label.param` for a node, `camera.eye` for the camera. */
export function trackLabel(doc: SceneDocument, track: AnimationTrack): string {
  const t = track.target;
  if ('camera' in t) return `camera.${t.camera}`;
  const node = doc.nodes.find((n) => n.id === t.node);
  return `${node?.label || t.node}.${t.param}`;
}

const percent = (t: number, duration: number) => `${(Math.min(Math.max(t / duration, 0), 1) * 100).toFixed(3)}%`;

/** Seconds under the pointer in a lane. */
function timeAt(e: { clientX: number }, lane: Element, duration: number): number {
  const r = lane.getBoundingClientRect();
  return Math.min(Math.max((e.clientX - r.left) / Math.max(1, r.width), 0), 1) * duration;
}

/** The scrubber and one lane per track: key markers to select, drag, nudge with the arrow keys and delete. */
export function TrackLanes() {
  const editor = useEditor();
  const { docs, playback } = editor;
  const doc = useSlice(docs, (s) => s.doc);
  const time = useSlice(playback, (s) => s.time);
  const selected = useSlice(playback, (s) => s.selected);
  const [drag, setDrag] = useState<(KeyRef & { t: number; x: number; moved: boolean }) | null>(null);
  const scrubbing = useRef(false);
  const animation = doc.animation;
  const duration = durationOf(animation);
  const [loopStart, loopEnd] = animation ? loopRange(animation) : [0, duration];
  const tracks = animation?.tracks ?? [];

  const scrubFrom = (e: PointerEvent<HTMLDivElement>) => {
    if (e.button !== 0) return;
    scrubbing.current = true;
    e.currentTarget.setPointerCapture(e.pointerId);
    playback.getState().seek(timeAt(e, e.currentTarget, duration), animation);
  };
  const scrubMove = (e: PointerEvent<HTMLDivElement>) => {
    if (scrubbing.current) playback.getState().seek(timeAt(e, e.currentTarget, duration), animation);
  };
  const grab = (e: PointerEvent<HTMLButtonElement>, ref: KeyRef, t: number) => {
    e.stopPropagation();
    playback.getState().select(ref);
    e.currentTarget.setPointerCapture(e.pointerId);
    setDrag({ ...ref, t, x: e.clientX, moved: false });
  };
  const dragMove = (e: PointerEvent<HTMLButtonElement>) => {
    if (!drag) return;
    const lane = e.currentTarget.parentElement!;
    const moved = drag.moved || Math.abs(e.clientX - drag.x) > 3;
    setDrag({ ...drag, moved, t: moved ? timeAt(e, lane, duration) : drag.t });
  };
  const drop = () => {
    // One undo step for the whole drag: the key moves once, at the end.
    if (drag?.moved) moveKeyTo(editor, drag, Math.round(drag.t * 100) / 100);
    setDrag(null);
  };
  const onKey = (e: KeyboardEvent, ref: KeyRef, t: number) => {
    const step = e.shiftKey ? 0.5 : 0.05;
    if (e.key === 'Delete' || e.key === 'Backspace') deleteKey(editor, ref);
    else if (e.key === 'ArrowLeft') moveKeyTo(editor, ref, Math.round((t - step) * 1000) / 1000);
    else if (e.key === 'ArrowRight') moveKeyTo(editor, ref, Math.round((t + step) * 1000) / 1000);
    else return;
    e.preventDefault();
    e.stopPropagation();
  };

  return (
    <div className="sg-lanes">
      <div className="sg-lane-row sg-scrub-row">
        <span className="sg-lane-label">{time.toFixed(2)} s</span>
        <div
          className="sg-lane"
          onPointerDown={scrubFrom}
          onPointerMove={scrubMove}
          onPointerUp={() => (scrubbing.current = false)}
        >
          <div
            className="sg-loop-range"
            style={{ left: percent(loopStart, duration), right: `calc(100% - ${percent(loopEnd, duration)})` }}
          />
          <input
            type="range"
            aria-label="Scrub timeline"
            min={0}
            max={duration}
            step={0.01}
            value={time}
            onPointerDown={(e) => e.stopPropagation()}
            onChange={(e) => playback.getState().seek(Number(e.target.value), animation)}
          />
        </div>
      </div>
      {tracks.length === 0 && (
        <p className="sg-muted sg-pad">
          No keys yet. Select a node and press ◇ beside a param, or Key camera, to add a key at the playhead.
        </p>
      )}
      {tracks.map((track, i) => {
        const label = trackLabel(doc, track);
        return (
          <div className="sg-lane-row" key={`${label}-${i}`}>
            <span className="sg-lane-label" title={label}>
              {label}
            </span>
            <div
              className="sg-lane"
              onPointerDown={scrubFrom}
              onPointerMove={scrubMove}
              onPointerUp={() => (scrubbing.current = false)}
            >
              {animation?.loop && (
                <div
                  className="sg-lane-loop"
                  style={{ left: percent(loopStart, duration), right: `calc(100% - ${percent(loopEnd, duration)})` }}
                />
              )}
              <div className="sg-playhead" style={{ left: percent(time, duration) }} />
              {track.keys.map((k, j) => {
                const isSelected = selected?.track === i && selected.key === j;
                const dragging = drag && drag.track === i && drag.key === j;
                const t = dragging ? drag.t : k.t;
                return (
                  <button
                    type="button"
                    key={j}
                    className={`sg-key-marker${k.ease === 'smooth' ? ' is-smooth' : ''}`}
                    style={{ left: percent(t, duration) }}
                    aria-label={`Key at ${k.t.toFixed(2)} s on ${label}`}
                    aria-pressed={isSelected}
                    title={`${label} = ${JSON.stringify(k.value)} at ${k.t} s (${k.ease ?? 'linear'})`}
                    onPointerDown={(e) => grab(e, { track: i, key: j }, k.t)}
                    onPointerMove={dragMove}
                    onPointerUp={drop}
                    onClick={() => playback.getState().select({ track: i, key: j })}
                    onKeyDown={(e) => onKey(e, { track: i, key: j }, k.t)}
                  />
                );
              })}
            </div>
          </div>
        );
      })}
    </div>
  );
}
