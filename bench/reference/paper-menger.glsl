// paper-menger, written by hand: the Menger sponge (4 levels) on a ground plane, seen and lit as
// sdfgraph's default render of packages/presets/scenes/paper-menger.sdfgraph.json draws it.
// Shadertoy Image shader (mainImage); bench/reference/README.md says how it is checked.

const vec3 EYE = vec3(2.9, 3.6, 3.7);
const vec3 TARGET = vec3(0.0, 0.8, 0.0);
const float FOV = 45.0;                       // vertical, degrees
const vec3 LIGHT = normalize(vec3(0.5, 0.8, 0.33));
const vec3 SKY = vec3(0.1, 0.12, 0.15);       // background and fog colour
const vec3 SPONGE_COLOR = vec3(0.85, 0.78, 0.62);
const vec3 GROUND_COLOR = vec3(0.55, 0.55, 0.58);
const vec3 CENTRE = vec3(0.0, 1.0, 0.0);      // the sponge is the cube [-1, 1]^3 moved up by 1
const float BOUND = 1.7321;                   // its bounding sphere: the cube's half diagonal
const float EPS = 0.0005;
const float FAR = 100.0;

float sdBox(vec3 p, vec3 b) {
  // Exact box distance: Quilez, "Distance functions" (iquilezles.org/articles/distfunctions).
  vec3 q = abs(p) - b;
  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}

float sdSponge(vec3 p) {
  // Menger sponge: the cube minus, at each scale, the cross of three square bars through every
  // cell (Quilez, "Menger fractal", iquilezles.org/articles/menger).
  p -= CENTRE;
  float d = sdBox(p, vec3(1.0));
  float scale = 1.0;
  for (int level = 0; level < 4; level++) {
    vec3 cell = mod(p * scale, 2.0) - 1.0;
    scale *= 3.0;
    vec3 r = abs(1.0 - 3.0 * abs(cell));
    float bars = min(max(r.x, r.y), min(max(r.y, r.z), max(r.z, r.x)));
    d = max(d, (bars - 1.0) / scale);
  }
  return d;
}

float map(vec3 p) {
  return min(p.y, sdSponge(p));
}

vec2 sphereHit(vec3 ro, vec3 rd, vec3 c, float r) {
  // Ray-sphere entry and exit: Quilez, "Intersectors" (iquilezles.org/articles/intersectors).
  vec3 oc = ro - c;
  float b = dot(oc, rd);
  float h = b * b - dot(oc, oc) + r * r;
  if (h < 0.0) return vec2(-1.0);
  h = sqrt(h);
  return vec2(-b - h, -b + h);
}

// Sphere tracing (Hart 1994; paper 3.3) of the sponge inside its bounding sphere (paper 3.3.3), up to
// tEnd: the hit distance, or -1. A ray that runs out of steps is shaded where it stopped.
float traceSponge(vec3 ro, vec3 rd, float tEnd) {
  vec2 span = sphereHit(ro, rd, CENTRE, BOUND + 0.01);
  if (span.y < 0.0 || span.x > tEnd) return -1.0;
  float t = max(span.x, 0.0);
  float tLeave = min(span.y, tEnd);
  for (int i = 0; i < 128; i++) {
    float d = sdSponge(ro + rd * t);
    if (d < EPS) return t;
    t += d;
    if (t > tLeave) return -1.0;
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
  // it, so its k f / t never falls below k * LIGHT.y > 1. Past the point where k times the distance
  // to the bounding sphere exceeds res * t, nothing further can darken (that ratio only grows).
  float boundR = max(BOUND, length(ro - CENTRE));
  float res = 1.0;
  float t = 0.002;
  float prev = 0.0;
  float step = 0.0;
  for (int i = 0; i < 64; i++) {
    vec3 p = ro + rd * t;
    float d = sdSponge(p);
    float y = step > 0.0 ? (d * d - prev * prev + step * step) / (2.0 * step) : -1.0;
    res = y > 0.0 && y < min(d, step) ? min(res, 16.0 * sqrt(d * d - y * y) / (t - y)) : min(res, 16.0 * d / t);
    if (res < 0.001 || t > 20.0 || 16.0 * (length(p - CENTRE) - boundR) >= res * t) break;
    step = max(d, 0.005);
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

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  // Pinhole camera (paper 3.3): a ray from the eye through the pixel.
  vec3 fw = normalize(TARGET - EYE);
  vec3 right = normalize(cross(fw, vec3(0.0, 1.0, 0.0)));
  vec3 up = cross(right, fw);
  vec2 uv = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
  vec3 rd = normalize(fw + tan(radians(FOV) * 0.5) * (uv.x * right + uv.y * up));

  // The ground plane y = 0 is met where the ray crosses it; the sponge is marched up to there.
  float tGround = rd.y < 0.0 ? -EYE.y / rd.y : 1e20;
  float t = traceSponge(EYE, rd, min(tGround, FAR));
  vec3 color = SKY;
  if (t > 0.0 || tGround <= FAR) {
    bool ground = t < 0.0;
    if (ground) t = tGround;
    vec3 p = EYE + rd * t;
    vec3 n = ground ? vec3(0.0, 1.0, 0.0) : normalAt(p);
    if (!ground) p -= n * sdSponge(p);  // onto the surface the march stopped just short of
    vec3 c = light(ground ? GROUND_COLOR : SPONGE_COLOR, p, n, rd);
    // Fog, exp(-density x), density 0.05 (paper 3.5.3).
    color = mix(SKY, c, exp(-0.05 * t));
  }
  fragColor = vec4(pow(color, vec3(1.0 / 2.2)), 1.0);  // display gamma 2.2
}
