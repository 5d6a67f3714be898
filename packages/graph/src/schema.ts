import { z } from 'zod';
import { LIMITS } from './limits.js';
import { renderSettingsSchema } from './renderSettings.js';
import { animationSchema } from './animation.js';
import { lightsSchema } from './lights.js';

/**
 * The structural schema of a scene document (zod). It checks shapes, types, finiteness and sizes;
 * kind-specific rules (params, ports, cycles) are checked by `validateGraph` against a catalog.
 * The JSON Schema in docs/ is generated from this same object.
 */

/** Ids; names of params, ports and options; node colours (shared by the schemas and plainNode). */
const IDENTIFIER = /^[A-Za-z0-9_-]+$/;
const NAME = /^[a-z][A-Za-z0-9]*$/;
const COLOUR = /^#[0-9a-fA-F]{6}$/;

const finite = z
  .number({
    error: (iss) =>
      typeof iss.input === 'number'
        ? 'must be a finite number (not NaN or Infinity)'
        : iss.input === undefined
          ? 'is missing'
          : 'must be a number',
  })
  .refine((n) => Math.abs(n) <= LIMITS.maxAbsNumber, {
    message: `must be between -${LIMITS.maxAbsNumber} and ${LIMITS.maxAbsNumber}`,
  });

const vec3 = z.tuple([finite, finite, finite], { error: 'must be a list of three numbers [x, y, z]' });

const identifier = z
  .string({ error: (iss) => (iss.input === undefined ? 'is missing' : 'must be a string') })
  .min(1, 'must not be empty')
  .max(LIMITS.idLength, `must be at most ${LIMITS.idLength} characters`)
  .regex(IDENTIFIER, 'may only contain letters, digits, "_" and "-"');

/** Param, port and option names: a lowercase letter, then letters and digits (messages complete "a name ..."). */
const name = z
  .string()
  .max(LIMITS.idLength, `is at most ${LIMITS.idLength} characters long`)
  .regex(NAME, 'starts with a lowercase letter and holds only letters and digits');

export const paramValueSchema = z.union([finite, z.boolean(), z.string().max(LIMITS.kindLength), vec3], {
  error: (iss) =>
    typeof iss.input === 'number'
      ? Number.isFinite(iss.input)
        ? `must be between -${LIMITS.maxAbsNumber} and ${LIMITS.maxAbsNumber}`
        : 'must be a finite number (not NaN or Infinity)'
      : 'must be a number, a boolean, an option name or a list of three numbers',
});

export const nodeSchema = z.strictObject({
  id: identifier,
  kind: z
    .string()
    .min(1, 'must not be empty')
    .max(LIMITS.kindLength, `must be at most ${LIMITS.kindLength} characters`),
  params: z.record(name, paramValueSchema).refine((r) => Object.keys(r).length <= LIMITS.paramsPerNode, {
    message: `may have at most ${LIMITS.paramsPerNode} params`,
  }),
  position: z.strictObject({ x: finite, y: finite }),
  label: z.string().max(LIMITS.labelLength, `must be at most ${LIMITS.labelLength} characters`).optional(),
  color: z.string().regex(COLOUR, 'must be a colour like "#ff8800"').optional(),
});

const portRef = z.strictObject({
  node: identifier,
  port: z
    .string()
    .max(LIMITS.idLength, `must be at most ${LIMITS.idLength} characters`)
    .regex(NAME, 'is not a valid port name (a lowercase letter, then letters and digits)'),
});

export const edgeSchema = z.strictObject({ from: portRef, to: portRef });

export const cameraSchema = z.strictObject({
  eye: vec3,
  target: vec3,
  up: vec3.optional(),
  fov: finite.refine((n) => n >= 10 && n <= 120, { message: 'must be between 10 and 120 degrees' }).optional(),
});

// ---- Definitions (version 2) --------------------------------------------------------------------
// Cross-field rules (ranges hold their default, names unique, exactly one body is checked here; the
// graph's contents, instance params and cycles) are checked by validateGraph, with messages per field.

/** Definition ids become kinds `def.<id>` and, in the compiler, parts of GLSL names: no "-" here. */
const DEFINITION_ID = /^[A-Za-z][A-Za-z0-9_]*$/;
const definitionId = z
  .string({ error: (iss) => (iss.input === undefined ? 'is missing' : 'must be a string') })
  .max(LIMITS.definitionIdLength, `must be at most ${LIMITS.definitionIdLength} characters`)
  .regex(DEFINITION_ID, 'must start with a letter and hold only letters, digits and "_"');

const definitionParamSchema = z.discriminatedUnion(
  'type',
  [
    z.strictObject({
      name,
      type: z.literal('float'),
      default: finite,
      min: finite.optional(),
      max: finite.optional(),
      doc: z.string().max(LIMITS.labelLength).optional(),
    }),
    z.strictObject({
      name,
      type: z.literal('vec3'),
      default: vec3,
      min: finite.optional(),
      max: finite.optional(),
      doc: z.string().max(LIMITS.labelLength).optional(),
    }),
    z.strictObject({
      name,
      type: z.literal('color'),
      default: vec3,
      doc: z.string().max(LIMITS.labelLength).optional(),
    }),
  ],
  { error: 'must have a "type" of "float", "vec3" or "color"' },
);

export const glslBodySchema = z.strictObject({
  code: z.string().max(LIMITS.glslCodeLength, `must be at most ${LIMITS.glslCodeLength} characters`),
  lipschitz: finite
    .refine((n) => n > 0 && n <= LIMITS.maxLipschitz, {
      message: `must be greater than 0 and at most ${LIMITS.maxLipschitz}`,
    })
    .optional(),
  bound: z
    .strictObject({ center: vec3, radius: finite.refine((n) => n > 0, { message: 'must be greater than 0' }) })
    .optional(),
});

const nodeList = <T extends z.ZodType>(item: T) =>
  z.array(item).max(LIMITS.nodes, `may hold at most ${LIMITS.nodes} nodes`);
const edgeList = <T extends z.ZodType>(item: T) =>
  z.array(item).max(LIMITS.edges, `may hold at most ${LIMITS.edges} edges`);

/** A definition whose graph holds `node` and `edge` elements (the full schema, or unchecked ones for the shell). */
const definitionSchemaOf = <N extends z.ZodType, E extends z.ZodType>(node: N, edge: E) =>
  z
    .strictObject({
      id: definitionId,
      name: z
        .string()
        .min(1, 'must not be empty')
        .max(LIMITS.nameLength, `must be at most ${LIMITS.nameLength} characters`),
      doc: z.string().max(LIMITS.labelLength, `must be at most ${LIMITS.labelLength} characters`).optional(),
      params: z
        .array(definitionParamSchema)
        .max(LIMITS.paramsPerNode, `may hold at most ${LIMITS.paramsPerNode} params`),
      shapes: z.array(name).max(LIMITS.paramsPerNode, `may hold at most ${LIMITS.paramsPerNode} shapes`),
      graph: z.strictObject({ nodes: nodeList(node), edges: edgeList(edge), output: identifier }).optional(),
      glsl: glslBodySchema.optional(),
    })
    .refine((d) => (d.graph === undefined) !== (d.glsl === undefined), {
      message: 'must have exactly one of "graph" or "glsl"',
    });

const definitionList = <T extends z.ZodType>(item: T) =>
  z.array(item).max(LIMITS.definitions, `may hold at most ${LIMITS.definitions} definitions`);

export const definitionSchema = definitionSchemaOf(nodeSchema, edgeSchema);

export const documentSchema = z.strictObject({
  format: z.literal('sdfgraph', { error: 'must be "sdfgraph"' }),
  version: z.number().int('must be a whole number'),
  name: z.string().max(LIMITS.nameLength, `must be at most ${LIMITS.nameLength} characters`).optional(),
  nodes: nodeList(nodeSchema),
  edges: edgeList(edgeSchema),
  output: identifier,
  camera: cameraSchema.optional(),
  render: renderSettingsSchema.optional(),
  definitions: definitionList(definitionSchema).optional(),
  animation: animationSchema.optional(),
  lights: lightsSchema.optional(),
});

/**
 * `documentSchema` with the node and edge elements left unchecked, so `validateGraph` can check the
 * elements one by one and stop once it has enough diagnostics (zod would build every issue first).
 */
export const documentShellSchema = documentSchema.extend({
  nodes: nodeList(z.unknown()),
  edges: edgeList(z.unknown()),
  definitions: definitionList(definitionSchemaOf(z.unknown(), z.unknown())).optional(),
});

/** The JSON Schema (draft 2020-12) of the document, generated from the zod schema. */
export function documentJsonSchema(): Record<string, unknown> {
  return z.toJSONSchema(documentSchema, { target: 'draft-2020-12', unrepresentable: 'any' }) as Record<string, unknown>;
}

// ---- The common case without zod ---------------------------------------------------------------
// Every structural edit compiles the whole document, and zod's per-element parse was half the time
// of a 500-node compile. These accept only elements that the schemas above surely accept, and return
// what zod would (a copy holding the known keys); anything else (null) goes to zod, which alone
// writes the diagnostics. schema.test.ts checks the agreement on generated elements.

const NODE_KEYS = new Set(['id', 'kind', 'params', 'position', 'label', 'color']);
const POSITION_KEYS = new Set(['x', 'y']);
const EDGE_KEYS = new Set(['from', 'to']);
const PORT_KEYS = new Set(['node', 'port']);

const isRecord = (v: unknown): v is Record<string, unknown> => {
  if (v === null || typeof v !== 'object' || Array.isArray(v)) return false;
  const proto = Object.getPrototypeOf(v);
  return proto === Object.prototype || proto === null;
};
const isFiniteNumber = (v: unknown): v is number =>
  typeof v === 'number' && Number.isFinite(v) && Math.abs(v) <= LIMITS.maxAbsNumber;
const isIdentifier = (v: unknown): v is string =>
  typeof v === 'string' && v.length >= 1 && v.length <= LIMITS.idLength && IDENTIFIER.test(v);
// (A key holding undefined, which JSON cannot write, is left to zod too.)
const hasOnly = (v: Record<string, unknown>, keys: ReadonlySet<string>) =>
  Object.keys(v).every((k) => keys.has(k) && v[k] !== undefined) && Object.getOwnPropertySymbols(v).length === 0;

function plainParamValue(v: unknown): z.infer<typeof paramValueSchema> | undefined {
  if (typeof v === 'boolean' || isFiniteNumber(v)) return v;
  if (typeof v === 'string') return v.length <= LIMITS.kindLength ? v : undefined;
  if (Array.isArray(v) && v.length === 3 && isFiniteNumber(v[0]) && isFiniteNumber(v[1]) && isFiniteNumber(v[2]))
    return [v[0], v[1], v[2]];
  return undefined;
}

/** The node as nodeSchema would parse it, or null when only zod can say (it may be invalid). */
export function plainNode(v: unknown): z.infer<typeof nodeSchema> | null {
  if (!isRecord(v) || !hasOnly(v, NODE_KEYS)) return null;
  const { id, kind, params, position, label, color } = v;
  if (!isIdentifier(id) || typeof kind !== 'string' || kind.length < 1 || kind.length > LIMITS.kindLength) return null;
  if (!isRecord(params) || !isRecord(position) || Object.getOwnPropertySymbols(params).length > 0) return null;
  const names = Object.keys(params);
  if (names.length > LIMITS.paramsPerNode) return null;
  const outParams: Record<string, z.infer<typeof paramValueSchema>> = {};
  for (const n of names) {
    if (n.length > LIMITS.idLength || !NAME.test(n)) return null;
    const value = plainParamValue(params[n]);
    if (value === undefined) return null;
    outParams[n] = value;
  }
  if (!hasOnly(position, POSITION_KEYS) || !isFiniteNumber(position.x) || !isFiniteNumber(position.y)) return null;
  const out: z.infer<typeof nodeSchema> = { id, kind, params: outParams, position: { x: position.x, y: position.y } };
  if (label !== undefined) {
    if (typeof label !== 'string' || label.length > LIMITS.labelLength) return null;
    out.label = label;
  }
  if (color !== undefined) {
    if (typeof color !== 'string' || !COLOUR.test(color)) return null;
    out.color = color;
  }
  return out;
}

function plainPort(v: unknown): { node: string; port: string } | null {
  if (!isRecord(v) || !hasOnly(v, PORT_KEYS)) return null;
  const { node, port } = v;
  if (!isIdentifier(node) || typeof port !== 'string' || port.length > LIMITS.idLength || !NAME.test(port)) return null;
  return { node, port };
}

/** The edge as edgeSchema would parse it, or null when only zod can say. */
export function plainEdge(v: unknown): z.infer<typeof edgeSchema> | null {
  if (!isRecord(v) || !hasOnly(v, EDGE_KEYS)) return null;
  const from = plainPort(v.from);
  const to = from && plainPort(v.to);
  return from && to ? { from, to } : null;
}
