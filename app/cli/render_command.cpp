// `mamp render scene.yaml -o out.png|out.svg`: a picture of the scene in the paper's style.
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "cli/scene_options.h"
#include "mamp/core/input_error.h"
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
    // The canvas throws std::runtime_error, naming the path, when the output file cannot be
    // created or written: that is a bad -o value (exit code 2), not an internal error.
    const auto badOutput = [](const std::runtime_error& e) {
      return InputError("--output", 0, 0, e.what());
    };
    std::optional<render::Canvas> canvas;
    try {
      canvas.emplace(scene.workspace, render::defaultScale(scene, width_), output_);
    } catch (const std::runtime_error& e) {
      throw badOutput(e);
    }
    render::paintScene(*canvas, scene);
    try {
      canvas->finish();
    } catch (const std::runtime_error& e) {
      throw badOutput(e);
    }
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
