// Drawing: a frame only when something changed (the playhead, the camera, a toggle), the canvas
// sized to the window beside the panel, and a resolution that adapts to slow frames.
import { $ } from './dom.js';

/** Frames following each other slower than this rate lower the resolution... */
const SLOW_FPS = 40;
/** ...down to this fraction of the full pixel ratio (only software rasterizers get there)... */
const MIN_RATIO = 0.35;
/** ...and the full resolution returns once nothing was drawn for this long (ms). */
const IDLE_MS = 300;

/**
 * The loop for a stage (createStage()). refresh() asks for a frame; start(player) sizes the
 * canvas, draws the first frame and keeps drawing what createPlayer() shows; stats() counts.
 */
export function createRenderLoop({ renderer, view, scene, camera, controls, fullRatio }) {
  let dirty = true;
  let frames = 0;
  let player = null;
  const refresh = () => {
    dirty = true;
  };
  controls.addEventListener('change', refresh);

  function resize() {
    const w = view.clientWidth || window.innerWidth;
    const h = view.clientHeight || window.innerHeight;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = w + 'px';
    renderer.domElement.style.height = h + 'px';
    camera.aspect = w / Math.max(h, 1);
    // Center the scene in the part of the window the panel leaves free.
    const panel = $('panel').hidden ? 0 : $('panel').offsetWidth + 10;
    if (w > 2 * panel) camera.setViewOffset(w, h, -panel / 2, 0, w, h);
    else camera.clearViewOffset();
    camera.updateProjectionMatrix();
    refresh();
  }

  // Adaptive resolution: while frames follow each other (playing, orbiting) slower than
  // SLOW_FPS, draw fewer pixels; once still for IDLE_MS, draw at full resolution again.
  const quality = { ratio: fullRatio, streak: 0, slow: 0, lastDraw: 0 };
  const setRatio = (r) => {
    quality.ratio = r;
    renderer.setPixelRatio(r);
    resize();
  };
  function draw() {
    player.update();
    renderer.render(scene, camera);
    frames += 1;
  }
  function frame(now) {
    requestAnimationFrame(frame);
    if (player.advance(now)) dirty = true;
    if (!dirty) {
      quality.streak = 0;
      if (quality.ratio < fullRatio && now - quality.lastDraw > IDLE_MS) setRatio(fullRatio);
      return;
    }
    dirty = false;
    if (quality.streak > 0) {
      quality.slow = 0.9 * quality.slow + 0.1 * (now - quality.lastDraw > 1000 / SLOW_FPS ? 1 : 0);
      if (quality.streak % 10 === 0 && quality.slow > 0.5 && quality.ratio > MIN_RATIO * fullRatio) {
        setRatio(Math.max(MIN_RATIO * fullRatio, 0.75 * quality.ratio));
        quality.slow = 0;
      }
    }
    quality.streak += 1;
    quality.lastDraw = now;
    draw();
  }

  return {
    refresh,
    start(p) {
      // After the panel is filled: its width sets the camera's view offset.
      player = p;
      window.addEventListener('resize', resize);
      resize();
      draw();
      requestAnimationFrame(frame);
    },
    /** Frames drawn and the pixel ratio in use. */
    stats: () => ({ frames, pixelRatio: quality.ratio }),
  };
}
