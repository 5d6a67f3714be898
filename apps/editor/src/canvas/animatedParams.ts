import { sampleTrack, type Animation, type ParamValue } from '@sdfgraph/graph';

/** Whether any track of `animation` animates a param of node `nodeId` (only those cards follow the playhead). */
export function hasNodeTracks(animation: Animation | undefined, nodeId: string): boolean {
  return !!animation?.tracks.some((tr) => 'node' in tr.target && tr.target.node === nodeId);
}

/**
 * A node's params as they are at playhead time `t`: each param with a track takes the track's value there
 * (sampled as the inspector samples it, so card, inspector and view agree), the others keep their stored
 * value. Params the node lacks are never added; without a track for the node the same object comes back.
 */
export function animatedParams(
  animation: Animation | undefined,
  nodeId: string,
  params: Readonly<Record<string, ParamValue>>,
  t: number,
): Readonly<Record<string, ParamValue>> {
  let out: Record<string, ParamValue> | null = null;
  for (const track of animation?.tracks ?? []) {
    const target = track.target;
    if (!('node' in target) || target.node !== nodeId || !(target.param in params)) continue;
    out ??= { ...params };
    out[target.param] = sampleTrack(track, t);
  }
  return out ?? params;
}
