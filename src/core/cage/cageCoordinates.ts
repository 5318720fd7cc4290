// The cage coordinate kinds by name: on their own so that option parsers and file readers can name
// them without loading the kernels.
export const CAGE_COORDINATES = ['mvc', 'green'] as const;
export type CageCoordinates = (typeof CAGE_COORDINATES)[number];
