// Puts the volumes (premultiplied, composited back to front) over the opaque scene and writes
// the canvas, which x3dom creates with non-premultiplied alpha.
precision highp float;
uniform sampler2D u_scene;
uniform sampler2D u_volumes;
uniform vec2 u_viewportSize;
out vec4 fragColor;

void main() {
  vec2 screen = gl_FragCoord.xy / u_viewportSize;
  vec4 scene = texture(u_scene, screen);
  vec4 volumes = texture(u_volumes, screen);
  float alpha = volumes.a + (1.0 - volumes.a) * scene.a;
  vec3 colour = volumes.rgb + (1.0 - volumes.a) * scene.rgb * scene.a;
  fragColor = alpha > 0.0 ? vec4(colour / alpha, alpha) : vec4(0.0);
}
