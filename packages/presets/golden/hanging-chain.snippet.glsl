// sdfgraph snippet: set sg_P / sg_B from packUniforms(); sdScene(p) is the distance, sceneMaterial(p) its SgMaterial.
uniform vec4 sg_P[52];
uniform vec4 sg_B[21];
uniform float sg_time;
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
  vec3 sg_p22 = opRotateAxis(sg_p21, sg_P[16].xyz, sg_a18);
  vec3 sg_p23 = opRotateAxis(sg_p22, sg_P[17].xyz, sg_P[15].y);
  vec3 sg_p24 = opRotateAxis(sg_p23, sg_P[18].xyz, sg_a17);
  float sg_d25 = sdLink(sg_p24, sg_P[15].z, sg_P[15].w, sg_P[19].x);
  return sg_d25;
}

SgMaterial sg_def_link_m(vec3 p, float sg_a76, float sg_a77, vec3 sg_a78, vec3 sg_a79, out float sg_o86) {
  SgMaterial sg_m85 = SgMaterial(sg_a79, sg_P[13].y, sg_P[13].z, sg_P[13].w, sg_P[14].xyz * sg_P[15].x);
  vec3 sg_p80 = (p - sg_a78);
  vec3 sg_p81 = opRotateAxis(sg_p80, sg_P[16].xyz, sg_a77);
  vec3 sg_p82 = opRotateAxis(sg_p81, sg_P[17].xyz, sg_P[15].y);
  vec3 sg_p83 = opRotateAxis(sg_p82, sg_P[18].xyz, sg_a76);
  float sg_d84 = sdLink(sg_p83, sg_P[15].z, sg_P[15].w, sg_P[19].x);
  sg_o86 = sg_d84;
  return sg_m85;
}

float sdScene(vec3 p) {
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  sg_d0 = min(sg_d0, sg_d1);
  float sg_c2 = sdBox(p - sg_B[13].xyz, sg_B[14].xyz) - sg_B[13].w;
  float sg_c3 = sdBox(p - sg_B[15].xyz, sg_B[16].xyz) - sg_B[15].w;
  float sg_c4 = sdBox(p - sg_B[17].xyz, sg_B[18].xyz) - sg_B[17].w;
  float sg_c5 = sdBox(p - sg_B[19].xyz, sg_B[20].xyz) - sg_B[19].w;
  for (int sg_k6 = SG_ZERO; sg_k6 < 4; sg_k6++) {
    float sg_n7 = min(min(min(sg_c2, sg_c3), sg_c4), sg_c5);
    if (!(sg_n7 < sg_d0)) break;
    if (sg_n7 == sg_c2) {
      sg_c2 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * sg_B[14].w) sg_d0 = min(sg_d0, sg_n7); else {
        vec3 sg_p8 = (p - sg_P[5].xyz);
        float sg_d9 = sdCappedCylinder(sg_p8, sg_P[8].y, sg_P[8].z);
        sg_d0 = min(sg_d0, sg_d9);
        vec3 sg_p10 = (p - sg_P[9].xyz);
        float sg_d11 = sdCappedCylinder(sg_p10, sg_P[11].w, sg_P[13].x);
        sg_d0 = min(sg_d0, sg_d11);
        float sg_c12 = length(p - sg_B[0].xyz) - sg_B[0].w;
        float sg_c13 = length(p - sg_B[1].xyz) - sg_B[1].w;
        for (int sg_k14 = SG_ZERO; sg_k14 < 2; sg_k14++) {
          float sg_n15 = min(sg_c12, sg_c13);
          if (!(sg_n15 < sg_d0)) break;
          if (sg_n15 == sg_c12) {
            sg_c12 = 1e20;
            if (sg_n15 > sg_lazyFloor && sg_n15 > sg_lazy * sg_B[0].w) sg_d0 = min(sg_d0, sg_n15); else {
              float sg_d16 = sg_def_link(p, sg_P[19].y, sg_P[19].z, sg_P[20].xyz, sg_P[21].xyz);
              sg_d0 = min(sg_d0, sg_d16);
            }
          } else {
            sg_c13 = 1e20;
            if (sg_n15 > sg_lazyFloor && sg_n15 > sg_lazy * sg_B[1].w) sg_d0 = min(sg_d0, sg_n15); else {
              float sg_d26 = sg_def_link(p, sg_P[19].w, sg_P[22].x, sg_P[23].xyz, sg_P[24].xyz);
              sg_d0 = min(sg_d0, sg_d26);
            }
          }
        }
      }
    } else if (sg_n7 == sg_c3) {
      sg_c3 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * sg_B[16].w) sg_d0 = min(sg_d0, sg_n7); else {
        float sg_c27 = length(p - sg_B[2].xyz) - sg_B[2].w;
        float sg_c28 = length(p - sg_B[3].xyz) - sg_B[3].w;
        float sg_c29 = length(p - sg_B[4].xyz) - sg_B[4].w;
        float sg_c30 = length(p - sg_B[5].xyz) - sg_B[5].w;
        for (int sg_k31 = SG_ZERO; sg_k31 < 4; sg_k31++) {
          float sg_n32 = min(min(min(sg_c27, sg_c28), sg_c29), sg_c30);
          if (!(sg_n32 < sg_d0)) break;
          if (sg_n32 == sg_c27) {
            sg_c27 = 1e20;
            if (sg_n32 > sg_lazyFloor && sg_n32 > sg_lazy * sg_B[2].w) sg_d0 = min(sg_d0, sg_n32); else {
              float sg_d33 = sg_def_link(p, sg_P[22].y, sg_P[22].z, sg_P[25].xyz, sg_P[26].xyz);
              sg_d0 = min(sg_d0, sg_d33);
            }
          } else if (sg_n32 == sg_c28) {
            sg_c28 = 1e20;
            if (sg_n32 > sg_lazyFloor && sg_n32 > sg_lazy * sg_B[3].w) sg_d0 = min(sg_d0, sg_n32); else {
              float sg_d34 = sg_def_link(p, sg_P[22].w, sg_P[27].x, sg_P[28].xyz, sg_P[29].xyz);
              sg_d0 = min(sg_d0, sg_d34);
            }
          } else if (sg_n32 == sg_c29) {
            sg_c29 = 1e20;
            if (sg_n32 > sg_lazyFloor && sg_n32 > sg_lazy * sg_B[4].w) sg_d0 = min(sg_d0, sg_n32); else {
              float sg_d35 = sg_def_link(p, sg_P[27].y, sg_P[27].z, sg_P[30].xyz, sg_P[31].xyz);
              sg_d0 = min(sg_d0, sg_d35);
            }
          } else {
            sg_c30 = 1e20;
            if (sg_n32 > sg_lazyFloor && sg_n32 > sg_lazy * sg_B[5].w) sg_d0 = min(sg_d0, sg_n32); else {
              float sg_d36 = sg_def_link(p, sg_P[27].w, sg_P[32].x, sg_P[33].xyz, sg_P[34].xyz);
              sg_d0 = min(sg_d0, sg_d36);
            }
          }
        }
      }
    } else if (sg_n7 == sg_c4) {
      sg_c4 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * sg_B[18].w) sg_d0 = min(sg_d0, sg_n7); else {
        float sg_c37 = length(p - sg_B[6].xyz) - sg_B[6].w;
        float sg_c38 = length(p - sg_B[7].xyz) - sg_B[7].w;
        float sg_c39 = length(p - sg_B[8].xyz) - sg_B[8].w;
        float sg_c40 = length(p - sg_B[9].xyz) - sg_B[9].w;
        for (int sg_k41 = SG_ZERO; sg_k41 < 4; sg_k41++) {
          float sg_n42 = min(min(min(sg_c37, sg_c38), sg_c39), sg_c40);
          if (!(sg_n42 < sg_d0)) break;
          if (sg_n42 == sg_c37) {
            sg_c37 = 1e20;
            if (sg_n42 > sg_lazyFloor && sg_n42 > sg_lazy * sg_B[6].w) sg_d0 = min(sg_d0, sg_n42); else {
              float sg_d43 = sg_def_link(p, sg_P[32].y, sg_P[32].z, sg_P[35].xyz, sg_P[36].xyz);
              sg_d0 = min(sg_d0, sg_d43);
            }
          } else if (sg_n42 == sg_c38) {
            sg_c38 = 1e20;
            if (sg_n42 > sg_lazyFloor && sg_n42 > sg_lazy * sg_B[7].w) sg_d0 = min(sg_d0, sg_n42); else {
              float sg_d44 = sg_def_link(p, sg_P[32].w, sg_P[37].x, sg_P[38].xyz, sg_P[39].xyz);
              sg_d0 = min(sg_d0, sg_d44);
            }
          } else if (sg_n42 == sg_c39) {
            sg_c39 = 1e20;
            if (sg_n42 > sg_lazyFloor && sg_n42 > sg_lazy * sg_B[8].w) sg_d0 = min(sg_d0, sg_n42); else {
              float sg_d45 = sg_def_link(p, sg_P[37].y, sg_P[37].z, sg_P[40].xyz, sg_P[41].xyz);
              sg_d0 = min(sg_d0, sg_d45);
            }
          } else {
            sg_c40 = 1e20;
            if (sg_n42 > sg_lazyFloor && sg_n42 > sg_lazy * sg_B[9].w) sg_d0 = min(sg_d0, sg_n42); else {
              float sg_d46 = sg_def_link(p, sg_P[37].w, sg_P[42].x, sg_P[43].xyz, sg_P[44].xyz);
              sg_d0 = min(sg_d0, sg_d46);
            }
          }
        }
      }
    } else {
      sg_c5 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * sg_B[20].w) sg_d0 = min(sg_d0, sg_n7); else {
        float sg_c47 = length(p - sg_B[10].xyz) - sg_B[10].w;
        float sg_c48 = length(p - sg_B[11].xyz) - sg_B[11].w;
        float sg_c49 = length(p - sg_B[12].xyz) - sg_B[12].w;
        for (int sg_k50 = SG_ZERO; sg_k50 < 3; sg_k50++) {
          float sg_n51 = min(min(sg_c47, sg_c48), sg_c49);
          if (!(sg_n51 < sg_d0)) break;
          if (sg_n51 == sg_c47) {
            sg_c47 = 1e20;
            if (sg_n51 > sg_lazyFloor && sg_n51 > sg_lazy * sg_B[10].w) sg_d0 = min(sg_d0, sg_n51); else {
              float sg_d52 = sg_def_link(p, sg_P[42].y, sg_P[42].z, sg_P[45].xyz, sg_P[46].xyz);
              sg_d0 = min(sg_d0, sg_d52);
            }
          } else if (sg_n51 == sg_c48) {
            sg_c48 = 1e20;
            if (sg_n51 > sg_lazyFloor && sg_n51 > sg_lazy * sg_B[11].w) sg_d0 = min(sg_d0, sg_n51); else {
              float sg_d53 = sg_def_link(p, sg_P[42].w, sg_P[47].x, sg_P[48].xyz, sg_P[49].xyz);
              sg_d0 = min(sg_d0, sg_d53);
            }
          } else {
            sg_c49 = 1e20;
            if (sg_n51 > sg_lazyFloor && sg_n51 > sg_lazy * sg_B[12].w) sg_d0 = min(sg_d0, sg_n51); else {
              float sg_d54 = sg_def_link(p, sg_P[47].y, sg_P[47].z, sg_P[50].xyz, sg_P[51].xyz);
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
  SgMaterial sg_m58 = SgMaterial(sg_P[0].xyz, sg_P[1].x, sg_P[1].y, sg_P[1].z, sg_P[2].xyz * sg_P[1].w);
  SgMaterial sg_m67 = SgMaterial(sg_P[6].xyz, sg_P[4].y, sg_P[4].z, sg_P[4].w, sg_P[7].xyz * sg_P[8].x);
  SgMaterial sg_m70 = SgMaterial(sg_P[10].xyz, sg_P[8].w, sg_P[11].x, sg_P[11].y, sg_P[12].xyz * sg_P[11].z);
  float sg_d55 = 1e10;
  SgMaterial sg_m56 = sg_defaultMaterial;
  float sg_d57 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  if (sg_d57 < sg_d55) { sg_d55 = sg_d57; sg_m56 = sg_m58; }
  float sg_c59 = sdBox(p - sg_B[13].xyz, sg_B[14].xyz) - sg_B[13].w;
  float sg_c60 = sdBox(p - sg_B[15].xyz, sg_B[16].xyz) - sg_B[15].w;
  float sg_c61 = sdBox(p - sg_B[17].xyz, sg_B[18].xyz) - sg_B[17].w;
  float sg_c62 = sdBox(p - sg_B[19].xyz, sg_B[20].xyz) - sg_B[19].w;
  for (int sg_k63 = SG_ZERO; sg_k63 < 4; sg_k63++) {
    float sg_n64 = min(min(min(sg_c59, sg_c60), sg_c61), sg_c62);
    if (!(sg_n64 < sg_d55)) break;
    if (sg_n64 == sg_c59) {
      sg_c59 = 1e20;
      vec3 sg_p65 = (p - sg_P[5].xyz);
      float sg_d66 = sdCappedCylinder(sg_p65, sg_P[8].y, sg_P[8].z);
      if (sg_d66 < sg_d55) { sg_d55 = sg_d66; sg_m56 = sg_m67; }
      vec3 sg_p68 = (p - sg_P[9].xyz);
      float sg_d69 = sdCappedCylinder(sg_p68, sg_P[11].w, sg_P[13].x);
      if (sg_d69 < sg_d55) { sg_d55 = sg_d69; sg_m56 = sg_m70; }
      float sg_c71 = length(p - sg_B[0].xyz) - sg_B[0].w;
      float sg_c72 = length(p - sg_B[1].xyz) - sg_B[1].w;
      for (int sg_k73 = SG_ZERO; sg_k73 < 2; sg_k73++) {
        float sg_n74 = min(sg_c71, sg_c72);
        if (!(sg_n74 < sg_d55)) break;
        if (sg_n74 == sg_c71) {
          sg_c71 = 1e20;
          float sg_d75;
          SgMaterial sg_m87 = sg_def_link_m(p, sg_P[19].y, sg_P[19].z, sg_P[20].xyz, sg_P[21].xyz, sg_d75);
          if (sg_d75 < sg_d55) { sg_d55 = sg_d75; sg_m56 = sg_m87; }
        } else {
          sg_c72 = 1e20;
          float sg_d88;
          SgMaterial sg_m89 = sg_def_link_m(p, sg_P[19].w, sg_P[22].x, sg_P[23].xyz, sg_P[24].xyz, sg_d88);
          if (sg_d88 < sg_d55) { sg_d55 = sg_d88; sg_m56 = sg_m89; }
        }
      }
    } else if (sg_n64 == sg_c60) {
      sg_c60 = 1e20;
      float sg_c90 = length(p - sg_B[2].xyz) - sg_B[2].w;
      float sg_c91 = length(p - sg_B[3].xyz) - sg_B[3].w;
      float sg_c92 = length(p - sg_B[4].xyz) - sg_B[4].w;
      float sg_c93 = length(p - sg_B[5].xyz) - sg_B[5].w;
      for (int sg_k94 = SG_ZERO; sg_k94 < 4; sg_k94++) {
        float sg_n95 = min(min(min(sg_c90, sg_c91), sg_c92), sg_c93);
        if (!(sg_n95 < sg_d55)) break;
        if (sg_n95 == sg_c90) {
          sg_c90 = 1e20;
          float sg_d96;
          SgMaterial sg_m97 = sg_def_link_m(p, sg_P[22].y, sg_P[22].z, sg_P[25].xyz, sg_P[26].xyz, sg_d96);
          if (sg_d96 < sg_d55) { sg_d55 = sg_d96; sg_m56 = sg_m97; }
        } else if (sg_n95 == sg_c91) {
          sg_c91 = 1e20;
          float sg_d98;
          SgMaterial sg_m99 = sg_def_link_m(p, sg_P[22].w, sg_P[27].x, sg_P[28].xyz, sg_P[29].xyz, sg_d98);
          if (sg_d98 < sg_d55) { sg_d55 = sg_d98; sg_m56 = sg_m99; }
        } else if (sg_n95 == sg_c92) {
          sg_c92 = 1e20;
          float sg_d100;
          SgMaterial sg_m101 = sg_def_link_m(p, sg_P[27].y, sg_P[27].z, sg_P[30].xyz, sg_P[31].xyz, sg_d100);
          if (sg_d100 < sg_d55) { sg_d55 = sg_d100; sg_m56 = sg_m101; }
        } else {
          sg_c93 = 1e20;
          float sg_d102;
          SgMaterial sg_m103 = sg_def_link_m(p, sg_P[27].w, sg_P[32].x, sg_P[33].xyz, sg_P[34].xyz, sg_d102);
          if (sg_d102 < sg_d55) { sg_d55 = sg_d102; sg_m56 = sg_m103; }
        }
      }
    } else if (sg_n64 == sg_c61) {
      sg_c61 = 1e20;
      float sg_c104 = length(p - sg_B[6].xyz) - sg_B[6].w;
      float sg_c105 = length(p - sg_B[7].xyz) - sg_B[7].w;
      float sg_c106 = length(p - sg_B[8].xyz) - sg_B[8].w;
      float sg_c107 = length(p - sg_B[9].xyz) - sg_B[9].w;
      for (int sg_k108 = SG_ZERO; sg_k108 < 4; sg_k108++) {
        float sg_n109 = min(min(min(sg_c104, sg_c105), sg_c106), sg_c107);
        if (!(sg_n109 < sg_d55)) break;
        if (sg_n109 == sg_c104) {
          sg_c104 = 1e20;
          float sg_d110;
          SgMaterial sg_m111 = sg_def_link_m(p, sg_P[32].y, sg_P[32].z, sg_P[35].xyz, sg_P[36].xyz, sg_d110);
          if (sg_d110 < sg_d55) { sg_d55 = sg_d110; sg_m56 = sg_m111; }
        } else if (sg_n109 == sg_c105) {
          sg_c105 = 1e20;
          float sg_d112;
          SgMaterial sg_m113 = sg_def_link_m(p, sg_P[32].w, sg_P[37].x, sg_P[38].xyz, sg_P[39].xyz, sg_d112);
          if (sg_d112 < sg_d55) { sg_d55 = sg_d112; sg_m56 = sg_m113; }
        } else if (sg_n109 == sg_c106) {
          sg_c106 = 1e20;
          float sg_d114;
          SgMaterial sg_m115 = sg_def_link_m(p, sg_P[37].y, sg_P[37].z, sg_P[40].xyz, sg_P[41].xyz, sg_d114);
          if (sg_d114 < sg_d55) { sg_d55 = sg_d114; sg_m56 = sg_m115; }
        } else {
          sg_c107 = 1e20;
          float sg_d116;
          SgMaterial sg_m117 = sg_def_link_m(p, sg_P[37].w, sg_P[42].x, sg_P[43].xyz, sg_P[44].xyz, sg_d116);
          if (sg_d116 < sg_d55) { sg_d55 = sg_d116; sg_m56 = sg_m117; }
        }
      }
    } else {
      sg_c62 = 1e20;
      float sg_c118 = length(p - sg_B[10].xyz) - sg_B[10].w;
      float sg_c119 = length(p - sg_B[11].xyz) - sg_B[11].w;
      float sg_c120 = length(p - sg_B[12].xyz) - sg_B[12].w;
      for (int sg_k121 = SG_ZERO; sg_k121 < 3; sg_k121++) {
        float sg_n122 = min(min(sg_c118, sg_c119), sg_c120);
        if (!(sg_n122 < sg_d55)) break;
        if (sg_n122 == sg_c118) {
          sg_c118 = 1e20;
          float sg_d123;
          SgMaterial sg_m124 = sg_def_link_m(p, sg_P[42].y, sg_P[42].z, sg_P[45].xyz, sg_P[46].xyz, sg_d123);
          if (sg_d123 < sg_d55) { sg_d55 = sg_d123; sg_m56 = sg_m124; }
        } else if (sg_n122 == sg_c119) {
          sg_c119 = 1e20;
          float sg_d125;
          SgMaterial sg_m126 = sg_def_link_m(p, sg_P[42].w, sg_P[47].x, sg_P[48].xyz, sg_P[49].xyz, sg_d125);
          if (sg_d125 < sg_d55) { sg_d55 = sg_d125; sg_m56 = sg_m126; }
        } else {
          sg_c120 = 1e20;
          float sg_d127;
          SgMaterial sg_m128 = sg_def_link_m(p, sg_P[47].y, sg_P[47].z, sg_P[50].xyz, sg_P[51].xyz, sg_d127);
          if (sg_d127 < sg_d55) { sg_d55 = sg_d127; sg_m56 = sg_m128; }
        }
      }
    }
  }
  return sg_m56;
}

float sdObjects(vec3 p) {
  float sg_d129 = 1e10;
  float sg_c130 = sdBox(p - sg_B[13].xyz, sg_B[14].xyz) - sg_B[13].w;
  float sg_c131 = sdBox(p - sg_B[15].xyz, sg_B[16].xyz) - sg_B[15].w;
  float sg_c132 = sdBox(p - sg_B[17].xyz, sg_B[18].xyz) - sg_B[17].w;
  float sg_c133 = sdBox(p - sg_B[19].xyz, sg_B[20].xyz) - sg_B[19].w;
  for (int sg_k134 = SG_ZERO; sg_k134 < 4; sg_k134++) {
    float sg_n135 = min(min(min(sg_c130, sg_c131), sg_c132), sg_c133);
    if (!(sg_n135 < sg_d129)) break;
    if (sg_n135 == sg_c130) {
      sg_c130 = 1e20;
      if (sg_n135 > sg_lazyFloor && sg_n135 > sg_lazy * sg_B[14].w) sg_d129 = min(sg_d129, sg_n135); else {
        vec3 sg_p136 = (p - sg_P[5].xyz);
        float sg_d137 = sdCappedCylinder(sg_p136, sg_P[8].y, sg_P[8].z);
        sg_d129 = min(sg_d129, sg_d137);
        vec3 sg_p138 = (p - sg_P[9].xyz);
        float sg_d139 = sdCappedCylinder(sg_p138, sg_P[11].w, sg_P[13].x);
        sg_d129 = min(sg_d129, sg_d139);
        float sg_c140 = length(p - sg_B[0].xyz) - sg_B[0].w;
        float sg_c141 = length(p - sg_B[1].xyz) - sg_B[1].w;
        for (int sg_k142 = SG_ZERO; sg_k142 < 2; sg_k142++) {
          float sg_n143 = min(sg_c140, sg_c141);
          if (!(sg_n143 < sg_d129)) break;
          if (sg_n143 == sg_c140) {
            sg_c140 = 1e20;
            if (sg_n143 > sg_lazyFloor && sg_n143 > sg_lazy * sg_B[0].w) sg_d129 = min(sg_d129, sg_n143); else {
              float sg_d144 = sg_def_link(p, sg_P[19].y, sg_P[19].z, sg_P[20].xyz, sg_P[21].xyz);
              sg_d129 = min(sg_d129, sg_d144);
            }
          } else {
            sg_c141 = 1e20;
            if (sg_n143 > sg_lazyFloor && sg_n143 > sg_lazy * sg_B[1].w) sg_d129 = min(sg_d129, sg_n143); else {
              float sg_d145 = sg_def_link(p, sg_P[19].w, sg_P[22].x, sg_P[23].xyz, sg_P[24].xyz);
              sg_d129 = min(sg_d129, sg_d145);
            }
          }
        }
      }
    } else if (sg_n135 == sg_c131) {
      sg_c131 = 1e20;
      if (sg_n135 > sg_lazyFloor && sg_n135 > sg_lazy * sg_B[16].w) sg_d129 = min(sg_d129, sg_n135); else {
        float sg_c146 = length(p - sg_B[2].xyz) - sg_B[2].w;
        float sg_c147 = length(p - sg_B[3].xyz) - sg_B[3].w;
        float sg_c148 = length(p - sg_B[4].xyz) - sg_B[4].w;
        float sg_c149 = length(p - sg_B[5].xyz) - sg_B[5].w;
        for (int sg_k150 = SG_ZERO; sg_k150 < 4; sg_k150++) {
          float sg_n151 = min(min(min(sg_c146, sg_c147), sg_c148), sg_c149);
          if (!(sg_n151 < sg_d129)) break;
          if (sg_n151 == sg_c146) {
            sg_c146 = 1e20;
            if (sg_n151 > sg_lazyFloor && sg_n151 > sg_lazy * sg_B[2].w) sg_d129 = min(sg_d129, sg_n151); else {
              float sg_d152 = sg_def_link(p, sg_P[22].y, sg_P[22].z, sg_P[25].xyz, sg_P[26].xyz);
              sg_d129 = min(sg_d129, sg_d152);
            }
          } else if (sg_n151 == sg_c147) {
            sg_c147 = 1e20;
            if (sg_n151 > sg_lazyFloor && sg_n151 > sg_lazy * sg_B[3].w) sg_d129 = min(sg_d129, sg_n151); else {
              float sg_d153 = sg_def_link(p, sg_P[22].w, sg_P[27].x, sg_P[28].xyz, sg_P[29].xyz);
              sg_d129 = min(sg_d129, sg_d153);
            }
          } else if (sg_n151 == sg_c148) {
            sg_c148 = 1e20;
            if (sg_n151 > sg_lazyFloor && sg_n151 > sg_lazy * sg_B[4].w) sg_d129 = min(sg_d129, sg_n151); else {
              float sg_d154 = sg_def_link(p, sg_P[27].y, sg_P[27].z, sg_P[30].xyz, sg_P[31].xyz);
              sg_d129 = min(sg_d129, sg_d154);
            }
          } else {
            sg_c149 = 1e20;
            if (sg_n151 > sg_lazyFloor && sg_n151 > sg_lazy * sg_B[5].w) sg_d129 = min(sg_d129, sg_n151); else {
              float sg_d155 = sg_def_link(p, sg_P[27].w, sg_P[32].x, sg_P[33].xyz, sg_P[34].xyz);
              sg_d129 = min(sg_d129, sg_d155);
            }
          }
        }
      }
    } else if (sg_n135 == sg_c132) {
      sg_c132 = 1e20;
      if (sg_n135 > sg_lazyFloor && sg_n135 > sg_lazy * sg_B[18].w) sg_d129 = min(sg_d129, sg_n135); else {
        float sg_c156 = length(p - sg_B[6].xyz) - sg_B[6].w;
        float sg_c157 = length(p - sg_B[7].xyz) - sg_B[7].w;
        float sg_c158 = length(p - sg_B[8].xyz) - sg_B[8].w;
        float sg_c159 = length(p - sg_B[9].xyz) - sg_B[9].w;
        for (int sg_k160 = SG_ZERO; sg_k160 < 4; sg_k160++) {
          float sg_n161 = min(min(min(sg_c156, sg_c157), sg_c158), sg_c159);
          if (!(sg_n161 < sg_d129)) break;
          if (sg_n161 == sg_c156) {
            sg_c156 = 1e20;
            if (sg_n161 > sg_lazyFloor && sg_n161 > sg_lazy * sg_B[6].w) sg_d129 = min(sg_d129, sg_n161); else {
              float sg_d162 = sg_def_link(p, sg_P[32].y, sg_P[32].z, sg_P[35].xyz, sg_P[36].xyz);
              sg_d129 = min(sg_d129, sg_d162);
            }
          } else if (sg_n161 == sg_c157) {
            sg_c157 = 1e20;
            if (sg_n161 > sg_lazyFloor && sg_n161 > sg_lazy * sg_B[7].w) sg_d129 = min(sg_d129, sg_n161); else {
              float sg_d163 = sg_def_link(p, sg_P[32].w, sg_P[37].x, sg_P[38].xyz, sg_P[39].xyz);
              sg_d129 = min(sg_d129, sg_d163);
            }
          } else if (sg_n161 == sg_c158) {
            sg_c158 = 1e20;
            if (sg_n161 > sg_lazyFloor && sg_n161 > sg_lazy * sg_B[8].w) sg_d129 = min(sg_d129, sg_n161); else {
              float sg_d164 = sg_def_link(p, sg_P[37].y, sg_P[37].z, sg_P[40].xyz, sg_P[41].xyz);
              sg_d129 = min(sg_d129, sg_d164);
            }
          } else {
            sg_c159 = 1e20;
            if (sg_n161 > sg_lazyFloor && sg_n161 > sg_lazy * sg_B[9].w) sg_d129 = min(sg_d129, sg_n161); else {
              float sg_d165 = sg_def_link(p, sg_P[37].w, sg_P[42].x, sg_P[43].xyz, sg_P[44].xyz);
              sg_d129 = min(sg_d129, sg_d165);
            }
          }
        }
      }
    } else {
      sg_c133 = 1e20;
      if (sg_n135 > sg_lazyFloor && sg_n135 > sg_lazy * sg_B[20].w) sg_d129 = min(sg_d129, sg_n135); else {
        float sg_c166 = length(p - sg_B[10].xyz) - sg_B[10].w;
        float sg_c167 = length(p - sg_B[11].xyz) - sg_B[11].w;
        float sg_c168 = length(p - sg_B[12].xyz) - sg_B[12].w;
        for (int sg_k169 = SG_ZERO; sg_k169 < 3; sg_k169++) {
          float sg_n170 = min(min(sg_c166, sg_c167), sg_c168);
          if (!(sg_n170 < sg_d129)) break;
          if (sg_n170 == sg_c166) {
            sg_c166 = 1e20;
            if (sg_n170 > sg_lazyFloor && sg_n170 > sg_lazy * sg_B[10].w) sg_d129 = min(sg_d129, sg_n170); else {
              float sg_d171 = sg_def_link(p, sg_P[42].y, sg_P[42].z, sg_P[45].xyz, sg_P[46].xyz);
              sg_d129 = min(sg_d129, sg_d171);
            }
          } else if (sg_n170 == sg_c167) {
            sg_c167 = 1e20;
            if (sg_n170 > sg_lazyFloor && sg_n170 > sg_lazy * sg_B[11].w) sg_d129 = min(sg_d129, sg_n170); else {
              float sg_d172 = sg_def_link(p, sg_P[42].w, sg_P[47].x, sg_P[48].xyz, sg_P[49].xyz);
              sg_d129 = min(sg_d129, sg_d172);
            }
          } else {
            sg_c168 = 1e20;
            if (sg_n170 > sg_lazyFloor && sg_n170 > sg_lazy * sg_B[12].w) sg_d129 = min(sg_d129, sg_n170); else {
              float sg_d173 = sg_def_link(p, sg_P[47].y, sg_P[47].z, sg_P[50].xyz, sg_P[51].xyz);
              sg_d129 = min(sg_d129, sg_d173);
            }
          }
        }
      }
    }
  }
  return sg_d129;
}

float sdGroundPlane(vec3 p) {
  float sg_d174 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  return sg_d174;
}

vec4 sceneGround() {
  return vec4(normalize(sg_P[3].xyz), sg_P[4].x);
}
