// SPDX-License-Identifier: GPL-3.0-or-later
#include "server/server.hpp"

#include <pthread.h>
#include <unistd.h>
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

#include <httplib.h>

#include "server/web_root.hpp"

namespace smoothsketch::server {

namespace {
// Bounds the pipeline runs in flight; a request that finds no slot is answered 503 at once
// rather than queued, so a burst cannot pile up work (the page retries superseding requests).
class Slots {
 public:
  explicit Slots(int n) : capacity_(n), free_(n) {}
  bool try_take() {
    std::lock_guard lock(m_);
    if (free_ == 0) return false;
    --free_;
    peak_ = std::max(peak_, capacity_ - free_);
    return true;
  }
  int peak() {
    std::lock_guard lock(m_);
    return peak_;
  }
  int in_use() {
    std::lock_guard lock(m_);
    return capacity_ - free_;
  }
  void give_back() {
    std::lock_guard lock(m_);
    ++free_;
  }

 private:
  std::mutex m_;
  int capacity_, free_, peak_ = 0;
};

// A page tags its requests with session=<id>&seq=<n>; a newer seq from the same session
// cancels the older runs (the page has aborted them), freeing their slots at the pipeline's
// next check.
class Sessions {
 public:
  std::function<bool()> enter(const httplib::Request& req) {
    const std::string session = req.get_param_value("session");
    long long seq = 0;
    try {
      seq = std::stoll(req.get_param_value("seq"));
    } catch (const std::exception&) {
      return {};
    }
    if (session.empty() || session.size() > 64) return {};
    std::lock_guard lock(m_);
    if (latest_.size() > 4096) latest_.clear();  // bounded; a forgotten page only loses cancelling
    long long& l = latest_[session];
    l = std::max(l, seq);
    return [this, session, seq] {
      std::lock_guard lock(m_);
      auto it = latest_.find(session);
      return it != latest_.end() && it->second > seq;
    };
  }

 private:
  std::mutex m_;
  std::map<std::string, long long> latest_;
};

void send(httplib::Response& res, const Reply& r) {
  res.status = r.status;
  for (const auto& [k, v] : r.headers) res.set_header(k, v);
  if (!r.then) return res.set_content(r.body, r.content_type);
  // Two lines: the first goes out before the second is computed.
  res.set_chunked_content_provider(
      r.content_type, [first = r.body + "\n", then = r.then](size_t, httplib::DataSink& sink) {
        sink.write(first.data(), first.size());
        std::string second;
        try {
          second = then() + "\n";
        } catch (const std::exception&) {
          second = "{\"fit\":null}\n";  // the figures are for people: omit rather than fail
        }
        sink.write(second.data(), second.size());
        sink.done();
        return true;
      });
}

const char* kFallbackPage =
    "<!doctype html><meta charset=utf-8><title>smoothsketch</title>"
    "<p>The web app was not built (apps/web needs npm at build time). The API works: "
    "POST a sketch to <code>/api/mesh</code>.</p>";

// Names the limit and what to do, so a page or a script can tell its user.
Reply too_large_reply(size_t max_body) {
  const double mib = static_cast<double>(max_body) / (1 << 20);
  char limit[64];
  std::snprintf(limit, sizeof limit, "%.3g MiB", mib);
  return error_reply(413, "too_large",
                     std::string("the drawing is larger than this server accepts (") + limit + ")",
                     -1, -1, {},
                     "draw with fewer points (long strokes can be simplified), or start the "
                     "server with a larger --max-body-mb");
}

// Waits for SIGINT/SIGTERM on its own thread and stops the server (no signal-handler state).
std::thread stop_on_signal(httplib::Server& svr) {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);  // inherited by the server's worker threads
  return std::thread([&svr, set] {
    int sig = 0;
    sigwait(&set, &sig);
    svr.stop();
  });
}

// What the handlers share while the server runs. Meshing is the expensive work and gets
// max_concurrent slots; completion and sketch reading take milliseconds and get their own
// (bounded) pool, so the overlay never waits for a mesh.
struct ServerState {
  explicit ServerState(const ServerOptions& o)
      : mesh_slots(o.max_concurrent),
        light_slots(std::max(4, 2 * o.max_concurrent)),
        max_body(o.max_body_bytes) {}
  Slots mesh_slots;
  Slots light_slots;
  Sessions sessions;
  const size_t max_body;
};

// Body size, worker threads, connection timeouts and MIME types.
void configure_transport(httplib::Server& svr, const ServerOptions& o) {
  svr.set_payload_max_length(o.max_body_bytes);
  // Idle keep-alive connections each hold a worker thread: keep them short, and keep more
  // workers than pipeline slots so a page's static files never wait behind meshing.
  const size_t workers = std::max<size_t>(16, 4 * static_cast<size_t>(o.max_concurrent));
  svr.new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
  svr.set_keep_alive_timeout(2);
  // httplib's default also sets SO_REUSEPORT, which lets a second server share a busy port.
  svr.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  svr.set_read_timeout(10);
  svr.set_write_timeout(30);
  // httplib brotli-compresses exact "application/javascript" / "application/json" per request
  // (seconds of CPU for three.js); a charset parameter avoids that.
  svr.set_file_extension_and_mimetype_mapping("js", "application/javascript; charset=utf-8");
  svr.set_file_extension_and_mimetype_mapping("mjs", "application/javascript; charset=utf-8");
  svr.set_file_extension_and_mimetype_mapping("json", "application/json; charset=utf-8");
  svr.set_file_extension_and_mimetype_mapping("map", "application/json; charset=utf-8");
}

// Handlers read the body themselves: httplib would otherwise parse form-encoded bodies into
// the query parameters and cap them at 8 KiB, and answer a multipart body 500.
using ApiCall = std::function<Reply(const httplib::Request&, const std::string& body,
                                    std::function<bool()> cancelled)>;

// An API call behind the body reader, the session's cancelling and one of `slots`.
httplib::Server::HandlerWithContentReader api_handler(ServerState& state, Slots& slots,
                                                      ApiCall api) {
  return [&state, &slots, api](const httplib::Request& req, httplib::Response& res,
                               const httplib::ContentReader& reader) {
    std::string body;
    if (req.is_multipart_form_data()) {
      reader([](const httplib::MultipartFormData&) { return true; },
             [](const char*, size_t) { return true; });
      return send(res, error_reply(415, "unsupported_media_type",
                                   "multipart form uploads are not read", -1, -1, {},
                                   "send the drawing itself as the body, with Content-Type: "
                                   "application/json or image/svg+xml"));
    }
    const bool complete = reader([&](const char* data, size_t n) {
      if (body.size() + n > state.max_body) return false;
      body.append(data, n);
      return true;
    });
    if (!complete) return send(res, too_large_reply(state.max_body));
    const std::function<bool()> superseded = state.sessions.enter(req);  // before the slot check
    if (!slots.try_take()) {
      res.set_header("Retry-After", "1");
      return send(res,
                  error_reply(503, "busy", "the server is busy with other drawings; try again"));
    }
    struct Release {
      Slots& s;
      ~Release() { s.give_back(); }
    } release{slots};
    Reply reply = api(req, body, superseded);
    if (reply.status != 200 && superseded && superseded())
      reply = error_reply(409, "superseded",
                          "a newer drawing from the same page replaced this request");
    send(res, reply);
  };
}

// POST /api/mesh, /api/complete and /api/sketch.
void add_api_routes(httplib::Server& svr, ServerState& state, const ApiLimits& limits) {
  svr.Post("/api/mesh", api_handler(state, state.mesh_slots,
                                    [limits](const httplib::Request& r, const std::string& body,
                                             std::function<bool()> cancelled) {
                                      return api_mesh(body, r.get_header_value("Content-Type"),
                                                      r.params, limits, std::move(cancelled));
                                    }));
  svr.Post("/api/complete", api_handler(state, state.light_slots,
                                        [limits](const httplib::Request& r, const std::string& body,
                                                 std::function<bool()> cancelled) {
                                          return api_complete(
                                              body, r.get_header_value("Content-Type"), r.params,
                                              limits, std::move(cancelled));
                                        }));
  svr.Post("/api/sketch", api_handler(state, state.light_slots,
                                      [](const httplib::Request& r, const std::string& body,
                                         std::function<bool()>) {
                                        return api_sketch(body, r.get_header_value("Content-Type"));
                                      }));
}

// GET /api/health: the version, the limits and the slots in use.
void add_health_route(httplib::Server& svr, ServerState& state, const ServerOptions& o) {
  svr.Get("/api/health", [&state, &o](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string("{\"ok\":true,\"version\":\"") + SMOOTHSKETCH_VERSION +
                        "\",\"max_body_bytes\":" + std::to_string(o.max_body_bytes) +
                        ",\"max_concurrent\":" + std::to_string(o.max_concurrent) +
                        ",\"in_flight\":" + std::to_string(state.mesh_slots.in_use()) +
                        ",\"peak_in_flight\":" + std::to_string(state.mesh_slots.peak()) +
                        ",\"complete_in_flight\":" + std::to_string(state.light_slots.in_use()) +
                        ",\"complete_peak_in_flight\":" + std::to_string(state.light_slots.peak()) +
                        "}",
                    "application/json; charset=utf-8");
  });
}

// The web app from `root`, or a page saying it was not built when `root` is empty.
void serve_static_files(httplib::Server& svr, const std::string& root) {
  if (!root.empty()) {
    // Everything the page loads comes from here: no CDN, works offline.
    svr.set_mount_point(
        "/", root,
        {{"Cache-Control", "no-cache"},
         {"X-Content-Type-Options", "nosniff"},
         {"Content-Security-Policy",
          "default-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'"}});
  } else {
    svr.Get("/", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(kFallbackPage, "text/html");
    });
  }
}

// Errors httplib produces itself (413 payload too large, 404, 400) get a JSON body too, and an
// exception escaping a handler is a JSON 500.
void set_error_handlers(httplib::Server& svr, size_t max_body) {
  svr.set_error_handler(httplib::Server::HandlerWithResponse(
      [max_body](const httplib::Request& req, httplib::Response& res) {
        if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
        const Reply r = res.status == 413 ? too_large_reply(max_body)
                                          : error_reply(res.status, "http",
                                                        "HTTP error " + std::to_string(res.status));
        res.set_content(r.body, r.content_type);
        return httplib::Server::HandlerResponse::Handled;
      }));
  svr.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
        send(res, error_reply(500, "internal", "internal server error"));
      });
}

// Binds, prints the address and serves until the signal thread stops the server; then joins
// that thread. Returns the process exit code.
int listen_until_stopped(httplib::Server& svr, const ServerOptions& o, const std::string& root,
                         std::thread& signal_thread) {
  const int port =
      o.port == 0 ? svr.bind_to_any_port(o.host) : (svr.bind_to_port(o.host, o.port) ? o.port : -1);
  if (port <= 0) {
    std::cerr << "smoothsketch: cannot listen on " << o.host << ":" << o.port << "\n";
    kill(getpid(), SIGTERM);  // release the signal thread
    signal_thread.join();
    return 6;
  }
  std::cout << "smoothsketch: serving http://" << o.host << ":" << port << "/"
            << (root.empty() ? " (web app not built: API only)" : " (web app from " + root + ")")
            << std::endl;
  const bool ok = svr.listen_after_bind();
  pthread_kill(signal_thread.native_handle(), SIGTERM);
  signal_thread.join();
  return ok ? 0 : 1;
}
}  // namespace

int run_server(const ServerOptions& o, const std::string& argv0) {
  const std::string root = find_web_root(o.web_root, argv0);
  if (!o.web_root.empty() && root.empty()) {
    std::cerr << "smoothsketch: no index.html in --web-root '" << o.web_root << "'\n";
    return 6;
  }
  httplib::Server svr;
  std::thread signal_thread = stop_on_signal(svr);
  ServerState state(o);
  configure_transport(svr, o);
  add_api_routes(svr, state, o.limits);
  add_health_route(svr, state, o);
  serve_static_files(svr, root);
  set_error_handlers(svr, o.max_body_bytes);
  return listen_until_stopped(svr, o, root, signal_thread);
}

}  // namespace smoothsketch::server
