import { useMemo } from 'react';
import type { Diagnostic } from '@sdfgraph/graph';
import { useEditor, useSlice } from '../useEditor';

/** Every current problem: the graph's compile diagnostics, then the shader's driver errors. */
export function useProblems(): Diagnostic[] {
  const { live } = useEditor();
  const diagnostics = useSlice(live.state, (s) => s.diagnostics);
  const shaderErrors = useSlice(live.state, (s) => s.shaderErrors);
  return useMemo(() => [...diagnostics, ...shaderErrors], [diagnostics, shaderErrors]);
}
