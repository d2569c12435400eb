// The trainer's websocket lives here, off the page's main thread (stack-notes.md: this halves key->frame
// latency and lets the server stream at full rate while the page draws slowly).
// - every binary frame is acknowledged on receipt (the server keeps at most `send_window` unacknowledged);
// - only the newest frame is kept, and it is handed over (transferred, not copied) when the render worker says
//   it has drawn the previous one ("want"): a slow renderer skips frames instead of queueing them;
// - text messages go to the page; the page's input messages come here and go out at once.
let ws = null;
let latest = null;
let wants = false;
let received = 0;
let render = null; // MessagePort to the render worker
const decoder = new TextDecoder();

function flush() {
  if (!wants || latest === null || render === null) return;
  const f = latest;
  latest = null;
  wants = false;
  render.postMessage({ kind: 'frame', header: f.header, buf: f.buf, offset: f.offset, received }, [f.buf]);
}

function connect(url) {
  ws = new WebSocket(url);
  ws.binaryType = 'arraybuffer';
  ws.onopen = () => self.postMessage({ kind: 'open' });
  ws.onclose = (ev) => self.postMessage({ kind: 'close', code: ev.code, reason: ev.reason });
  ws.onerror = () => self.postMessage({ kind: 'error' });
  ws.onmessage = (ev) => {
    if (typeof ev.data === 'string') {
      self.postMessage({ kind: 'text', text: ev.data });
      return;
    }
    const buf = ev.data;
    const view = new DataView(buf);
    if (buf.byteLength < 8 || view.getUint32(0, true) !== 0x31464748) return; // "HGF1"
    const n = view.getUint32(4, true);
    const header = JSON.parse(decoder.decode(new Uint8Array(buf, 8, n)));
    ws.send(JSON.stringify({ type: 'ack', seq: header.seq }));
    received += 1;
    latest = { header, buf, offset: 8 + n };
    flush();
  };
}

self.onmessage = (e) => {
  const m = e.data;
  if (m.cmd === 'connect') connect(m.url);
  else if (m.cmd === 'send') { if (ws && ws.readyState === 1) ws.send(m.text); }
  else if (m.cmd === 'port') {
    render = m.port;
    render.onmessage = (ev) => { if (ev.data.cmd === 'want') { wants = true; flush(); } };
  }
};
