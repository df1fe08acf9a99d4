/*
 * gltf.cpp: see gltf.h. Reading (tinygltf, every index and byte range checked here before use),
 * the node walk, the primitives' triangles, the materials and textures, lights and cameras.
 */
#include "scene/gltf.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <set>

#include <tiny_gltf.h>

#include "core/error.h"
#include "core/image_codec.h"
#include "scene/pbr.h"
#include "scene/scene.h"
#include "scene/texture_loads.h"

namespace icr {
namespace {
namespace fs = std::filesystem;
namespace tg = tinygltf;

constexpr float kLumensPerWatt = 683.0f;  // KHR_lights_punctual's photometric units to watts, as Blender's io_scene_gltf2

// The extensions whose meaning the reader carries over (the rest are named where used).
const std::set<std::string> kSupportedExtensions = {"KHR_lights_punctual", "KHR_materials_transmission",
                                                    "KHR_materials_ior", "KHR_materials_emissive_strength",
                                                    "KHR_materials_specular", "KHR_texture_transform"};

// ---- transforms ------------------------------------------------------------------------

// A 4x4 affine matrix, column-major as glTF writes it.
struct Mat4 {
  double m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  double at(int row, int col) const { return m[col * 4 + row]; }
  Mat4 operator*(const Mat4& b) const {
    Mat4 r;
    for (int row = 0; row < 4; ++row)
      for (int col = 0; col < 4; ++col) {
        double s = 0;
        for (int k = 0; k < 4; ++k) s += at(row, k) * b.at(k, col);
        r.m[col * 4 + row] = s;
      }
    return r;
  }
  Vec3 point(Vec3 p) const {
    return {float(at(0, 0) * p.x + at(0, 1) * p.y + at(0, 2) * p.z + at(0, 3)),
            float(at(1, 0) * p.x + at(1, 1) * p.y + at(1, 2) * p.z + at(1, 3)),
            float(at(2, 0) * p.x + at(2, 1) * p.y + at(2, 2) * p.z + at(2, 3))};
  }
  Vec3 direction(Vec3 d) const {
    return {float(at(0, 0) * d.x + at(0, 1) * d.y + at(0, 2) * d.z), float(at(1, 0) * d.x + at(1, 1) * d.y + at(1, 2) * d.z),
            float(at(2, 0) * d.x + at(2, 1) * d.y + at(2, 2) * d.z)};
  }
  double determinant3() const {
    return at(0, 0) * (at(1, 1) * at(2, 2) - at(1, 2) * at(2, 1)) - at(0, 1) * (at(1, 0) * at(2, 2) - at(1, 2) * at(2, 0)) +
           at(0, 2) * (at(1, 0) * at(2, 1) - at(1, 1) * at(2, 0));
  }
  // Normals go through the cofactor matrix (the inverse transpose times the determinant).
  Vec3 normal(Vec3 n) const {
    const double c[3][3] = {{at(1, 1) * at(2, 2) - at(1, 2) * at(2, 1), at(1, 2) * at(2, 0) - at(1, 0) * at(2, 2),
                             at(1, 0) * at(2, 1) - at(1, 1) * at(2, 0)},
                            {at(0, 2) * at(2, 1) - at(0, 1) * at(2, 2), at(0, 0) * at(2, 2) - at(0, 2) * at(2, 0),
                             at(0, 1) * at(2, 0) - at(0, 0) * at(2, 1)},
                            {at(0, 1) * at(1, 2) - at(0, 2) * at(1, 1), at(0, 2) * at(1, 0) - at(0, 0) * at(1, 2),
                             at(0, 0) * at(1, 1) - at(0, 1) * at(1, 0)}};
    const double sign = determinant3() < 0 ? -1 : 1;
    const Vec3 r(float(sign * (c[0][0] * n.x + c[1][0] * n.y + c[2][0] * n.z)),
                 float(sign * (c[0][1] * n.x + c[1][1] * n.y + c[2][1] * n.z)),
                 float(sign * (c[0][2] * n.x + c[1][2] * n.y + c[2][2] * n.z)));
    const float len = length(r);
    return len > 0 && std::isfinite(len) ? r / len : Vec3(0);
  }
};

std::string node_name(const tg::Model& model, int index) {
  const std::string& name = model.nodes[size_t(index)].name;
  return "node " + std::to_string(index) + (name.empty() ? "" : " '" + name + "'");
}

// The node's own transform: its matrix, else translation * rotation * scale.
Mat4 local_transform(const tg::Model& model, int index, const std::string& file) {
  const tg::Node& node = model.nodes[size_t(index)];
  Mat4 r;
  auto finite = [](const std::vector<double>& v) { return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }); };
  if (!finite(node.matrix) || !finite(node.translation) || !finite(node.rotation) || !finite(node.scale))
    fail(file + ": " + node_name(model, index) + ": its transform has a non-finite number");
  if (node.matrix.size() == 16) {
    std::copy(node.matrix.begin(), node.matrix.end(), r.m);
    return r;
  }
  double q[4] = {0, 0, 0, 1};
  if (node.rotation.size() == 4) std::copy(node.rotation.begin(), node.rotation.end(), q);
  const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (qn > 0) for (double& c : q) c /= qn;
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double rot[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  double s[3] = {1, 1, 1};
  if (node.scale.size() == 3) std::copy(node.scale.begin(), node.scale.end(), s);
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) r.m[col * 4 + row] = rot[row][col] * s[col];
  if (node.translation.size() == 3)
    for (int row = 0; row < 3; ++row) r.m[12 + row] = node.translation[size_t(row)];
  return r;
}

// Calls visit(node index, world transform) for every node of the default scene (or of the
// first scene; without scenes, every root node), parents before children. A node met twice
// (a cycle or a shared child) is an error.
template <class Visit>
void walk_nodes(const tg::Model& model, const std::string& file, Visit&& visit) {
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (size_t(scene) >= model.scenes.size()) fail(file + ": the default scene " + std::to_string(scene) + " does not exist");
    roots = model.scenes[size_t(scene)].nodes;
  } else {
    std::vector<char> is_child(model.nodes.size(), 0);
    for (const tg::Node& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && size_t(c) < model.nodes.size()) is_child[size_t(c)] = 1;
    for (size_t i = 0; i < model.nodes.size(); ++i)
      if (!is_child[i]) roots.push_back(int(i));
  }
  std::vector<char> seen(model.nodes.size(), 0);
  std::vector<std::pair<int, Mat4>> stack;
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, Mat4()});
  while (!stack.empty()) {
    const auto [index, parent] = stack.back();
    stack.pop_back();
    if (index < 0 || size_t(index) >= model.nodes.size()) fail(file + ": node " + std::to_string(index) + " does not exist");
    if (seen[size_t(index)]) fail(file + ": " + node_name(model, index) + " appears twice in the node hierarchy");
    seen[size_t(index)] = 1;
    const Mat4 world = parent * local_transform(model, index, file);
    visit(index, world);
    const auto& children = model.nodes[size_t(index)].children;
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back({*it, world});
  }
}

// ---- reading -----------------------------------------------------------------------------

// tinygltf's image callback: images stay undecoded. A data URI's bytes are kept (they exist
// nowhere else); a bufferView's are taken from the buffer after its range is checked.
bool keep_image_bytes(tg::Image* image, const int, std::string*, std::string*, int, int, const unsigned char* bytes,
                      int size, void*) {
  if (image->uri.empty() && image->bufferView < 0 && bytes && size > 0) image->image.assign(bytes, bytes + size);
  return true;
}

tg::Model read_model(const fs::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) fail(file + ": glTF file not found");
  char magic[4] = {0, 0, 0, 0};
  std::ifstream(path, std::ios::binary).read(magic, 4);
  const bool binary = std::memcmp(magic, "glTF", 4) == 0;
  tg::TinyGLTF loader;
  loader.SetImageLoader(keep_image_bytes, nullptr);
  tg::Model model;
  std::string err, warn;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, file) : loader.LoadASCIIFromFile(&model, &err, &warn, file);
  if (!ok) {
    std::string why = one_line(err);
    if (why.empty()) why = one_line(warn);
    fail(file + ": malformed glTF: " + (why.empty() ? "cannot be parsed" : why));
  }
  for (const std::string& ext : model.extensionsRequired)
    if (!kSupportedExtensions.count(ext)) fail(file + ": requires the glTF extension " + ext + ", which icrender does not support");
  return model;
}

// One entry: the model gltf_scene_desc read, for the load that follows it (same file, same size
// and time), so a glTF rendered alone is parsed once.
struct ModelCache {
  std::mutex mutex;
  fs::path path;
  uintmax_t size = 0;
  fs::file_time_type time;
  std::unique_ptr<tg::Model> model;
};
ModelCache& model_cache() {
  static ModelCache cache;
  return cache;
}

bool stamp(const fs::path& path, uintmax_t& size, fs::file_time_type& time) {
  std::error_code ec;
  size = fs::file_size(path, ec);
  if (ec) return false;
  time = fs::last_write_time(path, ec);
  return !ec;
}

void keep_model(const fs::path& path, tg::Model&& model) {
  ModelCache& c = model_cache();
  std::lock_guard lock(c.mutex);
  c.model.reset();
  if (!stamp(path, c.size, c.time)) return;
  c.path = path;
  c.model = std::make_unique<tg::Model>(std::move(model));
}

tg::Model take_model(const fs::path& path) {
  ModelCache& c = model_cache();
  {
    std::lock_guard lock(c.mutex);
    uintmax_t size = 0;
    fs::file_time_type time;
    if (c.model && c.path == path && stamp(path, size, time) && size == c.size && time == c.time) {
      tg::Model model = std::move(*c.model);
      c.model.reset();
      return model;
    }
  }
  return read_model(path);
}

// ---- accessors ---------------------------------------------------------------------------

// An accessor's elements, their range checked against the view and the buffer.
struct AccessorData {
  const unsigned char* data = nullptr;
  size_t stride = 0, count = 0;
  int component_type = 0, components = 0;
  bool normalized = false;

  double component(size_t element, int c) const {
    const unsigned char* p = data + element * stride;
    switch (component_type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p + 4 * c, 4);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[c] / 255.0 : p[c];
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const double v = double(int8_t(p[c]));
        return normalized ? std::max(v / 127.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p + 2 * c, 2);
        return normalized ? v / 65535.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p + 2 * c, 2);
        return normalized ? std::max(v / 32767.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p + 4 * c, 4);
        return v;
      }
      default: return 0;
    }
  }
};

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT: case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    default: return 0;
  }
}

// A bufferView's bytes, checked against its buffer; `what` names its use in messages.
std::pair<const unsigned char*, size_t> view_bytes(const tg::Model& model, int index, const std::string& file,
                                                   const std::string& what) {
  if (index < 0 || size_t(index) >= model.bufferViews.size())
    fail(file + ": " + what + ": bufferView " + std::to_string(index) + " does not exist");
  const tg::BufferView& view = model.bufferViews[size_t(index)];
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
    fail(file + ": bufferView " + std::to_string(index) + ": buffer " + std::to_string(view.buffer) + " does not exist");
  const tg::Buffer& buffer = model.buffers[size_t(view.buffer)];
  if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
    fail(file + ": bufferView " + std::to_string(index) + " (" + what + ") reaches byte " +
         std::to_string(view.byteOffset + view.byteLength) + " of buffer " + std::to_string(view.buffer) +
         ", which holds only " + std::to_string(buffer.data.size()) + " bytes");
  return {buffer.data.data() + view.byteOffset, view.byteLength};
}

// Accessor `index` with `components` components per element (0: any) of the allowed types.
AccessorData accessor_data(const tg::Model& model, int index, int components, const std::vector<int>& types,
                           const std::string& file, const std::string& what) {
  if (index < 0 || size_t(index) >= model.accessors.size())
    fail(file + ": " + what + ": accessor " + std::to_string(index) + " does not exist");
  const tg::Accessor& a = model.accessors[size_t(index)];
  const std::string name = "accessor " + std::to_string(index) + " (" + what + ")";
  if (a.sparse.isSparse) fail(file + ": " + name + ": sparse accessors are not supported");
  AccessorData d;
  d.component_type = a.componentType;
  d.components = component_count(a.type);
  d.normalized = a.normalized;
  d.count = a.count;
  if (std::find(types.begin(), types.end(), a.componentType) == types.end() || d.components == 0 ||
      (components && d.components != components))
    fail(file + ": " + name + ": unexpected element type (type " + std::to_string(a.type) + ", componentType " +
         std::to_string(a.componentType) + ")");
  if (a.bufferView < 0) fail(file + ": " + name + ": has no bufferView");
  const auto [bytes, size] = view_bytes(model, a.bufferView, file, what);
  const size_t element = size_t(component_size(a.componentType)) * size_t(d.components);
  const size_t view_stride = model.bufferViews[size_t(a.bufferView)].byteStride;
  d.stride = view_stride ? view_stride : element;
  if (d.stride < element) fail(file + ": " + name + ": byteStride " + std::to_string(d.stride) + " is below the element size");
  if (d.count == 0) return d;
  const bool fits = a.byteOffset <= size && d.count - 1 <= (size - a.byteOffset) / d.stride &&
                    (d.count - 1) * d.stride + element <= size - a.byteOffset;
  if (!fits)
    fail(file + ": " + name + ": " + std::to_string(d.count) + " elements from byte " + std::to_string(a.byteOffset) +
         " reach past bufferView " + std::to_string(a.bufferView) + ", which holds only " + std::to_string(size) + " bytes");
  d.data = bytes + a.byteOffset;
  return d;
}

// ---- materials and textures ----------------------------------------------------------------

// Features the material model does not carry, by feature: the materials (or other objects)
// that use them.
using Unsupported = std::map<std::string, std::vector<std::string>>;

std::string describe(const Unsupported& terms, const std::string& file_name) {
  constexpr size_t kNamed = 3;
  std::string text;
  for (const auto& [term, users] : terms) {
    std::string names;
    for (size_t i = 0; i < std::min(users.size(), kNamed); ++i) names += (i ? ", " : "") + users[i];
    if (users.size() > kNamed) names += " and " + std::to_string(users.size() - kNamed) + " more";
    text += (text.empty() ? file_name + ": " : ", ") + term + (names.empty() ? "" : " (" + names + ")");
  }
  return text;
}

double number(const tg::Value& object, const char* key, double fallback) {
  if (!object.IsObject() || !object.Has(key)) return fallback;
  const tg::Value& v = object.Get(key);
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

// An embedded image (bufferView or data URI) in a temporary file while the texture path reads it.
struct TemporaryImage {
  fs::path path;
  TemporaryImage(const unsigned char* bytes, size_t size, const std::string& mime) {
    static std::atomic<unsigned> counter{0};  // relaxed: only makes names unique
    const bool png = mime == "image/png" || (size >= 4 && std::memcmp(bytes, "\x89PNG", 4) == 0);
    path = fs::temp_directory_path() / ("icrender-gltf-" + std::to_string(getpid()) + "-" +
                                        std::to_string(counter.fetch_add(1, std::memory_order_relaxed)) + (png ? ".png" : ".jpg"));
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes), std::streamsize(size));
    if (!out) fail(path.string() + ": cannot write a temporary file for an embedded image");
  }
  ~TemporaryImage() {
    std::error_code ec;
    fs::remove(path, ec);
  }
};

// "%20" and the like in a URI.
std::string uri_decoded(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

class Materials {
 public:
  Materials(Scene& scene, const tg::Model& model, const MeshDesc& mesh, std::vector<MissingTexture>& missing,
            TextureLoads& loads, Unsupported& unsupported)
      : scene_(scene), model_(model), mesh_(mesh), file_(mesh.path.string()), missing_(missing), loads_(loads),
        unsupported_(unsupported) {}

  // The scene material of glTF material `index` (-1: the default one), added on first use.
  uint32_t of(int index) {
    if (auto it = added_.find(index); it != added_.end()) return it->second;
    Material m;
    if (index < 0) {
      m.name = "default";
      m.kd = mesh_.default_kd.value_or(Vec3(0.5f));
    } else {
      if (size_t(index) >= model_.materials.size()) fail(file_ + ": material " + std::to_string(index) + " does not exist");
      m = convert(model_.materials[size_t(index)], index);
    }
    scene_.materials.push_back(m);
    ++scene_.mesh_material_count;
    return added_[index] = uint32_t(scene_.materials.size() - 1);
  }

 private:
  Material convert(const tg::Material& g, int index) {
    Material m;
    m.name = g.name.empty() ? "material " + std::to_string(index) : g.name;
    const std::string quoted = "'" + m.name + "'";
    const auto& pbr = g.pbrMetallicRoughness;
    auto factor = [&](const std::vector<double>& v, size_t i, double fallback) {
      const double x = i < v.size() ? v[i] : fallback;
      if (!std::isfinite(x)) fail(file_ + ": material " + quoted + ": a factor is not a finite number");
      return float(x);
    };
    MetallicRoughness p;
    p.base = {factor(pbr.baseColorFactor, 0, 1), factor(pbr.baseColorFactor, 1, 1), factor(pbr.baseColorFactor, 2, 1)};
    const float base_alpha = factor(pbr.baseColorFactor, 3, 1);
    p.metallic = float(std::isfinite(pbr.metallicFactor) ? pbr.metallicFactor : 1);
    p.roughness = float(std::isfinite(pbr.roughnessFactor) ? pbr.roughnessFactor : 1);
    if (pbr.baseColorTexture.index >= 0)
      m.kd_texture = texture(pbr.baseColorTexture, m.name, Texture::Values::color, m.kd_map);
    TextureMap mr_map;
    const int mr = pbr.metallicRoughnessTexture.index >= 0
                       ? texture(pbr.metallicRoughnessTexture, m.name, Texture::Values::data, mr_map)
                       : -1;
    if (g.normalTexture.index >= 0) note("normalTexture", quoted);
    if (g.occlusionTexture.index >= 0) note("occlusionTexture", quoted);
    float strength = 1;
    for (const auto& [name, value] : g.extensions) {
      if (name == "KHR_materials_transmission") {
        p.transmission = float(number(value, "transmissionFactor", 0));
        if (value.IsObject() && value.Has("transmissionTexture")) note("transmissionTexture", quoted);
      } else if (name == "KHR_materials_ior") {
        p.ior = float(number(value, "ior", 1.5));
      } else if (name == "KHR_materials_specular") {
        const float f = float(number(value, "specularFactor", 1));
        p.specular = Vec3(f);
        if (value.IsObject() && value.Has("specularColorFactor") && value.Get("specularColorFactor").ArrayLen() == 3) {
          const tg::Value& c = value.Get("specularColorFactor");
          for (int i = 0; i < 3; ++i) p.specular[i] = f * float(c.Get(i).IsNumber() ? c.Get(i).GetNumberAsDouble() : 1);
        }
        if (!is_finite(p.specular)) fail(file_ + ": material " + quoted + ": KHR_materials_specular is not finite");
        if (value.IsObject() && (value.Has("specularTexture") || value.Has("specularColorTexture")))
          note("specularTexture", quoted);
      } else if (name == "KHR_materials_emissive_strength") {
        strength = float(number(value, "emissiveStrength", 1));
      } else {
        note(name, quoted);
      }
    }
    if (!std::isfinite(p.transmission) || !std::isfinite(p.ior) || !(p.ior >= 1) || !std::isfinite(strength) || strength < 0)
      fail(file_ + ": material " + quoted + ": transmission, ior or emissiveStrength out of range");
    if (p.transmission > 0 && p.roughness > 0.05f) note("rough transmission (rendered smooth)", quoted);
    apply_metallic_roughness(m, p);
    if (mr >= 0) carry_metallic_roughness(m, p, mr, mr_map, quoted);
    set_alpha(m, g, pbr, base_alpha, quoted);
    m.ke = Vec3(factor(g.emissiveFactor, 0, 0), factor(g.emissiveFactor, 1, 0), factor(g.emissiveFactor, 2, 0)) * strength;
    if (m.ke.x < 0 || m.ke.y < 0 || m.ke.z < 0 || !is_finite(m.ke)) fail(file_ + ": material " + quoted + ": negative emission");
    if (g.emissiveTexture.index >= 0 && m.emissive()) {
      TextureMap unused;  // the mean colour reads the whole image
      const int t = texture(g.emissiveTexture, m.name, Texture::Values::color, unused, Decode::now);
      if (t >= 0) m.ke = m.ke * mean_color(scene_.textures[size_t(t)]);
      note("emissiveTexture (its mean colour scales the emission)", quoted);
    }
    return m;
  }

  // The metallicRoughnessTexture, per texel (pbr.h): the factors and the base colour stay for
  // the texels; the kind stays the factors' (a mirror below roughness 0.05, else a lobe
  // material, whose lobe a texel may fold into its diffuse part).
  void carry_metallic_roughness(Material& m, const MetallicRoughness& p, int texture, const TextureMap& map,
                                const std::string& quoted) {
    if (texture < 0) return;  // its file is missing: reported with the others
    if (m.kind == SurfaceKind::dielectric) {
      note("metallicRoughnessTexture on a transmissive material (its factors used)", quoted);
      return;
    }
    m.mr_texture = texture;
    m.mr_map = map;
    m.metallic_factor = std::clamp(p.metallic, 0.0f, 1.0f);
    m.roughness_factor = std::clamp(p.roughness, 0.0f, 1.0f);
    m.base_factor = vmax(p.base, Vec3(0));
    const float f0 = (p.ior - 1) / (p.ior + 1);
    m.dielectric_f0 = vmax(p.specular, Vec3(0)) * (f0 * f0);
    if (m.kd_texture >= 0) m.kd_texture_scale = m.base_factor;
    if (m.kind == SurfaceKind::diffuse) {
      // A lobe material even where the factors alone fold the lobe: the texels may be smoother.
      // ks and the exponent are the smoothest texel's bound, read only to know there is a lobe.
      m.ks = vmin(vmax(m.dielectric_f0, m.base_factor * m.metallic_factor), Vec3(0.999f));
      m.phong_exponent = std::max(1.0f, roughness_to_exponent(m.roughness_factor));
    }
  }

  // How texture reference `info` reads its texture: texCoord, KHR_texture_transform (whose
  // texCoord overrides the reference's) and the sampler's wrap modes.
  TextureMap texture_map(const tg::TextureInfo& info, const std::string& quoted) {
    TextureMap map;
    int set = info.texCoord;
    if (const auto ext = info.extensions.find("KHR_texture_transform"); ext != info.extensions.end()) {
      const tg::Value& t = ext->second;
      auto pair = [&](const char* key, double fallback, double out[2]) {
        out[0] = out[1] = fallback;
        if (!t.IsObject() || !t.Has(key)) return;
        const tg::Value& v = t.Get(key);
        if (!v.IsArray() || v.ArrayLen() != 2 || !v.Get(0).IsNumber() || !v.Get(1).IsNumber())
          fail(file_ + ": material " + quoted + ": KHR_texture_transform's " + key + " must be two numbers");
        out[0] = v.Get(0).GetNumberAsDouble();
        out[1] = v.Get(1).GetNumberAsDouble();
      };
      double offset[2], scale[2];
      pair("offset", 0, offset);
      pair("scale", 1, scale);
      const double rotation = number(t, "rotation", 0);
      if (t.IsObject() && t.Has("texCoord")) {
        const double override_set = number(t, "texCoord", -1);
        if (!(override_set >= 0 && override_set <= 255 && override_set == std::floor(override_set)))
          fail(file_ + ": material " + quoted + ": KHR_texture_transform's texCoord must be a small non-negative integer");
        set = int(override_set);
      }
      const double c = std::cos(rotation), s = std::sin(rotation);
      // uv' = T R S uv (the extension's order), R = [cos sin; -sin cos].
      const double m[6] = {c * scale[0], s * scale[1], -s * scale[0], c * scale[1], offset[0], offset[1]};
      for (double x : m)
        if (!std::isfinite(x) || std::fabs(x) > 1e6)
          fail(file_ + ": material " + quoted + ": KHR_texture_transform is not finite (or beyond 1e6)");
      map.transformed = true;
      map.m00 = float(m[0]), map.m01 = float(m[1]), map.m10 = float(m[2]), map.m11 = float(m[3]);
      map.offset_u = float(m[4]), map.offset_v = float(m[5]);
    }
    if (set < 0) fail(file_ + ": material " + quoted + ": texCoord " + std::to_string(set) + " is negative");
    if (set > 1) note("texCoord " + std::to_string(set) + " (TEXCOORD_0 used; sets 0 and 1 are read)", quoted);
    map.set = uint8_t(set == 1 ? 1 : 0);
    const int sampler = model_.textures[size_t(info.index)].sampler;
    if (sampler >= 0) {
      if (size_t(sampler) >= model_.samplers.size())
        fail(file_ + ": texture " + std::to_string(info.index) + ": sampler " + std::to_string(sampler) + " does not exist");
      const tg::Sampler& smp = model_.samplers[size_t(sampler)];
      map.wrap_u = wrap_mode(smp.wrapS, sampler, "wrapS");
      map.wrap_v = wrap_mode(smp.wrapT, sampler, "wrapT");
    }
    return map;
  }

  Wrap wrap_mode(int code, int sampler, const char* which) {
    switch (code) {
      case TINYGLTF_TEXTURE_WRAP_REPEAT: return Wrap::repeat;
      case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return Wrap::clamp;
      case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return Wrap::mirror;
      default:
        fail(file_ + ": sampler " + std::to_string(sampler) + ": unknown " + which + " " + std::to_string(code) +
             " (10497 REPEAT, 33071 CLAMP_TO_EDGE or 33648 MIRRORED_REPEAT)");
    }
  }

  void set_alpha(Material& m, const tg::Material& g, const tg::PbrMetallicRoughness& pbr, float base_alpha,
                 const std::string& quoted) {
    if (g.alphaMode == "OPAQUE" || g.alphaMode.empty() || m.kind == SurfaceKind::dielectric) return;
    const bool mask = g.alphaMode == "MASK";
    if (!mask && g.alphaMode != "BLEND") fail(file_ + ": material " + quoted + ": unknown alphaMode " + g.alphaMode);
    m.alpha = std::clamp(base_alpha, 0.0f, 1.0f);
    if (pbr.baseColorTexture.index >= 0 && has_alpha_channel(pbr.baseColorTexture.index))
      m.alpha_texture = texture(pbr.baseColorTexture, m.name, Texture::Values::coverage, m.alpha_map);
    if (mask) {
      const float cutoff = std::isfinite(g.alphaCutoff) ? std::max(0.0f, float(g.alphaCutoff)) : 0.5f;
      if (m.alpha_texture >= 0) m.alpha_cutoff = cutoff;
      else m.alpha = m.alpha >= cutoff ? 1.0f : 0.0f;
    }
  }

  void note(const std::string& feature, const std::string& user) {
    auto& users = unsupported_[feature];
    if (std::find(users.begin(), users.end(), user) == users.end()) users.push_back(user);
  }

  static Vec3 mean_color(const Texture& t) {
    constexpr int kGrid = 32;
    Vec3 sum(0);
    for (int y = 0; y < kGrid; ++y)
      for (int x = 0; x < kGrid; ++x) sum += t.bilinear((x + 0.5f) / kGrid, (y + 0.5f) / kGrid, Texture::Detail::coarse);
    return sum / float(kGrid * kGrid);
  }

  // The image of texture `index`, checked.
  const tg::Image& image_of(int index) {
    if (index < 0 || size_t(index) >= model_.textures.size()) fail(file_ + ": texture " + std::to_string(index) + " does not exist");
    const int source = model_.textures[size_t(index)].source;
    if (source < 0 || size_t(source) >= model_.images.size())
      fail(file_ + ": texture " + std::to_string(index) + ": image " + std::to_string(source) + " does not exist");
    return model_.images[size_t(source)];
  }

  bool has_alpha_channel(int index) {
    const tg::Image& image = image_of(index);
    if (image.uri.empty()) {
      const Bytes bytes = embedded(image, index);
      if (!bytes.first) return false;
      TemporaryImage file(bytes.first, bytes.second, image.mimeType);
      return channels(file.path) % 2 == 0;
    }
    const fs::path path = mesh_.path.parent_path() / uri_decoded(image.uri);
    std::error_code ec;
    return fs::is_regular_file(path, ec) && channels(path) % 2 == 0;
  }

  static int channels(const fs::path& path) {
    std::string error;
    const auto reader = open_image_file(path.string(), error);
    return reader ? reader->channels() : 1;
  }

  using Bytes = std::pair<const unsigned char*, size_t>;
  Bytes embedded(const tg::Image& image, int texture_index) {
    if (image.bufferView >= 0) return view_bytes(model_, image.bufferView, file_, "image of texture " + std::to_string(texture_index));
    if (!image.image.empty()) return {image.image.data(), image.image.size()};
    return {nullptr, 0};
  }

  // Now: decoded before this returns (its texels are needed at load); else in `loads_`, like
  // the OBJs' textures. An embedded image is decoded now: its temporary file goes with it.
  enum class Decode { now, in_parallel };
  // `map` is set to how the reference reads the texture (texture_map).
  int texture(const tg::TextureInfo& info, const std::string& material, Texture::Values values, TextureMap& map,
              Decode decode = Decode::in_parallel) {
    const std::string quoted = "'" + material + "'";
    image_of(info.index);  // checks the index
    map = texture_map(info, quoted);
    const std::pair<int, int> key{info.index, int(values)};
    if (auto it = loaded_.find(key); it != loaded_.end() && (decode == Decode::in_parallel || decoded_.count(key)))
      return it->second;
    const tg::Image& image = image_of(info.index);
    const std::string referrer = file_ + ": material " + quoted;
    int result = -1;
    if (!image.uri.empty()) {
      const fs::path path = mesh_.path.parent_path() / uri_decoded(image.uri);
      std::error_code ec;
      if (!fs::is_regular_file(path, ec)) {
        missing_.push_back({mesh_.path, uri_decoded(image.uri), material});
        return loaded_[key] = -1;
      }
      if (decode == Decode::in_parallel) {
        result = loads_.add(scene_, path, referrer, values);
      } else {
        scene_.textures.push_back(Texture::load(path, referrer, values));
        result = int(scene_.textures.size() - 1);
        decoded_.insert(key);
      }
    } else {
      const Bytes bytes = embedded(image, info.index);
      if (!bytes.first) fail(file_ + ": texture " + std::to_string(info.index) + ": its image has no data");
      TemporaryImage temporary(bytes.first, bytes.second, image.mimeType);
      try {
        scene_.textures.push_back(Texture::load(temporary.path, referrer, values));
      } catch (const InputError&) {
        fail(referrer + ": the embedded image of texture " + std::to_string(info.index) + " cannot be decoded");
      }
      result = int(scene_.textures.size() - 1);
      decoded_.insert(key);
    }
    return loaded_[key] = result;
  }

  Scene& scene_;
  const tg::Model& model_;
  const MeshDesc& mesh_;
  std::string file_;
  std::vector<MissingTexture>& missing_;
  TextureLoads& loads_;
  Unsupported& unsupported_;
  std::map<int, uint32_t> added_;
  std::map<std::pair<int, int>, int> loaded_;
  std::set<std::pair<int, int>> decoded_;  // of loaded_, those whose texels are there already
};

// ---- geometry ----------------------------------------------------------------------------

bool degenerate(Vec3 a, Vec3 b, Vec3 c) {
  const Vec3 n = cross(b - a, c - a);
  return !(length(n) > 1e-12f * std::max(1.0f, dot(b - a, b - a) + dot(c - a, c - a))) || !is_finite(normalize(n));
}

// The primitive's vertex indices as triangles (list, strip or fan), each index checked.
std::vector<uint32_t> triangle_indices(const tg::Model& model, const tg::Primitive& prim, size_t vertices,
                                       const std::string& file, const std::string& what) {
  std::vector<uint32_t> list;
  if (prim.indices >= 0) {
    const AccessorData d = accessor_data(model, prim.indices, 1,
                                         {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                          TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                                         file, what + " indices");
    list.resize(d.count);
    for (size_t i = 0; i < d.count; ++i) {
      const double v = d.component(i, 0);
      if (v >= double(vertices))
        fail(file + ": " + what + ": index " + std::to_string(uint64_t(v)) + " at element " + std::to_string(i) +
             " is past its " + std::to_string(vertices) + " vertices");
      list[i] = uint32_t(v);
    }
  } else {
    list.resize(vertices);
    for (size_t i = 0; i < vertices; ++i) list[i] = uint32_t(i);
  }
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    list.resize(list.size() / 3 * 3);
    return list;
  }
  std::vector<uint32_t> out;
  for (size_t i = 2; i < list.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      const bool odd = i % 2 == 1;
      out.insert(out.end(), {list[i - 2], odd ? list[i] : list[i - 1], odd ? list[i - 1] : list[i]});
    } else {
      out.insert(out.end(), {list[0], list[i - 1], list[i]});
    }
  }
  return out;
}

void append_primitive(Scene& scene, const tg::Model& model, const tg::Primitive& prim, const Mat4& world, uint32_t material,
                      const std::string& file, const std::string& what) {
  const auto pos = prim.attributes.find("POSITION");
  if (pos == prim.attributes.end()) fail(file + ": " + what + ": has no POSITION attribute");
  const AccessorData p = accessor_data(model, pos->second, 3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, file, what + " POSITION");
  const uint32_t base = uint32_t(scene.positions.size());
  for (size_t i = 0; i < p.count; ++i) {
    const Vec3 local(float(p.component(i, 0)), float(p.component(i, 1)), float(p.component(i, 2)));
    if (!is_finite(local))
      fail(file + ": " + what + ": POSITION (accessor " + std::to_string(pos->second) + ") element " + std::to_string(i) +
           " is not finite");
    const Vec3 v = world.point(local);
    if (!is_finite(v) || max_abs_component(v) > 1e30f)
      fail(file + ": " + what + ": POSITION element " + std::to_string(i) + " is out of range after its node's transform");
    scene.positions.push_back(v);
  }
  AccessorData normals, uvs, uvs1;
  if (auto n = prim.attributes.find("NORMAL"); n != prim.attributes.end()) {
    normals = accessor_data(model, n->second, 3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, file, what + " NORMAL");
    if (normals.count != p.count) fail(file + ": " + what + ": NORMAL and POSITION differ in count");
  }
  auto texcoords = [&](const std::string& name, AccessorData& out) {
    const auto t = prim.attributes.find(name);
    if (t == prim.attributes.end()) return;
    out = accessor_data(model, t->second, 2,
                        {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                        file, what + " " + name);
    if (out.count != p.count) fail(file + ": " + what + ": " + name + " and POSITION differ in count");
  };
  texcoords("TEXCOORD_0", uvs);
  // TEXCOORD_1 is kept only where the material reads it, and then it must be there.
  const Material& mat = scene.materials[material];
  const bool reads_set1 = mat.reads_texcoord_set1();
  if (reads_set1) {
    texcoords("TEXCOORD_1", uvs1);
    if (uvs1.count == 0)
      fail(file + ": " + what + ": its material '" + mat.name + "' reads texCoord 1, but the primitive has no TEXCOORD_1");
    scene.corner_uv1.resize(6 * scene.triangle_count(), 0.0f);  // the triangles before it read no set 1
  }
  const bool flip = world.determinant3() < 0;  // a mirroring transform turns the winding around
  const std::vector<uint32_t> tris = triangle_indices(model, prim, p.count, file, what);
  for (size_t t = 0; t + 2 < tris.size(); t += 3) {
    uint32_t k[3] = {tris[t], tris[t + 1], tris[t + 2]};
    if (flip) std::swap(k[1], k[2]);
    const Vec3 a = scene.positions[base + k[0]], b = scene.positions[base + k[1]], c = scene.positions[base + k[2]];
    if (degenerate(a, b, c)) {
      ++scene.report.degenerate_skipped;
      continue;
    }
    bool has_uv = uvs.count > 0, has_uv1 = uvs1.count > 0;
    for (int i = 0; i < 3; ++i) {
      scene.indices.push_back(base + k[i]);
      Vec3 n(0);
      if (normals.count) {
        const Vec3 local(float(normals.component(k[i], 0)), float(normals.component(k[i], 1)), float(normals.component(k[i], 2)));
        if (is_finite(local) && length(local) > 0) n = world.normal(local);
      }
      scene.corner_normals.push_back(length(n) > 0.5f && is_finite(n) ? n : Vec3(0));
      auto push_uv = [&](const AccessorData& set, std::vector<float>& out, bool& usable) {
        float u = 0, v = 0;
        if (set.count) {
          u = float(set.component(k[i], 0));
          v = 1 - float(set.component(k[i], 1));  // glTF's v runs down the image, the renderer's up
          if (!std::isfinite(u) || !std::isfinite(v)) usable = false;
        }
        out.push_back(u);
        out.push_back(v);
      };
      push_uv(uvs, scene.corner_uv, has_uv);
      if (reads_set1) push_uv(uvs1, scene.corner_uv1, has_uv1);
    }
    scene.tri_has_uv.push_back(uint8_t((has_uv ? 1 : 0) | (has_uv1 ? 2 : 0)));
    scene.tri_material.push_back(material);
    scene.bounds.extend(a);
    scene.bounds.extend(b);
    scene.bounds.extend(c);
  }
}

// ---- lights --------------------------------------------------------------------------------

void append_light(Scene& scene, const tg::Model& model, int node, const Mat4& world, const std::string& file) {
  const auto ext = model.nodes[size_t(node)].extensions.find("KHR_lights_punctual");
  if (ext == model.nodes[size_t(node)].extensions.end() || !ext->second.IsObject() || !ext->second.Has("light")) return;
  const tg::Value& index_value = ext->second.Get("light");
  const int index = index_value.IsNumber() ? int(index_value.GetNumberAsDouble()) : -1;
  if (index < 0 || size_t(index) >= model.lights.size())
    fail(file + ": " + node_name(model, node) + ": light " + std::to_string(index) + " does not exist");
  const tg::Light& l = model.lights[size_t(index)];
  const std::string name = l.name.empty() ? "light " + std::to_string(index) : l.name;
  Vec3 color(1);
  if (l.color.size() == 3) color = {float(l.color[0]), float(l.color[1]), float(l.color[2])};
  const Vec3 power = color * float(l.intensity / kLumensPerWatt);  // W/m^2 (directional) or W/sr
  if (!is_finite(power) || power.x < 0 || power.y < 0 || power.z < 0)
    fail(file + ": light '" + name + "': colour and intensity must be finite and non-negative");
  const Vec3 axis = world.direction(Vec3(0, 0, -1));
  if (l.type == "directional") {
    if (scene.sun.enabled) {
      scene.report.warnings.push_back(fs::path(file).filename().string() + ": light '" + name + "': a second directional light, not used (one sun)");
      return;
    }
    if (!(length(axis) > 0)) fail(file + ": light '" + name + "': its node's transform has no direction");
    SunDesc sun;
    sun.enabled = true;
    sun.direction = -normalize(axis);
    const float solid_angle = 2 * kPi * (1 - std::cos(sun.angular_radius_deg * kPi / 180.0f));
    sun.radiance = power / solid_angle;  // the disc gives the light's irradiance at normal incidence
    scene.sun = sun;
    return;
  }
  if (l.type != "point" && l.type != "spot") fail(file + ": light '" + name + "': unknown type '" + l.type + "'");
  PointLight p;
  p.name = name;
  p.position = world.point(Vec3(0));
  p.intensity = power;
  if (!is_finite(p.position)) fail(file + ": light '" + name + "': its position is not finite");
  if (l.type == "spot") {
    if (!(length(axis) > 0)) fail(file + ": light '" + name + "': its node's transform has no direction");
    p.axis = normalize(axis);
    const double outer = std::clamp(l.spot.outerConeAngle, 0.0, kPi / 2.0);
    const double inner = std::clamp(l.spot.innerConeAngle, 0.0, outer);
    p.cos_outer = float(std::cos(outer));
    p.cos_inner = float(std::cos(inner));
  }
  scene.point_lights.push_back(p);
}

// Features of the file outside the materials that the renderer ignores.
void note_file_features(const tg::Model& model, Unsupported& unsupported) {
  if (!model.animations.empty()) unsupported["animations"];
  if (!model.skins.empty()) unsupported["skins"];
  for (const tg::Mesh& mesh : model.meshes)
    for (const tg::Primitive& prim : mesh.primitives) {
      if (!prim.targets.empty()) unsupported["morph targets"].push_back("mesh '" + mesh.name + "'");
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
        unsupported["points and lines (skipped)"].push_back("mesh '" + mesh.name + "'");
    }
  for (const std::string& ext : model.extensionsUsed)
    if (!kSupportedExtensions.count(ext) && ext.rfind("KHR_materials_", 0) != 0)
      unsupported[ext];
  for (auto& [term, users] : unsupported) {
    std::sort(users.begin(), users.end());
    users.erase(std::unique(users.begin(), users.end()), users.end());
  }
}

}  // namespace

bool is_gltf_file(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".gltf" || ext == ".glb";
}

void append_gltf(Scene& scene, const MeshDesc& mesh, std::vector<MissingTexture>& missing, TextureLoads& textures) {
  const std::string file = mesh.path.string();
  const tg::Model model = take_model(mesh.path);
  Unsupported unsupported;
  Materials materials(scene, model, mesh, missing, textures, unsupported);
  const size_t triangles_before = scene.triangle_count();
  walk_nodes(model, file, [&](int index, const Mat4& node_world) {
    const Mat4 world = [&] {  // the scene file's transform of the mesh comes last
      Mat4 outer;
      const Vec3 o = mesh.transform.apply_point(Vec3(0));
      const Vec3 x = mesh.transform.apply_point(Vec3(1, 0, 0)) - o, y = mesh.transform.apply_point(Vec3(0, 1, 0)) - o,
                 z = mesh.transform.apply_point(Vec3(0, 0, 1)) - o;
      const Vec3 cols[4] = {x, y, z, o};
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) outer.m[c * 4 + r] = cols[c][r];
      return outer * node_world;
    }();
    const tg::Node& node = model.nodes[size_t(index)];
    append_light(scene, model, index, world, file);
    if (node.mesh < 0) return;
    if (size_t(node.mesh) >= model.meshes.size())
      fail(file + ": " + node_name(model, index) + ": mesh " + std::to_string(node.mesh) + " does not exist");
    const tg::Mesh& m = model.meshes[size_t(node.mesh)];
    for (size_t i = 0; i < m.primitives.size(); ++i) {
      const tg::Primitive& prim = m.primitives[i];
      const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
      if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
        continue;
      const std::string what = "mesh " + std::to_string(node.mesh) + (m.name.empty() ? "" : " '" + m.name + "'") +
                               " primitive " + std::to_string(i);
      append_primitive(scene, model, prim, world, materials.of(prim.material), file, what);
    }
  });
  if (scene.triangle_count() == triangles_before && scene.point_lights.empty() && !scene.sun.enabled)
    fail(file + ": empty glTF: its default scene has no triangles");
  note_file_features(model, unsupported);
  if (!unsupported.empty()) scene.report.unsupported.push_back(describe(unsupported, mesh.path.filename().string()));
}

SceneDesc gltf_scene_desc(const fs::path& path, const std::string& camera_name) {
  const std::string file = path.string();
  tg::Model model = read_model(path);
  struct Found {
    int camera;
    std::string name;
    Mat4 world;
  };
  std::vector<Found> cameras;
  walk_nodes(model, file, [&](int index, const Mat4& world) {
    const tg::Node& node = model.nodes[size_t(index)];
    if (node.camera < 0) return;
    if (size_t(node.camera) >= model.cameras.size())
      fail(file + ": " + node_name(model, index) + ": camera " + std::to_string(node.camera) + " does not exist");
    const std::string& own = model.cameras[size_t(node.camera)].name;
    const std::string name = !own.empty() ? own : !node.name.empty() ? node.name : "camera " + std::to_string(node.camera);
    cameras.push_back({node.camera, name, world});
  });
  if (cameras.empty())
    fail(file + ": the default scene has no camera (add one, or name the file in a scene file's meshes with a camera of its own)");
  const Found* chosen = &cameras.front();
  if (!camera_name.empty()) {
    chosen = nullptr;
    std::string names;
    for (const Found& c : cameras) {
      if (c.name == camera_name && !chosen) chosen = &c;
      names += (names.empty() ? "'" : ", '") + c.name + "'";
    }
    if (!chosen) fail("--camera " + camera_name + ": " + file + " has no camera of that name (its cameras: " + names + ")");
  }
  const tg::Camera& cam = model.cameras[size_t(chosen->camera)];
  const std::string where = file + ": camera '" + chosen->name + "'";
  if (cam.type != "perspective") fail(where + ": a " + cam.type + " camera; only perspective cameras are supported");
  SceneDesc desc;
  desc.file = path;
  MeshDesc mesh;
  mesh.path = path;
  desc.meshes.push_back(mesh);
  const double yfov = cam.perspective.yfov;
  if (!(yfov > 0 && yfov < kPi)) fail(where + ": yfov must be in (0, pi) radians");
  desc.camera.vfov_deg = float(yfov * 180.0 / kPi);
  const double aspect = cam.perspective.aspectRatio;
  if (std::isfinite(aspect) && aspect > 0) {
    desc.aspect = float(aspect);
    desc.camera.height = std::clamp(int(std::lround(desc.camera.width / aspect)), 1, 16384);
  }
  desc.camera.eye = chosen->world.point(Vec3(0));
  const Vec3 forward = chosen->world.direction(Vec3(0, 0, -1));
  desc.camera.up = chosen->world.direction(Vec3(0, 1, 0));
  if (!(length(forward) > 0) || !is_finite(forward)) fail(where + ": its node's transform has no view direction");
  desc.camera.look_at = desc.camera.eye + normalize(forward) * std::max(1.0f, length(desc.camera.eye) * 1e-3f);
  validate_camera(desc.camera, where);
  keep_model(path, std::move(model));
  return desc;
}

}  // namespace icr
