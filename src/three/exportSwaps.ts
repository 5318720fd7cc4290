import * as THREE from 'three';

/** What an export swapped into the meshes for its work (attributes, materials), and puts back afterwards. */
export class ExportSwaps {
  private readonly attributes: { geometry: THREE.BufferGeometry; name: string; attribute: THREE.BufferAttribute | THREE.InterleavedBufferAttribute }[] = [];
  private readonly materials: { mesh: THREE.Mesh; material: THREE.Material | THREE.Material[] }[] = [];

  /** Shows `array` (3 floats a vertex) as `name` where the geometry has that attribute; nothing otherwise. */
  setAttribute(geometry: THREE.BufferGeometry, name: string, array: ArrayLike<number> | undefined): void {
    const attribute = geometry.getAttribute(name);
    if (!attribute || !array) return;
    this.attributes.push({ geometry, name, attribute });
    geometry.setAttribute(name, new THREE.BufferAttribute(array as Float32Array, 3));
  }

  deleteAttribute(geometry: THREE.BufferGeometry, name: string): void {
    const attribute = geometry.getAttribute(name);
    if (!attribute) return;
    this.attributes.push({ geometry, name, attribute });
    geometry.deleteAttribute(name);
  }

  setMaterial(mesh: THREE.Mesh, material: THREE.Material | THREE.Material[]): void {
    this.materials.push({ mesh, material: mesh.material });
    mesh.material = material;
  }

  restore(): void {
    // last swapped first: whatever was swapped twice ends as it was before the first
    for (const s of this.attributes.reverse()) s.geometry.setAttribute(s.name, s.attribute);
    for (const d of this.materials.reverse()) d.mesh.material = d.material;
    this.attributes.length = 0;
    this.materials.length = 0;
  }
}
