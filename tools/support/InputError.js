// An error in what the user gave us (a file, a flag): the CLI prints its message and exits 1.
// Messages name the file, the line or field, and what to do.
export class InputError extends Error {
  constructor(message) {
    super(message);
    this.name = 'InputError';
  }
}
