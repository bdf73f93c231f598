#include "hairgan/viewer/headless_browser.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <thread>

#include "hairgan/core/errors.h"

namespace hairgan {

namespace {

using Clock = std::chrono::steady_clock;

// The flags of a quiet, offline headless Chromium: SwiftShader WebGL (no GPU needed), no sandbox
// (containers), and no background service that would try to reach Google (the machines running
// the tests have no internet).
std::vector<std::string> ChromiumArguments(const std::string& chromium,
                                           const std::string& profile) {
  return {chromium,
          "--headless=new",
          "--no-sandbox",
          "--use-angle=swiftshader",
          "--enable-unsafe-swiftshader",
          "--disable-background-networking",
          "--disable-component-update",
          "--disable-sync",
          "--disable-default-apps",
          "--disable-extensions",
          "--disable-domain-reliability",
          "--disable-client-side-phishing-detection",
          "--disable-breakpad",
          "--disable-features=Translate,MediaRouter,OptimizationHints,AutofillServerCommunication",
          "--no-first-run",
          "--no-default-browser-check",
          "--mute-audio",
          "--hide-scrollbars",
          "--user-data-dir=" + profile,
          "--remote-debugging-pipe",
          "about:blank"};
}

void WriteAll(int fd, const std::string& data) {
  size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = write(fd, data.data() + done, data.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error("chromium: cannot write to its pipe: " + std::string(strerror(errno)));
    done += static_cast<size_t>(n);
  }
}

bool Truthy(const nlohmann::json& v) {
  if (v.is_null()) return false;
  if (v.is_boolean()) return v.get<bool>();
  if (v.is_number()) return v.get<double>() != 0;
  if (v.is_string()) return !v.get<std::string>().empty();
  return true;
}

}  // namespace

HeadlessBrowser::HeadlessBrowser(const std::string& chromium, double timeout_seconds)
    : timeout_seconds_(timeout_seconds) {
  signal(SIGPIPE, SIG_IGN);  // a dead browser shows as a failed write, not a killed test
  char profile[] = "/tmp/hairgan_chromium_XXXXXX";
  if (!mkdtemp(profile)) throw Error("cannot create a Chromium profile folder in /tmp");
  profile_dir_ = profile;
  int to[2], from[2];  // to: commands (browser fd 3); from: replies (browser fd 4)
  if (pipe2(to, O_CLOEXEC) != 0 || pipe2(from, O_CLOEXEC) != 0)
    throw Error("cannot create pipes for Chromium");
  const std::vector<std::string> args = ChromiumArguments(chromium, profile_dir_);
  pid_ = fork();
  if (pid_ < 0) throw Error("cannot fork for Chromium");
  if (pid_ == 0) {
    // Child: the pipe ends onto fds 3 and 4 (via high numbers, in case they are 3 or 4 already).
    const int read_end = fcntl(to[0], F_DUPFD, 10), write_end = fcntl(from[1], F_DUPFD, 10);
    dup2(read_end, 3);
    dup2(write_end, 4);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);  // Chromium's own log lines (D-Bus, GPU probing) are not the page's problems
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(to[0]);
  close(from[1]);
  to_browser_ = to[1];
  from_browser_ = from[0];

  const nlohmann::json targets = Call("Target.getTargets", nlohmann::json::object(), false);
  std::string target;
  for (const auto& t : targets["targetInfos"])
    if (t["type"] == "page") target = t["targetId"];
  if (target.empty())
    target = Call("Target.createTarget", {{"url", "about:blank"}}, false)["targetId"];
  session_ =
      Call("Target.attachToTarget", {{"targetId", target}, {"flatten", true}}, false)["sessionId"];
  Call("Page.enable");
  Call("Runtime.enable");
  Call("Log.enable");
}

HeadlessBrowser::~HeadlessBrowser() {
  if (pid_ > 0) {
    try {
      timeout_seconds_ = 5;
      Call("Browser.close", nlohmann::json::object(), false);
    } catch (const std::exception&) {
    }
    const auto deadline = Clock::now() + std::chrono::seconds(5);
    int status = 0;
    while (waitpid(pid_, &status, WNOHANG) == 0) {
      if (Clock::now() > deadline) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  if (to_browser_ >= 0) close(to_browser_);
  if (from_browser_ >= 0) close(from_browser_);
  std::error_code ignored;
  if (!profile_dir_.empty()) std::filesystem::remove_all(profile_dir_, ignored);
}

nlohmann::json HeadlessBrowser::ReadMessage(Clock::time_point deadline) {
  for (;;) {
    const size_t end = buffer_.find('\0');
    if (end != std::string::npos) {
      const std::string text = buffer_.substr(0, end);
      buffer_.erase(0, end + 1);
      return nlohmann::json::parse(text);
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0)
      throw Error("chromium did not answer within " + std::to_string(timeout_seconds_) + " s");
    pollfd p{from_browser_, POLLIN, 0};
    const int ready = poll(&p, 1, static_cast<int>(left.count()));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;
    char chunk[65536];
    const ssize_t n = read(from_browser_, chunk, sizeof(chunk));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw Error("chromium exited (is the chromium package installed?)");
    buffer_.append(chunk, static_cast<size_t>(n));
  }
}

void HeadlessBrowser::Handle(const nlohmann::json& message) {
  const std::string method = message.value("method", "");
  const nlohmann::json& params = message.contains("params") ? message["params"] : message;
  if (method == "Page.loadEventFired") {
    loaded_ = true;
  } else if (method == "Runtime.consoleAPICalled") {
    const std::string type = params.value("type", "");
    if (type == "error" || type == "warning" || type == "assert") {
      std::string text = "console." + type + ":";
      for (const auto& arg : params["args"])
        text += " " + (arg.contains("value") ? arg["value"].dump() : arg.value("description", ""));
      problems_.push_back(text);
    }
  } else if (method == "Runtime.exceptionThrown") {
    const auto& details = params["exceptionDetails"];
    std::string text = details.value("text", "exception");
    if (details.contains("exception")) text += " " + details["exception"].value("description", "");
    problems_.push_back("exception: " + text);
  } else if (method == "Log.entryAdded") {
    const auto& entry = params["entry"];
    const std::string level = entry.value("level", "");
    if (level == "error" || level == "warning")
      problems_.push_back("log " + level + " (" + entry.value("source", "") +
                          "): " + entry.value("text", ""));
  } else if (method == "Inspector.targetCrashed") {
    problems_.push_back("the page crashed");
    throw Error("chromium: the page crashed");
  }
}

nlohmann::json HeadlessBrowser::Call(const std::string& method, const nlohmann::json& params,
                                     bool in_session) {
  const int id = next_id_++;
  nlohmann::json message = {{"id", id}, {"method", method}, {"params", params}};
  if (in_session) message["sessionId"] = session_;
  WriteAll(to_browser_, message.dump() + std::string(1, '\0'));
  const auto deadline =
      Clock::now() + std::chrono::milliseconds(static_cast<int64_t>(timeout_seconds_ * 1000));
  for (;;) {
    const nlohmann::json reply = ReadMessage(deadline);
    if (reply.contains("id") && reply["id"] == id) {
      if (reply.contains("error"))
        throw Error("chromium: " + method + ": " + reply["error"].value("message", "error"));
      return reply.value("result", nlohmann::json::object());
    }
    Handle(reply);
  }
}

void HeadlessBrowser::SetViewport(int width, int height) {
  Call("Emulation.setDeviceMetricsOverride",
       {{"width", width}, {"height", height}, {"deviceScaleFactor", 1}, {"mobile", false}});
}

void HeadlessBrowser::Navigate(const std::string& url) {
  loaded_ = false;
  const nlohmann::json result = Call("Page.navigate", {{"url", url}});
  if (result.contains("errorText"))
    throw Error("chromium: cannot load " + url + ": " + result["errorText"].get<std::string>());
  const auto deadline =
      Clock::now() + std::chrono::milliseconds(static_cast<int64_t>(timeout_seconds_ * 1000));
  while (!loaded_) Handle(ReadMessage(deadline));
}

nlohmann::json HeadlessBrowser::Evaluate(const std::string& expression) {
  const nlohmann::json result =
      Call("Runtime.evaluate",
           {{"expression", expression}, {"awaitPromise", true}, {"returnByValue", true}});
  if (result.contains("exceptionDetails")) {
    const auto& details = result["exceptionDetails"];
    std::string text = details.value("text", "exception");
    if (details.contains("exception")) text += " " + details["exception"].value("description", "");
    throw Error("chromium: evaluating '" + expression + "': " + text);
  }
  const auto& value = result["result"];
  return value.contains("value") ? value["value"] : nlohmann::json();
}

nlohmann::json HeadlessBrowser::WaitFor(const std::string& expression, const std::string& what) {
  const auto deadline =
      Clock::now() + std::chrono::milliseconds(static_cast<int64_t>(timeout_seconds_ * 1000));
  for (;;) {
    const nlohmann::json value = Evaluate(expression);
    if (Truthy(value)) return value;
    if (Clock::now() > deadline)
      throw Error("chromium: " + what + " did not happen within " +
                  std::to_string(timeout_seconds_) + " s");
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

void HeadlessBrowser::Drag(double x0, double y0, double x1, double y1, int steps, bool shift) {
  auto mouse = [&](const char* type, double x, double y, int buttons) {
    Call("Input.dispatchMouseEvent", {{"type", type},
                                      {"x", x},
                                      {"y", y},
                                      {"button", "left"},
                                      {"buttons", buttons},
                                      {"modifiers", shift ? 8 : 0},
                                      {"clickCount", 1}});
  };
  mouse("mouseMoved", x0, y0, 0);
  mouse("mousePressed", x0, y0, 1);
  for (int i = 1; i <= steps; ++i) {
    const double t = double(i) / steps;
    mouse("mouseMoved", x0 + t * (x1 - x0), y0 + t * (y1 - y0), 1);
  }
  mouse("mouseReleased", x1, y1, 0);
}

void HeadlessBrowser::Wheel(double x, double y, double delta_y) {
  Call("Input.dispatchMouseEvent",
       {{"type", "mouseWheel"}, {"x", x}, {"y", y}, {"deltaX", 0}, {"deltaY", delta_y}});
}

void HeadlessBrowser::PressKey(const std::string& key) {
  Call("Input.dispatchKeyEvent", {{"type", "keyDown"}, {"key", key}, {"text", key}});
  Call("Input.dispatchKeyEvent", {{"type", "keyUp"}, {"key", key}});
}

std::vector<uint8_t> HeadlessBrowser::Screenshot() {
  const nlohmann::json result = Call("Page.captureScreenshot", {{"format", "png"}});
  return DecodeBase64(result["data"].get<std::string>());
}

std::vector<std::string> HeadlessBrowser::TakeProblems() {
  std::vector<std::string> out;
  out.swap(problems_);
  return out;
}

std::vector<uint8_t> DecodeBase64(const std::string& text) {
  std::vector<uint8_t> out;
  uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z')
      v = c - 'A';
    else if (c >= 'a' && c <= 'z')
      v = c - 'a' + 26;
    else if (c >= '0' && c <= '9')
      v = c - '0' + 52;
    else if (c == '+')
      v = 62;
    else if (c == '/')
      v = 63;
    else if (c == '=' || c == '\n' || c == '\r' || c == ' ')
      continue;
    else
      throw Error("base64: unexpected character");
    bits = bits << 6 | static_cast<uint32_t>(v);
    if (++count == 4) {
      out.push_back(static_cast<uint8_t>(bits >> 16));
      out.push_back(static_cast<uint8_t>(bits >> 8));
      out.push_back(static_cast<uint8_t>(bits));
      bits = 0;
      count = 0;
    }
  }
  if (count == 2) out.push_back(static_cast<uint8_t>(bits >> 4));
  if (count == 3) {
    out.push_back(static_cast<uint8_t>(bits >> 10));
    out.push_back(static_cast<uint8_t>(bits >> 2));
  }
  return out;
}

}  // namespace hairgan
