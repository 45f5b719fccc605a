#version 330 core
// A scalar field drawn as one textured rectangle; the colour map is applied per fragment
// after the field is interpolated, so colours between cells are true map colours.
layout(location = 0) in vec2 position;  // [px]
layout(location = 1) in vec2 texCoord;  // field coordinates: s along phi, t along z
uniform vec2 viewportSize;
out vec2 vTexCoord;
void main() {
  vec2 ndc = vec2(position.x / viewportSize.x * 2.0 - 1.0, 1.0 - position.y / viewportSize.y * 2.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
  vTexCoord = texCoord;
}
