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
} as const;
