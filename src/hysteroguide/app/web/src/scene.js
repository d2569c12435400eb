// The two views, drawn with three.js from the same deforming surface (world frame, metres):
// - the endoscope view from the scope tip (the main view): lumen faces only, a lamp at the tip with 1/d^2
//   fall-off, flat shading from screen-space derivatives (no per-frame normals), a mottled mucosa colour so
//   depth and motion read; 0 deg or 30 deg fore-oblique optics;
// - the outside view: a mid-sagittal look at the semi-transparent uterus with the scope (and, in the research
//   view, the agent's ghost), inset or large.
import * as THREE from 'three';

function b64(str, Type) {
  const bin = atob(str);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Type(bytes.buffer);
}

// Scope frame as the instructor defines it (instructor/cues.py scope_frame): forward along the scope, up the
// world's anterior (+z) made orthogonal, right = forward x up.
export function scopeFrame(axis) {
  const f = new THREE.Vector3(...axis).normalize();
  const ref = Math.abs(f.z) < 0.95 ? new THREE.Vector3(0, 0, 1) : new THREE.Vector3(-1, 0, 0);
  const u = ref.clone().addScaledVector(f, -ref.dot(f)).normalize();
  const r = new THREE.Vector3().crossVectors(f, u);
  return { right: r, up: u, forward: f };
}

function hash3(x, y, z) {
  const s = Math.sin(x * 127.1 + y * 311.7 + z * 74.7) * 43758.5453;
  return s - Math.floor(s);
}

function mucosaColours(rest, inner, tris) {
  // per-vertex colour: pink mucosa, darker red mottling at two scales (about 1 mm and 0.3 mm), outer surface paler
  const n = rest.length / 3;
  const col = new Float32Array(n * 3);
  const isInner = new Uint8Array(n);
  for (let t = 0; t < inner.length; t++) if (inner[t]) for (let k = 0; k < 3; k++) isInner[tris[3 * t + k]] = 1;
  for (let i = 0; i < n; i++) {
    const x = rest[3 * i] * 1e3, y = rest[3 * i + 1] * 1e3, z = rest[3 * i + 2] * 1e3;
    const a = hash3(Math.floor(x), Math.floor(y), Math.floor(z));
    const b = hash3(Math.floor(x * 3), Math.floor(y * 3), Math.floor(z * 3));
    const m = 0.78 + 0.14 * a + 0.08 * b;
    if (isInner[i]) { col[3 * i] = 0.97 * m; col[3 * i + 1] = 0.47 * m * (0.9 + 0.1 * b); col[3 * i + 2] = 0.47 * m; }
    else { col[3 * i] = 0.85 * m; col[3 * i + 1] = 0.68 * m; col[3 * i + 2] = 0.66 * m; }
  }
  return col;
}

export class Views {
  // canvas: an OffscreenCanvas (the render worker) or a page canvas; width/height in CSS pixels
  constructor(canvas, scene, width, height) {
    this.canvas = canvas;
    this.w = width; this.h = height;
    this.info = scene;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
    this.scale = 1; // drawing-buffer pixels per CSS pixel (lowered by the page when it draws too slowly)
    this.renderer.setPixelRatio(this.scale);
    this.renderer.autoClear = false;
    const rest = b64(scene.vertices_f32, Float32Array);
    const tris = b64(scene.triangles_u32, Uint32Array);
    const inner = b64(scene.inner_u8, Uint8Array);
    this.nVertices = scene.n_vertices;
    this.position = new THREE.BufferAttribute(new Float32Array(rest), 3);
    this.position.setUsage(THREE.DynamicDrawUsage);
    const colour = new THREE.BufferAttribute(mucosaColours(rest, inner, tris), 3);
    const innerIdx = [], outerIdx = [];
    for (let t = 0; t < inner.length; t++) (inner[t] ? innerIdx : outerIdx).push(tris[3 * t], tris[3 * t + 1], tris[3 * t + 2]);
    const geom = (idx) => {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', this.position);
      g.setAttribute('color', colour);
      g.setIndex(new THREE.BufferAttribute(new Uint32Array(idx), 1));
      g.boundingSphere = new THREE.Sphere(new THREE.Vector3(0.02, 0, 0.01), 0.2); // never culled
      return g;
    };
    this.lumenGeom = geom(innerIdx);
    this.outerGeom = geom(outerIdx);

    // --- endoscope view ---
    this.endo = new THREE.Scene();
    this.endo.background = new THREE.Color(0x050202);
    this.endoCam = new THREE.PerspectiveCamera(80, 16 / 9, 0.0003, 0.12);
    // wet mucosa: a Phong highlight from the lamp at the tip (the glint an endoscopist reads depth from)
    const mucosa = new THREE.MeshPhongMaterial({ vertexColors: true, specular: 0x553333, shininess: 40,
      flatShading: true, side: THREE.DoubleSide });
    this.endo.add(new THREE.Mesh(this.lumenGeom, mucosa));
    const endoOuter = new THREE.Mesh(this.outerGeom, mucosa);
    this.endo.add(endoOuter); // seen from the vagina before the os
    this.lamp = new THREE.PointLight(0xfff4e8, 0.006, 0, 2); // lamp at the tip, 1/d^2 fall-off
    this.endo.add(this.lamp);
    this.endo.add(new THREE.AmbientLight(0x401010, 0.25));

    // --- outside view ---
    this.out = new THREE.Scene();
    this.out.background = new THREE.Color(0xf4f1ee);
    this.outCam = new THREE.OrthographicCamera(-1, 1, 1, -1, -1, 1);
    this.out.add(new THREE.Mesh(this.outerGeom, new THREE.MeshBasicMaterial({ color: 0xd9a0a0, transparent: true,
      opacity: 0.18, depthWrite: false, side: THREE.DoubleSide })));
    this.out.add(new THREE.Mesh(this.lumenGeom, new THREE.MeshBasicMaterial({ color: 0x8a2433, transparent: true,
      opacity: 0.35, depthWrite: false, side: THREE.DoubleSide })));
    const cl = new THREE.BufferGeometry().setFromPoints(scene.centreline.map((p) => new THREE.Vector3(...p)));
    this.out.add(new THREE.Line(cl, new THREE.LineDashedMaterial({ color: 0x555555 })));
    this.checkpointDots = scene.checkpoints.map((p) => {
      const m = new THREE.Mesh(new THREE.SphereGeometry(0.0007, 8, 6), new THREE.MeshBasicMaterial({ color: 0xe0a100 }));
      m.position.set(...p);
      this.out.add(m);
      return m;
    });
    const r = scene.scope_radius_m, L = scene.scope_length_m;
    const scopeGeom = new THREE.CylinderGeometry(r, r, L, 16, 1);
    scopeGeom.translate(0, -L / 2, 0); // tip at the origin, shaft along -y
    this.scope = new THREE.Mesh(scopeGeom, new THREE.MeshBasicMaterial({ color: 0x4a6fa5 }));
    this.ghost = new THREE.Mesh(scopeGeom, new THREE.MeshBasicMaterial({ color: 0x2ca02c, transparent: true, opacity: 0.35 }));
    this.ghost.visible = false;
    this.out.add(this.scope, this.ghost);
    // view the sagittal plane (x right, z up) from the -y side, the window fitted to the uterus
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < rest.length; i++) { lo[i % 3] = Math.min(lo[i % 3], rest[i]); hi[i % 3] = Math.max(hi[i % 3], rest[i]); }
    const cx = 0.5 * (Math.max(lo[0], -0.02) + hi[0]), cz = 0.5 * (lo[2] + hi[2]);
    this.outHalf = 0.55 * Math.max(hi[2] - lo[2], (hi[0] - Math.max(lo[0], -0.02)) * 0.75);
    this.outCam.position.set(cx, -0.5, cz);
    this.outCam.up.set(0, 0, 1);
    this.outCam.lookAt(cx, 0, cz);
    this.outCam.near = 0.01; this.outCam.far = 1.0;
    this.outsideMode = 'inset'; // inset | large | hidden
    this.optics = 30;
    this.resize();
  }

  resize(width = this.w, height = this.h) {
    this.w = width; this.h = height;
    this.renderer.setPixelRatio(this.scale);
    this.renderer.setSize(width, height, false);
  }

  // adaptive resolution: a software-GL or slow machine draws a smaller buffer, upscaled by the browser (an
  // endoscope image is soft anyway); a fast one goes back up to full resolution
  setScale(scale) {
    const s = Math.max(0.3, Math.min(1, scale));
    if (Math.abs(s - this.scale) < 0.01) return;
    this.scale = s;
    this.resize();
  }

  setPositions(buf, offset) {
    const src = new Float32Array(buf, offset, this.nVertices * 3);
    this.position.array.set(src);
    this.position.needsUpdate = true;
  }

  place(obj, tip, axis) {
    obj.position.set(...tip);
    obj.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), new THREE.Vector3(...axis).normalize());
  }

  setPose(header) {
    const { right, up, forward } = scopeFrame(header.axis);
    const tip = new THREE.Vector3(...header.tip);
    // the optics sit at the tip; a 30 deg fore-oblique lens looks 30 deg towards the image's 12 o'clock
    const a = (this.optics * Math.PI) / 180;
    const look = forward.clone().multiplyScalar(Math.cos(a)).addScaledVector(up, Math.sin(a));
    const camUp = up.clone().multiplyScalar(Math.cos(a)).addScaledVector(forward, -Math.sin(a));
    this.endoCam.position.copy(tip).addScaledVector(forward, -0.0002);
    this.endoCam.up.copy(camUp);
    this.endoCam.lookAt(tip.clone().add(look));
    this.lamp.position.copy(tip);
    this.place(this.scope, header.tip, header.axis);
    if (header.ghost) { this.ghost.visible = true; this.place(this.ghost, header.ghost.tip, header.ghost.axis); }
    else this.ghost.visible = false;
    this.checkpointDots.forEach((m, i) => m.material.color.setHex(i < header.checkpoint ? 0x2ca02c : 0xe0a100));
    return right;
  }

  render() {
    const { w, h } = this;
    const r = this.renderer;
    r.setScissorTest(true);
    r.setViewport(0, 0, w, h); r.setScissor(0, 0, w, h);
    this.endoCam.aspect = w / h; this.endoCam.updateProjectionMatrix();
    r.clear();
    r.render(this.endo, this.endoCam);
    if (this.outsideMode !== 'hidden') {
      const ow = this.outsideMode === 'large' ? Math.floor(w * 0.6) : Math.floor(w * 0.28);
      const oh = Math.floor(ow * 0.75);
      const x0 = 10, y0 = 10;
      r.setViewport(x0, y0, ow, oh); r.setScissor(x0, y0, ow, oh);
      const half = this.outHalf, aspect = ow / oh;
      this.outCam.left = -half * aspect; this.outCam.right = half * aspect;
      this.outCam.top = half; this.outCam.bottom = -half;
      this.outCam.updateProjectionMatrix();
      r.clear();
      r.render(this.out, this.outCam);
    }
    r.setScissorTest(false);
  }
}
