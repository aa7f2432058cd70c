// An independent sampler: three.js's GLTFLoader.parse + AnimationMixer play the file's first animation
// on node 0 and compare node 0's local matrix at every given time with quatskull's pose converted to
// glTF axes (M·W·M, M = diag(1, 1, −1)). Exits 1 when any element differs by more than 1e-5 or when
// fewer than 500 times are given, 2 on usage errors.
//   node three_sample.mjs FILE.glb POSES.jsonl
// POSES.jsonl: one JSON object per line with "time" and "world" (16 numbers, column-major), as printed
// by `quatskull pose`.
import fs from 'node:fs';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const [file, posesFile] = process.argv.slice(2);
if (!file || !posesFile) {
  console.error('usage: node three_sample.mjs FILE.glb POSES.jsonl');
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
let worst = 0, worstTime = 0;
for (const p of poses) {
  // A LoopOnce action that reached its end stays paused; reset() lets setTime() move it again.
  action.reset();
  mixer.setTime(p.time);
  node.updateMatrix();
  const got = node.matrix.elements;  // column-major, like quatskull's "world"
  for (let c = 0; c < 4; ++c)
    for (let r = 0; r < 4; ++r) {
      const expected = p.world[c * 4 + r] * mirror[r] * mirror[c];
      const d = Math.abs(got[c * 4 + r] - expected);
      if (!(d <= worst)) {
        worst = d;
        worstTime = p.time;
      }
    }
}
const tracks = clip.tracks.map((t) => `${t.name} ${t.getInterpolation() === THREE.InterpolateDiscrete ? 'STEP' :
  t.createInterpolant().constructor.name.includes('CubicSpline') ? 'CUBICSPLINE' : 'LINEAR'} ${t.times.length} keys`);
console.log(`${file}: three.js r${THREE.REVISION}, ${poses.length} times, tracks: ${tracks.join(', ')}`);
console.log(`${file}: largest difference ${worst.toExponential(3)} at t = ${worstTime}`);
const ok = poses.length >= 500 && worst <= 1e-5;
if (poses.length < 500) console.log(`${file}: only ${poses.length} times; at least 500 are needed`);
console.log(ok ? '1 passed, 0 failed' : '0 passed, 1 failed');
process.exit(ok ? 0 : 1);
