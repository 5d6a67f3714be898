/**
 * The GLSL of the GPU field sampler (gpuSampler.ts). One full-screen triangle; each fragment computes
 * LANES neighbouring x samples of one grid row and writes them as RGBA, so a readback of RGBA floats
 * (the one float readback WebGL2 guarantees) carries no unused channels.
 */

/** Samples per pixel: the four channels of an RGBA32F target. */
export const LANES = 4;

/** A triangle that covers the viewport (vertex ids 0..2, no buffers). */
export const FIELD_VERTEX_SHADER = `#version 300 es
void main() {
  vec2 v = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(v * 2.0 - 1.0, 0.0, 1.0);
}
`;

/**
 * The fragment shader around a scene's GLSL: pixel (i, r) holds the field at grid x = LANES * i + k
 * (k = channel), y = r mod ny, z = z0 + r / ny, the point sg_gridOrigin + sg_gridStep * (x, y, z).
 * `objectsOnly` samples sdObjects (the scene less its split-off ground plane) instead of sdScene.
 */
export function fieldFragmentShader(sceneCode: string, objectsOnly: boolean): string {
  return `${prelude(sceneCode, objectsOnly)}
uniform vec3 sg_gridOrigin;
uniform float sg_gridStep;
// nx, ny, and the first slice of this draw.
uniform ivec3 sg_grid;
void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  int y = px.y % sg_grid.y;
  int z = sg_grid.z + px.y / sg_grid.y;
  float v[${LANES}];
  for (int k = 0; k < sg_lanes; k++) {
    vec3 index = vec3(float(px.x * ${LANES} + k), float(y), float(z));
    v[k] = sg_field(sg_gridOrigin + sg_gridStep * index);
  }
  sg_fieldOut = vec4(v[0], v[1], v[2], v[3]);
}
`;
}

/** Points a row of the point texture holds (and LANES times the pixels of an output row): 2048, the least MAX_TEXTURE_SIZE WebGL2 allows. */
export const POINTS_PER_ROW = 2048;

/**
 * The fragment shader for scattered points: texel (i, r) of sg_points holds point r * POINTS_PER_ROW
 * + i (xyz); pixel (j, r) of the output holds the field at the LANES points from texel LANES * j on.
 */
export function pointsFragmentShader(sceneCode: string, objectsOnly: boolean): string {
  return `${prelude(sceneCode, objectsOnly)}
uniform highp sampler2D sg_points;
void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  float v[${LANES}];
  for (int k = 0; k < sg_lanes; k++) {
    v[k] = sg_field(texelFetch(sg_points, ivec2(px.x * ${LANES} + k, px.y), 0).xyz);
  }
  sg_fieldOut = vec4(v[0], v[1], v[2], v[3]);
}
`;
}

/** What both shaders start with: the output, the lane count, the scene and the field it samples. */
function prelude(sceneCode: string, objectsOnly: boolean): string {
  return `#version 300 es
precision highp float;
precision highp int;
out vec4 sg_fieldOut;
// Always ${LANES}; a uniform so that the driver keeps the lane loop a loop (one copy of the scene).
uniform int sg_lanes;
${sceneCode}
float sg_field(vec3 p) {
  return ${objectsOnly ? 'sdObjects' : 'sdScene'}(p);
}`;
}
