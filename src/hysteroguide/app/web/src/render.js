// The render worker: draws both views into the page's canvas (an OffscreenCanvas transferred here), so the page's
// main thread only handles input and the HUD: a key press is sent at once however slowly the GL draws.
// Frames come straight from the websocket worker over a MessageChannel; after each drawn frame this worker asks
// for the next one ("want": only the newest is kept) and tells the page what it drew (header, cost).
import { Views } from './scene.js';

let views = null;
let port = null;
let intervalEma = 33, lastDraw = 0, lastScale = 0, fixedScale = null;

function draw(f) {
  const t0 = performance.now();
  views.setPositions(f.buf, f.offset);
  views.setPose(f.header);
  views.render();
  const now = performance.now();
  const ms = now - t0;
  if (lastDraw) intervalEma = 0.9 * intervalEma + 0.1 * (now - lastDraw);
  lastDraw = now;
  // adaptive resolution: below 20 drawn frames/s draw fewer pixels (an endoscope image is soft); above 28, more
  if (fixedScale === null && now - lastScale > 500) {
    if (intervalEma > 50 && views.scale > 0.3) { views.setScale(views.scale * 0.75); lastScale = now; intervalEma = 40; }
    else if (intervalEma < 36 && views.scale < 1) { views.setScale(views.scale / 0.8); lastScale = now; }
  }
  self.postMessage({ kind: 'drawn', header: f.header, received: f.received, ms, scale: views.scale });
  port.postMessage({ cmd: 'want' });
}

self.onmessage = (e) => {
  const m = e.data;
  if (m.cmd === 'init') {
    views = new Views(m.canvas, m.scene, m.width, m.height);
    if (m.scale) { fixedScale = m.scale; views.setScale(m.scale); }
    port = m.port;
    port.onmessage = (ev) => { if (ev.data.kind === 'frame') draw(ev.data); };
    views.render();
    port.postMessage({ cmd: 'want' });
  } else if (!views) {
    /* not initialised yet */
  } else if (m.cmd === 'resize') { views.resize(m.width, m.height); views.render(); }
  else if (m.cmd === 'optics') { views.optics = m.optics; }
  else if (m.cmd === 'outside') { views.outsideMode = m.mode; views.render(); }
};
