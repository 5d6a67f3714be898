import type { GraphEdge, GraphNode, SceneDocument, Vec3 } from '@sdfgraph/graph';
import { region, type Region } from '../support/renderHarness';

/**
 * The effects stage: a ground plane, a thin box standing on it (a crease for AO, a shadow to its
 * left, a thin slab for subsurface scattering, the in-focus object for depth of field) and a
 * reflective sphere further back at eye height (its top against the sky for glow; out of focus).
 * Everything is simple enough to ray-cast analytically here, which gives the tests their masks
 * (which object a pixel sees, at what distance) independently of the renderer.
 */
export const STAGE = {
  box: { center: [-1.5, 0.7, 1.5] as Vec3, half: [0.8, 0.7, 0.2] as Vec3, color: [0.9, 0.5, 0.2] as Vec3 },
  sphere: { center: [1.8, 1.7, -2.5] as Vec3, radius: 1.4, color: [0.2, 0.4, 0.9] as Vec3, reflectivity: 0.6 },
  groundColor: [0.6, 0.6, 0.6] as Vec3,
  camera: { eye: [0, 1.5, 8] as Vec3, target: [0, 1, 0] as Vec3, up: [0, 1, 0] as Vec3, fov: 45 },
  light: [0.8, 0.9, 0.6] as Vec3,
  size: [240, 180] as [number, number],
  /** The template's default far limit (maxDistance). */
  maxDistance: 100,
};

const node = (id: string, kind: string, params: GraphNode['params'], x: number, y: number): GraphNode => ({
  id,
  kind,
  params,
  position: { x: x * 220, y: y * 140 },
});
const edge = (from: string, to: string, port: string): GraphEdge => ({
  from: { node: from, port: 'out' },
  to: { node: to, port },
});

/** The Material params beyond colour and reflectivity (format version 2), at the values that change nothing. */
const MATTE = { roughness: 0.5, metalness: 0, emission: [0, 0, 0] as Vec3, emissionStrength: 0 };

/** The stage as a document; `ground: false` leaves the plane out, which makes the scene bounded. */
export function stageDoc(opts: { ground?: boolean; sphereReflectivity?: number } = {}): SceneDocument {
  const ground = opts.ground ?? true;
  const s = STAGE;
  const nodes: GraphNode[] = [
    node('box', 'sdf.box', { size: s.box.half }, 0, 0),
    node('boxMove', 'domain.translate', { offset: s.box.center }, 1, 0),
    node('boxMat', 'mat.material', { color: s.box.color, reflectivity: 0, ...MATTE }, 2, 0),
    node('sphere', 'sdf.sphere', { radius: s.sphere.radius }, 0, 1),
    node('sphereMove', 'domain.translate', { offset: s.sphere.center }, 1, 1),
    node(
      'sphereMat',
      'mat.material',
      { color: s.sphere.color, reflectivity: opts.sphereReflectivity ?? s.sphere.reflectivity, ...MATTE },
      2,
      1,
    ),
    node('all', 'op.unionN', {}, 3, 1),
    node('out', 'scene.output', {}, 4, 1),
  ];
  const edges: GraphEdge[] = [
    edge('box', 'boxMove', 'shape'),
    edge('boxMove', 'boxMat', 'shape'),
    edge('sphere', 'sphereMove', 'shape'),
    edge('sphereMove', 'sphereMat', 'shape'),
    edge('boxMat', 'all', 'shapes'),
    edge('sphereMat', 'all', 'shapes'),
    edge('all', 'out', 'shape'),
  ];
  if (ground) {
    nodes.push(
      node('ground', 'sdf.plane', { normal: [0, 1, 0], offset: 0 }, 0, 2),
      node('groundMat', 'mat.material', { color: s.groundColor, reflectivity: 0, ...MATTE }, 2, 2),
    );
    edges.push(edge('ground', 'groundMat', 'shape'), edge('groundMat', 'all', 'shapes'));
  }
  return {
    format: 'sdfgraph',
    version: 1,
    name: ground ? 'Effects stage' : 'Effects stage without ground',
    nodes,
    edges,
    output: 'out',
    camera: { ...s.camera },
    render: { lightDirection: s.light },
  };
}

// ---- vector helpers ------------------------------------------------------------------------------

export const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale = (a: Vec3, k: number): Vec3 => [a[0] * k, a[1] * k, a[2] * k];
export const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];
export const norm = (a: Vec3): Vec3 => scale(a, 1 / Math.hypot(a[0], a[1], a[2]));

// ---- camera, as shaders/raymarch/main.glsl builds it ---------------------------------------------

export interface Camera {
  eye: Vec3;
  target: Vec3;
  up: Vec3;
  fov: number;
}

/** The primary ray of image pixel (x, y), y from the top, at the pixel centre (frame 0, no AA). */
export function primaryRay(cam: Camera, w: number, h: number, x: number, y: number): { ro: Vec3; rd: Vec3 } {
  const fw = norm(sub(cam.target, cam.eye));
  const right = norm(cross(fw, cam.up));
  const up = cross(right, fw);
  const tanHalf = Math.tan((cam.fov * Math.PI) / 360);
  // gl_FragCoord is the pixel centre with y up; the read-back image has its top row first.
  const u = (2 * (x + 0.5) - w) / h;
  const v = (2 * (h - 1 - y + 0.5) - h) / h;
  return { ro: cam.eye, rd: norm(add(fw, scale(add(scale(right, u), scale(up, v)), tanHalf))) };
}

// ---- analytic scene --------------------------------------------------------------------------------

export type Hit = { kind: 'sky' } | { kind: 'ground' | 'box' | 'sphere'; t: number; p: Vec3; n: Vec3 };

function hitSphere(ro: Vec3, rd: Vec3, c: Vec3, r: number): number {
  const oc = sub(ro, c);
  const b = dot(oc, rd);
  const disc = b * b - (dot(oc, oc) - r * r);
  if (disc < 0) return Infinity;
  const t = -b - Math.sqrt(disc);
  return t > 0 ? t : Infinity;
}

function hitBox(ro: Vec3, rd: Vec3, c: Vec3, half: Vec3): { t: number; n: Vec3 } | null {
  let tNear = -Infinity;
  let tFar = Infinity;
  let n: Vec3 = [0, 0, 0];
  for (let i = 0; i < 3; i++) {
    const lo = c[i] - half[i];
    const hi = c[i] + half[i];
    if (Math.abs(rd[i]) < 1e-12) {
      if (ro[i] < lo || ro[i] > hi) return null;
      continue;
    }
    let t1 = (lo - ro[i]) / rd[i];
    let t2 = (hi - ro[i]) / rd[i];
    let sign = -1;
    if (t1 > t2) {
      [t1, t2] = [t2, t1];
      sign = 1;
    }
    if (t1 > tNear) {
      tNear = t1;
      n = [0, 0, 0];
      n[i] = sign;
    }
    tFar = Math.min(tFar, t2);
  }
  return tNear <= tFar && tNear > 0 ? { t: tNear, n } : null;
}

/** What a ray sees in the stage (with or without the ground), up to the far limit. */
export function castStage(ro: Vec3, rd: Vec3, ground = true, far = STAGE.maxDistance): Hit {
  let best: Hit = { kind: 'sky' };
  let bestT = far;
  const ts = hitSphere(ro, rd, STAGE.sphere.center, STAGE.sphere.radius);
  if (ts < bestT) {
    bestT = ts;
    const p = add(ro, scale(rd, ts));
    best = { kind: 'sphere', t: ts, p, n: norm(sub(p, STAGE.sphere.center)) };
  }
  const tb = hitBox(ro, rd, STAGE.box.center, STAGE.box.half);
  if (tb && tb.t < bestT) {
    bestT = tb.t;
    best = { kind: 'box', t: tb.t, p: add(ro, scale(rd, tb.t)), n: tb.n };
  }
  if (ground && rd[1] < 0) {
    const tg = -ro[1] / rd[1];
    if (tg < bestT) best = { kind: 'ground', t: tg, p: add(ro, scale(rd, tg)), n: [0, 1, 0] };
  }
  return best;
}

/** Exact distance to the box and sphere (not the ground). */
export function objectsDistance(p: Vec3): number {
  const q = sub(p, STAGE.box.center).map((v, i) => Math.abs(v) - STAGE.box.half[i]) as Vec3;
  const outside = Math.hypot(Math.max(q[0], 0), Math.max(q[1], 0), Math.max(q[2], 0));
  const box = outside + Math.min(Math.max(q[0], q[1], q[2]), 0);
  const c = sub(p, STAGE.sphere.center);
  const sphere = Math.hypot(c[0], c[1], c[2]) - STAGE.sphere.radius;
  return Math.min(box, sphere);
}

/**
 * min over s in (s0, far] of k * d(ro + rd s) / s for the box and sphere: the soft-shadow factor of
 * paper 3.5.6 taken over the continuous ray (the renderer's march samples it, so it can only see
 * a larger minimum). Stepping by half the distance never skips past a minimum by much.
 */
export function softShadowBound(ro: Vec3, rd: Vec3, k: number, far: number, s0 = 0.01): number {
  let res = Infinity;
  for (let s = s0; s <= far;) {
    const d = objectsDistance(add(ro, scale(rd, s)));
    res = Math.min(res, (k * d) / s);
    if (d < 0) return 0;
    s += Math.max(0.01, d * 0.5);
  }
  return res;
}

/** Closest approach of a ray (0..far) to the box, sphere and ground, sampled finely. */
export function closestApproach(ro: Vec3, rd: Vec3, far: number, ground = true): number {
  let best = Infinity;
  for (let s = 0; s <= far;) {
    const p = add(ro, scale(rd, s));
    const d = Math.min(objectsDistance(p), ground ? p[1] : Infinity);
    best = Math.min(best, d);
    if (d < 1e-4) return 0;
    s += Math.max(0.002, d * 0.5);
  }
  return best;
}

/** Per pixel of the stage image: the analytic hit. */
export function stageHits(w: number, h: number, ground = true, cam: Camera = STAGE.camera): Hit[] {
  const out: Hit[] = [];
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++) {
      const { ro, rd } = primaryRay(cam, w, h, x, y);
      out.push(castStage(ro, rd, ground));
    }
  return out;
}

/** What a pixel sees, with box faces told apart (an edge between two faces is as uncertain as a silhouette). */
export function surfaceKey(hit: Hit): string {
  return hit.kind === 'box' ? `box${hit.n.join()}` : hit.kind;
}

/**
 * Pixels whose hit (and that of every pixel within `margin`) is of `kind`, on the same box face,
 * and passes `keep`: masks away from silhouettes and edges, so a sub-pixel difference between the
 * analytic and the marched geometry (or a normal sampled across an edge) cannot put a pixel in the
 * wrong set.
 */
export function interior(
  hits: Hit[],
  w: number,
  h: number,
  kind: Hit['kind'],
  margin: number,
  keep: (hit: Hit, x: number, y: number) => boolean = () => true,
): Region {
  return region(w, h, (x, y) => {
    if (x < margin || y < margin || x >= w - margin || y >= h - margin) return false;
    const centre = hits[y * w + x];
    if (centre.kind !== kind) return false;
    const key = surfaceKey(centre);
    for (let dy = -margin; dy <= margin; dy++)
      for (let dx = -margin; dx <= margin; dx++) if (surfaceKey(hits[(y + dy) * w + x + dx]) !== key) return false;
    return keep(centre, x, y);
  });
}
