import type { ParamSpec } from '@sdfgraph/graph';
import { inputPorts } from '@sdfgraph/graph';
import { KINDS, signatureOf } from './kinds/registry.js';
import { CATEGORIES } from './kinds/types.js';

const range = (p: ParamSpec): string => {
  switch (p.type) {
    case 'float':
    case 'int':
      return `${p.min} .. ${p.max}`;
    case 'enum':
      return p.options.join(' / ');
    case 'vec3':
      return p.min !== undefined ? `${p.min} .. ${p.max}` : '';
    case 'color':
      return '0 .. 1';
    default:
      return '';
  }
};

const text = (s: string) => s.replace(/\|/g, '\\|');

/** docs/kinds.md, generated from the catalog (`npm run docs`); a test keeps the committed file current. */
export function kindsMarkdown(): string {
  const out: string[] = [
    '# Node kinds',
    '',
    'Generated from the node catalog (`packages/compiler/src/kinds`); do not edit by hand.',
    '',
  ];
  for (const cat of CATEGORIES) {
    const kinds = KINDS.filter((k) => k.category === cat);
    if (kinds.length === 0) continue;
    out.push(`## ${cat[0].toUpperCase()}${cat.slice(1)}`, '');
    for (const k of kinds) {
      const sig = signatureOf(k);
      const exact = 'exact' in k ? (k.exact ? 'exact distance' : 'bound (not exact)') : '';
      out.push(`### ${k.title} \`${k.id}\``, '', text(k.doc), '');
      const meta = [`output: ${sig.output ?? 'none'}`, exact, `source: ${k.source}`].filter(Boolean);
      out.push(meta.map((m) => `- ${text(m)}`).join('\n'), '');
      const sdfInputs = inputPorts(sig).filter((p) => p.type === 'sdf');
      if (sdfInputs.length)
        out.push(`Inputs: ${sdfInputs.map((p) => `\`${p.name}\`${p.variadic ? ' (many)' : ''}`).join(', ')}`, '');
      if (k.params.length) {
        out.push('| param | type | default | range | port |', '|---|---|---|---|---|');
        for (const p of k.params) {
          const drivable = p.type === 'float' || p.type === 'vec3' || p.type === 'color';
          out.push(
            `| \`${p.name}\` | ${p.type} | ${JSON.stringify(p.default)} | ${text(range(p))} | ${drivable ? 'yes' : ''} |`,
          );
        }
        out.push('');
      }
    }
  }
  return out.join('\n');
}
