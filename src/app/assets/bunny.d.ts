// The `bunny` npm package (Stanford bunny) ships no types: an array of vertices and an array of triangles.
declare module 'bunny' {
  export const positions: [number, number, number][];
  export const cells: [number, number, number][];
}
