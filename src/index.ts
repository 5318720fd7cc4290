// latticework: the FFD core (no three.js). Three.js adapters live in `latticework/three`.
export * from './core/index.js';
