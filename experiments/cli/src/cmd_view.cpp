// scx view RUN [RUN ...] [--port P]
// Serves the browser viewer (viewer/, bundled into share/scx/viewer beside bin/) and the run
// directories on http://127.0.0.1:P/ until interrupted. Several runs are shown side by side with one
// time slider and camera. A RUN that is a file is a recording (`scx explore --record`): it is shown
// through the folder recording_view.h makes of it (converted on first view, reused after). The server answers GET only, from the bundle and from the files directly
// inside each run directory (no path leaves them), one thread per connection, Connection: close.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "scx/core/error.h"
#include "scx/core/files.h"
#include "scx/experiments/recording_view.h"

namespace scx::experiments {
namespace {

namespace fs = std::filesystem;

struct ViewArgs {
  std::vector<std::string> runs;
  int port = 8080;
  std::string bundle;
};

// share/scx/viewer beside the executable's bin/ (the build tree and an installed tree alike).
std::string defaultBundle() {
  char exe[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n <= 0) return "";
  return (fs::path(std::string(exe, n)).parent_path().parent_path() / "share" / "scx" / "viewer").string();
}

const char* contentType(const std::string& path) {
  const std::string ext = core::fileExtension(path);
  if (ext == "html") return "text/html; charset=utf-8";
  if (ext == "js") return "text/javascript; charset=utf-8";
  if (ext == "css") return "text/css; charset=utf-8";
  if (ext == "json") return "application/json";
  if (ext == "csv" || ext == "txt") return "text/plain; charset=utf-8";
  if (ext == "png") return "image/png";
  if (ext == "svg") return "image/svg+xml";
  return "application/octet-stream";
}

// The last component of a run's path ("out/a/" -> "a").
std::string runName(const std::string& run) {
  const fs::path p = fs::absolute(run).lexically_normal();
  return (p.has_filename() ? p.filename() : p.parent_path().filename()).string();
}

// A name inside one directory: no separators, no parent, no hidden files.
bool plainName(const std::string& name) {
  return !name.empty() && name[0] != '.' && name.find('/') == std::string::npos && name.find('\\') == std::string::npos;
}

class Server {
 public:
  Server(std::string bundle, std::vector<std::string> runs) : bundle_(std::move(bundle)), runs_(std::move(runs)) {}

  void serve(int client) const {
    std::string request;
    char buffer[4096];
    while (request.find("\r\n\r\n") == std::string::npos && request.size() < 65536) {
      const ssize_t n = ::recv(client, buffer, sizeof(buffer), 0);
      if (n <= 0) break;
      request.append(buffer, n);
    }
    const size_t line_end = request.find("\r\n");
    const std::string line = request.substr(0, line_end);
    const size_t sp1 = line.find(' '), sp2 = line.rfind(' ');
    if (sp1 == std::string::npos || sp2 <= sp1) return respond(client, 400, "text/plain", "bad request\n");
    const std::string method = line.substr(0, sp1);
    std::string target = line.substr(sp1 + 1, sp2 - sp1 - 1);
    if (method != "GET" && method != "HEAD") return respond(client, 405, "text/plain", "GET only\n");
    target = target.substr(0, target.find_first_of("?#"));
    if (target == "/runs.json") return respond(client, 200, "application/json", runsJson(), method == "HEAD");
    const std::string file = resolve(target);
    std::string body;
    try {
      if (file.empty() || !fs::is_regular_file(file)) return respond(client, 404, "text/plain", "not found\n");
      body = core::readText(file);
    } catch (const std::exception&) {
      return respond(client, 404, "text/plain", "not found\n");
    }
    respond(client, 200, contentType(file), body, method == "HEAD");
  }

 private:
  // Each run's name, URL and files (read now: the page asks only for files that exist).
  std::string runsJson() const {
    nlohmann::json list = nlohmann::json::array();
    for (size_t i = 0; i < runs_.size(); ++i) {
      std::vector<std::string> files;
      std::error_code ec;
      for (const auto& entry : fs::directory_iterator(runs_[i], ec))
        if (entry.is_regular_file()) files.push_back(entry.path().filename().string());
      std::sort(files.begin(), files.end());
      list.push_back({{"name", runName(runs_[i])},
                      {"path", runs_[i]},
                      {"url", "runs/" + std::to_string(i) + "/"},
                      {"files", files}});
    }
    return nlohmann::json{{"runs", list}}.dump();
  }

  // "/" and "/<bundle file or folder/file>" from the bundle; "/runs/<i>/<name>" from run i.
  std::string resolve(const std::string& target) const {
    if (target.empty() || target[0] != '/' || target.find("..") != std::string::npos) return "";
    if (target == "/") return bundle_ + "/index.html";
    if (target.rfind("/runs/", 0) == 0) {
      const std::string rest = target.substr(6);
      const size_t slash = rest.find('/');
      if (slash == std::string::npos || slash == 0) return "";
      const std::string index = rest.substr(0, slash), name = rest.substr(slash + 1);
      if (index.find_first_not_of("0123456789") != std::string::npos || !plainName(name)) return "";
      const size_t i = std::stoul(index);
      return i < runs_.size() ? runs_[i] + "/" + name : "";
    }
    return bundle_ + target;
  }

  static void respond(int client, int status, const std::string& type, const std::string& body, bool head = false) {
    const char* reason = status == 200   ? "OK"
                         : status == 404 ? "Not Found"
                         : status == 405 ? "Method Not Allowed"
                                         : "Bad Request";
    std::string out = "HTTP/1.1 " + std::to_string(status) + " " + reason + "\r\nContent-Type: " + type +
                      "\r\nContent-Length: " + std::to_string(body.size()) +
                      "\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n";
    if (!head) out += body;
    for (size_t sent = 0; sent < out.size();) {
      const ssize_t n = ::send(client, out.data() + sent, out.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) return;
      sent += n;
    }
  }

  std::string bundle_;
  std::vector<std::string> runs_;
};

void runView(const ViewArgs& args) {
  const std::string bundle = args.bundle.empty() ? defaultBundle() : args.bundle;
  if (!fs::is_regular_file(bundle + "/index.html"))
    throw Error("--bundle: " + bundle + "/index.html not found (build the `scx_viewer` target, or install)");
  if (args.port < 0 || args.port > 65535) throw Error("--port: must be in [0, 65535]");
  std::vector<std::string> runs;
  for (const auto& run : args.runs) {
    if (fs::is_regular_file(run)) {
      std::cout << "scx view: " << run << " is a recording: replaying it into " << run << ".view/ unless done"
                << std::endl;
      runs.push_back(recordingViewFolder(run));
      continue;
    }
    if (!fs::is_regular_file(run + "/summary.json"))
      throw Error(run + ": not a run directory (no summary.json; `scx explore --out DIR` writes one)");
    runs.push_back(run);
  }

  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listener < 0) throw Error(std::string("cannot open a socket: ") + std::strerror(errno));
  const int yes = 1;
  ::setsockopt(listener, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // this machine only
  address.sin_port = htons(static_cast<uint16_t>(args.port));
  if (::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0 || ::listen(listener, 64) != 0)
    throw Error("--port: cannot listen on 127.0.0.1:" + std::to_string(args.port) + ": " + std::strerror(errno));
  socklen_t length = sizeof(address);
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length);
  std::cout << "scx view: serving " << runs.size() << " run(s) on http://127.0.0.1:" << ntohs(address.sin_port)
            << "/ (Ctrl-C stops)" << std::endl;

  const auto server = std::make_shared<const Server>(bundle, runs);
  for (;;) {
    const int client = ::accept(listener, nullptr, nullptr);
    if (client < 0) {
      if (errno == EINTR) continue;
      throw Error(std::string("accept failed: ") + std::strerror(errno));
    }
    timeval timeout{10, 0};  // a connection that sends no request does not hold its thread forever
    ::setsockopt(client, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
    std::thread([server, client] {
      server->serve(client);
      ::close(client);
    }).detach();
  }
}

}  // namespace

void addViewCommand(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand("view", "serve the browser viewer of runs on 127.0.0.1 (several: side by side)");
  cmd->add_option("runs", args->runs, "run directories (`scx explore --out DIR`) or recordings (`--record FILE`)")
      ->required()
      ->check(CLI::ExistingPath);
  cmd->add_option("--port", args->port, "TCP port on 127.0.0.1 (0: any free one)")->capture_default_str();
  cmd->add_option("--bundle", args->bundle, "the viewer's bundle (default: share/scx/viewer beside bin/)");
  cmd->callback([args] { runView(*args); });
}

}  // namespace scx::experiments
