import type { Autosave, AutosaveReport } from '../autosave/autosave.js';
import type { SavedState } from '../autosave/persistence.js';
import { decodeSessionFile, encodeSessionFile, sessionFileName } from '../autosave/sessionFile.js';
import type { EditorEventHub } from '../events/editorEvents.js';
import { errorText } from '../shared/errorText.js';
import { confirmDialog } from '../widgets/confirmDialog.js';
import type { NoticeBar } from '../widgets/noticeBar.js';
import { download } from './download.js';

/** What the session files need from the page. */
export interface SessionFilesHost {
  notices: NoticeBar;
  /** The session as the autosave would store it now (null before the first model is in). */
  current(): SavedState | null;
  autosave(): Autosave;
  /** Whether opening a session would replace work (undo steps, another model). */
  hasEdits(): boolean;
  /** Where the confirmation dialog goes. */
  dialogParent: HTMLElement;
  /** Restarts the page (it restores what is stored). */
  reload(): void;
}

export const AUTOSAVE_NOTICE = 'autosave-failed';

/**
 * The user's own copy of the session: the notices that say when the browser does not hold the work
 * (the autosave failing, a saved session that could not be restored and was kept aside), each with a
 * download of a session file, and opening a session file (stored as the saved session, then the page
 * reloads and restores it as any saved session).
 */
export class SessionFiles {
  /** For the autosave: a failed save raises the notice until a save works again. */
  readonly report: AutosaveReport = {
    failed: (cause, since) => this.host.notices.show({
      id: AUTOSAVE_NOTICE,
      text: `Autosave failed: ${cause}. Your changes since ${clock(since)} are not saved in this browser.`,
      actions: [{ label: 'Download session file', run: () => this.downloadCurrent() }],
      // it stays while it is true: the next save that works takes it away
      dismissable: false,
    }),
    recovered: () => {
      this.host.notices.hide(AUTOSAVE_NOTICE);
      this.events.emit('status', 'Autosave works again');
    },
  };

  constructor(private readonly host: SessionFilesHost, private readonly events: EditorEventHub) {}

  /** Downloads the session as it is now (`<model>-session.latticework.json`). */
  downloadCurrent(): void {
    const state = this.host.current();
    if (!state) return;
    const name = sessionFileName(state);
    download(new Blob([encodeSessionFile(state)], { type: 'application/json' }), name);
    this.events.emit('status', `Saved ${name}`);
  }

  /** Shows that the saved session could not be restored and, when it was kept aside under `key`, offers it. */
  showUnrestorable(reason: string, key: string | undefined): void {
    this.host.notices.show({
      id: `unrestored-${key ?? 'lost'}`,
      text: key
        ? `The saved session could not be restored (${reason}). It is kept aside;`
        : `The saved session could not be restored (${reason}), and it could not be kept aside.`,
      actions: key ? [{ label: 'Download it', run: () => void this.downloadAside(key) }] : [],
    });
  }

  /** Downloads a record kept aside as a session file (whatever it holds, with the file bytes still stored). */
  async downloadAside(key: string): Promise<void> {
    try {
      const aside = await this.host.autosave().states.asideRecord(key);
      if (!aside) throw new Error('it is no longer stored');
      const name = sessionFileName(aside.record, 'unrestored');
      download(new Blob([encodeSessionFile(aside.record)], { type: 'application/json' }), name);
      this.events.emit('status', `Saved ${name}`);
    } catch (error) {
      this.events.emit('error', `Could not download the kept session: ${errorText(error)}`);
    }
  }

  /**
   * Opens a session file: it becomes the saved session and the page reloads to restore it (undo history,
   * model list and camera included, which one undo step could not hold). Asks first when there is work.
   */
  async open(file: File): Promise<void> {
    let state: SavedState;
    try {
      state = decodeSessionFile(await file.text());
    } catch (error) {
      this.events.emit('error', `${file.name}: ${errorText(error)}`);
      return;
    }
    if (this.host.hasEdits() && !await confirmDialog(this.host.dialogParent, {
      title: 'Open this session?',
      text: `${file.name} replaces the current document, its undo history and the model list (download the session file first to keep them). The page reloads.`,
      confirm: 'Open',
    })) return;
    const autosave = this.host.autosave();
    autosave.enabled = false; // nothing may write the current session over the opened one
    autosave.cancel();
    await autosave.pending;
    try {
      await autosave.states.save(state);
    } catch (error) {
      autosave.enabled = true;
      this.events.emit('error', `${file.name}: could not store the session (${errorText(error)})`);
      return;
    }
    this.events.emit('status', `Opening ${file.name}: the page reloads`);
    this.host.reload();
  }
}

function clock(time: Date): string {
  return time.toLocaleTimeString([], { hour: '2-digit', minute: '2-digit', second: '2-digit' });
}
