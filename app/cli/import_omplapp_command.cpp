// `mamp import-omplapp PROBLEM.cfg -o scene.yaml [--check-path PROBLEM.path]` and
// `mamp import-omplapp DIR -o OUTDIR`: OMPL.app planar problems (world and robot meshes)
// converted to scenes, OMPL.app's solution paths replayed in them (docs/benchmarks.md, "OMPL.app
// problems").
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "cli/output_checks.h"
#include "import/omplapp_folder.h"
#include "import/omplapp_import.h"
#include "import/omplapp_path.h"
#include "mamp/core/input_error.h"

namespace mamp::cli {

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kViolationsShown = 20;

class ImportOmplAppCommand : public Command {
 public:
  std::string name() const override { return "import-omplapp"; }
  std::string summary() const override {
    return "Convert OMPL.app planar problems (.cfg with world and robot meshes, or a folder of "
           "them) to scenes, and replay OMPL.app's solution paths in them";
  }
  void configure(CLI::App& app) override {
    app.add_option("input", input_,
                   "An OMPL.app problem (.cfg; its meshes are read from its folder), or a folder "
                   "of them")
        ->required();
    app.add_option("-o,--output", output_,
                   "The scene file to write (YAML); for a folder, the folder of scenes");
    app.add_option("--check-path", path_,
                   "Replay an OMPL.app solution path (.path, one 'x y theta' per line) in the "
                   "imported scene; exit 4 if a state collides or leaves the workspace");
  }

  int run() override {
    if (fs::is_directory(input_)) return runFolder();
    if (output_.empty() && path_.empty())
      throw InputError("-o", 0, 0, "give the scene file to write (-o scene.yaml) or --check-path");
    if (!output_.empty()) checkOutputFile(output_, "-o");
    const import::ImportResult result = output_.empty()
                                            ? import::convertOmplApp(input_, input_ + " (imported)")
                                            : import::importOmplApp(input_, output_);
    for (const auto& warning : result.warnings)
      std::cerr << input_ << (warning.line > 0 ? ":" + std::to_string(warning.line) : "")
                << ": warning: " << warning.text << "\n";
    printSummary(result);
    if (path_.empty()) return kSuccess;
    const import::PathReplay replay =
        import::replayPath(result.scene, result.problem.volume, import::readOmplAppPath(path_));
    std::cout << "replay    " << path_ << ": " << replay.summary() << "\n";
    for (std::size_t i = 0; i < replay.violations.size() && i < kViolationsShown; ++i)
      std::cout << "  " << replay.violations[i].describe() << "\n";
    if (replay.violations.size() > kViolationsShown)
      std::cout << "  ... and " << replay.violations.size() - kViolationsShown << " more\n";
    return replay.clear() ? kSuccess : kInvalidPlan;
  }

 private:
  int runFolder() {
    if (output_.empty()) throw InputError("-o", 0, 0, "give the folder to write the scenes to");
    if (!path_.empty())
      throw InputError("--check-path", 0, 0,
                       "replays one problem's path; a folder's paths (<stem>.path beside each "
                       ".cfg) are replayed without it");
    const import::FolderImport folder = import::importOmplAppFolder(input_, output_);
    for (const auto& row : folder.rows)
      for (const auto& message : row.messages) std::cerr << message << "\n";
    std::cout << folder.table();
    return folder.exitCode();
  }

  void printSummary(const import::ImportResult& result) const {
    const Scene& scene = result.scene;
    std::size_t vertices = 0;
    for (const auto& obstacle : scene.obstacles) vertices += obstacle.polygon.size();
    const MovableObject& robot = scene.objects.front();
    std::cout << "imported  " << scene.name << " from " << input_ << "\n"
              << "world     " << result.worldTriangles << " triangles, footprint area "
              << result.worldArea << "\n"
              << "obstacles " << scene.obstacles.size() << " (" << vertices << " vertices)\n"
              << "robot     " << robot.name << ": " << result.robotTriangles << " triangles, "
              << robot.polygon.size() << " vertices, area " << std::abs(signedArea(robot.polygon))
              << ", centre (vertex mean) " << result.robotCenter.x() << ", "
              << result.robotCenter.y() << "\n";
    if (!output_.empty()) std::cout << "wrote     " << output_ << "\n";
  }

  std::string input_;
  std::string output_;
  std::string path_;
};

}  // namespace

std::unique_ptr<Command> makeImportOmplAppCommand() {
  return std::make_unique<ImportOmplAppCommand>();
}

}  // namespace mamp::cli
