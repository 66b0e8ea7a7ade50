// The camera every pass shares, set by the renderer for each batch (set_camera in
// src/render/renderer.cpp). Batch positions are floats relative to the batch's origin; the
// model-view folds that origin in double precision on the CPU, so far-off models keep precision.
uniform mat4 u_model_view;   // batch coordinates to view space; rigid (rotation and translation)
uniform mat4 u_proj;         // view space to clip space
uniform int u_orthographic;  // 1: parallel projection along -z (rays do not start at the eye)

// A batch position in view space (w = 1).
vec4 camera_view_position(vec3 p) { return u_model_view * vec4(p, 1.0); }
// A batch direction in view space; the view is rigid, so normals need no inverse transpose.
vec3 camera_view_direction(vec3 d) { return mat3(u_model_view) * d; }
// A view-space point in clip space.
vec4 camera_clip(vec3 view_position) { return u_proj * vec4(view_position, 1.0); }
