// Measuring helpers: a long-task observer in the page, and (for reports) the CDP sampling profiler's view
// of what ran inside each long task.
import type { CDPSession, Page } from 'playwright-core';

export interface LongTask { start: number; duration: number }

/** Starts recording long tasks (> 50 ms, the API's floor) into window.__longTasks. */
export async function watchLongTasks(page: Page): Promise<void> {
  await page.evaluate(() => {
    const tasks: { start: number; duration: number }[] = [];
    (window as unknown as { __longTasks: typeof tasks }).__longTasks = tasks;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) tasks.push({ start: e.startTime, duration: e.duration });
    }).observe({ type: 'longtask', buffered: true });
  });
}

export function longTasks(page: Page): Promise<LongTask[]> {
  return page.evaluate(() => (window as unknown as { __longTasks: { start: number; duration: number }[] }).__longTasks.slice());
}

export function pageNow(page: Page): Promise<number> {
  return page.evaluate(() => performance.now());
}

interface ProfileNode { id: number; callFrame: { functionName: string; url: string; lineNumber: number }; children?: number[] }
interface Profile { nodes: ProfileNode[]; startTime: number; endTime: number; samples: number[]; timeDeltas: number[] }

export interface Profiler { stop(): Promise<Profile>; offset: number }

/**
 * The CDP sampling profiler (1 ms interval). `offset` is the page's performance.now() when a 30 ms busy
 * loop named __calibrate began; `attribute` finds that loop's first sample to map profile time to page time.
 */
export async function startProfiler(page: Page): Promise<Profiler & { session: CDPSession }> {
  const session = await page.context().newCDPSession(page);
  await session.send('Profiler.enable');
  await session.send('Profiler.setSamplingInterval', { interval: 1000 });
  await session.send('Profiler.start');
  const offset = await page.evaluate(() => (function __calibrate() {
    const t = performance.now();
    while (performance.now() - t < 30) { /* busy: samples to find */ }
    return t;
  })());
  return { session, offset, stop: async () => (await session.send('Profiler.stop')).profile as Profile };
}

/** For each long task: the functions with most time inside it (self and inclusive), as "name file:line ms". */
export function attribute(profile: Profile, calibratedAt: number, tasks: LongTask[], top = 8): string[] {
  const parent = new Map<number, number>();
  const byId = new Map<number, ProfileNode>();
  for (const n of profile.nodes) {
    byId.set(n.id, n);
    for (const c of n.children ?? []) parent.set(c, n.id);
  }
  const raw: number[] = [];
  let t = profile.startTime;
  for (const d of profile.timeDeltas) { t += d; raw.push(t); }
  const first = profile.samples.findIndex((id) => byId.get(id)?.callFrame.functionName === '__calibrate');
  const zero = first >= 0 ? raw[first] : profile.startTime;
  const times = raw.map((x) => calibratedAt + (x - zero) / 1000);
  const label = (n: ProfileNode) => {
    const file = n.callFrame.url.replace(/^.*\//, '').replace(/\?.*$/, '');
    return `${n.callFrame.functionName || '(anon)'} ${file}:${n.callFrame.lineNumber + 1}`;
  };
  return tasks.map((task) => {
    const inclusive = new Map<string, number>();
    const self = new Map<string, number>();
    for (let i = 0; i < profile.samples.length; i++) {
      const at = times[i];
      if (at < task.start || at > task.start + task.duration) continue;
      const dt = (profile.timeDeltas[i + 1] ?? 1000) / 1000;
      let id: number | undefined = profile.samples[i];
      const seen = new Set<string>();
      const leaf = byId.get(id)!;
      self.set(label(leaf), (self.get(label(leaf)) ?? 0) + dt);
      while (id !== undefined) {
        const n = byId.get(id)!;
        const l = label(n);
        if (!seen.has(l) && n.callFrame.url) { seen.add(l); inclusive.set(l, (inclusive.get(l) ?? 0) + dt); }
        id = parent.get(id);
      }
    }
    const fmt = (m: Map<string, number>) => [...m].sort((a, b) => b[1] - a[1]).slice(0, top).map(([k, v]) => `${k} ${v.toFixed(0)}`).join('; ');
    return `task ${task.duration.toFixed(0)} ms @${task.start.toFixed(0)}\n    self: ${fmt(self)}\n    incl: ${fmt(inclusive)}`;
  });
}
