// `mamp view scene.yaml`: the graphic simulator. Serves the viewer's page on a local port: the
// scene drawn as in the paper, goals set with the mouse, plans computed and played. With
// --export, writes the page with the scene and the plan inlined as one HTML file instead.
#include <fstream>
#include <iostream>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "cli/output_checks.h"
#include "cli/planning_options.h"
#include "cli/scene_options.h"
#include "mamp/core/input_error.h"
#include "viewer/static_page.h"
#include "viewer/viewer_server.h"
#include "viewer/viewer_session.h"

namespace mamp::cli {

namespace {

class ViewCommand : public Command {
 public:
  std::string name() const override { return "view"; }
  std::string summary() const override {
    return "Open the graphic simulator (a page served on a local port)";
  }
  void configure(CLI::App& app) override {
    scene_.addTo(app);
    planning_.addTo(app);
    app.add_option("--plan", planFile_, "Show this plan (mamp-plan/1) from the start");
    app.add_option("--host", host_, "Address to listen on")->capture_default_str();
    app.add_option("--port", port_, "Port to listen on (0: any free port)")->capture_default_str();
    app.add_option("--export", export_,
                   "Write the page with the scene and the plan inlined as one .html file (it "
                   "plays from file://, offline) instead of serving it");
  }

  int run() override {
    if (!export_.empty()) checkOutputFile(export_, "--export", {".html"});
    Scene scene = scene_.load();
    sequencing::PipelineConfig config = planning_.load(scene);
    viewer::ViewerSession session(std::move(scene), std::move(config));
    if (!planFile_.empty()) session.loadPlan(planFile_);
    if (!export_.empty()) return exportPage(session);
    viewer::ViewerServer server(session);
    const int port = server.bind(host_, port_);
    std::cout << "mamp viewer: open http://" << host_ << ":" << port << "/ (Ctrl-C stops it)"
              << std::endl;
    server.serve();
    return kSuccess;
  }

 private:
  int exportPage(const viewer::ViewerSession& session) const {
    const std::string page = viewer::staticPage(session.state());
    std::ofstream out(export_, std::ios::binary | std::ios::trunc);
    out << page;
    out.flush();
    if (!out) throw InputError(export_, 0, 0, "cannot write the page");
    std::cout << "wrote " << export_ << " (" << page.size() / 1024 << " KiB)\n";
    return kSuccess;
  }

  SceneOptions scene_;
  PlanningOptions planning_;
  std::string planFile_;
  std::string host_ = "127.0.0.1";
  int port_ = 8080;
  std::string export_;
};

}  // namespace

std::unique_ptr<Command> makeViewCommand() {
  return std::make_unique<ViewCommand>();
}

}  // namespace mamp::cli
