// The 3D view: skeletons as instanced spheres (joints) and cylinders (bones), Y up, metres.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const JOINT_RADIUS = 0.028;
const BONE_RADIUS = 0.016;
const UP = new THREE.Vector3(0, 1, 0);

/** One drawn skeleton: a motion, a colour rule and an offset on the floor (for side-by-side samples). */
class Rig {
  constructor(scene, motion, options) {
    this.motion = motion;
    this.key = options.key;
    this.colorOf = options.colorOf; // (frame, joint) -> THREE.Color
    this.scaleOf = options.scaleOf || (() => 1);
    const o = options.offset || [0, 0, 0];
    this.offset = new THREE.Vector3(o[0], o[1], o[2]);
    this.frame = 0;
    const { J, parents } = motion;
    this.bones = [];
    for (let j = 0; j < J; j++) if (parents[j] >= 0) this.bones.push([parents[j], j]);

    const material = new THREE.MeshStandardMaterial({
      roughness: 0.45,
      metalness: 0.05,
      transparent: options.opacity !== undefined && options.opacity < 1,
      opacity: options.opacity ?? 1,
      depthWrite: !(options.opacity < 1),
    });
    this.group = new THREE.Group();
    this.joints = new THREE.InstancedMesh(new THREE.SphereGeometry(JOINT_RADIUS, 16, 12), material, J);
    const boneGeometry = new THREE.CylinderGeometry(BONE_RADIUS, BONE_RADIUS * 0.8, 1, 10, 1);
    boneGeometry.translate(0, 0.5, 0); // spans y = 0..1 so that scale.y is the bone length
    this.boneMesh = new THREE.InstancedMesh(boneGeometry, material, Math.max(1, this.bones.length));
    this.boneMesh.count = this.bones.length;
    for (const mesh of [this.joints, this.boneMesh]) {
      mesh.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
      mesh.frustumCulled = false;
      this.group.add(mesh);
    }
    this.shadow = new THREE.Mesh(
      new THREE.CircleGeometry(0.26, 32),
      new THREE.MeshBasicMaterial({ color: 0x000000, transparent: true, opacity: 0.28, depthWrite: false }),
    );
    this.shadow.rotation.x = -Math.PI / 2;
    this.shadow.visible = options.shadow !== false;
    this.group.add(this.shadow);
    this.ring = new THREE.Mesh(
      new THREE.RingGeometry(0.29, 0.33, 48),
      new THREE.MeshBasicMaterial({ color: options.ringColor || 0xffffff, transparent: true, opacity: 0.9,
        side: THREE.DoubleSide, depthWrite: false }),
    );
    this.ring.rotation.x = -Math.PI / 2;
    this.ring.visible = false;
    this.group.add(this.ring);
    this.group.position.copy(this.offset);
    scene.add(this.group);
    this._m = new THREE.Matrix4();
    this._q = new THREE.Quaternion();
    this._a = new THREE.Vector3();
    this._b = new THREE.Vector3();
    this._s = new THREE.Vector3();
  }

  jointPosition(frame, j, out) {
    const { positions, J } = this.motion;
    const k = (frame * J + j) * 3;
    return out.set(positions[k], positions[k + 1], positions[k + 2]);
  }

  /** Pose at ``time`` seconds (clamped to the clip); ``floorY`` puts the contact shadow on the ground. */
  update(time, floorY) {
    const { T, J, fps } = this.motion;
    const frame = Math.max(0, Math.min(T - 1, Math.floor(time * fps + 1e-6)));
    this.frame = frame;
    for (let j = 0; j < J; j++) {
      this.jointPosition(frame, j, this._a);
      const s = this.scaleOf(j, frame);
      this._m.makeScale(s, s, s).setPosition(this._a);
      this.joints.setMatrixAt(j, this._m);
      this.joints.setColorAt(j, this.colorOf(frame, j));
    }
    this.bones.forEach(([p, c], i) => {
      this.jointPosition(frame, p, this._a);
      this.jointPosition(frame, c, this._b);
      this._b.sub(this._a);
      const length = this._b.length();
      if (length < 1e-6) {
        this._m.makeScale(0, 0, 0);
      } else {
        this._q.setFromUnitVectors(UP, this._b.divideScalar(length));
        this._m.compose(this._a, this._q, this._s.set(1, length, 1));
      }
      this.boneMesh.setMatrixAt(i, this._m);
      this.boneMesh.setColorAt(i, this.colorOf(frame, c));
    });
    for (const mesh of [this.joints, this.boneMesh]) {
      mesh.instanceMatrix.needsUpdate = true;
      if (mesh.instanceColor) mesh.instanceColor.needsUpdate = true;
    }
    const root = this.motion.parents.indexOf(-1);
    this.jointPosition(frame, root, this._a);
    this.shadow.position.set(this._a.x, floorY + 0.002, this._a.z);
    this.ring.position.set(this._a.x, floorY + 0.003, this._a.z);
  }

  dispose(scene) {
    scene.remove(this.group);
    this.group.traverse((o) => {
      if (o.geometry) o.geometry.dispose();
      if (o.material) o.material.dispose();
    });
  }
}

/** A floor grid of ``half`` metres each way, cells of ``cell`` metres, every metre brighter. Built from short
 * segments: a line that passes behind the camera is clipped badly by some software renderers. */
function floorGrid(half, cell) {
  const minor = [];
  const major = [];
  const n = Math.round(half / cell);
  const segment = 1; // metres
  for (let i = -n; i <= n; i++) {
    const c = i * cell;
    const list = Math.abs(c - Math.round(c)) < 1e-6 ? major : minor;
    for (let a = -half; a < half; a += segment) {
      list.push(c, 0, a, c, 0, a + segment, a, 0, c, a + segment, 0, c);
    }
  }
  const group = new THREE.Group();
  for (const [points, color] of [[minor, 0x2c323c], [major, 0x3e4652]]) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
    group.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color, depthWrite: false })));
  }
  return group;
}

export class Viewer {
  constructor(canvas, container) {
    this.canvas = canvas;
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(0x1a1d23, 1);
    this.scene = new THREE.Scene();
    this.scene.fog = new THREE.Fog(0x1a1d23, 12, 40);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.05, 200);
    this.camera.position.set(3.2, 2.0, 4.2);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = true;
    this.controls.dampingFactor = 0.12;
    this.controls.target.set(0, 0.9, 0);

    this.scene.add(new THREE.HemisphereLight(0xdfe8ff, 0x30343c, 1.6));
    const key = new THREE.DirectionalLight(0xffffff, 1.6);
    key.position.set(3, 6, 4);
    this.scene.add(key);
    const rim = new THREE.DirectionalLight(0x88aaff, 0.6);
    rim.position.set(-4, 3, -5);
    this.scene.add(rim);

    this.floor = new THREE.Group();
    const ground = new THREE.Mesh(new THREE.CircleGeometry(60, 64),
      new THREE.MeshBasicMaterial({ color: 0x20242b, depthWrite: false }));
    ground.rotation.x = -Math.PI / 2;
    ground.position.y = -0.002;
    this.floor.add(ground);
    this.floor.add(floorGrid(20, 0.5));
    this.scene.add(this.floor);
    this.floorY = 0;

    this.rigs = [];
    this.follow = false;
    this._followPrev = null;
    this._v = new THREE.Vector3();
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  clear() {
    for (const rig of this.rigs) rig.dispose(this.scene);
    this.rigs = [];
  }

  addRig(motion, options) {
    const rig = new Rig(this.scene, motion, options);
    this.rigs.push(rig);
    return rig;
  }

  /** Put the floor under the lowest joint of the rigs, and (``refit``) aim the camera at their poses at
   * ``time`` seconds: the skeletons fill the view; a clip that travels is better watched with ``follow``. */
  frame(rigs = this.rigs, refit = true, time = 0) {
    const all = new THREE.Box3();
    const now = new THREE.Box3();
    const p = new THREE.Vector3();
    for (const rig of rigs) {
      const { T, J, fps } = rig.motion;
      const step = Math.max(1, Math.floor(T / 60));
      for (let t = 0; t < T; t += step) {
        for (let j = 0; j < J; j++) all.expandByPoint(rig.jointPosition(t, j, p).add(rig.offset));
      }
      const f = Math.max(0, Math.min(T - 1, Math.floor(time * fps)));
      for (let j = 0; j < J; j++) now.expandByPoint(rig.jointPosition(f, j, p).add(rig.offset));
    }
    if (all.isEmpty()) return;
    this.floorY = all.min.y;
    this.floor.position.y = this.floorY;
    if (!refit) return;
    now.min.y = Math.min(now.min.y, this.floorY);
    const center = now.getCenter(new THREE.Vector3());
    const size = now.getSize(new THREE.Vector3());
    // Far enough that the box's width fits the horizontal field of view and its height the vertical one.
    const tanV = Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2));
    const tanH = tanV * this.camera.aspect;
    const half = Math.max(0.6, Math.hypot(size.x, size.z) / 2);
    const dist = 1.25 * Math.max(half / tanH, Math.max(0.9, size.y / 2) / tanV) + half * 0.5;
    const dir = new THREE.Vector3(0.22, 0.2, 1).normalize();
    this.controls.target.copy(center);
    this.camera.position.copy(center).addScaledVector(dir, dist);
    this.camera.near = Math.max(0.01, dist / 100);
    this.camera.far = dist * 20 + 50;
    this.camera.updateProjectionMatrix();
    this.scene.fog.near = dist * 1.5;
    this.scene.fog.far = dist * 4.5 + 6;
    this.controls.update();
    this._followPrev = null;
  }

  /** How far the first rig's root travels over its clip, metres (on the floor). */
  travel() {
    if (!this.rigs.length) return 0;
    const { T, J, positions, parents } = this.rigs[0].motion;
    const r = parents.indexOf(-1);
    let best = 0;
    const x0 = positions[r * 3];
    const z0 = positions[r * 3 + 2];
    for (let t = 0; t < T; t++) {
      const k = (t * J + r) * 3;
      best = Math.max(best, Math.hypot(positions[k] - x0, positions[k + 2] - z0));
    }
    return best;
  }

  update(time) {
    for (const rig of this.rigs) rig.update(time, this.floorY);
    if (this.follow && this.rigs.length) {
      // Keep the first rig's root where it was on screen by moving camera and target together.
      const rig = this.rigs[0];
      const root = rig.motion.parents.indexOf(-1);
      const now = rig.jointPosition(rig.frame, root, new THREE.Vector3()).add(rig.offset);
      now.y = 0;
      if (this._followPrev) {
        const delta = now.clone().sub(this._followPrev);
        this.controls.target.add(delta);
        this.camera.position.add(delta);
      }
      this._followPrev = now;
    } else {
      this._followPrev = null;
    }
  }

  render() {
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  }

  /** Screen position (CSS pixels, relative to the canvas) of a rig's joint at its current frame. */
  project(rig, joint) {
    rig.jointPosition(rig.frame, joint, this._v).add(rig.offset).project(this.camera);
    const r = this.canvas.getBoundingClientRect();
    return { x: (this._v.x + 1) / 2 * r.width, y: (1 - this._v.y) / 2 * r.height, z: this._v.z };
  }

  /** The rig and joint drawn nearest to a click, within ``radius`` CSS pixels; null when none. */
  pick(clientX, clientY, radius = 14) {
    const r = this.canvas.getBoundingClientRect();
    const x = clientX - r.left;
    const y = clientY - r.top;
    let best = null;
    for (const rig of this.rigs) {
      for (let j = 0; j < rig.motion.J; j++) {
        const p = this.project(rig, j);
        if (p.z > 1) continue;
        const d = Math.hypot(p.x - x, p.y - y);
        if (d < radius && (!best || d < best.d - 0.5 || (Math.abs(d - best.d) <= 0.5 && p.z < best.z))) {
          best = { rig, joint: j, d, z: p.z };
        }
      }
    }
    return best;
  }

  /** Screen boxes of every rig at its current frame (used by the page's labels and by tests). */
  screenBoxes() {
    return this.rigs.map((rig) => {
      let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
      for (let j = 0; j < rig.motion.J; j++) {
        const p = this.project(rig, j);
        x0 = Math.min(x0, p.x); y0 = Math.min(y0, p.y);
        x1 = Math.max(x1, p.x); y1 = Math.max(y1, p.y);
      }
      return { key: rig.key, x0, y0, x1, y1 };
    });
  }
}
