// sdfgraph snippet: set sg_P / sg_B from packUniforms(); sdScene(p) is the distance, sceneMaterial(p) its SgMaterial.
uniform vec4 sg_P[46];
uniform vec4 sg_B[6];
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

float sg_def_link(vec3 p, float sg_a3, float sg_a4, vec3 sg_a5, vec3 sg_a6) {
  float sg_v8 = (sg_a4 + sg_P[15].y);
  vec3 sg_p7 = (p - sg_a5);
  vec3 sg_p9 = opRotateAxis(sg_p7, sg_P[16].xyz, sg_v8);
  vec3 sg_p10 = opRotateAxis(sg_p9, sg_P[17].xyz, sg_a3);
  float sg_d11 = sdLink(sg_p10, sg_P[15].z, sg_P[15].w, sg_P[18].x);
  return sg_d11;
}

SgMaterial sg_def_link_m(vec3 p, float sg_a36, float sg_a37, vec3 sg_a38, vec3 sg_a39, out float sg_o46) {
  float sg_v41 = (sg_a37 + sg_P[15].y);
  SgMaterial sg_m45 = SgMaterial(sg_a39, sg_P[13].y, sg_P[13].z, sg_P[13].w, sg_P[14].xyz * sg_P[15].x);
  vec3 sg_p40 = (p - sg_a38);
  vec3 sg_p42 = opRotateAxis(sg_p40, sg_P[16].xyz, sg_v41);
  vec3 sg_p43 = opRotateAxis(sg_p42, sg_P[17].xyz, sg_a36);
  float sg_d44 = sdLink(sg_p43, sg_P[15].z, sg_P[15].w, sg_P[18].x);
  sg_o46 = sg_d44;
  return sg_m45;
}

float sdScene(vec3 p) {
  float sg_d0 = 1e10;
  float sg_d1 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  sg_d0 = min(sg_d0, sg_d1);
  float sg_d2 = sg_def_link(p, sg_P[41].y, sg_P[41].z, sg_P[44].xyz, sg_P[45].xyz);
  sg_d0 = min(sg_d0, sg_d2);
  float sg_c12 = sdBox(p - sg_B[0].xyz, sg_B[1].xyz) - sg_B[0].w;
  float sg_c13 = sdBox(p - sg_B[2].xyz, sg_B[3].xyz) - sg_B[2].w;
  float sg_c14 = sdBox(p - sg_B[4].xyz, sg_B[5].xyz) - sg_B[4].w;
  for (int sg_k15 = SG_ZERO; sg_k15 < 3; sg_k15++) {
    float sg_n16 = min(min(sg_c12, sg_c13), sg_c14);
    if (!(sg_n16 < sg_d0)) break;
    if (sg_n16 == sg_c12) {
      sg_c12 = 1e20;
      if (sg_n16 > sg_lazyFloor && sg_n16 > sg_lazy * sg_B[1].w) sg_d0 = min(sg_d0, sg_n16); else {
        vec3 sg_p17 = (p - sg_P[5].xyz);
        float sg_d18 = sdCappedCylinder(sg_p17, sg_P[8].y, sg_P[8].z);
        sg_d0 = min(sg_d0, sg_d18);
        vec3 sg_p19 = (p - sg_P[9].xyz);
        float sg_d20 = sdCappedCylinder(sg_p19, sg_P[11].w, sg_P[13].x);
        sg_d0 = min(sg_d0, sg_d20);
        float sg_d21 = sg_def_link(p, sg_P[18].y, sg_P[18].z, sg_P[19].xyz, sg_P[20].xyz);
        sg_d0 = min(sg_d0, sg_d21);
        float sg_d22 = sg_def_link(p, sg_P[18].w, sg_P[21].x, sg_P[22].xyz, sg_P[23].xyz);
        sg_d0 = min(sg_d0, sg_d22);
      }
    } else if (sg_n16 == sg_c13) {
      sg_c13 = 1e20;
      if (sg_n16 > sg_lazyFloor && sg_n16 > sg_lazy * sg_B[3].w) sg_d0 = min(sg_d0, sg_n16); else {
        float sg_d23 = sg_def_link(p, sg_P[21].y, sg_P[21].z, sg_P[24].xyz, sg_P[25].xyz);
        sg_d0 = min(sg_d0, sg_d23);
        float sg_d24 = sg_def_link(p, sg_P[21].w, sg_P[26].x, sg_P[27].xyz, sg_P[28].xyz);
        sg_d0 = min(sg_d0, sg_d24);
        float sg_d25 = sg_def_link(p, sg_P[26].y, sg_P[26].z, sg_P[29].xyz, sg_P[30].xyz);
        sg_d0 = min(sg_d0, sg_d25);
        float sg_d26 = sg_def_link(p, sg_P[26].w, sg_P[31].x, sg_P[32].xyz, sg_P[33].xyz);
        sg_d0 = min(sg_d0, sg_d26);
      }
    } else {
      sg_c14 = 1e20;
      if (sg_n16 > sg_lazyFloor && sg_n16 > sg_lazy * sg_B[5].w) sg_d0 = min(sg_d0, sg_n16); else {
        float sg_d27 = sg_def_link(p, sg_P[31].y, sg_P[31].z, sg_P[34].xyz, sg_P[35].xyz);
        sg_d0 = min(sg_d0, sg_d27);
        float sg_d28 = sg_def_link(p, sg_P[31].w, sg_P[36].x, sg_P[37].xyz, sg_P[38].xyz);
        sg_d0 = min(sg_d0, sg_d28);
        float sg_d29 = sg_def_link(p, sg_P[36].y, sg_P[36].z, sg_P[39].xyz, sg_P[40].xyz);
        sg_d0 = min(sg_d0, sg_d29);
        float sg_d30 = sg_def_link(p, sg_P[36].w, sg_P[41].x, sg_P[42].xyz, sg_P[43].xyz);
        sg_d0 = min(sg_d0, sg_d30);
      }
    }
  }
  return sg_d0;
}

SgMaterial sceneMaterial(vec3 p) {
  SgMaterial sg_m34 = SgMaterial(sg_P[0].xyz, sg_P[1].x, sg_P[1].y, sg_P[1].z, sg_P[2].xyz * sg_P[1].w);
  SgMaterial sg_m55 = SgMaterial(sg_P[6].xyz, sg_P[4].y, sg_P[4].z, sg_P[4].w, sg_P[7].xyz * sg_P[8].x);
  SgMaterial sg_m58 = SgMaterial(sg_P[10].xyz, sg_P[8].w, sg_P[11].x, sg_P[11].y, sg_P[12].xyz * sg_P[11].z);
  float sg_d31 = 1e10;
  SgMaterial sg_m32 = sg_defaultMaterial;
  float sg_d33 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  if (sg_d33 < sg_d31) { sg_d31 = sg_d33; sg_m32 = sg_m34; }
  float sg_d35;
  SgMaterial sg_m47 = sg_def_link_m(p, sg_P[41].y, sg_P[41].z, sg_P[44].xyz, sg_P[45].xyz, sg_d35);
  if (sg_d35 < sg_d31) { sg_d31 = sg_d35; sg_m32 = sg_m47; }
  float sg_c48 = sdBox(p - sg_B[0].xyz, sg_B[1].xyz) - sg_B[0].w;
  float sg_c49 = sdBox(p - sg_B[2].xyz, sg_B[3].xyz) - sg_B[2].w;
  float sg_c50 = sdBox(p - sg_B[4].xyz, sg_B[5].xyz) - sg_B[4].w;
  for (int sg_k51 = SG_ZERO; sg_k51 < 3; sg_k51++) {
    float sg_n52 = min(min(sg_c48, sg_c49), sg_c50);
    if (!(sg_n52 < sg_d31)) break;
    if (sg_n52 == sg_c48) {
      sg_c48 = 1e20;
      vec3 sg_p53 = (p - sg_P[5].xyz);
      float sg_d54 = sdCappedCylinder(sg_p53, sg_P[8].y, sg_P[8].z);
      if (sg_d54 < sg_d31) { sg_d31 = sg_d54; sg_m32 = sg_m55; }
      vec3 sg_p56 = (p - sg_P[9].xyz);
      float sg_d57 = sdCappedCylinder(sg_p56, sg_P[11].w, sg_P[13].x);
      if (sg_d57 < sg_d31) { sg_d31 = sg_d57; sg_m32 = sg_m58; }
      float sg_d59;
      SgMaterial sg_m60 = sg_def_link_m(p, sg_P[18].y, sg_P[18].z, sg_P[19].xyz, sg_P[20].xyz, sg_d59);
      if (sg_d59 < sg_d31) { sg_d31 = sg_d59; sg_m32 = sg_m60; }
      float sg_d61;
      SgMaterial sg_m62 = sg_def_link_m(p, sg_P[18].w, sg_P[21].x, sg_P[22].xyz, sg_P[23].xyz, sg_d61);
      if (sg_d61 < sg_d31) { sg_d31 = sg_d61; sg_m32 = sg_m62; }
    } else if (sg_n52 == sg_c49) {
      sg_c49 = 1e20;
      float sg_d63;
      SgMaterial sg_m64 = sg_def_link_m(p, sg_P[21].y, sg_P[21].z, sg_P[24].xyz, sg_P[25].xyz, sg_d63);
      if (sg_d63 < sg_d31) { sg_d31 = sg_d63; sg_m32 = sg_m64; }
      float sg_d65;
      SgMaterial sg_m66 = sg_def_link_m(p, sg_P[21].w, sg_P[26].x, sg_P[27].xyz, sg_P[28].xyz, sg_d65);
      if (sg_d65 < sg_d31) { sg_d31 = sg_d65; sg_m32 = sg_m66; }
      float sg_d67;
      SgMaterial sg_m68 = sg_def_link_m(p, sg_P[26].y, sg_P[26].z, sg_P[29].xyz, sg_P[30].xyz, sg_d67);
      if (sg_d67 < sg_d31) { sg_d31 = sg_d67; sg_m32 = sg_m68; }
      float sg_d69;
      SgMaterial sg_m70 = sg_def_link_m(p, sg_P[26].w, sg_P[31].x, sg_P[32].xyz, sg_P[33].xyz, sg_d69);
      if (sg_d69 < sg_d31) { sg_d31 = sg_d69; sg_m32 = sg_m70; }
    } else {
      sg_c50 = 1e20;
      float sg_d71;
      SgMaterial sg_m72 = sg_def_link_m(p, sg_P[31].y, sg_P[31].z, sg_P[34].xyz, sg_P[35].xyz, sg_d71);
      if (sg_d71 < sg_d31) { sg_d31 = sg_d71; sg_m32 = sg_m72; }
      float sg_d73;
      SgMaterial sg_m74 = sg_def_link_m(p, sg_P[31].w, sg_P[36].x, sg_P[37].xyz, sg_P[38].xyz, sg_d73);
      if (sg_d73 < sg_d31) { sg_d31 = sg_d73; sg_m32 = sg_m74; }
      float sg_d75;
      SgMaterial sg_m76 = sg_def_link_m(p, sg_P[36].y, sg_P[36].z, sg_P[39].xyz, sg_P[40].xyz, sg_d75);
      if (sg_d75 < sg_d31) { sg_d31 = sg_d75; sg_m32 = sg_m76; }
      float sg_d77;
      SgMaterial sg_m78 = sg_def_link_m(p, sg_P[36].w, sg_P[41].x, sg_P[42].xyz, sg_P[43].xyz, sg_d77);
      if (sg_d77 < sg_d31) { sg_d31 = sg_d77; sg_m32 = sg_m78; }
    }
  }
  return sg_m32;
}

float sdObjects(vec3 p) {
  float sg_d79 = 1e10;
  float sg_d80 = sg_def_link(p, sg_P[41].y, sg_P[41].z, sg_P[44].xyz, sg_P[45].xyz);
  sg_d79 = min(sg_d79, sg_d80);
  float sg_c81 = sdBox(p - sg_B[0].xyz, sg_B[1].xyz) - sg_B[0].w;
  float sg_c82 = sdBox(p - sg_B[2].xyz, sg_B[3].xyz) - sg_B[2].w;
  float sg_c83 = sdBox(p - sg_B[4].xyz, sg_B[5].xyz) - sg_B[4].w;
  for (int sg_k84 = SG_ZERO; sg_k84 < 3; sg_k84++) {
    float sg_n85 = min(min(sg_c81, sg_c82), sg_c83);
    if (!(sg_n85 < sg_d79)) break;
    if (sg_n85 == sg_c81) {
      sg_c81 = 1e20;
      if (sg_n85 > sg_lazyFloor && sg_n85 > sg_lazy * sg_B[1].w) sg_d79 = min(sg_d79, sg_n85); else {
        vec3 sg_p86 = (p - sg_P[5].xyz);
        float sg_d87 = sdCappedCylinder(sg_p86, sg_P[8].y, sg_P[8].z);
        sg_d79 = min(sg_d79, sg_d87);
        vec3 sg_p88 = (p - sg_P[9].xyz);
        float sg_d89 = sdCappedCylinder(sg_p88, sg_P[11].w, sg_P[13].x);
        sg_d79 = min(sg_d79, sg_d89);
        float sg_d90 = sg_def_link(p, sg_P[18].y, sg_P[18].z, sg_P[19].xyz, sg_P[20].xyz);
        sg_d79 = min(sg_d79, sg_d90);
        float sg_d91 = sg_def_link(p, sg_P[18].w, sg_P[21].x, sg_P[22].xyz, sg_P[23].xyz);
        sg_d79 = min(sg_d79, sg_d91);
      }
    } else if (sg_n85 == sg_c82) {
      sg_c82 = 1e20;
      if (sg_n85 > sg_lazyFloor && sg_n85 > sg_lazy * sg_B[3].w) sg_d79 = min(sg_d79, sg_n85); else {
        float sg_d92 = sg_def_link(p, sg_P[21].y, sg_P[21].z, sg_P[24].xyz, sg_P[25].xyz);
        sg_d79 = min(sg_d79, sg_d92);
        float sg_d93 = sg_def_link(p, sg_P[21].w, sg_P[26].x, sg_P[27].xyz, sg_P[28].xyz);
        sg_d79 = min(sg_d79, sg_d93);
        float sg_d94 = sg_def_link(p, sg_P[26].y, sg_P[26].z, sg_P[29].xyz, sg_P[30].xyz);
        sg_d79 = min(sg_d79, sg_d94);
        float sg_d95 = sg_def_link(p, sg_P[26].w, sg_P[31].x, sg_P[32].xyz, sg_P[33].xyz);
        sg_d79 = min(sg_d79, sg_d95);
      }
    } else {
      sg_c83 = 1e20;
      if (sg_n85 > sg_lazyFloor && sg_n85 > sg_lazy * sg_B[5].w) sg_d79 = min(sg_d79, sg_n85); else {
        float sg_d96 = sg_def_link(p, sg_P[31].y, sg_P[31].z, sg_P[34].xyz, sg_P[35].xyz);
        sg_d79 = min(sg_d79, sg_d96);
        float sg_d97 = sg_def_link(p, sg_P[31].w, sg_P[36].x, sg_P[37].xyz, sg_P[38].xyz);
        sg_d79 = min(sg_d79, sg_d97);
        float sg_d98 = sg_def_link(p, sg_P[36].y, sg_P[36].z, sg_P[39].xyz, sg_P[40].xyz);
        sg_d79 = min(sg_d79, sg_d98);
        float sg_d99 = sg_def_link(p, sg_P[36].w, sg_P[41].x, sg_P[42].xyz, sg_P[43].xyz);
        sg_d79 = min(sg_d79, sg_d99);
      }
    }
  }
  return sg_d79;
}

float sdGroundPlane(vec3 p) {
  float sg_d100 = sdPlane(p, sg_P[3].xyz, -(sg_P[4].x));
  return sg_d100;
}

vec4 sceneGround() {
  return vec4(normalize(sg_P[3].xyz), sg_P[4].x);
}
