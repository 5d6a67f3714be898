import type { Page } from '@playwright/test';

/** One scene to evaluate on the GPU at a list of points. */
export interface GpuCase {
  name: string;
  sceneCode: string;
  params: number[];
  bounds: number[];
  paramVec4Count: number;
  boundVec4Count: number;
  time: number;
  points: [number, number, number][];
  /**
   * Which material fields come back after the distance (MATERIAL_CHANNELS): the colour (default), the
   * surface (roughness, metalness, reflectivity) or the emission.
   */
  channel?: MaterialChannel;
}

/** The material fields a case reads back, as GLSL on `sceneMaterial(p)` and as MaterialValue indices on the CPU. */
export const MATERIAL_CHANNELS = {
  color: { glsl: 'm.color', cpu: [0, 1, 2] },
  surface: { glsl: 'vec3(m.roughness, m.metalness, m.reflectivity)', cpu: [4, 5, 3] },
  emission: { glsl: 'm.emission', cpu: [6, 7, 8] },
} as const;
export type MaterialChannel = keyof typeof MATERIAL_CHANNELS;

/** Per case: a compile error, or for each point [distance, r, g, b] as computed by real GLSL ES 3.00. */
export type GpuResult = { name: string; error: string } | { name: string; values: [number, number, number, number][] };

/**
 * Evaluates `sdScene` and `sceneMaterial` in Chromium's WebGL2 (float render target, read back as
 * float32), one shader per case. Used by the CPU/GPU differential tests.
 */
export async function evaluateOnGpu(page: Page, cases: GpuCase[]): Promise<GpuResult[]> {
  const withGlsl = cases.map((c) => ({ ...c, fields: MATERIAL_CHANNELS[c.channel ?? 'color'].glsl }));
  return page.evaluate((cases) => {
    const canvas = document.createElement('canvas');
    const gl = canvas.getContext('webgl2');
    if (!gl) throw new Error('WebGL2 is not available');
    if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('EXT_color_buffer_float is not available');
    const vs =
      '#version 300 es\nvoid main() { vec2 v = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)); gl_Position = vec4(v * 2.0 - 1.0, 0.0, 1.0); }\n';
    const compile = (type: number, src: string) => {
      const s = gl.createShader(type)!;
      gl.shaderSource(s, src);
      gl.compileShader(s);
      if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s) ?? 'compile failed');
      return s;
    };
    const out: GpuResult[] = [];
    for (const c of cases) {
      try {
        const n = c.points.length;
        const fs =
          `#version 300 es\nprecision highp float;\nprecision highp sampler2D;\nuniform sampler2D sg_points;\nout ` +
          `vec4 sg_out;\n${c.sceneCode}\nvoid main() {\n  vec3 p = texelFetch(sg_points, ` +
          `ivec2(int(gl_FragCoord.x), 0), 0).xyz;\n  SgMaterial m = sceneMaterial(p);\n  sg_out = vec4(sdScene(p), ${c.fields});\n}\n`;
        const prog = gl.createProgram()!;
        gl.attachShader(prog, compile(gl.VERTEX_SHADER, vs));
        gl.attachShader(prog, compile(gl.FRAGMENT_SHADER, fs));
        gl.linkProgram(prog);
        if (!gl.getProgramParameter(prog, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(prog) ?? 'link failed');
        gl.useProgram(prog);
        const pts = new Float32Array(n * 4);
        c.points.forEach((p, i) => pts.set([p[0], p[1], p[2], 0], i * 4));
        const tex = gl.createTexture();
        gl.activeTexture(gl.TEXTURE0);
        gl.bindTexture(gl.TEXTURE_2D, tex);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, n, 1, 0, gl.RGBA, gl.FLOAT, pts);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
        gl.uniform1i(gl.getUniformLocation(prog, 'sg_points'), 0);
        const pl = gl.getUniformLocation(prog, 'sg_P[0]');
        if (pl) gl.uniform4fv(pl, new Float32Array(c.params));
        const bl = gl.getUniformLocation(prog, 'sg_B[0]');
        if (bl) gl.uniform4fv(bl, new Float32Array(c.bounds));
        const tl = gl.getUniformLocation(prog, 'sg_time');
        if (tl) gl.uniform1f(tl, c.time);
        const target = gl.createTexture();
        gl.bindTexture(gl.TEXTURE_2D, target);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, n, 1, 0, gl.RGBA, gl.FLOAT, null);
        const fb = gl.createFramebuffer();
        gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
        gl.bindTexture(gl.TEXTURE_2D, tex);
        gl.viewport(0, 0, n, 1);
        gl.drawArrays(gl.TRIANGLES, 0, 3);
        const px = new Float32Array(n * 4);
        gl.readPixels(0, 0, n, 1, gl.RGBA, gl.FLOAT, px);
        const values: [number, number, number, number][] = [];
        for (let i = 0; i < n; i++) values.push([px[i * 4], px[i * 4 + 1], px[i * 4 + 2], px[i * 4 + 3]]);
        out.push({ name: c.name, values });
        gl.deleteFramebuffer(fb);
        gl.deleteTexture(tex);
        gl.deleteTexture(target);
        gl.deleteProgram(prog);
      } catch (e) {
        out.push({ name: c.name, error: String((e as Error).message ?? e) });
      }
    }
    return out;
  }, withGlsl);
}

/** True when GPU and CPU agree: 1e-4 relative, or absolute when |value| < 1. */
export function agrees(gpu: number, cpu: number, tol = 1e-4): boolean {
  if (Math.abs(cpu) >= 1e9 && Math.abs(gpu) >= 1e9) return true;
  return Math.abs(gpu - cpu) <= tol * Math.max(1, Math.abs(cpu));
}
