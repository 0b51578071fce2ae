// The 3-D stage: the WebGL renderer, the scene, a camera framing the robot's reach with orbit
// controls, the lights, the floor grid and the base frame's labelled axes.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { $ } from './dom.js';

/** The WebGL renderer's name ('' when unknown), from a throwaway context. */
function probeRenderer() {
  try {
    const gl = document.createElement('canvas').getContext('webgl2') || document.createElement('canvas').getContext('webgl');
    if (!gl) return '';
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : String(gl.getParameter(gl.RENDERER));
    const lose = gl.getExtension('WEBGL_lose_context');
    if (lose) lose.loseContext();
    return name;
  } catch {
    return '';
  }
}

/**
 * The renderer, its name and whether it antialiases. Throws when the browser has no WebGL.
 * On a software rasterizer (no GPU: SwiftShader, llvmpipe) multisampling costs most of the
 * frame, so it is left off there; the resolution also adapts while moving (render_loop.js).
 */
export function createRenderer() {
  const name = probeRenderer();
  const software = /swiftshader|llvmpipe|softpipe|software/i.test(name);
  const renderer = new THREE.WebGLRenderer({ antialias: !software });
  return { renderer, name, antialias: !software };
}

function textSprite(text, color) {
  const canvas = document.createElement('canvas');
  canvas.width = 64;
  canvas.height = 64;
  const ctx = canvas.getContext('2d');
  ctx.fillStyle = color;
  ctx.font = 'bold 44px sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, 32, 34);
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas), depthTest: false }));
  sprite.scale.set(0.05, 0.05, 0.05);
  return sprite;
}

/** The floor (z = 0) and the base frame's axes with x, y, z labels. */
function addFloorAndAxes(scene, reach) {
  const gridSize = Math.ceil(2.6 * reach * 10) / 10;
  const grid = new THREE.GridHelper(gridSize, Math.round(gridSize / 0.1), '#9ca3af', '#d1d5db');
  grid.rotation.x = Math.PI / 2;
  scene.add(grid);
  const axisLength = Math.max(0.2, 0.55 * reach);
  const axes = new THREE.AxesHelper(axisLength);
  axes.setColors('#d62728', '#2ca02c', '#1f3fbf');
  scene.add(axes);
  const lab = 1.08 * axisLength;
  [['x', [lab, 0, 0], '#d62728'], ['y', [0, lab, 0], '#2ca02c'], ['z', [0, 0, lab], '#1f3fbf']].forEach(([t, p, c]) => {
    const s = textSprite(t, c);
    s.position.set(...p);
    scene.add(s);
  });
}

/**
 * The stage around a renderer from createRenderer(): the canvas placed in #view, the scene with
 * its lights, floor and axes, and the camera (with `home`, its starting place, for the 'r' key),
 * framing the robot where robotBase (the page data's robot_base, or null) puts it in the cell.
 */
export function createStage(gl, robot, robotBase = null) {
  const { renderer } = gl;
  const fullRatio = Math.min(window.devicePixelRatio || 1, 2);
  renderer.setPixelRatio(fullRatio);
  const view = $('view');
  view.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.background = new THREE.Color('#f3f4f6');
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 50);
  camera.up.set(0, 0, 1);
  // Frame the reachable sphere around the shoulder (and the obstacles near it).
  const reach = robot.scene_radius_m || 1;
  const center = new THREE.Vector3(...(robot.scene_center_m || [0, 0, 0]));
  if (robotBase) {
    // The robot's reach where its base stands in the cell.
    const [w, x, y, z] = robotBase.orientation;
    center.applyQuaternion(new THREE.Quaternion(x, y, z, w)).add(new THREE.Vector3(...robotBase.position));
  }
  const distance = (0.9 * reach) / Math.tan(THREE.MathUtils.degToRad(20));
  const home = {
    position: center.clone().add(new THREE.Vector3(1, 0.78, 0.55).normalize().multiplyScalar(distance)),
    target: center.clone().add(new THREE.Vector3(0, 0, -0.15 * reach)),
  };
  camera.position.copy(home.position);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(home.target);
  controls.update();

  scene.add(new THREE.HemisphereLight('#ffffff', '#9a9a9a', 2.2));
  const sun = new THREE.DirectionalLight('#ffffff', 1.6);
  sun.position.set(2, 1.5, 3);
  scene.add(sun);
  addFloorAndAxes(scene, reach);

  return {
    renderer, view, scene, camera, controls, home, fullRatio, rendererName: gl.name, antialias: gl.antialias,
  };
}
