import {
  normalizeOptions,
  optionsFromSettings,
  RENDER_OPTION_TABLE,
  type OptionDescription,
  type RenderOptions,
} from '@sdfgraph/renderer';
import type { SceneDocument } from '@sdfgraph/graph';

/**
 * Options of the renderer table's `renderer` group (progressive frames, adaptive resolution, pixel
 * ratio, controls) are viewer preferences kept per browser; every other option is part of the
 * scene's look and saved in the document's `render` block.
 */
export function isViewerOption(d: OptionDescription): boolean {
  return d.group === 'renderer';
}

/** The options the renderer should use for a document and this browser's viewer preferences. */
export function effectiveOptions(doc: SceneDocument, viewer: Record<string, unknown>): RenderOptions {
  const scene = optionsFromSettings(doc.render).options as Record<string, unknown>;
  const partial: Record<string, unknown> = {};
  for (const d of RENDER_OPTION_TABLE) {
    const v = isViewerOption(d) ? viewer[d.key] : scene[d.key];
    if (v !== undefined) partial[d.key] = v;
  }
  return normalizeOptions(partial as Partial<RenderOptions>);
}

/**
 * What safe mode draws with (after the page died while drawing): few march steps, no effects, no
 * extra samples, at most half resolution, one frame at a time. The scene's own settings are kept.
 */
export function safeOptions(o: RenderOptions): RenderOptions {
  return normalizeOptions(
    {
      maxSteps: Math.min(o.maxSteps, 64),
      maxStepsCap: 64,
      shadows: false,
      aoStrength: 0,
      sssStrength: 0,
      glowStrength: 0,
      fogDensity: 0,
      reflectionBounces: 0,
      aaSamples: 1,
      aperture: 0,
      accumulate: false,
      adaptiveResolution: true,
      pixelRatio: Math.min(o.pixelRatio, 0.5),
    },
    o,
  );
}

/** The options the live viewport draws with: the document's and the viewer's, or safe ones. */
export function viewOptions(doc: SceneDocument, viewer: Record<string, unknown>, safeMode: boolean): RenderOptions {
  const o = effectiveOptions(doc, viewer);
  return safeMode ? safeOptions(o) : o;
}
