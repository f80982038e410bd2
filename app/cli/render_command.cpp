// `mamp render scene.yaml -o out.png|out.svg`: a picture of the scene in the paper's style; with
// --plan, a sheet of snapshots, one instant (--at), or an animated GIF (-o plan.gif).
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "cli/output_checks.h"
#include "cli/scene_options.h"
#include "mamp/core/input_error.h"
#include "mamp/sequencing/plan_io.h"
#include "render/plan_animation.h"
#include "render/plan_painter.h"
#include "render/scene_painter.h"

namespace mamp::cli {

namespace {

class RenderCommand : public Command {
 public:
  std::string name() const override { return "render"; }
  std::string summary() const override {
    return "Draw the scene to a PNG or SVG file, or a plan's animation to a GIF";
  }
  void configure(CLI::App& app) override {
    scene_.addTo(app);
    app.add_option("-o,--output", output_, "Output file (.png, .svg, or .gif with --plan)")
        ->required();
    app.add_option("--width", width_,
                   "Approximate picture width in pixels (default 1000; a GIF's default 640)")
        ->check(CLI::Range(100, 10000));
    app.add_option("--plan", plan_, "Draw this plan (mamp-plan/1) as a sheet of snapshots");
    app.add_option("--panels", panels_, "Snapshots on the sheet")->check(CLI::Range(1, 60));
    app.add_option("--at", at_, "Draw the plan at this one time (seconds) instead of a sheet");
    app.add_option("--fps", animation_.framesPerSecond, "Frames per second of a GIF")
        ->check(CLI::Range(1.0, 50.0))
        ->capture_default_str();
    app.add_option("--speed", animation_.speed, "Plan seconds per second of a GIF")
        ->check(CLI::Range(0.01, 1000.0))
        ->capture_default_str();
  }
  int run() override {
    checkOutputFile(output_, "--output", {".png", ".svg", ".gif"});
    const bool gif = output_.size() >= 4 && output_.compare(output_.size() - 4, 4, ".gif") == 0;
    if (gif && plan_.empty())
      throw InputError("--output", 0, 0, output_ + ": a GIF animates a plan; give --plan");
    const Scene scene = scene_.load();
    const std::optional<sequencing::Plan> plan =
        plan_.empty() ? std::nullopt
                      : std::optional<sequencing::Plan>(sequencing::readPlan(plan_, scene));
    try {
      if (gif) {
        if (width_ > 0) animation_.widthPixels = width_;
        const int frames = render::animationFrameCount(*plan, animation_);
        if (frames > render::kMaxAnimationFrames)
          throw InputError("--fps/--speed", 0, 0,
                           std::to_string(frames) + " frames; at most " +
                               std::to_string(render::kMaxAnimationFrames) +
                               ": lower --fps or raise --speed");
        render::writePlanAnimation(scene, *plan, output_, animation_);
        std::cout << "wrote " << output_ << " (" << frames << " frames)\n";
        return kSuccess;
      }
      if (width_ <= 0) width_ = 1000;
      if (plan && at_ >= 0.0) {
        render::paintPlanFrame(scene, *plan, at_, output_);
      } else if (plan) {
        render::SnapshotOptions options;
        options.panels = panels_;
        options.panelPixels = width_ / options.columns;
        render::paintPlanSnapshots(scene, *plan, output_, options);
      } else {
        render::Canvas canvas(scene.workspace, render::defaultScale(scene, width_), output_);
        render::paintScene(canvas, scene);
        canvas.finish();
      }
    } catch (const render::OutputFileError& e) {
      // An output file that cannot be written is a bad -o value (exit code 2), not a crash.
      throw InputError("--output", 0, 0, e.what());
    }
    std::cout << "wrote " << output_ << "\n";
    return kSuccess;
  }

 private:
  SceneOptions scene_;
  std::string output_;
  double width_ = 0;  // 0: the format's default
  std::string plan_;
  int panels_ = 12;
  double at_ = -1.0;
  render::AnimationOptions animation_;
};

}  // namespace

std::unique_ptr<Command> makeRenderCommand() {
  return std::make_unique<RenderCommand>();
}

}  // namespace mamp::cli
