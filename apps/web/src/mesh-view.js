// SPDX-License-Identifier: GPL-3.0-or-later
// The 3D view: the mesh from /api/mesh (output frame: x, -y_screen, z; viewer at +z), orbit
// controls, and the drawn strokes as a contour overlay seen from the sketch view.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const BACKGROUND = 0xf6f8fa;

export class MeshView {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(BACKGROUND);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    // Orthographic: from the sketch view the silhouette lies exactly on the drawn strokes,
    // whatever the mesh's depth.
    this.camera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0.01, 1e6);
    this.halfHeight = 1;
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.render());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 1.6));
    this.light = new THREE.DirectionalLight(0xffffff, 1.8);
    this.scene.add(this.light);
    this.mesh = null;
    this.contours = null;
    this.showContours = true;
    this.wireframe = false;
    this.triangles = 0;
    // One material for every mesh, its shaders compiled and drawn once now: doing that when the
    // first mesh arrives stalls the page (about a second with software WebGL).
    this.material = new THREE.MeshStandardMaterial({ color: 0xc9d7ee, roughness: 0.55, metalness: 0.05,
      flatShading: false, side: THREE.FrontSide });
    const warm = new THREE.Mesh(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0)]), this.material);
    warm.geometry.computeVertexNormals();
    this.scene.add(warm);
    this.renderer.compile(this.scene, this.camera);
    this.renderer.render(this.scene, this.camera); // software WebGL compiles at the first draw
    this.frameRequested = false;
    this.drawnCallbacks = [];
    this.scene.remove(warm);
    warm.geometry.dispose();
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h);
    this.aspect = w / h;
    this.frame();
    this.render();
  }

  // vertices: flat [x,y,z,...] (Float32Array or numbers), faces: flat [i,j,k,...] (Uint32Array or
  // numbers); strokes: the drawing (screen frame).
  setMesh(vertices, faces, strokes) {
    this.clear();
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(vertices instanceof Float32Array ? vertices : Float32Array.from(vertices), 3));
    g.setIndex(new THREE.BufferAttribute(faces instanceof Uint32Array ? faces : Uint32Array.from(faces), 1));
    g.computeVertexNormals();
    g.computeBoundingSphere();
    this.material.wireframe = this.wireframe;
    this.mesh = new THREE.Mesh(g, this.material);
    this.scene.add(this.mesh);
    this.setContours(strokes);
    this.resetView();
  }

  setContours(strokes) {
    if (this.contours) { this.scene.remove(this.contours); this.contours.traverse((o) => o.geometry?.dispose()); }
    this.contours = new THREE.Group();
    // Drawn strokes in the plane z = 0, on top of the mesh: from the sketch view they should
    // trace the mesh's silhouette.
    const material = new THREE.LineBasicMaterial({ color: 0xd1242f, depthTest: false, transparent: true, opacity: 0.8 });
    for (const s of strokes || []) {
      const pts = s.points.map(([x, y]) => new THREE.Vector3(x, -y, 0));
      if (s.closed && pts.length) pts.push(pts[0].clone());
      const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), material);
      line.renderOrder = 1;
      this.contours.add(line);
    }
    this.contours.visible = this.showContours;
    this.scene.add(this.contours);
    this.render();
  }

  clear() {
    if (this.contours) this.contours.visible = false;
    if (this.mesh) {
      this.scene.remove(this.mesh);
      this.mesh.geometry.dispose();
      this.mesh = null;
    }
    this.render();
  }

  setWireframe(on) {
    this.wireframe = on;
    if (this.mesh) this.mesh.material.wireframe = on;
    this.render();
  }

  setShowContours(on) {
    this.showContours = on;
    if (this.contours) this.contours.visible = on;
    this.render();
  }

  // Camera frustum for the current size: halfHeight world units above and below the center.
  frame() {
    // The mesh stays whole in view when the pane changes shape (orbit zoom is camera.zoom).
    if (this.extent) this.halfHeight = 1.15 * Math.max(this.extent.halfH, this.extent.halfW / (this.aspect || 1), 1e-9);
    const h = this.halfHeight, w = h * (this.aspect || 1);
    Object.assign(this.camera, { left: -w, right: w, top: h, bottom: -h });
    this.camera.updateProjectionMatrix();
  }

  // The sketch view: looking down -z at the mesh, y up (the drawing's up), the whole mesh in view.
  resetView() {
    const sphere = this.mesh?.geometry.boundingSphere;
    if (!sphere) return this.render();
    const c = sphere.center, r = sphere.radius || 1;
    const box = this.mesh.geometry.boundingBox || (this.mesh.geometry.computeBoundingBox(), this.mesh.geometry.boundingBox);
    const halfW = (box.max.x - box.min.x) / 2, halfH = (box.max.y - box.min.y) / 2;
    this.extent = { halfW, halfH };
    this.camera.zoom = 1;
    this.camera.near = r / 100;
    this.camera.far = r * 100;
    this.camera.position.set(c.x, c.y, c.z + 4 * r);
    this.camera.up.set(0, 1, 0);
    this.frame();
    this.controls.target.copy(c);
    this.controls.update();
    this.render();
  }

  // Drawn once at the next frame however often asked: a new mesh used to be drawn three times
  // (clear, contours, view), and with software WebGL each draw of the bean costs a few hundred ms.
  render() {
    if (this.frameRequested) return;
    this.frameRequested = true;
    requestAnimationFrame(() => this.draw());
  }

  draw() {
    this.frameRequested = false;
    this.light.position.copy(this.camera.position).add(new THREE.Vector3(0.3, 0.6, 0).multiplyScalar(this.camera.position.length() * 0.3));
    this.renderer.render(this.scene, this.camera);
    this.triangles = this.renderer.info.render.triangles;
    for (const f of this.drawnCallbacks.splice(0)) f();
  }

  // Calls f once the next frame's draw has been issued (the mesh set before it is in that frame).
  afterDraw(f) {
    this.drawnCallbacks.push(f);
    this.render();
  }

  // Fraction of pixels that differ from the background: proof that the mesh was drawn.
  coverage() {
    this.draw();
    const gl = this.renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const [r, g, b] = [(BACKGROUND >> 16) & 255, (BACKGROUND >> 8) & 255, BACKGROUND & 255]; // sRGB, as drawn
    let differ = 0;
    for (let i = 0; i < px.length; i += 4)
      if (Math.abs(px[i] - r) + Math.abs(px[i + 1] - g) + Math.abs(px[i + 2] - b) > 24) differ++;
    return differ / (w * h);
  }
}
