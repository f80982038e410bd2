#include "viewer/viewer_server.h"

#include <chrono>
#include <thread>

#include <httplib.h>

#include "mamp/core/input_error.h"
#include "viewer/viewer_assets.h"
#include "viewer/viewer_requests.h"

namespace mamp::viewer {

namespace {

using nlohmann::json;

const char* contentType(std::string_view name) {
  const auto ends = [&](std::string_view suffix) {
    return name.size() >= suffix.size() && name.substr(name.size() - suffix.size()) == suffix;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  return "application/octet-stream";
}

void sendJson(httplib::Response& response, const json& body, int status = 200) {
  response.status = status;
  response.set_content(body.dump(), "application/json");
}

// Bad requests get 400 with the InputError's text, a change while a plan is being computed 409;
// anything else is a bug (500).
template <typename Handler>
httplib::Server::Handler jsonRoute(Handler handler) {
  return [handler](const httplib::Request& request, httplib::Response& response) {
    try {
      sendJson(response, handler(parseRequestBody(request.body)));
    } catch (const InputError& e) {
      sendJson(response, {{"error", e.what()}}, 400);
    } catch (const SessionBusy& e) {
      sendJson(response, {{"error", e.what()}}, 409);
    } catch (const std::exception& e) {
      sendJson(response, {{"error", std::string("internal error: ") + e.what()}}, 500);
    }
  };
}

}  // namespace

ViewerServer::ViewerServer(ViewerSession& session)
    : session_(session), server_(std::make_unique<httplib::Server>()) {
  // httplib's default also sets SO_REUSEPORT, which lets a second viewer share a busy port
  // silently; SO_REUSEADDR alone still allows a quick restart.
  server_->set_socket_options([this](socket_t socket) {
    const int yes = 1;
    setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
    listening_ = socket;
  });
  server_->set_payload_max_length(kMaxRequestBytes);  // larger bodies: 413, unread
  addRoutes();
}

ViewerServer::~ViewerServer() = default;

void ViewerServer::addRoutes() {
  for (const Asset& asset : viewerAssets()) {
    const std::string path =
        asset.name == "index.html" ? std::string("/") : "/" + std::string(asset.name);
    server_->Get(path, [asset](const httplib::Request&, httplib::Response& response) {
      response.set_content(std::string(asset.content), contentType(asset.name));
    });
  }
  // Browsers ask for an icon; there is none, and a 404 would be a console error.
  server_->Get("/favicon.ico",
               [](const httplib::Request&, httplib::Response& response) { response.status = 204; });
  server_->Get("/api/state", jsonRoute([this](const json&) { return session_.state(); }));
  server_->Put("/api/goals",
               jsonRoute([this](const json& body) { return session_.setGoals(body); }));
  server_->Post("/api/plan", jsonRoute([this](const json& body) { return session_.plan(body); }));
  server_->Get("/api/scene.yaml", [this](const httplib::Request&, httplib::Response& response) {
    response.set_header("Content-Disposition", "attachment; filename=\"scene.yaml\"");
    response.set_content(session_.sceneYaml(), "application/yaml");
  });
}

int ViewerServer::bind(const std::string& host, int port) {
  if (port < 0 || port > 65535)
    throw InputError("--port", 0, 0, std::to_string(port) + " is not a port number (0-65535)");
  const int bound = port == 0 ? server_->bind_to_any_port(host.c_str())
                              : (server_->bind_to_port(host.c_str(), port) ? port : -1);
  if (bound <= 0)
    throw InputError("--host/--port", 0, 0,
                     "cannot listen on " + host + ":" + std::to_string(port) +
                         " (address in use, or not an address of this machine)");
  // httplib 0.11 listens with a backlog of 5: a burst of connections (a page's requests, a
  // script's) overflows it and waits for TCP's one-second SYN retries. Listening again on the
  // same socket raises the backlog.
  if (listening_ >= 0) ::listen(listening_, kListenBacklog);
  return bound;
}

void ViewerServer::serve() {
  inServe_ = true;
  if (!stopRequested_) server_->listen_after_bind();
  inServe_ = false;
}

// httplib's stop() does nothing before listening starts, so keep asking until serve() is done.
void ViewerServer::stop() {
  stopRequested_ = true;
  while (inServe_) {
    server_->stop();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

bool ViewerServer::serving() const {
  return server_->is_running();
}

}  // namespace mamp::viewer
