import { useEditor, useSlice } from '../useEditor';
import { effectiveOptions } from './renderOptions';
import { gradientOf, heat, qualityRamp } from './modeLegend';

/**
 * What the colours mean in the steps and quality view modes: a small key in the viewport's
 * bottom-right corner, drawn from the shader's own colour maps. It never takes the pointer.
 */
export function ModeLegend() {
  const { docs } = useEditor();
  // Primitives, so that the store's selector result compares equal between edits.
  const mode = useSlice(docs, (s) => effectiveOptions(s.doc, {}).mode);
  const stepsRange = useSlice(docs, (s) => effectiveOptions(s.doc, {}).stepsRange);
  if (mode === 'steps') {
    const top = Math.round(stepsRange);
    return (
      <div className="sg-mode-legend" role="group" aria-label="Steps mode legend" data-testid="mode-legend">
        <div className="sg-mode-legend-title">March steps per pixel</div>
        <div className="sg-mode-legend-bar" style={{ background: gradientOf(heat) }} />
        <div className="sg-mode-legend-scale">
          <span>0</span>
          <span>{Math.round(top / 2)}</span>
          <span>{top}</span>
        </div>
        <div className="sg-mode-legend-note">
          Blue: few steps; red: {top} (the Steps legend option); white: more. Hot spots are where rays crawl, near edges
          and thin features.
        </div>
      </div>
    );
  }
  if (mode === 'quality') {
    return (
      <div className="sg-mode-legend" role="group" aria-label="Quality mode legend" data-testid="mode-legend">
        <div className="sg-mode-legend-title">Distance quality | |∇f| − 1 |</div>
        <div className="sg-mode-legend-bar" style={{ background: gradientOf(qualityRamp) }} />
        <div className="sg-mode-legend-scale">
          <span>0</span>
          <span>0.5</span>
          <span>≥ 1</span>
        </div>
        <div className="sg-mode-legend-note">
          Green: an exact distance; yellow: off by a quarter; red: off by its own size or more, so the march may
          overshoot or crawl. Dark: no surface.
        </div>
      </div>
    );
  }
  return null;
}
