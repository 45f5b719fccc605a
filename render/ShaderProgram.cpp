#include "render/ShaderProgram.h"

#include <regex>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "render/EmbeddedShaders.h"

namespace rotorsim {

std::string_view embeddedShaderSource(std::string_view name) {
  for (int k = 0; k < kEmbeddedShaderCount; ++k)
    if (name == kEmbeddedShaders[k].name) return kEmbeddedShaders[k].source;
  throw std::runtime_error("shader " + std::string(name) + " is not embedded (not in shaders/)");
}

std::string attributeShaderLog(std::string_view fileName, std::string_view log) {
  // Mesa: "0:LINE(COLUMN): error: ..."; NVIDIA: "0(LINE) : error ...".
  static const std::regex mesa(R"(^\s*\d+:(\d+)\(\d+\):\s*(.*)$)");
  static const std::regex nvidia(R"(^\s*\d+\((\d+)\)\s*:\s*(.*)$)");
  std::istringstream in{std::string(log)};
  std::string line, out;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::smatch m;
    if (std::regex_match(line, m, mesa) || std::regex_match(line, m, nvidia))
      out += std::string(fileName) + ":" + m[1].str() + ": " + m[2].str();
    else
      out += std::string(fileName) + ": " + line;
    out += '\n';
  }
  if (!out.empty()) out.pop_back();
  return out;
}

namespace {

GLuint compile(const GlApi& gl, GLenum type, std::string_view file, std::string_view source) {
  GLuint shader = gl.CreateShader(type);
  const char* text = source.data();
  const GLint length = GLint(source.size());
  gl.ShaderSource(shader, 1, &text, &length);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint size = 0;
    gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &size);
    std::vector<char> log(std::size_t(size) + 1, '\0');
    gl.GetShaderInfoLog(shader, size, nullptr, log.data());
    gl.DeleteShader(shader);
    throw std::runtime_error("shader compile error: " + attributeShaderLog(file, log.data()));
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const GlApi& gl, std::string_view vertexFile, std::string_view fragmentFile)
    : gl_(gl) {
  build(vertexFile, embeddedShaderSource(vertexFile), fragmentFile, embeddedShaderSource(fragmentFile));
}

ShaderProgram::ShaderProgram(const GlApi& gl, std::string_view vertexFile, std::string_view vertexSource,
                             std::string_view fragmentFile, std::string_view fragmentSource)
    : gl_(gl) {
  build(vertexFile, vertexSource, fragmentFile, fragmentSource);
}

void ShaderProgram::build(std::string_view vertexFile, std::string_view vertexSource,
                          std::string_view fragmentFile, std::string_view fragmentSource) {
  GLuint vs = compile(gl_, GL_VERTEX_SHADER, vertexFile, vertexSource);
  GLuint fs = 0;
  try {
    fs = compile(gl_, GL_FRAGMENT_SHADER, fragmentFile, fragmentSource);
  } catch (...) {
    gl_.DeleteShader(vs);
    throw;
  }
  program_ = gl_.CreateProgram();
  gl_.AttachShader(program_, vs);
  gl_.AttachShader(program_, fs);
  gl_.LinkProgram(program_);
  gl_.DeleteShader(vs);
  gl_.DeleteShader(fs);
  GLint ok = 0;
  gl_.GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint size = 0;
    gl_.GetProgramiv(program_, GL_INFO_LOG_LENGTH, &size);
    std::vector<char> log(std::size_t(size) + 1, '\0');
    gl_.GetProgramInfoLog(program_, size, nullptr, log.data());
    gl_.DeleteProgram(program_);
    throw std::runtime_error("shader link error (" + std::string(vertexFile) + " + " +
                             std::string(fragmentFile) + "): " + log.data());
  }
}

ShaderProgram::~ShaderProgram() { gl_.DeleteProgram(program_); }

}  // namespace rotorsim
