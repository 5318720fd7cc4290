// Node 20 has Blob but no FileReader, which three's GLTFExporter uses to assemble GLB files.
// A minimal FileReader backed by Blob.arrayBuffer() is enough for it (tests only).
class NodeFileReader {
  result: ArrayBuffer | string | null = null;
  onload: ((event: { target: NodeFileReader }) => void) | null = null;
  onloadend: ((event: { target: NodeFileReader }) => void) | null = null;
  onerror: ((error: unknown) => void) | null = null;

  readAsArrayBuffer(blob: Blob): void {
    this.finish(blob.arrayBuffer());
  }

  readAsDataURL(blob: Blob): void {
    this.finish(blob.arrayBuffer().then((b) =>
      `data:${blob.type || 'application/octet-stream'};base64,${Buffer.from(b).toString('base64')}`));
  }

  private finish(result: Promise<ArrayBuffer | string>): void {
    result.then((value) => {
      this.result = value;
      this.onload?.({ target: this });
      this.onloadend?.({ target: this });
    }, (error) => this.onerror?.(error));
  }
}

// three's FileLoader (used by GLTFLoader for data: URIs) reports progress with ProgressEvent.
class NodeProgressEvent extends Event {
  readonly lengthComputable: boolean;
  readonly loaded: number;
  readonly total: number;
  constructor(type: string, init: { lengthComputable?: boolean; loaded?: number; total?: number } = {}) {
    super(type);
    this.lengthComputable = init.lengthComputable ?? false;
    this.loaded = init.loaded ?? 0;
    this.total = init.total ?? 0;
  }
}

export function installNodeShims(): void {
  const g = globalThis as Record<string, unknown>;
  if (typeof g.FileReader === 'undefined') g.FileReader = NodeFileReader;
  if (typeof g.ProgressEvent === 'undefined') g.ProgressEvent = NodeProgressEvent;
}
