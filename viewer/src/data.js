// The page's data: the JSON in <script id="apfstar-data">, written by src/viewer/view_page.cpp
// (docs/viewer.md documents it), with the defaults the rest of the page relies on.
import { $ } from './dom.js';

/** The influence distance d_o (m) when the data does not give one: the planners' default. */
const DEFAULT_INFLUENCE_M = 0.15;

/** The parsed data, and the robot, the flat [x, y, z, r, ...] obstacles and d_o (m) from it. */
export function loadSceneData() {
  const data = JSON.parse($('apfstar-data').textContent);
  return {
    data,
    robot: data.robot,
    obstacles: data.obstacles || [],
    influence: data.influence_m || DEFAULT_INFLUENCE_M,
  };
}

/** A Float32Array from base64 (little-endian float32, as the workspace points are written). */
export function decodeFloat32(base64) {
  const bin = atob(base64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return new Float32Array(bytes.buffer, 0, Math.floor(bytes.length / 4));
}
