import { findTrack, isAnimatable, sampleTrack, type ParamSpec, type ParamValue } from '@sdfgraph/graph';
import { useEditor, useSlice } from '../useEditor';
import { ParamField } from '../shared/fields/ParamField';
import { isKeyValue, keyAtPlayhead, keyState } from '../shared/keyEdits';

interface Props {
  nodeId: string;
  spec: ParamSpec;
  value: ParamValue;
  driver?: string;
  onChange(value: ParamValue): string | null;
  onDisconnect?(): void;
}

/**
 * A param row with its key button. A param with a track shows its value at the playhead, and an edit
 * sets the key there (what the viewport shows is what the field shows); other params edit as before.
 */
export function AnimatedParamField({ nodeId, spec, value, driver, onChange, onDisconnect }: Props) {
  const editor = useEditor();
  const animation = useSlice(editor.docs, (s) => s.doc.animation);
  // Tracks target the scene's own nodes: inside an open definition a param edits the definition as before.
  const inScene = useSlice(editor.docs, (s) => s.path.length === 0);
  const target = { node: nodeId, param: spec.name };
  const track = findTrack(animation, target);
  // Only an animated param follows the playhead (and re-renders while playing).
  const time = useSlice(editor.playback, (s) => (track >= 0 ? s.time : 0));
  if (!isAnimatable(spec) || !inScene)
    return <ParamField spec={spec} value={value} driver={driver} onChange={onChange} onDisconnect={onDisconnect} />;
  const shown = track >= 0 ? sampleTrack(animation!.tracks[track], time) : value;
  const state = keyState(animation, target, editor.playback.getState().time);
  // An int param's track rounds, so that every frame's value is a whole number (checkAnimation requires it).
  const round = spec.type === 'int';
  const edit = (v: ParamValue) => (track >= 0 && isKeyValue(v) ? keyAtPlayhead(editor, target, v, round) : onChange(v));
  const addKey = () => {
    const problem = isKeyValue(shown) ? keyAtPlayhead(editor, target, shown, round) : null;
    if (problem) editor.ui.getState().toast(problem, 'error');
  };
  const at = editor.playback.getState().time.toFixed(2);
  return (
    <div className="sg-keyed-field">
      <ParamField spec={spec} value={shown} driver={driver} onChange={edit} onDisconnect={onDisconnect} />
      <button
        type="button"
        className={`sg-key-button is-${state}`}
        aria-label={`Key ${spec.name}`}
        aria-pressed={state === 'key'}
        title={
          state === 'key'
            ? `${spec.name} has a key at ${at} s: editing the value changes it`
            : `Add a key for ${spec.name} at ${at} s (the timeline's playhead)`
        }
        disabled={!!driver}
        onClick={addKey}
      >
        {state === 'key' ? '◆' : '◇'}
      </button>
    </div>
  );
}
