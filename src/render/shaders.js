// The shader files, as text (Vite's ?raw imports), by name: the programs, the chunks of
// shaders/chunks/ by their file name, the render styles' chunks of shaders/styles/ as
// `styles/<file name>` and the volume sources' of shaders/sources/ as `sources/<file name>`. A
// new chunk file needs no line here.
import fullscreenVertex from '../../shaders/fullscreen.vert.glsl?raw';
import boxVertex from '../../shaders/box.vert.glsl?raw';
import volumeFragment from '../../shaders/volume.frag.glsl?raw';
import presentFragment from '../../shaders/present.frag.glsl?raw';

const files = (found, prefix) =>
  Object.fromEntries(
    Object.entries(found).map(([path, text]) => [
      `${prefix}${path
        .split('/')
        .pop()
        .replace(/\.glsl$/, '')}`,
      text,
    ]),
  );

export const SHADERS = { fullscreenVertex, boxVertex, volumeFragment, presentFragment };
export const CHUNKS = {
  ...files(
    import.meta.glob('../../shaders/chunks/*.glsl', {
      query: '?raw',
      import: 'default',
      eager: true,
    }),
    '',
  ),
  ...files(
    import.meta.glob('../../shaders/styles/*.glsl', {
      query: '?raw',
      import: 'default',
      eager: true,
    }),
    'styles/',
  ),
  ...files(
    import.meta.glob('../../shaders/sources/*.glsl', {
      query: '?raw',
      import: 'default',
      eager: true,
    }),
    'sources/',
  ),
};
