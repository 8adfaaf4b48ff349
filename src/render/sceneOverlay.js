// A box of text lines over an X3D element's scene (the errors at the top, the bricks' state in
// a corner), made once per element and class; the element becomes positioned if it was not.

/** The element's box of class `name`, made with `attributes` and `css` the first time. */
export function overlayBox(x3dElem, name, attributes, css) {
  let box = x3dElem.querySelector(`:scope > .${name}`);
  if (box) return box;
  box = document.createElement('div');
  box.className = name;
  for (const [key, value] of Object.entries(attributes)) box.setAttribute(key, value);
  box.style.cssText = `position:absolute;z-index:10;font:13px system-ui,sans-serif;color:#fff;pointer-events:none;${css}`;
  if (getComputedStyle(x3dElem).position === 'static') x3dElem.style.position = 'relative';
  x3dElem.appendChild(box);
  return box;
}
