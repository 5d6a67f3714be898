import type { ReferenceKind, ReferenceRow } from './reference.js';

/** What one run of the reference comparison measured: bench/reference.json. */
export interface ReferenceResults {
  /** The browser's WebGL renderer string, e.g. "ANGLE (Google, Vulkan 1.3.0 (SwiftShader ...))". */
  renderer: string;
  browser: string;
  machine: string;
  date: string;
  /** The code measured, e.g. "commit a49ab75" (null where unknown). */
  code?: string | null;
  settings: { size: string; rounds: number; frames: number };
  rows: ReferenceRow[];
}

/** The markers around the section in bench/RESULTS.md, so that a run of this section alone replaces only it. */
export const REFERENCE_BEGIN = '<!-- reference comparison: written by `sdfgraph bench --only reference` -->';
export const REFERENCE_END = '<!-- end of reference comparison -->';

const f1 = (x: number) => (Number.isFinite(x) ? x.toFixed(1) : '–');
const f2 = (x: number) => (Number.isFinite(x) ? x.toFixed(2) : '–');

/** Targets of issue 13 for the editor's default shader against the hand-written one. */
const FRAME_TARGET = 1.0;
const COMPILE_TARGET = 1.5;

/** The RESULTS.md section: frame times, compile + first frame and picture differences, with ratios to the reference. */
export function referenceMarkdown(r: ReferenceResults): string {
  const presets = [...new Set(r.rows.map((x) => x.preset))];
  const at = (preset: string, kind: ReferenceKind) => r.rows.find((x) => x.preset === preset && x.kind === kind)!;
  const out: string[] = [REFERENCE_BEGIN, '## Against hand-written shaders (bench/reference)', ''];
  out.push(
    `Each preset's editor shader (the renderer's default: fast march, colour), its shadertoy export (\`sdfgraph ` +
      `compile --target shadertoy\`) and a shader written by hand for the same picture (bench/reference/, plain ` +
      `sphere tracing with constants, see its README), drawn by ${r.renderer} in ${r.browser} on ${r.machine}, ` +
      `${r.date}${r.code ? ` (${r.code})` : ''}. ${r.settings.size}; the three interleaved in the same browser, ` +
      `${r.settings.rounds} rounds. Frame: the best round's median of ${r.settings.frames} frames, each drawn and ` +
      `finished by a one-pixel readPixels. Compile + first frame: the median round's difference of a new shader's ` +
      `first frame minus the same frame again (the driver does its work at the first draw; for the two ` +
      `Shadertoy-style shaders, minus the timed frames' median where that is lower); every round's shader text is ` +
      `new, so that no cache answers. Targets (issue 13): editor / reference at most ${FRAME_TARGET.toFixed(1)} ` +
      `for the frame (aim 0.7), at most ${COMPILE_TARGET.toFixed(1)} for compile + first frame.`,
    '',
  );
  out.push(
    '| preset | editor ms | shadertoy ms | reference ms | editor / reference | shadertoy / reference | editor ' +
      'compile + first ms | shadertoy | reference | editor / reference | shadertoy / reference |',
  );
  out.push('|---|---|---|---|---|---|---|---|---|---|---|');
  for (const p of presets) {
    const [e, s, ref] = (['editor', 'shadertoy', 'reference'] as const).map((k) => at(p, k));
    out.push(
      `| ${p} | ${f1(e.msPerFrame)} | ${f1(s.msPerFrame)} | ${f1(ref.msPerFrame)} | ` +
        `${f2(e.msPerFrame / ref.msPerFrame)} | ${f2(s.msPerFrame / ref.msPerFrame)} | ${f1(e.compileMs)} | ` +
        `${f1(s.compileMs)} | ${f1(ref.compileMs)} | ${f2(e.compileMs / ref.compileMs)} | ` +
        `${f2(s.compileMs / ref.compileMs)} |`,
    );
  }
  out.push(
    '',
    "Same picture: mean absolute difference from the reference's image per RGB byte (0..255; the check in tests/visual/reference.spec.ts allows 2).",
    '',
  );
  out.push('| preset | editor vs reference | shadertoy vs reference |', '|---|---|---|');
  for (const p of presets)
    out.push(`| ${p} | ${f2(at(p, 'editor').meanAbsError)} | ${f2(at(p, 'shadertoy').meanAbsError)} |`);
  out.push('', 'Every round (frame ms, compile + first ms):', '');
  out.push('| preset | kind | frame ms per round | compile + first ms per round |', '|---|---|---|---|');
  for (const row of r.rows)
    out.push(
      `| ${row.preset} | ${row.kind} | ${row.roundMs.map(f1).join(', ')} | ${row.roundCompileMs.map(f1).join(', ')} |`,
    );
  out.push(
    '',
    'The native GPU benchmark runs the same three shaders per preset at 1920x1080: bench/gpu/reference.md (`bash bench/gpu/run.sh`).',
    REFERENCE_END,
  );
  return out.join('\n');
}

/**
 * `markdown` with its reference section replaced by `section`, or with `section` added before the
 * native GPU section (at the end where there is none), so that the rest of the file is kept.
 */
export function spliceReferenceSection(markdown: string, section: string): string {
  const begin = markdown.indexOf(REFERENCE_BEGIN);
  const end = markdown.indexOf(REFERENCE_END);
  if (begin >= 0 && end > begin) return markdown.slice(0, begin) + section + markdown.slice(end + REFERENCE_END.length);
  const native = markdown.indexOf('\n## Native GPU benchmark');
  if (native >= 0) return markdown.slice(0, native + 1) + section + '\n\n' + markdown.slice(native + 1);
  return markdown.replace(/\n*$/, '\n\n') + section + '\n';
}
