// The 3D view of roadsight's report.html. `window.roadsightView(el, data)` draws, in `el`:
// the voxels (site frame, z up) as points coloured by how many sensors see them (grey: none),
// and the sensors as markers with their range as a ring. Orbit controls: drag to turn, wheel
// to zoom, right-drag to pan.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

function decode(b64, Type) {
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return new Type(bytes.buffer);
}

window.roadsightView = function (el, data) {
  const w = el.clientWidth || 800, h = el.clientHeight || 500;
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setSize(w, h);
  renderer.setClearColor(0xf4f4f4);
  el.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(50, w / h, 0.5, 5000);
  camera.up.set(0, 0, 1);
  const c = data.centre;
  const span = data.span;
  // Near enough that the site, not the range rings around it, fills the view.
  camera.position.set(c[0] - 0.32 * span, c[1] - 0.5 * span, c[2] + 0.42 * span);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(c[0], c[1], c[2]);
  controls.update();

  const pos = decode(data.positions, Float32Array);
  const col = decode(data.colours, Uint8Array);
  const geom = new THREE.BufferGeometry();
  geom.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  geom.setAttribute('color', new THREE.BufferAttribute(col, 3, true));
  const mat = new THREE.PointsMaterial({ size: data.voxel, vertexColors: true, sizeAttenuation: true });
  scene.add(new THREE.Points(geom, mat));

  for (const s of data.sensors) {
    const marker = new THREE.Mesh(
      new THREE.SphereGeometry(Math.max(0.6, span / 150), 16, 12),
      new THREE.MeshBasicMaterial({ color: 0xd01010 })
    );
    marker.position.set(s.x, s.y, s.z);
    scene.add(marker);
    const mast = new THREE.BufferGeometry().setFromPoints([
      new THREE.Vector3(s.x, s.y, s.ground), new THREE.Vector3(s.x, s.y, s.z)]);
    scene.add(new THREE.Line(mast, new THREE.LineBasicMaterial({ color: 0x202020 })));
    // The field of view on the horizontal plane of the sensor: a ring, or a sector.
    const pts = [];
    const full = s.hfov >= 359.9;
    if (!full) pts.push(new THREE.Vector3(s.x, s.y, s.z));
    for (let k = 0; k <= 64; k++) {
      const a = full ? 2 * Math.PI * k / 64 : (s.yaw + s.hfov * (k / 64 - 0.5)) * Math.PI / 180;
      pts.push(new THREE.Vector3(s.x + s.range * Math.cos(a), s.y + s.range * Math.sin(a), s.z));
    }
    if (!full) pts.push(new THREE.Vector3(s.x, s.y, s.z));
    scene.add(new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts),
      new THREE.LineBasicMaterial({ color: 0xd01010, transparent: true, opacity: 0.5 })));
  }

  function frame() {
    controls.update();
    renderer.render(scene, camera);
    requestAnimationFrame(frame);
  }
  frame();
  window.roadsightRendered = true;
};
