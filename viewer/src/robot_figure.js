// The robot in the scene: its fixed base column once, and figures of its moving capsules, joint
// frames and skeleton that take any configuration, their links colored by clearance.
import * as THREE from 'three';
import { dhFrames, capsulesAt, capsuleClearances } from './kinematics.js';
import { BASE, DANGER } from './palette.js';

const DANGER_COLOR = new THREE.Color(DANGER);
const CAPSULE_AXIS = new THREE.Vector3(0, 1, 0); // three.js builds capsules along y

function capsuleGeometry(c) {
  const len = Math.hypot(c.to[0] - c.from[0], c.to[1] - c.from[1], c.to[2] - c.from[2]);
  return { geometry: new THREE.CapsuleGeometry(c.radius, len, 6, 20), len };
}

/** The base column (the capsules that do not move), once for the scene. */
export function addBaseColumn(scene, robot) {
  robot.capsules.forEach((c) => {
    if (c.moving) return;
    const { geometry, len } = capsuleGeometry(c);
    const mesh = new THREE.Mesh(geometry, new THREE.MeshPhongMaterial({ color: BASE }));
    const a = new THREE.Vector3(...c.from);
    const b = new THREE.Vector3(...c.to);
    mesh.position.copy(a).add(b).multiplyScalar(0.5);
    if (len > 0) mesh.quaternion.setFromUnitVectors(CAPSULE_AXIS, b.clone().sub(a).normalize());
    scene.add(mesh);
  });
}

/** A robot drawn as its moving capsules, its joint frames and a line through the frame origins. */
export class RobotFigure {
  constructor(robot, color, { ghost = false } = {}) {
    this.robot = robot;
    this.color = new THREE.Color(color);
    this.group = new THREE.Group();
    this.links = [];
    this.ghost = ghost;
    robot.capsules.forEach((c, i) => {
      if (!c.moving) return;
      const { geometry } = capsuleGeometry(c);
      const material = ghost
        ? new THREE.MeshBasicMaterial({ color, transparent: true, opacity: 0.16, depthWrite: false })
        : new THREE.MeshPhongMaterial({ color, shininess: 40 });
      const mesh = new THREE.Mesh(geometry, material);
      mesh.userData = { capsule: i, name: c.name };
      this.group.add(mesh);
      this.links.push(mesh);
    });
    this.frames = [];
    if (!ghost) {
      for (let i = 1; i <= robot.joints.length; ++i) {
        const axes = new THREE.AxesHelper(0.11);
        axes.matrixAutoUpdate = false;
        this.group.add(axes);
        this.frames.push(axes);
      }
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * (robot.joints.length + 1)), 3));
      this.skeleton = new THREE.Line(g, new THREE.LineBasicMaterial({ color: '#333333' }));
      this.skeleton.frustumCulled = false;
      this.group.add(this.skeleton);
    }
    this.linkColors = this.links.map(() => '#' + this.color.getHexString());
  }
  /** Places every capsule and frame at configuration q; colors links by clearance (m). */
  pose(q, obstacles, influence) {
    const frames = dhFrames(this.robot, q);
    const caps = capsulesAt(this.robot, frames);
    const clear = this.ghost ? null : capsuleClearances(this.robot, caps, obstacles);
    for (const mesh of this.links) {
      const c = caps[mesh.userData.capsule];
      const a = new THREE.Vector3(...c.a);
      const b = new THREE.Vector3(...c.b);
      const dir = b.clone().sub(a);
      mesh.position.copy(a).add(b).multiplyScalar(0.5);
      if (dir.lengthSq() > 0) mesh.quaternion.setFromUnitVectors(CAPSULE_AXIS, dir.normalize());
    }
    let minClear = Infinity;
    if (clear) {
      this.links.forEach((mesh, k) => {
        const d = clear[mesh.userData.capsule];
        if (d < minClear) minClear = d;
        const t = influence > 0 ? Math.min(Math.max(d / influence, 0), 1) : 1;
        const color = d <= 0 ? DANGER_COLOR.clone() : DANGER_COLOR.clone().lerp(this.color, t);
        mesh.material.color.copy(color);
        mesh.material.emissive.set(d <= 0 ? '#550000' : '#000000');
        this.linkColors[k] = '#' + color.getHexString();
      });
      const m = new THREE.Matrix4();
      frames.slice(1).forEach((f, i) => {
        m.set(f.x[0], f.y[0], f.z[0], f.o[0], f.x[1], f.y[1], f.z[1], f.o[1], f.x[2], f.y[2], f.z[2], f.o[2], 0, 0, 0, 1);
        this.frames[i].matrix.copy(m);
      });
      const pos = this.skeleton.geometry.attributes.position;
      frames.forEach((f, i) => pos.setXYZ(i, f.o[0], f.o[1], f.o[2]));
      pos.needsUpdate = true;
    }
    return { frames, clearances: clear, minClearance: minClear };
  }
  setFramesVisible(v) {
    for (const f of this.frames) f.visible = v;
  }
}
