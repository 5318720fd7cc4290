// A lattice file by its name: `.prm` is PyGeM's FFD parameter file, anything else latticework's JSON.
// The one entry point for reading a lattice someone names (the CLI's --lattice, the editor's Open).
import type { Lattice } from './lattice.js';
import { parseLattice, stringifyLattice } from './latticeJson.js';
import { parsePrm } from './prm/prmRead.js';
import { stringifyPrm } from './prm/prmWrite.js';

export type LatticeFileFormat = 'json' | 'prm';

/** 'prm' for a name ending in .prm (any case), else 'json'. */
export function latticeFileFormat(name: string): LatticeFileFormat {
  return /\.prm$/i.test(name) ? 'prm' : 'json';
}

/** Parses a lattice file's text by its name's extension; errors start with `name: `. */
export function parseLatticeFile(name: string, text: string): Lattice {
  return latticeFileFormat(name) === 'prm' ? parsePrm(text, name) : parseLattice(text, name);
}

/** The text of a lattice file named `name`; a .prm refuses a lattice it cannot hold (FfdError). */
export function stringifyLatticeFile(name: string, lattice: Lattice): string {
  return latticeFileFormat(name) === 'prm' ? stringifyPrm(lattice) : stringifyLattice(lattice);
}
