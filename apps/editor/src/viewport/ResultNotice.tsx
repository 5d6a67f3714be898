import { useEffect, useState } from 'react';
import { findHiddenResults, type HiddenResult } from '@sdfgraph/compiler';
import { useEditor, useSlice } from '../useEditor';

/** Quiet time after an edit before the check runs (it compiles each operand: tens of ms). */
const SETTLE_MS = 400;

/**
 * A small notice over the viewport when the scene draws nothing, or when a union or subtraction
 * changes nothing because one operand lies inside the other (findHiddenResults, on the CPU
 * evaluator). It never blocks the view: the pointer goes through it.
 */
export function ResultNotice({ suppressed }: { suppressed: boolean }) {
  const editor = useEditor();
  const doc = useSlice(editor.docs, (s) => s.doc);
  const [found, setFound] = useState<{ doc: unknown; results: HiddenResult[] }>({ doc: null, results: [] });
  useEffect(() => {
    const id = setTimeout(() => setFound({ doc, results: findHiddenResults(doc) }), SETTLE_MS);
    return () => clearTimeout(id);
  }, [doc]);
  // A finding about an older document stays only until the new check is in (no flicker while typing).
  const results = found.results;
  if (suppressed || results.length === 0) return null;
  // "Nothing is drawn" says what happened; a finding about a combinator says why, so it leads when there is one.
  const empty = results.find((r) => r.kind === 'empty');
  const why = results.filter((r) => r.kind !== 'empty');
  const text =
    empty && why.length > 0
      ? `Nothing is drawn. ${why.map((r) => r.message).join(' ')}`
      : results.map((r) => r.message).join(' ');
  return (
    <div
      className="sg-result-notice"
      role="status"
      aria-label="Scene notice"
      data-testid="result-notice"
      data-kind={results[0].kind}
    >
      <strong className="sg-result-notice-tag">Note</strong>
      <span>{text}</span>
    </div>
  );
}
