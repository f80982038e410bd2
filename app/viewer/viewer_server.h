// The viewer's HTTP server (cpp-httplib): serves the page and a small JSON API over a
// ViewerSession (docs/viewer.md). httplib stays out of this header.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "viewer/viewer_session.h"

namespace httplib {
class Server;
}

namespace mamp::viewer {

class ViewerServer {
 public:
  explicit ViewerServer(ViewerSession& session);
  ~ViewerServer();
  ViewerServer(const ViewerServer&) = delete;
  ViewerServer& operator=(const ViewerServer&) = delete;

  /// Binds to host:port (port 0: any free port) and returns the port; an InputError naming
  /// --host/--port when it cannot.
  int bind(const std::string& host, int port);
  /// Answers requests until stop() is called (from another thread).
  void serve();
  /// Ends serve(), whether it has started answering yet or not; returns once it has.
  void stop();
  /// True once serve() answers requests.
  bool serving() const;

 private:
  void addRoutes();

  ViewerSession& session_;
  std::unique_ptr<httplib::Server> server_;
  std::atomic<bool> stopRequested_{false};
  std::atomic<bool> inServe_{false};
  int listening_ = -1;  // the listening socket, once bound
  static constexpr int kListenBacklog = 256;
};

}  // namespace mamp::viewer
