// The workspace page's point cloud (the paper's Fig. 6): sampled flange positions colored by
// height.
import * as THREE from 'three';
import { decodeFloat32 } from './data.js';

/** Viridis-like colormap, t in [0, 1]. */
function heightColor(t, out) {
  const stops = [
    [0.267, 0.005, 0.329],
    [0.229, 0.322, 0.546],
    [0.128, 0.567, 0.551],
    [0.369, 0.789, 0.383],
    [0.993, 0.906, 0.144],
  ];
  const x = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
  const i = Math.min(Math.floor(x), stops.length - 2);
  const f = x - i;
  for (let k = 0; k < 3; ++k) out[k] = stops[i][k] + f * (stops[i + 1][k] - stops[i][k]);
  return out;
}

/** The legend's swatch for heightColor, low to high. */
export const HEIGHT_RAMP = 'linear-gradient(90deg,#440154,#3a528b,#20908d,#5ec962,#fde725)';

/** The cloud of the data's `points` ({count, total, base64}) added to the scene. */
export function addPointCloud(scene, points) {
  const p = decodeFloat32(points.base64);
  const colors = new Float32Array(p.length);
  let zmin = Infinity;
  let zmax = -Infinity;
  for (let i = 2; i < p.length; i += 3) {
    zmin = Math.min(zmin, p[i]);
    zmax = Math.max(zmax, p[i]);
  }
  const c = [0, 0, 0];
  for (let i = 0; i < p.length; i += 3) {
    heightColor((p[i + 2] - zmin) / Math.max(zmax - zmin, 1e-9), c);
    colors[i] = c[0];
    colors[i + 1] = c[1];
    colors[i + 2] = c[2];
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(p, 3));
  g.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  const cloud = new THREE.Points(g, new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true }));
  scene.add(cloud);
  return cloud;
}

/** The subtitle's note on how many of the sampled positions are shown. */
export function describePoints(points) {
  return `${points.count.toLocaleString('en')} flange positions shown` +
    (points.total > points.count ? ` (an even subset of ${points.total.toLocaleString('en')} samples)` : '');
}
