import { describe, expect, it } from 'vitest';
import { EventHub } from '../../../src/app/events/eventHub.js';

interface TestEvents {
  ping: void;
  moved: readonly number[];
  status: string;
}

const silent = () => {};

describe('EventHub', () => {
  it('calls every listener of an event with its payload, in the order they were added', () => {
    const hub = new EventHub<TestEvents>();
    const seen: string[] = [];
    hub.on('moved', (p) => seen.push(`a${p.join()}`));
    hub.on('moved', (p) => seen.push(`b${p.join()}`));
    hub.on('status', (t) => seen.push(`s${t}`));
    hub.emit('moved', [1, 2]);
    hub.emit('status', 'hi');
    expect(seen).toEqual(['a1,2', 'b1,2', 'shi']);
  });

  it('emits an event without payload with no argument', () => {
    const hub = new EventHub<TestEvents>();
    let n = 0;
    hub.on('ping', () => { n++; });
    hub.emit('ping');
    hub.emit('ping');
    expect(n).toBe(2);
  });

  it('stops calling a listener after its unsubscribe, which is harmless to call twice', () => {
    const hub = new EventHub<TestEvents>();
    let n = 0;
    const off = hub.on('ping', () => { n++; });
    hub.emit('ping');
    off();
    off();
    hub.emit('ping');
    expect(n).toBe(1);
    expect(hub.listenerCount('ping')).toBe(0);
  });

  it('adds the same function once', () => {
    const hub = new EventHub<TestEvents>();
    let n = 0;
    const f = () => { n++; };
    hub.on('ping', f);
    hub.on('ping', f);
    hub.emit('ping');
    expect(n).toBe(1);
  });

  it('runs a listener added during an emit from the next emit on', () => {
    const hub = new EventHub<TestEvents>();
    const seen: string[] = [];
    hub.on('ping', () => {
      seen.push('first');
      if (seen.length === 1) hub.on('ping', () => seen.push('late'));
    });
    hub.emit('ping');
    expect(seen).toEqual(['first']);
    hub.emit('ping');
    expect(seen).toEqual(['first', 'first', 'late']);
  });

  it('does not run a listener removed during the emit before its turn', () => {
    const hub = new EventHub<TestEvents>();
    const seen: string[] = [];
    let offSecond = () => {};
    hub.on('ping', () => { seen.push('first'); offSecond(); });
    offSecond = hub.on('ping', () => seen.push('second'));
    hub.emit('ping');
    expect(seen).toEqual(['first']);
  });

  it('goes on with the other listeners when one throws, and reports the error with the event name', () => {
    const errors: [unknown, string][] = [];
    const hub = new EventHub<TestEvents>((error, event) => errors.push([error, event]));
    const seen: string[] = [];
    const boom = new Error('boom');
    hub.on('status', () => { throw boom; });
    hub.on('status', (t) => seen.push(t));
    expect(() => hub.emit('status', 'still here')).not.toThrow();
    expect(seen).toEqual(['still here']);
    expect(errors).toEqual([[boom, 'status']]);
  });

  it('runs an emit from inside a listener at once', () => {
    const hub = new EventHub<TestEvents>(silent);
    const seen: string[] = [];
    hub.on('ping', () => { seen.push('ping'); hub.emit('status', 'nested'); seen.push('after'); });
    hub.on('status', (t) => seen.push(t));
    hub.emit('ping');
    expect(seen).toEqual(['ping', 'nested', 'after']);
  });

  it('keeps the events apart', () => {
    const hub = new EventHub<TestEvents>();
    let pings = 0;
    hub.on('ping', () => { pings++; });
    hub.emit('status', 'x');
    hub.emit('moved', [0]);
    expect(pings).toBe(0);
  });
});

describe('EventHub typing (checked by tsc)', () => {
  it('asks for the payload its event has, and none for a void event', () => {
    const hub = new EventHub<TestEvents>(silent);
    const unused = (): void => {
      // @ts-expect-error a string event needs its payload
      hub.emit('status');
      // @ts-expect-error a void event takes none
      hub.emit('ping', 1);
      // @ts-expect-error the payload has the event's type
      hub.emit('moved', 'x');
      // @ts-expect-error no such event
      hub.on('nothing', () => {});
      hub.on('moved', (indices) => { const n: number = indices.length; return void n; });
    };
    expect(typeof unused).toBe('function');
  });
});
