// `rbcvr view`: a self-contained web page (docs/view.md) over what the other
// commands wrote: renders with their float reference and saved per-material
// frames (re-blended live in the page, as `rbcvr compose` does), a sweep's
// points and a plan's choice, the bus over time of a co-simulation, the area
// per device against its part, and a walk-through frame sequence.
//
// The page is static HTML, CSS and JS copied from web/ with its libraries
// (web/node_modules); every datum is written as a JS file beside it, since a
// page opened from file:// may load scripts but not fetch local JSON.
#pragma once
#include <string>
#include <vector>

namespace rbcvr {

// One render: the PNG it wrote with -o and, beside it, NAME.ref.png and
// NAME.diff.png (--compare-ref), NAME.json (--stats) and NAME.frames
// (--save-frames). Only the PNG is required; the rest are shown when present.
struct ViewRun {
  std::string name, png, ref_png, diff_png, stats, frames;
};

// The run of a render's PNG: siblings found by name (see ViewRun).
ViewRun run_from_png(const std::string& png);
// Every run in a directory: each NAME.png (not NAME.ref.png / NAME.diff.png)
// that has NAME.frames or NAME.ref.png beside it, sorted by name.
std::vector<ViewRun> runs_in_dir(const std::string& dir);

struct ViewSpec {
  std::vector<ViewRun> runs;
  std::string results;              // JSON lines of `rbcvr sweep` ("" = none)
  std::string plan_scene;           // with results: mark `rbcvr plan`'s choice for this scene
  double target_psnr = 38;
  std::string timeline;             // `rbcvr cosim --timeline` file ("" = none)
  std::string area;                 // docs/area_baseline.json or `rbcvr area`'s JSON ("" = none)
  std::string walk;                 // directory of frame_0000.png ... (`render --orbit`)
  std::string volume;               // a NIfTI volume shown with NiiVue beside the frames ("" = none)
  std::string web_dir;              // the page's sources (index.html, view.js, view.css, node_modules/)
};

// Where the page's sources are: `explicit_dir` if given, else $RBCVR_WEB_DIR,
// else share/rbcvr/web beside the executable's prefix, else the source tree's
// web/ this build came from. Throws naming what was tried, or the missing
// libraries (run scripts/setup.sh, which runs npm ci in web/).
std::string find_web_dir(const std::string& explicit_dir, const std::string& executable);
// The source tree's docs/area_baseline.json, or "" when this build has none.
std::string default_area_file();

// Checks a timeline file (format rbcvr-timeline-1) and returns it as compact
// JSON; throws naming the file, the field and the value that is wrong.
std::string read_timeline(const std::string& path);

// What write_view wrote, for the CLI's summary line.
struct ViewSummary {
  size_t runs = 0, points = 0, walk_frames = 0, devices = 0, files = 0;
  bool timeline = false, volume = false;
  std::string plan_key;  // the chosen point's key, "" if none
};

// Writes the page into out_dir (created); every file through write_file_atomic,
// so inside the caller's OutputTransaction a failed run leaves nothing behind.
ViewSummary write_view(const ViewSpec& spec, const std::string& out_dir);

// Base64 (RFC 4648, with padding) of bytes: how binary data rides in a JS file.
std::string base64(const std::vector<uint8_t>& bytes);

}  // namespace rbcvr
