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
