// Where a CDP CPU profile's time went (for benchmark/editor-drag.ts --profile): inclusive ms per function
// (each sample counted once per function on its stack) and self ms per function, both per drag step.

export interface CpuProfileNode {
  id: number;
  callFrame: { functionName: string; url: string; lineNumber: number; columnNumber: number };
  hitCount?: number;
  children?: number[];
}

export interface CpuProfile {
  nodes: CpuProfileNode[];
  startTime: number;
  endTime: number;
  samples: number[];
  timeDeltas: number[];
}

const IDLE = new Set(['(idle)', '(program)', '(garbage collector)', '(root)']);

function frameName(node: CpuProfileNode): string {
  const { functionName, url, lineNumber } = node.callFrame;
  const file = url.split('/').pop()?.replace(/-[A-Za-z0-9_]{8}\.js$/, '.js') ?? '';
  return `${functionName || '(anonymous)'} ${file}:${lineNumber + 1}`;
}

/** Prints the top functions by inclusive and by self time, in ms per step. */
export function printProfile(profile: CpuProfile, steps: number, top = 45): void {
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const parent = new Map<number, number>();
  for (const n of profile.nodes) for (const c of n.children ?? []) parent.set(c, n.id);
  const inclusive = new Map<string, number>();
  const self = new Map<string, number>();
  let busy = 0;
  for (let i = 0; i < profile.samples.length; i++) {
    // a sample's delta is the time until the next one: attribute the next delta to this sample
    const dt = (profile.timeDeltas[i + 1] ?? 0) / 1000;
    const leaf = byId.get(profile.samples[i]!)!;
    const leafName = leaf.callFrame.functionName || '(anonymous)';
    if (IDLE.has(leafName) && leafName !== '(garbage collector)') continue;
    busy += dt;
    const selfName = frameName(leaf);
    self.set(selfName, (self.get(selfName) ?? 0) + dt);
    const seen = new Set<string>();
    for (let id: number | undefined = leaf.id; id !== undefined; id = parent.get(id)) {
      const name = frameName(byId.get(id)!);
      if (seen.has(name)) continue;
      seen.add(name);
      inclusive.set(name, (inclusive.get(name) ?? 0) + dt);
    }
  }
  const per = Math.max(1, steps);
  const rows = (m: Map<string, number>) => [...m].sort((a, b) => b[1] - a[1]).slice(0, top)
    .map(([name, ms]) => `    ${(ms / per).toFixed(3).padStart(8)} ms/step  ${name}`).join('\n');
  console.log(`  profile: ${steps} steps, busy main thread ${(busy / per).toFixed(2)} ms/step (includes the bench's own page calls)`);
  console.log(`  inclusive:\n${rows(inclusive)}`);
  console.log(`  self:\n${rows(self)}`);
}
