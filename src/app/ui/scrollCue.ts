/**
 * The "more below" cue at the bottom of the scrolling panel column: shown while part of the panel is
 * hidden below the fold; clicking it scrolls down. (Without it, folders under the fold are invisible.)
 */
export function panelScrollCue(scroll: HTMLElement, cue: HTMLElement): { update(): void } {
  const check = () => {
    cue.hidden = scroll.scrollTop + scroll.clientHeight >= scroll.scrollHeight - 4;
  };
  // the check reads layout: in the next frame, once, not at every panel refresh (a forced layout each,
  // the page's whole start-up layout the first time)
  let queued = false;
  const update = () => {
    if (queued) return;
    queued = true;
    requestAnimationFrame(() => { queued = false; check(); });
  };
  scroll.addEventListener('scroll', check, { passive: true });
  cue.addEventListener('click', () => scroll.scrollBy({ top: scroll.clientHeight * 0.6, behavior: 'smooth' }));
  if (typeof ResizeObserver === 'function') {
    const ro = new ResizeObserver(update);
    ro.observe(scroll);
    if (scroll.firstElementChild) ro.observe(scroll.firstElementChild);
  }
  update();
  return { update };
}
