// The mesh exports (mesh_export.h) read back with small readers written from the formats' specs,
// not from the writer: PLY's header and binary little-endian body, glTF 2.0's GLB container,
// its JSON (accessors, buffer views, min/max) and its binary chunk.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <sstream>

#include "mesh.h"
#include "mesh_export.h"
#include "test_scenes.h"

namespace radiosity {
namespace {

// Little-endian reads at an offset, checked against the end.
std::uint32_t u32At(const std::string& bytes, std::size_t at) {
  EXPECT_LE(at + 4, bytes.size());
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(bytes.at(at + i));
  return v;
}
float f32At(const std::string& bytes, std::size_t at) {
  const std::uint32_t bits = u32At(bytes, at);
  float v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

// What the readers give back: enough to compare with the mesh written.
struct ReadMesh {
  std::vector<std::array<float, 3>> positions, radiosity, colours;  // colours: 0-255 (PLY) or linear (glTF)
  std::vector<std::vector<std::uint32_t>> faces;
};

ReadMesh readPly(const std::string& bytes) {
  ReadMesh mesh;
  const std::size_t end = bytes.find("end_header\n");
  EXPECT_NE(end, std::string::npos);
  std::istringstream header(bytes.substr(0, end));
  std::string line;
  std::getline(header, line);
  EXPECT_EQ(line, "ply");
  std::getline(header, line);
  EXPECT_EQ(line, "format binary_little_endian 1.0");
  std::size_t vertices = 0, faces = 0;
  std::vector<std::string> vertexProperties;
  std::string element;
  while (std::getline(header, line)) {
    std::istringstream words(line);
    std::string word, type, name;
    words >> word;
    if (word == "element") {
      words >> element;
      words >> (element == "vertex" ? vertices : faces);
    }
    if (word == "property" && element == "vertex") {
      words >> type >> name;
      vertexProperties.push_back(type + " " + name);
    }
    if (word == "property" && element == "face") {
      std::getline(words, name);
      EXPECT_EQ(name, " list uchar int vertex_indices");
    }
  }
  EXPECT_EQ(vertexProperties,
            (std::vector<std::string>{"float x", "float y", "float z", "uchar red", "uchar green", "uchar blue",
                                      "float radiosity_r", "float radiosity_g", "float radiosity_b"}));
  std::size_t at = end + std::strlen("end_header\n");
  for (std::size_t v = 0; v < vertices; ++v) {
    mesh.positions.push_back({f32At(bytes, at), f32At(bytes, at + 4), f32At(bytes, at + 8)});
    mesh.colours.push_back({float(static_cast<unsigned char>(bytes.at(at + 12))),
                            float(static_cast<unsigned char>(bytes.at(at + 13))),
                            float(static_cast<unsigned char>(bytes.at(at + 14)))});
    mesh.radiosity.push_back({f32At(bytes, at + 15), f32At(bytes, at + 19), f32At(bytes, at + 23)});
    at += 27;
  }
  for (std::size_t f = 0; f < faces; ++f) {
    const int n = static_cast<unsigned char>(bytes.at(at++));
    std::vector<std::uint32_t> face;
    for (int c = 0; c < n; ++c, at += 4) face.push_back(u32At(bytes, at));
    mesh.faces.push_back(face);
  }
  EXPECT_EQ(at, bytes.size()) << "bytes after the last face";
  return mesh;
}

// The floats of a VEC3 float accessor, or the indices of a SCALAR uint32 one.
std::vector<std::array<float, 3>> vec3Accessor(const nlohmann::json& gltf, const std::string& bin, int index) {
  const auto& accessor = gltf["accessors"][index];
  const auto& view = gltf["bufferViews"][accessor["bufferView"].get<int>()];
  EXPECT_EQ(accessor["componentType"], 5126);
  EXPECT_EQ(accessor["type"], "VEC3");
  const std::size_t count = accessor["count"];
  const std::size_t begin = view["byteOffset"].get<std::size_t>() + accessor.value("byteOffset", 0);
  EXPECT_LE(12 * count, view["byteLength"].get<std::size_t>());
  std::vector<std::array<float, 3>> out;
  for (std::size_t i = 0; i < count; ++i)
    out.push_back({f32At(bin, begin + 12 * i), f32At(bin, begin + 12 * i + 4), f32At(bin, begin + 12 * i + 8)});
  return out;
}

ReadMesh readGlb(const std::string& bytes, nlohmann::json& gltf) {
  EXPECT_EQ(bytes.substr(0, 4), "glTF");
  EXPECT_EQ(u32At(bytes, 4), 2u);
  EXPECT_EQ(u32At(bytes, 8), bytes.size());
  const std::uint32_t jsonLength = u32At(bytes, 12);
  EXPECT_EQ(bytes.substr(16, 4), "JSON");
  EXPECT_EQ(jsonLength % 4, 0u);
  gltf = nlohmann::json::parse(bytes.substr(20, jsonLength));
  const std::size_t binHeader = 20 + jsonLength;
  const std::uint32_t binLength = u32At(bytes, binHeader);
  EXPECT_EQ(bytes.substr(binHeader + 4, 4), std::string("BIN\0", 4));
  EXPECT_EQ(binLength % 4, 0u);
  EXPECT_EQ(binHeader + 8 + binLength, bytes.size());
  const std::string bin = bytes.substr(binHeader + 8, binLength);
  EXPECT_LE(gltf["buffers"][0]["byteLength"].get<std::size_t>(), binLength);

  const auto& primitive = gltf["meshes"][0]["primitives"][0];
  EXPECT_EQ(primitive.value("mode", 4), 4);  // triangles
  ReadMesh mesh;
  mesh.positions = vec3Accessor(gltf, bin, primitive["attributes"]["POSITION"]);
  mesh.colours = vec3Accessor(gltf, bin, primitive["attributes"]["COLOR_0"]);
  mesh.radiosity = vec3Accessor(gltf, bin, primitive["attributes"]["_RADIOSITY"]);
  const auto& indices = gltf["accessors"][primitive["indices"].get<int>()];
  EXPECT_EQ(indices["componentType"], 5125);
  EXPECT_EQ(indices["type"], "SCALAR");
  const std::size_t count = indices["count"];
  EXPECT_EQ(count % 3, 0u);
  const std::size_t begin = gltf["bufferViews"][indices["bufferView"].get<int>()]["byteOffset"];
  for (std::size_t t = 0; t < count / 3; ++t)
    mesh.faces.push_back({u32At(bin, begin + 12 * t), u32At(bin, begin + 12 * t + 4), u32At(bin, begin + 12 * t + 8)});
  return mesh;
}

// A box of quads (5 x 5 patches a face) and a triangle floating over it, with radiosity from 0
// to 3 across the scene, so colours below and above the white of 2 are written.
struct ExportCase {
  std::vector<Patch> patches;
  VertexMesh mesh;
  ToneMap tone{2};
  ExportCase() {
    Scene scene;
    testing::addMaterial(scene, "grey", 0.5, 0);
    testing::addSolidBox(scene, {0, 0, 0}, {1, 1, 1}, 0);
    scene.polygons.push_back({{{0, 2, 0}, {0.5, 2, 0}, {0, 2.25, 0.5}}, 0, 0});  // area 0.14: 4 patches
    patches = meshScene(scene, 0.05);
    std::vector<std::array<double, 3>> radiosity;
    for (const Patch& p : patches) radiosity.push_back({p.centroid.x, p.centroid.y, 3 * p.centroid.z});
    mesh = vertexRadiosity(patches, radiosity);
  }
};

TEST(MeshExport, ToneMapIsThePngs) {
  const ToneMap tone{2};
  EXPECT_EQ(tone.srgb(0), 0);
  EXPECT_EQ(tone.srgb(0.5), 137);  // linear 0.25 in sRGB: 1.055 0.25^(1/2.4) - 0.055 = 0.537
  EXPECT_EQ(tone.srgb(2), 255);
  EXPECT_EQ(tone.srgb(3), 255);
  EXPECT_DOUBLE_EQ(tone.linear(0.5), 0.25);
  EXPECT_DOUBLE_EQ(tone.linear(3), 1);
}

TEST(MeshExport, PlyRoundTrips) {
  const ExportCase c;
  const ReadMesh read = readPly(plyBytes(c.mesh, c.tone));
  ASSERT_EQ(read.positions.size(), c.mesh.vertices.size());
  ASSERT_EQ(read.faces.size(), c.patches.size());
  EXPECT_EQ(read.faces.size(), 6u * 25 + 4);  // the triangle is cut into 4
  int white = 0, dark = 0;
  for (std::size_t v = 0; v < read.positions.size(); ++v) {
    const MeshVertex& written = c.mesh.vertices[v];
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(read.positions[v][k], float(written.position[k]));
      EXPECT_EQ(read.radiosity[v][k], float(written.radiosity[k]));
      EXPECT_EQ(read.colours[v][k], c.tone.srgb(written.radiosity[k]));
    }
    white += read.colours[v][2] == 255;  // blue: 3 z, white from z = 2/3 on
    dark += read.colours[v][0] == 0;     // red: x, 0 at x = 0
  }
  EXPECT_GT(white, 0);
  EXPECT_GT(dark, 0);
  for (std::size_t f = 0; f < read.faces.size(); ++f) {
    ASSERT_EQ(read.faces[f].size(), std::size_t(c.patches[f].cornerCount));
    for (std::size_t k = 0; k < read.faces[f].size(); ++k) {
      EXPECT_EQ(read.faces[f][k], std::uint32_t(c.mesh.faces[f].vertex[k]));
      // The face's corners are the patch's, in its order (so its front is kept).
      const auto& p = read.positions[read.faces[f][k]];
      EXPECT_NEAR(length(Vec3{p[0], p[1], p[2]} - c.patches[f].corners[k]), 0, 1e-6);
    }
  }
}

TEST(MeshExport, GlbRoundTrips) {
  const ExportCase c;
  nlohmann::json gltf;
  const ReadMesh read = readGlb(glbBytes(c.mesh, c.tone), gltf);
  EXPECT_EQ(gltf["asset"]["version"], "2.0");
  EXPECT_EQ(gltf["scenes"][gltf["scene"].get<int>()]["nodes"], nlohmann::json::array({0}));
  ASSERT_EQ(read.positions.size(), c.mesh.vertices.size());
  ASSERT_EQ(read.faces.size(), 6u * 25 * 2 + 4);  // every quad in two triangles
  // POSITION's min and max are the bounds of the floats stored: the unit box and the triangle.
  const auto& position = gltf["accessors"][gltf["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>()];
  EXPECT_EQ(position["min"], nlohmann::json::array({0.0, 0.0, 0.0}));
  EXPECT_EQ(position["max"], nlohmann::json::array({1.0, 2.25, 1.0}));
  for (std::size_t v = 0; v < read.positions.size(); ++v)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(read.positions[v][k], float(c.mesh.vertices[v].position[k]));
      EXPECT_EQ(read.radiosity[v][k], float(c.mesh.vertices[v].radiosity[k]));
      // COLOR_0 is linear: encoded to sRGB, as a viewer shows it, it is the PLY's and the PNG's colour.
      EXPECT_EQ(read.colours[v][k], float(c.tone.linear(c.mesh.vertices[v].radiosity[k])));
      EXPECT_EQ(ToneMap{1}.srgb(read.colours[v][k]), c.tone.srgb(c.mesh.vertices[v].radiosity[k]));
    }
  std::size_t t = 0;
  for (const MeshFace& face : c.mesh.faces)
    for (int first = 1; first + 1 < face.count; ++first, ++t) {
      const std::vector<std::uint32_t> expected = {std::uint32_t(face.vertex[0]), std::uint32_t(face.vertex[first]),
                                                   std::uint32_t(face.vertex[first + 1])};
      EXPECT_EQ(read.faces[t], expected) << "triangle " << t;
    }
}

TEST(MeshExport, FormatByExtension) {
  EXPECT_EQ(meshFormatOf("--out-mesh", "room.ply"), MeshFormat::Ply);
  EXPECT_EQ(meshFormatOf("--out-mesh", "out/Room.GLB"), MeshFormat::Glb);
  try {
    meshFormatOf("--out-mesh", "room.stl");
    FAIL() << "room.stl accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--out-mesh room.stl: unknown mesh format '.stl' (expected .ply or .glb)");
  }
  EXPECT_THROW(meshFormatOf("--out-mesh", "ply"), InputError);
  EXPECT_THROW(meshFormatOf("--out-mesh", "dir.ply/mesh"), InputError);
}

}  // namespace
}  // namespace radiosity
