// The moving bodies: the payload (box), the m quadrotors and the m cables between them, posed from one
// frame of the run. Positions in m (F_W), quaternions (w, x, y, z) rotating body into world coordinates.
import * as THREE from 'three';
import { tensionColour } from './colour.js';

const Y = new THREE.Vector3(0, 1, 0);
const CABLE_RADIUS = 0.012; // m, drawn thicker than the 1 mm cord so it shows

function quadMesh(g) {
  const group = new THREE.Group();
  const hull = new THREE.Mesh(
    new THREE.CylinderGeometry(g.quad_radius, g.quad_radius, 2 * g.quad_half_height, 24),
    new THREE.MeshStandardMaterial({ color: 0x3a3f4b, roughness: 0.5 }),
  );
  hull.rotation.x = Math.PI / 2; // body z is the thrust axis
  const nose = new THREE.Mesh(
    new THREE.BoxGeometry(g.quad_radius, 0.03, 0.03),
    new THREE.MeshStandardMaterial({ color: 0xe63946 }),
  );
  nose.position.x = g.quad_radius; // body x (north) forward
  group.add(hull, nose);
  return group;
}

function cableMesh() {
  const geometry = new THREE.CylinderGeometry(CABLE_RADIUS, CABLE_RADIUS, 1, 6);
  geometry.translate(0, 0.5, 0); // from its origin to y = 1: scaled to the cable's length
  return new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color: 0xffffff }));
}

/** The payload, quadrotors and cables added to `scene`; `pose(frames, k)` places them at frame k. */
export class System {
  constructor(scene, geometry) {
    this.g = geometry;
    const [a, b, c] = geometry.payload_size;
    this.payload = new THREE.Mesh(
      new THREE.BoxGeometry(a, b, c),
      new THREE.MeshStandardMaterial({ color: 0xf4a261, roughness: 0.6 }),
    );
    this.payload.add(
      new THREE.LineSegments(
        new THREE.EdgesGeometry(this.payload.geometry),
        new THREE.LineBasicMaterial({ color: 0x000000 }),
      ),
    );
    scene.add(this.payload);
    this.quads = geometry.attachments.map(() => added(scene, quadMesh(geometry)));
    this.cables = geometry.attachments.map(() => added(scene, cableMesh()));
    this.attachments = geometry.attachments.map((b) => new THREE.Vector3(...b));
    this.anchorOffset = new THREE.Vector3(...geometry.quad_anchor_offset);
    this.tmp = { a: new THREE.Vector3(), b: new THREE.Vector3(), d: new THREE.Vector3(), q: new THREE.Quaternion() };
  }

  pose(f, k) {
    const m = this.quads.length;
    setPose(this.payload, f.payload_p, f.payload_q, k);
    const { a, b, d } = this.tmp;
    for (let i = 0; i < m; i++) {
      const quad = this.quads[i];
      setPose(quad, f.quad_p, f.quad_q, k * m + i);
      a.copy(this.attachments[i]).applyQuaternion(this.payload.quaternion).add(this.payload.position);
      b.copy(this.anchorOffset).applyQuaternion(quad.quaternion).add(quad.position);
      d.subVectors(b, a);
      const cable = this.cables[i];
      cable.position.copy(a);
      cable.scale.set(1, d.length(), 1);
      cable.quaternion.setFromUnitVectors(Y, d.normalize());
      tensionColour(f.tension[k * m + i], this.g.tension_scale, cable.material.color);
    }
  }
}

function added(scene, object) {
  scene.add(object);
  return object;
}

/** Places `object` at entry j of the flat position (3 per entry) and quaternion (4, w first) arrays. */
function setPose(object, p, q, j) {
  object.position.set(p[3 * j], p[3 * j + 1], p[3 * j + 2]);
  object.quaternion.set(q[4 * j + 1], q[4 * j + 2], q[4 * j + 3], q[4 * j]).normalize();
}
