// `mamp render scene --plan plan.json -o plan.gif`: an animated GIF of the plan (giflib), with the
// frame rate, speed and size asked for; read back here with giflib's decoder.
#include <gif_lib.h>
#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_paths.h"

namespace mamp {
namespace {

using test::runMamp;
using ::testing::HasSubstr;

struct GifCloser {
  void operator()(GifFileType* gif) const { DGifCloseFile(gif, nullptr); }
};

std::unique_ptr<GifFileType, GifCloser> readGif(const std::string& path) {
  int error = 0;
  std::unique_ptr<GifFileType, GifCloser> gif(DGifOpenFileName(path.c_str(), &error));
  EXPECT_TRUE(gif) << GifErrorString(error);
  if (gif) {
    EXPECT_EQ(DGifSlurp(gif.get()), GIF_OK) << GifErrorString(gif->Error);
  }
  return gif;
}

double makespanOf(const std::string& planFile) {
  std::ifstream in(planFile);
  return nlohmann::json::parse(in)["makespan"].get<double>();
}

class RenderAnimation : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temporaryDirectory();
    scene_ = test::sourcePath("scenes/handoff.yaml");
    plan_ = dir_ + "/plan.json";
    const auto planned = runMamp("plan '" + scene_ + "' -o '" + plan_ + "'");
    ASSERT_EQ(planned.exitCode, 0) << planned.output;
  }
  std::string dir_, scene_, plan_;
};

TEST_F(RenderAnimation, FramesTimingAndSizeFollowTheOptions) {
  const std::string gifFile = dir_ + "/plan.gif";
  const auto rendered = runMamp("render '" + scene_ + "' --plan '" + plan_ + "' -o '" + gifFile +
                                "' --fps 8 --speed 2 --width 320");
  ASSERT_EQ(rendered.exitCode, 0) << rendered.output;
  const double makespan = makespanOf(plan_);
  const int frames = static_cast<int>(std::ceil(makespan / 2 * 8 - 1e-9)) + 1;
  EXPECT_THAT(rendered.output, HasSubstr("(" + std::to_string(frames) + " frames)"));

  // Readable as every other output is (the umask's say, not giflib's 0600).
  const mode_t mask = ::umask(0);
  ::umask(mask);
  struct stat info {};
  ASSERT_EQ(::stat(gifFile.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0666 & ~mask);

  const auto gif = readGif(gifFile);
  ASSERT_TRUE(gif);
  EXPECT_EQ(gif->ImageCount, frames);
  EXPECT_NEAR(std::max(gif->SWidth, gif->SHeight), 320 + 48, 2);  // plus the 24-pixel margins
  int centiseconds = 0, changedFrames = 0;
  bool loops = false;
  for (int i = 0; i < gif->ImageCount; ++i) {
    GraphicsControlBlock control;
    ASSERT_EQ(DGifSavedExtensionToGCB(gif.get(), i, &control), GIF_OK) << "frame " << i;
    centiseconds += control.DelayTime;
    const SavedImage& image = gif->SavedImages[i];
    if (i > 0 && image.ImageDesc.Width * image.ImageDesc.Height > 1) ++changedFrames;
    for (int e = 0; e < image.ExtensionBlockCount; ++e)
      if (image.ExtensionBlocks[e].Function == APPLICATION_EXT_FUNC_CODE &&
          image.ExtensionBlocks[e].ByteCount == 11)
        loops = true;
  }
  // The plan at twice its speed, then the last frame held for a second.
  EXPECT_NEAR(centiseconds, 100.0 * makespan / 2 + 100.0, 100.0 / 8 + 1);
  EXPECT_TRUE(loops) << "no NETSCAPE2.0 block";
  // Arms and objects move in most frames; waits may leave a few unchanged.
  EXPECT_GT(changedFrames, frames / 2);
  // The first frame is the whole picture, in more than a couple of colours.
  const SavedImage& first = gif->SavedImages[0];
  EXPECT_EQ(first.ImageDesc.Width, gif->SWidth);
  int colours[256] = {};
  for (int k = 0; k < first.ImageDesc.Width * first.ImageDesc.Height; ++k)
    colours[first.RasterBits[k]] = 1;
  int distinct = 0;
  for (int c : colours) distinct += c;
  EXPECT_GE(distinct, 6);

  // The same plan and options: the same bytes.
  const std::string again = dir_ + "/again.gif";
  ASSERT_EQ(runMamp("render '" + scene_ + "' --plan '" + plan_ + "' -o '" + again +
                    "' --fps 8 --speed 2 --width 320")
                .exitCode,
            0);
  std::ifstream a(gifFile, std::ios::binary), b(again, std::ios::binary);
  std::stringstream ta, tb;
  ta << a.rdbuf();
  tb << b.rdbuf();
  EXPECT_TRUE(ta.str() == tb.str());
}

TEST_F(RenderAnimation, BadRequestsExitTwo) {
  const auto noPlan = runMamp("render '" + scene_ + "' -o '" + dir_ + "/scene.gif'");
  EXPECT_EQ(noPlan.exitCode, 2) << noPlan.output;
  EXPECT_THAT(noPlan.output, HasSubstr("give --plan"));
  const auto fps =
      runMamp("render '" + scene_ + "' --plan '" + plan_ + "' -o '" + dir_ + "/p.gif' --fps 0");
  EXPECT_EQ(fps.exitCode, 2) << fps.output;
  const auto tooMany = runMamp("render '" + scene_ + "' --plan '" + plan_ + "' -o '" + dir_ +
                               "/p.gif' --fps 50 --speed 0.01");
  EXPECT_EQ(tooMany.exitCode, 2) << tooMany.output;
  EXPECT_THAT(tooMany.output, HasSubstr("lower --fps or raise --speed"));
}

}  // namespace
}  // namespace mamp
