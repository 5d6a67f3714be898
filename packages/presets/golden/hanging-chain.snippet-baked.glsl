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

float sg_def_link(vec3 p, float sg_a17, float sg_a18, vec3 sg_a19, vec3 sg_a20) {
  vec3 sg_p21 = (p - sg_a19);
  vec3 sg_p22 = opRotateAxis(sg_p21, vec3(0.0, 0.0, 1.0), sg_a18);
  vec3 sg_p23 = opRotateAxis(sg_p22, vec3(0.0, 0.0, 1.0), 90.0);
  vec3 sg_p24 = opRotateAxis(sg_p23, vec3(0.0, 1.0, 0.0), sg_a17);
  float sg_d25 = sdLink(sg_p24, 0.14, 0.17, 0.045);
  return sg_d25;
}

SgMaterial sg_def_link_m(vec3 p, float sg_a75, float sg_a76, vec3 sg_a77, vec3 sg_a78, out float sg_o85) {
  SgMaterial sg_m84 = SgMaterial(sg_a78, 0.35, 0.3, 0.8, vec3(0.0, 0.0, 0.0) * 0.0);
  vec3 sg_p79 = (p - sg_a77);
  vec3 sg_p80 = opRotateAxis(sg_p79, vec3(0.0, 0.0, 1.0), sg_a76);
  vec3 sg_p81 = opRotateAxis(sg_p80, vec3(0.0, 0.0, 1.0), 90.0);
  vec3 sg_p82 = opRotateAxis(sg_p81, vec3(0.0, 1.0, 0.0), sg_a75);
  float sg_d83 = sdLink(sg_p82, 0.14, 0.17, 0.045);
  sg_o85 = sg_d83;
  return sg_m84;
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
        float sg_c12 = length(p - vec3((-2.47799993), 1.5, 0.0)) - 0.355013549;
        float sg_c13 = length(p - vec3((-2.102), 1.27199996, 0.0)) - 0.355013549;
        for (int sg_k14 = SG_ZERO; sg_k14 < 2; sg_k14++) {
          float sg_n15 = min(sg_c12, sg_c13);
          if (!(sg_n15 < sg_d0)) break;
          if (sg_n15 == sg_c12) {
            sg_c12 = 1e20;
            if (sg_n15 > sg_lazyFloor && sg_n15 > sg_lazy * 0.355013549) sg_d0 = min(sg_d0, sg_n15); else {
              float sg_d16 = sg_def_link(p, 0.0, (-33.425), vec3((-2.478), 1.5, 0.0), vec3(0.78, 0.7, 0.6));
              sg_d0 = min(sg_d0, sg_d16);
            }
          } else {
            sg_c13 = 1e20;
            if (sg_n15 > sg_lazyFloor && sg_n15 > sg_lazy * 0.355013549) sg_d0 = min(sg_d0, sg_n15); else {
              float sg_d26 = sg_def_link(p, 90.0, (-28.811), vec3((-2.102), 1.272, 0.0), vec3(0.76, 0.69, 0.61));
              sg_d0 = min(sg_d0, sg_d26);
            }
          }
        }
      }
    } else if (sg_n7 == sg_c3) {
      sg_c3 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * 1.01266193) sg_d0 = min(sg_d0, sg_n7); else {
        float sg_c27 = length(p - vec3((-1.70799994), 1.07700002, 0.0)) - 0.355013549;
        float sg_c28 = length(p - vec3((-1.29700005), 0.920000017, 0.0)) - 0.355013549;
        float sg_c29 = length(p - vec3((-0.873000026), 0.802999973, 0.0)) - 0.355013549;
        float sg_c30 = length(p - vec3((-0.43900001), 0.731000006, 0.0)) - 0.355013549;
        for (int sg_k31 = SG_ZERO; sg_k31 < 4; sg_k31++) {
          float sg_n32 = min(min(min(sg_c27, sg_c28), sg_c29), sg_c30);
          if (!(sg_n32 < sg_d0)) break;
          if (sg_n32 == sg_c27) {
            sg_c27 = 1e20;
            if (sg_n32 > sg_lazyFloor && sg_n32 > sg_lazy * 0.355013549) sg_d0 = min(sg_d0, sg_n32); else {
              float sg_d33 = sg_def_link(p, 0.0, (-23.749), vec3((-1.708), 1.077, 0.0), vec3(0.74, 0.68, 0.62));
              sg_d0 = min(sg_d0, sg_d33);
            }
          } else if (sg_n32 == sg_c28) {
            sg_c28 = 1e20;
            if (sg_n32 > sg_lazyFloor && sg_n32 > sg_lazy * 0.355013549) sg_d0 = min(sg_d0, sg_n32); else {
              float sg_d34 = sg_def_link(p, 90.0, (-18.263), vec3((-1.297), 0.92, 0.0), vec3(0.72, 0.67, 0.63));
              sg_d0 = min(sg_d0, sg_d34);
            }
          } else if (sg_n32 == sg_c29) {
            sg_c29 = 1e20;
            if (sg_n32 > sg_lazyFloor && sg_n32 > sg_lazy * 0.355013549) sg_d0 = min(sg_d0, sg_n32); else {
              float sg_d35 = sg_def_link(p, 0.0, (-12.407), vec3((-0.873), 0.803, 0.0), vec3(0.7, 0.66, 0.64));
              sg_d0 = min(sg_d0, sg_d35);
            }
          } else {
            sg_c30 = 1e20;
            if (sg_n32 > sg_lazyFloor && sg_n32 > sg_lazy * 0.355013549) sg_d0 = min(sg_d0, sg_n32); else {
              float sg_d36 = sg_def_link(p, 90.0, (-6.277), vec3((-0.439), 0.731, 0.0), vec3(0.68, 0.65, 0.65));
              sg_d0 = min(sg_d0, sg_d36);
            }
          }
        }
      }
    } else if (sg_n7 == sg_c4) {
      sg_c4 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * 1.01218677) sg_d0 = min(sg_d0, sg_n7); else {
        float sg_c37 = length(p - vec3(0.0, 0.707000017, 0.0)) - 0.355013549;
        float sg_c38 = length(p - vec3(0.43900001, 0.731000006, 0.0)) - 0.355013549;
        float sg_c39 = length(p - vec3(0.873000026, 0.802999973, 0.0)) - 0.355013549;
        float sg_c40 = length(p - vec3(1.29700005, 0.920000017, 0.0)) - 0.355013549;
        for (int sg_k41 = SG_ZERO; sg_k41 < 4; sg_k41++) {
          float sg_n42 = min(min(min(sg_c37, sg_c38), sg_c39), sg_c40);
          if (!(sg_n42 < sg_d0)) break;
          if (sg_n42 == sg_c37) {
            sg_c37 = 1e20;
            if (sg_n42 > sg_lazyFloor && sg_n42 > sg_lazy * 0.355013549) sg_d0 = min(sg_d0, sg_n42); else {
              float sg_d43 = sg_def_link(p, 0.0, 0.0, vec3(0.0, 0.707, 0.0), vec3(0.66, 0.64, 0.66));
              sg_d0 = min(sg_d0, sg_d43);
            }
          } else if (sg_n42 == sg_c38) {
            sg_c38 = 1e20;
            if (sg_n42 > sg_lazyFloor && sg_n42 > sg_lazy * 0.355013549) sg_d0 = min(sg_d0, sg_n42); else {
              float sg_d44 = sg_def_link(p, 90.0, 6.277, vec3(0.439, 0.731, 0.0), vec3(0.64, 0.63, 0.67));
              sg_d0 = min(sg_d0, sg_d44);
            }
          } else if (sg_n42 == sg_c39) {
            sg_c39 = 1e20;
            if (sg_n42 > sg_lazyFloor && sg_n42 > sg_lazy * 0.355013549) sg_d0 = min(sg_d0, sg_n42); else {
              float sg_d45 = sg_def_link(p, 0.0, 12.407, vec3(0.873, 0.803, 0.0), vec3(0.62, 0.62, 0.68));
              sg_d0 = min(sg_d0, sg_d45);
            }
          } else {
            sg_c40 = 1e20;
            if (sg_n42 > sg_lazyFloor && sg_n42 > sg_lazy * 0.355013549) sg_d0 = min(sg_d0, sg_n42); else {
              float sg_d46 = sg_def_link(p, 90.0, 18.263, vec3(1.297, 0.92, 0.0), vec3(0.6, 0.61, 0.69));
              sg_d0 = min(sg_d0, sg_d46);
            }
          }
        }
      }
    } else {
      sg_c5 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * 0.794268966) sg_d0 = min(sg_d0, sg_n7); else {
        float sg_c47 = length(p - vec3(1.70799994, 1.07700002, 0.0)) - 0.355013549;
        float sg_c48 = length(p - vec3(2.102, 1.27199996, 0.0)) - 0.355013549;
        float sg_c49 = length(p - vec3(2.47799993, 1.5, 0.0)) - 0.355013549;
        for (int sg_k50 = SG_ZERO; sg_k50 < 3; sg_k50++) {
          float sg_n51 = min(min(sg_c47, sg_c48), sg_c49);
          if (!(sg_n51 < sg_d0)) break;
          if (sg_n51 == sg_c47) {
            sg_c47 = 1e20;
            if (sg_n51 > sg_lazyFloor && sg_n51 > sg_lazy * 0.355013549) sg_d0 = min(sg_d0, sg_n51); else {
              float sg_d52 = sg_def_link(p, 0.0, 23.749, vec3(1.708, 1.077, 0.0), vec3(0.58, 0.6, 0.7));
              sg_d0 = min(sg_d0, sg_d52);
            }
          } else if (sg_n51 == sg_c48) {
            sg_c48 = 1e20;
            if (sg_n51 > sg_lazyFloor && sg_n51 > sg_lazy * 0.355013549) sg_d0 = min(sg_d0, sg_n51); else {
              float sg_d53 = sg_def_link(p, 90.0, 28.811, vec3(2.102, 1.272, 0.0), vec3(0.56, 0.59, 0.71));
              sg_d0 = min(sg_d0, sg_d53);
            }
          } else {
            sg_c49 = 1e20;
            if (sg_n51 > sg_lazyFloor && sg_n51 > sg_lazy * 0.355013549) sg_d0 = min(sg_d0, sg_n51); else {
              float sg_d54 = sg_def_link(p, 0.0, 33.425, vec3(2.478, 1.5, 0.0), vec3(0.54, 0.58, 0.72));
              sg_d0 = min(sg_d0, sg_d54);
            }
          }
        }
      }
    }
  }
  return sg_d0;
}

SgMaterial sceneMaterial(vec3 p) {
  SgMaterial sg_m58 = SgMaterial(vec3(0.55, 0.55, 0.58), 0.0, 0.5, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  SgMaterial sg_m67 = SgMaterial(vec3(0.35, 0.22, 0.12), 0.0, 0.8, 0.0, vec3(0.0, 0.0, 0.0) * 0.0);
  float sg_d55 = 1e10;
  SgMaterial sg_m56 = sg_defaultMaterial;
  float sg_d57 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  if (sg_d57 < sg_d55) { sg_d55 = sg_d57; sg_m56 = sg_m58; }
  float sg_c59 = sdBox(p - vec3(0.0, 0.925971687, 0.0), vec3(3.12641501, 0.574028313, 0.448056668)) - 0.355041265;
  float sg_c60 = sdBox(p - vec3((-1.07350004), 0.903999984, 0.0), vec3(0.634500027, 0.172999993, 0.0)) - 0.355016351;
  float sg_c61 = sdBox(p - vec3(0.648500025, 0.813499987, 0.0), vec3(0.648500025, 0.1065, 0.0)) - 0.3550165;
  float sg_c62 = sdBox(p - vec3(2.09299994, 1.28849995, 0.0), vec3(0.38499999, 0.211500004, 0.0)) - 0.355013847;
  for (int sg_k63 = SG_ZERO; sg_k63 < 4; sg_k63++) {
    float sg_n64 = min(min(min(sg_c59, sg_c60), sg_c61), sg_c62);
    if (!(sg_n64 < sg_d55)) break;
    if (sg_n64 == sg_c59) {
      sg_c59 = 1e20;
      vec3 sg_p65 = (p - vec3((-2.67835833), 0.8, 0.0));
      float sg_d66 = sdCappedCylinder(sg_p65, 0.8, 0.07);
      if (sg_d66 < sg_d55) { sg_d55 = sg_d66; sg_m56 = sg_m67; }
      vec3 sg_p68 = (p - vec3(2.67835833, 0.8, 0.0));
      float sg_d69 = sdCappedCylinder(sg_p68, 0.8, 0.07);
      if (sg_d69 < sg_d55) { sg_d55 = sg_d69; sg_m56 = sg_m67; }
      float sg_c70 = length(p - vec3((-2.47799993), 1.5, 0.0)) - 0.355013549;
      float sg_c71 = length(p - vec3((-2.102), 1.27199996, 0.0)) - 0.355013549;
      for (int sg_k72 = SG_ZERO; sg_k72 < 2; sg_k72++) {
        float sg_n73 = min(sg_c70, sg_c71);
        if (!(sg_n73 < sg_d55)) break;
        if (sg_n73 == sg_c70) {
          sg_c70 = 1e20;
          float sg_d74;
          SgMaterial sg_m86 = sg_def_link_m(p, 0.0, (-33.425), vec3((-2.478), 1.5, 0.0), vec3(0.78, 0.7, 0.6), sg_d74);
          if (sg_d74 < sg_d55) { sg_d55 = sg_d74; sg_m56 = sg_m86; }
        } else {
          sg_c71 = 1e20;
          float sg_d87;
          SgMaterial sg_m88 = sg_def_link_m(p, 90.0, (-28.811), vec3((-2.102), 1.272, 0.0), vec3(0.76, 0.69, 0.61), sg_d87);
          if (sg_d87 < sg_d55) { sg_d55 = sg_d87; sg_m56 = sg_m88; }
        }
      }
    } else if (sg_n64 == sg_c60) {
      sg_c60 = 1e20;
      float sg_c89 = length(p - vec3((-1.70799994), 1.07700002, 0.0)) - 0.355013549;
      float sg_c90 = length(p - vec3((-1.29700005), 0.920000017, 0.0)) - 0.355013549;
      float sg_c91 = length(p - vec3((-0.873000026), 0.802999973, 0.0)) - 0.355013549;
      float sg_c92 = length(p - vec3((-0.43900001), 0.731000006, 0.0)) - 0.355013549;
      for (int sg_k93 = SG_ZERO; sg_k93 < 4; sg_k93++) {
        float sg_n94 = min(min(min(sg_c89, sg_c90), sg_c91), sg_c92);
        if (!(sg_n94 < sg_d55)) break;
        if (sg_n94 == sg_c89) {
          sg_c89 = 1e20;
          float sg_d95;
          SgMaterial sg_m96 = sg_def_link_m(p, 0.0, (-23.749), vec3((-1.708), 1.077, 0.0), vec3(0.74, 0.68, 0.62), sg_d95);
          if (sg_d95 < sg_d55) { sg_d55 = sg_d95; sg_m56 = sg_m96; }
        } else if (sg_n94 == sg_c90) {
          sg_c90 = 1e20;
          float sg_d97;
          SgMaterial sg_m98 = sg_def_link_m(p, 90.0, (-18.263), vec3((-1.297), 0.92, 0.0), vec3(0.72, 0.67, 0.63), sg_d97);
          if (sg_d97 < sg_d55) { sg_d55 = sg_d97; sg_m56 = sg_m98; }
        } else if (sg_n94 == sg_c91) {
          sg_c91 = 1e20;
          float sg_d99;
          SgMaterial sg_m100 = sg_def_link_m(p, 0.0, (-12.407), vec3((-0.873), 0.803, 0.0), vec3(0.7, 0.66, 0.64), sg_d99);
          if (sg_d99 < sg_d55) { sg_d55 = sg_d99; sg_m56 = sg_m100; }
        } else {
          sg_c92 = 1e20;
          float sg_d101;
          SgMaterial sg_m102 = sg_def_link_m(p, 90.0, (-6.277), vec3((-0.439), 0.731, 0.0), vec3(0.68, 0.65, 0.65), sg_d101);
          if (sg_d101 < sg_d55) { sg_d55 = sg_d101; sg_m56 = sg_m102; }
        }
      }
    } else if (sg_n64 == sg_c61) {
      sg_c61 = 1e20;
      float sg_c103 = length(p - vec3(0.0, 0.707000017, 0.0)) - 0.355013549;
      float sg_c104 = length(p - vec3(0.43900001, 0.731000006, 0.0)) - 0.355013549;
      float sg_c105 = length(p - vec3(0.873000026, 0.802999973, 0.0)) - 0.355013549;
      float sg_c106 = length(p - vec3(1.29700005, 0.920000017, 0.0)) - 0.355013549;
      for (int sg_k107 = SG_ZERO; sg_k107 < 4; sg_k107++) {
        float sg_n108 = min(min(min(sg_c103, sg_c104), sg_c105), sg_c106);
        if (!(sg_n108 < sg_d55)) break;
        if (sg_n108 == sg_c103) {
          sg_c103 = 1e20;
          float sg_d109;
          SgMaterial sg_m110 = sg_def_link_m(p, 0.0, 0.0, vec3(0.0, 0.707, 0.0), vec3(0.66, 0.64, 0.66), sg_d109);
          if (sg_d109 < sg_d55) { sg_d55 = sg_d109; sg_m56 = sg_m110; }
        } else if (sg_n108 == sg_c104) {
          sg_c104 = 1e20;
          float sg_d111;
          SgMaterial sg_m112 = sg_def_link_m(p, 90.0, 6.277, vec3(0.439, 0.731, 0.0), vec3(0.64, 0.63, 0.67), sg_d111);
          if (sg_d111 < sg_d55) { sg_d55 = sg_d111; sg_m56 = sg_m112; }
        } else if (sg_n108 == sg_c105) {
          sg_c105 = 1e20;
          float sg_d113;
          SgMaterial sg_m114 = sg_def_link_m(p, 0.0, 12.407, vec3(0.873, 0.803, 0.0), vec3(0.62, 0.62, 0.68), sg_d113);
          if (sg_d113 < sg_d55) { sg_d55 = sg_d113; sg_m56 = sg_m114; }
        } else {
          sg_c106 = 1e20;
          float sg_d115;
          SgMaterial sg_m116 = sg_def_link_m(p, 90.0, 18.263, vec3(1.297, 0.92, 0.0), vec3(0.6, 0.61, 0.69), sg_d115);
          if (sg_d115 < sg_d55) { sg_d55 = sg_d115; sg_m56 = sg_m116; }
        }
      }
    } else {
      sg_c62 = 1e20;
      float sg_c117 = length(p - vec3(1.70799994, 1.07700002, 0.0)) - 0.355013549;
      float sg_c118 = length(p - vec3(2.102, 1.27199996, 0.0)) - 0.355013549;
      float sg_c119 = length(p - vec3(2.47799993, 1.5, 0.0)) - 0.355013549;
      for (int sg_k120 = SG_ZERO; sg_k120 < 3; sg_k120++) {
        float sg_n121 = min(min(sg_c117, sg_c118), sg_c119);
        if (!(sg_n121 < sg_d55)) break;
        if (sg_n121 == sg_c117) {
          sg_c117 = 1e20;
          float sg_d122;
          SgMaterial sg_m123 = sg_def_link_m(p, 0.0, 23.749, vec3(1.708, 1.077, 0.0), vec3(0.58, 0.6, 0.7), sg_d122);
          if (sg_d122 < sg_d55) { sg_d55 = sg_d122; sg_m56 = sg_m123; }
        } else if (sg_n121 == sg_c118) {
          sg_c118 = 1e20;
          float sg_d124;
          SgMaterial sg_m125 = sg_def_link_m(p, 90.0, 28.811, vec3(2.102, 1.272, 0.0), vec3(0.56, 0.59, 0.71), sg_d124);
          if (sg_d124 < sg_d55) { sg_d55 = sg_d124; sg_m56 = sg_m125; }
        } else {
          sg_c119 = 1e20;
          float sg_d126;
          SgMaterial sg_m127 = sg_def_link_m(p, 0.0, 33.425, vec3(2.478, 1.5, 0.0), vec3(0.54, 0.58, 0.72), sg_d126);
          if (sg_d126 < sg_d55) { sg_d55 = sg_d126; sg_m56 = sg_m127; }
        }
      }
    }
  }
  return sg_m56;
}

float sdObjects(vec3 p) {
  float sg_d128 = 1e10;
  float sg_c129 = sdBox(p - vec3(0.0, 0.925971687, 0.0), vec3(3.12641501, 0.574028313, 0.448056668)) - 0.355041265;
  float sg_c130 = sdBox(p - vec3((-1.07350004), 0.903999984, 0.0), vec3(0.634500027, 0.172999993, 0.0)) - 0.355016351;
  float sg_c131 = sdBox(p - vec3(0.648500025, 0.813499987, 0.0), vec3(0.648500025, 0.1065, 0.0)) - 0.3550165;
  float sg_c132 = sdBox(p - vec3(2.09299994, 1.28849995, 0.0), vec3(0.38499999, 0.211500004, 0.0)) - 0.355013847;
  for (int sg_k133 = SG_ZERO; sg_k133 < 4; sg_k133++) {
    float sg_n134 = min(min(min(sg_c129, sg_c130), sg_c131), sg_c132);
    if (!(sg_n134 < sg_d128)) break;
    if (sg_n134 == sg_c129) {
      sg_c129 = 1e20;
      if (sg_n134 > sg_lazyFloor && sg_n134 > sg_lazy * 3.56509876) sg_d128 = min(sg_d128, sg_n134); else {
        vec3 sg_p135 = (p - vec3((-2.67835833), 0.8, 0.0));
        float sg_d136 = sdCappedCylinder(sg_p135, 0.8, 0.07);
        sg_d128 = min(sg_d128, sg_d136);
        vec3 sg_p137 = (p - vec3(2.67835833, 0.8, 0.0));
        float sg_d138 = sdCappedCylinder(sg_p137, 0.8, 0.07);
        sg_d128 = min(sg_d128, sg_d138);
        float sg_c139 = length(p - vec3((-2.47799993), 1.5, 0.0)) - 0.355013549;
        float sg_c140 = length(p - vec3((-2.102), 1.27199996, 0.0)) - 0.355013549;
        for (int sg_k141 = SG_ZERO; sg_k141 < 2; sg_k141++) {
          float sg_n142 = min(sg_c139, sg_c140);
          if (!(sg_n142 < sg_d128)) break;
          if (sg_n142 == sg_c139) {
            sg_c139 = 1e20;
            if (sg_n142 > sg_lazyFloor && sg_n142 > sg_lazy * 0.355013549) sg_d128 = min(sg_d128, sg_n142); else {
              float sg_d143 = sg_def_link(p, 0.0, (-33.425), vec3((-2.478), 1.5, 0.0), vec3(0.78, 0.7, 0.6));
              sg_d128 = min(sg_d128, sg_d143);
            }
          } else {
            sg_c140 = 1e20;
            if (sg_n142 > sg_lazyFloor && sg_n142 > sg_lazy * 0.355013549) sg_d128 = min(sg_d128, sg_n142); else {
              float sg_d144 = sg_def_link(p, 90.0, (-28.811), vec3((-2.102), 1.272, 0.0), vec3(0.76, 0.69, 0.61));
              sg_d128 = min(sg_d128, sg_d144);
            }
          }
        }
      }
    } else if (sg_n134 == sg_c130) {
      sg_c130 = 1e20;
      if (sg_n134 > sg_lazyFloor && sg_n134 > sg_lazy * 1.01266193) sg_d128 = min(sg_d128, sg_n134); else {
        float sg_c145 = length(p - vec3((-1.70799994), 1.07700002, 0.0)) - 0.355013549;
        float sg_c146 = length(p - vec3((-1.29700005), 0.920000017, 0.0)) - 0.355013549;
        float sg_c147 = length(p - vec3((-0.873000026), 0.802999973, 0.0)) - 0.355013549;
        float sg_c148 = length(p - vec3((-0.43900001), 0.731000006, 0.0)) - 0.355013549;
        for (int sg_k149 = SG_ZERO; sg_k149 < 4; sg_k149++) {
          float sg_n150 = min(min(min(sg_c145, sg_c146), sg_c147), sg_c148);
          if (!(sg_n150 < sg_d128)) break;
          if (sg_n150 == sg_c145) {
            sg_c145 = 1e20;
            if (sg_n150 > sg_lazyFloor && sg_n150 > sg_lazy * 0.355013549) sg_d128 = min(sg_d128, sg_n150); else {
              float sg_d151 = sg_def_link(p, 0.0, (-23.749), vec3((-1.708), 1.077, 0.0), vec3(0.74, 0.68, 0.62));
              sg_d128 = min(sg_d128, sg_d151);
            }
          } else if (sg_n150 == sg_c146) {
            sg_c146 = 1e20;
            if (sg_n150 > sg_lazyFloor && sg_n150 > sg_lazy * 0.355013549) sg_d128 = min(sg_d128, sg_n150); else {
              float sg_d152 = sg_def_link(p, 90.0, (-18.263), vec3((-1.297), 0.92, 0.0), vec3(0.72, 0.67, 0.63));
              sg_d128 = min(sg_d128, sg_d152);
            }
          } else if (sg_n150 == sg_c147) {
            sg_c147 = 1e20;
            if (sg_n150 > sg_lazyFloor && sg_n150 > sg_lazy * 0.355013549) sg_d128 = min(sg_d128, sg_n150); else {
              float sg_d153 = sg_def_link(p, 0.0, (-12.407), vec3((-0.873), 0.803, 0.0), vec3(0.7, 0.66, 0.64));
              sg_d128 = min(sg_d128, sg_d153);
            }
          } else {
            sg_c148 = 1e20;
            if (sg_n150 > sg_lazyFloor && sg_n150 > sg_lazy * 0.355013549) sg_d128 = min(sg_d128, sg_n150); else {
              float sg_d154 = sg_def_link(p, 90.0, (-6.277), vec3((-0.439), 0.731, 0.0), vec3(0.68, 0.65, 0.65));
              sg_d128 = min(sg_d128, sg_d154);
            }
          }
        }
      }
    } else if (sg_n134 == sg_c131) {
      sg_c131 = 1e20;
      if (sg_n134 > sg_lazyFloor && sg_n134 > sg_lazy * 1.01218677) sg_d128 = min(sg_d128, sg_n134); else {
        float sg_c155 = length(p - vec3(0.0, 0.707000017, 0.0)) - 0.355013549;
        float sg_c156 = length(p - vec3(0.43900001, 0.731000006, 0.0)) - 0.355013549;
        float sg_c157 = length(p - vec3(0.873000026, 0.802999973, 0.0)) - 0.355013549;
        float sg_c158 = length(p - vec3(1.29700005, 0.920000017, 0.0)) - 0.355013549;
        for (int sg_k159 = SG_ZERO; sg_k159 < 4; sg_k159++) {
          float sg_n160 = min(min(min(sg_c155, sg_c156), sg_c157), sg_c158);
          if (!(sg_n160 < sg_d128)) break;
          if (sg_n160 == sg_c155) {
            sg_c155 = 1e20;
            if (sg_n160 > sg_lazyFloor && sg_n160 > sg_lazy * 0.355013549) sg_d128 = min(sg_d128, sg_n160); else {
              float sg_d161 = sg_def_link(p, 0.0, 0.0, vec3(0.0, 0.707, 0.0), vec3(0.66, 0.64, 0.66));
              sg_d128 = min(sg_d128, sg_d161);
            }
          } else if (sg_n160 == sg_c156) {
            sg_c156 = 1e20;
            if (sg_n160 > sg_lazyFloor && sg_n160 > sg_lazy * 0.355013549) sg_d128 = min(sg_d128, sg_n160); else {
              float sg_d162 = sg_def_link(p, 90.0, 6.277, vec3(0.439, 0.731, 0.0), vec3(0.64, 0.63, 0.67));
              sg_d128 = min(sg_d128, sg_d162);
            }
          } else if (sg_n160 == sg_c157) {
            sg_c157 = 1e20;
            if (sg_n160 > sg_lazyFloor && sg_n160 > sg_lazy * 0.355013549) sg_d128 = min(sg_d128, sg_n160); else {
              float sg_d163 = sg_def_link(p, 0.0, 12.407, vec3(0.873, 0.803, 0.0), vec3(0.62, 0.62, 0.68));
              sg_d128 = min(sg_d128, sg_d163);
            }
          } else {
            sg_c158 = 1e20;
            if (sg_n160 > sg_lazyFloor && sg_n160 > sg_lazy * 0.355013549) sg_d128 = min(sg_d128, sg_n160); else {
              float sg_d164 = sg_def_link(p, 90.0, 18.263, vec3(1.297, 0.92, 0.0), vec3(0.6, 0.61, 0.69));
              sg_d128 = min(sg_d128, sg_d164);
            }
          }
        }
      }
    } else {
      sg_c132 = 1e20;
      if (sg_n134 > sg_lazyFloor && sg_n134 > sg_lazy * 0.794268966) sg_d128 = min(sg_d128, sg_n134); else {
        float sg_c165 = length(p - vec3(1.70799994, 1.07700002, 0.0)) - 0.355013549;
        float sg_c166 = length(p - vec3(2.102, 1.27199996, 0.0)) - 0.355013549;
        float sg_c167 = length(p - vec3(2.47799993, 1.5, 0.0)) - 0.355013549;
        for (int sg_k168 = SG_ZERO; sg_k168 < 3; sg_k168++) {
          float sg_n169 = min(min(sg_c165, sg_c166), sg_c167);
          if (!(sg_n169 < sg_d128)) break;
          if (sg_n169 == sg_c165) {
            sg_c165 = 1e20;
            if (sg_n169 > sg_lazyFloor && sg_n169 > sg_lazy * 0.355013549) sg_d128 = min(sg_d128, sg_n169); else {
              float sg_d170 = sg_def_link(p, 0.0, 23.749, vec3(1.708, 1.077, 0.0), vec3(0.58, 0.6, 0.7));
              sg_d128 = min(sg_d128, sg_d170);
            }
          } else if (sg_n169 == sg_c166) {
            sg_c166 = 1e20;
            if (sg_n169 > sg_lazyFloor && sg_n169 > sg_lazy * 0.355013549) sg_d128 = min(sg_d128, sg_n169); else {
              float sg_d171 = sg_def_link(p, 90.0, 28.811, vec3(2.102, 1.272, 0.0), vec3(0.56, 0.59, 0.71));
              sg_d128 = min(sg_d128, sg_d171);
            }
          } else {
            sg_c167 = 1e20;
            if (sg_n169 > sg_lazyFloor && sg_n169 > sg_lazy * 0.355013549) sg_d128 = min(sg_d128, sg_n169); else {
              float sg_d172 = sg_def_link(p, 0.0, 33.425, vec3(2.478, 1.5, 0.0), vec3(0.54, 0.58, 0.72));
              sg_d128 = min(sg_d128, sg_d172);
            }
          }
        }
      }
    }
  }
  return sg_d128;
}

float sdGroundPlane(vec3 p) {
  float sg_d173 = sdPlane(p, vec3(0.0, 1.0, 0.0), -(0.0));
  return sg_d173;
}

vec4 sceneGround() {
  return vec4(normalize(vec3(0.0, 1.0, 0.0)), 0.0);
}
