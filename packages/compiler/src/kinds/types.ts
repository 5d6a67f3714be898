import type { InputSpec, ParamSpec, PortType, Vec3 } from '@sdfgraph/graph';
import type { Bound } from '../math/bounds.js';

/**
 * A node kind is data: its ports, params, doc line, GLSL, CPU evaluation, bounds and exactness.
 * The validator, the compiler, the CPU evaluator, the inspector UI and docs/kinds.md all read it.
 */

// Bounds are maths (math/bounds.ts); kinds name them in their `bounds` functions.
export type { Bound, Sphere } from '../math/bounds.js';

/** Palette groups, in the order the editor shows them. */
export const CATEGORIES = ['primitives', 'fractals', 'combine', 'domain', 'material', 'values', 'output'] as const;
export type Category = (typeof CATEGORIES)[number];

type ArgType<S extends ParamSpec> = S['type'] extends 'vec3' | 'color' ? Vec3 : number;

/**
 * CPU-side argument values, keyed by param name: vec3/colour params are `Vec3`; float and int are numbers;
 * bool is 0 or 1; enum is the option's index. GLSL receives the same encoding.
 */
export type CpuArgs<P extends readonly ParamSpec[]> = { [S in P[number] as S['name']]: ArgType<S> };

/**
 * GLSL-side arguments: each is a GLSL expression of type float (float/int/bool/enum params) or vec3.
 * The expression may be a uniform slot, a baked literal or a value computed from a driving edge.
 */
export type GlslArgs<P extends readonly ParamSpec[]> = { [S in P[number] as S['name']]: string };

/** Per-evaluation context for value nodes. */
export interface ValueContext {
  time: number;
}

interface BaseDef<P extends readonly ParamSpec[]> {
  id: string;
  title: string;
  category: Category;
  /** One line for the palette tooltip and docs/kinds.md. */
  doc: string;
  /** Where the formula comes from (one line), e.g. `Quilez, "Distance functions" (iquilezles.org/articles/distfunctions)`. */
  source: string;
  params: P;
  /** GLSL library functions (file names under shaders/lib, without extension) this kind's code calls. */
  lib: readonly string[];
}

/** A shape with no sdf inputs: primitives, fractals and the paper's scenes. */
export interface PrimitiveDef<P extends readonly ParamSpec[] = readonly ParamSpec[]> extends BaseDef<P> {
  role: 'primitive';
  /** True when the function is an exact Euclidean distance; false when it is only a bound. */
  exact: boolean;
  /** Upper bound of |grad f| (1 for exact distances); the march divides its step by it. */
  lipschitz(a: CpuArgs<P>): number;
  /** The distance at point expression `p` (a GLSL vec3 expression); returns a float expression. */
  glsl(p: string, a: GlslArgs<P>): string;
  cpu(p: Vec3, a: CpuArgs<P>): number;
  bounds(a: CpuArgs<P>): Bound;
}

/** A node that changes the point its one child (`shape`) is evaluated at, and/or the child's distance. */
export interface DomainDef<P extends readonly ParamSpec[] = readonly ParamSpec[]> extends BaseDef<P> {
  role: 'domain';
  exact: boolean;
  /** Factor this node multiplies its child's Lipschitz bound by. */
  lipschitz(a: CpuArgs<P>): number;
  /** Maps the node's input point to the child's point. */
  point?: { glsl(p: string, a: GlslArgs<P>): string; cpu(p: Vec3, a: CpuArgs<P>): Vec3 };
  /** Maps the child's distance `d`; `p` is the node's input point (before `point`). */
  distance?: { glsl(d: string, p: string, a: GlslArgs<P>): string; cpu(d: number, p: Vec3, a: CpuArgs<P>): number };
  /** The node's bound from its child's bound (both in their own frames). */
  bounds(child: Bound, a: CpuArgs<P>): Bound;
}

/** A binary combinator of shapes `a` and `b` (CSG). */
export interface CombineDef<P extends readonly ParamSpec[] = readonly ParamSpec[]> extends BaseDef<P> {
  role: 'combine';
  exact: boolean;
  /** Factor applied on top of max(L_a, L_b). */
  lipschitz(a: CpuArgs<P>): number;
  glsl(da: string, db: string, a: GlslArgs<P>): string;
  cpu(da: number, db: number, a: CpuArgs<P>): number;
  /** Weight (0..1) of b's material in the result; hard variants use a step, smooth ones blend. */
  blend: { glsl(da: string, db: string, a: GlslArgs<P>): string; cpu(da: number, db: number, a: CpuArgs<P>): number };
  bounds(ba: Bound, bb: Bound, a: CpuArgs<P>): Bound;
  /** Marks the plain hard union, which the compiler flattens into n-ary unions with bounding-volume culling. */
  hardUnion?: boolean;
}

/** The n-ary hard union over a variadic `shapes` input; the compiler emits it with culling. */
export interface UnionDef<P extends readonly ParamSpec[] = readonly ParamSpec[]> extends BaseDef<P> {
  role: 'union';
}

/**
 * A surface's material as the CPU evaluator carries it, in the order of the GLSL struct `SgMaterial`
 * (packages/compiler/src/compile.ts): rgb colour, reflectivity, roughness, metalness, rgb emission
 * (colour times strength). Combines blend every component by the same weight.
 */
export type MaterialValue = [number, number, number, number, number, number, number, number, number];

/** Sets the material (colour, reflectivity, roughness, metalness, emission) of its child shape. */
export interface MaterialDef<P extends readonly ParamSpec[] = readonly ParamSpec[]> extends BaseDef<P> {
  role: 'material';
  /** An `SgMaterial` expression. */
  glsl(a: GlslArgs<P>): string;
  cpu(a: CpuArgs<P>): MaterialValue;
}

/** A value (float, vec3 or colour) computed from params, driving edges and time; no point dependence. */
export interface ValueDef<P extends readonly ParamSpec[] = readonly ParamSpec[]> extends BaseDef<P> {
  role: 'value';
  output: Exclude<PortType, 'sdf'>;
  glsl(a: GlslArgs<P>): string;
  cpu(a: CpuArgs<P>, ctx: ValueContext): number | Vec3;
  /** True when the value changes with time (the renderer then re-packs uniforms every frame). */
  usesTime?: boolean;
}

/** The scene output: one `shape` input. */
export interface OutputDef<P extends readonly ParamSpec[] = readonly ParamSpec[]> extends BaseDef<P> {
  role: 'output';
}

export type KindDef<P extends readonly ParamSpec[] = readonly ParamSpec[]> =
  PrimitiveDef<P> | DomainDef<P> | CombineDef<P> | UnionDef<P> | MaterialDef<P> | ValueDef<P> | OutputDef<P>;

export type Role = KindDef['role'];

/** The sdf input ports each role declares; params are additionally exposed as ports by the graph layer. */
export function roleInputs(role: Role): InputSpec[] {
  switch (role) {
    case 'primitive':
    case 'value':
      return [];
    case 'domain':
    case 'material':
    case 'output':
      return [{ name: 'shape', type: 'sdf' }];
    case 'combine':
      return [
        { name: 'a', type: 'sdf' },
        { name: 'b', type: 'sdf' },
      ];
    case 'union':
      return [{ name: 'shapes', type: 'sdf', variadic: true }];
  }
}

/*
 * Typed constructors: `const P` infers the param tuple, so `a.radius` is typed in glsl/cpu/bounds and
 * the definition keeps that type for whoever imports it (`sphere.cpu(p, { radius: 1 })` is checked).
 * The registry holds them all as KindDef, whose args are records by name. That needs no cast: the
 * functions above are declared as methods, whose parameters TypeScript compares both ways, so a
 * definition for `{ radius }` stands where one for any record of args is expected, which is the one
 * unchecked step: the compiler passes each kind the args lowered from that kind's own params.
 */
export const primitive = <const P extends readonly ParamSpec[]>(d: Omit<PrimitiveDef<P>, 'role'>): PrimitiveDef<P> => ({
  role: 'primitive',
  ...d,
});
export const domain = <const P extends readonly ParamSpec[]>(d: Omit<DomainDef<P>, 'role'>): DomainDef<P> => ({
  role: 'domain',
  ...d,
});
export const combine = <const P extends readonly ParamSpec[]>(d: Omit<CombineDef<P>, 'role'>): CombineDef<P> => ({
  role: 'combine',
  ...d,
});
export const material = <const P extends readonly ParamSpec[]>(d: Omit<MaterialDef<P>, 'role'>): MaterialDef<P> => ({
  role: 'material',
  ...d,
});
export const value = <const P extends readonly ParamSpec[]>(d: Omit<ValueDef<P>, 'role'>): ValueDef<P> => ({
  role: 'value',
  ...d,
});
