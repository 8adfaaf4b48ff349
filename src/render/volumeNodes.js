// The volume nodes alive in the page's scenes (VolumeData and its kin, nodes/), which the renderer
// draws after x3dom's shapes: the nodes add and remove themselves here, so the renderer knows
// them without importing the nodes (nodes/ describe, src/render draws).
export const VOLUMES = new Set();
