import { useEffect, useRef } from 'react';
import type { Vec3 } from '@sdfgraph/graph';
import { hexToLinear, linearToHex } from '../color';
import { useGesture } from './useGesture';

interface Props {
  name: string;
  value: Vec3;
  disabled?: boolean;
  onChange(value: Vec3): string | null;
}

/** A colour picker (sRGB on screen, linear in the document); one undo step per picking session. */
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
          onChange(v);
        }}
        onChange={() => {}}
        onBlur={gesture.end}
      />
      <code className="sg-color-hex">{hex}</code>
    </div>
  );
}
