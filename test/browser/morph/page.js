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
// The GPU's answer: three.js's own morph-target vertex shader chunks (the same code its materials
// run) on a Points copy of the geometry, each vertex writing its morphed world position into its own
// texel of a float render target, read back with readRenderTargetPixels. SwiftShader is the GPU here.
window.readbackMorph = async (url, times) => {
  const gltf = await new GLTFLoader().loadAsync(url);
  let mesh = null;
  gltf.scene.traverse((o) => { if (!mesh && o.isMesh && o.morphTargetInfluences) mesh = o; });
  const mixer = new THREE.AnimationMixer(gltf.scene);
  const action = mixer.clipAction(gltf.animations[0]);
  action.setLoop(THREE.LoopOnce, 1);
  action.clampWhenFinished = true;
  const geometry = mesh.geometry.clone();
  geometry.setIndex(null); // one point per vertex, gl_VertexID = vertex index
  const count = geometry.attributes.position.count;
  const width = 256, height = Math.ceil(count / width);
  const material = new THREE.ShaderMaterial({
    vertexShader: `
      #include <common>
      #include <morphtarget_pars_vertex>
      out vec3 vWorld;
      void main() {
        #include <begin_vertex>
        #include <morphtarget_vertex>
        vWorld = transformed; // local: the world transform is applied below, in double precision
        int x = gl_VertexID % ${width}, y = gl_VertexID / ${width};
        gl_Position = vec4((float(x) + 0.5) / ${width}.0 * 2.0 - 1.0, (float(y) + 0.5) / float(${height}) * 2.0 - 1.0, 0.0, 1.0);
        gl_PointSize = 1.0;
      }`,
    fragmentShader: `
      in vec3 vWorld;
      void main() { gl_FragColor = vec4(vWorld, 1.0); }`,
  });
  const points = new THREE.Points(geometry, material);
  points.frustumCulled = false;
  const scene = new THREE.Scene();
  scene.add(points);
  const camera = new THREE.Camera();
  const renderer = new THREE.WebGLRenderer({ canvas: document.createElement('canvas') });
  const target = new THREE.WebGLRenderTarget(width, height, { type: THREE.FloatType, format: THREE.RGBAFormat, depthBuffer: false });
  const pixels = new Float32Array(4 * width * height);
  const samples = [];
  for (const t of times) {
    action.reset().play();
    mixer.setTime(t);
    gltf.scene.updateMatrixWorld(true);
    points.morphTargetInfluences = mesh.morphTargetInfluences.slice();
    renderer.setRenderTarget(target);
    renderer.setClearColor(0x000000, 0);
    renderer.clear();
    renderer.render(scene, camera);
    renderer.readRenderTargetPixels(target, 0, 0, width, height, pixels);
    const positions = new Array(3 * count), written = [], v = new THREE.Vector3();
    for (let i = 0; i < count; i++) {
      v.set(pixels[4 * i], pixels[4 * i + 1], pixels[4 * i + 2]).applyMatrix4(mesh.matrixWorld);
      positions[3 * i] = v.x; positions[3 * i + 1] = v.y; positions[3 * i + 2] = v.z;
      if (pixels[4 * i + 3] !== 1) written.push(i);
    }
    samples.push({ t, positions, unwritten: written.length });
  }
  renderer.setRenderTarget(null);
  const gl = renderer.getContext(), info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  renderer.dispose();
  return { gl: renderer.capabilities.isWebGL2 ? 'webgl2' : 'webgl1', renderer: name, samples };
};
window.morphReady = true;
