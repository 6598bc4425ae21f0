#include "mesh_export.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "scene.h"

namespace radiosity {
namespace {

// Numbers appended little-endian whatever the host's byte order: both formats fix it.
struct LittleEndian {
  std::string bytes;

  void u8(unsigned char v) { bytes.push_back(static_cast<char>(v)); }
  void u32(std::uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8) u8(static_cast<unsigned char>(v >> shift));
  }
  void f32(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    u32(bits);
  }
  void vec3(const Vec3& v) {
    f32(float(v.x));
    f32(float(v.y));
    f32(float(v.z));
  }
  void floats(const std::array<double, 3>& v) {
    for (double x : v) f32(float(x));
  }
  // Up to the next multiple of 4 (GLB chunks are 4-byte aligned).
  void padTo4(char with) {
    while (bytes.size() % 4 != 0) bytes.push_back(with);
  }
};

std::string lowerCase(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string glbJson(const VertexMesh& mesh, std::size_t triangles) {
  const std::size_t vertices = mesh.vertices.size();
  // The accessor bounds are of the floats stored, as the spec asks, not of the doubles.
  std::array<float, 3> lo{FLT_MAX, FLT_MAX, FLT_MAX}, hi{-FLT_MAX, -FLT_MAX, -FLT_MAX};
  for (const MeshVertex& v : mesh.vertices)
    for (int axis = 0; axis < 3; ++axis) {
      lo[axis] = std::min(lo[axis], float(v.position[axis]));
      hi[axis] = std::max(hi[axis], float(v.position[axis]));
    }
  const std::size_t attributeBytes = 12 * vertices;  // three floats per vertex
  constexpr int kFloat = 5126, kUnsignedInt = 5125, kArrayBuffer = 34962, kElementArrayBuffer = 34963;
  using json = nlohmann::ordered_json;
  json gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", "multipath (radiosity: view-independent, already lit)"}};
  gltf["extensionsUsed"] = json::array({"KHR_materials_unlit"});
  gltf["scene"] = 0;
  gltf["scenes"] = json::array({json{{"nodes", json::array({0})}}});
  gltf["nodes"] = json::array({json{{"mesh", 0}}});
  gltf["materials"] = json::array({{{"pbrMetallicRoughness", {{"metallicFactor", 0}, {"roughnessFactor", 1}}},
                                    {"extensions", {{"KHR_materials_unlit", json::object()}}}}});
  gltf["meshes"] = json::array(
      {{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"COLOR_0", 1}, {"_RADIOSITY", 2}}},
                                     {"indices", 3},
                                     {"material", 0},
                                     {"mode", 4}}})}}});
  json views = json::array();
  for (int attribute = 0; attribute < 3; ++attribute)
    views.push_back({{"buffer", 0},
                     {"byteOffset", attribute * attributeBytes},
                     {"byteLength", attributeBytes},
                     {"target", kArrayBuffer}});
  views.push_back({{"buffer", 0},
                   {"byteOffset", 3 * attributeBytes},
                   {"byteLength", 12 * triangles},
                   {"target", kElementArrayBuffer}});
  gltf["bufferViews"] = views;
  gltf["buffers"] = json::array({{{"byteLength", 3 * attributeBytes + 12 * triangles}}});
  json accessors = json::array();
  accessors.push_back({{"bufferView", 0},
                       {"componentType", kFloat},
                       {"count", vertices},
                       {"type", "VEC3"},
                       {"min", lo},
                       {"max", hi}});
  for (int view = 1; view <= 2; ++view)
    accessors.push_back({{"bufferView", view}, {"componentType", kFloat}, {"count", vertices}, {"type", "VEC3"}});
  accessors.push_back(
      {{"bufferView", 3}, {"componentType", kUnsignedInt}, {"count", 3 * triangles}, {"type", "SCALAR"}});
  gltf["accessors"] = accessors;
  return gltf.dump();
}

}  // namespace

MeshFormat meshFormatOf(const std::string& option, const std::string& path) {
  const std::size_t dot = path.find_last_of("./");
  const std::string extension = dot == std::string::npos || path[dot] == '/' ? "" : lowerCase(path.substr(dot));
  if (extension == ".ply") return MeshFormat::Ply;
  if (extension == ".glb") return MeshFormat::Glb;
  throw InputError(option + " " + path + ": unknown mesh format '" + extension + "' (expected .ply or .glb)");
}

std::string plyBytes(const VertexMesh& mesh, const ToneMap& tone) {
  LittleEndian out;
  out.bytes = "ply\nformat binary_little_endian 1.0\n"
              "comment multipath radiosity: colours tone-mapped as the PNG, radiosity_* in W/m^2\n"
              "element vertex " + std::to_string(mesh.vertices.size()) + "\n"
              "property float x\nproperty float y\nproperty float z\n"
              "property uchar red\nproperty uchar green\nproperty uchar blue\n"
              "property float radiosity_r\nproperty float radiosity_g\nproperty float radiosity_b\n"
              "element face " + std::to_string(mesh.faces.size()) + "\n"
              "property list uchar int vertex_indices\nend_header\n";
  for (const MeshVertex& v : mesh.vertices) {
    out.vec3(v.position);
    for (double b : v.radiosity) out.u8(tone.srgb(b));
    out.floats(v.radiosity);
  }
  for (const MeshFace& face : mesh.faces) {
    out.u8(static_cast<unsigned char>(face.count));
    for (int c = 0; c < face.count; ++c) out.u32(static_cast<std::uint32_t>(face.vertex[c]));
  }
  return std::move(out.bytes);
}

std::string glbBytes(const VertexMesh& mesh, const ToneMap& tone) {
  if (mesh.vertices.empty()) throw std::runtime_error("glTF: a mesh without vertices cannot be written");
  std::size_t triangles = 0;
  for (const MeshFace& face : mesh.faces) triangles += std::size_t(face.count - 2);
  LittleEndian bin;
  for (const MeshVertex& v : mesh.vertices) bin.vec3(v.position);
  for (const MeshVertex& v : mesh.vertices)
    for (double b : v.radiosity) bin.f32(float(tone.linear(b)));
  for (const MeshVertex& v : mesh.vertices) bin.floats(v.radiosity);
  for (const MeshFace& face : mesh.faces)
    for (int t = 0; t + 2 < face.count; ++t)
      for (int c : {0, t + 1, t + 2}) bin.u32(static_cast<std::uint32_t>(face.vertex[c]));

  LittleEndian json;
  json.bytes = glbJson(mesh, triangles);
  json.padTo4(' ');  // the spec pads the JSON chunk with spaces, the binary one with zeros
  bin.padTo4('\0');
  const std::size_t total = 12 + 8 + json.bytes.size() + 8 + bin.bytes.size();
  if (total > UINT32_MAX) throw std::runtime_error("glTF: the mesh would take more than the 4 GiB a GLB file can hold");
  LittleEndian glb;
  glb.u32(0x46546C67);  // "glTF"
  glb.u32(2);
  glb.u32(std::uint32_t(total));
  glb.u32(std::uint32_t(json.bytes.size()));
  glb.u32(0x4E4F534A);  // "JSON"
  glb.bytes += json.bytes;
  glb.u32(std::uint32_t(bin.bytes.size()));
  glb.u32(0x004E4942);  // "BIN\0"
  glb.bytes += bin.bytes;
  return std::move(glb.bytes);
}

std::string meshBytes(MeshFormat format, const VertexMesh& mesh, const ToneMap& tone) {
  return format == MeshFormat::Ply ? plyBytes(mesh, tone) : glbBytes(mesh, tone);
}

}  // namespace radiosity
