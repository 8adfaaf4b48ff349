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
 * @param {URL} base the dataset folder's URL (ending in '/')
 * @param {object} options
 * @param {string} options.pageOrigin the page's own origin
 * @param {string[]} [options.allowed] other origins the page trusts
 * @param {(origin: string) => Promise<boolean>} [options.confirm] asks the user whether to open a
 *   dataset of another site; without it such a dataset is refused
 * @param {object} [options.ranges] { NAME: [low, high] }: the ranges of a Zarr store's variables
 * @returns {Promise<object>} the validated dataset, or a Zarr store (a folder ending in .zarr)
 *   described as one
 */
export async function loadDataset(base, { pageOrigin, allowed = [], confirm, ranges = {} } = {}) {
  if (base.protocol !== 'http:' && base.protocol !== 'https:' && base.origin !== pageOrigin)
    throw new Error(`Cannot open ${base.href}: a dataset address is an http(s) folder`);
  if (base.origin !== pageOrigin && !allowed.includes(base.origin)) {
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
