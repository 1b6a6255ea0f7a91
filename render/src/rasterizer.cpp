// The rasteriser (rasterizer.hpp): OSMesa + llvmpipe with a multisample framebuffer, or the
// null renderer when built without OSMesa.
#include "stringnet/render/rasterizer.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

#include "mesh.hpp"
#include "stringnet/render/font.hpp"

#if STRINGNET_HAVE_OSMESA
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#endif

namespace stringnet::render {

namespace {

void check_size(int width, int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::invalid_argument("rasterizer: frame size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is out of range (1..16384)");
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

#if STRINGNET_HAVE_OSMESA

namespace {

// GL entry points above OpenGL 1.1, fetched with OSMesaGetProcAddress (the portable way; Debian's
// libOSMesa also exports them, other builds need not).
#define STRINGNET_GL_FUNCTIONS(X)                                              \
  X(PFNGLGENVERTEXARRAYSPROC, glGenVertexArrays)                               \
  X(PFNGLBINDVERTEXARRAYPROC, glBindVertexArray)                               \
  X(PFNGLDELETEVERTEXARRAYSPROC, glDeleteVertexArrays)                         \
  X(PFNGLGENBUFFERSPROC, glGenBuffers)                                         \
  X(PFNGLBINDBUFFERPROC, glBindBuffer)                                         \
  X(PFNGLBUFFERDATAPROC, glBufferData)                                         \
  X(PFNGLDELETEBUFFERSPROC, glDeleteBuffers)                                   \
  X(PFNGLVERTEXATTRIBPOINTERPROC, glVertexAttribPointer)                       \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, glEnableVertexAttribArray)               \
  X(PFNGLCREATESHADERPROC, glCreateShader)                                     \
  X(PFNGLSHADERSOURCEPROC, glShaderSource)                                     \
  X(PFNGLCOMPILESHADERPROC, glCompileShader)                                   \
  X(PFNGLGETSHADERIVPROC, glGetShaderiv)                                       \
  X(PFNGLGETSHADERINFOLOGPROC, glGetShaderInfoLog)                             \
  X(PFNGLDELETESHADERPROC, glDeleteShader)                                     \
  X(PFNGLCREATEPROGRAMPROC, glCreateProgram)                                   \
  X(PFNGLATTACHSHADERPROC, glAttachShader)                                     \
  X(PFNGLBINDATTRIBLOCATIONPROC, glBindAttribLocation)                         \
  X(PFNGLLINKPROGRAMPROC, glLinkProgram)                                       \
  X(PFNGLGETPROGRAMIVPROC, glGetProgramiv)                                     \
  X(PFNGLGETPROGRAMINFOLOGPROC, glGetProgramInfoLog)                           \
  X(PFNGLUSEPROGRAMPROC, glUseProgram)                                         \
  X(PFNGLDELETEPROGRAMPROC, glDeleteProgram)                                   \
  X(PFNGLGETUNIFORMLOCATIONPROC, glGetUniformLocation)                         \
  X(PFNGLUNIFORM1IPROC, glUniform1i)                                           \
  X(PFNGLUNIFORM2FPROC, glUniform2f)                                           \
  X(PFNGLACTIVETEXTUREPROC, glActiveTexture)                                   \
  X(PFNGLBLENDFUNCSEPARATEPROC, glBlendFuncSeparate)                           \
  X(PFNGLGENFRAMEBUFFERSPROC, glGenFramebuffers)                               \
  X(PFNGLBINDFRAMEBUFFERPROC, glBindFramebuffer)                               \
  X(PFNGLDELETEFRAMEBUFFERSPROC, glDeleteFramebuffers)                         \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, glFramebufferRenderbuffer)               \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, glCheckFramebufferStatus)                 \
  X(PFNGLGENRENDERBUFFERSPROC, glGenRenderbuffers)                             \
  X(PFNGLBINDRENDERBUFFERPROC, glBindRenderbuffer)                             \
  X(PFNGLDELETERENDERBUFFERSPROC, glDeleteRenderbuffers)                       \
  X(PFNGLRENDERBUFFERSTORAGEPROC, glRenderbufferStorage)                       \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, glRenderbufferStorageMultisample) \
  X(PFNGLBLITFRAMEBUFFERPROC, glBlitFramebuffer)

struct Gl {
#define STRINGNET_GL_MEMBER(type, name) type name = nullptr;
  STRINGNET_GL_FUNCTIONS(STRINGNET_GL_MEMBER)
#undef STRINGNET_GL_MEMBER

  template <class F>
  static void load_one(F& f, const char* name) {
    f = reinterpret_cast<F>(OSMesaGetProcAddress(name));
    if (!f) throw std::runtime_error(std::string("rasterizer: OSMesa lacks ") + name);
  }
  void load() {
#define STRINGNET_GL_LOAD(type, name) load_one(name, #name);
    STRINGNET_GL_FUNCTIONS(STRINGNET_GL_LOAD)
#undef STRINGNET_GL_LOAD
  }
};

// Pixel coordinates (y down) map to GL rows directly, so image row 0 lands in GL row 0 (the
// bottom) and glReadPixels returns the image top row first with no flip.
const char* kVertexShader = R"(#version 330 core
in vec2 a_pos;
in vec2 a_uv;
in vec4 a_color;
uniform vec2 u_size;
out vec2 v_uv;
out vec4 v_color;
void main() {
  v_uv = a_uv;
  v_color = a_color;
  gl_Position = vec4(a_pos / u_size * 2.0 - 1.0, 0.0, 1.0);
}
)";

// u < 0: solid colour; else the alpha is scaled by the glyph coverage at texel (u, v).
const char* kFragmentShader = R"(#version 330 core
in vec2 v_uv;
in vec4 v_color;
uniform sampler2D u_atlas;
out vec4 o_color;
void main() {
  float coverage = v_uv.x < 0.0 ? 1.0 : texelFetch(u_atlas, ivec2(v_uv), 0).r;
  o_color = vec4(v_color.rgb, v_color.a * coverage);
}
)";

}  // namespace

struct Rasterizer::Impl {
  int width = 0, height = 0, samples = 0, channels = 3;
  bool touched_only = true;
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> default_buffer;  // the context's own (unused) 1×1 colour buffer
  Gl gl;
  GLuint program = 0, vao = 0, vbo = 0, texture = 0;
  GLuint ms_fbo = 0, ms_rb = 0, resolve_fbo = 0, resolve_rb = 0;
  GLint u_size = -1, u_atlas = -1;
  int atlas_version = -1, atlas_size = 0;
  std::unique_ptr<Font> font;
  Mesh mesh;
  std::vector<PixelRect> rects;  // where the multisample buffer is cleared and resolved
  RasterTimings timings;
  std::string renderer;

  void make_current() {
    if (OSMesaGetCurrentContext() == ctx) return;
    if (!OSMesaMakeCurrent(ctx, default_buffer.data(), GL_UNSIGNED_BYTE, 1, 1))
      throw std::runtime_error("rasterizer: OSMesaMakeCurrent failed");
  }

  GLuint compile(GLenum kind, const char* src) {
    const GLuint s = gl.glCreateShader(kind);
    gl.glShaderSource(s, 1, &src, nullptr);
    gl.glCompileShader(s);
    GLint ok = 0;
    gl.glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      char log[1024] = {};
      gl.glGetShaderInfoLog(s, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("rasterizer: shader compile failed: ") + log);
    }
    return s;
  }

  void init(const RasterizerOptions& options) {
    create_context(options);
    link_program();
    make_vertex_layout();
    make_atlas_texture();
    make_framebuffers();
    font = Font::open(options.font_path.empty() ? default_font_path() : options.font_path);
  }

  /// The OSMesa context (made current), the GL entry points, the renderer's name and the sample
  /// count the driver allows.
  void create_context(const RasterizerOptions& options) {
    // A core-profile context; OSMesa's compatibility context (GL 4.5 on Mesa 22) as fallback.
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
    if (!ctx) throw std::runtime_error("rasterizer: OSMesa could not create a context");
    default_buffer.assign(4, 0);
    make_current();
    gl.load();
    renderer = std::string(reinterpret_cast<const char*>(glGetString(GL_RENDERER))) + "; OpenGL " +
               reinterpret_cast<const char*>(glGetString(GL_VERSION));

    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples = std::clamp(options.samples, 0, std::max(0, static_cast<int>(max_samples)));
    if (samples == 1) samples = 0;
  }

  /// The shader program and its uniforms.
  void link_program() {
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
    program = gl.glCreateProgram();
    gl.glAttachShader(program, vs);
    gl.glAttachShader(program, fs);
    gl.glBindAttribLocation(program, 0, "a_pos");
    gl.glBindAttribLocation(program, 1, "a_uv");
    gl.glBindAttribLocation(program, 2, "a_color");
    gl.glLinkProgram(program);
    gl.glDeleteShader(vs);
    gl.glDeleteShader(fs);
    GLint ok = 0;
    gl.glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
      char log[1024] = {};
      gl.glGetProgramInfoLog(program, sizeof log, nullptr, log);
      throw std::runtime_error(std::string("rasterizer: shader link failed: ") + log);
    }
    u_size = gl.glGetUniformLocation(program, "u_size");
    u_atlas = gl.glGetUniformLocation(program, "u_atlas");
  }

  /// The vertex array and buffer, laid out as Vertex (position, atlas uv, colour).
  void make_vertex_layout() {
    gl.glGenVertexArrays(1, &vao);
    gl.glBindVertexArray(vao);
    gl.glGenBuffers(1, &vbo);
    gl.glBindBuffer(GL_ARRAY_BUFFER, vbo);
    const auto stride = static_cast<GLsizei>(sizeof(Vertex));
    gl.glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<const void*>(offsetof(Vertex, x)));
    gl.glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride,
                             reinterpret_cast<const void*>(offsetof(Vertex, u)));
    gl.glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                             reinterpret_cast<const void*>(offsetof(Vertex, rgba)));
    for (GLuint i = 0; i < 3; ++i) gl.glEnableVertexAttribArray(i);
  }

  /// The glyph atlas texture, 1×1 until the first upload_atlas().
  void make_atlas_texture() {
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    const unsigned char zero = 0;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, 1, 1, 0, GL_RED, GL_UNSIGNED_BYTE, &zero);
  }

  void make_framebuffers() {
    // The multisample framebuffer we draw into, and the single-sample one it resolves into.
    auto framebuffer = [&](GLuint& fbo, GLuint& rb, int n) {
      gl.glGenFramebuffers(1, &fbo);
      gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
      gl.glGenRenderbuffers(1, &rb);
      gl.glBindRenderbuffer(GL_RENDERBUFFER, rb);
      if (n > 0)
        gl.glRenderbufferStorageMultisample(GL_RENDERBUFFER, n, GL_RGBA8, width, height);
      else
        gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
      gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
      if (gl.glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("rasterizer: incomplete framebuffer (" + std::to_string(n) +
                                 " samples)");
    };
    framebuffer(resolve_fbo, resolve_rb, 0);
    if (samples > 0) framebuffer(ms_fbo, ms_rb, samples);
  }

  void upload_atlas() {
    if (!font || font->atlas_version() == atlas_version) return;
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (font->atlas_size() != atlas_size) {
      atlas_size = font->atlas_size();
      glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas_size, atlas_size, 0, GL_RED, GL_UNSIGNED_BYTE,
                   font->atlas().data());
    } else {
      glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, atlas_size, atlas_size, GL_RED, GL_UNSIGNED_BYTE,
                      font->atlas().data());
    }
    atlas_version = font->atlas_version();
  }

  void draw(const DrawList& list, Image& out) {
    auto t0 = std::chrono::steady_clock::now();
    tessellate(list, font.get(), mesh);
    timings.tessellate_ms = ms_since(t0);

    t0 = std::chrono::steady_clock::now();
    make_current();
    upload_atlas();
    const Rgba bg = list.background;
    glClearColor(static_cast<float>(bg.r) / 255.0f, static_cast<float>(bg.g) / 255.0f,
                 static_cast<float>(bg.b) / 255.0f, static_cast<float>(bg.a) / 255.0f);
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo);
    glClear(GL_COLOR_BUFFER_BIT);
    if (samples > 0) {
      // Clearing and resolving 4 samples per pixel is most of llvmpipe's cost for these mostly
      // empty frames (docs/benchmarks.md "Rendering"); do both only where triangles can land.
      // The rest of the resolved frame keeps the background it was just cleared to.
      rects = touched_only ? touched_rects(mesh, width, height)
                           : std::vector<PixelRect>{{0, 0, width, height}};
      gl.glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo);
      glEnable(GL_SCISSOR_TEST);
      for (const PixelRect& r : rects) {
        glScissor(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
        glClear(GL_COLOR_BUFFER_BIT);
      }
      glDisable(GL_SCISSOR_TEST);
    }
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glEnable(GL_BLEND);
    gl.glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl.glUseProgram(program);
    gl.glUniform2f(u_size, static_cast<float>(width), static_cast<float>(height));
    gl.glUniform1i(u_atlas, 0);
    gl.glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, texture);
    gl.glBindVertexArray(vao);
    gl.glBindBuffer(GL_ARRAY_BUFFER, vbo);
    const std::size_t bytes = mesh.vertices.size() * sizeof(Vertex);
    if (bytes > 0) {
      gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), mesh.vertices.data(),
                      GL_STREAM_DRAW);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.vertices.size()));
    }
    if (samples > 0) {
      gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo);
      gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo);
      for (const PixelRect& r : rects)
        gl.glBlitFramebuffer(r.x0, r.y0, r.x1, r.y1, r.x0, r.y0, r.x1, r.y1, GL_COLOR_BUFFER_BIT,
                             GL_NEAREST);
    }
    glFinish();
    timings.raster_ms = ms_since(t0);

    t0 = std::chrono::steady_clock::now();
    if (out.width != width || out.height != height || out.channels != channels ||
        out.pixels.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                                 static_cast<std::size_t>(channels))
      out = Image(width, height, channels);
    gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, channels == 4 ? GL_RGBA : GL_RGB, GL_UNSIGNED_BYTE,
                 out.pixels.data());
    timings.readback_ms = ms_since(t0);
    if (const GLenum err = glGetError(); err != GL_NO_ERROR)
      throw std::runtime_error("rasterizer: OpenGL error " + std::to_string(err));
  }

  ~Impl() {
    if (!ctx) return;
    if (OSMesaMakeCurrent(ctx, default_buffer.data(), GL_UNSIGNED_BYTE, 1, 1) &&
        gl.glDeleteProgram) {
      gl.glDeleteProgram(program);
      gl.glDeleteBuffers(1, &vbo);
      gl.glDeleteVertexArrays(1, &vao);
      glDeleteTextures(1, &texture);
      gl.glDeleteFramebuffers(1, &resolve_fbo);
      gl.glDeleteRenderbuffers(1, &resolve_rb);
      if (ms_fbo) {
        gl.glDeleteFramebuffers(1, &ms_fbo);
        gl.glDeleteRenderbuffers(1, &ms_rb);
      }
    }
    OSMesaDestroyContext(ctx);
  }
};

Rasterizer::Rasterizer(int width, int height, const RasterizerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  check_size(width, height);
  if (options.channels != 3 && options.channels != 4)
    throw std::invalid_argument("rasterizer: channels must be 3 or 4");
  impl_->width = width;
  impl_->height = height;
  impl_->channels = options.channels;
  impl_->touched_only = options.resolve_touched_only;
  impl_->init(options);
}

void Rasterizer::draw(const DrawList& list, Image& out) { impl_->draw(list, out); }
int Rasterizer::samples() const { return impl_->samples; }
std::string Rasterizer::renderer() const { return impl_->renderer; }
bool Rasterizer::available() { return true; }

#else  // the null renderer

struct Rasterizer::Impl {
  int width = 0, height = 0, channels = 3;
  RasterTimings timings;
};

Rasterizer::Rasterizer(int width, int height, const RasterizerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  check_size(width, height);
  impl_->width = width;
  impl_->height = height;
  impl_->channels = options.channels == 4 ? 4 : 3;
}

void Rasterizer::draw(const DrawList& list, Image& out) {
  const auto t0 = std::chrono::steady_clock::now();
  out = Image(impl_->width, impl_->height, impl_->channels);
  const std::uint8_t bg[4] = {list.background.r, list.background.g, list.background.b,
                              list.background.a};
  for (std::size_t i = 0; i < out.pixels.size(); ++i)
    out.pixels[i] = bg[i % static_cast<std::size_t>(impl_->channels)];
  impl_->timings.raster_ms = ms_since(t0);
}
int Rasterizer::samples() const { return 0; }
std::string Rasterizer::renderer() const { return "null"; }
bool Rasterizer::available() { return false; }

#endif

Rasterizer::~Rasterizer() = default;
Image Rasterizer::draw(const DrawList& list) {
  Image out;
  draw(list, out);
  return out;
}
int Rasterizer::width() const { return impl_->width; }
int Rasterizer::height() const { return impl_->height; }
const RasterTimings& Rasterizer::last_timings() const { return impl_->timings; }

}  // namespace stringnet::render
