// Offscreen rendering: a short episode becomes an animated GIF of the right size and frame
// count, and watching does not change the episode.
#include <gif_lib.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "mlei/tasks/hexapod/render.hpp"

using namespace mlei::tasks::hexapod;

TEST(HexapodRender, WritesAnAnimatedGif) {
  ModelOptions small;
  small.render_width = 96;
  small.render_height = 64;
  const Scenario s(Environment::kHardStairs, {}, ControllerKind::k54, small);
  const mlei::Vector p = mlei::Vector::Constant(54, 0.5);
  EpisodeOptions o;
  o.duration = 0.5;
  RenderOptions r;
  r.fps = 20;
  const auto path = std::filesystem::path(MLEI_BINARY_DIR) / "test_hexapod_render.gif";
  std::filesystem::remove(path);
  const EpisodeResult watched = simulate_and_render(s, p, o, r, path);
  const EpisodeResult plain = simulate(s, p, o);
  EXPECT_EQ(watched.reward, plain.reward);
  EXPECT_EQ(watched.distance, plain.distance);

  int error = 0;
  GifFileType* gif = DGifOpenFileName(path.c_str(), &error);
  ASSERT_NE(gif, nullptr);
  ASSERT_EQ(DGifSlurp(gif), GIF_OK);
  EXPECT_EQ(gif->SWidth, 96);
  EXPECT_EQ(gif->SHeight, 64);
  // A frame each time the clock passes a multiple of 0.05 s: t = 0, 0.05, ... up to the episode's
  // last step (0.495 s at dt = 0.015, so 10 frames).
  EXPECT_EQ(gif->ImageCount, static_cast<int>(std::floor(watched.time / 0.05 + 1e-9)) + 1);
  EXPECT_GE(gif->ImageCount, 10);
  // The picture is not blank: the robot and the floor give many colours.
  const SavedImage& frame = gif->SavedImages[5];
  std::vector<bool> seen(256);
  for (int i = 0; i < 96 * 64; ++i) seen[frame.RasterBits[i]] = true;
  EXPECT_GT(std::count(seen.begin(), seen.end(), true), 8);
  DGifCloseFile(gif, &error);
  std::filesystem::remove(path);
}
