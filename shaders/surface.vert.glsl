#version 330 core
// The lit 3D pressure surface: positions in world units, colour from the value.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in float value;
uniform mat4 viewProjection;
out vec3 vNormal;
out vec3 vPosition;
out float vValue;
void main() {
  gl_Position = viewProjection * vec4(position, 1.0);
  vNormal = normal;
  vPosition = position;
  vValue = value;
}
