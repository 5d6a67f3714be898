// csg-showcase, written by hand: a sphere smoothly joined to a box, a box hollowed by a sphere with a
// chamfer and a rounded join to a cylinder (a quarter mirror), three twisted bars, on a ground plane,
// seen and lit as sdfgraph's default render of packages/presets/scenes/csg-showcase.sdfgraph.json
// draws it. Shadertoy Image shader (mainImage); bench/reference/README.md says how it is checked.

const vec3 EYE = vec3(0.0, 3.6, 6.4);
const vec3 TARGET = vec3(0.0, 0.6, 0.0);
const float FOV = 50.0;                       // vertical, degrees
const vec3 LIGHT = normalize(vec3(0.5, 0.8, 0.33));
const vec3 SKY = vec3(0.1, 0.12, 0.15);       // background and fog colour
const vec3 RED = vec3(0.9, 0.3, 0.25);        // the sphere of the left shape
const vec3 YELLOW = vec3(0.95, 0.8, 0.3);     // its box
const vec3 BLUE = vec3(0.3, 0.6, 0.9);        // the middle shape, reflectivity MIRROR
const vec3 GREEN = vec3(0.35, 0.8, 0.45);     // the twisted bars
const vec3 GROUND_COLOR = vec3(0.55, 0.55, 0.58);
const float MIRROR = 0.25;
const float STEP = 0.8;                       // fraction of the distance stepped: the twist stretches space by up to 1.2 near the bars
const float EPS = 0.0005;
const float FAR = 100.0;

// Distance functions: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions), unless noted.
float sdBox(vec3 p, vec3 b) {
  vec3 q = abs(p) - b;
  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}

float sdCylinder(vec3 p, float halfHeight, float radius) {
  vec2 d = abs(vec2(length(p.xz), p.y)) - vec2(radius, halfHeight);
  return min(max(d.x, d.y), 0.0) + length(max(d, 0.0));
}

// Left: sphere and box joined by the quadratic smooth minimum, k 0.35 (Quilez, "Smooth minimum",
// iquilezles.org/articles/smin). Returns (distance, share of the sphere's colour).
vec2 sdLeft(vec3 p) {
  float sphere = length(p - vec3(-2.4, 1.1, 0.0)) - 0.6;
  float box = sdBox(p - vec3(-2.1, 0.6, 0.0), vec3(0.45));
  float h = clamp(0.5 + 0.5 * (box - sphere) / 0.35, 0.0, 1.0);
  return vec2(mix(box, sphere, h) - 0.35 * h * (1.0 - h), h);
}

// Middle: a box minus a sphere with a 0.08 chamfer, joined to a cylinder with a 0.12 fillet
// (hg_sdf, fOpDifferenceChamfer and fOpUnionRound, mercury.sexy/hg_sdf).
float sdMiddle(vec3 p) {
  vec3 q = p - vec3(0.0, 0.8, 0.0);
  float box = sdBox(q, vec3(0.6));
  float hole = -(length(q) - 0.78);
  float cut = max(max(box, hole), (box + hole + 0.08) * sqrt(0.5));
  float cylinder = sdCylinder(q - vec3(0.0, -0.6, 0.0), 0.5, 0.5);
  vec2 u = max(vec2(0.12 - cut, 0.12 - cylinder), 0.0);
  return max(0.12, min(cut, cylinder)) - length(u);
}

// Right: three bars 0.55 apart (limited repetition), each twisted about y by 2.2 radians per unit.
float sdBars(vec3 p) {
  vec3 q = p - vec3(2.4, 0.7, 0.0);
  q.x -= 0.55 * clamp(floor(q.x / 0.55 + 0.5), -1.0, 1.0);
  float c = cos(2.2 * q.y);
  float s = sin(2.2 * q.y);
  q = vec3(c * q.x + s * q.z, q.y, c * q.z - s * q.x);
  return sdBox(q, vec3(0.16, 0.7, 0.16));
}

float sdObjects(vec3 p) {
  return min(sdLeft(p).x, min(sdMiddle(p), sdBars(p)));
}

float map(vec3 p) {
  return min(p.y, sdObjects(p));
}

// The nearest object's colour and reflectivity at p.
vec4 material(vec3 p) {
  vec2 left = sdLeft(p);
  float middle = sdMiddle(p);
  float bars = sdBars(p);
  float ground = p.y;
  if (ground <= min(left.x, min(middle, bars))) return vec4(GROUND_COLOR, 0.0);
  if (bars <= min(left.x, middle)) return vec4(GREEN, 0.0);
  if (middle <= left.x) return vec4(BLUE, MIRROR);
  return vec4(mix(YELLOW, RED, left.y), 0.0);
}

// Sphere tracing (Hart 1994; paper 3.3), STEP of each distance, up to tEnd: the hit distance, or -1.
// A ray that runs out of steps is shaded where it stopped.
float trace(vec3 ro, vec3 rd, float tEnd) {
  float t = 0.0;
  for (int i = 0; i < 128; i++) {
    float d = sdObjects(ro + rd * t);
    if (abs(d) < EPS) return t;
    t += STEP * d;
    if (t > tEnd) return -1.0;
  }
  return t;
}

vec3 normalAt(vec3 p) {
  // Tetrahedral gradient, 4 evaluations: Quilez, "Normals for an SDF" (iquilezles.org/articles/normalsSDF).
  const vec2 k = vec2(1.0, -1.0);
  const float h = 0.00025;
  return normalize(k.xyy * map(p + k.xyy * h) + k.yyx * map(p + k.yyx * h) + k.yxy * map(p + k.yxy * h) + k.xxx * map(p + k.xxx * h));
}

float ambientOcclusion(vec3 p, vec3 n) {
  // Equation (3) of the paper (3.5.4): 1 - k sum_{i=1..5} 2^-i (i delta - f(p + n i delta)), k 3, delta 0.1.
  float sum = 0.0;
  for (int i = 1; i <= 5; i++) {
    float x = 0.1 * float(i);
    sum += exp2(-float(i)) * (x - map(p + n * x));
  }
  return clamp(1.0 - 3.0 * sum, 0.0, 1.0);
}

float softShadow(vec3 ro, vec3 rd) {
  // Soft shadow, min of k f / t along the ray to the light, k 16 (paper 3.5.6), with the closest
  // approach between two samples where their spheres cross (Aaltonen, in Quilez, "Soft shadows in
  // raymarched SDFs", iquilezles.org/articles/rmshadows). The ground is left out: the light is above
  // it, so its k f / t never falls below k * LIGHT.y > 1.
  float res = 1.0;
  float t = 0.002;
  float prev = 0.0;
  float step = 0.0;
  for (int i = 0; i < 64; i++) {
    float d = sdObjects(ro + rd * t);
    float y = step > 0.0 ? (d * d - prev * prev + step * step) / (2.0 * step) : -1.0;
    res = y > 0.0 && y < min(d, step) ? min(res, 16.0 * sqrt(d * d - y * y) / (t - y)) : min(res, 16.0 * d / t);
    if (res < 0.001 || t > 20.0) break;
    step = max(STEP * d, 0.005);
    prev = d;
    t += step;
  }
  return clamp(res, 0.0, 1.0);
}

vec3 light(vec3 base, vec3 p, vec3 n, vec3 rd) {
  // Equation (1) of the paper (3.5.1): k_a + k_d (l.n) + k_s (h.n)^32, shadowed direct terms, times AO.
  float diffuse = max(dot(n, LIGHT), 0.0);
  float shadow = diffuse > 0.0 ? softShadow(p + n * 0.002, LIGHT) : 1.0;
  float specular = diffuse > 0.0 ? pow(max(dot(n, normalize(LIGHT - rd)), 0.0), 32.0) : 0.0;
  vec3 c = base * (0.15 + shadow * 0.85 * diffuse) + shadow * 0.4 * specular;
  return c * ambientOcclusion(p, n);
}

// What a ray sees: xyz the nearest surface, lit; w its distance, -1 on a miss. p, n and mirror return
// the hit point, its normal and its reflectivity.
vec4 surface(vec3 ro, vec3 rd, out vec3 p, out vec3 n, out float mirror) {
  // The ground plane y = 0 is met where the ray crosses it; the objects are marched up to there.
  float tGround = rd.y < 0.0 ? -ro.y / rd.y : 1e20;
  float t = trace(ro, rd, min(tGround, FAR));
  mirror = 0.0;
  if (t < 0.0 && tGround > FAR) return vec4(SKY, -1.0);
  bool ground = t < 0.0;
  if (ground) t = tGround;
  p = ro + rd * t;
  n = ground ? vec3(0.0, 1.0, 0.0) : normalAt(p);
  if (!ground) p -= n * sdObjects(p);  // onto the surface the march stopped just short of
  vec4 m = material(p);
  mirror = m.a;
  return vec4(light(m.rgb, p, n, rd), t);
}

// Fog: the colour kept after distance t is exp(-0.05 t), the rest is the sky's (paper 3.5.3).
vec3 fog(vec4 seen) {
  return seen.w < 0.0 ? SKY : mix(SKY, seen.rgb, exp(-0.05 * seen.w));
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  // Pinhole camera (paper 3.3): a ray from the eye through the pixel.
  vec3 fw = normalize(TARGET - EYE);
  vec3 right = normalize(cross(fw, vec3(0.0, 1.0, 0.0)));
  vec3 up = cross(right, fw);
  vec2 uv = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
  vec3 rd = normalize(fw + tan(radians(FOV) * 0.5) * (uv.x * right + uv.y * up));

  vec3 p;
  vec3 n;
  float mirror;
  vec4 seen = surface(EYE, rd, p, n, mirror);
  // One mirror bounce (paper 3.5.2): a surface of reflectivity r shows (1 - r) of its colour and r of
  // what its mirror ray sees (fogged along that ray); the first segment's fog covers both.
  if (mirror > 0.0) {
    vec3 q;
    vec3 m;
    float ignored;
    vec3 mirrored = fog(surface(p + n * 0.002, reflect(rd, n), q, m, ignored));
    seen.rgb = mix(seen.rgb, mirrored, mirror);
  }
  fragColor = vec4(pow(fog(seen), vec3(1.0 / 2.2)), 1.0);  // display gamma 2.2
}
