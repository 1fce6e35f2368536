#include "mlei/tasks/hexapod/render.hpp"

#include <GL/osmesa.h>
#include <gif_lib.h>

#include <cmath>
#include <ostream>
#include <vector>

#include "mlei/core/atomic_file.hpp"
#include "mlei/core/error.hpp"
#include "mlei/tasks/hexapod/world.hpp"

namespace mlei::tasks::hexapod {
namespace {

// A fixed palette (6 red x 7 green x 6 blue levels) keeps frames small and the output
// deterministic, with no per-frame colour quantisation.
constexpr int kR = 6, kG = 7, kB = 6;

int level(unsigned char v, int levels) { return (v * (levels - 1) + 127) / 255; }

class GlContext {
 public:
  GlContext(int w, int h) : buffer_(static_cast<std::size_t>(w) * h * 4) {
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,   OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                           OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
    ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx_) throw Error("hexapod render: cannot create an OSMesa OpenGL context");
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, w, h)) {
      OSMesaDestroyContext(ctx_);
      throw Error("hexapod render: cannot make the OSMesa context current");
    }
  }
  ~GlContext() { OSMesaDestroyContext(ctx_); }
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

 private:
  std::vector<unsigned char> buffer_;
  OSMesaContext ctx_ = nullptr;
};

class FrameGrabber {
 public:
  FrameGrabber(const World& world, const RenderOptions& o)
      : w_(world.model().vis.global.offwidth), h_(world.model().vis.global.offheight), gl_(w_, h_) {
    const mjModel* m = &world.model();
    mjv_defaultCamera(&cam_);
    cam_.type = mjCAMERA_TRACKING;
    cam_.trackbodyid = world.torso_body();
    cam_.distance = o.distance;
    cam_.azimuth = o.azimuth;
    cam_.elevation = o.elevation;
    mjv_defaultOption(&opt_);
    mjv_defaultScene(&scene_);
    mjv_makeScene(m, &scene_, 1000);
    mjr_defaultContext(&con_);
    mjr_makeContext(m, &con_, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &con_);
    if (con_.currentBuffer != mjFB_OFFSCREEN) throw Error("hexapod render: no offscreen framebuffer");
  }
  ~FrameGrabber() {
    mjr_freeContext(&con_);
    mjv_freeScene(&scene_);
  }
  FrameGrabber(const FrameGrabber&) = delete;
  FrameGrabber& operator=(const FrameGrabber&) = delete;

  void grab(const mjModel& m, const mjData& d) {
    // mjv_updateScene only reads the model and the data; its signature is not const-correct.
    mjv_updateScene(&m, const_cast<mjData*>(&d), &opt_, nullptr, &cam_, mjCAT_ALL, &scene_);
    const mjrRect viewport{0, 0, w_, h_};
    mjr_render(viewport, &scene_, &con_);
    std::vector<unsigned char> rgb(static_cast<std::size_t>(w_) * h_ * 3);
    mjr_readPixels(rgb.data(), nullptr, viewport, &con_);
    std::vector<GifByteType> frame(static_cast<std::size_t>(w_) * h_);
    for (int y = 0; y < h_; ++y) {
      const unsigned char* src = rgb.data() + static_cast<std::size_t>(h_ - 1 - y) * w_ * 3;  // rows come bottom-up
      for (int x = 0; x < w_; ++x) {
        const unsigned char* p = src + 3 * x;
        frame[static_cast<std::size_t>(y) * w_ + x] =
            static_cast<GifByteType>((level(p[0], kR) * kG + level(p[1], kG)) * kB + level(p[2], kB));
      }
    }
    frames_.push_back(std::move(frame));
  }

  int width() const { return w_; }
  int height() const { return h_; }
  const std::vector<std::vector<GifByteType>>& frames() const { return frames_; }

 private:
  int w_, h_;
  GlContext gl_;
  mjvCamera cam_{};
  mjvOption opt_{};
  mjvScene scene_{};
  mjrContext con_{};
  std::vector<std::vector<GifByteType>> frames_;
};

int write_to_stream(GifFileType* gif, const GifByteType* bytes, int n) {
  auto* out = static_cast<std::ostream*>(gif->UserData);
  out->write(reinterpret_cast<const char*>(bytes), n);
  return out->good() ? n : 0;
}

void check(int status, const char* what) {
  if (status != GIF_OK) throw Error(std::string("hexapod render: GIF encoder failed at ") + what);
}

void encode_gif(std::ostream& out, const FrameGrabber& frames, int delay_cs) {
  int error = 0;
  GifFileType* gif = EGifOpen(&out, write_to_stream, &error);
  if (!gif) throw Error("hexapod render: cannot start the GIF encoder");
  std::vector<GifColorType> colors(256, GifColorType{0, 0, 0});
  for (int r = 0; r < kR; ++r)
    for (int g = 0; g < kG; ++g)
      for (int b = 0; b < kB; ++b)
        colors[(r * kG + g) * kB + b] = GifColorType{static_cast<GifByteType>(255 * r / (kR - 1)),
                                                     static_cast<GifByteType>(255 * g / (kG - 1)),
                                                     static_cast<GifByteType>(255 * b / (kB - 1))};
  ColorMapObject* map = GifMakeMapObject(256, colors.data());
  try {
    EGifSetGifVersion(gif, true);
    check(EGifPutScreenDesc(gif, frames.width(), frames.height(), 8, 0, map), "the screen descriptor");
    // Loop forever (the NETSCAPE2.0 application extension).
    check(EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE), "the loop extension");
    check(EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0"), "the loop extension");
    const unsigned char loop[3] = {1, 0, 0};
    check(EGifPutExtensionBlock(gif, 3, loop), "the loop extension");
    check(EGifPutExtensionTrailer(gif), "the loop extension");
    for (const auto& frame : frames.frames()) {
      const unsigned char control[4] = {0, static_cast<unsigned char>(delay_cs & 0xff),
                                        static_cast<unsigned char>(delay_cs >> 8), 0};
      check(EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, control), "a frame delay");
      check(EGifPutImageDesc(gif, 0, 0, frames.width(), frames.height(), false, nullptr), "a frame");
      for (int y = 0; y < frames.height(); ++y)
        check(EGifPutLine(gif, const_cast<GifByteType*>(frame.data()) + static_cast<std::size_t>(y) * frames.width(),
                          frames.width()),
              "a frame");
    }
  } catch (...) {
    GifFreeMapObject(map);
    EGifCloseFile(gif, &error);
    throw;
  }
  GifFreeMapObject(map);
  if (EGifCloseFile(gif, &error) != GIF_OK) throw Error("hexapod render: cannot finish the GIF");
}

}  // namespace

void RenderOptions::validate() const {
  require(std::isfinite(fps) && fps > 0 && fps <= 100, "hexapod render fps must be in (0, 100]");
  require(std::isfinite(distance) && distance > 0, "hexapod render camera distance must be > 0");
  require(std::isfinite(azimuth) && std::isfinite(elevation), "hexapod render camera angles must be finite");
}

EpisodeResult simulate_and_render(const Scenario& scenario, const Vector& params, const EpisodeOptions& options,
                                  const RenderOptions& render, const std::filesystem::path& gif) {
  render.validate();
  FrameGrabber grabber(scenario.world(), render);
  const double period = 1.0 / render.fps;
  long next_frame = 0;
  EpisodeOptions o = options;
  const StepObserver user = options.observer;
  o.observer = [&](const mjModel& m, const mjData& d, double t) {
    if (user) user(m, d, t);
    if (t + 1e-9 >= next_frame * period) {
      grabber.grab(m, d);
      ++next_frame;
    }
  };
  EpisodeResult result = simulate(scenario, params, o);
  const int delay_cs = std::max(1, static_cast<int>(std::lround(100.0 / render.fps)));
  write_file_atomically(gif, [&](std::ostream& out) { encode_gif(out, grabber, delay_cs); }, true);
  return result;
}

}  // namespace mlei::tasks::hexapod
