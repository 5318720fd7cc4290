/** Where the CLI writes; tests pass collectors, the binary passes the process streams. */
export interface CliOutput {
  stdout(text: string): void;
  stderr(text: string): void;
}

export function processOutput(): CliOutput {
  return {
    stdout: (text) => void process.stdout.write(text),
    stderr: (text) => void process.stderr.write(text),
  };
}
