// The proxy of a VolumeData: its box (a unit cube scaled to the box size), drawn with front faces
// culled, so that each pixel the box covers is shaded once, also with the camera inside it. The
// fragment shader builds its ray from gl_FragCoord alone.
in vec3 a_corner;
uniform mat4 u_modelToClip;
uniform vec3 u_boxSizeMC;

void main() {
  gl_Position = u_modelToClip * vec4(a_corner * u_boxSizeMC, 1.0);
}
