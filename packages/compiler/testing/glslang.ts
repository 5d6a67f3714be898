import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const dir = mkdtempSync(join(tmpdir(), 'sdfgraph-glsl-'));
let n = 0;

/** Runs glslangValidator on a fragment shader; returns null when accepted, else its message. */
export function glslangErrors(code: string): string | null {
  const file = join(dir, `s${n++}.frag`);
  writeFileSync(file, code);
  try {
    execFileSync('glslangValidator', [file], { stdio: 'pipe' });
    return null;
  } catch (e) {
    const err = e as { stdout?: Buffer; message: string };
    return err.stdout?.toString() || err.message;
  }
}

/** Wraps scene code in a minimal GLSL ES shader of the given version that calls both scene functions. */
export function wrapScene(sceneCode: string, version: '100' | '300'): string {
  const call =
    'float d = sdScene(vec3(0.1, 0.2, 0.3)); SgMaterial s = sceneMaterial(vec3(0.1, 0.2, 0.3)); ' +
    'vec4 m = vec4(s.color + s.emission, s.reflectivity + s.roughness + s.metalness);';
  return version === '100'
    ? `#version 100\nprecision highp float;\n${sceneCode}\nvoid main() { ${call} gl_FragColor = vec4(d) + m; }\n`
    : `#version 300 es\nprecision highp float;\nout vec4 sg_out;\n${sceneCode}\nvoid main() { ${call} sg_out = vec4(d) + m; }\n`;
}

/** Wraps a shadertoy image shader the way shadertoy.com does (its uniforms, a main calling mainImage), so glslang can check it. */
export function wrapShadertoy(code: string): string {
  return (
    `#version 300 es\nprecision highp float;\nprecision highp int;\nuniform vec3 iResolution;\nuniform float ` +
    `iTime;\nuniform int iFrame;\nout vec4 sg_toyOut;\n${code}\nvoid main() { mainImage(sg_toyOut, ` +
    `gl_FragCoord.xy); }\n`
  );
}
