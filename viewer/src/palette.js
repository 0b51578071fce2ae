// The page's colors: the scene, the legend and window.apfstarScene.colors use the same ones.

export const DANGER = '#d62728'; // links at or inside an obstacle; the ramp's near end
export const OBSTACLE = '#f0a500';
export const START = '#2ca02c';
export const GOAL = '#e377c2';
export const BASE = '#8a8f98'; // the fixed base column
export const HOME_ROBOT = '#1f77b4'; // the robot at home when there is no motion to show
