/** A listener of an event whose payload is `P` (void: an event without one). */
export type Listener<P> = (payload: P) => void;

/** `emit`'s arguments for a payload type: none for void, else the payload. */
export type PayloadArgs<P> = [P] extends [void] ? [] : [payload: P];

/** Called with what a listener threw (the hub goes on with the other listeners). */
export type ListenerErrorHandler = (error: unknown, event: string) => void;

const logListenerError: ListenerErrorHandler = (error, event) => console.error(`latticework: a '${event}' listener threw`, error);

/**
 * Typed multi-listener signals: `Events` maps each event name to its payload type. Any number of rooms
 * listen to one event (`on` returns the unsubscribe), so nothing overwrites anyone's callback and a room
 * may attach after the others are built.
 *
 * Decided behaviour (test/app/events/eventHub.test.ts):
 * - listeners run in the order they were added; adding the same function twice adds it once;
 * - a listener added during an emit runs from the next emit on; one removed during an emit, before its
 *   turn, does not run in it;
 * - a listener that throws does not stop the others: the error goes to `onError` (default console.error)
 *   and emit returns normally, so the room that emitted carries on;
 * - an emit from inside a listener runs at once (nested), with the listeners of that moment.
 */
export class EventHub<Events extends object> {
  private readonly listeners = new Map<keyof Events, Set<Listener<never>>>();
  private readonly onError: ListenerErrorHandler;

  constructor(onError: ListenerErrorHandler = logListenerError) {
    this.onError = onError;
  }

  /** Calls `listener` on every `name` from now on; the returned function stops that. */
  on<K extends keyof Events>(name: K, listener: Listener<Events[K]>): () => void {
    let set = this.listeners.get(name);
    if (!set) this.listeners.set(name, (set = new Set()));
    set.add(listener as Listener<never>);
    return () => { set.delete(listener as Listener<never>); };
  }

  emit<K extends keyof Events>(name: K, ...args: PayloadArgs<Events[K]>): void {
    const set = this.listeners.get(name);
    if (!set || set.size === 0) return;
    for (const listener of [...set]) {
      if (!set.has(listener)) continue; // removed by an earlier listener of this emit
      try {
        (listener as Listener<unknown>)(args[0]);
      } catch (error) {
        this.onError(error, String(name));
      }
    }
  }

  /** How many listeners `name` has (tests, dispose checks). */
  listenerCount(name: keyof Events): number {
    return this.listeners.get(name)?.size ?? 0;
  }
}
