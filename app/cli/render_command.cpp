// `mamp render scene.yaml -o out.png|out.svg`: a picture of the scene in the paper's style.
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "cli/scene_options.h"
#include "render/scene_painter.h"

namespace mamp::cli {

namespace {

class RenderCommand : public Command {
 public:
  std::string name() const override { return "render"; }
  std::string summary() const override { return "Draw the scene to a PNG or SVG file"; }
  void configure(CLI::App& app) override {
    scene_.addTo(app);
    app.add_option("-o,--output", output_, "Output file (.png or .svg)")->required();
    app.add_option("--width", width_, "Approximate picture width in pixels")->check(CLI::Range(100, 10000));
  }
  int run() override {
    const Scene scene = scene_.load();
    render::Canvas canvas(scene.workspace, render::defaultScale(scene, width_), output_);
    render::paintScene(canvas, scene);
    canvas.finish();
    std::cout << "wrote " << output_ << "\n";
    return kSuccess;
  }

 private:
  SceneOptions scene_;
  std::string output_;
  double width_ = 1000;
};

}  // namespace

std::unique_ptr<Command> makeRenderCommand() { return std::make_unique<RenderCommand>(); }

}  // namespace mamp::cli
