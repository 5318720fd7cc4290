import { INTERPOLATIONS, type Interpolation } from '../../core/index.js';
import type { Timeline } from './timeline.js';
import { formatTime } from './timeline.js';
import { timeToX, trackEnd, xToTime } from './timelineModel.js';

/** The strip's file actions and toggles that reach beyond the timeline. */
export interface TimelineStripHost {
  readonly timeline: Timeline;
  setOnion(on: boolean): void;
  saveAnimation(): void;
  loadAnimationText(fileName: string, text: string): void;
  exportAnimatedGlb(): void;
}

/** Horizontal padding of the track (px), so the first and last diamonds are not cut. */
const PAD = 12;

function el<K extends keyof HTMLElementTagNameMap>(tag: K, props: Partial<HTMLElementTagNameMap[K]> & { className?: string } = {}, ...children: (Node | string)[]): HTMLElementTagNameMap[K] {
  const e = Object.assign(document.createElement(tag), props);
  e.append(...children);
  return e;
}

/**
 * The timeline strip under the view (`#timeline`): a bar of buttons (play, key, delete key, auto-key,
 * onion skin, interpolation, fps, the time, animation files) and a track with the keys as diamonds and a
 * playhead. Click or drag the track to scrub; drag a diamond to move its key (snapped to frames; one
 * undo step on release); click a diamond to select it (Delete / Alt+K delete it).
 */
export class TimelineStrip {
  readonly element: HTMLElement;
  private readonly host: TimelineStripHost;
  private readonly track: HTMLElement;
  private readonly keysLayer: HTMLElement;
  private readonly ticks: HTMLElement;
  private readonly playhead: HTMLElement;
  private readonly playButton: HTMLButtonElement;
  private readonly timeText: HTMLElement;
  private readonly frameText: HTMLElement;
  private readonly autoKey: HTMLInputElement;
  private readonly onion: HTMLInputElement;
  private readonly interpolation: HTMLSelectElement;
  private readonly fps: HTMLInputElement;
  private readonly fileInput: HTMLInputElement;
  private drag: { kind: 'scrub' } | { kind: 'key'; index: number; time: number; startX: number; moved: boolean } | null = null;
  private frozenEnd = 0;
  private drawnKey = '';

  constructor(host: TimelineStripHost, parent: HTMLElement = document.getElementById('layout') ?? document.body) {
    this.host = host;
    const t = host.timeline;
    const button = (label: string, title: string, action: () => void, name: string) => {
      const b = el('button', { type: 'button', title, textContent: label });
      b.dataset.action = name;
      // a clicked button keeps focus; Space would press it again instead of playing
      b.addEventListener('click', () => { action(); b.blur(); });
      return b;
    };
    this.playButton = button('▶', 'Play / pause (Space), loops from the first key to the last', () => t.togglePlay(), 'play');
    this.autoKey = el('input', { type: 'checkbox', title: 'Auto-key: an edit between keys sets a key at the playhead' });
    this.autoKey.dataset.toggle = 'autokey';
    this.autoKey.addEventListener('change', () => { t.autoKey = this.autoKey.checked; this.autoKey.blur(); this.refresh(); });
    this.onion = el('input', { type: 'checkbox', title: 'Onion skin: ghost the previous and next keys' });
    this.onion.dataset.toggle = 'onion';
    this.onion.addEventListener('change', () => { host.setOnion(this.onion.checked); this.onion.blur(); });
    this.interpolation = el('select', { title: 'Interpolation between keys (one for the whole animation)' });
    for (const i of INTERPOLATIONS) this.interpolation.append(el('option', { value: i, textContent: i }));
    this.interpolation.addEventListener('change', () => { t.setInterpolation(this.interpolation.value as Interpolation); this.interpolation.blur(); });
    this.fps = el('input', { type: 'number', min: '1', max: '240', step: '1', title: 'Frames per second (frame steps, snapping, export)' });
    this.fps.addEventListener('change', () => { const v = Number(this.fps.value); if (v >= 1 && v <= 240) t.setFps(v); this.refresh(); });
    this.timeText = el('span', { className: 'tl-time' });
    this.frameText = el('span', { className: 'tl-frame-ms', title: 'Time between the last two played frames' });
    this.fileInput = el('input', { type: 'file', accept: '.json,application/json', hidden: true });
    this.fileInput.addEventListener('change', async () => {
      const file = this.fileInput.files?.[0];
      this.fileInput.value = '';
      if (file) host.loadAnimationText(file.name, await file.text());
    });
    const bar = el('div', { className: 'tl-bar' },
      this.playButton,
      button('◆ Key', 'Set key at the playhead (K or I)', () => t.setKey(), 'key'),
      button('Delete key', 'Delete the selected key, else the key under the playhead (Alt+K or Delete)', () => t.deleteKey(), 'delete'),
      el('label', {}, this.autoKey, 'auto-key'),
      el('label', {}, this.onion, 'onion'),
      this.interpolation,
      el('label', {}, 'fps ', this.fps),
      this.timeText, this.frameText,
      el('span', { className: 'tl-spacer' }),
      button('Save anim', 'Save the animation (latticework/animation JSON)', () => host.saveAnimation(), 'save'),
      button('Load anim…', 'Load an animation file (its lattice replaces the current one)', () => this.fileInput.click(), 'load'),
      button('Export GLB (animated)', 'The model with one morph target per key and the timeline as a glTF animation', () => host.exportAnimatedGlb(), 'export'),
      this.fileInput,
    );
    this.ticks = el('div', { className: 'tl-ticks' });
    this.keysLayer = el('div', { className: 'tl-keys' });
    this.playhead = el('div', { className: 'tl-playhead' });
    this.track = el('div', { className: 'tl-track', title: 'Click or drag to scrub · drag a diamond to move its key' }, this.ticks, this.keysLayer, this.playhead);
    this.element = el('div', { id: 'timeline' }, bar, this.track);
    this.element.setAttribute('role', 'region');
    this.element.setAttribute('aria-label', 'Timeline');
    parent.append(this.element);
    this.track.addEventListener('pointerdown', this.onDown);
    this.track.addEventListener('pointermove', this.onMove);
    this.track.addEventListener('pointerup', this.onUp);
    this.track.addEventListener('pointercancel', this.onUp);
    window.addEventListener('resize', this.onResize);
    this.refresh();
  }

  /** Redraws what changed: the playhead every call, the diamonds and ticks when keys or size change. */
  refresh(): void {
    const t = this.host.timeline;
    const a = t.animation;
    const width = this.trackWidth();
    const end = this.drag ? this.frozenEnd : trackEnd(a, t.time);
    const key = `${width}|${end}|${t.selectedKey}|${a ? a.keys.map((k) => k.time).join(',') : ''}|${this.drag?.kind === 'key' ? this.drag.time : ''}`;
    if (key !== this.drawnKey) {
      this.drawnKey = key;
      this.drawTicks(width, end);
      this.keysLayer.replaceChildren(...(a?.keys ?? []).map((k, i) => {
        const time = this.drag?.kind === 'key' && this.drag.index === i ? this.drag.time : k.time;
        const d = el('div', { className: `tl-key${i === t.selectedKey ? ' selected' : ''}`, title: `${k.name ?? `key${i}`} · ${formatTime(k.time, a!.fps)}` });
        d.dataset.index = String(i);
        d.style.left = `${PAD + timeToX(time, width, end)}px`;
        return d;
      }));
    }
    this.playhead.style.left = `${PAD + timeToX(t.time, width, end)}px`;
    this.playButton.textContent = t.playing ? '❚❚' : '▶';
    this.playButton.setAttribute('aria-pressed', String(t.playing));
    this.timeText.textContent = formatTime(t.time, t.fps);
    this.frameText.textContent = t.playing && t.frameMs > 0 ? `${t.frameMs.toFixed(1)} ms/frame` : '';
    this.autoKey.checked = t.autoKey;
    this.interpolation.value = a?.interpolation ?? 'linear';
    this.interpolation.disabled = !a;
    if (document.activeElement !== this.fps) this.fps.value = String(t.fps);
    this.fps.disabled = !a;
  }

  /** The track's x (page px) of time t: for tests and the help text. */
  timeToClientX(time: number): number {
    const r = this.track.getBoundingClientRect();
    return r.left + PAD + timeToX(time, this.trackWidth(), this.drag ? this.frozenEnd : trackEnd(this.host.timeline.animation, this.host.timeline.time));
  }

  dispose(): void {
    window.removeEventListener('resize', this.onResize);
    this.element.remove();
  }

  private trackWidth(): number {
    return Math.max(1, (this.track.clientWidth || 600) - 2 * PAD);
  }

  private timeAt(clientX: number): number {
    const r = this.track.getBoundingClientRect();
    return xToTime(clientX - r.left - PAD, this.trackWidth(), this.frozenEnd);
  }

  private drawTicks(width: number, end: number): void {
    const fps = this.host.timeline.fps;
    const ticks: HTMLElement[] = [];
    // a label every second, a small tick every 5 frames when there is room for them
    const small = (width / (end * fps)) * 5 >= 8;
    const frames = Math.round(end * fps);
    for (let f = 0; f <= frames; f++) {
      const second = f === 0 || Math.floor(f / fps) !== Math.floor((f - 1) / fps); // the first frame of each second
      if (!second && !(small && f % 5 === 0)) continue;
      const tick = el('div', { className: second ? 'tl-tick major' : 'tl-tick' }, second && f < frames ? `${Math.floor(f / fps)}s` : '' /* the end's label would be cut */);
      tick.style.left = `${PAD + timeToX(f / fps, width, end)}px`;
      ticks.push(tick);
    }
    this.ticks.replaceChildren(...ticks);
  }

  private readonly onResize = () => this.refresh();

  private readonly onDown = (e: PointerEvent) => {
    if (e.button !== 0) return;
    const t = this.host.timeline;
    this.frozenEnd = trackEnd(t.animation, t.time);
    this.track.setPointerCapture(e.pointerId);
    const diamond = (e.target as HTMLElement).closest<HTMLElement>('.tl-key');
    if (diamond && t.animation) {
      const index = Number(diamond.dataset.index);
      this.drag = { kind: 'key', index, time: t.animation.keys[index]!.time, startX: e.clientX, moved: false };
      t.selectKey(index);
    } else {
      this.drag = { kind: 'scrub' };
      t.pause();
      t.setTime(this.timeAt(e.clientX));
    }
    e.preventDefault();
  };

  private readonly onMove = (e: PointerEvent) => {
    const d = this.drag;
    if (!d) return;
    const t = this.host.timeline;
    if (d.kind === 'scrub') {
      t.setTime(this.timeAt(e.clientX));
    } else if (d.moved || Math.abs(e.clientX - d.startX) > 3) {
      d.moved = true;
      const fps = t.fps;
      d.time = Math.max(0, Math.round(this.timeAt(e.clientX) * fps) / fps);
      this.refresh();
    }
  };

  private readonly onUp = (e: PointerEvent) => {
    const d = this.drag;
    if (!d) return;
    this.drag = null;
    if (this.track.hasPointerCapture(e.pointerId)) this.track.releasePointerCapture(e.pointerId);
    if (d.kind === 'key' && d.moved) this.host.timeline.moveKey(d.index, d.time);
    this.drawnKey = '';
    this.refresh();
  };
}
