// Compiles every shaders/lib function (with the functions it requires) as GLSL ES 1.00 and 3.00 with
// glslangValidator. Usage: node scripts/checkGlslLib.mjs [name ...]
import { execFileSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { renderShaderModule } from './embedShaders.mjs';

const mod = renderShaderModule();
const LIBRARY = JSON.parse(/export const LIBRARY[^=]*= (\{[\s\S]*?\});\nexport const RAYMARCH/.exec(mod)[1]);
const names = process.argv.slice(2).length ? process.argv.slice(2) : Object.keys(LIBRARY);
const dir = mkdtempSync(join(tmpdir(), 'glsl-'));
let failed = 0;

function closure(name, out = []) {
  const fn = LIBRARY[name];
  if (!fn) throw new Error(`unknown library function ${name}`);
  for (const r of fn.requires) closure(r, out);
  if (!out.includes(name)) out.push(name);
  return out;
}

for (const name of names) {
  const code = closure(name)
    .map((n) => LIBRARY[n].code)
    .join('\n');
  for (const [version, head, tail] of [
    ['100', '#version 100\nprecision highp float;\n', 'void main() { gl_FragColor = vec4(0.0); }\n'],
    ['300', '#version 300 es\nprecision highp float;\nout vec4 o;\n', 'void main() { o = vec4(0.0); }\n'],
  ]) {
    const file = join(dir, `${name}.${version}.frag`);
    writeFileSync(file, head + code + tail);
    try {
      execFileSync('glslangValidator', [file], { stdio: 'pipe' });
    } catch (e) {
      failed++;
      console.error(`FAIL ${name} (GLSL ES ${version}):\n${e.stdout?.toString() ?? e.message}`);
    }
  }
}
console.log(failed ? `${failed} failure(s)` : `ok: ${names.length} library functions compile as GLSL ES 1.00 and 3.00`);
process.exit(failed ? 1 : 0);
