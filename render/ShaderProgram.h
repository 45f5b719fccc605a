#pragma once
// A linked vertex + fragment program from two embedded shaders/*.glsl files. A compile
// error is reported as "<file>:<line>: <message>", the line counted in the .glsl file.
#include <string>
#include <string_view>

#include "render/GlApi.h"

namespace rotorsim {

// Rewrites Mesa/NVIDIA-style info-log locations ("0:12(5): error: ..." or "0(12) : error")
// to "<fileName>:12: error: ..."; lines without a location are kept as they are.
std::string attributeShaderLog(std::string_view fileName, std::string_view log);

class ShaderProgram {
 public:
  // Throws std::runtime_error("<file>:<line>: ...") on a compile or link error.
  ShaderProgram(const GlApi& gl, std::string_view vertexFile, std::string_view fragmentFile);
  // Same, from given sources (used by tests to check the error path).
  ShaderProgram(const GlApi& gl, std::string_view vertexFile, std::string_view vertexSource,
                std::string_view fragmentFile, std::string_view fragmentSource);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { gl_.UseProgram(program_); }
  GLint uniform(const char* name) const { return gl_.GetUniformLocation(program_, name); }

 private:
  void build(std::string_view vertexFile, std::string_view vertexSource,
             std::string_view fragmentFile, std::string_view fragmentSource);
  const GlApi& gl_;
  GLuint program_ = 0;
};

}  // namespace rotorsim
