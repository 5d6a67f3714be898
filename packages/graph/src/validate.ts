import { checkAnimation } from './animationCheck.js';
import { checkGraph } from './checkGraph.js';
import { checkSchema } from './checkSchema.js';
import { documentCatalog } from './definitions/catalog.js';
import { checkDefinitions, describeCount, expandedSize } from './definitions/validate.js';
import { LIMITS } from './limits.js';
import { error, quote, Report } from './report.js';
import type { Catalog } from './signature.js';
import type { Diagnostic, Result, SceneDocument } from './types.js';

/**
 * Checks a document (already JSON-parsed and migrated) against the format schema and the node catalog.
 * Every problem is reported (up to LIMITS.diagnostics), each with its JSON path, node id and a
 * sentence a user understands. Pass the built-in catalog: the document's definitions are checked here
 * too, each graph against its own catalog (see `documentCatalog` and `definitionCatalog`).
 *
 * @example
 * const r = validateGraph(JSON.parse(text), catalog);
 * if (!r.ok) for (const d of r.errors) console.log(`${d.path}: ${d.message}`);
 */
export function validateGraph(input: unknown, catalog: Catalog): Result<SceneDocument> {
  let doc: SceneDocument;
  try {
    const checked = checkSchema(input);
    if (!checked.ok) return checked;
    doc = checked.value;
  } catch (e) {
    return unreadable(e);
  }
  const withInstances = documentCatalog(catalog, doc);
  const errors = [...checkSemantics(doc, catalog, withInstances), ...checkAnimation(doc, withInstances)];
  return errors.length > 0 ? { ok: false, errors } : { ok: true, value: doc, warnings: [] };
}

/**
 * The result for a value that throws while it is read. Only objects built in code get here (a getter or
 * proxy that throws); parsed JSON never does.
 */
export function unreadable(e: unknown): Result<never> {
  const reason = e instanceof Error ? e.message : String(e);
  return {
    ok: false,
    errors: [
      error('unreadable', '(document)', `The document could not be read: reading it failed with ${quote(reason)}.`),
    ],
  };
}

/** Definitions first (their measures bound the scene's depth and size), then the scene's own graph. */
function checkSemantics(doc: SceneDocument, base: Catalog, catalog: Catalog): Diagnostic[] {
  const report = new Report();
  const { depthOf, sizeOf } = checkDefinitions(doc, base, report);
  checkGraph(doc, catalog, report, { prefix: '', depthOf });
  if (doc.definitions?.length) {
    const size = expandedSize(doc.nodes, sizeOf);
    if (size > LIMITS.expandedNodes)
      report.add(
        error(
          'too-large',
          'nodes',
          `The scene expands to ${describeCount(size)} nodes once every instance is replaced by its definition's ` +
            `nodes; at most ${LIMITS.expandedNodes} are allowed.`,
        ),
      );
  }
  return report.done();
}

export { checkParam } from './checkParam.js';
