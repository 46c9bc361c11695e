#pragma once
// The Wedge panel's renders: the points of a wedge (pipeline/wedge.h) rendered one after another
// on a background thread through the code `glow wedge` uses (WedgeRenderer), at the panel's
// preview quality, publishing the contact sheet after every finished point so the window fills
// cell by cell. The UI thread only starts, cancels and reads the newest sheet; it never waits.
#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "pipeline/wedge.h"
#include "render/contact_sheet.h"

namespace glow::ui {

// One axis of the Wedge panel: a JSON pointer and its values as a list or a lin/log range.
struct WedgeAxisField {
  enum class Mode { List, Lin, Log };
  std::string pointer;
  Mode mode = Mode::List;
  std::string list;  // "10,30,100" or "euler,rk4"
  double from = 1.0, to = 10.0;
  int count = 5;
  std::string spec() const;  // what --vary takes after '=': the list, lin:A:B:N or log:A:B:N
  // The field that spec() gives back: lin:A:B:N and log:A:B:N as a range, anything else a list.
  static WedgeAxisField fromSpec(const std::string& pointer, const std::string& spec);
};

struct WedgeRequest {
  Scene base;               // the document's scene when the wedge started
  std::string presetName;   // the document's file name, for the sheet's title
  std::vector<WedgeAxis> axes;
  WedgeCombination combination = WedgeCombination::Product;
  int width = 160, height = 90;
  int64_t spp = 16;
  std::optional<double> seconds;  // per point, instead of spp
};

// What the contact-sheet window shows; a new one after every point.
struct WedgeSheet {
  uint64_t id = 0;              // which wedge (a new start is a new id)
  WedgeRequest request;
  Json plan;                    // wedgePlanJson of the request (what glow wedge would write)
  std::vector<WedgePoint> points;
  std::vector<bool> done;       // per point
  size_t finished = 0;
  bool running = true;
  std::string error;            // why the wedge stopped early ("" if it did not)
  DisplayImage image;           // the composed sheet (render/contact_sheet.h)
  ContactSheetGeometry geometry;
};

class WedgeJob {
 public:
  ~WedgeJob();
  // Cancels a running wedge, then starts this one. Every point's scene is made (validated like a
  // load) here, on the calling thread; throws GlowError for a bad value before anything renders.
  void start(WedgeRequest request);
  void cancel();
  bool running() const { return running_.load(); }
  std::shared_ptr<const WedgeSheet> latest() const;

 private:
  void run(std::shared_ptr<WedgeSheet> sheet, std::vector<Scene> scenes, uint64_t generation);
  void publish(std::shared_ptr<const WedgeSheet> sheet);

  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<uint64_t> generation_{0};  // bumped by cancel(): the render in flight stops
  uint64_t nextId_ = 1;
  mutable std::mutex mutex_;
  std::shared_ptr<const WedgeSheet> latest_;
};

// `glow wedge` that reproduces the sheet on a farm: the document's preset file, --set for every
// unsaved change against it, the axes, the preview quality. Empty `presetPath`: GlowError (a
// command line needs a preset file; save first).
std::string wedgeCommandLine(const WedgeRequest& request, const std::string& presetPath, const Scene& savedScene,
                             const std::string& outDir);

}  // namespace glow::ui
