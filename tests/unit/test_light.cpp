// The light of docs/contract.md §7 without GL: its text form, its direction in the box frame, and
// how a drag in the view turns it.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "renderer/render/light.h"

namespace tfs {
namespace {

constexpr glm::dvec3 kRight{1.0, 0.0, 0.0};
constexpr glm::dvec3 kUp{0.0, 1.0, 0.0};
constexpr glm::dvec3 kForward{0.0, 0.0, -1.0};

TEST(Light, ItsTextReadsBackAndNonsenseIsRefused) {
  for (const char* text : {"camera:0,0", "camera:-50,35", "world:1,-2,0.5"}) {
    const auto light = parseLight(text);
    ASSERT_TRUE(light) << text;
    EXPECT_EQ(parseLight(lightText(*light)), light) << text;
  }
  for (const char* text : {"camera:10", "camera:0,91", "world:0,0,0", "world:1,nan,0", "sun:1,2",
                           "camera:1,2,3", ""}) {
    EXPECT_FALSE(parseLight(text)) << text;
  }
}

TEST(Light, TheCameraFrameIsTheLineOfSightTurnedRightAndUp) {
  const glm::dmat3 identity(1.0);
  const auto at = [&](const char* text) {
    return lightDirection(*parseLight(text), kForward, kRight, kUp, identity);
  };
  EXPECT_NEAR(glm::distance(at("camera:0,0"), -kForward), 0.0, 1e-12) << "the headlight";
  EXPECT_NEAR(glm::distance(at("camera:90,0"), kRight), 0.0, 1e-12);
  EXPECT_NEAR(glm::distance(at("camera:0,90"), kUp), 0.0, 1e-12);
  EXPECT_NEAR(glm::distance(at("camera:180,0"), kForward), 0.0, 1e-12) << "from behind";
  EXPECT_NEAR(glm::distance(at("world:0,0,5"), glm::dvec3(0, 0, 1)), 0.0, 1e-12);
}

TEST(Light, ADragTurnsEitherLightTheSameWay) {
  // A camera light: azimuth and elevation change by the drag, wrap and stop at the poles.
  Light cam = *parseLight("camera:170,80");
  cam = turnLight(cam, 20.0, 30.0, kRight, kUp);
  EXPECT_NEAR(cam.value.x, -170.0, 1e-12);
  EXPECT_NEAR(cam.value.y, 90.0, 1e-12);
  // A world light where the camera light is, turned by the same drag, stays where it is.
  const glm::dmat3 identity(1.0);
  for (const auto& [az, el] :
       {std::pair{30.0, 0.0}, std::pair{0.0, -25.0}, std::pair{-60.0, 0.0}}) {
    const Light c = turnLight(*parseLight("camera:0,0"), az, el, kRight, kUp);
    const Light w = turnLight(*parseLight("world:0,0,2"), az, el, kRight, kUp);
    EXPECT_NEAR(glm::distance(lightDirection(c, kForward, kRight, kUp, identity),
                              lightDirection(w, kForward, kRight, kUp, identity)),
                0.0, 1e-12)
        << az << ", " << el;
    EXPECT_NEAR(glm::length(w.value), 2.0, 1e-12) << "its length is kept";
  }
}

}  // namespace
}  // namespace tfs
