/** Resolves after the browser painted a frame: lets "working" feedback show before blocking work. */
export function nextFrame(): Promise<void> {
  return new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
}
