// Loads a GLB with three.js's GLTFLoader, plays its first animation with an AnimationMixer and
// reports, at each requested time, the morph influences and the morphed vertices in world space.
// Positions come from Mesh.getVertexPosition (three.js's own CPU morph: base + Σ influence·delta,
// the sum the vertex shader does); normals are morphed the same way from geometry.morphAttributes.
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';

window.sampleMorph = async (url, times) => {
  const gltf = await new GLTFLoader().loadAsync(url);
  let mesh = null;
  gltf.scene.traverse((o) => { if (!mesh && o.isMesh && o.morphTargetInfluences) mesh = o; });
  if (!mesh) throw new Error('no mesh with morph targets');
  const clip = gltf.animations[0];
  const mixer = new THREE.AnimationMixer(gltf.scene);
  const action = mixer.clipAction(clip);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const geometry = mesh.geometry;
  const count = geometry.attributes.position.count;
  const normal = geometry.attributes.normal, morphNormals = geometry.morphAttributes.normal ?? [];
  const v = new THREE.Vector3(), n = new THREE.Vector3(), d = new THREE.Vector3();
  const normalMatrix = new THREE.Matrix3();
  const samples = [];
  for (const t of times) {
    action.reset().play(); // a LoopOnce action that reached its end stays finished otherwise
    mixer.setTime(t);
    gltf.scene.updateMatrixWorld(true);
    normalMatrix.getNormalMatrix(mesh.matrixWorld);
    const influences = Array.from(mesh.morphTargetInfluences);
    const positions = new Array(3 * count), normals = new Array(normal ? 3 * count : 0);
    for (let i = 0; i < count; i++) {
      mesh.getVertexPosition(i, v).applyMatrix4(mesh.matrixWorld);
      positions[3 * i] = v.x; positions[3 * i + 1] = v.y; positions[3 * i + 2] = v.z;
      if (!normal) continue;
      n.fromBufferAttribute(normal, i);
      morphNormals.forEach((attribute, k) => n.addScaledVector(d.fromBufferAttribute(attribute, i), influences[k]));
      n.applyMatrix3(normalMatrix).normalize();
      normals[3 * i] = n.x; normals[3 * i + 1] = n.y; normals[3 * i + 2] = n.z;
    }
    samples.push({ t, influences, positions, normals });
  }
  return {
    targets: geometry.morphAttributes.position.length,
    relative: geometry.morphTargetsRelative,
    targetNames: Object.keys(mesh.morphTargetDictionary),
    duration: clip.duration,
    samples,
  };
};
window.morphReady = true;
