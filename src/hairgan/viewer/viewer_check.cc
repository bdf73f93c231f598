// hairgan_viewer_check: the browser test's driver and measurements (tests/viewer_browser.sh), in
// C++ so the test needs no Python. It runs Debian's headless Chromium over the DevTools protocol
// (headless_browser.h): one browser for all the pages of a command.
//
//   hairgan_viewer_check check PAGE STRANDS --chromium C --out DIR [--size S] [--min-iou X]
//                              [--orbit yaw=35&pitch=10]
//       PAGE = `hairgan view STRANDS` (procedural bust). In an S × S viewport (default 256):
//       1. PAGE#test&silhouette: the page must become ready with no console error or warning,
//          exception or log warning, report STRANDS' strand and point counts, and draw hair;
//       2. that silhouette (hair white on black) and, after the fragment changes to #shot, the
//          default front view are captured (DIR/silhouette.png, DIR/shot.png) and compared with
//          RenderStrands of STRANDS
//          at size S (default options; the procedural bust hides the hair behind it, not drawn):
//          silhouette IoU of page (pixel mean > 0.5) and render (mask > 0.5) ≥ X (default 0.9);
//          in the default view ≥ 90 % of the render's hair pixels off the bust differ from the
//          background and ≥ 98 % of the pixels that are neither hair nor bust keep it;
//       3. the controls: a mouse drag, a wheel turn and a shift-drag must orbit, zoom and pan the
//          camera and change > 5 % of the pixels (DIR/moved.png), the R key reset the camera and
//          bring back the front view (≤ 0.1 % of the pixels differ, DIR/reset.png), the density
//          slider at 10 % draw 10 % of the strands, and unticking the bust show the background on
//          ≥ 98 % of the bust's pixels with no hair in front of or behind it (DIR/no_bust.png);
//       4. with --orbit, #shot&ORBIT is captured to DIR/orbit.png (for eyes).
//   hairgan_viewer_check load --chromium C PAGE STRANDS [PAGE STRANDS …]
//       Each page (256² viewport) must become ready with no problem, report its file's counts and
//       draw something; prints the load-to-first-frame time.
//   hairgan_viewer_check bench --chromium C PAGE [--size S] [--frames N]
//       PAGE#bench=N: prints the load-to-first-frame time, the time to draw that frame, and the
//       requestAnimationFrame intervals of N orbiting frames (default 120; median, 90th
//       percentile, mean) with the strands they drew.
//   hairgan_viewer_check shot --chromium C PAGE OUT.png [--flags F] [--size S]
//       Loads PAGE#F (S × S, default 512), waits until it is ready and captures it to OUT.png;
//       prints the page's status and any problem.
//   hairgan_viewer_check eval --chromium C PAGE EXPRESSION [--size S]
//       Loads PAGE (S × S, default 512), waits until it is ready and prints the JSON value of a
//       JavaScript expression (promises awaited): for looking into a page by hand.
//   hairgan_viewer_check hair OUT.data --strands N --points M [--seed S]
//       Writes a procedural hairstyle (hairgen's long straight family) for the tests.
// Exit status: 0 when every check passes, 1 otherwise (each failure printed), 2 on a usage error.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "hairgan/bust/bust.h"
#include "hairgan/core/errors.h"
#include "hairgan/core/random.h"
#include "hairgan/hairgen/generate_hairstyle.h"
#include "hairgan/hairgen/hairstyle_params.h"
#include "hairgan/io/png.h"
#include "hairgan/io/strand_io.h"
#include "hairgan/render/render.h"
#include "hairgan/viewer/headless_browser.h"
#include "hairgan/viewer/viewer.h"

namespace hairgan {
namespace {

namespace fs = std::filesystem;

constexpr double kTimeoutSeconds = 120;

int Usage() {
  std::fprintf(stderr,
               "usage: hairgan_viewer_check check PAGE STRANDS --chromium C --out DIR [--size S] "
               "[--min-iou X] [--orbit FLAGS]\n"
               "       hairgan_viewer_check load --chromium C PAGE STRANDS [PAGE STRANDS ...]\n"
               "       hairgan_viewer_check bench --chromium C PAGE [--size S] [--frames N]\n"
               "       hairgan_viewer_check shot --chromium C PAGE OUT.png [--flags F] [--size S]\n"
               "       hairgan_viewer_check eval --chromium C PAGE EXPRESSION [--size S]\n"
               "       hairgan_viewer_check hair OUT.data --strands N --points M [--seed S]\n");
  return 2;
}

// Positional arguments and --name value pairs.
struct Args {
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> named;
  std::string Get(const std::string& name, const std::string& fallback = "") const {
    for (const auto& [n, v] : named)
      if (n == name) return v;
    return fallback;
  }
};

Args ParseArgs(const std::vector<std::string>& raw) {
  Args a;
  for (size_t i = 0; i < raw.size(); ++i) {
    if (raw[i].rfind("--", 0) == 0) {
      CheckArgument(i + 1 < raw.size(), raw[i] + " needs a value");
      a.named.emplace_back(raw[i], raw[i + 1]);
      ++i;
    } else {
      a.positional.push_back(raw[i]);
    }
  }
  return a;
}

std::string FileUrl(const std::string& path, const std::string& query, const std::string& hash) {
  // The query makes each load a new document (a fragment change alone would not reload).
  return "file://" + fs::absolute(path).lexically_normal().string() + "?" + query + "#" + hash;
}

struct Failures {
  int count = 0;
  void Check(bool ok, const std::string& what) {
    if (ok) return;
    ++count;
    std::printf("FAIL %s\n", what.c_str());
  }
};

// Strands with ≥ 2 points and their points: what a page of the file draws.
std::pair<int64_t, int64_t> DrawnCounts(const HairModel& hair) {
  int64_t strands = 0, points = 0;
  for (const Strand& s : hair.strands) {
    if (s.size() < 2) continue;
    ++strands;
    points += static_cast<int64_t>(s.size());
  }
  return {strands, points};
}

int64_t Attribute(const nlohmann::json& status, const std::string& name) {
  if (!status.contains(name) || !status[name].is_string()) return -1;
  return std::atoll(status[name].get<std::string>().c_str());
}

// Two animation frames, so the screen shows the finished frame.
void WaitTwoFrames(HeadlessBrowser& browser) {
  browser.Evaluate(
      "new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(1))))");
}

// Checks what every page must do: ready, no problem of any kind, the file's counts.
void CheckPage(HeadlessBrowser& browser, const nlohmann::json& status, const std::string& name,
               const HairModel& hair, Failures* failures) {
  failures->Check(
      status.value("state", "") == "ready",
      name + ": state " + status.value("state", "?") + ", errors: " + status.value("errors", ""));
  failures->Check(!status.contains("errors"),
                  name + ": the page recorded errors: " + status.value("errors", ""));
  for (const std::string& problem : browser.TakeProblems())
    failures->Check(false, name + ": " + problem);
  const auto [strands, points] = DrawnCounts(hair);
  failures->Check(Attribute(status, "strands") == strands,
                  name + ": reports " + status.value("strands", "?") + " strands, the file has " +
                      std::to_string(strands));
  failures->Check(Attribute(status, "points") == points,
                  name + ": reports " + status.value("points", "?") + " points, the file has " +
                      std::to_string(points));
}

// Loads PAGE#flags, waits until it is no longer loading and checks it (CheckPage). Returns the
// page's status attributes.
nlohmann::json LoadPage(HeadlessBrowser& browser, const std::string& page, const std::string& query,
                        const std::string& flags, const HairModel& hair, Failures* failures) {
  browser.Navigate(FileUrl(page, query, flags));
  browser.WaitFor("document.body.dataset.state !== 'loading'", page + " becoming ready");
  WaitTwoFrames(browser);
  const nlohmann::json status = browser.Evaluate("Object.assign({}, document.body.dataset)");
  CheckPage(browser, status, fs::path(page).filename().string() + "#" + flags, hair, failures);
  return status;
}

// The viewport as a PNG file at `path`, read back.
Image Capture(HeadlessBrowser& browser, const fs::path& path) {
  const std::vector<uint8_t> png = browser.Screenshot();
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), png.size());
  return ReadPng(path.string());
}

// Changes the loaded page's fragment to `flags` (the page redraws), checks it again and captures
// the viewport to `path`.
Image ShowAndCapture(HeadlessBrowser& browser, const std::string& page, const std::string& flags,
                     const HairModel& hair, const fs::path& path, Failures* failures) {
  const nlohmann::json before = browser.Evaluate("Number(document.body.dataset.frames)");
  browser.Evaluate("location.hash = " + nlohmann::json(flags).dump());
  browser.WaitFor("Number(document.body.dataset.frames) > " + before.dump(), "a redraw");
  WaitTwoFrames(browser);
  const nlohmann::json status = browser.Evaluate("Object.assign({}, document.body.dataset)");
  CheckPage(browser, status, fs::path(page).filename().string() + "#" + flags, hair, failures);
  return Capture(browser, path);
}

int Check(const Args& a) {
  if (a.positional.size() != 2 || a.Get("--chromium").empty() || a.Get("--out").empty())
    return Usage();
  const std::string page = a.positional[0];
  const HairModel hair = ReadHairModel(a.positional[1]);
  const int s = std::atoi(a.Get("--size", "256").c_str());
  const double min_iou = std::atof(a.Get("--min-iou", "0.9").c_str());
  CheckArgument(s >= 16 && s <= 4096, "--size must be in 16 .. 4096");
  const fs::path out = a.Get("--out");
  fs::create_directories(out);
  Failures failures;

  HeadlessBrowser browser(a.Get("--chromium"), kTimeoutSeconds);
  browser.SetViewport(s, s);
  const nlohmann::json status = LoadPage(browser, page, "test", "test&silhouette", hair, &failures);
  const int64_t hair_pixels = Attribute(status, "drawnPixels");
  std::printf("%s: ready, first frame at %s ms, %lld hair pixels of %d x %d\n", page.c_str(),
              status.value("firstFrameMs", "?").c_str(), static_cast<long long>(hair_pixels), s, s);
  failures.Check(hair_pixels > 0, "the page drew no hair pixels");
  const Image silhouette = Capture(browser, out / "silhouette.png");
  const Image shot = ShowAndCapture(browser, page, "shot", hair, out / "shot.png", &failures);
  if (!a.Get("--orbit").empty())
    ShowAndCapture(browser, page, "shot&" + a.Get("--orbit"), hair, out / "orbit.png", &failures);
  failures.Check(
      shot.width == s && shot.height == s && silhouette.width == s && silhouette.height == s,
      "screenshots are " + std::to_string(shot.width) + " x " + std::to_string(shot.height) +
          ", not the viewport");
  if (failures.count) return 1;

  // The controls: a drag turns the view, R brings the front view back exactly, the density slider
  // draws that share of the strands, the bust check box takes the bust away.
  const int64_t strands = DrawnCounts(hair).first;
  int64_t frames =
      Attribute(browser.Evaluate("Object.assign({}, document.body.dataset)"), "frames");
  // Waits for the full frame after an action; returns the page's camera ("yaw pitch zoom pan_x
  // pan_y").
  auto redrawn = [&](int64_t drawn_strands, const std::string& what) {
    browser.WaitFor("Number(document.body.dataset.frames) > " + std::to_string(frames) +
                        " && document.body.dataset.drawnStrands === '" +
                        std::to_string(drawn_strands) + "'",
                    what);
    WaitTwoFrames(browser);
    const nlohmann::json status = browser.Evaluate("Object.assign({}, document.body.dataset)");
    CheckPage(browser, status, fs::path(page).filename().string() + " after " + what, hair,
              &failures);
    frames = Attribute(status, "frames");
    std::vector<double> camera(5, 0.0);
    std::sscanf(status.value("camera", "").c_str(), "%lf %lf %lf %lf %lf", &camera[0], &camera[1],
                &camera[2], &camera[3], &camera[4]);
    return camera;
  };
  browser.Drag(0.5 * s, 0.5 * s, 0.75 * s, 0.55 * s, 8);                // orbit
  browser.Wheel(0.5 * s, 0.5 * s, -300);                                // zoom in about the centre
  browser.Drag(0.5 * s, 0.5 * s, 0.6 * s, 0.5 * s, 4, /*shift=*/true);  // pan to the right
  const std::vector<double> moved = redrawn(strands, "orbit, zoom and pan");
  std::printf(
      "after a drag, a wheel turn and a shift-drag: yaw %.1f deg, pitch %.1f deg, zoom "
      "%.3f, pan (%.4f, %.4f) m\n",
      moved[0], moved[1], moved[2], moved[3], moved[4]);
  failures.Check(moved[0] > 10 && moved[1] > 1, "the drag did not orbit (yaw right, pitch down)");
  failures.Check(moved[2] > 1.2, "the wheel did not zoom in");
  failures.Check(moved[3] < -1e-3 && std::abs(moved[4]) < 1e-3,
                 "the shift-drag did not pan sideways");
  const Image turned = Capture(browser, out / "moved.png");
  browser.PressKey("r");
  const std::vector<double> front = redrawn(strands, "R");
  failures.Check(front == std::vector<double>{0, 0, 1, 0, 0}, "R did not reset the camera");
  const Image reset = Capture(browser, out / "reset.png");
  browser.Evaluate(
      "(() => { const d = document.getElementById('density'); d.value = 10;"
      " d.dispatchEvent(new Event('input')); return 1; })()");
  redrawn(std::max<int64_t>(strands > 0 ? 1 : 0, std::llround(strands * 0.1)), "density 10 %");
  browser.Evaluate(
      "(() => { const d = document.getElementById('density'); d.value = 100;"
      " d.dispatchEvent(new Event('input'));"
      " const b = document.getElementById('show-bust'); b.checked = false;"
      " b.dispatchEvent(new Event('input')); return 1; })()");
  redrawn(strands, "bust off");
  const Image no_bust = Capture(browser, out / "no_bust.png");

  RenderOptions ro;
  ro.size = s;
  ro.draw_bust = false;
  const Bust bust = Bust::Procedural();
  const RenderResult render = RenderStrands(ro, hair, &bust);
  WritePng((out / "render_mask.png").string(), render.mask);
  RenderOptions bust_only = ro;
  bust_only.draw_bust = true;
  const RenderResult bust_render = RenderStrands(bust_only, HairModel(), &bust);
  const RenderResult unhidden = RenderStrands(ro, hair);  // no bust to hide anything

  const ViewerOptions defaults;
  auto differs = [](const Image& a, const Image& b, int u, int v, float by) {
    for (int c = 0; c < 3; ++c)
      if (std::abs(a.at(u, v, c) - b.at(u, v, c)) > by) return true;
    return false;
  };
  auto background = [&](const Image& a, int u, int v) {
    for (int c = 0; c < 3; ++c)
      if (std::abs(a.at(u, v, c) - defaults.background[c]) > 0.06f) return false;
    return true;
  };
  int64_t both = 0, either = 0, page_px = 0, render_px = 0;
  int64_t hair_off_bust = 0, hair_drawn = 0, empty = 0, empty_kept = 0;
  int64_t changed_by_drag = 0, changed_by_reset = 0, bare_bust = 0, bust_removed = 0;
  for (int v = 0; v < s; ++v) {
    for (int u = 0; u < s; ++u) {
      const float mean =
          (silhouette.at(u, v, 0) + silhouette.at(u, v, 1) + silhouette.at(u, v, 2)) / 3;
      const bool on_page = mean > 0.5f;
      const bool rendered = render.mask.at(u, v) > 0.5f;
      both += on_page && rendered;
      either += on_page || rendered;
      page_px += on_page;
      render_px += rendered;
      float difference = 0;
      for (int c = 0; c < 3; ++c)
        difference = std::max(difference, std::abs(shot.at(u, v, c) - defaults.background[c]));
      const bool on_bust = bust_render.bust_mask.at(u, v) > 0.5f;
      if (rendered && !on_bust) {
        ++hair_off_bust;
        hair_drawn += difference > 0.06f;
      }
      if (render.mask.at(u, v) == 0.0f && !on_bust) {
        ++empty;
        empty_kept += difference <= 0.06f;
      }
      changed_by_drag += differs(turned, shot, u, v, 0.02f);
      changed_by_reset += differs(reset, shot, u, v, 0.02f);
      if (on_bust && unhidden.mask.at(u, v) == 0.0f) {  // no hair there, even behind the bust
        ++bare_bust;
        bust_removed += background(no_bust, u, v);
      }
    }
  }
  const double iou = either ? double(both) / either : 0.0;
  const double drawn = hair_off_bust ? double(hair_drawn) / hair_off_bust : 0.0;
  const double kept = empty ? double(empty_kept) / empty : 0.0;
  std::printf(
      "silhouette IoU %.4f (page %lld px, render %lld px, both %lld px); default view: %.4f of "
      "the hair off the bust drawn, %.4f of the empty pixels left as background\n",
      iou, static_cast<long long>(page_px), static_cast<long long>(render_px),
      static_cast<long long>(both), drawn, kept);
  const double pixels = double(s) * s;
  const double removed = bare_bust ? double(bust_removed) / bare_bust : 0.0;
  std::printf(
      "controls: they changed %.4f of the pixels, R then left %.6f changed; density 10 %% drew "
      "%lld strands; without the bust %.4f of its pixels show the background\n",
      changed_by_drag / pixels, changed_by_reset / pixels,
      static_cast<long long>(std::llround(strands * 0.1)), removed);
  failures.Check(changed_by_drag > 0.05 * pixels, "orbit, zoom and pan did not change the view");
  failures.Check(changed_by_reset <= 0.001 * pixels, "R did not bring the front view back");
  failures.Check(removed >= 0.98, "the bust check box did not take the bust away");
  failures.Check(iou >= min_iou, "silhouette IoU below " + std::to_string(min_iou));
  failures.Check(drawn >= 0.9, "the default view leaves hair pixels as background");
  failures.Check(kept >= 0.98, "the default view draws where there is neither hair nor bust");
  return failures.count ? 1 : 0;
}

int Load(const Args& a) {
  if (a.positional.empty() || a.positional.size() % 2 || a.Get("--chromium").empty())
    return Usage();
  Failures failures;
  HeadlessBrowser browser(a.Get("--chromium"), kTimeoutSeconds);
  browser.SetViewport(256, 256);
  for (size_t i = 0; i < a.positional.size(); i += 2) {
    const HairModel hair = ReadHairModel(a.positional[i + 1]);
    const nlohmann::json status =
        LoadPage(browser, a.positional[i], "load", "test", hair, &failures);
    const int64_t drawn = Attribute(status, "drawnPixels");
    failures.Check(drawn > 0, a.positional[i] + ": nothing drawn");
    std::printf("%s: %s strands, %s points, first frame at %s ms, %lld pixels drawn\n",
                a.positional[i].c_str(), status.value("strands", "?").c_str(),
                status.value("points", "?").c_str(), status.value("firstFrameMs", "?").c_str(),
                static_cast<long long>(drawn));
  }
  return failures.count ? 1 : 0;
}

int Bench(const Args& a) {
  if (a.positional.size() != 1 || a.Get("--chromium").empty()) return Usage();
  const int s = std::atoi(a.Get("--size", "1024").c_str());
  HeadlessBrowser browser(a.Get("--chromium"), 600);
  browser.SetViewport(s, s);
  browser.Navigate(FileUrl(a.positional[0], "bench", "bench=" + a.Get("--frames", "120")));
  const nlohmann::json status = browser.WaitFor(
      "document.body.dataset.benchFrames && Object.assign({}, document.body.dataset)",
      "the orbit benchmark");
  for (const std::string& problem : browser.TakeProblems())
    std::printf("problem: %s\n", problem.c_str());
  std::printf(
      "%s at %d x %d (multisampling %s): first frame at %s ms (drawing it: %s ms); %s orbit "
      "frames of %s strands: median %s ms, p90 %s ms, mean %s ms\n",
      a.positional[0].c_str(), s, s, status.value("antialias", "?").c_str(),
      status.value("firstFrameMs", "?").c_str(), status.value("frameMs", "?").c_str(),
      status.value("benchFrames", "?").c_str(), status.value("benchStrands", "?").c_str(),
      status.value("benchMedianMs", "?").c_str(), status.value("benchP90Ms", "?").c_str(),
      status.value("benchMeanMs", "?").c_str());
  return 0;
}

int Shot(const Args& a) {
  if (a.positional.size() != 2 || a.Get("--chromium").empty()) return Usage();
  const int s = std::atoi(a.Get("--size", "512").c_str());
  HeadlessBrowser browser(a.Get("--chromium"), 600);
  browser.SetViewport(s, s);
  browser.Navigate(FileUrl(a.positional[0], "shot", a.Get("--flags", "shot")));
  browser.WaitFor("document.body.dataset.state !== 'loading'", "the page becoming ready");
  WaitTwoFrames(browser);
  std::printf("%s\n", browser.Evaluate("Object.assign({}, document.body.dataset)").dump().c_str());
  Capture(browser, a.positional[1]);
  for (const std::string& problem : browser.TakeProblems())
    std::printf("problem: %s\n", problem.c_str());
  return 0;
}

int EvaluateInPage(const Args& a) {
  if (a.positional.size() != 2 || a.Get("--chromium").empty()) return Usage();
  const int s = std::atoi(a.Get("--size", "512").c_str());
  HeadlessBrowser browser(a.Get("--chromium"), 600);
  browser.SetViewport(s, s);
  browser.Navigate(FileUrl(a.positional[0], "eval", ""));
  browser.WaitFor("document.body.dataset.state !== 'loading'", "the page becoming ready");
  std::printf("%s\n", browser.Evaluate(a.positional[1]).dump().c_str());
  for (const std::string& problem : browser.TakeProblems())
    std::printf("problem: %s\n", problem.c_str());
  return 0;
}

int MakeHair(const Args& a) {
  if (a.positional.size() != 1) return Usage();
  const int strands = std::atoi(a.Get("--strands", "0").c_str());
  const int points = std::atoi(a.Get("--points", "0").c_str());
  CheckArgument(strands >= 1 && points >= 2, "--strands ≥ 1 and --points ≥ 2 are needed");
  Rng rng(std::strtoull(a.Get("--seed", "1").c_str(), nullptr, 10));
  HairstyleParams params = RandomHairstyleParams(Family::kLongStraight, rng);
  params.strand_count = strands;
  params.points_per_strand = points;
  WriteHairModel(a.positional[0], GenerateHairstyle(params, Bust::Procedural()));
  return 0;
}

}  // namespace
}  // namespace hairgan

int main(int argc, char** argv) {
  if (argc < 2) return hairgan::Usage();
  const std::string command = argv[1];
  try {
    const hairgan::Args args = hairgan::ParseArgs(std::vector<std::string>(argv + 2, argv + argc));
    if (command == "check") return hairgan::Check(args);
    if (command == "load") return hairgan::Load(args);
    if (command == "bench") return hairgan::Bench(args);
    if (command == "hair") return hairgan::MakeHair(args);
    if (command == "eval") return hairgan::EvaluateInPage(args);
    if (command == "shot") return hairgan::Shot(args);
  } catch (const std::exception& e) {
    std::printf("FAIL %s\n", e.what());
    return 1;
  }
  return hairgan::Usage();
}
