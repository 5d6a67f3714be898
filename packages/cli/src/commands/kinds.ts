import { KINDS, signatureOf } from '@sdfgraph/compiler';

/** `sdfgraph kinds [--json]`: the node catalog. */
export function kindsCommand(opts: { json?: boolean }): number {
  if (opts.json) {
    const list = KINDS.map((k) => ({
      ...signatureOf(k),
      doc: k.doc,
      source: k.source,
      exact: 'exact' in k ? k.exact : undefined,
    }));
    process.stdout.write(JSON.stringify(list, null, 2) + '\n');
    return 0;
  }
  const width = Math.max(...KINDS.map((k) => k.id.length));
  let category = '';
  for (const k of KINDS) {
    if (k.category !== category) {
      category = k.category;
      process.stdout.write(`\n${category}\n`);
    }
    const params = k.params.map((p) => p.name).join(', ');
    process.stdout.write(`  ${k.id.padEnd(width)}  ${k.doc}${params ? `  [${params}]` : ''}\n`);
  }
  return 0;
}
