import type { KindDef } from '../types.js';
import { add, mix, multiply, remap, sine, subtract } from './arith.js';
import { number, time } from './values.js';
import { addVec3, color, mixColor, mixVec3, multiplyVec3, scaleVec3, subtractVec3, vec3 } from './vectors.js';

/** Values that drive params through ports. */
export const valueKinds: KindDef[] = [
  number,
  time,
  add,
  subtract,
  multiply,
  sine,
  mix,
  remap,
  vec3,
  color,
  addVec3,
  subtractVec3,
  multiplyVec3,
  scaleVec3,
  mixVec3,
  mixColor,
];
