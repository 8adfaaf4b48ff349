// Opens a dataset folder for a page (the viewer, the slice view): the address is checked, a folder
// on another site opens only when the page allows that site or the user says yes, and dataset.json
// is validated against the contract before anything of it is used, so a damaged or hostile file
// ends in one message naming the key.
import { DATASET_FILE, validateDataset } from '../shared/dataset/contract.js';
import { storeAsDataset } from '../shared/zarr/storeDataset.js';

/**
 * The sites a page trusts besides its own, from
 * `<meta name="canyon-allowed-origins" content="https://a.example https://b.example">`.
 */
export function allowedOrigins(document) {
  const meta = document.querySelector('meta[name="canyon-allowed-origins"]');
  return (meta?.getAttribute('content') ?? '').split(/\s+/).filter(Boolean);
}

/**
 * The dataset folder's URL of an address (`?dataset=`), relative to the page: an http(s) folder,
 * else an error saying so (a `javascript:` or `data:` address, or one that is no URL at all).
 */
export function datasetUrl(address, pageHref) {
  const shown = JSON.stringify(String(address).slice(0, 200));
  let url;
  try {
    url = new URL(String(address).replace(/\/?$/, '/'), pageHref);
  } catch {
    throw new Error(`Cannot open the dataset ${shown}: it is not a web address. Check ?dataset=.`);
  }
  if (url.protocol !== 'http:' && url.protocol !== 'https:')
    throw new Error(
      `Cannot open the dataset ${shown}: a dataset address is an http(s) folder (this one is ${url.protocol}). Check ?dataset=.`,
    );
  return url;
}

/**
 * Whether the page is shown inside a page of another site: there a click on "Open it" may be one
 * that the framing page placed (a static host of dist/ may send no frame-ancestors header).
 */
export function framedByAnotherSite(win = globalThis.window) {
  if (!win || win.top === win.self) return false;
  try {
    return win.top.location.origin !== win.location.origin;
  } catch {
    return true;
  }
}

/**
 * @param {URL} base the dataset folder's URL (ending in '/')
 * @param {object} options
 * @param {string} options.pageOrigin the page's own origin
 * @param {string[]} [options.allowed] other origins the page trusts
 * @param {(origin: string) => Promise<boolean>} [options.confirm] asks the user whether to open a
 *   dataset of another site; without it such a dataset is refused
 * @param {object} [options.ranges] { NAME: [low, high] }: the ranges of a Zarr store's variables
 * @param {boolean} [options.framed] the page is framed by another site (framedByAnotherSite):
 *   a dataset of another site is then refused instead of asked for
 * @returns {Promise<object>} the validated dataset, or a Zarr store (a folder ending in .zarr)
 *   described as one
 */
export async function loadDataset(
  base,
  { pageOrigin, allowed = [], confirm, ranges = {}, framed = false } = {},
) {
  if (base.protocol !== 'http:' && base.protocol !== 'https:' && base.origin !== pageOrigin)
    throw new Error(`Cannot open ${base.href}: a dataset address is an http(s) folder`);
  if (base.origin !== pageOrigin && !allowed.includes(base.origin)) {
    if (framed)
      throw new Error(
        `Not opened: the dataset ${base.href} is on another site (${base.origin}), and this page is shown inside another site's page. Open the page in a tab of its own to be asked.`,
      );
    const yes = confirm ? await confirm(base.origin) : false;
    if (!yes)
      throw new Error(
        `Not opened: the dataset ${base.href} is on another site (${base.origin}). ` +
          'Open it only if you trust that site.',
      );
  }
  // a Zarr store written by others (xarray): opened as it is, no dataset.json
  if (/\.zarr\/$/.test(base.pathname))
    return storeAsDataset(base.href.replace(/\/$/, ''), { ranges });
  const url = new URL(DATASET_FILE, base);
  let response;
  try {
    response = await fetch(url);
  } catch (error) {
    throw new Error(`Cannot reach ${url} (${error.message}). Check the ?dataset= address.`, {
      cause: error,
    });
  }
  if (!response.ok)
    throw new Error(
      `No dataset at ${url} (HTTP ${response.status}). Check the ?dataset= address, or run "npm run sample".`,
    );
  let dataset;
  try {
    dataset = JSON.parse(await response.text());
  } catch {
    throw new Error(`${url} is not JSON: is this a Canyon dataset folder?`);
  }
  try {
    return validateDataset(dataset, url.href);
  } catch (error) {
    if (error.name !== 'DatasetError') throw error;
    throw new Error(`${error.message}. The dataset cannot be shown; convert it again.`, {
      cause: error,
    });
  }
}

/**
 * The one way a page opens the dataset of its address (`?dataset=`): the address checked, the
 * contract, the question in `banner` for a dataset of another site (refused in a page framed by
 * another site), and the page then confined to the dataset's site.
 * @param {string} address the address's dataset, relative to the page
 * @param {object} options
 * @param {HTMLElement} options.banner where the question is asked
 * @param {object} [options.ranges] a Zarr store's ranges (loadDataset)
 * @param {string[]} [options.trusted] sites trusted besides the page's meta (the benchmark page's)
 * @param {(url: URL) => void} [options.loading] told the folder's URL before it is read
 * @returns {Promise<{ base: URL, dataset: object }>}
 */
export async function openPageDataset(address, { banner, ranges, trusted = [], loading } = {}) {
  const base = datasetUrl(address, location.href);
  loading?.(base);
  const allowed = [...allowedOrigins(document), ...trusted];
  const dataset = await loadDataset(base, {
    pageOrigin: location.origin,
    allowed,
    confirm: (origin) => confirmInBanner(banner, origin),
    framed: framedByAnotherSite(),
    ranges,
  });
  confineToDataset(document, base, allowed);
  return { base, dataset };
}

/**
 * Confines what the page fetches from now on to its own site and the dataset's (and the sites the
 * page trusts): a dataset's buildings.x3d names Inline and ImageTexture URLs that x3dom would
 * fetch from any site, unasked. A second policy only narrows the page's own.
 * @param {URL} base the dataset folder's URL
 */
export function confineToDataset(document, base, allowed = []) {
  const own = document.location?.origin;
  const origins = [...new Set([base.origin, ...allowed])].filter((origin) => origin !== own);
  const meta = document.createElement('meta');
  meta.httpEquiv = 'Content-Security-Policy';
  meta.content = [
    `img-src 'self' data: blob: ${origins.join(' ')}`,
    `connect-src 'self' data: blob: ${origins.join(' ')}`,
  ].join('; ');
  document.head.appendChild(meta);
}

/**
 * Asks in the page's banner whether to open a dataset of another site; resolves true or false.
 * @param {HTMLElement} box the banner element
 */
export function confirmInBanner(box, origin) {
  return new Promise((resolve) => {
    const line = document.createElement('div');
    line.className = 'warning confirm-origin';
    const text = document.createElement('span');
    text.textContent = `This dataset is on another site, ${origin}. Open it? Only do so if you trust that site. `;
    const answer = (yes) => () => {
      line.remove();
      box.hidden = box.childElementCount === 0;
      resolve(yes);
    };
    const open = document.createElement('button');
    open.textContent = 'Open it';
    open.addEventListener('click', answer(true));
    const cancel = document.createElement('button');
    cancel.textContent = 'Cancel';
    cancel.addEventListener('click', answer(false));
    line.append(text, open, cancel);
    box.appendChild(line);
    box.hidden = false;
  });
}
