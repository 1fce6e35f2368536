#pragma once
// A picture of a gait: the episode rendered offscreen (MuJoCo's renderer on Mesa's software
// OSMesa, no display or GPU needed) into an animated GIF.
#include <filesystem>

#include "mlei/tasks/hexapod/episode.hpp"

namespace mlei::tasks::hexapod {

struct RenderOptions {
  double fps = 20;          ///< frames per second of simulated time (GIF delays are in 1/100 s)
  double distance = 1.3;    ///< camera distance to the torso, m (the camera follows the torso)
  double azimuth = 135;     ///< degrees; 90 looks at the robot's left side, 180 from behind
  double elevation = -25;   ///< degrees; negative looks down
  /// Throws InputError naming the first bad field.
  void validate() const;
};

/// Simulates like simulate() and writes one GIF frame every 1/fps s to `gif` (atomically). The
/// image size is the model's offscreen buffer (ModelOptions::render_width / render_height).
/// Throws Error if no OpenGL context can be made or the file cannot be written. Not for use from
/// several threads at once (one OpenGL context per call, made current on the calling thread).
EpisodeResult simulate_and_render(const Scenario& scenario, const Vector& params, const EpisodeOptions& options,
                                  const RenderOptions& render, const std::filesystem::path& gif);

}  // namespace mlei::tasks::hexapod
