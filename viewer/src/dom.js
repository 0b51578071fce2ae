// Small DOM helpers shared by the panel, the playback controls and the error paths.

export const $ = (id) => document.getElementById(id);

/** A new element with attributes and, optionally, text. */
export function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

/** v with `digits` decimals, or a dash when v is not finite (no path, no clearance). */
export function fmt(v, digits) {
  return Number.isFinite(v) ? v.toFixed(digits) : '–';
}

/** Shows a message over the page (no WebGL, or the viewer failed). */
export function showMessage(text) {
  const m = $('message');
  m.textContent = text;
  m.hidden = false;
}
