#version 330 core
in vec3 vNormal;
in vec3 vPosition;
in float vValue;
uniform sampler2D colormap;
uniform float valueMin;
uniform float valueMax;
uniform vec3 lightDirection;  // towards the light, world frame, unit
uniform vec3 eyePosition;     // world frame
out vec4 fragColor;
void main() {
  float u = clamp((vValue - valueMin) / (valueMax - valueMin), 0.0, 1.0);
  vec3 base = texelFetch(colormap, ivec2(int(min(floor(u * 256.0), 255.0)), 0), 0).rgb;
  vec3 n = normalize(vNormal);
  vec3 toEye = normalize(eyePosition - vPosition);
  if (dot(n, toEye) < 0.0) n = -n;  // two-sided: the underside is lit like the top
  float diffuse = max(dot(n, lightDirection), 0.0);
  vec3 halfway = normalize(lightDirection + toEye);
  float specular = pow(max(dot(n, halfway), 0.0), 40.0);
  // Mostly ambient + diffuse so the colour still reads as the colour-bar value.
  vec3 c = base * (0.55 + 0.45 * diffuse) + vec3(0.08 * specular);
  fragColor = vec4(min(c, vec3(1.0)), 1.0);
}
