// SVG path data of a GeoJSON MultiPolygon in plain planar coordinates (what d3-contour returns):
// each ring a closed subpath. (d3-geo's geoPath would project; these are grid cells already.)
export function contourPath({ coordinates }) {
  const rings = coordinates.flat();
  return rings.map((ring) => `M${ring.map(([x, y]) => `${x},${y}`).join('L')}Z`).join('');
}
