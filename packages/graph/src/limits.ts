/** Size limits applied before and during validation, so hostile files cannot exhaust memory or time. */
export const LIMITS = {
  fileBytes: 4 * 1024 * 1024,
  nodes: 5000,
  edges: 20000,
  idLength: 64,
  labelLength: 200,
  nameLength: 200,
  kindLength: 64,
  paramsPerNode: 64,
  /** Longest chain of connected nodes: compiling walks the graph recursively, so depth costs stack. */
  depth: 500,
  /** Most diagnostics one validation reports; a broken 20000-edge file would otherwise list 40000. */
  diagnostics: 200,
  /** Largest magnitude accepted for any number in a document. */
  maxAbsNumber: 1e6,
  /** Most user definitions in one document; their graphs' nodes and edges count toward `nodes` and `edges`. */
  definitions: 200,
  /** Longest definition id: the instance kind `def.<id>` must fit `kindLength`. */
  definitionIdLength: 60,
  /**
   * Most nodes the scene stands for once every instance is replaced by its definition's nodes: nesting
   * multiplies (10 instances of a definition holding 10 instances of ...), and consumers that expand
   * (the CPU evaluator's differential tests, `expandInstances`) must not be handed a blow-up.
   */
  expandedNodes: 100000,
  /** Most characters of GLSL code in one definition. */
  glslCodeLength: 20000,
  /**
   * Longest GLSL body the checker parses; longer ones are refused unparsed, at no cost. Must equal
   * MAX_CODE_LENGTH of @sdfgraph/glsl (which cannot import this package).
   */
  glslParsedLength: 2000,
  /**
   * Most characters of parsed GLSL (bodies of at most `glslParsedLength`) in one document. Opening a file checks
   * its bodies on the page's thread, and @shaderfrog/glsl-parser 7.0.1 takes about 40-90 µs of CPU per character,
   * linear in the length (a 2000-character body: 80-190 ms of CPU, 0.2-0.9 s of wall time on the 2 loaded dev
   * cores; its memo cache and the garbage it makes dominate the profile, no parse option avoids them), so 6000
   * bounds a file at about half a second of parsing where 200 bodies of 2000 characters would take a minute.
   */
  glslTotalLength: 6000,
  /** Largest declared Lipschitz bound of GLSL code (the ray marcher divides its step by it). */
  maxLipschitz: 1000,
} as const;

/**
 * The most lists and objects a valid document can hold: each node is an object with a params object,
 * a position object and at most one list per param; each edge is an object with two port objects (nodes
 * and edges of definition graphs count toward the same limits); each definition is an object with lists of
 * params, shapes, nodes and edges, a graph or glsl object, a bound with its centre list (10 in all, rounded
 * up) and, per param, an object and a default list; the document, its node, edge and definition lists, the
 * camera and the render block take the rest (64 is ample). `parseDocument` refuses text with more before
 * JSON.parse builds them (issue 17, item 11): a file of 1.4 million empty objects fits in 4 MB and would cost
 * seconds to parse and check.
 */
export const MAX_CONTAINERS =
  LIMITS.nodes * (3 + LIMITS.paramsPerNode) +
  LIMITS.edges * 3 +
  LIMITS.definitions * (10 + 2 * LIMITS.paramsPerNode) +
  64;
