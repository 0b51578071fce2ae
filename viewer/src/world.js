// What the scene holds besides the stage: the base column, the obstacles, start and goal (ghost
// robots and flange markers), the paths' tracks, and the workspace cloud; a robot at home when
// nothing moves.
import * as THREE from 'three';
import { dhFrames } from './kinematics.js';
import { RobotFigure, addBaseColumn } from './robot_figure.js';
import { addTracks } from './path_track.js';
import { addPointCloud } from './point_cloud.js';
import { OBSTACLE, START, GOAL, HOME_ROBOT } from './palette.js';

/** Obstacles: translucent spheres, one instanced mesh (null when there are none). */
function addObstacles(scene, obstacles) {
  const count = Math.floor(obstacles.length / 4);
  if (count === 0) return null;
  const mesh = new THREE.InstancedMesh(
    new THREE.SphereGeometry(1, 40, 20),
    new THREE.MeshLambertMaterial({ color: OBSTACLE, transparent: true, opacity: 0.5, depthWrite: false }),
    count,
  );
  const m = new THREE.Matrix4();
  for (let i = 0; i < count; ++i) {
    const r = obstacles[4 * i + 3];
    m.makeScale(r, r, r).setPosition(obstacles[4 * i], obstacles[4 * i + 1], obstacles[4 * i + 2]);
    mesh.setMatrixAt(i, m);
  }
  mesh.renderOrder = 2;
  scene.add(mesh);
  return mesh;
}

/** Start and goal: faint ghost robots and markers at their flange positions; the ghosts' group. */
function addEndpoints(scene, { data, robot, obstacles, influence }) {
  const ghosts = new THREE.Group();
  const markers = new THREE.Group();
  scene.add(ghosts, markers);
  const marker = (p, color) => {
    const m = new THREE.Mesh(new THREE.SphereGeometry(0.014, 20, 10), new THREE.MeshBasicMaterial({ color }));
    m.position.set(...p);
    markers.add(m);
  };
  const n = robot.joints.length;
  if (data.start) {
    const g = new RobotFigure(robot, START, { ghost: true });
    g.pose(data.start, obstacles, influence);
    ghosts.add(g.group);
    marker(dhFrames(robot, data.start)[n].o, START);
  }
  if (data.goal) {
    const g = new RobotFigure(robot, GOAL, { ghost: true });
    g.pose(data.goal, obstacles, influence);
    ghosts.add(g.group);
  }
  if (data.goal_position) marker(data.goal_position, GOAL);
  else if (data.goal) marker(dhFrames(robot, data.goal)[n].o, GOAL);
  return ghosts;
}

function addHomeRobot(scene, { robot, obstacles, influence }) {
  const figure = new RobotFigure(robot, HOME_ROBOT);
  figure.pose(new Array(robot.joints.length).fill(0), obstacles, influence);
  scene.add(figure.group);
}

/**
 * Fills the scene from the page's data (loadSceneData()): { obstacleMesh, ghosts, tracks,
 * cloud }, what the panel, the playback and window.apfstarScene refer to.
 */
export function buildWorld(scene, ctx) {
  const { data } = ctx;
  addBaseColumn(scene, ctx.robot);
  const obstacleMesh = addObstacles(scene, ctx.obstacles);
  const ghosts = addEndpoints(scene, ctx);
  const tracks = addTracks(scene, ctx.robot, data.paths || []);
  // Nothing to show in motion: a robot at home.
  if (data.mode !== 'workspace' && tracks.length === 0 && !data.start) addHomeRobot(scene, ctx);
  let cloud = null;
  if (data.points && data.points.count > 0) {
    cloud = addPointCloud(scene, data.points);
    addHomeRobot(scene, ctx);
  }
  return { obstacleMesh, ghosts, tracks, cloud };
}
