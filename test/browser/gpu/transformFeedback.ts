/**
 * Runs the generated deformation GLSL (deformationGlsl, the text the material patcher injects) as a
 * transform-feedback program in WebGL2 and reads back what the vertex stage computed: the full path
 * (ffdDeform: position, normal, det J) and the shadow passes' position-only path (ffdDeformPosition).
 */
export interface TfJob {
  glsl: string;
  count: number;
  /** Encoded local coordinates, rest positions and rest normals, 3 floats a point (float32 bytes, base64). */
  local: string;
  position: string;
  normal: string;
  texWidth: number;
  texHeight: number;
  /** RGBA32F texels of the displacement texture (base64). */
  texels: string;
  /** mat3 uniforms, column-major (GLSL order). */
  dual: number[];
  toRoot: number[];
  toLocal: number[];
  /** Weighted programs: w per point (float32 bytes, base64), strength, invert; falloff: the axes (column-major) and d. */
  weight?: string;
  strength?: number;
  invertWeights?: boolean;
  axes?: number[];
  falloffDistance?: number;
}

/** Float32 arrays travel as base64: a JSON array of a 64³ lattice's million numbers is slow to pass. */
export interface TfResult {
  position: string;
  normal: string;
  detJ: string;
  positionOnly: string;
  /** Wall time of compile + link, and of the draw + read-back (ms, in the page). */
  compileMs: number;
  runMs: number;
}

function fromBase64(text: string): Float32Array {
  const bytes = Uint8Array.from(atob(text), (c) => c.charCodeAt(0));
  return new Float32Array(bytes.buffer);
}

function toBase64(data: Float32Array): string {
  const bytes = new Uint8Array(data.buffer, data.byteOffset, data.byteLength);
  let text = '';
  for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(text);
}

const OUTPUTS = ['outPosition', 'outNormal', 'outDetJ', 'outPositionOnly'] as const;
const SIZES = [3, 3, 1, 3];

function vertexSource(glsl: string): string {
  return `#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
${glsl}
in vec3 ffdLocal;
in vec3 position;
in vec3 normal;
out vec3 outPosition;
out vec3 outNormal;
out float outDetJ;
out vec3 outPositionOnly;
void main() {
  mat3 jLocal;
  ffdDeform(ffdLocal, position, normal, outPosition, outNormal, outDetJ, jLocal);
  ffdDeformPosition(ffdLocal, position, outPositionOnly);
  gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
}
`;
}

const FRAGMENT = `#version 300 es
precision highp float;
out vec4 colour;
void main() { colour = vec4(0.0); }
`;

function compile(gl: WebGL2RenderingContext, type: number, source: string): WebGLShader {
  const shader = gl.createShader(type)!;
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) throw new Error(`shader: ${gl.getShaderInfoLog(shader)}`);
  return shader;
}

export function runTransformFeedback(gl: WebGL2RenderingContext, job: TfJob): TfResult {
  const t0 = performance.now();
  const program = gl.createProgram()!;
  const vs = compile(gl, gl.VERTEX_SHADER, vertexSource(job.glsl));
  const fs = compile(gl, gl.FRAGMENT_SHADER, FRAGMENT);
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.transformFeedbackVaryings(program, [...OUTPUTS], gl.SEPARATE_ATTRIBS);
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(`link: ${gl.getProgramInfoLog(program)}`);
  gl.useProgram(program);
  const t1 = performance.now();

  const vao = gl.createVertexArray();
  gl.bindVertexArray(vao);
  const buffers: WebGLBuffer[] = [];
  const attribute = (name: string, data: string, size = 3): void => {
    const loc = gl.getAttribLocation(program, name);
    const buffer = gl.createBuffer()!;
    buffers.push(buffer);
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, fromBase64(data), gl.STATIC_DRAW);
    if (loc < 0) return; // optimised away (e.g. normal unused): nothing to bind
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, size, gl.FLOAT, false, 0, 0);
  };
  attribute('ffdLocal', job.local);
  attribute('position', job.position);
  attribute('normal', job.normal);
  if (job.weight !== undefined) attribute('ffdWeight', job.weight, 1);

  const texture = gl.createTexture();
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, job.texWidth, job.texHeight, 0, gl.RGBA, gl.FLOAT, fromBase64(job.texels));
  gl.uniform1i(gl.getUniformLocation(program, 'ffdDisplacements'), 0);
  gl.uniformMatrix3fv(gl.getUniformLocation(program, 'ffdDual'), false, job.dual);
  gl.uniformMatrix3fv(gl.getUniformLocation(program, 'ffdToRoot'), false, job.toRoot);
  gl.uniformMatrix3fv(gl.getUniformLocation(program, 'ffdToLocal'), false, job.toLocal);
  if (job.strength !== undefined) gl.uniform1f(gl.getUniformLocation(program, 'ffdStrength'), job.strength);
  if (job.invertWeights !== undefined) gl.uniform1i(gl.getUniformLocation(program, 'ffdInvertWeights'), job.invertWeights ? 1 : 0);
  if (job.axes) gl.uniformMatrix3fv(gl.getUniformLocation(program, 'ffdAxes'), false, job.axes);
  if (job.falloffDistance !== undefined) gl.uniform1f(gl.getUniformLocation(program, 'ffdFalloffDistance'), job.falloffDistance);

  const tf = gl.createTransformFeedback();
  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, tf);
  const outs = SIZES.map((size, i) => {
    const buffer = gl.createBuffer()!;
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, buffer);
    gl.bufferData(gl.TRANSFORM_FEEDBACK_BUFFER, 4 * size * job.count, gl.STREAM_READ);
    gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, i, buffer);
    return buffer;
  });
  gl.enable(gl.RASTERIZER_DISCARD);
  gl.beginTransformFeedback(gl.POINTS);
  gl.drawArrays(gl.POINTS, 0, job.count);
  gl.endTransformFeedback();
  gl.disable(gl.RASTERIZER_DISCARD);
  for (let i = 0; i < outs.length; i++) gl.bindBufferBase(gl.TRANSFORM_FEEDBACK_BUFFER, i, null);

  const read = (i: number): string => {
    const data = new Float32Array(SIZES[i]! * job.count);
    gl.bindBuffer(gl.TRANSFORM_FEEDBACK_BUFFER, outs[i]!);
    gl.getBufferSubData(gl.TRANSFORM_FEEDBACK_BUFFER, 0, data);
    return toBase64(data);
  };
  const result: TfResult = { position: read(0), normal: read(1), detJ: read(2), positionOnly: read(3), compileMs: t1 - t0, runMs: 0 };
  result.runMs = performance.now() - t1;
  const error = gl.getError();

  gl.bindTransformFeedback(gl.TRANSFORM_FEEDBACK, null);
  gl.deleteTransformFeedback(tf);
  for (const b of [...buffers, ...outs]) gl.deleteBuffer(b);
  gl.deleteTexture(texture);
  gl.deleteVertexArray(vao);
  gl.deleteProgram(program);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (error !== gl.NO_ERROR) throw new Error(`WebGL error 0x${error.toString(16)}`);
  return result;
}
