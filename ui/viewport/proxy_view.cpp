#include "viewport/proxy_view.h"

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <time.h>

#include "core/error.h"
#include "render/camera.h"

namespace glow::ui {

namespace {

constexpr int kStrandSegments = 12;  // line segments (and splats + 1) along each strand

const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 model, viewProjection;
out vec3 world;
void main() {
  vec4 w = model * vec4(position, 1.0);
  world = w.xyz;
  gl_Position = viewProjection * w;
})";

// Flat shading from the screen-space derivatives of the position (no normals to upload): a key
// light over the camera's shoulder, a fill, and an ambient floor so nothing is black.
const char* kMeshFragment = R"(#version 330 core
in vec3 world;
uniform vec3 albedo, eye, key, fill;
uniform float alpha;
out vec4 colour;
void main() {
  vec3 n = normalize(cross(dFdx(world), dFdy(world)));
  if (dot(n, eye - world) < 0.0) n = -n;
  float light = 0.22 + 0.85 * max(dot(n, key), 0.0) + 0.3 * max(dot(n, fill), 0.0);
  colour = vec4(pow(albedo * light, vec3(1.0 / 2.2)), alpha);
})";

const char* kStrandVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 emitted;
layout(location = 2) in float radius;
uniform mat4 model, viewProjection;
uniform float pixelsPerUnitAtOne;  // film height in pixels / (2 tan(fov / 2)); 0: orthographic
uniform float pixelsPerUnit;       // orthographic: film height in pixels / film height
out vec3 colourIn;
void main() {
  gl_Position = viewProjection * model * vec4(position, 1.0);
  colourIn = emitted;
  float scale = pixelsPerUnitAtOne > 0.0 ? pixelsPerUnitAtOne / max(gl_Position.w, 1e-6) : pixelsPerUnit;
  // The splat covers the active region's diameter, at least a few pixels so thin strands show.
  gl_PointSize = clamp(2.0 * radius * scale * 3.0, 3.0, 64.0);
})";

const char* kLineFragment = R"(#version 330 core
in vec3 colourIn;
out vec4 colour;
void main() { colour = vec4(pow(colourIn, vec3(1.0 / 2.2)), 1.0); })";

// Additive Gaussian splat: the glow's cross-section seen from the side.
const char* kSplatFragment = R"(#version 330 core
in vec3 colourIn;
out vec4 colour;
void main() {
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  float g = exp(-4.0 * dot(p, p));
  colour = vec4(colourIn * g * 0.35, 1.0);
})";

unsigned compile(GLenum kind, const char* source) {
  const unsigned shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw GlowError(std::string("proxy shader: ") + log);
  }
  return shader;
}

unsigned link(const char* vertex, const char* fragment) {
  const unsigned program = glCreateProgram();
  const unsigned v = compile(GL_VERTEX_SHADER, vertex), f = compile(GL_FRAGMENT_SHADER, fragment);
  glAttachShader(program, v);
  glAttachShader(program, f);
  glLinkProgram(program);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw GlowError("proxy shader: link failed");
  return program;
}

glm::mat4 toFloat(const Mat4& m) { return glm::mat4(m); }

void setMatrix(unsigned program, const char* name, const glm::mat4& m) {
  glUniformMatrix4fv(glGetUniformLocation(program, name), 1, GL_FALSE, &m[0][0]);
}
void setVec3(unsigned program, const char* name, const Vec3& v) {
  glUniform3f(glGetUniformLocation(program, name), float(v.x), float(v.y), float(v.z));
}

// The OpenGL view-projection of the path tracer's camera: the same frame and field of view, so
// the proxy and the traced image line up. Depth range from the scene's extent.
struct ViewProjection {
  glm::mat4 matrix;
  Vec3 eye, right, up, forward;
  float pixelsPerUnitAtOne = 0.0f, pixelsPerUnit = 0.0f;
};

ViewProjection viewProjection(const CameraSettings& settings, int width, int height, double sceneRadius) {
  const Camera camera = makeCamera(settings, width, height);
  ViewProjection vp;
  const double distance = glm::length(settings.target - settings.position);
  const double far = std::max(1e-3, distance + 4.0 * sceneRadius + 1.0), near = far * 1e-4;
  std::visit(
      [&](const auto& c) {
        vp.eye = c.position;
        vp.right = c.frame.x;
        vp.up = c.frame.y;
        vp.forward = c.frame.z;
        Mat4 view(1.0);
        for (int i = 0; i < 3; ++i) {
          view[i][0] = c.frame.x[i];
          view[i][1] = c.frame.y[i];
          view[i][2] = -c.frame.z[i];
        }
        view[3] = Vec4(-glm::dot(c.frame.x, c.position), -glm::dot(c.frame.y, c.position), glm::dot(c.frame.z, c.position), 1.0);
        Mat4 projection;
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, PerspectiveCamera>) {
          projection = glm::perspective(2.0 * std::atan(c.tanHalfFovY), c.aspect, near, far);
          vp.pixelsPerUnitAtOne = float(height / (2.0 * c.tanHalfFovY));
        } else {
          projection = glm::ortho(-c.halfHeight * c.aspect, c.halfHeight * c.aspect, -c.halfHeight, c.halfHeight, -far, far);
          vp.pixelsPerUnit = float(height / (2.0 * c.halfHeight));
        }
        vp.matrix = toFloat(projection * view);
      },
      camera);
  return vp;
}

}  // namespace

ProxyView::~ProxyView() {
  for (unsigned p : {meshProgram_, lineProgram_, splatProgram_})
    if (p) glDeleteProgram(p);
  if (framebuffer_) glDeleteFramebuffers(1, &framebuffer_);
  if (colour_) glDeleteTextures(1, &colour_);
  if (depth_) glDeleteRenderbuffers(1, &depth_);
  for (unsigned a : {meshVao_, strandVao_})
    if (a) glDeleteVertexArrays(1, &a);
  for (unsigned b : {meshVbo_, meshEbo_, strandVbo_})
    if (b) glDeleteBuffers(1, &b);
}

void ProxyView::ensurePrograms() {
  if (meshProgram_) return;
  meshProgram_ = link(kMeshVertex, kMeshFragment);
  lineProgram_ = link(kStrandVertex, kLineFragment);
  splatProgram_ = link(kStrandVertex, kSplatFragment);
  glGenVertexArrays(1, &meshVao_);
  glGenBuffers(1, &meshVbo_);
  glGenBuffers(1, &meshEbo_);
  glGenVertexArrays(1, &strandVao_);
  glGenBuffers(1, &strandVbo_);
}

void ProxyView::ensureTarget(int width, int height) {
  if (framebuffer_ && width == width_ && height == height_) return;
  if (!framebuffer_) {
    glGenFramebuffers(1, &framebuffer_);
    glGenTextures(1, &colour_);
    glGenRenderbuffers(1, &depth_);
  }
  glBindTexture(GL_TEXTURE_2D, colour_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour_, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw GlowError("proxy: incomplete framebuffer");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  width_ = width;
  height_ = height;
}

void ProxyView::uploadMeshes(const SceneStages& stages) {
  if (uploadedMeshes_ == stages.geometry.meshes) return;
  std::vector<float> positions;
  std::vector<uint32_t> indices;
  meshes_.clear();
  meshExtent_.clear();
  for (const auto& mesh : stages.geometry.meshes) {
    MeshRange r;
    r.baseVertex = static_cast<int32_t>(positions.size() / 3);
    r.firstIndex = static_cast<uint32_t>(indices.size());
    double extent = 0.0;
    for (const Vec3& p : mesh->positions) {
      positions.insert(positions.end(), {float(p.x), float(p.y), float(p.z)});
      extent = std::max(extent, glm::length(p));
    }
    meshExtent_.push_back(extent);
    for (const auto& t : mesh->triangles) indices.insert(indices.end(), t.begin(), t.end());
    r.indexCount = static_cast<uint32_t>(indices.size()) - r.firstIndex;
    meshes_.push_back(r);
  }
  glBindVertexArray(meshVao_);
  glBindBuffer(GL_ARRAY_BUFFER, meshVbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(float)), positions.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, meshEbo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)), indices.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);
  uploadedMeshes_ = stages.geometry.meshes;
}

void ProxyView::uploadStrands(const SceneStages& stages) {
  if (uploadedStrands_ == stages.strands && uploadedGlow_ == stages.glow) return;
  const auto& strands = stages.strands->strands;
  const GlowField* glow = stages.glow.get();
  const bool solved = glow && glow->strandCount() == strands.size();
  // Emitted power per unit length along each strand, normalised by the brightest point, so the
  // lines show where the glow is (sqrt: the eye reads the dim tails too).
  std::vector<float> density(strands.size() * (kStrandSegments + 1), 0.0f), radius(density.size(), 0.0f);
  float brightest = 0.0f;
  if (solved)
    for (size_t i = 0; i < strands.size(); ++i) {
      const double length = glow->strand(i).curve.length();
      for (int k = 0; k <= kStrandSegments; ++k) {
        const StrandSample s = glow->profile(i, length * k / kStrandSegments);
        density[i * (kStrandSegments + 1) + k] = std::isfinite(s.powerDensity) ? float(s.powerDensity) : 0.0f;
        radius[i * (kStrandSegments + 1) + k] = std::isfinite(s.activeRadius) ? float(s.activeRadius) : 0.0f;
        brightest = std::max(brightest, density[i * (kStrandSegments + 1) + k]);
      }
    }
  std::vector<float> lines, splats;  // x y z r g b radius
  lineRanges_.clear();
  splatRanges_.clear();
  auto point = [&](std::vector<float>& out, size_t i, int k) {
    const Vec3 p = strands[i].curve.position(double(k) / kStrandSegments);
    const size_t at = i * (kStrandSegments + 1) + k;
    const float level = brightest > 0.0f ? std::sqrt(density[at] / brightest) : 0.0f;
    const Vec3 gas = solved ? glow->colour(i) : Vec3(0.5, 0.8, 1.0);
    const float shade = solved ? std::max(0.12f, level) : 0.6f;
    out.insert(out.end(), {float(p.x), float(p.y), float(p.z), float(gas.x) * shade, float(gas.y) * shade,
                           float(gas.z) * shade, radius[at]});
  };
  for (size_t i = 0; i < strands.size(); ++i) {
    if (lineRanges_.empty() || lineRanges_.back().mesh != strands[i].mesh) {
      lineRanges_.push_back({strands[i].mesh, static_cast<uint32_t>(lines.size() / 7), 0});
      splatRanges_.push_back({strands[i].mesh, static_cast<uint32_t>(splats.size() / 7), 0});
    }
    for (int k = 0; k < kStrandSegments; ++k) {
      point(lines, i, k);
      point(lines, i, k + 1);
    }
    for (int k = 0; k <= kStrandSegments; ++k)
      if (solved && density[i * (kStrandSegments + 1) + k] > 0.0f) point(splats, i, k);
    lineRanges_.back().vertexCount = static_cast<uint32_t>(lines.size() / 7) - lineRanges_.back().firstVertex;
    splatRanges_.back().vertexCount = static_cast<uint32_t>(splats.size() / 7) - splatRanges_.back().firstVertex;
  }
  lineVertices_ = static_cast<uint32_t>(lines.size() / 7);
  lines.insert(lines.end(), splats.begin(), splats.end());
  glBindVertexArray(strandVao_);
  glBindBuffer(GL_ARRAY_BUFFER, strandVbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(float)), lines.data(), GL_STATIC_DRAW);
  const GLsizei stride = 7 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
  glBindVertexArray(0);
  uploadedStrands_ = stages.strands;
  uploadedGlow_ = stages.glow;
  strandsScene_ = stages.scene;
}

void ProxyView::prepare(const SceneStages& stages) {
  ensurePrograms();
  uploadMeshes(stages);
  uploadStrands(stages);
}

namespace {
// CPU time of the whole process: the UI thread's and OpenGL's (Mesa's llvmpipe rasterises on its
// own threads); the render threads are held while the proxy is up, so this is the proxy's cost
// whatever else the machine is doing.
double processCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}
}  // namespace

unsigned ProxyView::draw(const Scene& scene, const SceneStages& stages, int width, int height) {
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = processCpuMs();
  prepare(stages);
  ensureTarget(std::max(1, width), std::max(1, height));

  // A rough extent of the scene for the depth range: the meshes' object-space reach, scaled and
  // moved by their transforms.
  double radius = 1.0;
  for (size_t m = 0; m < scene.meshes.size() && m < meshExtent_.size(); ++m) {
    const Transform& t = scene.meshes[m].transform;
    const double scale = std::max({std::abs(t.scale.x), std::abs(t.scale.y), std::abs(t.scale.z)});
    radius = std::max(radius, glm::length(t.translate) + scale * meshExtent_[m]);
  }
  const ViewProjection vp = viewProjection(scene.camera, width_, height_, radius);
  const Vec3 key = glm::normalize(-0.45 * vp.right + 0.7 * vp.up - 0.55 * vp.forward);
  const Vec3 fill = glm::normalize(0.8 * vp.right + 0.1 * vp.up - 0.6 * vp.forward);

  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_, height_);
  const EnvironmentSettings& env = scene.environment;
  const Vec3 background = env.studio ? Vec3(0.36) : glm::clamp(env.color * env.intensity * 4.0, Vec3(0.02), Vec3(0.6));
  glClearColor(float(background.x), float(background.y), float(background.z), 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);

  // Meshes in the document's current transforms (a gizmo drag moves them live): opaque first,
  // then glass, blended, without writing depth.
  const size_t meshCount = std::min({meshes_.size(), scene.meshes.size(), stages.render->materials->size()});
  glUseProgram(meshProgram_);
  setMatrix(meshProgram_, "viewProjection", vp.matrix);
  setVec3(meshProgram_, "eye", vp.eye);
  setVec3(meshProgram_, "key", key);
  setVec3(meshProgram_, "fill", fill);
  glBindVertexArray(meshVao_);
  for (int pass = 0; pass < 2; ++pass) {
    const bool glassPass = pass == 1;
    if (glassPass) {
      glEnable(GL_BLEND);
      glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      glDepthMask(GL_FALSE);
    }
    for (size_t m = 0; m < meshCount; ++m) {
      const bool glass = std::holds_alternative<DielectricMaterial>(scene.meshes[m].material);
      if (glass != glassPass) continue;
      const Rgb albedo = bsdfAlbedo((*stages.render->materials)[m]);
      setMatrix(meshProgram_, "model", toFloat(scene.meshes[m].transform.matrix()));
      setVec3(meshProgram_, "albedo", glass ? Vec3(0.8, 0.85, 0.9) : glm::clamp(albedo, Vec3(0.04), Vec3(1.0)));
      glUniform1f(glGetUniformLocation(meshProgram_, "alpha"), glass ? 0.18f : 1.0f);
      glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(meshes_[m].indexCount), GL_UNSIGNED_INT,
                               reinterpret_cast<void*>(static_cast<uintptr_t>(meshes_[m].firstIndex) * sizeof(uint32_t)),
                               meshes_[m].baseVertex);
    }
  }

  // Strands carried with their mesh: the change of its transform since they were grown.
  auto strandModel = [&](int32_t mesh) -> glm::mat4 {
    if (mesh < 0 || size_t(mesh) >= scene.meshes.size() || size_t(mesh) >= strandsScene_.meshes.size()) return glm::mat4(1.0f);
    return toFloat(scene.meshes[mesh].transform.matrix() * glm::inverse(strandsScene_.meshes[mesh].transform.matrix()));
  };
  glBindVertexArray(strandVao_);
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(lineProgram_);
  setMatrix(lineProgram_, "viewProjection", vp.matrix);
  for (const StrandRange& r : lineRanges_) {
    setMatrix(lineProgram_, "model", strandModel(r.mesh));
    glDrawArrays(GL_LINES, static_cast<GLint>(r.firstVertex), static_cast<GLsizei>(r.vertexCount));
  }
  glEnable(GL_PROGRAM_POINT_SIZE);
  glBlendFunc(GL_ONE, GL_ONE);
  glUseProgram(splatProgram_);
  setMatrix(splatProgram_, "viewProjection", vp.matrix);
  glUniform1f(glGetUniformLocation(splatProgram_, "pixelsPerUnitAtOne"), vp.pixelsPerUnitAtOne);
  glUniform1f(glGetUniformLocation(splatProgram_, "pixelsPerUnit"), vp.pixelsPerUnit);
  for (const StrandRange& r : splatRanges_) {
    setMatrix(splatProgram_, "model", strandModel(r.mesh));
    glDrawArrays(GL_POINTS, static_cast<GLint>(lineVertices_ + r.firstVertex), static_cast<GLsizei>(r.vertexCount));
  }

  glDisable(GL_PROGRAM_POINT_SIZE);
  glDepthMask(GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glFinish();
  lastDrawMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  lastCpuMs_ = processCpuMs() - cpu0;
  return colour_;
}

}  // namespace glow::ui
