// The trainer page: connects (through the worker), draws each frame it is handed, sends the person's input.
import { Hud } from './hud.js';
import { Input } from './input.js';
import { showAssessment, drawCurve } from './report.js';

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const token = params.get('token') || '';
const research = params.get('view') === 'research';

// what the tests and benchmarks read: frames drawn, the last header, the page's cost per frame
const stats = { framesDrawn: 0, framesReceived: 0, lastHeader: null, drawMs: [], fps: 0, state: 'loading', messages: [],
  lastTrialEnd: null, inputSent: 0, device: null };
window.__hg = stats;

let hud, worker, renderer, input;
let outsideMode = 'inset';
let running = false, paused = false, connected = false;
let lastInputSent = 0, seq = 0;
let fpsCount = 0, fpsT0 = performance.now();
const fixedScale = params.get('scale') ? Number(params.get('scale')) : null;

function send(obj) { if (worker && connected) worker.postMessage({ cmd: 'send', text: JSON.stringify(obj) }); }

function sendInput(axes, tMs) {
  if (!running) return;
  seq += 1;
  send({ type: 'input', axes, seq, t_ms: tMs || performance.timeOrigin + performance.now() });
  lastInputSent = performance.now();
  stats.inputSent += 1;
}

function setStatus(text) {
  const s = $('status');
  s.textContent = text || '';
  s.classList.toggle('hidden', !text);
}

// the haptic device (hysteroguide trainer --device-port): waiting / connected / driving / stale / busy / off
function showDevice(d) {
  const el = $('device');
  stats.device = d || null;
  if (!d) { el.classList.add('hidden'); return; }
  const state = !d.alive ? 'off' : !d.connected ? 'waiting' : !d.fresh ? 'stale' : d.driving ? 'driving'
    : d.busy ? 'busy' : 'connected';
  el.classList.remove('hidden');
  el.dataset.state = state;
  el.textContent = state === 'waiting' || state === 'off' ? `device: ${state} (udp ${d.port})`
    : `device: ${state} · ${Math.round(d.poses_s)}/s · ${d.force_n.toFixed(1)} N`;
  el.title = `haptic device on udp://127.0.0.1:${d.port}: ${d.poses_s} poses/s in, ${d.forces_s} forces/s out, `
    + `newest pose ${d.pose_age_ms === null ? 'none' : `${d.pose_age_ms} ms old`}, ${d.malformed} malformed `
    + `datagrams; while it is fresh it drives the scope, the keyboard otherwise`;
}

function onText(msg) {
  stats.messages.push(msg.type);
  if (msg.type === 'welcome') { stats.state = 'ready'; setStatus(''); showDevice(msg.device); }
  else if (msg.type === 'trial_started') {
    running = true; paused = false;
    stats.state = 'running';
    $('start-screen').classList.add('hidden');
    $('end-screen').classList.add('hidden');
    $('btn-pause').disabled = false; $('btn-restart').disabled = false; $('btn-pause').textContent = 'Pause (P)';
    $('trial-label').textContent = `${msg.trainee} · trial ${msg.trial} · ${msg.probe ? 'no-cue probe' : `cues: ${msg.cues.replace('_', ' ')}`}`;
    setStatus('');
  } else if (msg.type === 'trial_end') {
    running = false;
    stats.state = 'ended';
    stats.lastTrialEnd = msg;
    $('btn-pause').disabled = true;
    showAssessment(msg);
    $('end-screen').classList.remove('hidden');
  } else if (msg.type === 'trial_stopped') {
    running = false; stats.state = 'ready';
  } else if (msg.type === 'error') {
    setStatus(msg.message);
  }
}

// the render worker drew a frame: update the HUD and the bar from the same header
function onDrawn(m) {
  const h = m.header;
  hud.update(h, input.pad());
  stats.drawMs.push(m.ms);
  if (stats.drawMs.length > 300) stats.drawMs.shift();
  stats.framesDrawn += 1; stats.framesReceived = m.received; stats.lastHeader = h; stats.scale = m.scale;
  $('clock').textContent = `${h.t.toFixed(1)} s`;
  $('progress-text').textContent = `${h.checkpoint} / ${h.n_checkpoints}`;
  $('progress-fill').style.width = `${(100 * h.checkpoint) / Math.max(1, h.n_checkpoints)}%`;
  $('rt').textContent = h.rt !== undefined && h.rt < 0.95 ? `slower than real time (${h.rt.toFixed(2)}×)` : '';
  if (h.device !== undefined) showDevice(h.device);
  fpsCount += 1;
  const now = performance.now();
  if (now - fpsT0 > 1000) { stats.fps = (1000 * fpsCount) / (now - fpsT0); fpsCount = 0; fpsT0 = now; }
}

// input that is not event-driven: the gamepad (polled) and the keep-alive the server's dead-man timer expects
function poll() {
  requestAnimationFrame(poll);
  if (input && input.mode === 'gamepad' && input.pollPad()) sendInput(input.axes());
  if (running && !paused && performance.now() - lastInputSent > 100) sendInput(input.axes());
}

function startTrial() {
  hud.startAudio();
  const name = $('trainee').value.trim() || 'trainee';
  input.mode = $('input').value;
  renderer.postMessage({ cmd: 'optics', optics: Number($('optics').value) });
  hud.toggles = { arrow: $('show-arrow').checked, message: $('show-message').checked, score: $('show-score').checked,
    sound: $('sound').checked };
  send({ type: 'start', trainee: name, cues: $('cues').value, input: input.mode, view: research ? 'research' : 'trainee',
    optics_deg: Number($('optics').value) });
  setStatus('starting…');
}

function togglePause() {
  if (!running) return;
  paused = !paused;
  send({ type: paused ? 'pause' : 'resume' });
  $('btn-pause').textContent = paused ? 'Resume (P)' : 'Pause (P)';
  setStatus(paused ? 'paused' : '');
}

function cycleOutside() {
  const order = ['inset', 'large', 'hidden'];
  outsideMode = order[(order.indexOf(outsideMode) + 1) % order.length];
  renderer.postMessage({ cmd: 'outside', mode: outsideMode });
}

async function main() {
  setStatus('loading the scene…');
  const res = await fetch(`/api/scene?token=${encodeURIComponent(token)}`);
  if (!res.ok) { setStatus(`cannot load the scene (${res.status}): open the URL the trainer printed`); stats.state = 'refused'; return; }
  const scene = await res.json();
  const canvas = $('view');
  const offscreen = canvas.transferControlToOffscreen();
  renderer = new Worker('/static/render.js', { type: 'module' });
  worker = new Worker('/static/worker.js', { type: 'module' });
  const channel = new MessageChannel(); // frames go from the websocket worker to the render worker directly
  worker.postMessage({ cmd: 'port', port: channel.port1 }, [channel.port1]);
  renderer.postMessage({ cmd: 'init', canvas: offscreen, scene, width: canvas.clientWidth || 1280,
    height: canvas.clientHeight || 720, port: channel.port2,
    scale: fixedScale !== null && Number.isFinite(fixedScale) ? fixedScale : null }, [offscreen, channel.port2]);
  renderer.onmessage = (e) => { if (e.data.kind === 'drawn') onDrawn(e.data); };
  hud = new Hud(scene);
  hud.research = research;
  document.body.classList.toggle('research', research);
  input = new Input((axes, t) => sendInput(axes, t));
  window.addEventListener('resize', () => renderer.postMessage({ cmd: 'resize', width: canvas.clientWidth,
    height: canvas.clientHeight }));
  window.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') { if (e.code === 'Enter') startTrial(); return; }
    if (e.code === 'KeyP') togglePause();
    else if (e.code === 'KeyV') cycleOutside();
    else if (e.code === 'Enter' && !running) startTrial();
  });
  $('btn-go').onclick = startTrial;
  $('btn-start').onclick = startTrial;
  $('btn-again').onclick = startTrial;
  $('btn-restart').onclick = startTrial;
  $('btn-pause').onclick = togglePause;
  $('btn-outside').onclick = cycleOutside;
  drawCurve([]);
  worker.onmessage = (e) => {
    const m = e.data;
    if (m.kind === 'open') { connected = true; }
    else if (m.kind === 'close') {
      connected = false; running = false; stats.state = 'closed';
      setStatus(`disconnected (${m.code}${m.reason ? `: ${m.reason}` : ''}): reload the page to reconnect`);
    } else if (m.kind === 'text') onText(JSON.parse(m.text));
  };
  const proto = location.protocol === 'https:' ? 'wss' : 'ws';
  worker.postMessage({ cmd: 'connect', url: `${proto}://${location.host}/ws?token=${encodeURIComponent(token)}` });
  requestAnimationFrame(poll);
}

main();
