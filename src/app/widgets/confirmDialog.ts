/** What a confirmation asks. */
export interface ConfirmOptions {
  title: string;
  text: string;
  /** The button that goes ahead ("New"); it says what it does, never just "OK". */
  confirm: string;
  cancel?: string;
}

/**
 * An in-page modal confirmation (a <dialog>, not window.confirm: tests and keyboard users drive it like
 * any other page element). Resolves true for the confirm button, false for Cancel, Escape or a second
 * dialog replacing it. The dialog is removed from the page when answered. Text goes through textContent.
 */
export function confirmDialog(parent: HTMLElement, options: ConfirmOptions): Promise<boolean> {
  parent.querySelector('dialog.confirm')?.dispatchEvent(new Event('cancel'));
  const dialog = document.createElement('dialog');
  dialog.className = 'confirm';
  dialog.setAttribute('aria-labelledby', 'confirm-title');
  const h = document.createElement('h2');
  h.id = 'confirm-title';
  h.textContent = options.title;
  const p = document.createElement('p');
  p.textContent = options.text;
  const row = document.createElement('div');
  row.className = 'buttons';
  const cancel = document.createElement('button');
  cancel.type = 'button';
  cancel.textContent = options.cancel ?? 'Cancel';
  const ok = document.createElement('button');
  ok.type = 'button';
  ok.className = 'primary';
  ok.textContent = options.confirm;
  row.append(cancel, ok);
  dialog.append(h, p, row);
  parent.appendChild(dialog);
  return new Promise((resolve) => {
    const answer = (yes: boolean) => {
      dialog.close();
      dialog.remove();
      resolve(yes);
    };
    ok.addEventListener('click', () => answer(true));
    cancel.addEventListener('click', () => answer(false));
    dialog.addEventListener('cancel', (e) => { e.preventDefault(); answer(false); });
    if (typeof dialog.showModal === 'function') dialog.showModal();
    else dialog.setAttribute('open', '');
    // the safe choice has focus: Enter on a reflex does not throw work away
    cancel.focus();
  });
}
