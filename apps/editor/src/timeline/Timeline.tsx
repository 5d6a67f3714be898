import { loopRange, setDuration, setLoop, type AnimationEase } from '@sdfgraph/graph';
import { useEditor, useSlice } from '../useEditor';
import { deleteKey, easeKey, keyCamera, moveKeyTo } from '../shared/keyEdits';
import { durationOf } from '../store/playback';
import { SecondsInput } from './SecondsInput';
import { TrackLanes } from './TrackLanes';

/**
 * The timeline: play and pause, the playhead, the duration and loop range, keying the camera, the
 * selected key's time and ease; below, one lane of key markers per track (TrackLanes).
 */
export function Timeline() {
  const editor = useEditor();
  const { docs, playback } = editor;
  const animation = useSlice(docs, (s) => s.doc.animation);
  const playing = useSlice(playback, (s) => s.playing);
  const time = useSlice(playback, (s) => s.time);
  const selected = useSlice(playback, (s) => s.selected);
  const hasRenderer = useSlice(editor.view, (s) => !!s.renderer);
  const duration = durationOf(animation);
  const [loopStart, loopEnd] = animation ? loopRange(animation) : [0, duration];
  const key = selected ? animation?.tracks[selected.track]?.keys[selected.key] : undefined;

  const edit = (r: ReturnType<typeof setDuration>) => (r.ok ? docs.getState().setAnimation(r.animation) : r.reason);
  return (
    <div className="sg-timeline" role="region" aria-label="Timeline">
      <div className="sg-panel-bar sg-timeline-bar" role="toolbar" aria-label="Timeline controls">
        <button
          type="button"
          aria-label={playing ? 'Pause animation' : 'Play animation'}
          onClick={() => (playing ? playback.getState().pause() : playback.getState().play())}
        >
          {playing ? '❚❚ Pause' : '▶ Play'}
        </button>
        <SecondsInput
          label="Playhead"
          value={time}
          max={duration}
          onCommit={(t) => {
            playback.getState().seek(t, animation);
            return null;
          }}
        />
        <SecondsInput label="Duration" value={duration} onCommit={(d) => edit(setDuration(animation, d))} />
        <SecondsInput
          label="Loop start"
          value={loopStart}
          max={duration}
          onCommit={(s) => edit(setLoop(animation, [s, loopEnd]))}
        />
        <SecondsInput
          label="Loop end"
          value={loopEnd}
          max={duration}
          onCommit={(e) => edit(setLoop(animation, [loopStart, e]))}
        />
        <button
          type="button"
          disabled={!hasRenderer}
          onClick={() => keyCamera(editor)}
          title="Add keys for the camera's eye, target and field of view at the playhead, from the current view"
        >
          Key camera
        </button>
        <span className="sg-grow" />
        {selected && key && (
          <span className="sg-timeline-key" role="group" aria-label="Selected key">
            <SecondsInput
              label="Key time"
              value={key.t}
              max={duration}
              onCommit={(t) => (moveKeyTo(editor, selected, t), null)}
            />
            <label className="sg-inline">
              <span>Ease</span>
              <select
                aria-label="Key ease"
                value={key.ease ?? 'linear'}
                onChange={(e) => easeKey(editor, selected, e.target.value as AnimationEase)}
              >
                <option value="linear">linear</option>
                <option value="smooth">smooth</option>
              </select>
            </label>
            <button type="button" onClick={() => deleteKey(editor, selected)}>
              Delete key
            </button>
          </span>
        )}
      </div>
      <TrackLanes />
    </div>
  );
}
