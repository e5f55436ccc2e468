// The static scene of a world (interface/worlds/*.json): ground, obstacles, waypoints and the goal box.
// World frame z up (F_W), lengths in m.
import * as THREE from 'three';

const OBSTACLE = new THREE.MeshStandardMaterial({ color: 0x8d99ae, roughness: 0.8, transparent: true, opacity: 0.85 });

function obstacleMesh(o) {
  let mesh;
  if (o.type === 'box') {
    const [a, b, c] = o.half_extents;
    mesh = new THREE.Mesh(new THREE.BoxGeometry(2 * a, 2 * b, 2 * c), OBSTACLE);
    mesh.rotation.z = o.yaw || 0;
  } else if (o.type === 'cylinder') {
    mesh = new THREE.Mesh(new THREE.CylinderGeometry(o.radius, o.radius, o.height, 32), OBSTACLE);
    mesh.rotation.x = Math.PI / 2; // three's cylinder axis is y; the world's is z
  } else if (o.type === 'sphere') {
    mesh = new THREE.Mesh(new THREE.SphereGeometry(o.radius, 32, 16), OBSTACLE);
  } else {
    throw new Error(`unknown obstacle type ${o.type}`);
  }
  mesh.position.set(...o.centre);
  return mesh;
}

/** A wireframe box of a waypoint or the goal: its position, half extents and, if given, attitude (rpy, rad). */
function regionMesh(w, colour) {
  const [a, b, c] = w.half_extents;
  const edges = new THREE.EdgesGeometry(new THREE.BoxGeometry(2 * a, 2 * b, 2 * c));
  const box = new THREE.LineSegments(edges, new THREE.LineBasicMaterial({ color: colour }));
  const fill = new THREE.Mesh(
    new THREE.BoxGeometry(2 * a, 2 * b, 2 * c),
    new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity: 0.15, depthWrite: false }),
  );
  const group = new THREE.Group();
  group.add(box, fill);
  group.position.set(...w.position);
  if (w.rpy) group.rotation.set(w.rpy[0], w.rpy[1], w.rpy[2], 'ZYX');
  return group;
}

/** Adds the world's ground, obstacles, waypoints and goal to `scene`; returns its extent (THREE.Box3). */
export function addWorld(scene, world) {
  const extent = new THREE.Box3();
  for (const o of world.obstacles) {
    const mesh = obstacleMesh(o);
    scene.add(mesh);
    extent.expandByObject(mesh);
  }
  const task = world.task;
  if (task) {
    for (const w of task.waypoints) if (w.position) scene.add(regionMesh(w, 0x4ea8de));
    if (task.goal.position) {
      const goal = regionMesh(task.goal, 0x2dc653);
      goal.name = 'goal';
      scene.add(goal);
      extent.expandByObject(goal);
    }
  }
  return extent;
}

/** A ground grid on z = 0 spanning `extent` and the flown path, 1 m cells. */
export function addGround(scene, extent) {
  const size = Math.ceil(Math.max(extent.max.x - extent.min.x, extent.max.y - extent.min.y, 10) + 10);
  const grid = new THREE.GridHelper(size, size, 0x2f3a2f, 0x4a574a);
  grid.rotation.x = Math.PI / 2; // GridHelper lies in x-z; the ground is x-y
  const c = extent.getCenter(new THREE.Vector3());
  grid.position.set(Math.round(c.x), Math.round(c.y), 0);
  scene.add(grid);
  const ground = new THREE.Mesh(
    new THREE.PlaneGeometry(size, size),
    new THREE.MeshStandardMaterial({ color: 0x6f7f6a, roughness: 1 }),
  );
  ground.position.set(grid.position.x, grid.position.y, -0.01);
  scene.add(ground);
}
