// Keyboard shortcuts (the panel's help lists them): space plays or pauses, the arrows step by
// waypoint, Home/End jump to the ends, r resets the camera, f/t/g/o flip the display toggles.
import { $ } from './dom.js';

const TOGGLE_KEYS = { f: 'show-frames', t: 'show-trace', g: 'show-ghosts', o: 'show-obstacles' };

/** Typing in a text field or choosing in a select keeps its keys. */
function typing(target) {
  return target && (target.tagName === 'SELECT' ||
    (target.tagName === 'INPUT' && target.type !== 'checkbox' && target.type !== 'range'));
}

export function bindKeys(player, { camera, controls, home }, refresh) {
  window.addEventListener('keydown', (e) => {
    if (typing(e.target)) return;
    const k = e.key;
    if (k === ' ') {
      $('play').click(); // does nothing while the button is disabled (no motion)
    } else if (k === 'ArrowRight' || k === 'ArrowLeft') {
      player.stepWaypoint(k === 'ArrowRight' ? 1 : -1);
    } else if (k === 'Home' || k === 'End') {
      player.setPlaying(false);
      player.seek(k === 'Home' ? 0 : 1);
    } else if (k === 'r') {
      camera.position.copy(home.position);
      controls.target.copy(home.target);
      controls.update();
      refresh();
    } else if (k === 'f' || k === 't' || k === 'g' || k === 'o') {
      $(TOGGLE_KEYS[k]).click();
    } else {
      return;
    }
    e.preventDefault();
  });
}
