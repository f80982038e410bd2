// `mamp import-omplapp PROBLEM.cfg -o scene.yaml`: an OMPL.app planar problem (world and robot
// meshes) converted to a scene (docs/scene-format.md, "Importing OMPL.app planar problems").
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "import/omplapp_import.h"

namespace mamp::cli {

namespace {

class ImportOmplAppCommand : public Command {
 public:
  std::string name() const override { return "import-omplapp"; }
  std::string summary() const override {
    return "Convert an OMPL.app planar problem (.cfg with world and robot meshes) to a scene";
  }
  void configure(CLI::App& app) override {
    app.add_option("cfg", cfg_, "The OMPL.app problem (.cfg); its meshes are read from its folder")
        ->required();
    app.add_option("-o,--output", output_, "The scene file to write (YAML)")->required();
  }
  int run() override {
    const import::ImportResult result = import::importOmplApp(cfg_, output_);
    for (const auto& warning : result.warnings)
      std::cerr << cfg_ << ": warning: " << warning << "\n";
    const Scene& scene = result.scene;
    std::size_t vertices = 0;
    for (const auto& obstacle : scene.obstacles) vertices += obstacle.polygon.size();
    const MovableObject& robot = scene.objects.front();
    std::cout << "imported  " << scene.name << " from " << cfg_ << "\n"
              << "world     " << result.worldTriangles << " triangles, footprint area "
              << result.worldArea << "\n"
              << "obstacles " << scene.obstacles.size() << " (" << vertices << " vertices)\n"
              << "robot     " << robot.name << ": " << result.robotTriangles << " triangles, "
              << robot.polygon.size() << " vertices, area " << std::abs(signedArea(robot.polygon))
              << "\n"
              << "wrote     " << output_ << "\n";
    return kSuccess;
  }

 private:
  std::string cfg_;
  std::string output_;
};

}  // namespace

std::unique_ptr<Command> makeImportOmplAppCommand() {
  return std::make_unique<ImportOmplAppCommand>();
}

}  // namespace mamp::cli
