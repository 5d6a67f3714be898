export * from './types.js';
export {
  CUSTOM_CATEGORY,
  definitionCatalog,
  definitionParamSpec,
  definitionSignature,
  documentCatalog,
  innerCatalog,
} from './catalog.js';
export { definitionOrder, definitionUses, type DefinitionOrder } from './order.js';
export { expandInstances, tryExpandInstances } from './expand.js';
export {
  addDefinition,
  definitionIdProblem,
  inlineInstance,
  instancesOf,
  removeDefinition,
  renameDefinition,
  updateDefinition,
} from './edit.js';
export { extractDefinition, type ExposedParam, type ExtractOptions, type ExtractResult } from './extract.js';
