import { describe, expect, it } from 'vitest';
import { mapShaderLog } from './shaderErrors.js';

describe('mapShaderLog', () => {
  const lineMap = [null, 'a', 'b', null];
  it('maps driver lines to scene lines and nodes', () => {
    // Scene line 1 at assembled line 10; the driver source has 2 extra prefix lines.
    const p = mapShaderLog(
      "ERROR: 0:14: 'sdNope' : no matching overloaded function found\nERROR: 0:3: 'x' : undeclared identifier\n",
      2,
      10,
      lineMap,
    );
    expect(p[0]).toEqual({
      message: "'sdNope' : no matching overloaded function found",
      line: 12,
      sceneLine: 3,
      nodeId: 'b',
    });
    expect(p[1]).toEqual({ message: "'x' : undeclared identifier", line: 1, sceneLine: null, nodeId: null });
  });
  it('reads the other common log format and keeps unparsed text', () => {
    expect(mapShaderLog('0(11) : error C1008: undefined variable', 0, 10, lineMap)[0]).toMatchObject({
      line: 11,
      sceneLine: 2,
      nodeId: 'a',
    });
    expect(mapShaderLog('something odd happened', 0, 1, lineMap)).toEqual([
      { message: 'something odd happened', line: null, sceneLine: null, nodeId: null },
    ]);
  });
});
