// Marker labelling (paper section 4.2): which markers of an unlabelled frame
// belong to which object, and each object's pose from them.
//
// For every object the labeller enumerates all assignments of frame markers
// to template markers whose pairwise distances match the template's within
// a tolerance (markers may be missing, spurious markers may be present). The
// assignment with the most markers wins; a different assignment with as
// many markers is ambiguity, and a marker claimed by two objects is a
// conflict: both give "not seen", never a guessed pose. The winner must
// then fit rigidly (Kabsch) within the residual threshold, which also
// rejects mirror-image matches that distances alone cannot tell apart.
// Three markers carry only three distances: a match of exactly three is
// refused when that triangle of the template is congruent (within twice
// the tolerance plus noise, 3 tol) to a triangle of another template, because three markers
// of the other object would match it just as well.
// Search order is fixed (template index, then frame index), so results are
// deterministic; they do not depend on the order of markers in the frame.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/perception/marker_frame.hpp"
#include "core/perception/marker_template.hpp"
#include "core/perception/rigid_fit.hpp"

namespace namo::perception {

struct LabelSettings {
  // Largest |frame distance - template distance| for a marker pair [m].
  // With 1 mm noise per axis a distance has about 1.4 mm standard
  // deviation: 6 mm is 4.2 sigma. Templates should keep their pairwise
  // distances more than twice this apart from each other's.
  double distanceTolerance = 0.006;
  // Fewest matched markers that make an object seen (3 .. 8). Three carry
  // only three distances: in heavy clutter a spurious marker can complete
  // two real ones into a false triangle; 4 removes that at the cost of
  // objects with only three markers in view.
  std::size_t minMatchedMarkers = 3;
  RigidFitSettings fit;
};

enum class LabelOutcome : std::uint8_t {
  kSeen = 0,
  kTooFewMarkers = 1,    // fewer than minMatchedMarkers (at least 3) matched
  kAmbiguous = 2,        // two different assignments explain the frame equally well (distances and fit)
  kConflict = 3,         // a marker was also claimed by another object
  kResidualTooHigh = 4,  // the best assignment does not fit rigidly
  kDegenerate = 5,       // the matched markers are collinear or too close to fix the rotation
};

[[nodiscard]] const char* toString(LabelOutcome outcome);

// One object's labelling result.
struct ObjectObservation {
  LabelOutcome outcome = LabelOutcome::kTooFewMarkers;
  std::size_t matchedCount = 0;
  // Frame marker index for each template marker; -1 where unmatched. Filled
  // for kSeen, kResidualTooHigh and kDegenerate, else all -1.
  std::int16_t frameIndex[limits::kMaxMarkersPerObject] = {-1, -1, -1, -1, -1, -1, -1, -1};
  RigidTransform3 T_tracker_model;  // valid for kSeen only
  double rmsResidual = 0.0;         // [m], for kSeen and kResidualTooHigh
  double rotationSigma = 0.0;       // [rad] predicted rotation error of the fit (RigidFitResult)

  [[nodiscard]] bool seen() const { return outcome == LabelOutcome::kSeen; }
};
static_assert(limits::kMaxMarkersPerObject == 8, "frameIndex initialiser lists 8 entries");

struct LabelResult {
  std::size_t objectCount = 0;
  std::size_t seenCount = 0;
  ObjectObservation objects[limits::kMaxTrackedObjects];
};

// One nearby marker of a frame marker. The squared distance is stored as a
// float for a compact, sequential scan; rounding is monotonic, so a float
// band test never rejects a pair the exact (double) test accepts, and every
// float match is confirmed in double.
struct LabelNeighbour {
  float distanceSquared = 0.0F;  // [m^2]
  std::uint16_t other = 0;       // frame marker index
  std::uint16_t unused = 0;      // explicit padding (no uninitialised bytes)
};

// Distance bins of the anchor prefilter: the neighbour radius split into
// this many bins (about 3.5 mm each for a 0.9 m radius, finer than the
// 12 mm band of a template distance, so few wrong markers pass).
inline constexpr std::size_t kLabelDistanceBins = 256;
static_assert(kLabelDistanceBins <= 256, "bin indices are stored as std::uint8_t");
// 64-bit words of one frame-marker bit set.
inline constexpr std::size_t kLabelMarkerWords = (limits::kMaxMarkersPerFrame + 63) / 64;

// Per-frame scratch: for each frame marker its neighbours within the
// largest template diameter, by ascending distance (ties by index), and
// bit sets of the markers with a neighbour in each distance bin (8 KiB).
// About 137 KiB: the caller owns it (static storage on the firmware).
struct LabelWorkspace {
  std::size_t neighbourCount = 0;  // entries used (twice the nearby pairs)
  std::uint16_t neighbourOffset[limits::kMaxMarkersPerFrame + 1];
  LabelNeighbour neighbours[2 * limits::kMaxLabelPairs];
  // Bit i % 64 of binMembers[q][i / 64]: frame marker i has a neighbour
  // whose distance falls in bin q. An anchor needs neighbours in the bins of
  // enough template distances; the others are skipped without a merge.
  std::uint64_t binMembers[kLabelDistanceBins][kLabelMarkerWords];
  // Markers with more neighbours than kMaxLabelCandidates: their candidate
  // lists could overflow (ambiguity), so they are never skipped.
  std::uint64_t crowded[kLabelMarkerWords];
};

class MarkerLabeler {
 public:
  // Prepares templates (copied). kInvalidArgument for a bad template or
  // settings, kCapacityExceeded for more than kMaxTrackedObjects.
  [[nodiscard]] common::Status configure(const MarkerTemplate* templates, std::size_t count,
                                         const LabelSettings& settings);

  // Labels one frame (positions in the tracker frame [m]). Every configured
  // object gets an observation in result.objects, in template order.
  // kInvalidArgument: frame count above capacity or a valid marker with a
  // non-finite coordinate; kCapacityExceeded: more than kMaxLabelPairs
  // nearby pairs (a pathologically dense cloud). On failure no object is seen.
  [[nodiscard]] common::Status label(const MarkerFrame& frame, LabelWorkspace& workspace,
                                     LabelResult& result) const;

  [[nodiscard]] std::size_t objectCount() const { return m_count; }
  [[nodiscard]] const MarkerTemplate& markerTemplate(std::size_t i) const { return m_templates[i].tmpl; }
  [[nodiscard]] const LabelSettings& settings() const { return m_settings; }

 private:
  struct Prepared {
    MarkerTemplate tmpl;
    // Accepted squared frame distance band per template pair [m^2].
    double lowSquared[limits::kMaxMarkersPerObject][limits::kMaxMarkersPerObject];
    double highSquared[limits::kMaxMarkersPerObject][limits::kMaxMarkersPerObject];
    // The same bands rounded to float, for the neighbour prefilter.
    float lowSquaredF[limits::kMaxMarkersPerObject][limits::kMaxMarkersPerObject];
    float highSquaredF[limits::kMaxMarkersPerObject][limits::kMaxMarkersPerObject];
    // Bit t set: triangle t (see triangleIndex) is congruent to one of
    // another template, so three markers alone cannot identify this object.
    std::uint64_t sharedTriangles = 0;
    // For anchor marker a: the markers b > a sorted by template distance
    // (count - 1 - a entries), to merge against distance-sorted neighbours.
    std::uint8_t byDistance[limits::kMaxMarkersPerObject][limits::kMaxMarkersPerObject];
    // Distance bins (distanceBin) of the float bands, for the prefilter.
    std::uint8_t binLow[limits::kMaxMarkersPerObject][limits::kMaxMarkersPerObject];
    std::uint8_t binHigh[limits::kMaxMarkersPerObject][limits::kMaxMarkersPerObject];

    // The steps of configure, in order, for tmpl: the distance bands
    // (returns the largest marker distance [m]), byDistance, the bins.
    double setBands(double tolerance);
    void sortByDistance();
    void setBins(float binScale);
  };
  // One object's search for distance-consistent assignments (marker_labeler.cpp).
  struct Search;

  void markSharedTriangles(std::size_t count, double tolerance);
  [[nodiscard]] common::Status buildNeighbours(const MarkerFrame& frame, LabelWorkspace& ws) const;
  void labelObject(std::size_t object, const MarkerFrame& frame, const LabelWorkspace& ws,
                   ObjectObservation& out) const;
  void chooseAssignment(const Prepared& p, const MarkerFrame& frame, const Search& s, ObjectObservation& out) const;
  void chooseAmongFits(const Prepared& p, const MarkerFrame& frame, const ObjectObservation* passing,
                       std::size_t passed, ObjectObservation& out) const;
  void fitAssignment(const Prepared& p, const MarkerFrame& frame, const std::int16_t* assign,
                     ObjectObservation& out) const;

  Prepared m_templates[limits::kMaxTrackedObjects];
  std::size_t m_count = 0;
  LabelSettings m_settings;
  double m_neighbourRadiusSquared = 0.0;  // [m^2] largest diameter plus tolerance, squared
  float m_binScale = 0.0F;                // [1/m] distance to bin index
};

}  // namespace namo::perception
