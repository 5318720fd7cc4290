// Where a worker module lives: beside this one, as .js in dist/ (the published package), or as .ts
// when the layer runs from the sources (tests, benchmarks), which the workers then load through tsx.
export function workerScript(name: string): { filename: string; execArgv: string[] | undefined } {
  const fromSources = import.meta.url.endsWith('.ts');
  const filename = new URL(`./${name}${fromSources ? '.ts' : '.js'}`, import.meta.url).href;
  if (!fromSources) return { filename, execArgv: undefined };
  const inherited = process.execArgv;
  const hasTsx = inherited.some((a, i) => /^--(import|loader)$/.test(a) && /tsx/.test(inherited[i + 1] ?? '')) || inherited.some((a) => /^--(import|loader)=.*tsx/.test(a));
  return { filename, execArgv: hasTsx ? inherited : [...inherited, '--import', 'tsx'] };
}
