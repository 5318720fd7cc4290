import type * as THREE from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { SceneModel } from '../model/sceneModel.js';

/** What a tool that works by pointer on the model in the viewport (surface tool, weight paint) needs from the editor. */
export interface ViewportToolHost {
  readonly canvas: HTMLCanvasElement;
  readonly camera: THREE.Camera;
  readonly controls: OrbitControls;
  ready(): boolean;
  model(): SceneModel | null;
  /** The gizmo has the pointer: the tool leaves this press alone. */
  gizmoWantsPointer(): boolean;
}
