export * from './types.js';
export {
  CUSTOM_CATEGORY,
  definitionCatalog,
  definitionParamSpec,
  definitionSignature,
  documentCatalog,
} from './catalog.js';
