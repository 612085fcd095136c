// A three.js view of one creature in trace form (docs/trace.md): segments, eyes,
// muscles coloured by activation, lights, floor contacts; z is up as in MuJoCo.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";

export class World3D {
  constructor(canvas) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xdfe6ee);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 200);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(-1.6, -1.6, 1.1);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.target.set(0, 0, 0.05);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.2);
    sun.position.set(2, -3, 6);
    this.scene.add(sun);
    const floor = new THREE.Mesh(new THREE.PlaneGeometry(40, 40),
      new THREE.MeshLambertMaterial({ color: 0xc6ccd3 }));
    this.scene.add(floor);
    const grid = new THREE.GridHelper(40, 80, 0x8e98a5, 0xa9b1bb);
    grid.rotation.x = Math.PI / 2;
    grid.position.z = 0.001;
    this.scene.add(grid);
    this.floor = floor;
    this.group = new THREE.Group();
    this.scene.add(this.group);
    this.follow = true;
    this.lastCom = null;
    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
  }

  resize() {
    const w = this.canvas.clientWidth || 640, h = this.canvas.clientHeight || 480;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  setStatic(st) {
    this.group.clear();
    this.static = st;
    this.segments = st.segments.map((s) => {
      let g;
      if (s.shape === "sphere") g = new THREE.SphereGeometry(s.size[0], 24, 16);
      else if (s.shape === "capsule") {
        g = new THREE.CapsuleGeometry(s.size[0], 2 * s.size[1], 8, 16);
        g.rotateX(Math.PI / 2);
      } else g = new THREE.BoxGeometry(2 * s.size[0], 2 * s.size[1], 2 * s.size[2]);
      const color = s.parent < 0 ? 0x8a6a3a : 0x3556a8;
      const mesh = new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color, roughness: 0.7 }));
      this.group.add(mesh);
      return mesh;
    });
    for (const r of st.receptors || []) {
      const eye = new THREE.Mesh(new THREE.SphereGeometry(0.015, 12, 8),
        new THREE.MeshBasicMaterial({ color: 0x111111 }));
      eye.position.fromArray(r.position);
      this.segments[r.segment]?.add(eye);
    }
    this.lights = (st.lights || []).map(() => {
      const m = new THREE.Mesh(new THREE.SphereGeometry(0.06, 20, 14),
        new THREE.MeshBasicMaterial({ color: 0xf5c542 }));
      const glow = new THREE.PointLight(0xffd36b, 1.5, 4);
      m.add(glow);
      const ring = new THREE.Mesh(new THREE.RingGeometry(0.08, 0.11, 32),
        new THREE.MeshBasicMaterial({ color: 0xd19a00 }));
      ring.userData.ring = true;
      this.group.add(m, ring);
      m.userData.ring = ring;
      return m;
    });
    // Targets: a lone disc (vulnerable, green) or a stack of three (dangerous, red), as
    // esp.sim.world builds them (disc radius 0.15 m, half thickness 0.02 m, 0.2 m apart).
    for (const t of st.targets || []) {
      const discs = t.kind === "stack" ? 3 : 1;
      const color = t.lethal ? 0xc62828 : 0x2e7d32;
      for (let k = 0; k < discs; k++) {
        const disc = new THREE.Mesh(new THREE.CylinderGeometry(0.15, 0.15, 0.04, 32),
          new THREE.MeshStandardMaterial({ color, roughness: 0.5 }));
        disc.rotation.x = Math.PI / 2;
        disc.position.set(t.position[0], t.position[1], 0.021 + 0.2 * k);
        this.group.add(disc);
      }
    }
    const n = (st.muscles || []).length;
    this.muscleGeom = new THREE.BufferGeometry();
    this.muscleGeom.setAttribute("position", new THREE.Float32BufferAttribute(new Float32Array(6 * n), 3));
    this.muscleGeom.setAttribute("color", new THREE.Float32BufferAttribute(new Float32Array(6 * n), 3));
    this.group.add(new THREE.LineSegments(this.muscleGeom, new THREE.LineBasicMaterial({ vertexColors: true })));
    this.contacts = [];
    this.lastCom = null;
  }

  _contact(i) {
    while (this.contacts.length <= i) {
      const c = new THREE.Mesh(new THREE.CircleGeometry(1, 20),
        new THREE.MeshBasicMaterial({ color: 0xd32f2f, transparent: true, opacity: 0.6 }));
      c.position.z = 0.002;
      this.group.add(c);
      this.contacts.push(c);
    }
    return this.contacts[i];
  }

  setFrame(f) {
    this.frame = f;
    f.segments.forEach((p, i) => {
      const m = this.segments[i];
      if (!m) return;
      m.position.set(p[0], p[1], p[2]);
      m.quaternion.set(p[4], p[5], p[6], p[3]);
    });
    (f.lights || []).forEach((p, i) => {
      const m = this.lights[i];
      if (!m) return;
      m.position.set(p[0], p[1], p[2]);
      m.userData.ring.position.set(p[0], p[1], 0.003);
    });
    const pos = this.muscleGeom.attributes.position, col = this.muscleGeom.attributes.color;
    (this.static.muscles || []).forEach((mu, j) => {
      for (const [k, end] of [[0, mu.a], [1, mu.b]]) {
        const seg = this.segments[end.segment];
        const v = new THREE.Vector3().fromArray(end.position);
        if (seg) { seg.updateMatrixWorld(); v.applyMatrix4(seg.matrixWorld); }
        pos.setXYZ(2 * j + k, v.x, v.y, v.z);
        const u = (f.muscles || [])[j] || 0;
        col.setXYZ(2 * j + k, 0.9, 0.2 + 0.6 * (1 - u), 0.2);
      }
    });
    pos.needsUpdate = true; col.needsUpdate = true;
    this.contacts.forEach((c) => (c.visible = false));
    (f.contacts || []).forEach(([s, force], i) => {
      const c = this._contact(i), p = f.segments[s];
      c.visible = true;
      c.position.set(p[0], p[1], 0.002);
      c.scale.setScalar(Math.min(0.06, 0.01 + 0.004 * Math.sqrt(Math.max(force, 0))));
    });
    const com = new THREE.Vector3().fromArray(f.com);
    if (this.follow && this.lastCom) {
      const d = com.clone().sub(this.lastCom);
      this.camera.position.add(d);
      this.controls.target.add(d);
    } else if (!this.lastCom) {
      this.controls.target.copy(com);
      this.camera.position.copy(com).add(new THREE.Vector3(-1.3, -1.3, 0.9));
    }
    this.lastCom = com;
  }

  draw() {
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  }

  // Pixel position (relative to the page) of a world point.
  project(x, y, z) {
    const v = new THREE.Vector3(x, y, z).project(this.camera);
    const r = this.canvas.getBoundingClientRect();
    return { x: r.left + (v.x + 1) / 2 * r.width, y: r.top + (1 - v.y) / 2 * r.height };
  }

  // The floor point under a pixel, or null.
  floorAt(clientX, clientY) {
    const r = this.canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2((clientX - r.left) / r.width * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    ray.setFromCamera(ndc, this.camera);
    const hit = ray.intersectObject(this.floor)[0];
    return hit ? hit.point : null;
  }
}
