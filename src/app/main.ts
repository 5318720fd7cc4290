import { Autosave, fromSavedState, toSavedState } from './autosave/autosave.js';
import { isSessionFileName } from './autosave/sessionFile.js';
import { Editor } from './editor.js';
import { SessionFiles } from './files/sessionFiles.js';
import { createPanelHost } from './panelHost.js';
import { adoptToolSettings, currentToolSettings } from './tools/toolSettings.js';
import { createEditorToolbar } from './ui/editorToolbar.js';
import { backendRequestFrom } from './scene/backendChoice.js';
import { Panel } from './ui/panel.js';
import { NoticeBar } from './widgets/noticeBar.js';
import { STATUS_HINT } from './keyboard/keyLabels.js';

function byId<T extends HTMLElement>(id: string): T {
  const el = document.getElementById(id);
  if (!el) throw new Error(`index.html is missing #${id}`);
  return el as T;
}

async function main(): Promise<void> {
  // the stored state is read (IndexedDB, off the page's thread) while the editor and its panel are built;
  // the autosave reads the editor and reports to the session files only once start-up is over
  const autosave = new Autosave(() => current(), 300, { failed: (c, s) => sessions.report.failed(c, s), recovered: () => sessions.report.recovered() });
  const stored = autosave.restore();
  // ?backend=cpu|gpu; by default the GPU where the renderer can deform in the vertex shader
  const editor = new Editor({ container: byId('app'), message: byId('message'), stats: byId('stats') }, backendRequestFrom(window.location.search));
  // window.__latticework (browser tests, the drag benchmark): its own chunk, fetched only when the page
  // is opened with ?testHook, so the production bundle never carries it
  if (new URLSearchParams(window.location.search).has('testHook')) {
    const { installTestHook } = await import('./testHook.js');
    installTestHook(editor);
  }

  const current = () => (editor.doc
    ? toSavedState(editor.doc, editor.view, { ...editor.session.persisted(), tools: currentToolSettings(editor.transforms, editor.gizmo) }) : null);
  // the page says when the browser does not hold the work (autosave failing, a session not restored)
  const sessions = new SessionFiles({
    notices: new NoticeBar(byId('notices')), current, autosave: (): Autosave => autosave, hasEdits: () => editor.session.hasEdits(),
    dialogParent: document.body, reload: () => window.location.reload(),
  }, editor.events);
  byId('hint').textContent = STATUS_HINT; // names the keymap's help key
  const fileInput = byId<HTMLInputElement>('file-input');
  const latticeInput = byId<HTMLInputElement>('lattice-input');

  const importFile = async (file: File, add?: boolean) => {
    let bytes: ArrayBuffer;
    try {
      bytes = await file.arrayBuffer();
    } catch (error) {
      editor.overlays.message.error(`${file.name}: could not read the file (${error instanceof Error ? error.message : String(error)})`);
      return;
    }
    await editor.session.importFile(file.name, bytes, add);
  };

  const panel = new Panel(createPanelHost(editor), { openImport: () => fileInput.click() },
    { scroll: byId('panel-scroll'), cue: byId('scroll-cue') });
  const toolbar = createEditorToolbar(byId('toolbar'), {
    openImport: () => fileInput.click(),
    openLoadLattice: () => latticeInput.click(),
    exportAs: (f) => editor.files.exportAs(f),
    saveLattice: (format) => editor.files.saveLattice(format),
    newDocument: () => editor.session.newDocument(),
    hasEdits: () => editor.session.hasEdits(),
    undo: () => void editor.undo(),
    redo: () => void editor.redo(),
    undoLabel: () => editor.docs.history.undoLabel,
    redoLabel: () => editor.docs.history.redoLabel,
    selectAll: () => editor.picking.selectAll(),
    selectNone: () => editor.picking.selectNone(),
    boxMode: () => editor.picking.boxMode,
    setBoxMode: (on) => { editor.picking.boxMode = on; },
    gizmoMode: () => editor.gizmo.mode,
    setGizmoMode: (m) => editor.gizmos.setMode(m),
    frame: () => editor.framing.frame(),
    toggleHelp: () => editor.overlays.help.toggle(),
  });
  editor.events.on('changed', () => { panel.refresh(); toolbar.refresh(); });
  // the document, and the camera and tool settings beside it
  editor.events.on('committed', () => autosave.schedule());
  editor.events.on('settingsChanged', () => autosave.schedule());
  // the camera and the last edits are saved when the page goes away, not only after the debounce
  window.addEventListener('pagehide', () => { autosave.cancel(); void autosave.saveNow(); });

  fileInput.addEventListener('change', () => {
    const file = fileInput.files?.[0];
    fileInput.value = '';
    if (file) void importFile(file);
  });
  latticeInput.addEventListener('change', async () => {
    const file = latticeInput.files?.[0];
    latticeInput.value = '';
    if (!file) return;
    try {
      editor.structure.loadText(file.name, await file.text());
    } catch (error) {
      editor.overlays.message.error(`${file.name}: ${error instanceof Error ? error.message : String(error)}`);
    }
  });

  // drag & drop a model file anywhere on the page
  const drop = byId('drop-hint');
  window.addEventListener('dragover', (e) => {
    e.preventDefault();
    drop.hidden = false;
  });
  window.addEventListener('dragleave', (e) => {
    if (e.relatedTarget === null) drop.hidden = true;
  });
  window.addEventListener('drop', (e) => {
    e.preventDefault();
    drop.hidden = true;
    const file = e.dataTransfer?.files?.[0];
    if (!file) return;
    if (isSessionFileName(file.name)) {
      // before the lattice test: a session file ends in .json too
      void sessions.open(file);
    } else if (/\.(json|prm)$/i.test(file.name)) {
      // a dropped lattice file (Save lattice, PyGeM's .prm) is loaded onto the current model
      void file.text().then((text) => editor.structure.loadText(file.name, text),
        (error) => editor.overlays.message.error(`${file.name}: could not read the file (${error instanceof Error ? error.message : String(error)})`));
    } else {
      // the panel's "add to scene" choice, or Shift held on the drop: beside the scene's objects
      void importFile(file, editor.session.addToScene || e.shiftKey);
    }
  });

  // a stored record that cannot be restored (junk, a newer version, a missing file, or one that fails to
  // load) is kept aside, never overwritten by the next autosave, and the notice stays until dismissed
  const { state, unrestorable } = await stored;
  const restored = state ? fromSavedState(state) : undefined;
  const failure = await editor.session.init(restored);
  const asideKey = await autosave.restored(failure);
  if (unrestorable) sessions.showUnrestorable(unrestorable.reason, unrestorable.key);
  if (failure) sessions.showUnrestorable(failure, asideKey);
  if (restored?.tools) adoptToolSettings(restored.tools, editor.transforms, editor.gizmo);
  panel.refresh();
  toolbar.refresh();
}

main().catch((error) => {
  const el = document.getElementById('message');
  if (el) {
    el.textContent = `The editor failed to start: ${error instanceof Error ? error.message : String(error)}`;
    el.classList.add('error');
    el.hidden = false;
  }
  console.error(error);
});
