// Headlight Blinn-Phong shared by every pass, so meshes and impostors shade alike.
uniform vec3 u_material;  // ambient, specular, shininess (the style of the batch)

// n: unit normal in view space facing the viewer; v: unit vector from the point to the eye;
// material: (ambient, specular, shininess).
vec3 shade(vec3 base, vec3 n, vec3 v, vec3 material) {
  vec3 l = normalize(vec3(0.25, 0.35, 1.0));  // slightly above and left of the eye
  float diffuse = max(dot(n, l), 0.0);
  vec3 h = normalize(l + v);
  float spec = pow(max(dot(n, h), 0.0), material.z) * material.y;
  return base * (material.x + (1.0 - material.x) * diffuse) + vec3(spec);
}
