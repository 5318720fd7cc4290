import * as THREE from 'three';
import { TeapotGeometry } from 'three/examples/jsm/geometries/TeapotGeometry.js';
import { Lattice } from '../../../src/core/index.js';
import { CpuDeformBackend, GpuDeformBackend, ObjectDeformer } from '../../../src/three/index.js';

export const SCENE_SIZE = { width: 320, height: 240 };

export interface ImageDiff {
  /** Mean absolute difference per channel, 0..255. */
  mean: number;
  /** Share of pixels whose largest channel difference exceeds 24. */
  changed: number;
}

export interface LookReport {
  name: string;
  cpuVsGpu: ImageDiff;
  gpuVsRest: ImageDiff;
}

export interface SceneReport {
  looks: LookReport[];
  /** The GPU mesh with three's default (undeformed) shadow material: how far off the shadow would be. */
  cpuVsGpuRestShadow: ImageDiff;
  /** A drag after the first frame: texel ranges queued, sent by texSubImage2D, and the picture the CPU's. */
  drag: { rangesQueued: number; rangesAfterRender: number; cpuVsGpu: ImageDiff; gpuVsBefore: ImageDiff };
  /** The programs three.js compiled (the patched ones share per shape and variant). */
  programs: number;
}

/** A checker texture made in place (no file): the material's map must keep working on the deformed mesh. */
function checker(): THREE.DataTexture {
  const n = 64, data = new Uint8Array(4 * n * n);
  for (let y = 0; y < n; y++) for (let x = 0; x < n; x++) {
    const on = ((x >> 3) + (y >> 3)) % 2 === 0, o = 4 * (y * n + x);
    data[o] = on ? 240 : 40; data[o + 1] = on ? 200 : 90; data[o + 2] = on ? 60 : 160; data[o + 3] = 255;
  }
  const t = new THREE.DataTexture(data, n, n);
  t.colorSpace = THREE.SRGBColorSpace;
  t.wrapS = t.wrapT = THREE.RepeatWrapping;
  t.magFilter = THREE.NearestFilter;
  t.needsUpdate = true;
  return t;
}

/** A lattice around the teapot, its top bent sideways and its middle pinched: a deformation that shows. */
function bentLattice(box: THREE.Box3, fade?: number): Lattice {
  const size = box.getSize(new THREE.Vector3()).multiplyScalar(1.1);
  const origin = box.getCenter(new THREE.Vector3()).addScaledVector(size, -0.5);
  const lattice = new Lattice({
    frame: { origin: origin.toArray(), axes: [[size.x, 0, 0], [0, size.y, 0], [0, 0, size.z]] }, counts: [4, 4, 4], basis: 'bernstein',
    ...(fade ? { outside: 'falloff' as const, falloff: { distance: fade } } : {}),
  });
  for (let q = 0; q < lattice.count; q++) {
    const [i, j, k] = lattice.ijk(q);
    const p = lattice.getPoint(q);
    const up = j / 3;
    const pinch = j === 1 || j === 2 ? 0.75 : 1;
    const cx = origin.x + size.x / 2, cz = origin.z + size.z / 2;
    lattice.setPoint(q, [cx + (p[0] - cx) * pinch + 0.9 * up * up, p[1] + 0.25 * up, cz + (p[2] - cz) * pinch]);
    void i; void k;
  }
  return lattice;
}

function makeScene(model: THREE.Object3D): { scene: THREE.Scene; camera: THREE.PerspectiveCamera } {
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x303848);
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(8, 8), new THREE.MeshStandardMaterial({ color: 0xc8c8c8 }));
  ground.rotation.x = -Math.PI / 2;
  ground.position.y = -0.62;
  ground.receiveShadow = true;
  scene.add(ground);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x404040, 1.2));
  const sun = new THREE.DirectionalLight(0xffffff, 2.5);
  sun.position.set(-1.5, 4, 1.5);
  sun.castShadow = true;
  sun.shadow.mapSize.set(1024, 1024);
  Object.assign(sun.shadow.camera, { left: -3, right: 3, top: 3, bottom: -3, near: 0.5, far: 12 });
  scene.add(sun);
  scene.add(model);
  const camera = new THREE.PerspectiveCamera(40, SCENE_SIZE.width / SCENE_SIZE.height, 0.1, 50);
  camera.position.set(0.6, 1.6, 4.6);
  camera.lookAt(0.3, 0, 0);
  return { scene, camera };
}

function teapot(map: THREE.Texture): THREE.Mesh {
  const mesh = new THREE.Mesh(new TeapotGeometry(0.6, 10), new THREE.MeshStandardMaterial({ map, roughness: 0.55, metalness: 0.1 }));
  mesh.castShadow = true;
  return mesh;
}

function diff(a: Uint8Array, b: Uint8Array): ImageDiff {
  let sum = 0, changed = 0, n = 0;
  const { width, height } = SCENE_SIZE;
  for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) {
    const o = 4 * (y * width + x);
    let worst = 0;
    for (let c = 0; c < 3; c++) { const d = Math.abs(a[o + c]! - b[o + c]!); sum += d; worst = Math.max(worst, d); }
    if (worst > 24) changed++;
    n++;
  }
  return { mean: sum / (3 * n), changed: changed / n };
}

/** Pixels of the last frame, rows bottom-up as WebGL gives them (row 0 = the bottom of the image). */
function pixels(renderer: THREE.WebGLRenderer): Uint8Array {
  const gl = renderer.getContext();
  const out = new Uint8Array(4 * SCENE_SIZE.width * SCENE_SIZE.height);
  gl.readPixels(0, 0, SCENE_SIZE.width, SCENE_SIZE.height, gl.RGBA, gl.UNSIGNED_BYTE, out);
  return out;
}

function show(data: Uint8Array, label: string): void {
  const { width, height } = SCENE_SIZE;
  const canvas = document.createElement('canvas');
  canvas.width = width; canvas.height = height; canvas.title = label;
  const flipped = new Uint8ClampedArray(data.length);
  for (let y = 0; y < height; y++) flipped.set(data.subarray(4 * width * (height - 1 - y), 4 * width * (height - y)), 4 * width * y);
  const ctx = canvas.getContext('2d')!;
  ctx.putImageData(new ImageData(flipped, width, height), 0, 0);
  ctx.fillStyle = '#fff'; ctx.font = '14px sans-serif'; ctx.fillText(label, 8, 18);
  document.body.appendChild(canvas);
}

/** One look of the teapot: its material, and whether it shows its own vertex colours or the volume colours. */
interface Look {
  name: string;
  material(map: THREE.Texture): THREE.Material;
  ownColors?: boolean;
  volumeColors?: boolean;
  /** Per-vertex weights × strength 0.9 on a falloff lattice around the lower 60 % (the top in the shell). */
  weighted?: boolean;
}

const LOOKS: Look[] = [
  { name: 'standard + map', material: (map) => new THREE.MeshStandardMaterial({ map, roughness: 0.55, metalness: 0.1 }) },
  { name: 'phong + vertex colours', material: () => new THREE.MeshPhongMaterial({ vertexColors: true, shininess: 60 }), ownColors: true },
  { name: 'volume colours (det J)', material: () => new THREE.MeshStandardMaterial({ roughness: 0.7 }), volumeColors: true },
  { name: 'weights + falloff', material: (map) => new THREE.MeshStandardMaterial({ map, roughness: 0.55, metalness: 0.1 }), weighted: true },
];

/** Weights across the teapot: 0 on its left quarter (untouched), rising to 1 on the right. */
function sideWeights(mesh: THREE.Mesh): Float32Array {
  const pos = mesh.geometry.getAttribute('position');
  const box = new THREE.Box3().setFromBufferAttribute(pos as THREE.BufferAttribute);
  return Float32Array.from({ length: pos.count }, (_, i) => Math.min(1, Math.max(0, ((pos.getX(i) - box.min.x) / (box.max.x - box.min.x) - 0.25) / 0.5)));
}

function paint(mesh: THREE.Mesh): void {
  const pos = mesh.geometry.getAttribute('position');
  const col = new Float32Array(3 * pos.count);
  for (let i = 0; i < pos.count; i++) {
    col[3 * i] = 0.5 + 0.5 * Math.sin(4 * pos.getX(i)); col[3 * i + 1] = 0.5 + 0.5 * pos.getY(i); col[3 * i + 2] = 0.6;
  }
  mesh.geometry.setAttribute('color', new THREE.BufferAttribute(col, 3));
}

/**
 * A drag on the GPU path after its first frame: the moved control points go up as texel ranges (three.js's
 * texSubImage2D path), and the result must be the CPU backend's picture of the new lattice.
 */
function dragStep(start: Lattice, map: THREE.Texture, draw: (mesh: THREE.Mesh) => Uint8Array): SceneReport['drag'] {
  const lattice = start.clone();
  const gpuMesh = teapot(map);
  const g = gpuMesh.geometry;
  const binding = new GpuDeformBackend().bind(lattice, g.getAttribute('position').array as Float32Array, g.getAttribute('normal').array as Float32Array);
  binding.shader.attach(gpuMesh);
  const before = draw(gpuMesh); // the whole texture goes up here
  const moved = [lattice.index(3, 3, 0), lattice.index(3, 3, 1), lattice.index(0, 3, 3)];
  for (const q of moved) {
    const p = lattice.getPoint(q);
    lattice.setPoint(q, [p[0] + 0.5, p[1] + 0.4, p[2] - 0.3]);
  }
  binding.update(lattice, moved, { positions: new Float32Array(0) });
  const rangesQueued = binding.displacements.texture.updateRanges.length;
  const after = draw(gpuMesh);
  const rangesAfterRender = binding.displacements.texture.updateRanges.length;
  const cpuMesh = teapot(map);
  const deformer = new ObjectDeformer(cpuMesh, new CpuDeformBackend());
  deformer.bind(lattice);
  deformer.deform(lattice, true);
  const cpu = draw(cpuMesh);
  show(after, 'GPU after a drag (sub-upload)');
  binding.dispose();
  return { rangesQueued, rangesAfterRender, cpuVsGpu: diff(cpu, after), gpuVsBefore: diff(before, after) };
}

/**
 * Renders the same bent teapot (textured MeshStandardMaterial, shadow from a directional light on a ground
 * plane) in one renderer: at rest, deformed by the CPU backend (ObjectDeformer), deformed by the GPU
 * backend (attach + sync), and in two more looks (vertex colours on Phong; volume colours). Shows them side
 * by side and reports the pixel differences.
 */
export function renderComparison(): SceneReport {
  const canvas = document.createElement('canvas');
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
  renderer.setPixelRatio(1);
  renderer.setSize(SCENE_SIZE.width, SCENE_SIZE.height, false);
  renderer.shadowMap.enabled = true;
  renderer.shadowMap.type = THREE.PCFShadowMap;
  const map = checker();
  const draw = (mesh: THREE.Mesh): Uint8Array => {
    const view = makeScene(mesh);
    renderer.render(view.scene, view.camera);
    return pixels(renderer);
  };

  const rest = teapot(map);
  const restPixels = draw(rest);
  const restBox = new THREE.Box3().setFromObject(rest);
  const lattice = bentLattice(restBox);
  const lower = restBox.clone();
  lower.max.y = lower.min.y + 0.6 * (restBox.max.y - restBox.min.y);
  const fading = bentLattice(lower, 0.5 * (restBox.max.y - restBox.min.y));
  show(restPixels, 'rest');

  const looks: LookReport[] = [];
  let restShadow: ImageDiff | undefined;
  for (const look of LOOKS) {
    const cpuMesh = teapot(map), gpuMesh = teapot(map);
    cpuMesh.material = look.material(map); gpuMesh.material = look.material(map);
    if (look.ownColors) { paint(cpuMesh); paint(gpuMesh); }
    const deformer = new ObjectDeformer(cpuMesh, new CpuDeformBackend());
    const l = look.weighted ? fading : lattice;
    const weights = look.weighted ? { weights: sideWeights(gpuMesh), strength: 0.9 } : undefined;
    deformer.bind(l);
    if (weights) { deformer.setWeights(weights.weights); deformer.setWeightStrength(weights.strength); }
    if (look.volumeColors) {
      // the CPU path writes a colour attribute and needs a material that shows vertex colours
      (cpuMesh.material as THREE.MeshStandardMaterial).vertexColors = true;
      deformer.setVolumeColors(true, 0.5);
    }
    deformer.deform(l, true);
    const cpuPixels = draw(cpuMesh);

    const g = gpuMesh.geometry;
    const binding = new GpuDeformBackend().bind(l, g.getAttribute('position').array as Float32Array, g.getAttribute('normal').array as Float32Array, undefined, weights);
    binding.shader.attach(gpuMesh);
    if (look.volumeColors) binding.shader.setVolumeColors(true, 0.5);
    binding.sync(l, { positions: new Float32Array(0) });
    const gpuPixels = draw(gpuMesh);
    show(cpuPixels, `CPU: ${look.name}`);
    show(gpuPixels, `GPU: ${look.name}`);
    looks.push({ name: look.name, cpuVsGpu: diff(cpuPixels, gpuPixels), gpuVsRest: diff(restPixels, gpuPixels) });
    if (!restShadow) {
      // without the patched depth material the shadow map sees the rest shape
      gpuMesh.customDepthMaterial = undefined;
      const unpatched = draw(gpuMesh);
      show(unpatched, 'GPU, unpatched shadow');
      restShadow = diff(cpuPixels, unpatched);
    }
    binding.dispose();
  }
  const drag = dragStep(lattice, map, draw);
  const programs = renderer.info.programs?.length ?? 0;
  renderer.dispose();
  return { looks, cpuVsGpuRestShadow: restShadow!, drag, programs };
}
