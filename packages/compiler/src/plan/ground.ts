import type { Vec3 } from '@sdfgraph/graph';
import { resolveArgs, type Env } from './env.js';
import type { IrPrimitive, IrShape, IrUnion } from '../ir/types.js';

/**
 * The ground split: a plane among the root union's children (as in every scene of the paper, section
 * 4: "every scene has a ground plane"). The compiler then also writes `sdObjects` (the union without
 * it) and `sceneGround` (its unit normal and offset), and the template marches the objects and meets
 * the plane by ray intersection (shaders/raymarch/march.glsl). The plane's params stay uniforms, so
 * moving it never recompiles; adding or removing it is a structure change anyway.
 */
export interface GroundSplit {
  /** The root union (under any root materials). */
  union: IrUnion;
  /** The root union's child that is the plane, or a material of it. */
  child: IrShape;
  plane: IrPrimitive;
  /** The objects: the root union without `child`. Never empty. */
  objects: IrUnion;
}

const unwrap = (s: IrShape): IrShape => (s.op === 'material' ? unwrap(s.child) : s);

/** Finds the ground split of a scene, or null (no root union, no plane child, nothing but the plane). */
export function findGround(root: IrShape): GroundSplit | null {
  const union = unwrap(root);
  if (union.op !== 'union' || union.children.length < 2) return null;
  const child = union.children.find((c) => {
    const u = unwrap(c);
    return u.op === 'primitive' && u.def.id === 'sdf.plane';
  });
  if (!child) return null;
  const objects: IrUnion = { op: 'union', id: union.id, children: union.children.filter((c) => c !== child) };
  return { union, child, plane: unwrap(child) as IrPrimitive, objects };
}

/** The ground plane's current values: the plane is dot(p, normal) = offset, solid below. */
export interface GroundPlane {
  /** Unit normal, pointing out of the solid (up, for a floor). */
  normal: Vec3;
  offset: number;
}

/** The split-off plane's unit normal and offset for the given param values (as its CPU evaluation reads them). */
export function groundPlaneOf(split: GroundSplit, env: Env): GroundPlane {
  const { normal, offset } = resolveArgs(split.plane.args, env) as { normal: Vec3; offset: number };
  const l = Math.max(Math.hypot(normal[0], normal[1], normal[2]), 1e-12);
  return { normal: [normal[0] / l, normal[1] / l, normal[2] / l], offset };
}
