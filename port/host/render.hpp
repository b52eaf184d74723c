// Drawing of a scene and optionally a plan with cairo, as SVG or PNG (by the
// output's extension), in the spirit of Stilman et al. 2007, Figure 4: static
// obstacles dark, movable ones coloured, the robot-radius C-space outlines
// dashed, navigation and manipulation paths, contact points, where each
// moved object ends (outlined) and its displacement, start and goal.
#pragma once

#include <cairo.h>

#include <string>

#include "core/planner/plan.hpp"
#include "core/planner/scene.hpp"

namespace namo::port::host {

// Largest PNG side [px]: 4 bytes a pixel in memory, 256 MiB at most.
inline constexpr int kMaxPngSide = 8192;

struct RenderOptions {
  double pixelsPerMetre = 120.0;
  bool cspace = true;        // dashed robot-radius outlines
  bool labels = true;        // object ids
  bool title = true;         // scene name and plan status
  // The plan's outcome (plan files: PlanReadInfo::outcome): only a solved
  // plan's steps are drawn.
  common::Status planOutcome = common::Status::kOk;
};

// `plan` may be null. Returns false with `error` on an unknown extension or
// a cairo failure.
[[nodiscard]] bool renderToFile(const planner::Scene& scene, const planner::Plan* plan, const std::string& path,
                                std::string& error, const RenderOptions& options = {});

// Smallest size text is shrunk to before it is cut [pt].
inline constexpr double kMinFontSize = 8.0;

// The font size, from `size` down to kMinFontSize, at which text fits
// maxWidth [px] in cr's current face (kMinFontSize when none does).
[[nodiscard]] double fittedFontSize(cairo_t* cr, const std::string& text, double maxWidth, double size);

// Draws text with its baseline at y, shrunk to fit maxWidth and, at
// kMinFontSize, cut at a character with "..."; alignRight ends it at x
// instead of starting it there. Returns its width [px].
double drawFittedText(cairo_t* cr, double x, double y, std::string text, double size, double maxWidth,
                      bool alignRight = false);

// Writes an image surface as PNG, atomically (port/host/atomic_file.hpp).
[[nodiscard]] bool writePng(cairo_surface_t* surface, const std::string& path, std::string& error);

}  // namespace namo::port::host
