// An independent sampler: three.js's GLTFLoader.parse + AnimationMixer play the file's first animation
// on node 0 and compare node 0's local matrix at every given time with quatskull's pose converted to
// glTF axes (M·W·M, M = diag(1, 1, −1)). Exits 1 when any element differs by more than 1e-5 or when
// fewer than 500 times are given, 2 on usage errors.
//   node three_sample.mjs FILE.glb POSES.jsonl [ROTATION_TOLERANCE]
// POSES.jsonl: one JSON object per line with "time", "translation", "scale", "rotation" and "world"
// (16 numbers, column-major), as printed by `quatskull pose`.
// With ROTATION_TOLERANCE (radians), for files whose rotation channel only approximates quatskull's
// curve (an export of "cubic" keyframes: SQUAD written as LINEAR samples, gltf_export.h), the matrices
// are not compared; translation and scale must still agree within 1e-5 and the rotation's angle from
// quatskull's within ROTATION_TOLERANCE.
import fs from 'node:fs';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const [file, posesFile, rotationArg] = process.argv.slice(2);
const rotationTolerance = rotationArg === undefined ? null : Number(rotationArg);
if (!file || !posesFile || (rotationTolerance !== null && !(rotationTolerance > 0))) {
  console.error('usage: node three_sample.mjs FILE.glb POSES.jsonl [ROTATION_TOLERANCE]');
  process.exit(2);
}
const poses = fs.readFileSync(posesFile, 'utf8').split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l));
const bytes = fs.readFileSync(file);
const gltf = await new Promise((resolve, reject) =>
  new GLTFLoader().parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '', resolve, reject));
const node = await gltf.parser.getDependency('node', 0);
const clip = gltf.animations[0];
const mixer = new THREE.AnimationMixer(gltf.scene);
const action = mixer.clipAction(clip);
action.setLoop(THREE.LoopOnce, 1);
action.clampWhenFinished = true;
action.play();

const mirror = [1, 1, -1, 1];
// Angle of the rotation from p to q (unit, [x, y, z, w]): 4·asin(‖q − p‖/2) with q on p's side, well
// conditioned near 0 where 2·acos|p·q| is not.
function angle(p, q) {
  const s = p.reduce((a, v, i) => a + v * q[i], 0) < 0 ? -1 : 1;
  const d = Math.hypot(...p.map((v, i) => s * q[i] - v));
  return 4 * Math.asin(Math.min(1, d / 2));
}
const worst = { element: [0, 0], translation: [0, 0], scale: [0, 0], rotation: [0, 0] };
const note = (what, d, t) => {
  if (!(d <= worst[what][0])) worst[what] = [d, t];
};
for (const p of poses) {
  // A LoopOnce action that reached its end stays paused; reset() lets setTime() move it again.
  action.reset();
  mixer.setTime(p.time);
  node.updateMatrix();
  if (rotationTolerance === null) {
    const got = node.matrix.elements;  // column-major, like quatskull's "world"
    for (let c = 0; c < 4; ++c)
      for (let r = 0; r < 4; ++r) note('element', Math.abs(got[c * 4 + r] - p.world[c * 4 + r] * mirror[r] * mirror[c]), p.time);
    continue;
  }
  const pos = node.position.toArray(), scl = node.scale.toArray();
  for (let i = 0; i < 3; ++i) {
    note('translation', Math.abs(pos[i] - p.translation[i] * mirror[i]), p.time);
    note('scale', Math.abs(scl[i] - p.scale[i]), p.time);
  }
  // M·R·M is the rotation about (−x, −y, z) by the same angle: quaternion (−x, −y, z, w).
  const [x, y, z, w] = p.rotation;
  note('rotation', angle(node.quaternion.toArray(), [-x, -y, z, w]), p.time);
}
const tracks = clip.tracks.map((t) => `${t.name} ${t.getInterpolation() === THREE.InterpolateDiscrete ? 'STEP' :
  t.createInterpolant().constructor.name.includes('CubicSpline') ? 'CUBICSPLINE' : 'LINEAR'} ${t.times.length} keys`);
console.log(`${file}: three.js r${THREE.REVISION}, ${poses.length} times, tracks: ${tracks.join(', ')}`);
const checks = rotationTolerance === null ? [['element', 1e-5]] :
  [['translation', 1e-5], ['scale', 1e-5], ['rotation', rotationTolerance]];
let ok = poses.length >= 500;
for (const [what, limit] of checks) {
  const [d, t] = worst[what];
  console.log(`${file}: largest ${what} difference ${d.toExponential(3)} at t = ${t} (limit ${limit})`);
  ok = ok && d <= limit;
}
if (poses.length < 500) console.log(`${file}: only ${poses.length} times; at least 500 are needed`);
console.log(ok ? '1 passed, 0 failed' : '0 passed, 1 failed');
process.exit(ok ? 0 : 1);
