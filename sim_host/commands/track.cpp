// `namo track FILE.trc --body NAME=M1,M2,...`: label and fit rigid bodies
// from the unlabelled marker cloud of every frame of a TRC file, and check
// the labels against the file's marker names.
//
// Each body's template is its markers in the first frame where all of them
// are visible (model frame: tracker axes, origin at their centroid). Every
// frame then goes to the labeller as an unlabelled cloud: all valid markers
// of the frame, names dropped, order shuffled with a fixed seed.
// Exit 0 when every label agrees with the file, 1 when one does not, 2 for
// a malformed file or --body.
#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/perception/marker_labeler.hpp"
#include "port/host/text.hpp"
#include "port/host/trc_reader.hpp"
#include "sim_host/command.hpp"

namespace namo::sim_host {

namespace {

using common::Status;
using perception::MarkerFrame;

struct TrackOptions {
  std::string file;
  std::vector<std::string> bodies;
  double toleranceMm = 6.0;
  double maxRmsMm = 5.0;
  std::size_t minMarkers = 3;
  std::uint64_t seed = 20070101;
  bool summaryOnly = false;
};

struct Body {
  std::string name;
  std::vector<std::string> markerNames;
  std::vector<std::size_t> columns;  // marker index in the file
  bool haveTemplate = false;
  long templateFrame = 0;
  perception::MarkerTemplate tmpl;
  std::size_t seen = 0;
  std::size_t wrongFrames = 0;
  std::size_t wrongLabels = 0;
  std::vector<double> rms;  // [m] of seen frames
  std::map<std::string, std::size_t> notSeenReasons;
};

std::uint64_t splitMix(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

bool parseBody(const std::string& spec, const port::host::TrcHeader& header, Body* body, std::string* error) {
  const std::size_t eq = spec.find('=');
  if (eq == std::string::npos || eq == 0) {
    *error = "--body " + port::host::inQuotes(spec) + ": expected NAME=MARKER,MARKER,...";
    return false;
  }
  body->name = spec.substr(0, eq);
  std::stringstream list(spec.substr(eq + 1));
  std::string marker;
  while (std::getline(list, marker, ',')) {
    if (marker.empty()) continue;
    const auto it = std::find(header.markerNames.begin(), header.markerNames.end(), marker);
    if (it == header.markerNames.end()) {
      *error = "--body " + port::host::inQuotes(body->name) + ": no marker " + port::host::inQuotes(marker) +
               " in the file";
      return false;
    }
    const std::size_t column = static_cast<std::size_t>(it - header.markerNames.begin());
    if (std::find(body->columns.begin(), body->columns.end(), column) != body->columns.end()) {
      *error = "--body " + port::host::inQuotes(body->name) + ": marker " + port::host::inQuotes(marker) +
               " listed twice";
      return false;
    }
    body->markerNames.push_back(marker);
    body->columns.push_back(column);
  }
  if (body->columns.size() < limits::kMinMarkersPerObject || body->columns.size() > limits::kMaxMarkersPerObject) {
    *error = "--body " + port::host::inQuotes(body->name) + ": needs 3 to 8 markers, got " +
             std::to_string(body->columns.size());
    return false;
  }
  return true;
}

void reportReaderError(const port::host::TrcReader& reader, const std::string& path) {
  const port::host::TrcError& e = reader.error();
  reportError("track", e.line == 0 ? path + ": " + e.message : e.format());
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

int runTrack(const TrackOptions& options) {
  // Pass 1: header, bodies, templates.
  port::host::TrcReader reader;
  if (reader.open(options.file) != Status::kOk) {
    reportReaderError(reader, options.file);
    return kExitBadInput;
  }
  const port::host::TrcHeader header = reader.header();
  std::vector<Body> bodies(options.bodies.size());
  for (std::size_t k = 0; k < options.bodies.size(); ++k) {
    std::string error;
    if (!parseBody(options.bodies[k], header, &bodies[k], &error)) {
      reportError("track", error);
      return kExitBadInput;
    }
  }
  if (bodies.size() > limits::kMaxTrackedObjects) {
    reportError("track", "--body: at most " + std::to_string(limits::kMaxTrackedObjects) +
                             " bodies (limits::kMaxTrackedObjects), got " + std::to_string(bodies.size()));
    return kExitBadInput;
  }
  auto frame = std::make_unique<MarkerFrame>();
  Status s = Status::kOk;
  while ((s = reader.next(frame.get())) == Status::kOk) {
    for (Body& b : bodies) {
      if (b.haveTemplate) continue;
      bool all = true;
      for (const std::size_t c : b.columns) all = all && frame->valid[c];
      if (!all) continue;
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      for (const std::size_t c : b.columns) centroid += Eigen::Vector3d(frame->markers[c].x, frame->markers[c].y, frame->markers[c].z);
      centroid /= static_cast<double>(b.columns.size());
      b.tmpl.count = b.columns.size();
      for (std::size_t i = 0; i < b.columns.size(); ++i) {
        const perception::Marker& m = frame->markers[b.columns[i]];
        b.tmpl.p_model[i] = Eigen::Vector3d(m.x, m.y, m.z) - centroid;
      }
      b.haveTemplate = true;
      b.templateFrame = static_cast<long>(frame->frameNumber);
    }
  }
  if (s == Status::kParseError) {
    reportReaderError(reader, options.file);
    return kExitBadInput;
  }
  std::vector<perception::MarkerTemplate> templates;
  for (const Body& b : bodies) {
    if (!b.haveTemplate) {
      reportError("track", "--body " + port::host::inQuotes(b.name) + ": no frame has all its markers visible");
      return kExitBadInput;
    }
    templates.push_back(b.tmpl);
  }
  perception::LabelSettings settings;
  settings.distanceTolerance = options.toleranceMm * 1e-3;
  settings.fit.maxRmsResidual = options.maxRmsMm * 1e-3;
  settings.minMatchedMarkers = options.minMarkers;
  auto labeler = std::make_unique<perception::MarkerLabeler>();
  const Status configured = labeler->configure(templates.data(), templates.size(), settings);
  if (configured != Status::kOk) {
    reportError("track", std::string("--body: cannot use these bodies as templates (") + common::toString(configured) +
                             "): markers collinear, or closer than twice --tolerance");
    return kExitBadInput;
  }
  std::printf("file %s: %zu markers, %g Hz; seed %" PRIu64 "; tolerance %.1f mm, max rms %.1f mm\n",
              options.file.c_str(), header.numMarkers, header.dataRate, options.seed, options.toleranceMm,
              options.maxRmsMm);
  for (const Body& b : bodies) {
    std::printf("body %s: %zu markers, template from frame %ld\n", b.name.c_str(), b.columns.size(), b.templateFrame);
  }

  // Pass 2: label every frame from the shuffled, nameless cloud.
  if (reader.open(options.file) != Status::kOk) {
    reportReaderError(reader, options.file);
    return kExitBadInput;
  }
  auto cloud = std::make_unique<MarkerFrame>();
  auto workspace = std::make_unique<perception::LabelWorkspace>();
  auto result = std::make_unique<perception::LabelResult>();
  std::vector<std::size_t> truth(limits::kMaxMarkersPerFrame);  // cloud index -> file column
  std::uint64_t rng = options.seed;
  std::size_t frames = 0;
  while ((s = reader.next(frame.get())) == Status::kOk) {
    ++frames;
    cloud->frameNumber = frame->frameNumber;
    cloud->time = frame->time;
    cloud->count = 0;
    for (std::size_t i = 0; i < frame->count; ++i) {
      if (!frame->valid[i]) continue;
      cloud->markers[cloud->count] = frame->markers[i];
      cloud->valid[cloud->count] = true;
      truth[cloud->count] = i;
      ++cloud->count;
    }
    for (std::size_t i = cloud->count; i > 1; --i) {
      const std::size_t j = static_cast<std::size_t>(splitMix(&rng) % i);
      std::swap(cloud->markers[i - 1], cloud->markers[j]);
      std::swap(truth[i - 1], truth[j]);
    }
    const Status labelled = labeler->label(*cloud, *workspace, *result);
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      Body& b = bodies[k];
      const perception::ObjectObservation& o = result->objects[k];
      if (labelled != Status::kOk || !o.seen()) {
        const char* reason = labelled != Status::kOk ? common::toString(labelled) : perception::toString(o.outcome);
        ++b.notSeenReasons[reason];
        if (!options.summaryOnly) {
          std::printf("frame %" PRId64 " t=%.5f %s not_seen (%s)\n", frame->frameNumber, frame->time, b.name.c_str(), reason);
        }
        continue;
      }
      ++b.seen;
      b.rms.push_back(o.rmsResidual);
      std::size_t wrong = 0;
      for (std::size_t i = 0; i < b.columns.size(); ++i) {
        if (o.frameIndex[i] < 0) continue;
        if (truth[static_cast<std::size_t>(o.frameIndex[i])] != b.columns[i]) ++wrong;
      }
      b.wrongLabels += wrong;
      b.wrongFrames += wrong > 0 ? 1 : 0;
      if (!options.summaryOnly) {
        const Eigen::AngleAxisd aa(o.T_tracker_model.rotation);
        const Eigen::Vector3d rv = aa.axis() * aa.angle();
        const Eigen::Vector3d& t = o.T_tracker_model.translation;
        std::printf("frame %" PRId64 " t=%.5f %s seen markers=%zu p=(%.4f, %.4f, %.4f) m rv=(%.4f, %.4f, %.4f) rad "
                    "rms=%.2f mm labels=%s\n",
                    frame->frameNumber, frame->time, b.name.c_str(), o.matchedCount, t.x(), t.y(), t.z(), rv.x(),
                    rv.y(), rv.z(), 1e3 * o.rmsResidual, wrong == 0 ? "agree" : "WRONG");
      }
    }
  }
  if (s == Status::kParseError) {
    reportReaderError(reader, options.file);
    return kExitBadInput;
  }
  bool anyWrong = false;
  for (const Body& b : bodies) {
    const double maxRms = b.rms.empty() ? 0.0 : *std::max_element(b.rms.begin(), b.rms.end());
    std::printf("summary %s: seen %zu/%zu frames, wrong labels %zu (in %zu frames), rms median %.2f mm max %.2f mm",
                b.name.c_str(), b.seen, frames, b.wrongLabels, b.wrongFrames, 1e3 * median(b.rms), 1e3 * maxRms);
    for (const auto& [reason, count] : b.notSeenReasons) std::printf(", %s %zu", reason.c_str(), count);
    std::printf("\n");
    anyWrong = anyWrong || b.wrongLabels > 0;
  }
  return anyWrong ? kExitDiffers : kExitOk;
}

}  // namespace

void registerCommand_track(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("track", "label and fit rigid bodies from the unlabelled markers of a TRC file");
  auto options = std::make_shared<TrackOptions>();
  cmd->add_option("file", options->file, "TRC file")->required();
  cmd->add_option("--body", options->bodies, "NAME=MARKER,MARKER,... (3 to 8 markers; repeat for more bodies)")
      ->required();
  cmd->add_option("--tolerance", options->toleranceMm, "distance tolerance for labelling [mm]")
      ->check(finiteIn(0.01, 1000.0));
  cmd->add_option("--max-rms", options->maxRmsMm, "largest accepted fit residual [mm]")->check(finiteIn(0.01, 1000.0));
  cmd->add_option("--min-markers", options->minMarkers, "fewest matched markers for a body to count as seen")
      ->check(integerIn(static_cast<long long>(limits::kMinMarkersPerObject),
                        static_cast<long long>(limits::kMaxMarkersPerObject)));
  cmd->add_option("--seed", options->seed, "seed of the shuffle of each frame's markers");
  cmd->add_flag("--summary-only", options->summaryOnly, "print only the summary lines");
  describeExitCodes(cmd);
  cmd->callback([options] { setExitCode(runTrack(*options)); });
}

}  // namespace namo::sim_host
