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

float sg_def_link(vec3 p, float sg_a13, float sg_a14, vec3 sg_a15, vec3 sg_a16) {
  vec3 sg_p17 = (p - sg_a15);
  vec3 sg_p18 = opRotateAxis(sg_p17, vec3(0.0, 0.0, 1.0), sg_a14);
  vec3 sg_p19 = opRotateAxis(sg_p18, vec3(0.0, 0.0, 1.0), 90.0);
  vec3 sg_p20 = opRotateAxis(sg_p19, vec3(0.0, 1.0, 0.0), sg_a13);
  float sg_d21 = sdLink(sg_p20, 0.14, 0.17, 0.045);
  return sg_d21;
}

SgMaterial sg_def_link_m(vec3 p, float sg_a50, float sg_a51, vec3 sg_a52, vec3 sg_a53, out float sg_o60) {
  SgMaterial sg_m59 = SgMaterial(sg_a53, 0.35, 0.3, 0.8, vec3(0.0, 0.0, 0.0) * 0.0);
  vec3 sg_p54 = (p - sg_a52);
  vec3 sg_p55 = opRotateAxis(sg_p54, vec3(0.0, 0.0, 1.0), sg_a51);
  vec3 sg_p56 = opRotateAxis(sg_p55, vec3(0.0, 0.0, 1.0), 90.0);
  vec3 sg_p57 = opRotateAxis(sg_p56, vec3(0.0, 1.0, 0.0), sg_a50);
  float sg_d58 = sdLink(sg_p57, 0.14, 0.17, 0.045);
  sg_o60 = sg_d58;
  return sg_m59;
}

float sdScene(vec3 p) {
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  sg_d0 = min(sg_d0, sg_d1);
  float sg_c2 = sdBox(p - vec3(0.0, 0.925971687, 0.0), vec3(3.12641501, 0.574028313, 0.448056668)) - 0.355041265;
  float sg_c3 = sdBox(p - vec3((-1.07350004), 0.903999984, 0.0), vec3(0.634500027, 0.172999993, 0.0)) - 0.355016351;
  float sg_c4 = sdBox(p - vec3(0.648500025, 0.813499987, 0.0), vec3(0.648500025, 0.1065, 0.0)) - 0.3550165;
  float sg_c5 = sdBox(p - vec3(2.09299994, 1.28849995, 0.0), vec3(0.38499999, 0.211500004, 0.0)) - 0.355013847;
  for (int sg_k6 = SG_ZERO; sg_k6 < 4; sg_k6++) {
    float sg_n7 = min(min(min(sg_c2, sg_c3), sg_c4), sg_c5);
    if (!(sg_n7 < sg_d0)) break;
    if (sg_n7 == sg_c2) {
      sg_c2 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * 3.56509876) sg_d0 = min(sg_d0, sg_n7); else {
        vec3 sg_p8 = (p - vec3((-2.67835833), 0.8, 0.0));
        float sg_d9 = sdCappedCylinder(sg_p8, 0.8, 0.07);
        sg_d0 = min(sg_d0, sg_d9);
        vec3 sg_p10 = (p - vec3(2.67835833, 0.8, 0.0));
        float sg_d11 = sdCappedCylinder(sg_p10, 0.8, 0.07);
        sg_d0 = min(sg_d0, sg_d11);
        float sg_d12 = sg_def_link(p, 0.0, (-33.425), vec3((-2.478), 1.5, 0.0), vec3(0.78, 0.7, 0.6));
        sg_d0 = min(sg_d0, sg_d12);
        float sg_d22 = sg_def_link(p, 90.0, (-28.811), vec3((-2.102), 1.272, 0.0), vec3(0.76, 0.69, 0.61));
        sg_d0 = min(sg_d0, sg_d22);
      }
    } else if (sg_n7 == sg_c3) {
      sg_c3 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * 1.01266193) sg_d0 = min(sg_d0, sg_n7); else {
        float sg_d23 = sg_def_link(p, 0.0, (-23.749), vec3((-1.708), 1.077, 0.0), vec3(0.74, 0.68, 0.62));
        sg_d0 = min(sg_d0, sg_d23);
        float sg_d24 = sg_def_link(p, 90.0, (-18.263), vec3((-1.297), 0.92, 0.0), vec3(0.72, 0.67, 0.63));
        sg_d0 = min(sg_d0, sg_d24);
        float sg_d25 = sg_def_link(p, 0.0, (-12.407), vec3((-0.873), 0.803, 0.0), vec3(0.7, 0.66, 0.64));
        sg_d0 = min(sg_d0, sg_d25);
        float sg_d26 = sg_def_link(p, 90.0, (-6.277), vec3((-0.439), 0.731, 0.0), vec3(0.68, 0.65, 0.65));
        sg_d0 = min(sg_d0, sg_d26);
      }
    } else if (sg_n7 == sg_c4) {
      sg_c4 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * 1.01218677) sg_d0 = min(sg_d0, sg_n7); else {
        float sg_d27 = sg_def_link(p, 0.0, 0.0, vec3(0.0, 0.707, 0.0), vec3(0.66, 0.64, 0.66));
        sg_d0 = min(sg_d0, sg_d27);
        float sg_d28 = sg_def_link(p, 90.0, 6.277, vec3(0.439, 0.731, 0.0), vec3(0.64, 0.63, 0.67));
        sg_d0 = min(sg_d0, sg_d28);
        float sg_d29 = sg_def_link(p, 0.0, 12.407, vec3(0.873, 0.803, 0.0), vec3(0.62, 0.62, 0.68));
        sg_d0 = min(sg_d0, sg_d29);
        float sg_d30 = sg_def_link(p, 90.0, 18.263, vec3(1.297, 0.92, 0.0), vec3(0.6, 0.61, 0.69));
        sg_d0 = min(sg_d0, sg_d30);
      }
    } else {
      sg_c5 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * 0.794268966) sg_d0 = min(sg_d0, sg_n7); else {
        float sg_d31 = sg_def_link(p, 0.0, 23.749, vec3(1.708, 1.077, 0.0), vec3(0.58, 0.6, 0.7));
        sg_d0 = min(sg_d0, sg_d31);
        float sg_d32 = sg_def_link(p, 90.0, 28.811, vec3(2.102, 1.272, 0.0), vec3(0.56, 0.59, 0.71));
        sg_d0 = min(sg_d0, sg_d32);
        float sg_d33 = sg_def_link(p, 0.0, 33.425, vec3(2.478, 1.5, 0.0), vec3(0.54, 0.58, 0.72));
        sg_d0 = min(sg_d0, sg_d33);
      }
    }
  }
  return sg_d0;
}

SgMaterial sceneMaterial(vec3 p) {
  SgMaterial sg_m37 = SgMaterial(vec3(0.55, 0.55, 0.58), 0.0, 0.5, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  SgMaterial sg_m46 = SgMaterial(vec3(0.35, 0.22, 0.12), 0.0, 0.8, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  float sg_d34 = 1e10;
  SgMaterial sg_m35 = sg_defaultMaterial;
  float sg_d36 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  if (sg_d36 < sg_d34) { sg_d34 = sg_d36; sg_m35 = sg_m37; }
  float sg_c38 = sdBox(p - vec3(0.0, 0.925971687, 0.0), vec3(3.12641501, 0.574028313, 0.448056668)) - 0.355041265;
  float sg_c39 = sdBox(p - vec3((-1.07350004), 0.903999984, 0.0), vec3(0.634500027, 0.172999993, 0.0)) - 0.355016351;
  float sg_c40 = sdBox(p - vec3(0.648500025, 0.813499987, 0.0), vec3(0.648500025, 0.1065, 0.0)) - 0.3550165;
  float sg_c41 = sdBox(p - vec3(2.09299994, 1.28849995, 0.0), vec3(0.38499999, 0.211500004, 0.0)) - 0.355013847;
  for (int sg_k42 = SG_ZERO; sg_k42 < 4; sg_k42++) {
    float sg_n43 = min(min(min(sg_c38, sg_c39), sg_c40), sg_c41);
    if (!(sg_n43 < sg_d34)) break;
    if (sg_n43 == sg_c38) {
      sg_c38 = 1e20;
      vec3 sg_p44 = (p - vec3((-2.67835833), 0.8, 0.0));
      float sg_d45 = sdCappedCylinder(sg_p44, 0.8, 0.07);
      if (sg_d45 < sg_d34) { sg_d34 = sg_d45; sg_m35 = sg_m46; }
      vec3 sg_p47 = (p - vec3(2.67835833, 0.8, 0.0));
      float sg_d48 = sdCappedCylinder(sg_p47, 0.8, 0.07);
      if (sg_d48 < sg_d34) { sg_d34 = sg_d48; sg_m35 = sg_m46; }
      float sg_d49;
      SgMaterial sg_m61 = sg_def_link_m(p, 0.0, (-33.425), vec3((-2.478), 1.5, 0.0), vec3(0.78, 0.7, 0.6), sg_d49);
      if (sg_d49 < sg_d34) { sg_d34 = sg_d49; sg_m35 = sg_m61; }
      float sg_d62;
      SgMaterial sg_m63 = sg_def_link_m(p, 90.0, (-28.811), vec3((-2.102), 1.272, 0.0), vec3(0.76, 0.69, 0.61), sg_d62);
      if (sg_d62 < sg_d34) { sg_d34 = sg_d62; sg_m35 = sg_m63; }
    } else if (sg_n43 == sg_c39) {
      sg_c39 = 1e20;
      float sg_d64;
      SgMaterial sg_m65 = sg_def_link_m(p, 0.0, (-23.749), vec3((-1.708), 1.077, 0.0), vec3(0.74, 0.68, 0.62), sg_d64);
      if (sg_d64 < sg_d34) { sg_d34 = sg_d64; sg_m35 = sg_m65; }
      float sg_d66;
      SgMaterial sg_m67 = sg_def_link_m(p, 90.0, (-18.263), vec3((-1.297), 0.92, 0.0), vec3(0.72, 0.67, 0.63), sg_d66);
      if (sg_d66 < sg_d34) { sg_d34 = sg_d66; sg_m35 = sg_m67; }
      float sg_d68;
      SgMaterial sg_m69 = sg_def_link_m(p, 0.0, (-12.407), vec3((-0.873), 0.803, 0.0), vec3(0.7, 0.66, 0.64), sg_d68);
      if (sg_d68 < sg_d34) { sg_d34 = sg_d68; sg_m35 = sg_m69; }
      float sg_d70;
      SgMaterial sg_m71 = sg_def_link_m(p, 90.0, (-6.277), vec3((-0.439), 0.731, 0.0), vec3(0.68, 0.65, 0.65), sg_d70);
      if (sg_d70 < sg_d34) { sg_d34 = sg_d70; sg_m35 = sg_m71; }
    } else if (sg_n43 == sg_c40) {
      sg_c40 = 1e20;
      float sg_d72;
      SgMaterial sg_m73 = sg_def_link_m(p, 0.0, 0.0, vec3(0.0, 0.707, 0.0), vec3(0.66, 0.64, 0.66), sg_d72);
      if (sg_d72 < sg_d34) { sg_d34 = sg_d72; sg_m35 = sg_m73; }
      float sg_d74;
      SgMaterial sg_m75 = sg_def_link_m(p, 90.0, 6.277, vec3(0.439, 0.731, 0.0), vec3(0.64, 0.63, 0.67), sg_d74);
      if (sg_d74 < sg_d34) { sg_d34 = sg_d74; sg_m35 = sg_m75; }
      float sg_d76;
      SgMaterial sg_m77 = sg_def_link_m(p, 0.0, 12.407, vec3(0.873, 0.803, 0.0), vec3(0.62, 0.62, 0.68), sg_d76);
      if (sg_d76 < sg_d34) { sg_d34 = sg_d76; sg_m35 = sg_m77; }
      float sg_d78;
      SgMaterial sg_m79 = sg_def_link_m(p, 90.0, 18.263, vec3(1.297, 0.92, 0.0), vec3(0.6, 0.61, 0.69), sg_d78);
      if (sg_d78 < sg_d34) { sg_d34 = sg_d78; sg_m35 = sg_m79; }
    } else {
      sg_c41 = 1e20;
      float sg_d80;
      SgMaterial sg_m81 = sg_def_link_m(p, 0.0, 23.749, vec3(1.708, 1.077, 0.0), vec3(0.58, 0.6, 0.7), sg_d80);
      if (sg_d80 < sg_d34) { sg_d34 = sg_d80; sg_m35 = sg_m81; }
      float sg_d82;
      SgMaterial sg_m83 = sg_def_link_m(p, 90.0, 28.811, vec3(2.102, 1.272, 0.0), vec3(0.56, 0.59, 0.71), sg_d82);
      if (sg_d82 < sg_d34) { sg_d34 = sg_d82; sg_m35 = sg_m83; }
      float sg_d84;
      SgMaterial sg_m85 = sg_def_link_m(p, 0.0, 33.425, vec3(2.478, 1.5, 0.0), vec3(0.54, 0.58, 0.72), sg_d84);
      if (sg_d84 < sg_d34) { sg_d34 = sg_d84; sg_m35 = sg_m85; }
    }
  }
  return sg_m35;
}

float sdObjects(vec3 p) {
  float sg_d86 = 1e10;
  float sg_c87 = sdBox(p - vec3(0.0, 0.925971687, 0.0), vec3(3.12641501, 0.574028313, 0.448056668)) - 0.355041265;
  float sg_c88 = sdBox(p - vec3((-1.07350004), 0.903999984, 0.0), vec3(0.634500027, 0.172999993, 0.0)) - 0.355016351;
  float sg_c89 = sdBox(p - vec3(0.648500025, 0.813499987, 0.0), vec3(0.648500025, 0.1065, 0.0)) - 0.3550165;
  float sg_c90 = sdBox(p - vec3(2.09299994, 1.28849995, 0.0), vec3(0.38499999, 0.211500004, 0.0)) - 0.355013847;
  for (int sg_k91 = SG_ZERO; sg_k91 < 4; sg_k91++) {
    float sg_n92 = min(min(min(sg_c87, sg_c88), sg_c89), sg_c90);
    if (!(sg_n92 < sg_d86)) break;
    if (sg_n92 == sg_c87) {
      sg_c87 = 1e20;
      if (sg_n92 > sg_lazyFloor && sg_n92 > sg_lazy * 3.56509876) sg_d86 = min(sg_d86, sg_n92); else {
        vec3 sg_p93 = (p - vec3((-2.67835833), 0.8, 0.0));
        float sg_d94 = sdCappedCylinder(sg_p93, 0.8, 0.07);
        sg_d86 = min(sg_d86, sg_d94);
        vec3 sg_p95 = (p - vec3(2.67835833, 0.8, 0.0));
        float sg_d96 = sdCappedCylinder(sg_p95, 0.8, 0.07);
        sg_d86 = min(sg_d86, sg_d96);
        float sg_d97 = sg_def_link(p, 0.0, (-33.425), vec3((-2.478), 1.5, 0.0), vec3(0.78, 0.7, 0.6));
        sg_d86 = min(sg_d86, sg_d97);
        float sg_d98 = sg_def_link(p, 90.0, (-28.811), vec3((-2.102), 1.272, 0.0), vec3(0.76, 0.69, 0.61));
        sg_d86 = min(sg_d86, sg_d98);
      }
    } else if (sg_n92 == sg_c88) {
      sg_c88 = 1e20;
      if (sg_n92 > sg_lazyFloor && sg_n92 > sg_lazy * 1.01266193) sg_d86 = min(sg_d86, sg_n92); else {
        float sg_d99 = sg_def_link(p, 0.0, (-23.749), vec3((-1.708), 1.077, 0.0), vec3(0.74, 0.68, 0.62));
        sg_d86 = min(sg_d86, sg_d99);
        float sg_d100 = sg_def_link(p, 90.0, (-18.263), vec3((-1.297), 0.92, 0.0), vec3(0.72, 0.67, 0.63));
        sg_d86 = min(sg_d86, sg_d100);
        float sg_d101 = sg_def_link(p, 0.0, (-12.407), vec3((-0.873), 0.803, 0.0), vec3(0.7, 0.66, 0.64));
        sg_d86 = min(sg_d86, sg_d101);
        float sg_d102 = sg_def_link(p, 90.0, (-6.277), vec3((-0.439), 0.731, 0.0), vec3(0.68, 0.65, 0.65));
        sg_d86 = min(sg_d86, sg_d102);
      }
    } else if (sg_n92 == sg_c89) {
      sg_c89 = 1e20;
      if (sg_n92 > sg_lazyFloor && sg_n92 > sg_lazy * 1.01218677) sg_d86 = min(sg_d86, sg_n92); else {
        float sg_d103 = sg_def_link(p, 0.0, 0.0, vec3(0.0, 0.707, 0.0), vec3(0.66, 0.64, 0.66));
        sg_d86 = min(sg_d86, sg_d103);
        float sg_d104 = sg_def_link(p, 90.0, 6.277, vec3(0.439, 0.731, 0.0), vec3(0.64, 0.63, 0.67));
        sg_d86 = min(sg_d86, sg_d104);
        float sg_d105 = sg_def_link(p, 0.0, 12.407, vec3(0.873, 0.803, 0.0), vec3(0.62, 0.62, 0.68));
        sg_d86 = min(sg_d86, sg_d105);
        float sg_d106 = sg_def_link(p, 90.0, 18.263, vec3(1.297, 0.92, 0.0), vec3(0.6, 0.61, 0.69));
        sg_d86 = min(sg_d86, sg_d106);
      }
    } else {
      sg_c90 = 1e20;
      if (sg_n92 > sg_lazyFloor && sg_n92 > sg_lazy * 0.794268966) sg_d86 = min(sg_d86, sg_n92); else {
        float sg_d107 = sg_def_link(p, 0.0, 23.749, vec3(1.708, 1.077, 0.0), vec3(0.58, 0.6, 0.7));
        sg_d86 = min(sg_d86, sg_d107);
        float sg_d108 = sg_def_link(p, 90.0, 28.811, vec3(2.102, 1.272, 0.0), vec3(0.56, 0.59, 0.71));
        sg_d86 = min(sg_d86, sg_d108);
        float sg_d109 = sg_def_link(p, 0.0, 33.425, vec3(2.478, 1.5, 0.0), vec3(0.54, 0.58, 0.72));
        sg_d86 = min(sg_d86, sg_d109);
      }
    }
  }
  return sg_d86;
}

float sdGroundPlane(vec3 p) {
  float sg_d110 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  return sg_d110;
}

vec4 sceneGround() {
  return vec4(normalize(vec3(0.0, 1.0, 0.0)), 0.0);
}
