// A full garbage collection, on demand. V8 frees large short-lived buffers and strings lazily,
// letting a process grow by hundreds of megabytes before it collects; the converters call this
// after each frame or mesh chunk so that their peak memory stays flat however big the input.
import v8 from 'node:v8';
import vm from 'node:vm';

v8.setFlagsFromString('--expose-gc');
export const collectGarbage = vm.runInNewContext('gc');
