// What a run is refused on before it starts: a camera that cannot render.
#include <gtest/gtest.h>

#include "scene.h"

namespace radiosity {
namespace {

Camera lookingFrom(const Vec3& eye, const Vec3& target) {
  Camera camera;
  camera.eye = eye;
  camera.target = target;
  return camera;
}

TEST(CheckedCamera, AVerticalViewWithoutAnUpGetsOne) {
  const Camera down = checkedCamera(lookingFrom({0, 5, 0}, {0, 0, 0}), false, "here");
  EXPECT_DOUBLE_EQ(down.up.z, -1);
  EXPECT_DOUBLE_EQ(down.up.y, 0);
  const Camera up = checkedCamera(lookingFrom({0, -5, 0}, {0, 0, 0}), false, "here");
  EXPECT_DOUBLE_EQ(up.up.z, 1);
  const Camera level = checkedCamera(lookingFrom({0, 0, 5}, {0, 0, 0}), false, "here");
  EXPECT_DOUBLE_EQ(level.up.y, 1);  // left as it was
}

TEST(CheckedCamera, WhatCannotRenderIsRefusedWithWhere) {
  const auto message = [](const Camera& camera, bool upGiven) {
    try {
      checkedCamera(camera, upGiven, "scene.obj:3");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(lookingFrom({0, 5, 0}, {0, 0, 0}), true),
            "scene.obj:3: the camera's up vector lies along its view direction");
  EXPECT_EQ(message(lookingFrom({1, 2, 3}, {1, 2, 3}), false), "scene.obj:3: the camera's eye and target are the same point");
  Camera wide = lookingFrom({0, 0, 5}, {0, 0, 0});
  wide.verticalFovDegrees = 180;
  EXPECT_EQ(message(wide, false), "scene.obj:3: the camera's field of view must lie in (0, 180) degrees");
  Camera noUp = lookingFrom({0, 0, 5}, {0, 0, 0});
  noUp.up = {0, 0, 0};
  EXPECT_EQ(message(noUp, true), "scene.obj:3: the camera's up vector is zero");
}

}  // namespace
}  // namespace radiosity
