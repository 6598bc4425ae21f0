// Reading OBJ + MTL: what the loader accepts, how it meshes, and one clear error per bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "mesh.h"
#include "patch.h"
#include "scene.h"

namespace radiosity {
namespace {

namespace fs = std::filesystem;

// Four corners of a unit square and the MTL beside them.
const char* kSquare = "mtllib scene.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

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

  // Expects a triangle of material `white` with this MTL beside it to fail with `fragment`.
  void expectMtlError(const std::string& mtlText, const std::string& fragment) {
    mtl(mtlText);
    expectError(write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 2 3\n"), fragment);
  }

  fs::path dir_;
};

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

// Material errors point at the OBJ line that names the library or the material.
TEST_F(SceneFiles, MissingMtl) {
  expectError(write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 2 3\n"),
              "scene.obj:1: cannot open material library " + (dir_ / "scene.mtl").string() +
                  ": No such file or directory");
}

TEST_F(SceneFiles, MtlThatIsAFolder) {
  fs::create_directory(dir_ / "scene.mtl");
  expectError(write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 2 3\n"), "scene.obj:1: cannot open material library");
}

TEST_F(SceneFiles, EmptyMtl) {
  expectMtlError("# nothing here\n",
                 "scene.obj:1: material library " + (dir_ / "scene.mtl").string() + " defines no material");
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

TEST_F(SceneFiles, UnknownMaterial) {
  mtl();
  expectError(write("scene.obj", std::string(kSquare) + "usemtl chrome\nf 1 2 3\n"),
              "scene.obj:6: usemtl 'chrome': no material library defines it");
}

TEST_F(SceneFiles, MaterialWithoutLibrary) {
  expectError(write("scene.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl white\nf 1 2 3\n"),
              "scene.obj:4: usemtl 'white': no mtllib line names a material library");
}

TEST_F(SceneFiles, MaterialDefinedTwice) {
  expectMtlError("newmtl white\nKd 0.5 0.5 0.5\nnewmtl white\nKd 0.1 0.1 0.1\n",
                 "scene.mtl:3: material 'white' is defined twice (first at " + (dir_ / "scene.mtl").string() + ":1)");
}

TEST_F(SceneFiles, ReflectanceBeforeAnyMaterial) {
  expectMtlError("Kd 0.5 0.5 0.5\nnewmtl white\n", "scene.mtl:1: reflectance Kd comes before any newmtl");
}

TEST_F(SceneFiles, ReflectanceOfTwoValues) {
  expectMtlError("newmtl white\nKd 0.5 0.5\n", "scene.mtl:2: reflectance Kd needs 1 (grey) or 3 (RGB) numbers");
}

TEST_F(SceneFiles, SpectralReflectanceIsNotRead) {
  expectMtlError("newmtl white\nKd spectral white.rfl\n", "scene.mtl:2: reflectance Kd spectral is not read");
}

// Issue 16: a mesh exported without materials can be dropped into a room; its faces are grey.
TEST_F(SceneFiles, FacesWithoutMaterialAreGreyAndCounted) {
  mtl();
  const Scene scene = loadScene(write("scene.obj", std::string(kSquare) + "f 1 2 3\nf 1 3 4\nusemtl lamp\nf 4 3 1\n"));
  ASSERT_EQ(scene.polygons.size(), 3u);
  EXPECT_EQ(scene.facesWithDefaultMaterial, 2);
  const Material& grey = scene.materials[scene.polygons[0].material];
  EXPECT_EQ(scene.polygons[1].material, scene.polygons[0].material);
  EXPECT_EQ(grey.reflectance, (std::array<double, 3>{0.5, 0.5, 0.5}));
  EXPECT_FALSE(grey.emits());
  EXPECT_EQ(scene.materials[scene.polygons[2].material].name, "lamp");
}

TEST_F(SceneFiles, NoGreyMaterialWhenEveryFaceHasOne) {
  mtl();
  const Scene scene = loadScene(write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 2 3\n"));
  EXPECT_EQ(scene.facesWithDefaultMaterial, 0);
  EXPECT_EQ(scene.materials.size(), 2u);
}

TEST_F(SceneFiles, ReflectanceAboveOne) {
  expectMtlError("newmtl white\nKd 0.5 1.5 0.5\n", "scene.mtl:2: reflectance Kd must lie in [0, 1]");
}

TEST_F(SceneFiles, NegativeReflectance) {
  expectMtlError("newmtl white\n\nKd -0.1 0.5 0.5\n", "scene.mtl:3: reflectance Kd must lie in [0, 1]");
}

TEST_F(SceneFiles, NegativeEmission) {
  expectMtlError("newmtl white\nKd 0.5 0.5 0.5\nKe 1 -1 1\n", "scene.mtl:3: emission Ke must not be negative");
}

TEST_F(SceneFiles, EmptyScene) {
  mtl();
  expectError(write("scene.obj", std::string(kSquare)), "scene.obj: the scene has no faces with a non-zero area");
}

// Files that other readers take and that were refused: each loads, and reads as meant.
TEST_F(SceneFiles, ByteOrderMarks) {
  write("scene.mtl", "\xEF\xBB\xBFnewmtl white\nKd 0.5 0.5 0.5\n");
  const Scene scene = loadScene(write("scene.obj", "\xEF\xBB\xBF" + std::string(kSquare) + "usemtl white\nf 1 2 3\n"));
  EXPECT_EQ(scene.polygons.size(), 1u);
  EXPECT_EQ(scene.materials[scene.polygons[0].material].name, "white");
}

TEST_F(SceneFiles, CommentsAfterWords) {
  mtl("newmtl white # the walls\nKd 0.5 0.25 0.5 # a little purple\n");
  const Scene scene = loadScene(write("scene.obj", std::string(kSquare) + "usemtl white # walls\nf 1 2 3 4 # lid\n"));
  ASSERT_EQ(scene.polygons.size(), 1u);
  EXPECT_EQ(scene.polygons[0].corners.size(), 4u);
  EXPECT_EQ(scene.materials[scene.polygons[0].material].reflectance[1], 0.25);
}

TEST_F(SceneFiles, CommentsThatStartWithCameraAreComments) {
  mtl();
  const Scene scene = loadScene(write("scene.obj", "# camera\n# camera: a Nikon D70\n# camera settings follow\n" +
                                                       std::string(kSquare) + "usemtl white\nf 1 2 3\n"));
  EXPECT_FALSE(scene.camera.has_value());
}

TEST_F(SceneFiles, CameraLineStillChecked) {
  mtl();
  expectError(write("scene.obj", "# camera eye 0 0 5 target 0 0 0 zoom 2\n" + std::string(kSquare)),
              "scene.obj:1: unknown camera word 'zoom'");
  expectError(write("scene.obj", "# camera eye 0 0\n" + std::string(kSquare)), "scene.obj:1: camera eye needs 3 numbers");
}

TEST_F(SceneFiles, AbsoluteMtllibPath) {
  const fs::path elsewhere = dir_ / "materials";
  fs::create_directory(elsewhere);
  std::ofstream(elsewhere / "library.mtl") << "newmtl white\nKd 0.5 0.5 0.5\n";
  const Scene scene = loadScene(write("scene.obj", "mtllib " + (elsewhere / "library.mtl").string() +
                                                       "\nv 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl white\nf 1 2 3\n"));
  EXPECT_EQ(scene.files.back(), (elsewhere / "library.mtl").string());
}

TEST_F(SceneFiles, OneValueColoursAreGrey) {
  mtl("newmtl lamp\nKd 0.25\nKe 2\n");
  const Scene scene = loadScene(write("scene.obj", std::string(kSquare) + "usemtl lamp\nf 1 2 3\n"));
  const Material& lamp = scene.materials[0];
  EXPECT_EQ(lamp.reflectance, (std::array<double, 3>{0.25, 0.25, 0.25}));
  EXPECT_EQ(lamp.emission, (std::array<double, 3>{2, 2, 2}));
}

TEST_F(SceneFiles, DenormalsAndUnderflowsAreRead) {
  mtl("newmtl white\nKd 1e-310 4.9e-324 1e-400\n");
  const Scene scene = loadScene(write("scene.obj", std::string(kSquare) + "v 1e-310 2 0\nusemtl white\nf 1 2 5\n"));
  EXPECT_EQ(scene.polygons[0].corners[2].x, 1e-310);
  EXPECT_EQ(scene.materials[0].reflectance[0], 1e-310);
  EXPECT_EQ(scene.materials[0].reflectance[2], 0);
}

TEST_F(SceneFiles, LineContinuations) {
  mtl("newmtl white\nKd 0.5 \\\n 0.5 0.5\n");
  const auto obj = write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 \\\n  2 \\\n 3 4\nf 1 2 9\n");
  // The error names the physical line: the face after the continued one (lines 7 to 9) is on 10.
  expectError(obj, "scene.obj:10: face index 9 out of range");
  const Scene scene = loadScene(write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 \\\n  2 \\\n 3 4\n"));
  ASSERT_EQ(scene.polygons.size(), 1u);
  EXPECT_EQ(scene.polygons[0].corners.size(), 4u);
}

TEST_F(SceneFiles, WindowsLineEndsVertexColoursAndCornerForms) {
  mtl();
  const Scene scene = loadScene(write("scene.obj", "mtllib scene.mtl\r\nv 0 0 0 1 0 0\r\nv 1 0 0 0 1 0\r\n"
                                                   "v 1 1 0 0 0 1 1\r\nv 0 1 0 1\r\nusemtl white\r\nf 1/1/1 2//2 3/3 -1\r\n"));
  ASSERT_EQ(scene.polygons.size(), 1u);
  EXPECT_EQ(scene.polygons[0].corners[3].y, 1);
}

// Silent wrong geometry: tinyobjloader counted corners in an unsigned char, so a face of 300
// corners kept 44 and every later face read the wrong vertices.
TEST_F(SceneFiles, FacesOfManyCornersAreReadWhole) {
  mtl();
  std::string obj = "mtllib scene.mtl\n";
  const int n = 300;
  for (int i = 0; i < n; ++i)
    obj += "v " + std::to_string(std::cos(2 * M_PI * i / n)) + " " + std::to_string(std::sin(2 * M_PI * i / n)) + " 0\n";
  obj += "v 5 5 5\nv 6 5 5\nv 5 6 5\nusemtl white\nf";
  for (int i = 1; i <= n; ++i) obj += " " + std::to_string(i);
  obj += "\nf -3 -2 -1\n";
  const Scene scene = loadScene(write("scene.obj", obj));
  ASSERT_EQ(scene.polygons.size(), 2u);
  EXPECT_EQ(scene.polygons[0].corners.size(), 300u);
  EXPECT_EQ(scene.polygons[1].corners[0].x, 5);
  EXPECT_EQ(scene.polygons[1].corners[1].x, 6);
  double area = 0;
  for (const auto& p : meshScene(scene, 0.05))
    if (p.polygon == 0) area += p.area;
  EXPECT_NEAR(area, M_PI, 1e-3);  // a 300-gon inscribed in the unit circle
}

TEST_F(SceneFiles, FaceOfTooManyCorners) {
  mtl();
  std::string obj = "mtllib scene.mtl\n";
  for (int i = 0; i < 1025; ++i) obj += "v " + std::to_string(i) + " " + std::to_string(i * i) + " 0\n";
  obj += "usemtl white\nf";
  for (int i = 1; i <= 1025; ++i) obj += " " + std::to_string(i);
  expectError(write("scene.obj", obj + "\n"), "scene.obj:1028: a face of 1025 corners: at most 1024 are read");
}

// Values beyond float range became inf in Embree and in the output, with exit status 0.
TEST_F(SceneFiles, CoordinateBeyondFloatRange) {
  mtl();
  expectError(write("scene.obj", std::string(kSquare) + "v 0 1e39 0\n"),
              "scene.obj:6: vertex coordinate '1e39' is beyond the range of float (3.4e38)");
  expectError(write("scene.obj", std::string(kSquare) + "v 0 -1e400 0\n"),
              "scene.obj:6: vertex coordinate '-1e400' is beyond the range of float");
}

TEST_F(SceneFiles, EmissionBeyondFloatRange) {
  expectMtlError("newmtl white\nKe 1e300 1 1\n", "scene.mtl:2: emission Ke '1e300' is beyond the range of float");
}

TEST_F(SceneFiles, CameraBeyondFloatRange) {
  mtl();
  expectError(write("scene.obj", "# camera eye 0 0 1e39 target 0 0 0\n" + std::string(kSquare)),
              "scene.obj:1: camera eye '1e39' is beyond the range of float");
}

// Hexadecimal floats: the check read 0x1p3 as 8 and tinyobjloader as 0. They are no OBJ syntax.
TEST_F(SceneFiles, HexadecimalNumbersAreRefused) {
  mtl();
  expectError(write("scene.obj", std::string(kSquare) + "v 0x1p3 0 0\n"),
              "scene.obj:6: vertex coordinate '0x1p3' is a hexadecimal number: write it in decimal");
  expectMtlError("newmtl white\nKd 0x1p-1 0.5 0.5\n", "scene.mtl:2: reflectance Kd '0x1p-1' is a hexadecimal number");
}

TEST_F(SceneFiles, WordsThatAreNotNumbersOrIndices) {
  mtl();
  expectError(write("scene.obj", std::string(kSquare) + "v 1 +-2 0\n"), "scene.obj:6: vertex coordinate '+-2' is not a number");
  expectError(write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 2 3/x\n"),
              "scene.obj:7: face corner '3/x' is not a vertex index");
  expectError(write("scene.obj", std::string(kSquare) + "usemtl white\nf 1 2 99999999999999999999\n"),
              "scene.obj:7: face index 99999999999999999999 out of range (4 vertices defined so far)");
  expectError(write("scene.obj", std::string(kSquare) + "v 1 2 3 4 5\n"), "scene.obj:6: a vertex has 3 coordinates");
  // A hostile word is cut short and its control characters shown as '?', to keep one line.
  expectError(write("scene.obj", std::string(kSquare) + "v 1 2\x01" + std::string(100, 'x') + " 3\n"),
              "'2?" + std::string(38, 'x') + "...' is not a number");
}

// One stray vertex far away made every face "zero-area": each face is judged by its own size.
TEST_F(SceneFiles, StrayVertexFarAwayDropsNoFace) {
  mtl();
  const Scene scene = loadScene(write("scene.obj", std::string(kSquare) + "v 1e9 0 0\nusemtl white\nf 1 2 3 4\n"));
  EXPECT_EQ(scene.polygons.size(), 1u);
  EXPECT_EQ(scene.droppedDegenerateFaces, 0);
}

TEST_F(SceneFiles, SmallFacesFarFromTheOriginAreKeptAndSliversDropped) {
  mtl();
  // A face of 1e-4 at 1000 (the scene's extent once made its threshold 1e-8, above its area),
  // a unit face, and a sliver whose height is 1e-15 of its length.
  const Scene scene = loadScene(write("scene.obj",
                                      "mtllib scene.mtl\nv 1000 1000 0\nv 1000.0001 1000 0\nv 1000 1000.0001 0\n"
                                      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 1e-15 0\nusemtl white\nf 1 2 3\nf 4 5 6\nf 4 5 7\n"));
  EXPECT_EQ(scene.polygons.size(), 2u);
  EXPECT_EQ(scene.droppedDegenerateFaces, 1);
  EXPECT_EQ(scene.polygons[0].corners[0].x, 1000);
}

// Within float range but beyond what Embree's float arithmetic gets right: lines missed faces
// and the answers were silently wrong (a lit face read 0 at 1e15, 0.06 instead of 0.13 at 1e13).
TEST_F(SceneFiles, CoordinateBeyondWhatTheRayTracerComputes) {
  mtl();
  expectError(write("scene.obj", std::string(kSquare) + "v 0 1e13 0\n"),
              "scene.obj:6: vertex coordinate '1e13' is beyond +-1e+12, where the ray tracer's float arithmetic overflows");
}

TEST_F(SceneFiles, SceneTooSmallForTheRayTracer) {
  mtl();
  expectError(write("scene.obj", "mtllib scene.mtl\nv 0 0 0\nv 1e-13 0 0\nv 0 1e-13 0\nusemtl white\nf 1 2 3\n"),
              "scene.obj: the scene's faces span 1e-13, under 1e-10, where the ray tracer's float arithmetic underflows");
}

TEST_F(SceneFiles, SceneTooFarFromTheOriginForItsSize) {
  mtl();
  expectError(write("scene.obj", "mtllib scene.mtl\nv 1e7 0 0\nv 10000001 0 0\nv 1e7 1 0\nusemtl white\nf 1 2 3\n"),
              "scene.obj: the scene's faces span 1 at 1e+07 from the origin: the ray tracer's float (7 digits) cannot "
              "place them");
}

TEST_F(SceneFiles, BuiltInScenesResolveAndLoad) {
  for (const char* name : {"cornell_box", "office", "cube", "gallery"}) {
    const Scene scene = loadScene(resolveScenePath(name));
    EXPECT_GT(scene.polygons.size(), 5u) << name;
    EXPECT_TRUE(scene.camera.has_value()) << name;
  }
}

}  // namespace
}  // namespace radiosity
