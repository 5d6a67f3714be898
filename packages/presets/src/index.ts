import type { SceneDocument } from '@sdfgraph/graph';
import { hangingChain } from './scenes/chain.js';
import { csgShowcase } from './scenes/csgShowcase.js';
import { gyroidBall } from './scenes/gyroid.js';
import { mandelbox, mandelbulb, quaternionJulia, sierpinski } from './scenes/fractalScenes.js';
import { mengerSponge, torusKnot, uShape } from './scenes/paperScenes.js';
import { roundBoxField } from './scenes/roundBoxField.js';

/** One preset scene for the gallery, the CLI and the tests. */
export interface Preset {
  /** Stable id, also the file name under packages/presets/scenes/. */
  id: string;
  title: string;
  description: string;
  /** True for the four scenes of the paper's Figure 1. */
  paper: boolean;
  document: SceneDocument;
}

const preset = (id: string, title: string, description: string, paper: boolean, document: SceneDocument): Preset => ({
  id,
  title,
  description,
  paper,
  document,
});

/** Every preset, paper scenes first. */
export const PRESETS: readonly Preset[] = [
  preset('paper-menger', 'Menger sponge', "The paper's Menger sponge over a ground plane.", true, mengerSponge()),
  preset(
    'paper-round-boxes',
    'Round boxes',
    "The paper's infinite plane of round boxes (infinite repetition; unbounded).",
    true,
    roundBoxField(),
  ),
  preset('paper-u-shape', 'U-shape', "The paper's U-shape: a tube bent into a U.", true, uShape()),
  preset(
    'paper-knot',
    'Knot',
    "The paper's torus knot with a displacement function, spinning with time.",
    true,
    torusKnot(),
  ),
  preset('mandelbulb', 'Mandelbulb', 'A power-8 Mandelbulb.', false, mandelbulb()),
  preset('mandelbox', 'Mandelbox', 'A scale -2 Mandelbox, seen from above a corner.', false, mandelbox()),
  preset('julia', 'Quaternion Julia', 'A connected quaternion Julia set.', false, quaternionJulia()),
  preset('sierpinski', 'Sierpinski tetrahedron', 'A Sierpinski tetrahedron from folds.', false, sierpinski()),
  preset(
    'csg-showcase',
    'CSG showcase',
    'Smooth union, chamfered subtraction, round fillet, limited repetition and twist.',
    false,
    csgShowcase(),
  ),
  preset(
    'hanging-chain',
    'Hanging chain',
    'Eleven instances of one "Chain link" definition hanging between two posts: edit the link once, every link follows.',
    false,
    hangingChain(),
  ),
  preset(
    'gyroid-ball',
    'Gyroid ball',
    'A gyroid sheet written as a custom GLSL node, intersected with a sphere.',
    false,
    gyroidBall(),
  ),
];

/** The scene the editor opens with on a first visit. */
export const DEFAULT_PRESET_ID = 'csg-showcase';

/** Looks a preset up by id. */
export function getPreset(id: string): Preset | undefined {
  return PRESETS.find((p) => p.id === id);
}
