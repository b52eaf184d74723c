// Rendering: SVG and PNG files of a scene with and without a plan are
// written, are what their extension says, and carry the drawing.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>

#include "port/host/plan_io.hpp"
#include "port/host/render.hpp"
#include "port/host/scene_io.hpp"

namespace namo::port::host {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Render : ::testing::Test {
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(loadSceneFile("data/scenes/figure1_chair.scene.json", *scene, error)) << error;
    ASSERT_TRUE(loadPlanFile("tests/planner_io/plans/figure1_valid.plan.json", *scene, *plan, error)) << error;
    dir = std::filesystem::temp_directory_path() / ("namo_render_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::unique_ptr<planner::Scene> scene = std::make_unique<planner::Scene>();
  std::unique_ptr<planner::Plan> plan = std::make_unique<planner::Plan>();
  std::filesystem::path dir;
};

TEST_F(Render, PngOfScenePlanIsAPngOfTheRightSize) {
  const auto out = dir / "f1.png";
  std::string error;
  RenderOptions options;
  options.pixelsPerMetre = 100.0;
  ASSERT_TRUE(renderToFile(*scene, plan.get(), out.string(), error, options)) << error;
  const std::string png = slurp(out);
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // IHDR width and height (big endian) at bytes 16..23: 5 m at 100 px/m plus margins.
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned>(static_cast<unsigned char>(png[at])) << 24) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 1])) << 16) |
           (static_cast<unsigned>(static_cast<unsigned char>(png[at + 2])) << 8) |
           static_cast<unsigned>(static_cast<unsigned char>(png[at + 3]));
  };
  EXPECT_EQ(be32(16), 548u);
  EXPECT_EQ(be32(20), 576u);
}

TEST_F(Render, SvgHasTheObstaclesDashedOutlinesAndText) {
  const auto out = dir / "f1.svg";
  std::string error;
  ASSERT_TRUE(renderToFile(*scene, plan.get(), out.string(), error)) << error;
  const std::string svg = slurp(out);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);  // C-space outlines and final positions
  EXPECT_GT(svg.size(), 5000u);
  // Without a plan the drawing is smaller (no paths, contacts, final outlines).
  const auto bare = dir / "bare.svg";
  ASSERT_TRUE(renderToFile(*scene, nullptr, bare.string(), error)) << error;
  EXPECT_LT(slurp(bare).size(), svg.size());
}

TEST_F(Render, UnknownExtensionIsAnError) {
  std::string error;
  EXPECT_FALSE(renderToFile(*scene, nullptr, (dir / "x.bmp").string(), error));
  EXPECT_NE(error.find(".svg or .png"), std::string::npos) << error;
}

// Titles of scene.png, plots.png and namo render: a title shrinks to fit
// its width, and below the smallest size it is cut at a character with
// "..." (a scene name cut inside a UTF-8 character would make cairo refuse
// the text and stop drawing).
TEST(FittedText, ATitleWiderThanItsRoomShrinksThenIsCutToFit) {
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 200, 40);
  cairo_t* cr = cairo_create(surface);
  const std::string title = "figure4_table_chair: plan and execution";
  const double fitted = fittedFontSize(cr, title, 190.0, 15.0);
  EXPECT_LT(fitted, 15.0);
  EXPECT_GE(fitted, kMinFontSize);
  EXPECT_LE(drawFittedText(cr, 5, 20, title, 15.0, 190.0), 190.0);
  EXPECT_DOUBLE_EQ(fittedFontSize(cr, "short", 190.0, 15.0), 15.0);
  std::string longName;
  for (int i = 0; i < 40; ++i) longName += "\xc3\xa9t\xc3\xa9 ";  // "été ": two-byte characters
  EXPECT_LE(drawFittedText(cr, 5, 20, longName, 15.0, 190.0), 190.0);
  EXPECT_EQ(cairo_status(cr), CAIRO_STATUS_SUCCESS) << cairo_status_to_string(cairo_status(cr));
  cairo_destroy(cr);
  cairo_surface_destroy(surface);
}

}  // namespace
}  // namespace namo::port::host
