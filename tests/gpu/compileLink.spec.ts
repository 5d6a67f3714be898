import { expect, test } from '@playwright/test';
import { compileGraph, KINDS, sampleDocument } from '@sdfgraph/compiler';
import { PRESETS } from '@sdfgraph/presets';

/** Compiles and links full fragment shaders in real Chromium WebGL (1 and 2); returns the failures. */
async function compileLinkAll(
  page: import('@playwright/test').Page,
  api: 'webgl' | 'webgl2',
  shaders: { name: string; code: string }[],
) {
  return page.evaluate(
    ({ api, shaders }) => {
      const gl = document.createElement('canvas').getContext(api) as WebGLRenderingContext | null;
      if (!gl) return [`${api} is not available`];
      const vs =
        api === 'webgl2'
          ? '#version 300 es\nin vec2 position;\nvoid main() { gl_Position = vec4(position, 0.0, 1.0); }\n'
          : 'attribute vec2 position;\nvoid main() { gl_Position = vec4(position, 0.0, 1.0); }\n';
      const failures: string[] = [];
      for (const s of shaders) {
        const prog = gl.createProgram()!;
        for (const [type, src] of [
          [gl.VERTEX_SHADER, vs],
          [gl.FRAGMENT_SHADER, s.code],
        ] as const) {
          const sh = gl.createShader(type)!;
          gl.shaderSource(sh, src);
          gl.compileShader(sh);
          if (!gl.getShaderParameter(sh, gl.COMPILE_STATUS)) failures.push(`${s.name}: ${gl.getShaderInfoLog(sh)}`);
          gl.attachShader(prog, sh);
        }
        gl.linkProgram(prog);
        if (!gl.getProgramParameter(prog, gl.LINK_STATUS))
          failures.push(`${s.name}: link: ${gl.getProgramInfoLog(prog)}`);
        gl.deleteProgram(prog);
      }
      return failures;
    },
    { api, shaders },
  );
}

const documents = [
  ...KINDS.map((k) => ({ name: k.id, doc: sampleDocument(k.id) })),
  ...PRESETS.map((p) => ({ name: p.id, doc: p.document })),
];

for (const [api, target] of [
  ['webgl2', 'webgl2'],
  ['webgl', 'webgl1'],
] as const) {
  test(`every kind and preset compiles and links as a full ${target} shader in Chromium`, async ({ page }) => {
    test.setTimeout(600_000);
    const shaders = documents.map(({ name, doc }) => ({ name, code: compileGraph(doc, { target }).code }));
    expect(shaders.every((s) => s.code.includes('void main'))).toBe(true);
    expect(await compileLinkAll(page, api, shaders)).toEqual([]);
  });
}
