import type { KindDef } from '../types.js';

export const output: KindDef = {
  role: 'output',
  id: 'scene.output',
  title: 'Scene Output',
  category: 'output',
  doc: 'The shape connected here is the scene that is rendered.',
  source: 'sdfgraph',
  params: [],
  lib: [],
};
