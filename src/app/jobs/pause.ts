/**
 * A `pause()` for long loops on the page: resolves at once while less than `budgetMs` has passed since the
 * last yield, else yields to the browser (a macrotask, so input and frames get their turn). Once `signal`
 * is aborted the next pause rejects with `cancelled()`, so a cancelled job stops there.
 */
export function pauseEvery(budgetMs: number, signal?: AbortSignal, cancelled: () => Error = () => new Error('cancelled')): () => Promise<void> {
  let since = performance.now();
  return async () => {
    if (signal?.aborted) throw cancelled();
    if (performance.now() - since < budgetMs) return;
    await yieldToBrowser();
    since = performance.now();
    if (signal?.aborted) throw cancelled();
  };
}

/** One macrotask later (MessageChannel: not clamped like nested setTimeout). */
export function yieldToBrowser(): Promise<void> {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      resolve();
    };
    channel.port2.postMessage(null);
  });
}
