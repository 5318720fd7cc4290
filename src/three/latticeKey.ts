import { shapeKey } from '../core/index.js';

/**
 * A string that changes exactly when a binding to this lattice must be rebuilt:
 * frame, counts, bases and outside mode (not the control points). The core's `shapeKey`.
 */
export const latticeStructureKey = shapeKey;
