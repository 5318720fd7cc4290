import { renderComparison, type SceneReport } from './scene.js';
import { runTransformFeedback, type TfJob, type TfResult } from './transformFeedback.js';

/** What the GPU tests call in the page (window.__gpu). */
export interface GpuTestPage {
  transformFeedback(job: TfJob): TfResult;
  renderComparison(): SceneReport;
}

const canvas = document.createElement('canvas');
canvas.width = 1;
canvas.height = 1;
const gl = canvas.getContext('webgl2');

const api: GpuTestPage = {
  transformFeedback(job) {
    if (!gl) throw new Error('no WebGL2');
    return runTransformFeedback(gl, job);
  },
  renderComparison,
};
(window as unknown as { __gpu: GpuTestPage }).__gpu = api;
