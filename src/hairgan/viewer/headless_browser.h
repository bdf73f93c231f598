// A headless Chromium driven over the DevTools protocol (CDP) on a pipe, for the viewer's browser
// test and its measurements (viewer_check.cc). Test tooling: not part of the viewer library.
//
// The browser is started with --remote-debugging-pipe (commands on its fd 3, replies and events on
// its fd 4, each message JSON followed by a NUL byte), in headless mode with SwiftShader WebGL,
// a fresh profile folder, and every background service that could reach the network turned off.
// One page target is attached (flattened session); console messages, uncaught exceptions and
// log entries of level warning or error on that page are collected as "problems".
#pragma once

#include <sys/types.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hairgan {

class HeadlessBrowser {
 public:
  // Starts `chromium` (an executable path). Throws hairgan::Error when it cannot be started or
  // does not answer within `timeout_seconds`.
  HeadlessBrowser(const std::string& chromium, double timeout_seconds);
  ~HeadlessBrowser();
  HeadlessBrowser(const HeadlessBrowser&) = delete;
  HeadlessBrowser& operator=(const HeadlessBrowser&) = delete;

  // The viewport: width × height CSS pixels at device scale 1.
  void SetViewport(int width, int height);
  // Loads `url` and waits for its load event.
  void Navigate(const std::string& url);
  // Evaluates a JavaScript expression (promises awaited) and returns its value as JSON; throws
  // hairgan::Error with the exception text when it throws.
  nlohmann::json Evaluate(const std::string& expression);
  // Polls `expression` every 50 ms until it is truthy; throws on timeout naming `what`.
  nlohmann::json WaitFor(const std::string& expression, const std::string& what);
  // A left-button mouse drag from (x0, y0) to (x1, y1) (CSS pixels) in `steps` moves, with the
  // shift key held when `shift`.
  void Drag(double x0, double y0, double x1, double y1, int steps, bool shift = false);
  // A mouse wheel turn at (x, y) (CSS pixels) by `delta_y` (negative = away from the user).
  void Wheel(double x, double y, double delta_y);
  // A key pressed and released (`key` as KeyboardEvent.key, one printable character).
  void PressKey(const std::string& key);
  // PNG bytes of the viewport.
  std::vector<uint8_t> Screenshot();
  // Console errors / warnings, exceptions and log warnings / errors since the last call.
  std::vector<std::string> TakeProblems();

 private:
  nlohmann::json Call(const std::string& method, const nlohmann::json& params = {},
                      bool in_session = true);
  nlohmann::json ReadMessage(std::chrono::steady_clock::time_point deadline);
  void Handle(const nlohmann::json& event);

  pid_t pid_ = -1;
  int to_browser_ = -1, from_browser_ = -1;
  std::string profile_dir_, buffer_, session_;
  double timeout_seconds_;
  int next_id_ = 1;
  bool loaded_ = false;
  std::vector<std::string> problems_;
};

// Standard base64 decoding (RFC 4648 §4; whitespace skipped). Throws hairgan::Error on other
// characters.
std::vector<uint8_t> DecodeBase64(const std::string& text);

}  // namespace hairgan
