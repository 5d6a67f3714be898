import type { PortType } from '@sdfgraph/graph';

/** One colour per port type, used by handles, edges and the inspector's port tags. */
export const PORT_COLORS: Record<PortType, string> = {
  sdf: '#f0a33c',
  float: '#9aa6b8',
  vec3: '#8a7cf0',
  color: '#e3cf4a',
};

/** Short type labels drawn beside each port. */
export const PORT_TAGS: Record<PortType, string> = { sdf: 'sdf', float: 'f', vec3: 'v3', color: 'rgb' };

/** Header accent colour per palette category. */
export const CATEGORY_COLORS: Record<string, string> = {
  primitives: '#3f7cc0',
  fractals: '#9a5bc4',
  combine: '#3f9a70',
  domain: '#c07a3f',
  material: '#c0456a',
  values: '#6c7788',
  output: '#b8a23a',
  custom: '#b06ad8',
};
