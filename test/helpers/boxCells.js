// Whether a cell's centre lies inside one of a list of boxes [x0, y0, z0, x1, y1, z1] in metres,
// on a grid of `spacing` metres from the origin: the cells --mask-buildings hides for STL boxes.
export function insideBoxes(boxes, [dx, dy, dz]) {
  return (i, j, k) => {
    const [x, y, z] = [(i + 0.5) * dx, (j + 0.5) * dy, (k + 0.5) * dz];
    return boxes.some(
      ([x0, y0, z0, x1, y1, z1]) => x > x0 && x < x1 && y > y0 && y < y1 && z > z0 && z < z1,
    );
  };
}
