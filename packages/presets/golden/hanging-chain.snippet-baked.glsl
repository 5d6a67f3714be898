// sdfgraph snippet (baked): call sdScene(p) for the distance, sceneMaterial(p) for its SgMaterial.
struct SgMaterial {
  vec3 color;
  float reflectivity;
  float roughness;
  float metalness;
  vec3 emission;
};
const SgMaterial sg_defaultMaterial = SgMaterial(vec3(0.8, 0.8, 0.8), 0.0, 0.5, 0.0, vec3(0.0));
SgMaterial sg_mixMaterial(SgMaterial a, SgMaterial b, float t) {
  return SgMaterial(mix(a.color, b.color, t), mix(a.reflectivity, b.reflectivity, t), mix(a.roughness, b.roughness, t),
    mix(a.metalness, b.metalness, t), mix(a.emission, b.emission, t));
}
#ifndef SG_LAZY
#define SG_LAZY
float sg_lazy = 1e20;
float sg_lazyFloor = 0.0;
#endif
#ifndef SG_ZERO
#define SG_ZERO 0
#endif
#define SG_GROUND
// vec2(sin x, cos x) to float32 accuracy on every GPU (built-in sin/cos precision is implementation-defined; SwiftShader's is ~2e-4). Source: Moshier, Cephes Math Library (sinf.c, cosf.c): Cody-Waite reduction by pi/2, minimax polynomials on [-pi/4, pi/4].
vec2 polySinCos(float x) {
  float k = floor(x * 0.6366197723675814 + 0.5);
  // pi/2 in three parts; k * each of the first two is exact in float32 for |k| < 2^13
  float r = ((x - k * 1.5703125) - k * 4.837512969970703e-4) - k * 7.549789954891882e-8;
  float z = r * r;
  float s = r + r * z * (-1.6666654611e-1 + z * (8.3321608736e-3 + z * -1.9515295891e-4));
  float c = 1.0 - 0.5 * z + z * z * (4.166664568298827e-2 + z * (-1.388731625493765e-3 + z * 2.443315711809948e-5));
  float q = k - 4.0 * floor(k * 0.25);
  if (q < 0.5) return vec2(s, c);
  if (q < 1.5) return vec2(c, -s);
  if (q < 2.5) return vec2(-s, -c);
  return vec2(-c, s);
}

// Rodrigues' rotation formula; the point turns by -angle (degrees) so the shape turns by +angle. Source: Rodrigues (1840), en.wikipedia.org/wiki/Rodrigues'_rotation_formula.
// @requires: polySinCos
vec3 opRotateAxis(vec3 p, vec3 axis, float angle) {
  float l = length(axis);
  vec3 k = l > 1e-6 ? axis / l : vec3(0.0, 1.0, 0.0);
  vec2 t = polySinCos(radians(angle));
  float c = t.y;
  float s = -t.x;
  return p * c + cross(k, p) * s + k * (dot(k, p) * (1.0 - c));
}

// Exact box distance, b = half extents. Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdBox(vec3 p, vec3 b) {
  vec3 q = abs(p) - b;
  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}

// Exact capped cylinder along y: h = half height, r = radius. Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdCappedCylinder(vec3 p, float h, float r) {
  vec2 d = abs(vec2(length(p.xz), p.y)) - vec2(r, h);
  return min(max(d.x, d.y), 0.0) + length(max(d, 0.0));
}

// Exact chain link: a torus (radii r1, r2) in the xy plane split and stretched by le either side along y. Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdLink(vec3 p, float le, float r1, float r2) {
  vec3 q = vec3(p.x, max(abs(p.y) - le, 0.0), p.z);
  return length(vec2(length(q.xy) - r1, q.z)) - r2;
}

// Exact plane dot(p, n) + h = 0, n normalised here (a zero n gives the constant h). Source: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
float sdPlane(vec3 p, vec3 n, float h) {
  return dot(p, n / max(length(n), 1e-12)) + h;
}

float sg_def_link(vec3 p, float sg_a3, float sg_a4, vec3 sg_a5, vec3 sg_a6) {
  float sg_v8 = (sg_a4 + 90.0);
  vec3 sg_p7 = (p - sg_a5);
  vec3 sg_p9 = opRotateAxis(sg_p7, vec3(0.0, 0.0, 1.0), sg_v8);
  vec3 sg_p10 = opRotateAxis(sg_p9, vec3(0.0, 1.0, 0.0), sg_a3);
  float sg_d11 = sdLink(sg_p10, 0.14, 0.17, 0.045);
  return sg_d11;
}

SgMaterial sg_def_link_m(vec3 p, float sg_a36, float sg_a37, vec3 sg_a38, vec3 sg_a39, out float sg_o46) {
  float sg_v41 = (sg_a37 + 90.0);
  SgMaterial sg_m45 = SgMaterial(sg_a39, 0.2, 0.3, 0.8, vec3(0.0, 0.0, 0.0) * 0.0);
  vec3 sg_p40 = (p - sg_a38);
  vec3 sg_p42 = opRotateAxis(sg_p40, vec3(0.0, 0.0, 1.0), sg_v41);
  vec3 sg_p43 = opRotateAxis(sg_p42, vec3(0.0, 1.0, 0.0), sg_a36);
  float sg_d44 = sdLink(sg_p43, 0.14, 0.17, 0.045);
  sg_o46 = sg_d44;
  return sg_m45;
}

float sdScene(vec3 p) {
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  sg_d0 = min(sg_d0, sg_d1);
  float sg_d2 = sg_def_link(p, 0.0, 28.811, vec3(2.102, 1.5, 0.0), vec3(0.58, 0.6, 0.7));
  sg_d0 = min(sg_d0, sg_d2);
  float sg_c12 = sdBox(p - vec3(0.0, 0.925971687, 0.0), vec3(2.74997854, 0.574028313, 0.448056668)) - 0.35503751;
  float sg_c13 = sdBox(p - vec3((-0.648500025), 1.04100001, 0.0), vec3(0.648500025, 0.105999999, 0.0)) - 0.3550165;
  float sg_c14 = sdBox(p - vec3(1.07350004, 1.13199997, 0.0), vec3(0.634500027, 0.172999993, 0.0)) - 0.355016351;
  for (int sg_k15 = SG_ZERO; sg_k15 < 3; sg_k15++) {
    float sg_n16 = min(min(sg_c12, sg_c13), sg_c14);
    if (!(sg_n16 < sg_d0)) break;
    if (sg_n16 == sg_c12) {
      sg_c12 = 1e20;
      if (sg_n16 > sg_lazyFloor && sg_n16 > sg_lazy * 3.19975734) sg_d0 = min(sg_d0, sg_n16); else {
        vec3 sg_p17 = (p - vec3((-2.30192179), 0.8, 0.0));
        float sg_d18 = sdCappedCylinder(sg_p17, 0.8, 0.07);
        sg_d0 = min(sg_d0, sg_d18);
        vec3 sg_p19 = (p - vec3(2.30192179, 0.8, 0.0));
        float sg_d20 = sdCappedCylinder(sg_p19, 0.8, 0.07);
        sg_d0 = min(sg_d0, sg_d20);
        float sg_d21 = sg_def_link(p, 0.0, (-28.811), vec3((-2.102), 1.5, 0.0), vec3(0.78, 0.7, 0.6));
        sg_d0 = min(sg_d0, sg_d21);
        float sg_d22 = sg_def_link(p, 90.0, (-23.749), vec3((-1.708), 1.305, 0.0), vec3(0.76, 0.69, 0.61));
        sg_d0 = min(sg_d0, sg_d22);
      }
    } else if (sg_n16 == sg_c13) {
      sg_c13 = 1e20;
      if (sg_n16 > sg_lazyFloor && sg_n16 > sg_lazy * 1.01210594) sg_d0 = min(sg_d0, sg_n16); else {
        float sg_d23 = sg_def_link(p, 0.0, (-18.263), vec3((-1.297), 1.147, 0.0), vec3(0.74, 0.68, 0.62));
        sg_d0 = min(sg_d0, sg_d23);
        float sg_d24 = sg_def_link(p, 90.0, (-12.407), vec3((-0.873), 1.031, 0.0), vec3(0.72, 0.67, 0.63));
        sg_d0 = min(sg_d0, sg_d24);
        float sg_d25 = sg_def_link(p, 0.0, (-6.277), vec3((-0.439), 0.959, 0.0), vec3(0.7, 0.66, 0.64));
        sg_d0 = min(sg_d0, sg_d25);
        float sg_d26 = sg_def_link(p, 90.0, 0.0, vec3(0.0, 0.935, 0.0), vec3(0.68, 0.65, 0.65));
        sg_d0 = min(sg_d0, sg_d26);
      }
    } else {
      sg_c14 = 1e20;
      if (sg_n16 > sg_lazyFloor && sg_n16 > sg_lazy * 1.01266193) sg_d0 = min(sg_d0, sg_n16); else {
        float sg_d27 = sg_def_link(p, 0.0, 6.277, vec3(0.439, 0.959, 0.0), vec3(0.66, 0.64, 0.66));
        sg_d0 = min(sg_d0, sg_d27);
        float sg_d28 = sg_def_link(p, 90.0, 12.407, vec3(0.873, 1.031, 0.0), vec3(0.64, 0.63, 0.67));
        sg_d0 = min(sg_d0, sg_d28);
        float sg_d29 = sg_def_link(p, 0.0, 18.263, vec3(1.297, 1.147, 0.0), vec3(0.62, 0.62, 0.68));
        sg_d0 = min(sg_d0, sg_d29);
        float sg_d30 = sg_def_link(p, 90.0, 23.749, vec3(1.708, 1.305, 0.0), vec3(0.6, 0.61, 0.69));
        sg_d0 = min(sg_d0, sg_d30);
      }
    }
  }
  return sg_d0;
}

SgMaterial sceneMaterial(vec3 p) {
  SgMaterial sg_m34 = SgMaterial(vec3(0.55, 0.55, 0.58), 0.0, 0.5, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  SgMaterial sg_m55 = SgMaterial(vec3(0.35, 0.22, 0.12), 0.0, 0.8, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  float sg_d31 = 1e10;
  SgMaterial sg_m32 = sg_defaultMaterial;
  float sg_d33 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  if (sg_d33 < sg_d31) { sg_d31 = sg_d33; sg_m32 = sg_m34; }
  float sg_d35;
  SgMaterial sg_m47 = sg_def_link_m(p, 0.0, 28.811, vec3(2.102, 1.5, 0.0), vec3(0.58, 0.6, 0.7), sg_d35);
  if (sg_d35 < sg_d31) { sg_d31 = sg_d35; sg_m32 = sg_m47; }
  float sg_c48 = sdBox(p - vec3(0.0, 0.925971687, 0.0), vec3(2.74997854, 0.574028313, 0.448056668)) - 0.35503751;
  float sg_c49 = sdBox(p - vec3((-0.648500025), 1.04100001, 0.0), vec3(0.648500025, 0.105999999, 0.0)) - 0.3550165;
  float sg_c50 = sdBox(p - vec3(1.07350004, 1.13199997, 0.0), vec3(0.634500027, 0.172999993, 0.0)) - 0.355016351;
  for (int sg_k51 = SG_ZERO; sg_k51 < 3; sg_k51++) {
    float sg_n52 = min(min(sg_c48, sg_c49), sg_c50);
    if (!(sg_n52 < sg_d31)) break;
    if (sg_n52 == sg_c48) {
      sg_c48 = 1e20;
      vec3 sg_p53 = (p - vec3((-2.30192179), 0.8, 0.0));
      float sg_d54 = sdCappedCylinder(sg_p53, 0.8, 0.07);
      if (sg_d54 < sg_d31) { sg_d31 = sg_d54; sg_m32 = sg_m55; }
      vec3 sg_p56 = (p - vec3(2.30192179, 0.8, 0.0));
      float sg_d57 = sdCappedCylinder(sg_p56, 0.8, 0.07);
      if (sg_d57 < sg_d31) { sg_d31 = sg_d57; sg_m32 = sg_m55; }
      float sg_d58;
      SgMaterial sg_m59 = sg_def_link_m(p, 0.0, (-28.811), vec3((-2.102), 1.5, 0.0), vec3(0.78, 0.7, 0.6), sg_d58);
      if (sg_d58 < sg_d31) { sg_d31 = sg_d58; sg_m32 = sg_m59; }
      float sg_d60;
      SgMaterial sg_m61 = sg_def_link_m(p, 90.0, (-23.749), vec3((-1.708), 1.305, 0.0), vec3(0.76, 0.69, 0.61), sg_d60);
      if (sg_d60 < sg_d31) { sg_d31 = sg_d60; sg_m32 = sg_m61; }
    } else if (sg_n52 == sg_c49) {
      sg_c49 = 1e20;
      float sg_d62;
      SgMaterial sg_m63 = sg_def_link_m(p, 0.0, (-18.263), vec3((-1.297), 1.147, 0.0), vec3(0.74, 0.68, 0.62), sg_d62);
      if (sg_d62 < sg_d31) { sg_d31 = sg_d62; sg_m32 = sg_m63; }
      float sg_d64;
      SgMaterial sg_m65 = sg_def_link_m(p, 90.0, (-12.407), vec3((-0.873), 1.031, 0.0), vec3(0.72, 0.67, 0.63), sg_d64);
      if (sg_d64 < sg_d31) { sg_d31 = sg_d64; sg_m32 = sg_m65; }
      float sg_d66;
      SgMaterial sg_m67 = sg_def_link_m(p, 0.0, (-6.277), vec3((-0.439), 0.959, 0.0), vec3(0.7, 0.66, 0.64), sg_d66);
      if (sg_d66 < sg_d31) { sg_d31 = sg_d66; sg_m32 = sg_m67; }
      float sg_d68;
      SgMaterial sg_m69 = sg_def_link_m(p, 90.0, 0.0, vec3(0.0, 0.935, 0.0), vec3(0.68, 0.65, 0.65), sg_d68);
      if (sg_d68 < sg_d31) { sg_d31 = sg_d68; sg_m32 = sg_m69; }
    } else {
      sg_c50 = 1e20;
      float sg_d70;
      SgMaterial sg_m71 = sg_def_link_m(p, 0.0, 6.277, vec3(0.439, 0.959, 0.0), vec3(0.66, 0.64, 0.66), sg_d70);
      if (sg_d70 < sg_d31) { sg_d31 = sg_d70; sg_m32 = sg_m71; }
      float sg_d72;
      SgMaterial sg_m73 = sg_def_link_m(p, 90.0, 12.407, vec3(0.873, 1.031, 0.0), vec3(0.64, 0.63, 0.67), sg_d72);
      if (sg_d72 < sg_d31) { sg_d31 = sg_d72; sg_m32 = sg_m73; }
      float sg_d74;
      SgMaterial sg_m75 = sg_def_link_m(p, 0.0, 18.263, vec3(1.297, 1.147, 0.0), vec3(0.62, 0.62, 0.68), sg_d74);
      if (sg_d74 < sg_d31) { sg_d31 = sg_d74; sg_m32 = sg_m75; }
      float sg_d76;
      SgMaterial sg_m77 = sg_def_link_m(p, 90.0, 23.749, vec3(1.708, 1.305, 0.0), vec3(0.6, 0.61, 0.69), sg_d76);
      if (sg_d76 < sg_d31) { sg_d31 = sg_d76; sg_m32 = sg_m77; }
    }
  }
  return sg_m32;
}

float sdObjects(vec3 p) {
  float sg_d78 = 1e10;
  float sg_d79 = sg_def_link(p, 0.0, 28.811, vec3(2.102, 1.5, 0.0), vec3(0.58, 0.6, 0.7));
  sg_d78 = min(sg_d78, sg_d79);
  float sg_c80 = sdBox(p - vec3(0.0, 0.925971687, 0.0), vec3(2.74997854, 0.574028313, 0.448056668)) - 0.35503751;
  float sg_c81 = sdBox(p - vec3((-0.648500025), 1.04100001, 0.0), vec3(0.648500025, 0.105999999, 0.0)) - 0.3550165;
  float sg_c82 = sdBox(p - vec3(1.07350004, 1.13199997, 0.0), vec3(0.634500027, 0.172999993, 0.0)) - 0.355016351;
  for (int sg_k83 = SG_ZERO; sg_k83 < 3; sg_k83++) {
    float sg_n84 = min(min(sg_c80, sg_c81), sg_c82);
    if (!(sg_n84 < sg_d78)) break;
    if (sg_n84 == sg_c80) {
      sg_c80 = 1e20;
      if (sg_n84 > sg_lazyFloor && sg_n84 > sg_lazy * 3.19975734) sg_d78 = min(sg_d78, sg_n84); else {
        vec3 sg_p85 = (p - vec3((-2.30192179), 0.8, 0.0));
        float sg_d86 = sdCappedCylinder(sg_p85, 0.8, 0.07);
        sg_d78 = min(sg_d78, sg_d86);
        vec3 sg_p87 = (p - vec3(2.30192179, 0.8, 0.0));
        float sg_d88 = sdCappedCylinder(sg_p87, 0.8, 0.07);
        sg_d78 = min(sg_d78, sg_d88);
        float sg_d89 = sg_def_link(p, 0.0, (-28.811), vec3((-2.102), 1.5, 0.0), vec3(0.78, 0.7, 0.6));
        sg_d78 = min(sg_d78, sg_d89);
        float sg_d90 = sg_def_link(p, 90.0, (-23.749), vec3((-1.708), 1.305, 0.0), vec3(0.76, 0.69, 0.61));
        sg_d78 = min(sg_d78, sg_d90);
      }
    } else if (sg_n84 == sg_c81) {
      sg_c81 = 1e20;
      if (sg_n84 > sg_lazyFloor && sg_n84 > sg_lazy * 1.01210594) sg_d78 = min(sg_d78, sg_n84); else {
        float sg_d91 = sg_def_link(p, 0.0, (-18.263), vec3((-1.297), 1.147, 0.0), vec3(0.74, 0.68, 0.62));
        sg_d78 = min(sg_d78, sg_d91);
        float sg_d92 = sg_def_link(p, 90.0, (-12.407), vec3((-0.873), 1.031, 0.0), vec3(0.72, 0.67, 0.63));
        sg_d78 = min(sg_d78, sg_d92);
        float sg_d93 = sg_def_link(p, 0.0, (-6.277), vec3((-0.439), 0.959, 0.0), vec3(0.7, 0.66, 0.64));
        sg_d78 = min(sg_d78, sg_d93);
        float sg_d94 = sg_def_link(p, 90.0, 0.0, vec3(0.0, 0.935, 0.0), vec3(0.68, 0.65, 0.65));
        sg_d78 = min(sg_d78, sg_d94);
      }
    } else {
      sg_c82 = 1e20;
      if (sg_n84 > sg_lazyFloor && sg_n84 > sg_lazy * 1.01266193) sg_d78 = min(sg_d78, sg_n84); else {
        float sg_d95 = sg_def_link(p, 0.0, 6.277, vec3(0.439, 0.959, 0.0), vec3(0.66, 0.64, 0.66));
        sg_d78 = min(sg_d78, sg_d95);
        float sg_d96 = sg_def_link(p, 90.0, 12.407, vec3(0.873, 1.031, 0.0), vec3(0.64, 0.63, 0.67));
        sg_d78 = min(sg_d78, sg_d96);
        float sg_d97 = sg_def_link(p, 0.0, 18.263, vec3(1.297, 1.147, 0.0), vec3(0.62, 0.62, 0.68));
        sg_d78 = min(sg_d78, sg_d97);
        float sg_d98 = sg_def_link(p, 90.0, 23.749, vec3(1.708, 1.305, 0.0), vec3(0.6, 0.61, 0.69));
        sg_d78 = min(sg_d78, sg_d98);
      }
    }
  }
  return sg_d78;
}

float sdGroundPlane(vec3 p) {
  float sg_d99 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  return sg_d99;
}

vec4 sceneGround() {
  return vec4(normalize(vec3(0.0, 1.0, 0.0)), 0.0);
}
