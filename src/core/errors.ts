/** Every bad-input error the core throws: the message names the field or value that is wrong. */
export class FfdError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'FfdError';
  }
}
