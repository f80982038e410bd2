#include "render/plan_animation.h"

#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <vector>

#include "mamp/core/arm_kinematics.h"
#include "render/plan_painter.h"
#include "render/scene_painter.h"

namespace mamp::render {

namespace {

// A fixed palette, the same for every frame and every plan: a 6x6x6 colour cube and 40 greys.
// The drawing is flat colours with anti-aliased edges, which this renders faithfully enough.
constexpr int kCubeLevels = 6;
constexpr int kGreys = 40;

std::vector<GifColorType> palette() {
  std::vector<GifColorType> colours;
  for (int r = 0; r < kCubeLevels; ++r)
    for (int g = 0; g < kCubeLevels; ++g)
      for (int b = 0; b < kCubeLevels; ++b)
        colours.push_back({static_cast<GifByteType>(51 * r), static_cast<GifByteType>(51 * g),
                           static_cast<GifByteType>(51 * b)});
  for (int i = 0; i < kGreys; ++i) {
    const auto v = static_cast<GifByteType>(std::lround(255.0 * (i + 0.5) / kGreys));
    colours.push_back({v, v, v});
  }
  return colours;
}

GifByteType nearestIndex(int r, int g, int b) {
  const int cr = (r + 25) / 51, cg = (g + 25) / 51, cb = (b + 25) / 51;
  const auto square = [](int d) { return d * d; };
  const int cubeError = square(r - 51 * cr) + square(g - 51 * cg) + square(b - 51 * cb);
  const int grey = std::clamp(static_cast<int>((r + g + b) / 3.0 * kGreys / 255.0), 0, kGreys - 1);
  const int v = static_cast<int>(std::lround(255.0 * (grey + 0.5) / kGreys));
  const int greyError = square(r - v) + square(g - v) + square(b - v);
  if (greyError < cubeError)
    return static_cast<GifByteType>(kCubeLevels * kCubeLevels * kCubeLevels + grey);
  return static_cast<GifByteType>((cr * kCubeLevels + cg) * kCubeLevels + cb);
}

// The canvas's pixels (cairo's ARGB32, opaque: the canvas starts white) as palette indices.
std::vector<GifByteType> indexed(cairo_surface_t* surface, int width, int height) {
  cairo_surface_flush(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  std::vector<GifByteType> pixels(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + y * stride);
    for (int x = 0; x < width; ++x) {
      const std::uint32_t p = row[x];
      pixels[static_cast<std::size_t>(y) * width + x] =
          nearestIndex((p >> 16) & 0xff, (p >> 8) & 0xff, p & 0xff);
    }
  }
  return pixels;
}

// The area drawn: the workspace and wherever the arms go during the plan.
Aabb2 drawnArea(const Scene& scene, const sequencing::Plan& plan) {
  Aabb2 area = scene.workspace;
  const std::size_t stride = std::max<std::size_t>(1, plan.frames.size() / 400);
  for (std::size_t a = 0; a < scene.arms.size(); ++a) {
    const Arm& arm = scene.arms[a];
    auto include = [&](const ArmConfig& q) {
      const ArmPose pose = forwardKinematics(arm, q);
      for (const Vec2& p : {arm.base, pose.elbow, pose.wrist})
        area.expand(Aabb2{p, p}.inflated(arm.linkWidth));
    };
    include(arm.rest);
    for (std::size_t k = 0; k < plan.frames.size(); k += stride) include(plan.frames[k].arms[a]);
  }
  return area;
}

class GifWriter {
 public:
  GifWriter(const std::string& path, int width, int height) : path_(path) {
    int error = 0;
    // giflib's EGifOpenFileName creates the file 0600; every other output follows the umask.
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fd < 0) fail("cannot create the file", E_GIF_ERR_OPEN_FAILED);
    gif_ = EGifOpenFileHandle(fd, &error);
    if (!gif_) {
      ::close(fd);
      fail("cannot create the file", error);
    }
    const std::vector<GifColorType> colours = palette();
    ColorMapObject* map = GifMakeMapObject(256, colours.data());
    EGifSetGifVersion(gif_, true);
    const int status = EGifPutScreenDesc(gif_, width, height, 8, 0, map);
    GifFreeMapObject(map);
    if (status == GIF_ERROR) fail("cannot write the header", gif_->Error);
    // NETSCAPE2.0: loop for ever.
    static const GifByteType kApplication[] = "NETSCAPE2.0";
    static const GifByteType kLoop[] = {1, 0, 0};
    if (EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 11, kApplication) == GIF_ERROR ||
        EGifPutExtensionBlock(gif_, 3, kLoop) == GIF_ERROR ||
        EGifPutExtensionTrailer(gif_) == GIF_ERROR)
      fail("cannot write the loop block", gif_->Error);
  }
  ~GifWriter() {
    if (gif_) EGifCloseFile(gif_, nullptr);
  }
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  /// One frame shown for `centiseconds`; only the rectangle that changed since the previous
  /// frame is stored (the rest stays: disposal "do not dispose").
  void frame(const std::vector<GifByteType>& pixels, int width, int height, int centiseconds) {
    int left = 0, top = 0, right = width - 1, bottom = height - 1;
    if (!previous_.empty()) {
      left = width, top = height, right = -1, bottom = -1;
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
          const std::size_t i = static_cast<std::size_t>(y) * width + x;
          if (pixels[i] == previous_[i]) continue;
          left = std::min(left, x), right = std::max(right, x);
          top = std::min(top, y), bottom = std::max(bottom, y);
        }
      if (right < 0) left = top = right = bottom = 0;  // unchanged: one pixel carries the delay
    }
    GraphicsControlBlock control{};
    control.DisposalMode = DISPOSE_DO_NOT;
    control.DelayTime = centiseconds;
    control.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType extension[4];
    const auto length = EGifGCBToExtension(&control, extension);
    if (EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(length), extension) ==
        GIF_ERROR)
      fail("cannot write a frame", gif_->Error);
    const int w = right - left + 1, h = bottom - top + 1;
    if (EGifPutImageDesc(gif_, left, top, w, h, false, nullptr) == GIF_ERROR)
      fail("cannot write a frame", gif_->Error);
    std::vector<GifByteType> line(static_cast<std::size_t>(w));
    for (int y = top; y <= bottom; ++y) {
      std::copy_n(pixels.begin() + static_cast<std::ptrdiff_t>(y) * width + left, w, line.begin());
      if (EGifPutLine(gif_, line.data(), w) == GIF_ERROR) fail("cannot write a frame", gif_->Error);
    }
    previous_ = pixels;
  }

  void close() {
    int error = 0;
    const int status = EGifCloseFile(gif_, &error);
    gif_ = nullptr;
    if (status == GIF_ERROR) fail("cannot finish the file", error);
  }

 private:
  [[noreturn]] void fail(const std::string& what, int error) const {
    const char* reason = GifErrorString(error);
    throw OutputFileError(path_ + ": " + what + (reason ? std::string(" (") + reason + ")" : ""));
  }

  std::string path_;
  GifFileType* gif_ = nullptr;
  std::vector<GifByteType> previous_;
};

}  // namespace

int animationFrameCount(const sequencing::Plan& plan, const AnimationOptions& options) {
  const double gifSeconds = plan.makespan / options.speed;
  return static_cast<int>(std::ceil(gifSeconds * options.framesPerSecond - 1e-9)) + 1;
}

void writePlanAnimation(const Scene& scene, const sequencing::Plan& plan, const std::string& path,
                        const AnimationOptions& options) {
  const int frames = animationFrameCount(plan, options);
  const Aabb2 area = drawnArea(scene, plan);
  const double scale = options.widthPixels / std::max(area.width(), area.height());
  std::unique_ptr<GifWriter> writer;
  for (int k = 0; k < frames; ++k) {
    const double t = std::min(plan.makespan, k * options.speed / options.framesPerSecond);
    Canvas canvas(area, scale, "frame.png");  // in memory: never finished
    paintPlanInstant(canvas, scene, plan, t);
    cairo_surface_t* surface = canvas.surface();
    const int width = cairo_image_surface_get_width(surface);
    const int height = cairo_image_surface_get_height(surface);
    if (!writer) writer = std::make_unique<GifWriter>(path, width, height);
    const std::vector<GifByteType> pixels = indexed(surface, width, height);
    // Delays rounded on the running total, so that the GIF keeps time over many frames.
    const auto at = [&](int i) {
      return static_cast<int>(std::lround(100.0 * i / options.framesPerSecond));
    };
    const int delay = k + 1 < frames ? at(k + 1) - at(k)
                                     : static_cast<int>(std::lround(100.0 * options.holdSeconds));
    writer->frame(pixels, width, height, std::max(delay, 2));
  }
  writer->close();
}

}  // namespace mamp::render
