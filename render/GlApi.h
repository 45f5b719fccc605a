#pragma once
// The OpenGL 3.3 core functions the renderer uses, loaded through the context's
// GetProcAddress (OSMesaGetProcAddress / eglGetProcAddress). A plain table of function
// pointers owned by the context: no global loader state, no GLEW.
#include <GL/glcorearb.h>

namespace rotorsim {

#define ROTORSIM_GL_FUNCTIONS(X)                                               \
  X(PFNGLGETSTRINGPROC, GetString)                                             \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                         \
  X(PFNGLGETERRORPROC, GetError)                                               \
  X(PFNGLENABLEPROC, Enable)                                                   \
  X(PFNGLDISABLEPROC, Disable)                                                 \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                             \
  X(PFNGLVIEWPORTPROC, Viewport)                                               \
  X(PFNGLSCISSORPROC, Scissor)                                                 \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                           \
  X(PFNGLCLEARPROC, Clear)                                                     \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                                           \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                             \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                             \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                                     \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                         \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                           \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                           \
  X(PFNGLFINISHPROC, Finish)                                                   \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                 \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                           \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                 \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                 \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                       \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                   \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                                 \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                               \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                         \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                               \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample)   \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                         \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                   \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                         \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                           \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                     \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                     \
  X(PFNGLCREATESHADERPROC, CreateShader)                                       \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                       \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                     \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                         \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                               \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                       \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                     \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                       \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                         \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                       \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                             \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                     \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                           \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                           \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                             \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                             \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                             \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                             \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                             \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                               \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                 \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                           \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                 \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                           \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                     \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                           \
  X(PFNGLBUFFERDATAPROC, BufferData)                                           \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                         \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                 \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                           \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                                       \
  X(PFNGLDRAWELEMENTSBASEVERTEXPROC, DrawElementsBaseVertex)

struct GlApi {
#define ROTORSIM_GL_DECLARE(type, name) type name = nullptr;
  ROTORSIM_GL_FUNCTIONS(ROTORSIM_GL_DECLARE)
#undef ROTORSIM_GL_DECLARE
};

using GlProcLoader = void* (*)(const char* name);

// Fills every pointer of `gl` from `loader` ("gl" + name); throws std::runtime_error
// naming the first function the implementation does not provide.
void loadGlApi(GlApi& gl, GlProcLoader loader);

}  // namespace rotorsim
