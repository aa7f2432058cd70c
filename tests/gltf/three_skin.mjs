// An independent player for skeletons and skins: three.js's GLTFLoader.parse + AnimationMixer
// (LoopOnce, clampWhenFinished) play the selected animation(s) of FILE on its whole scene, and at each
// time of DUMP (skin_dump's output: quatskull's loader and skeleton jobs) every joint's matrixWorld and,
// for a skinned mesh, SkinnedMesh.getVertexPosition (linear blend skinning) in world space are
// compared with quatskull's after mirroring z (S·M·S, S = diag(1, 1, −1, 1); positions (x, y, −z)).
// Exits 1 when any number differs by more than 1e-5 relative (|a − b| <= 1e-5·max(1, |b|)), 2 on
// usage errors.
//   node three_skin.mjs FILE.glb ANIMATION DUMP.jsonl     (ANIMATION: a name, an index or "all")
// With NODE (an index), DUMP is `quatskull pose --node NODE` output instead: its "world" is compared
// with that node's matrixWorld.
//   node three_skin.mjs FILE.glb ANIMATION POSES.jsonl NODE
// With NODE "model", DUMP is `quatskull pose --model FILE --joints --vertices` output: each joint's
// "world" is compared with the matrixWorld of the node of that name, and for a file without a skinned
// mesh (a node tree, played as a one-influence skin) the vertices with every mesh's own positions times
// its matrixWorld, meshes in scene order (three.js's traverse: parents before children).
//   node three_skin.mjs FILE.glb ANIMATION POSES.jsonl model
import fs from 'node:fs';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';

const [file, animation, dumpFile, poseNode] = process.argv.slice(2);
if (!file || !animation || !dumpFile) {
  console.error('usage: node three_skin.mjs FILE.glb ANIMATION DUMP.jsonl');
  process.exit(2);
}
const lines = fs.readFileSync(dumpFile, 'utf8').split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l));
// pose lines as a dump of one joint, or of every joint (by name) and the vertices
const modelMode = poseNode === 'model';
const dump = poseNode === undefined || modelMode ? lines
  : lines.map((p) => ({ time: p.time, joints: [{ node: Number(poseNode), world: p.world }] }));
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
const nodes = modelMode ? dump[0].joints.map((j) => gltf.scene.getObjectByName(j.name))
  : await Promise.all(dump[0].joints.map((j) => gltf.parser.getDependency('node', j.node)));
if (nodes.includes(undefined)) {
  console.error(`${file}: a joint of the dump is no node of three.js's scene`);
  process.exit(1);
}
let skinned = null;
const meshes = [];
gltf.scene.traverse((o) => {
  if (o.isSkinnedMesh && !skinned) skinned = o;
  if (o.isMesh) meshes.push(o);
});
const rigid = modelMode && !skinned;  // a node tree: every mesh at its node's world
if (!!(skinned || rigid) !== ('vertices' in dump[0])) {
  console.error(`${file}: three.js ${skinned ? 'has' : 'has no'} skinned mesh, the dump disagrees`);
  process.exit(1);
}
// Vertex i at the current time in three.js's world space.
const vertexCountOf = () => skinned ? skinned.geometry.attributes.position.count
  : meshes.reduce((n, m) => n + m.geometry.attributes.position.count, 0);
const worldVertex = (i, v) => {
  if (skinned) return skinned.getVertexPosition(i, v).applyMatrix4(skinned.matrixWorld);
  for (const m of meshes) {
    const pos = m.geometry.attributes.position;
    if (i < pos.count) return v.fromBufferAttribute(pos, i).applyMatrix4(m.matrixWorld);
    i -= pos.count;
  }
  return v;
};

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
      for (let r = 0; r < 4; ++r) note('joint', e[c * 4 + r] * mirror[r] * mirror[c], j.world[c * 4 + r], p.time, `node ${j.node ?? j.name}`);
  });
  if (!skinned && !rigid) continue;
  const count = vertexCountOf();
  if (count !== p.vertices.length) {
    console.error(`${file}: three.js has ${count} vertices, quatskull ${p.vertices.length}`);
    process.exit(1);
  }
  vertexCount = count;
  const v = new THREE.Vector3();
  for (let i = 0; i < count; ++i) {
    worldVertex(i, v);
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
for (const what of skinned || rigid ? ['joint', 'vertex'] : ['joint']) {
  const [d, t, where] = worst[what];
  console.log(`${file}: largest ${what} difference ${d.toExponential(3)} (relative) at t = ${t}, ${where} (limit 1e-5)`);
  ok = ok && d <= 1e-5;
}
console.log(ok ? '1 passed, 0 failed' : '0 passed, 1 failed');
process.exit(ok ? 0 : 1);
