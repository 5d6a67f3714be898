import { useEffect, useRef, useState, type KeyboardEvent } from 'react';
import type { Vec3 } from '@sdfgraph/graph';
import { hexToLinear, linearToHex, parseHexColor } from '../color';
import { useGesture } from './useGesture';

interface Props {
  name: string;
  value: Vec3;
  disabled?: boolean;
  onChange(value: Vec3): string | null;
}

/**
 * A colour picker plus an editable hex entry (sRGB on screen, linear in the document). One undo
 * step per picking session, and one per typed colour (Enter or leaving the entry applies it).
 */
export function ColorField({ name, value, disabled, onChange }: Props) {
  const ref = useRef<HTMLInputElement>(null);
  const gesture = useGesture();
  useEffect(() => {
    const el = ref.current;
    if (!el) return;
    // The native change event fires when the picker closes: the end of one picking session.
    const done = () => gesture.end();
    el.addEventListener('change', done);
    return () => el.removeEventListener('change', done);
  }, [gesture]);
  const hex = linearToHex(value);
  const [text, setText] = useState(hex);
  const [error, setError] = useState<string | null>(null);
  // While the entry has focus its text is the user's: a refused colour stays there to be fixed.
  const [editing, setEditing] = useState(false);
  useEffect(() => {
    if (!editing) setText(hex);
  }, [hex, editing]);

  const commit = () => {
    const typed = parseHexColor(text);
    if (!typed) {
      setError(`"${text.trim()}" is not a colour: type six hex digits, as #e7957c (or three, as #f80).`);
      return;
    }
    setText(typed);
    if (typed === hex) return setError(null);
    setError(onChange(hexToLinear(typed)!));
  };
  const onKey = (e: KeyboardEvent<HTMLInputElement>) => {
    if (e.key === 'Enter') commit();
    if (e.key === 'Escape') {
      setText(hex);
      setError(null);
    }
  };
  return (
    <div className="sg-color">
      <input
        ref={ref}
        type="color"
        aria-label={name}
        value={hex}
        disabled={disabled}
        onInput={(e) => {
          const v = hexToLinear((e.target as HTMLInputElement).value);
          if (!v) return;
          gesture.start();
          setError(null);
          onChange(v);
        }}
        onChange={() => {}}
        onBlur={gesture.end}
      />
      <input
        type="text"
        className={`sg-color-hex${error ? ' is-invalid' : ''}`}
        aria-label={`${name} hex`}
        aria-invalid={error ? true : undefined}
        title={error ?? `${name} as sRGB hex (#rrggbb); Enter applies`}
        spellCheck={false}
        maxLength={16}
        value={text}
        disabled={disabled}
        onFocus={() => setEditing(true)}
        onChange={(e) => setText(e.target.value)}
        onBlur={() => {
          setEditing(false);
          commit();
        }}
        onKeyDown={onKey}
      />
      {error && (
        <div className="sg-field-error" role="alert">
          {error}
        </div>
      )}
    </div>
  );
}
