/**
 * Animation export (`@sdfgraph/renderer/video`): the frame range and each frame's scene (frames.ts),
 * the loop that renders them (renderAnimation.ts) and the WebCodecs + mediabunny encoder (videoSink.ts).
 * A subpath of its own so that pages that never export video do not load the muxer.
 */
export { frameTime, framesBetween, sceneAt, MAX_FPS, MAX_FRAMES, type FrameRange, type FrameScene } from './frames.js';
export { renderAnimation, type AnimationJob, type AnimationProgress } from './renderAnimation.js';
export {
  createVideoSink,
  videoCodecFor,
  videoSizeProblem,
  VIDEO_CODECS,
  type FrameSink,
  type VideoFormat,
} from './videoSink.js';
export type { VideoCodec } from 'mediabunny';
