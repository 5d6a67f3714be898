/**
 * [sin x, cos x] by the same reduction and polynomials as shaders/lib/util/polySinCos.glsl (Moshier, Cephes
 * sinf.c/cosf.c), so that CPU and GPU agree to float32 rounding. GLSL leaves the precision of the built-in sin/cos
 * to the implementation: Chromium's SwiftShader is off by ~2e-4, far outside the 1e-4 the differential test allows.
 */
export function polySinCos(x: number): [number, number] {
  const k = Math.floor(x * 0.6366197723675814 + 0.5);
  const r = x - k * 1.5703125 - k * 4.837512969970703e-4 - k * 7.549789954891882e-8;
  const z = r * r;
  const s = r + r * z * (-1.6666654611e-1 + z * (8.3321608736e-3 + z * -1.9515295891e-4));
  const c = 1 - 0.5 * z + z * z * (4.166664568298827e-2 + z * (-1.388731625493765e-3 + z * 2.443315711809948e-5));
  const q = k - 4 * Math.floor(k * 0.25);
  if (q < 0.5) return [s, c];
  if (q < 1.5) return [c, -s];
  if (q < 2.5) return [-s, -c];
  return [-c, s];
}
