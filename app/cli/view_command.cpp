// `mamp view scene.yaml`: the graphic simulator. Serves the viewer's page on a local port: the
// scene drawn as in the paper, goals set with the mouse, plans computed and played.
#include <iostream>

#include "cli/command.h"
#include "cli/exit_codes.h"
#include "cli/planning_options.h"
#include "cli/scene_options.h"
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
  }

  int run() override {
    Scene scene = scene_.load();
    sequencing::PipelineConfig config = planning_.load(scene);
    viewer::ViewerSession session(std::move(scene), std::move(config));
    if (!planFile_.empty()) session.loadPlan(planFile_);
    viewer::ViewerServer server(session);
    const int port = server.bind(host_, port_);
    std::cout << "mamp viewer: open http://" << host_ << ":" << port << "/ (Ctrl-C stops it)"
              << std::endl;
    server.serve();
    return kSuccess;
  }

 private:
  SceneOptions scene_;
  PlanningOptions planning_;
  std::string planFile_;
  std::string host_ = "127.0.0.1";
  int port_ = 8080;
};

}  // namespace

std::unique_ptr<Command> makeViewCommand() {
  return std::make_unique<ViewCommand>();
}

}  // namespace mamp::cli
