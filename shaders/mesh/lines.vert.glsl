// Overlay lines (element edges, boundaries, warping diagonals, atom bonds) of any pixel width.
#include "common/camera.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;
layout(location = 2) in float a_width;

uniform vec3 u_background;    // clear colour, sRGB
uniform float u_min_contrast; // WCAG contrast ratio to keep against it; 1 keeps colours as given

out vec4 g_color;
out float g_width;

vec3 to_linear(vec3 c) { return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c)); }
vec3 to_srgb(vec3 c) { return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c)); }
float luminance(vec3 linear) { return dot(linear, vec3(0.2126, 0.7152, 0.0722)); }

// A colour too close to the background in luminance is darkened (light background) or lightened
// (dark one) just enough to reach the ratio; hue is kept.
vec3 keep_contrast(vec3 c) {
  vec3 lin = to_linear(c);
  float l = luminance(lin), lb = luminance(to_linear(u_background));
  if (lb > 0.179) {  // darker colours stand out better here than lighter ones
    float target = (lb + 0.05) / u_min_contrast - 0.05;
    if (l > target) lin *= max(target, 0.0) / max(l, 1e-6);
  } else {
    float target = u_min_contrast * (lb + 0.05) - 0.05;
    if (l < target) lin = mix(lin, vec3(1.0), clamp((target - l) / max(1.0 - l, 1e-6), 0.0, 1.0));
  }
  return to_srgb(clamp(lin, 0.0, 1.0));
}

void main() {
  gl_Position = u_proj * camera_view_position(a_position);
  g_color = u_min_contrast > 1.0 ? vec4(keep_contrast(a_color.rgb), a_color.a) : a_color;
  g_width = a_width;
}
