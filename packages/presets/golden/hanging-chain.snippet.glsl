// sdfgraph snippet: set sg_P / sg_B from packUniforms(); sdScene(p) is the distance, sceneMaterial(p) its SgMaterial.
uniform vec4 sg_P[52];
uniform vec4 sg_B[8];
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

float sg_def_link(vec3 p, float sg_a13, float sg_a14, vec3 sg_a15, vec3 sg_a16) {
  vec3 sg_p17 = (p - sg_a15);
  vec3 sg_p18 = opRotateAxis(sg_p17, sg_P[16].xyz, sg_a14);
  vec3 sg_p19 = opRotateAxis(sg_p18, sg_P[17].xyz, sg_P[15].y);
  vec3 sg_p20 = opRotateAxis(sg_p19, sg_P[18].xyz, sg_a13);
  float sg_d21 = sdLink(sg_p20, sg_P[15].z, sg_P[15].w, sg_P[19].x);
  return sg_d21;
}

SgMaterial sg_def_link_m(vec3 p, float sg_a51, float sg_a52, vec3 sg_a53, vec3 sg_a54, out float sg_o61) {
  SgMaterial sg_m60 = SgMaterial(sg_a54, sg_P[13].y, sg_P[13].z, sg_P[13].w, sg_P[14].xyz * sg_P[15].x);
  vec3 sg_p55 = (p - sg_a53);
  vec3 sg_p56 = opRotateAxis(sg_p55, sg_P[16].xyz, sg_a52);
  vec3 sg_p57 = opRotateAxis(sg_p56, sg_P[17].xyz, sg_P[15].y);
  vec3 sg_p58 = opRotateAxis(sg_p57, sg_P[18].xyz, sg_a51);
  float sg_d59 = sdLink(sg_p58, sg_P[15].z, sg_P[15].w, sg_P[19].x);
  sg_o61 = sg_d59;
  return sg_m60;
}

float sdScene(vec3 p) {
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  sg_d0 = min(sg_d0, sg_d1);
  float sg_c2 = sdBox(p - sg_B[0].xyz, sg_B[1].xyz) - sg_B[0].w;
  float sg_c3 = sdBox(p - sg_B[2].xyz, sg_B[3].xyz) - sg_B[2].w;
  float sg_c4 = sdBox(p - sg_B[4].xyz, sg_B[5].xyz) - sg_B[4].w;
  float sg_c5 = sdBox(p - sg_B[6].xyz, sg_B[7].xyz) - sg_B[6].w;
  for (int sg_k6 = SG_ZERO; sg_k6 < 4; sg_k6++) {
    float sg_n7 = min(min(min(sg_c2, sg_c3), sg_c4), sg_c5);
    if (!(sg_n7 < sg_d0)) break;
    if (sg_n7 == sg_c2) {
      sg_c2 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * sg_B[1].w) sg_d0 = min(sg_d0, sg_n7); else {
        vec3 sg_p8 = (p - sg_P[5].xyz);
        float sg_d9 = sdCappedCylinder(sg_p8, sg_P[8].y, sg_P[8].z);
        sg_d0 = min(sg_d0, sg_d9);
        vec3 sg_p10 = (p - sg_P[9].xyz);
        float sg_d11 = sdCappedCylinder(sg_p10, sg_P[11].w, sg_P[13].x);
        sg_d0 = min(sg_d0, sg_d11);
        float sg_d12 = sg_def_link(p, sg_P[19].y, sg_P[19].z, sg_P[20].xyz, sg_P[21].xyz);
        sg_d0 = min(sg_d0, sg_d12);
        float sg_d22 = sg_def_link(p, sg_P[19].w, sg_P[22].x, sg_P[23].xyz, sg_P[24].xyz);
        sg_d0 = min(sg_d0, sg_d22);
      }
    } else if (sg_n7 == sg_c3) {
      sg_c3 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * sg_B[3].w) sg_d0 = min(sg_d0, sg_n7); else {
        float sg_d23 = sg_def_link(p, sg_P[22].y, sg_P[22].z, sg_P[25].xyz, sg_P[26].xyz);
        sg_d0 = min(sg_d0, sg_d23);
        float sg_d24 = sg_def_link(p, sg_P[22].w, sg_P[27].x, sg_P[28].xyz, sg_P[29].xyz);
        sg_d0 = min(sg_d0, sg_d24);
        float sg_d25 = sg_def_link(p, sg_P[27].y, sg_P[27].z, sg_P[30].xyz, sg_P[31].xyz);
        sg_d0 = min(sg_d0, sg_d25);
        float sg_d26 = sg_def_link(p, sg_P[27].w, sg_P[32].x, sg_P[33].xyz, sg_P[34].xyz);
        sg_d0 = min(sg_d0, sg_d26);
      }
    } else if (sg_n7 == sg_c4) {
      sg_c4 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * sg_B[5].w) sg_d0 = min(sg_d0, sg_n7); else {
        float sg_d27 = sg_def_link(p, sg_P[32].y, sg_P[32].z, sg_P[35].xyz, sg_P[36].xyz);
        sg_d0 = min(sg_d0, sg_d27);
        float sg_d28 = sg_def_link(p, sg_P[32].w, sg_P[37].x, sg_P[38].xyz, sg_P[39].xyz);
        sg_d0 = min(sg_d0, sg_d28);
        float sg_d29 = sg_def_link(p, sg_P[37].y, sg_P[37].z, sg_P[40].xyz, sg_P[41].xyz);
        sg_d0 = min(sg_d0, sg_d29);
        float sg_d30 = sg_def_link(p, sg_P[37].w, sg_P[42].x, sg_P[43].xyz, sg_P[44].xyz);
        sg_d0 = min(sg_d0, sg_d30);
      }
    } else {
      sg_c5 = 1e20;
      if (sg_n7 > sg_lazyFloor && sg_n7 > sg_lazy * sg_B[7].w) sg_d0 = min(sg_d0, sg_n7); else {
        float sg_d31 = sg_def_link(p, sg_P[42].y, sg_P[42].z, sg_P[45].xyz, sg_P[46].xyz);
        sg_d0 = min(sg_d0, sg_d31);
        float sg_d32 = sg_def_link(p, sg_P[42].w, sg_P[47].x, sg_P[48].xyz, sg_P[49].xyz);
        sg_d0 = min(sg_d0, sg_d32);
        float sg_d33 = sg_def_link(p, sg_P[47].y, sg_P[47].z, sg_P[50].xyz, sg_P[51].xyz);
        sg_d0 = min(sg_d0, sg_d33);
      }
    }
  }
  return sg_d0;
}

SgMaterial sceneMaterial(vec3 p) {
  SgMaterial sg_m37 = SgMaterial(sg_P[0].xyz, sg_P[1].x, sg_P[1].y, sg_P[1].z, sg_P[2].xyz * sg_P[1].w);
  SgMaterial sg_m46 = SgMaterial(sg_P[6].xyz, sg_P[4].y, sg_P[4].z, sg_P[4].w, sg_P[7].xyz * sg_P[8].x);
  SgMaterial sg_m49 = SgMaterial(sg_P[10].xyz, sg_P[8].w, sg_P[11].x, sg_P[11].y, sg_P[12].xyz * sg_P[11].z);
  float sg_d34 = 1e10;
  SgMaterial sg_m35 = sg_defaultMaterial;
  float sg_d36 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  if (sg_d36 < sg_d34) { sg_d34 = sg_d36; sg_m35 = sg_m37; }
  float sg_c38 = sdBox(p - sg_B[0].xyz, sg_B[1].xyz) - sg_B[0].w;
  float sg_c39 = sdBox(p - sg_B[2].xyz, sg_B[3].xyz) - sg_B[2].w;
  float sg_c40 = sdBox(p - sg_B[4].xyz, sg_B[5].xyz) - sg_B[4].w;
  float sg_c41 = sdBox(p - sg_B[6].xyz, sg_B[7].xyz) - sg_B[6].w;
  for (int sg_k42 = SG_ZERO; sg_k42 < 4; sg_k42++) {
    float sg_n43 = min(min(min(sg_c38, sg_c39), sg_c40), sg_c41);
    if (!(sg_n43 < sg_d34)) break;
    if (sg_n43 == sg_c38) {
      sg_c38 = 1e20;
      vec3 sg_p44 = (p - sg_P[5].xyz);
      float sg_d45 = sdCappedCylinder(sg_p44, sg_P[8].y, sg_P[8].z);
      if (sg_d45 < sg_d34) { sg_d34 = sg_d45; sg_m35 = sg_m46; }
      vec3 sg_p47 = (p - sg_P[9].xyz);
      float sg_d48 = sdCappedCylinder(sg_p47, sg_P[11].w, sg_P[13].x);
      if (sg_d48 < sg_d34) { sg_d34 = sg_d48; sg_m35 = sg_m49; }
      float sg_d50;
      SgMaterial sg_m62 = sg_def_link_m(p, sg_P[19].y, sg_P[19].z, sg_P[20].xyz, sg_P[21].xyz, sg_d50);
      if (sg_d50 < sg_d34) { sg_d34 = sg_d50; sg_m35 = sg_m62; }
      float sg_d63;
      SgMaterial sg_m64 = sg_def_link_m(p, sg_P[19].w, sg_P[22].x, sg_P[23].xyz, sg_P[24].xyz, sg_d63);
      if (sg_d63 < sg_d34) { sg_d34 = sg_d63; sg_m35 = sg_m64; }
    } else if (sg_n43 == sg_c39) {
      sg_c39 = 1e20;
      float sg_d65;
      SgMaterial sg_m66 = sg_def_link_m(p, sg_P[22].y, sg_P[22].z, sg_P[25].xyz, sg_P[26].xyz, sg_d65);
      if (sg_d65 < sg_d34) { sg_d34 = sg_d65; sg_m35 = sg_m66; }
      float sg_d67;
      SgMaterial sg_m68 = sg_def_link_m(p, sg_P[22].w, sg_P[27].x, sg_P[28].xyz, sg_P[29].xyz, sg_d67);
      if (sg_d67 < sg_d34) { sg_d34 = sg_d67; sg_m35 = sg_m68; }
      float sg_d69;
      SgMaterial sg_m70 = sg_def_link_m(p, sg_P[27].y, sg_P[27].z, sg_P[30].xyz, sg_P[31].xyz, sg_d69);
      if (sg_d69 < sg_d34) { sg_d34 = sg_d69; sg_m35 = sg_m70; }
      float sg_d71;
      SgMaterial sg_m72 = sg_def_link_m(p, sg_P[27].w, sg_P[32].x, sg_P[33].xyz, sg_P[34].xyz, sg_d71);
      if (sg_d71 < sg_d34) { sg_d34 = sg_d71; sg_m35 = sg_m72; }
    } else if (sg_n43 == sg_c40) {
      sg_c40 = 1e20;
      float sg_d73;
      SgMaterial sg_m74 = sg_def_link_m(p, sg_P[32].y, sg_P[32].z, sg_P[35].xyz, sg_P[36].xyz, sg_d73);
      if (sg_d73 < sg_d34) { sg_d34 = sg_d73; sg_m35 = sg_m74; }
      float sg_d75;
      SgMaterial sg_m76 = sg_def_link_m(p, sg_P[32].w, sg_P[37].x, sg_P[38].xyz, sg_P[39].xyz, sg_d75);
      if (sg_d75 < sg_d34) { sg_d34 = sg_d75; sg_m35 = sg_m76; }
      float sg_d77;
      SgMaterial sg_m78 = sg_def_link_m(p, sg_P[37].y, sg_P[37].z, sg_P[40].xyz, sg_P[41].xyz, sg_d77);
      if (sg_d77 < sg_d34) { sg_d34 = sg_d77; sg_m35 = sg_m78; }
      float sg_d79;
      SgMaterial sg_m80 = sg_def_link_m(p, sg_P[37].w, sg_P[42].x, sg_P[43].xyz, sg_P[44].xyz, sg_d79);
      if (sg_d79 < sg_d34) { sg_d34 = sg_d79; sg_m35 = sg_m80; }
    } else {
      sg_c41 = 1e20;
      float sg_d81;
      SgMaterial sg_m82 = sg_def_link_m(p, sg_P[42].y, sg_P[42].z, sg_P[45].xyz, sg_P[46].xyz, sg_d81);
      if (sg_d81 < sg_d34) { sg_d34 = sg_d81; sg_m35 = sg_m82; }
      float sg_d83;
      SgMaterial sg_m84 = sg_def_link_m(p, sg_P[42].w, sg_P[47].x, sg_P[48].xyz, sg_P[49].xyz, sg_d83);
      if (sg_d83 < sg_d34) { sg_d34 = sg_d83; sg_m35 = sg_m84; }
      float sg_d85;
      SgMaterial sg_m86 = sg_def_link_m(p, sg_P[47].y, sg_P[47].z, sg_P[50].xyz, sg_P[51].xyz, sg_d85);
      if (sg_d85 < sg_d34) { sg_d34 = sg_d85; sg_m35 = sg_m86; }
    }
  }
  return sg_m35;
}

float sdObjects(vec3 p) {
  float sg_d87 = 1e10;
  float sg_c88 = sdBox(p - sg_B[0].xyz, sg_B[1].xyz) - sg_B[0].w;
  float sg_c89 = sdBox(p - sg_B[2].xyz, sg_B[3].xyz) - sg_B[2].w;
  float sg_c90 = sdBox(p - sg_B[4].xyz, sg_B[5].xyz) - sg_B[4].w;
  float sg_c91 = sdBox(p - sg_B[6].xyz, sg_B[7].xyz) - sg_B[6].w;
  for (int sg_k92 = SG_ZERO; sg_k92 < 4; sg_k92++) {
    float sg_n93 = min(min(min(sg_c88, sg_c89), sg_c90), sg_c91);
    if (!(sg_n93 < sg_d87)) break;
    if (sg_n93 == sg_c88) {
      sg_c88 = 1e20;
      if (sg_n93 > sg_lazyFloor && sg_n93 > sg_lazy * sg_B[1].w) sg_d87 = min(sg_d87, sg_n93); else {
        vec3 sg_p94 = (p - sg_P[5].xyz);
        float sg_d95 = sdCappedCylinder(sg_p94, sg_P[8].y, sg_P[8].z);
        sg_d87 = min(sg_d87, sg_d95);
        vec3 sg_p96 = (p - sg_P[9].xyz);
        float sg_d97 = sdCappedCylinder(sg_p96, sg_P[11].w, sg_P[13].x);
        sg_d87 = min(sg_d87, sg_d97);
        float sg_d98 = sg_def_link(p, sg_P[19].y, sg_P[19].z, sg_P[20].xyz, sg_P[21].xyz);
        sg_d87 = min(sg_d87, sg_d98);
        float sg_d99 = sg_def_link(p, sg_P[19].w, sg_P[22].x, sg_P[23].xyz, sg_P[24].xyz);
        sg_d87 = min(sg_d87, sg_d99);
      }
    } else if (sg_n93 == sg_c89) {
      sg_c89 = 1e20;
      if (sg_n93 > sg_lazyFloor && sg_n93 > sg_lazy * sg_B[3].w) sg_d87 = min(sg_d87, sg_n93); else {
        float sg_d100 = sg_def_link(p, sg_P[22].y, sg_P[22].z, sg_P[25].xyz, sg_P[26].xyz);
        sg_d87 = min(sg_d87, sg_d100);
        float sg_d101 = sg_def_link(p, sg_P[22].w, sg_P[27].x, sg_P[28].xyz, sg_P[29].xyz);
        sg_d87 = min(sg_d87, sg_d101);
        float sg_d102 = sg_def_link(p, sg_P[27].y, sg_P[27].z, sg_P[30].xyz, sg_P[31].xyz);
        sg_d87 = min(sg_d87, sg_d102);
        float sg_d103 = sg_def_link(p, sg_P[27].w, sg_P[32].x, sg_P[33].xyz, sg_P[34].xyz);
        sg_d87 = min(sg_d87, sg_d103);
      }
    } else if (sg_n93 == sg_c90) {
      sg_c90 = 1e20;
      if (sg_n93 > sg_lazyFloor && sg_n93 > sg_lazy * sg_B[5].w) sg_d87 = min(sg_d87, sg_n93); else {
        float sg_d104 = sg_def_link(p, sg_P[32].y, sg_P[32].z, sg_P[35].xyz, sg_P[36].xyz);
        sg_d87 = min(sg_d87, sg_d104);
        float sg_d105 = sg_def_link(p, sg_P[32].w, sg_P[37].x, sg_P[38].xyz, sg_P[39].xyz);
        sg_d87 = min(sg_d87, sg_d105);
        float sg_d106 = sg_def_link(p, sg_P[37].y, sg_P[37].z, sg_P[40].xyz, sg_P[41].xyz);
        sg_d87 = min(sg_d87, sg_d106);
        float sg_d107 = sg_def_link(p, sg_P[37].w, sg_P[42].x, sg_P[43].xyz, sg_P[44].xyz);
        sg_d87 = min(sg_d87, sg_d107);
      }
    } else {
      sg_c91 = 1e20;
      if (sg_n93 > sg_lazyFloor && sg_n93 > sg_lazy * sg_B[7].w) sg_d87 = min(sg_d87, sg_n93); else {
        float sg_d108 = sg_def_link(p, sg_P[42].y, sg_P[42].z, sg_P[45].xyz, sg_P[46].xyz);
        sg_d87 = min(sg_d87, sg_d108);
        float sg_d109 = sg_def_link(p, sg_P[42].w, sg_P[47].x, sg_P[48].xyz, sg_P[49].xyz);
        sg_d87 = min(sg_d87, sg_d109);
        float sg_d110 = sg_def_link(p, sg_P[47].y, sg_P[47].z, sg_P[50].xyz, sg_P[51].xyz);
        sg_d87 = min(sg_d87, sg_d110);
      }
    }
  }
  return sg_d87;
}

float sdGroundPlane(vec3 p) {
  float sg_d111 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  return sg_d111;
}

vec4 sceneGround() {
  return vec4(normalize(sg_P[3].xyz), sg_P[4].x);
}
