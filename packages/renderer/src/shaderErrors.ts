/** One problem the GPU driver reported while compiling the assembled shader. */
export interface ShaderProblem {
  message: string;
  /** Line in the assembled shader (AssembledShader.code), 1-based, when the driver named one. */
  line: number | null;
  /** Line in CompileResult.sceneCode, 1-based, when the problem is inside the scene part. */
  sceneLine: number | null;
  /** The node that line was generated for, from CompileResult.lineMap. */
  nodeId: string | null;
}

/** A failed compile: the previous program (and frame) stay in use. */
export interface ShaderErrorReport {
  kind: 'driver' | 'compile';
  problems: ShaderProblem[];
  /** The raw driver log (or the compiler's diagnostics as text). */
  log: string;
}

/**
 * Maps a driver info log to nodes. `lineShift` is how many lines the driver's source has before
 * line 1 of the assembled code (prefixes added by three.js); `sceneLineOffset` comes from
 * AssembledShader; `lineMap` from CompileResult.
 */
export function mapShaderLog(
  log: string,
  lineShift: number,
  sceneLineOffset: number,
  lineMap: readonly (string | null)[],
): ShaderProblem[] {
  const problems: ShaderProblem[] = [];
  for (const raw of log.split('\n')) {
    const text = raw.trim();
    if (!text) continue;
    // ANGLE / glslang / most drivers: "ERROR: 0:123: 'x' : message"; some write "0(123) : error".
    const m = /^(?:ERROR|WARNING):\s*\d+:(\d+):\s*(.*)$/i.exec(text) ?? /^\d+\((\d+)\)\s*:\s*(.*)$/.exec(text);
    if (!m) {
      if (/error/i.test(text) && !/compilation terminated|errors? compiling/i.test(text))
        problems.push({ message: text, line: null, sceneLine: null, nodeId: null });
      continue;
    }
    if (/^WARNING/i.test(text)) continue;
    const line = Number(m[1]) - lineShift;
    const sceneLine = line - sceneLineOffset + 1;
    const inScene = sceneLine >= 1 && sceneLine <= lineMap.length;
    problems.push({
      message: m[2],
      line,
      sceneLine: inScene ? sceneLine : null,
      nodeId: inScene ? (lineMap[sceneLine - 1] ?? null) : null,
    });
  }
  if (problems.length === 0 && log.trim())
    problems.push({ message: log.trim(), line: null, sceneLine: null, nodeId: null });
  return problems;
}
