// Reading OBJ + MTL: what the loader accepts, how it meshes, and one clear error per bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "patch.h"
#include "scene.h"

namespace radiosity {
namespace {

namespace fs = std::filesystem;

class SceneFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("scene_loading_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  std::string mtl(const std::string& body = "newmtl white\nKd 0.5 0.5 0.5\nnewmtl lamp\nKd 0 0 0\nKe 1 1 1\n") {
    return write("scene.mtl", body);
  }
  // Expects loading to fail with a message that contains `fragment`.
  void expectError(const std::string& obj, const std::string& fragment) {
    try {
      loadScene(obj);
      ADD_FAILURE() << "no error; expected one containing '" << fragment << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  }

  fs::path dir_;
};

const char* kSquare = "mtllib scene.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

TEST_F(SceneFiles, ReadsPolygonsMaterialsObjectsAndCamera) {
  mtl();
  const auto obj = write("scene.obj", std::string(kSquare) +
                                          "# camera eye 0 0 5 target 0 0 0 up 0 1 0 fov 30\n"
                                          "v 0 0 1\no plate\nusemtl white\nf 1 2 3 4\no lamp\nusemtl lamp\nf 1 2 5\n");
  const Scene scene = loadScene(obj);
  ASSERT_EQ(scene.polygons.size(), 2u);
  EXPECT_EQ(scene.polygons[0].corners.size(), 4u);
  EXPECT_EQ(scene.materials[scene.polygons[1].material].name, "lamp");
  EXPECT_DOUBLE_EQ(scene.materials[scene.polygons[1].material].emission[0], 1);
  EXPECT_EQ(scene.objectNames[scene.polygons[1].object], "lamp");
  ASSERT_TRUE(scene.camera.has_value());
  EXPECT_DOUBLE_EQ(scene.camera->eye.z, 5);
  EXPECT_DOUBLE_EQ(scene.camera->verticalFovDegrees, 30);
}

TEST_F(SceneFiles, ZeroAreaFacesAreDroppedAndCounted) {
  mtl();
  const auto obj = write("scene.obj", std::string(kSquare) + "v 2 0 0\nusemtl white\nf 1 2 3 4\nf 1 2 5\n");
  const Scene scene = loadScene(obj);
  EXPECT_EQ(scene.polygons.size(), 1u);
  EXPECT_EQ(scene.droppedDegenerateFaces, 1);
}

TEST_F(SceneFiles, MeshingRespectsThePatchAreaAndKeepsTheArea) {
  mtl();
  // A concave L-shaped hexagon, and a non-planar quad (split into triangles).
  const auto obj = write("scene.obj",
                         "mtllib scene.mtl\nv 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\n"
                         "v 0 0 1\nv 1 0 1\nv 1 1 1.2\nv 0 1 1\nusemtl white\nf 1 2 3 4 5 6\nf 7 8 9 10\n");
  const Scene scene = loadScene(obj);
  const auto patches = meshScene(scene, 0.01);
  double lArea = 0;
  for (const auto& p : patches) {
    EXPECT_LE(p.area, 0.01 * (1 + 1e-12));
    if (p.polygon == 0) {
      lArea += p.area;
      EXPECT_NEAR(p.normal.z, 1, 1e-12);  // counter-clockwise seen from +z
    }
  }
  EXPECT_NEAR(lArea, 3.0, 1e-12);
}

TEST_F(SceneFiles, MissingFile) { expectError((dir_ / "absent.obj").string(), "absent.obj: cannot open file"); }

TEST_F(SceneFiles, MissingMtl) {
  expectError(write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 2 3\n"), "scene.mtl: cannot open file");
}

TEST_F(SceneFiles, MalformedVertex) {
  mtl();
  expectError(write("scene.obj", "mtllib scene.mtl\nv 0 0\nv 1 0 0\n"), "scene.obj:2: vertex coordinate needs 3 numbers");
}

TEST_F(SceneFiles, NotANumber) {
  mtl();
  expectError(write("scene.obj", "mtllib scene.mtl\nv 0 0 0\nv 1 nan 0\n"), "scene.obj:3: vertex coordinate 'nan' is not a finite number");
}

TEST_F(SceneFiles, Infinite) {
  mtl();
  expectError(write("scene.obj", "mtllib scene.mtl\nv inf 0 0\n"), "scene.obj:2: vertex coordinate 'inf' is not a finite number");
}

TEST_F(SceneFiles, FaceIndexOutOfRange) {
  mtl();
  expectError(write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 2 9\n"),
              "scene.obj:7: face index 9 out of range (4 vertices defined so far)");
}

TEST_F(SceneFiles, FaceWithTooFewCorners) {
  mtl();
  expectError(write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 2\n"), "scene.obj:7: a face needs at least 3 vertices");
}

TEST_F(SceneFiles, FaceWithoutMaterial) {
  mtl();
  expectError(write("scene.obj", std::string(kSquare) + "f 1 2 3\n"), "scene.obj:6: face has no material");
}

TEST_F(SceneFiles, UnknownMaterial) {
  mtl();
  expectError(write("scene.obj", std::string(kSquare) + "usemtl chrome\nf 1 2 3\n"), "scene.obj");
}

TEST_F(SceneFiles, ReflectanceAboveOne) {
  mtl("newmtl white\nKd 0.5 1.5 0.5\n");
  expectError(write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 2 3\n"), "scene.mtl:2: reflectance Kd must lie in [0, 1]");
}

TEST_F(SceneFiles, NegativeReflectance) {
  mtl("newmtl white\n\nKd -0.1 0.5 0.5\n");
  expectError(write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 2 3\n"), "scene.mtl:3: reflectance Kd must lie in [0, 1]");
}

TEST_F(SceneFiles, NegativeEmission) {
  mtl("newmtl white\nKd 0.5 0.5 0.5\nKe 1 -1 1\n");
  expectError(write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 2 3\n"), "scene.mtl:3: emission Ke must not be negative");
}

TEST_F(SceneFiles, EmptyScene) {
  mtl();
  expectError(write("scene.obj", std::string(kSquare)), "scene.obj: the scene has no faces with a non-zero area");
}

TEST_F(SceneFiles, BuiltInScenesResolveAndLoad) {
  for (const char* name : {"cornell_box", "office", "cube"}) {
    const Scene scene = loadScene(resolveScenePath(name));
    EXPECT_GT(scene.polygons.size(), 5u) << name;
    EXPECT_TRUE(scene.camera.has_value()) << name;
  }
}

}  // namespace
}  // namespace radiosity
