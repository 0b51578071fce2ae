// Playback along the paths: the play button, the speed, the scrubber, stepping by waypoint, and
// the pose of every track at the shown fraction u of its joint-space length (the same u for all).
import { $, fmt } from './dom.js';

const PLAY_SECONDS = 8; // a whole path at speed 1
/** While playing, the panel's text is redrawn at most this often (it costs layout and paint). */
const TEXT_EVERY_MS = 100;

/**
 * The player of `tracks` (buildWorld()), writing the joint table (buildPanel()); `refresh` asks
 * for a new frame. state.shown is what window.apfstarScene.state() reports.
 */
export function createPlayer({ obstacles, influence, robot }, tracks, table, refresh) {
  const n = robot.joints.length;
  const state = { u: 0, playing: false, speed: 1, shown: [] };
  let last = performance.now();
  const play = $('play');
  const scrubber = $('scrubber');
  const readout = $('readout');
  const speed = $('speed');
  const hasMotion = tracks.some((t) => t.count > 1);
  play.disabled = !hasMotion;
  scrubber.disabled = tracks.length === 0;

  const setPlaying = (v) => {
    state.playing = v && hasMotion;
    play.textContent = state.playing ? '❚❚ Pause' : '▶ Play';
    play.setAttribute('aria-pressed', String(state.playing));
  };

  // Poses every track at state.u; the panel's text at once when still, throttled while playing.
  let lastText = -Infinity;
  function update() {
    const now = performance.now();
    const text = !state.playing || now - lastText >= TEXT_EVERY_MS;
    if (text) lastText = now;
    state.shown = tracks.map((t, i) => {
      const { q, index } = t.at(state.u);
      const pose = t.robot.pose(q, obstacles, influence);
      if (text) table.show(i, q, index, t.count, pose.minClearance);
      return { index, q, flange: pose.frames[n].o, clearance_m: pose.minClearance, link_colors: t.robot.linkColors.slice() };
    });
    if (!text) return;
    if (document.activeElement !== scrubber) scrubber.value = String(Math.round(state.u * Number(scrubber.max)));
    readout.textContent = tracks.length ? `${fmt(100 * state.u, 1)} %` : '';
  }

  /** Shows fraction u of the paths: the state (and window.apfstarScene.state()) at once, the picture at the next frame. */
  function seek(u) {
    state.u = Math.min(Math.max(u, 0), 1);
    update();
    refresh();
  }

  function stepWaypoint(delta) {
    const t = tracks.find((x) => x.visible) || tracks[0];
    if (!t) return;
    setPlaying(false);
    const cur = t.at(state.u).index;
    seek(t.fractionOf(cur + delta));
  }

  /** Moves the playhead to animation time `now` (ms); true when it moved (a frame is due). */
  function advance(now) {
    const dt = Math.min((now - last) / 1000, 0.25);
    last = now;
    if (!state.playing) return false;
    state.u += (dt * state.speed) / PLAY_SECONDS;
    if (state.u >= 1) {
      state.u = 1;
      setPlaying(false);
    }
    return true;
  }

  play.addEventListener('click', () => {
    if (!state.playing && state.u >= 1) state.u = 0;
    setPlaying(!state.playing);
    last = performance.now();
    refresh();
  });
  speed.addEventListener('change', () => (state.speed = Number(speed.value) || 1));
  scrubber.addEventListener('input', () => {
    setPlaying(false);
    seek(Number(scrubber.value) / Number(scrubber.max));
  });

  return { state, setPlaying, seek, stepWaypoint, advance, update };
}
