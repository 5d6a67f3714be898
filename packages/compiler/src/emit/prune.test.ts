import { describe, expect, it } from 'vitest';
import { namesIn, pruneTemplate, withoutComment } from './prune.js';

const TEXT = `// ---- header comment
#define SG_STEP 0.7
#define SG_UNUSED 3
struct SgHit {
  float t;
};
const float SG_K = 0.5;
float sg_counter = 0.0;
// Doc comment of a.
float sg_a(float x) {
  // inside
  return x * SG_STEP; // trailing
}
float sg_b(float x) {
  return sg_a(x) + SG_K;
}
float sg_dead(float x) {
  return sg_a(x);
}
#ifndef SG_LAZY
float sg_lazy = 1.0;
#endif
void main() {
  SgHit h = SgHit(sg_b(1.0));
  sg_counter += h.t;
}`;

describe('pruneTemplate', () => {
  it('keeps what the entry point reaches, in order, without comments', () => {
    const { code, names } = pruneTemplate(TEXT, ['main']);
    expect(code).toBe(
      [
        '#define SG_STEP 0.7',
        'struct SgHit {\n  float t;\n};\n',
        'const float SG_K = 0.5;',
        'float sg_counter = 0.0;',
        'float sg_a(float x) {\n  return x * SG_STEP;\n}\n',
        'float sg_b(float x) {\n  return sg_a(x) + SG_K;\n}\n',
        '#ifndef SG_LAZY\nfloat sg_lazy = 1.0;\n#endif\n',
        'void main() {\n  SgHit h = SgHit(sg_b(1.0));\n  sg_counter += h.t;\n}',
      ].join('\n'),
    );
    expect(names.has('sg_dead')).toBe(false);
    expect(names.has('SG_UNUSED')).toBe(false);
    expect(names.has('sg_a')).toBe(true);
  });

  it('keeps nothing but conditionals left to the preprocessor when the root is absent', () => {
    expect(pruneTemplate(TEXT, ['mainImage']).code).toBe('#ifndef SG_LAZY\nfloat sg_lazy = 1.0;\n#endif');
  });
});

describe('comments and names', () => {
  it('cuts // comments and reads identifiers outside them', () => {
    expect(withoutComment('  x = 1.0; // y')).toBe('  x = 1.0;');
    expect([...namesIn('a = b2 + 1.0; // c\n// d\nfoo(e)')]).toEqual(['a', 'b2', 'foo', 'e']);
  });
});
