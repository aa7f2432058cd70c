// An independent player for skeletons and skins: three.js's GLTFLoader.parse + AnimationMixer
// (LoopOnce, clampWhenFinished) play the selected animation(s) of FILE on its whole scene, and at each
// time of DUMP (skin_dump's output: quatskull's loader and skeleton jobs) every joint's matrixWorld and,
// for a skinned mesh, SkinnedMesh.getVertexPosition (linear blend skinning) in world space are
// compared with quatskull's after mirroring z (S·M·S, S = diag(1, 1, −1, 1); positions (x, y, −z)).
// Exits 1 when any number differs by more than 1e-5 relative (|a − b| <= 1e-5·max(1, |b|)), 2 on
// usage errors.
//   node three_skin.mjs FILE.glb ANIMATION DUMP.jsonl     (ANIMATION: a name, an index or "all")
import fs from 'node:fs';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const [file, animation, dumpFile] = process.argv.slice(2);
if (!file || !animation || !dumpFile) {
  console.error('usage: node three_skin.mjs FILE.glb ANIMATION DUMP.jsonl');
  process.exit(2);
}
const dump = fs.readFileSync(dumpFile, 'utf8').split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l));
const bytes = fs.readFileSync(file);
const gltf = await new Promise((resolve, reject) =>
  new GLTFLoader().parse(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength), '', resolve, reject));
const clips = animation === 'all' ? gltf.animations
  : /^[0-9]+$/.test(animation) ? [gltf.animations[Number(animation)]]
  : gltf.animations.filter((c) => c.name === animation);
if (clips.length === 0 || clips.includes(undefined)) {
  console.error(`${file}: no animation ${animation}`);
  process.exit(2);
}
const mixer = new THREE.AnimationMixer(gltf.scene);
const actions = clips.map((clip) => {
  const a = mixer.clipAction(clip);
  a.setLoop(THREE.LoopOnce, 1);
  a.clampWhenFinished = true;
  return a.play();
});
const nodes = await Promise.all(dump[0].joints.map((j) => gltf.parser.getDependency('node', j.node)));
let skinned = null;
gltf.scene.traverse((o) => { if (o.isSkinnedMesh && !skinned) skinned = o; });
if (!!skinned !== ('vertices' in dump[0])) {
  console.error(`${file}: three.js ${skinned ? 'has' : 'has no'} skinned mesh, the dump disagrees`);
  process.exit(1);
}

const mirror = [1, 1, -1, 1];
const worst = { joint: [0, 0, ''], vertex: [0, 0, ''] };
const note = (what, got, want, t, where) => {
  const d = Math.abs(got - want) / Math.max(1, Math.abs(want));
  if (!(d <= worst[what][0])) worst[what] = [d, t, where];
};
let vertexCount = 0;
for (const p of dump) {
  // A LoopOnce action that reached its end stays paused; reset() lets setTime() move it again.
  for (const a of actions) a.reset();
  mixer.setTime(p.time);
  gltf.scene.updateMatrixWorld(true);
  p.joints.forEach((j, k) => {
    const e = nodes[k].matrixWorld.elements;  // column-major, like quatskull's
    for (let c = 0; c < 4; ++c)
      for (let r = 0; r < 4; ++r) note('joint', e[c * 4 + r] * mirror[r] * mirror[c], j.world[c * 4 + r], p.time, `node ${j.node}`);
  });
  if (!skinned) continue;
  const count = skinned.geometry.attributes.position.count;
  if (count !== p.vertices.length) {
    console.error(`${file}: three.js has ${count} vertices, quatskull ${p.vertices.length}`);
    process.exit(1);
  }
  vertexCount = count;
  const v = new THREE.Vector3();
  for (let i = 0; i < count; ++i) {
    skinned.getVertexPosition(i, v).applyMatrix4(skinned.matrixWorld);
    const [x, y, z] = p.vertices[i];
    note('vertex', v.x, x, p.time, `vertex ${i}`);
    note('vertex', v.y, y, p.time, `vertex ${i}`);
    note('vertex', -v.z, z, p.time, `vertex ${i}`);
  }
}
const tracks = clips.flatMap((c) => c.tracks.map((t) => `${t.name} ${t.createInterpolant().constructor.name.replace('Interpolant', '')}`));
console.log(`${file} (${animation}): three.js r${THREE.REVISION}, ${dump.length} times, ${nodes.length} joints, ` +
  `${vertexCount} vertices; tracks: ${tracks.join(', ')}`);
let ok = dump.length >= 10;
for (const what of skinned ? ['joint', 'vertex'] : ['joint']) {
  const [d, t, where] = worst[what];
  console.log(`${file}: largest ${what} difference ${d.toExponential(3)} (relative) at t = ${t}, ${where} (limit 1e-5)`);
  ok = ok && d <= 1e-5;
}
console.log(ok ? '1 passed, 0 failed' : '0 passed, 1 failed');
process.exit(ok ? 0 : 1);
