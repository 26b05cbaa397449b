#include "helix/view/server.h"

#include <fmt/format.h>
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "api.h"

namespace helix::view {

struct ViewServer::Impl {
  std::string host;
  int port = 0;
  std::string token = random_token();
  Session session;
  RenderLoop loop;
  httplib::Server http;
  std::unique_ptr<Api> api;
  // stop() may come before run() has begun to listen (another thread, a loaded machine):
  // httplib's stop() does nothing then and the listen that follows never returns. So
  // run() does not listen once a stop was asked, and stop() waits for a listen begun.
  std::atomic<bool> stopping{false}, entered_run{false}, left_run{false};

  explicit Impl(const ViewOptions& o) : host(o.host), session(o.scene, o.overrides) {}
};

ViewServer::ViewServer(const ViewOptions& options) : impl_(std::make_unique<Impl>(options)) {
  Impl& s = *impl_;
  WebAssets assets(options.web_folder.empty() ? web_folder() : options.web_folder);
  s.http.set_payload_max_length(1 << 20);  // edits and camera moves are small
  if (options.port < 0 || options.port > 65535) throw std::runtime_error(fmt::format("bad port {}", options.port));
  s.port = options.port == 0 ? s.http.bind_to_any_port(options.host) : options.port;
  if (options.port != 0 && !s.http.bind_to_port(options.host, options.port)) s.port = -1;
  if (s.port < 0)
    throw std::runtime_error(fmt::format("cannot listen on {}:{} (in use, or not an address of this machine)",
                                         options.host, options.port));
  s.api = std::make_unique<Api>(s.session, s.loop, AccessPolicy(s.token, s.port), std::move(assets));
  s.api->install(s.http);
  s.api->rerender();
}

ViewServer::~ViewServer() { stop(); }

int ViewServer::port() const { return impl_->port; }
const std::string& ViewServer::token() const { return impl_->token; }

std::string ViewServer::url() const {
  const std::string host = impl_->host == "0.0.0.0" ? "localhost" : impl_->host;
  return fmt::format("http://{}:{}/?token={}", host, impl_->port, impl_->token);
}

void ViewServer::run() {
  Impl& s = *impl_;
  s.entered_run = true;
  if (!s.stopping) s.http.listen_after_bind();
  s.left_run = true;
}

void ViewServer::stop() {
  Impl& s = *impl_;
  s.stopping = true;
  s.loop.stop();  // first: wakes the long polls, so that the server's threads can finish
  // A run() that saw no stop is listening, or about to: wait until httplib can stop it.
  if (s.entered_run)
    while (!s.http.is_running() && !s.left_run) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  s.http.stop();
}

int run_view(const ViewOptions& options, bool open_browser, const std::atomic<bool>* stop) {
  ViewServer server(options);
  std::printf("%s\n", server.url().c_str());
  std::fflush(stdout);
  if (open_browser) {
    // xdg-open picks the user's browser; the URL is ours (hex token), nothing to quote.
    const std::string command = "xdg-open '" + server.url() + "' >/dev/null 2>&1 &";
    if (std::system(command.c_str()) != 0) std::fprintf(stderr, "helix: warning: could not start a browser\n");
  }
  std::thread watcher([&] {
    while (!stop->load()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    server.stop();
  });
  server.run();
  watcher.join();
  std::fprintf(stderr, "helix: view stopped\n");
  return 0;
}

}  // namespace helix::view
