/**
 * Keeps of the template only what the shader's entry point reaches: after the variant's
 * conditionals are resolved (conditionals.ts), a function, global, struct or `#define` that no kept
 * code names is dropped (no sg_heat outside steps mode, no lens code without depth of field). The
 * template's comments stay in shaders/raymarch/, not in every assembled shader.
 */

/** One top-level declaration of template text. */
interface Unit {
  lines: string[];
  /** The name it declares; null: kept whatever uses it (a conditional left to the GLSL preprocessor). */
  name: string | null;
  /** Identifiers its code names. */
  names: Set<string>;
}

const IDENTIFIER = /[A-Za-z_]\w*/g;

/** The line without its `//` comment and trailing spaces (GLSL has no strings, so `//` always starts one). */
export function withoutComment(line: string): string {
  const at = line.indexOf('//');
  return (at < 0 ? line : line.slice(0, at)).trimEnd();
}

/** Every identifier that `text` names outside comments. */
export function namesIn(text: string): Set<string> {
  const out = new Set<string>();
  for (const line of text.split('\n')) for (const m of withoutComment(line).matchAll(IDENTIFIER)) out.add(m[0]);
  return out;
}

/**
 * The template text without comments and without the declarations nothing reachable from `roots`
 * (`main`, `mainImage`) names, in the original order. Also returns every name the kept code uses, so
 * that the caller declares only the uniforms read.
 */
export function pruneTemplate(text: string, roots: readonly string[]): { code: string; names: Set<string> } {
  const units = splitUnits(text);
  const byName = new Map<string, Unit[]>();
  for (const u of units) if (u.name) byName.set(u.name, [...(byName.get(u.name) ?? []), u]);
  const kept = new Set<Unit>();
  const names = new Set<string>();
  const work: Unit[] = units.filter((u) => u.name === null || roots.includes(u.name));
  while (work.length > 0) {
    const u = work.pop()!;
    if (kept.has(u)) continue;
    kept.add(u);
    for (const n of u.names) {
      names.add(n);
      for (const d of byName.get(n) ?? []) if (!kept.has(d)) work.push(d);
    }
  }
  const code = units
    .filter((u) => kept.has(u))
    .map((u) => u.lines.join('\n') + (u.lines.length > 1 ? '\n' : ''))
    .join('\n');
  return { code: code.replace(/\n+$/, ''), names };
}

/** Splits template text into its top-level declarations (comment lines dropped, trailing comments cut). */
function splitUnits(text: string): Unit[] {
  const units: Unit[] = [];
  let lines: string[] = [];
  let depth = 0;
  let directives = 0;
  const close = () => {
    if (lines.length === 0) return;
    const body = lines.join('\n');
    units.push({
      lines,
      name: directives > 0 || /^\s*#\s*(if|ifdef|ifndef)\b/.test(lines[0]) ? null : declaredName(lines[0]),
      names: namesIn(body),
    });
    lines = [];
    directives = 0;
  };
  for (const raw of text.split('\n')) {
    const line = withoutComment(raw);
    if (line.trim() === '') continue;
    lines.push(line);
    const directive = /^\s*#\s*(\w+)/.exec(line)?.[1];
    if (directive && depth === 0) {
      // A conditional at the top level (left for the GLSL preprocessor) is one unit to its #endif.
      if (directive === 'if' || directive === 'ifdef' || directive === 'ifndef') directives++;
      else if (directive === 'endif') directives--;
      if (directives === 0) close();
      continue;
    }
    for (const c of line) depth += c === '{' ? 1 : c === '}' ? -1 : 0;
    if (depth === 0 && directives === 0 && /[;}]\s*$/.test(line)) close();
  }
  close();
  return units;
}

/** The name a declaration's first line declares: a function, struct, global or macro. */
function declaredName(first: string): string | null {
  const m =
    /^\s*#\s*define\s+(\w+)/.exec(first) ??
    /^\s*struct\s+(\w+)/.exec(first) ??
    /^\s*(?:(?:const|highp|mediump|lowp)\s+)*\w+\s+(\w+)\s*\(/.exec(first) ??
    /^\s*(?:(?:const|highp|mediump|lowp)\s+)*\w+\s+(\w+)\s*(?:=|;|\[)/.exec(first);
  return m ? m[1] : null;
}
