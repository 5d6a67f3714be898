import { mkdtempSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { PRESETS } from '@sdfgraph/presets';
import { glslangErrors } from '@sdfgraph/compiler/testing/glslang';
import { referenceSceneText, writeReferenceScenes } from './gpuExport.js';
import { shadertoyWebgl2 } from './rawShader.js';
import { REFERENCE_PRESETS, referenceSource, shadertoyExport } from './reference.js';
import { REFERENCE_BEGIN, REFERENCE_END, spliceReferenceSection } from './referenceReport.js';
import { referenceRunOptions } from './referenceRun.js';

const preset = (id: string) => PRESETS.find((p) => p.id === id)!;

describe.each(REFERENCE_PRESETS.map((id) => [id]))('the hand-written reference of %s', (id) => {
  it("is a Shadertoy Image shader that glslangValidator accepts in the harness's WebGL2 wrapper", () => {
    const source = referenceSource(id);
    expect(source).toMatch(/^void mainImage\(out vec4 fragColor, in vec2 fragCoord\) \{$/m);
    // What a user pastes into Shadertoy declares none of Shadertoy's inputs itself.
    expect(source).not.toMatch(/^\s*uniform /m);
    expect(glslangErrors(shadertoyWebgl2(source, 3))).toBeNull();
  });

  it('cites a source for each formula: sphere tracing, normals, equations (1) and (3), shadows, fog', () => {
    const source = referenceSource(id);
    for (const cite of [
      'Hart 1994',
      'iquilezles.org/articles/normalsSDF',
      'Equation (1) of the paper (3.5.1)',
      'Equation (3) of the paper (3.5.4)',
      'paper 3.5.6',
      'paper 3.5.3',
    ])
      expect(source).toContain(cite);
  });

  it("is named with the preset's camera", () => {
    const { eye, target, fov } = preset(id).document.camera!;
    const source = referenceSource(id);
    expect(source).toContain(
      `const vec3 EYE = vec3(${eye.map((x) => x.toFixed(Math.max(1, String(x).split('.')[1]?.length ?? 0))).join(', ')});`,
    );
    expect(source).toContain(
      `const vec3 TARGET = vec3(${target.map((x) => x.toFixed(Math.max(1, String(x).split('.')[1]?.length ?? 0))).join(', ')});`,
    );
    expect(source).toContain(`const float FOV = ${(fov ?? 45).toFixed(1)};`);
  });

  it("the preset's shadertoy export passes glslangValidator in the same wrapper", () => {
    expect(glslangErrors(shadertoyWebgl2(shadertoyExport(preset(id).document), 0))).toBeNull();
  });
});

describe('shadertoyWebgl2', () => {
  it('makes the program text unique per nonce with a branch the compiler must keep', () => {
    const a = shadertoyWebgl2('void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }', 0);
    const b = shadertoyWebgl2('void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }', 1);
    expect(a).toContain('sg_shadertoyColor = iTime < -1.0 ? vec4(0.0) : color;');
    expect(b).toContain('sg_shadertoyColor = iTime < -2.0 ? vec4(0.0) : color;');
    expect(a.split('\n')[0]).toBe('#version 300 es');
  });
});

describe('the GPU benchmark files of the reference comparison', () => {
  it("writes the editor, shadertoy and reference shader of each preset, the last two with Shadertoy's inputs set", () => {
    const dir = mkdtempSync(join(tmpdir(), 'sdfgraph-ref-'));
    try {
      const names = writeReferenceScenes(
        dir,
        PRESETS.filter((p) => (REFERENCE_PRESETS as readonly string[]).includes(p.id)),
        [320, 200],
      );
      expect(names.sort()).toEqual(
        REFERENCE_PRESETS.flatMap((id) => ['editor', 'reference', 'shadertoy'].map((k) => `${id}.${k}.txt`)).sort(),
      );
      expect(readdirSync(dir).length).toBe(9);
      const ref = readFileSync(join(dir, 'mandelbulb.reference.txt'), 'utf8').split('\n');
      expect(ref.slice(0, 9)).toEqual([
        'sdfgraph-gpu 1',
        'name mandelbulb',
        'mode reference',
        'size 320 200',
        'count 0',
        'u iResolution 3 320 200 1',
        'u iTime 1 0',
        'u iFrame 1 0',
        'shader',
      ]);
      const editor = referenceSceneText('mandelbulb', preset('mandelbulb').document, 'editor', [320, 200]);
      expect(editor).toMatch(/^mode editor$/m);
      expect(editor).toMatch(/^u sg_resolution 2 320 200$/m);
      expect(glslangErrors(editor.slice(editor.indexOf('\nshader\n') + 8))).toBeNull();
    } finally {
      rmSync(dir, { recursive: true, force: true });
    }
  });
});

describe('spliceReferenceSection', () => {
  const section = `${REFERENCE_BEGIN}\n## Against hand-written shaders\nnew\n${REFERENCE_END}`;
  it('replaces an earlier section and keeps everything around it', () => {
    const before = `# results\n\nintro\n\n${REFERENCE_BEGIN}\nold\n${REFERENCE_END}\n\n## Native GPU benchmark (bench/gpu)\n\ntable\n`;
    expect(spliceReferenceSection(before, section)).toBe(
      `# results\n\nintro\n\n${section}\n\n## Native GPU benchmark (bench/gpu)\n\ntable\n`,
    );
  });
  it('puts a first section before the native GPU section, or at the end', () => {
    expect(
      spliceReferenceSection('# r\n\n## Notes\n\n- a\n\n## Native GPU benchmark (bench/gpu)\n\nt\n', section),
    ).toBe(`# r\n\n## Notes\n\n- a\n\n${section}\n\n## Native GPU benchmark (bench/gpu)\n\nt\n`);
    expect(spliceReferenceSection('# r\n\ntext', section)).toBe(`# r\n\ntext\n\n${section}\n`);
  });
});

describe('referenceRunOptions', () => {
  it('takes the first size, at most 500 wide in a full run, and 3 rounds of 3 frames by default', () => {
    expect(referenceRunOptions({ sizes: '500x400,1920x1080' }, 'bench')).toEqual({
      size: [500, 400],
      rounds: 3,
      frames: 3,
      wanted: null,
      out: 'bench',
      images: false,
    });
    expect(referenceRunOptions({ sizes: '1920x1080' }, 'bench').size).toEqual([500, 400]);
    expect(
      referenceRunOptions({ only: 'reference', sizes: '1920x1080', rounds: '2', presets: 'mandelbulb' }, 'o'),
    ).toMatchObject({ size: [1920, 1080], rounds: 2, wanted: ['mandelbulb'] });
    expect(referenceRunOptions({ quick: true }, 'o')).toMatchObject({ size: [200, 160], rounds: 1, frames: 1 });
  });
  it('refuses an unknown section and counts out of range, naming the flag', () => {
    expect(() => referenceRunOptions({ only: 'scaling' }, 'o')).toThrow(
      '--only takes one of: reference, mesh (got "scaling")',
    );
    expect(() => referenceRunOptions({ rounds: '0' }, 'o')).toThrow('--rounds must be a whole number 1..100 (got "0")');
    expect(() => referenceRunOptions({ frames: '2.5' }, 'o')).toThrow(
      '--frames must be a whole number 1..1000 (got "2.5")',
    );
  });
});
