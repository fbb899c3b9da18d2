#include "render/gl_resources.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/arena_image.hpp"

namespace zt::render {
namespace {

void checkShader(GLuint shader, const char* what) {
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return;
  std::array<char, 1024> log{};
  glGetShaderInfoLog(shader, log.size(), nullptr, log.data());
  throw std::runtime_error(std::string("render: ") + what + " shader: " + log.data());
}

// A shader from its source parts, in order (the first holds the #version line).
GLuint compile(GLenum type, const std::vector<const char*>& parts, const char* what) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, static_cast<GLsizei>(parts.size()), parts.data(), nullptr);
  glCompileShader(s);
  checkShader(s, what);
  return s;
}

void findUniforms(Program& p) {
  auto loc = [&](const char* n) { return glGetUniformLocation(p.id, n); };
  p.mvp = loc("u_mvp");
  p.model = loc("u_model");
  p.rgba = loc("u_rgba");
  p.to_light = loc("u_to_light");
  p.ambient = loc("u_ambient");
  p.directional = loc("u_directional");
  p.inv_gamma = loc("u_inv_gamma");
  p.field = loc("u_field");
  p.uv_map = loc("u_uv_map");
  p.black = loc("u_black");
  p.label = loc("u_label");
  p.model_view = loc("u_model_view");
  p.lens = loc("u_lens");
  p.viewport = loc("u_viewport");
  p.cos_clip = loc("u_cos_clip");
  p.cam_rot = loc("u_cam_rot");
  p.cam_pos = loc("u_cam_pos");
  p.screen_rect = loc("u_screen_rect");
  p.panel_rect = loc("u_panel_rect");
  p.panel_rgba = loc("u_panel_rgba");
  p.label_mode = loc("u_label_mode");
}

// Pixel positions 0, cell, 2 cell, ... and the far edge `size`.
std::vector<int> ticks(int size, int cell) {
  std::vector<int> t;
  for (int v = 0; v < size; v += cell) t.push_back(v);
  t.push_back(size);
  return t;
}

}  // namespace

OffscreenContext::OffscreenContext() {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
  if (ctx_ == nullptr) throw std::runtime_error("render: OSMesaCreateContextAttribs failed");
}

OffscreenContext::~OffscreenContext() {
  if (ctx_ != nullptr) OSMesaDestroyContext(ctx_);
}

void OffscreenContext::makeCurrent() {
  if (!OSMesaMakeCurrent(ctx_, dummy_buffer_.data(), GL_UNSIGNED_BYTE, 8, 8))
    throw std::runtime_error("render: OSMesaMakeCurrent failed");
}

GpuMesh uploadMesh(const desc::Mesh& m) {
  GpuMesh g;
  std::vector<float> interleaved;
  const std::size_t n = m.positions.size() / 3;
  interleaved.reserve(n * 6);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) interleaved.push_back(m.positions[i * 3 + k]);
    for (int k = 0; k < 3; ++k)
      interleaved.push_back(m.normals.size() == m.positions.size() ? m.normals[i * 3 + k]
                                                                   : (k == 2 ? 1.0f : 0.0f));
  }
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)),
               interleaved.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &g.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)), m.indices.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  g.index_count = static_cast<GLsizei>(m.indices.size());
  return g;
}

void releaseMesh(GpuMesh& g) {
  glDeleteBuffers(1, &g.vbo);
  glDeleteBuffers(1, &g.ibo);
  glDeleteVertexArrays(1, &g.vao);
}

Program linkProgram(const std::vector<const char*>& vertex_parts, const char* fragment_source,
                    const char* what) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_parts, "vertex");
  const GLuint fs = compile(GL_FRAGMENT_SHADER, {fragment_source}, what);
  Program p;
  p.id = glCreateProgram();
  glAttachShader(p.id, vs);
  glAttachShader(p.id, fs);
  glLinkProgram(p.id);
  GLint ok = GL_FALSE;
  glGetProgramiv(p.id, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE)
    throw std::runtime_error(std::string("render: ") + what + " program does not link");
  glDeleteShader(vs);
  glDeleteShader(fs);
  findUniforms(p);
  return p;
}

void setLabel(const Program& p, std::uint32_t label) {
  glUniform4f(p.label, float(label & 0xFF) / 255.0f, float((label >> 8) & 0xFF) / 255.0f,
              float((label >> 16) & 0xFF) / 255.0f, 1.0f);
}

const Fbo& FramebufferCache::get(int w, int h) {
  auto it = fbos_.find({w, h});
  if (it != fbos_.end()) return it->second;
  Fbo f;
  glGenFramebuffers(1, &f.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, f.fbo);
  glGenRenderbuffers(1, &f.colour);
  glBindRenderbuffer(GL_RENDERBUFFER, f.colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, f.colour);
  glGenRenderbuffers(1, &f.depth);
  glBindRenderbuffer(GL_RENDERBUFFER, f.depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, f.depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("render: incomplete framebuffer " + std::to_string(w) + "x" +
                             std::to_string(h));
  return fbos_.emplace(std::pair{w, h}, f).first->second;
}

void FramebufferCache::release() {
  for (auto& [size, f] : fbos_) {
    glDeleteFramebuffers(1, &f.fbo);
    glDeleteRenderbuffers(1, &f.colour);
    glDeleteRenderbuffers(1, &f.depth);
  }
  fbos_.clear();
}

void FieldTexture::create() {
  glGenTextures(1, &id_);
}

void FieldTexture::release() {
  glDeleteTextures(1, &id_);
}

void FieldTexture::show(const ImageRgba8* img, std::uint64_t version, double arena_w,
                        double arena_h) {
  if (uploaded_ && img == shown_ && version == version_) return;
  static const ImageRgba8 white = ImageRgba8::filled(1, 1, Rgba8{255, 255, 255, 255});
  const ImageRgba8& shown = img->width > 0 && img->height > 0 ? *img : white;
  if (!shown.valid()) throw std::invalid_argument("render: field image buffer/size mismatch");
  glBindTexture(GL_TEXTURE_2D, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Row 0 of the image (its top) becomes texture row t = 0, so t = pixel row / height.
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, shown.width, shown.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               shown.rgba.data());
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  // Texture coordinates from core/arena_image (affine in x and y): pixel = a * x + b.
  const PixelPos p0 = arenaToPixel(0.0, 0.0, arena_w, arena_h, shown.width, shown.height);
  const PixelPos p1 = arenaToPixel(1.0, 1.0, arena_w, arena_h, shown.width, shown.height);
  uv_map_ = {
      static_cast<float>((p1.x - p0.x) / shown.width), static_cast<float>(p0.x / shown.width),
      static_cast<float>((p1.y - p0.y) / shown.height), static_cast<float>(p0.y / shown.height)};
  uploaded_ = true;
  ++uploads_;
  shown_ = img;
  version_ = version;
}

void readTopRowFirst(int w, int h, std::vector<std::uint8_t>& out) {
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  out.resize(row * static_cast<std::size_t>(h));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out.data());
  for (int y = 0; y < h / 2; ++y)
    std::swap_ranges(out.begin() + static_cast<std::ptrdiff_t>(y * row),
                     out.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                     out.begin() + static_cast<std::ptrdiff_t>((h - 1 - y) * row));
}

GpuMesh uploadRayGrid(const Lens& lens, int scale, int cell) {
  LensDef fine_def = lens.def();
  fine_def.width *= scale;
  fine_def.height *= scale;
  const Lens fine(fine_def);
  const std::vector<int> xs = ticks(fine_def.width, cell * scale);
  const std::vector<int> ys = ticks(fine_def.height, cell * scale);
  desc::Mesh m;
  for (int py : ys)
    for (int px : xs) {
      const Vec3 ray = fine.unproject(px, py);
      m.positions.insert(m.positions.end(), {float(2.0 * px / fine_def.width - 1.0),
                                             float(1.0 - 2.0 * py / fine_def.height), 0.0f});
      m.normals.insert(m.normals.end(), {float(ray.x()), float(ray.y()), float(ray.z())});
    }
  const auto nx = static_cast<std::uint32_t>(xs.size());
  for (std::uint32_t j = 0; j + 1 < ys.size(); ++j)
    for (std::uint32_t i = 0; i + 1 < nx; ++i) {
      const std::uint32_t a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  return uploadMesh(m);
}

}  // namespace zt::render
