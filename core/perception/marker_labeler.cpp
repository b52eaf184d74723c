#include "core/perception/marker_labeler.hpp"

#include <bit>
#include <cmath>

namespace namo::perception {

namespace {

using common::Status;
constexpr std::size_t kN = limits::kMaxMarkersPerObject;
// Tie keys (Search::leafKey): anchor in bits 61.., marker in 52..60, leaf
// sequence number below.
static_assert(kN <= 8 && limits::kMaxMarkersPerFrame <= 512, "tie key fields");

Eigen::Vector3d position(const MarkerFrame& frame, std::size_t i) {
  const Marker& m = frame.markers[i];
  return {m.x, m.y, m.z};
}

double distanceSquared(const Marker& a, const Marker& b) {
  const double dx = a.x - b.x;
  const double dy = a.y - b.y;
  const double dz = a.z - b.z;
  return dx * dx + dy * dy + dz * dz;
}

// Bin of a squared distance [m^2] for the anchor prefilter. Monotonic in
// d2 (correctly rounded sqrt and product, truncation, clamp), so a distance
// inside a float band [lowF, highF] always lands in
// [distanceBin(lowF), distanceBin(highF)] on every target.
std::size_t distanceBin(float d2, float scale) {
  const float q = std::sqrt(d2) * scale;
  return q < static_cast<float>(kLabelDistanceBins - 1) ? static_cast<std::size_t>(q) : kLabelDistanceBins - 1;
}

// Index of the triangle a < b < c among the 56 of 8 markers.
std::size_t triangleIndex(std::size_t a, std::size_t b, std::size_t c) {
  std::size_t index = 0;
  for (std::size_t x = 0; x < kN; ++x) {
    for (std::size_t y = x + 1; y < kN; ++y) {
      for (std::size_t z = y + 1; z < kN; ++z) {
        if (x == a && y == b && z == c) return index;
        ++index;
      }
    }
  }
  return index;
}

struct Triangle {
  double side[3];  // ascending [m]
  std::size_t index;
};

void sortThree(double* s) {
  if (s[0] > s[1]) { const double t = s[0]; s[0] = s[1]; s[1] = t; }
  if (s[1] > s[2]) { const double t = s[1]; s[1] = s[2]; s[2] = t; }
  if (s[0] > s[1]) { const double t = s[0]; s[0] = s[1]; s[1] = t; }
}

std::size_t triangles(const MarkerTemplate& t, Triangle* out) {
  std::size_t n = 0;
  for (std::size_t a = 0; a < t.count; ++a) {
    for (std::size_t b = a + 1; b < t.count; ++b) {
      for (std::size_t c = b + 1; c < t.count; ++c) {
        Triangle& tri = out[n++];
        tri.side[0] = (t.p_model[a] - t.p_model[b]).norm();
        tri.side[1] = (t.p_model[b] - t.p_model[c]).norm();
        tri.side[2] = (t.p_model[a] - t.p_model[c]).norm();
        sortThree(tri.side);
        tri.index = triangleIndex(a, b, c);
      }
    }
  }
  return n;
}

// Sides of two triangles within margin of each other, in sorted order.
bool congruent(const Triangle& a, const Triangle& b, double margin) {
  return std::fabs(a.side[0] - b.side[0]) <= margin && std::fabs(a.side[1] - b.side[1]) <= margin &&
         std::fabs(a.side[2] - b.side[2]) <= margin;
}

Status checkSettings(const LabelSettings& settings) {
  const double tol = settings.distanceTolerance;
  if (settings.minMatchedMarkers < limits::kMinMarkersPerObject ||
      settings.minMatchedMarkers > limits::kMaxMarkersPerObject) {
    return Status::kInvalidArgument;
  }
  if (!std::isfinite(tol) || !(tol > 0.0) || !std::isfinite(settings.fit.maxRmsResidual) ||
      !(settings.fit.maxRmsResidual > 0.0)) {
    return Status::kInvalidArgument;
  }
  return Status::kOk;
}

// Sorts the valid markers of a frame by ascending x into byX and returns
// how many there are: a bucket pass (the bucket is monotonic in x), then an
// insertion pass that only reorders within buckets.
std::size_t sortValidByX(const MarkerFrame& frame, std::uint16_t* byX) {
  constexpr std::size_t kBuckets = 64;
  std::uint8_t bucketOf[limits::kMaxMarkersPerFrame];
  std::uint16_t bucketStart[kBuckets + 1];
  double xMin = INFINITY;
  double xMax = -INFINITY;
  for (std::size_t i = 0; i < frame.count; ++i) {
    if (!frame.valid[i]) continue;
    const double x = frame.markers[i].x;
    xMin = x < xMin ? x : xMin;
    xMax = x > xMax ? x : xMax;
  }
  double scale = xMax > xMin ? static_cast<double>(kBuckets) / (xMax - xMin) : 0.0;
  if (!std::isfinite(scale)) scale = 0.0;
  for (std::size_t c = 0; c <= kBuckets; ++c) bucketStart[c] = 0;
  for (std::size_t i = 0; i < frame.count; ++i) {
    if (!frame.valid[i]) continue;
    const double q = (frame.markers[i].x - xMin) * scale;
    const std::size_t c = q < static_cast<double>(kBuckets - 1) ? static_cast<std::size_t>(q) : kBuckets - 1;
    bucketOf[i] = static_cast<std::uint8_t>(c);
    ++bucketStart[c + 1];
  }
  for (std::size_t c = 0; c < kBuckets; ++c) bucketStart[c + 1] = static_cast<std::uint16_t>(bucketStart[c + 1] + bucketStart[c]);
  const std::size_t sorted = bucketStart[kBuckets];
  for (std::size_t i = 0; i < frame.count; ++i) {
    if (frame.valid[i]) byX[bucketStart[bucketOf[i]]++] = static_cast<std::uint16_t>(i);
  }
  for (std::size_t a = 1; a < sorted; ++a) {
    const std::uint16_t i = byX[a];
    const double x = frame.markers[i].x;
    std::size_t at = a;
    while (at > 0 && frame.markers[byX[at - 1]].x > x) {
      byX[at] = byX[at - 1];
      --at;
    }
    byX[at] = i;
  }
  return sorted;
}

// The pairs of valid markers within a radius. With the markers by
// ascending x, a pair farther apart in x than the radius is farther apart
// in space, so each marker only sweeps forward until the x gap alone
// exceeds it.
struct PairSweep {
  const MarkerFrame& frame;
  const std::uint16_t* byX;  // valid markers by ascending x (sortValidByX)
  std::size_t sorted;        // entries of byX
  double radiusSquared;      // [m^2]

  // Calls visit(i, j, d2) for every pair within the radius; stops with
  // false when visit returns false. d2 is bit for bit distanceSquared(marker
  // i, marker j) (differences only change sign), and fl(dx^2) > r2 implies
  // d2 > r2, also for every later marker.
  template <class Visit>
  bool forEachPair(Visit&& visit) const {
    const double r2 = radiusSquared;
    for (std::size_t a = 0; a < sorted; ++a) {
      const std::size_t i = byX[a];
      const Marker& mi = frame.markers[i];
      for (std::size_t b = a + 1; b < sorted; ++b) {
        const std::size_t j = byX[b];
        const Marker& mj = frame.markers[j];
        const double dx = mj.x - mi.x;
        if (dx * dx > r2) break;
        const double d2 = distanceSquared(mi, mj);
        if (d2 > r2) continue;
        if (!visit(i, j, d2)) return false;
      }
    }
    return true;
  }
};

// Neighbour lists of a frame (LabelWorkspace) in four steps: count the
// pairs, lay the lists out, fill them, sort each. cursor[i] is marker i's
// neighbour count after the first step, then its next free list entry.
constexpr std::size_t kNeighbourEntries = 2 * limits::kMaxLabelPairs;
using MarkerCounts = std::uint16_t[limits::kMaxMarkersPerFrame];

// Counts every marker's neighbours into cursor (zeroed by the caller) and
// the pairs into pairs. While they stay clear of the lists (which take the
// first 2 * pairs entries: while 3 * pairs <= kNeighbourEntries), pair p is
// also kept at entry kNeighbourEntries - 1 - p, so that fillLists needs no
// second sweep. kCapacityExceeded beyond kMaxLabelPairs pairs.
Status countPairs(const PairSweep& sweep, LabelWorkspace& ws, MarkerCounts& cursor, std::size_t& pairs) {
  pairs = 0;
  const bool fits = sweep.forEachPair([&](std::size_t i, std::size_t j, double d2) {
    ++pairs;
    if (2 * pairs > kNeighbourEntries) return false;
    if (3 * pairs <= kNeighbourEntries) {
      ws.neighbours[kNeighbourEntries - pairs] =
          LabelNeighbour{static_cast<float>(d2), static_cast<std::uint16_t>(j), static_cast<std::uint16_t>(i)};
    }
    ++cursor[i];
    ++cursor[j];
    return true;
  });
  return fits ? Status::kOk : Status::kCapacityExceeded;
}

// List offsets from the counts (cursor then points at each list's start),
// the crowded markers, and empty distance bins.
void layOutLists(std::size_t markers, MarkerCounts& cursor, LabelWorkspace& ws) {
  const std::size_t words = (markers + 63) / 64;
  for (std::size_t q = 0; q < kLabelDistanceBins; ++q) {
    for (std::size_t w = 0; w < words; ++w) ws.binMembers[q][w] = 0;
  }
  for (std::size_t w = 0; w < words; ++w) ws.crowded[w] = 0;
  ws.neighbourOffset[0] = 0;
  for (std::size_t i = 0; i < markers; ++i) {
    ws.neighbourOffset[i + 1] = static_cast<std::uint16_t>(ws.neighbourOffset[i] + cursor[i]);
    if (cursor[i] > limits::kMaxLabelCandidates) ws.crowded[i / 64] |= std::uint64_t{1} << (i % 64);
    cursor[i] = ws.neighbourOffset[i];
  }
}

// Every pair into both lists and its distance bin: from the pairs
// countPairs kept, else by a second sweep.
void fillLists(const PairSweep& sweep, std::size_t pairs, float binScale, MarkerCounts& cursor, LabelWorkspace& ws) {
  const auto add = [&](std::size_t i, std::size_t j, float d2f) {
    ws.neighbours[cursor[i]++] = LabelNeighbour{d2f, static_cast<std::uint16_t>(j), 0};
    ws.neighbours[cursor[j]++] = LabelNeighbour{d2f, static_cast<std::uint16_t>(i), 0};
    std::uint64_t* bin = ws.binMembers[distanceBin(d2f, binScale)];
    bin[i / 64] |= std::uint64_t{1} << (i % 64);
    bin[j / 64] |= std::uint64_t{1} << (j % 64);
  };
  if (3 * pairs <= kNeighbourEntries) {
    for (std::size_t p = 1; p <= pairs; ++p) {
      const LabelNeighbour kept = ws.neighbours[kNeighbourEntries - p];
      add(kept.unused, kept.other, kept.distanceSquared);
    }
  } else {
    (void)sweep.forEachPair([&](std::size_t i, std::size_t j, double d2) {
      add(i, j, static_cast<float>(d2));
      return true;
    });
  }
}

// Each list by ascending distance, equal distances by index (insertion
// sort: lists are short).
void sortLists(std::size_t markers, LabelWorkspace& ws) {
  for (std::size_t i = 0; i < markers; ++i) {
    LabelNeighbour* list = ws.neighbours + ws.neighbourOffset[i];
    const std::size_t len = ws.neighbourOffset[i + 1] - ws.neighbourOffset[i];
    for (std::size_t x = 1; x < len; ++x) {
      const LabelNeighbour e = list[x];
      std::size_t at = x;
      while (at > 0 && (list[at - 1].distanceSquared > e.distanceSquared ||
                        (list[at - 1].distanceSquared == e.distanceSquared && list[at - 1].other > e.other))) {
        list[at] = list[at - 1];
        --at;
      }
      list[at] = e;
    }
  }
}

// The union of several labellings of one object's n template markers, into
// merged (kN entries); false when two of them disagree on a marker.
bool mergeAgreeing(const ObjectObservation* labellings, std::size_t count, std::size_t n, std::int16_t* merged) {
  for (std::size_t b = 0; b < kN; ++b) merged[b] = -1;
  for (std::size_t t = 0; t < count; ++t) {
    for (std::size_t b = 0; b < n; ++b) {
      const std::int16_t f = labellings[t].frameIndex[b];
      if (f < 0) continue;
      if (merged[b] >= 0 && merged[b] != f) return false;
      for (std::size_t c = 0; c < n; ++c) {
        if (c != b && merged[c] == f) return false;
      }
      merged[b] = f;
    }
  }
  return true;
}

}  // namespace

// Depth-first enumeration of the distance-consistent assignments of one
// object: for each anchor (first matched template marker) and anchor
// marker (its frame marker), the candidates of the later template markers,
// then every consistent choice among them.
struct MarkerLabeler::Search {
  const Prepared& p;
  const MarkerFrame& frame;
  const LabelWorkspace& ws;
  std::size_t minMatched = 0;  // LabelSettings::minMatchedMarkers
  std::size_t n = 0;           // template markers
  std::size_t words = 0;       // 64-bit words of a frame-marker bit set
  std::size_t anchor = 0;
  std::int16_t assign[kN] = {};
  std::int16_t candidates[kN][limits::kMaxLabelCandidates] = {};
  std::size_t candidateCount[kN] = {};
  std::size_t bestCount = 0;
  // The assignments with bestCount markers found so far, and for each the
  // order a scan of every anchor marker in frame index order would have
  // found it in: (anchor, anchor marker, leaf sequence number).
  std::int16_t ties[limits::kMaxLabelTies][kN] = {};
  std::uint64_t tieKeys[limits::kMaxLabelTies] = {};
  std::size_t tieCount = 0;
  std::uint64_t leafKey = 0;  // key of the next leaf of the current anchor marker
  bool overflowTies = false;
  bool overflow = false;
  // Prefilter of the current anchor (searchAnchor): atLeast[m] holds the
  // frame markers with neighbours in the distance bins of m or more
  // template markers after the anchor; done, the markers tried. Members,
  // not locals passed by pointer, so that their stores provably leave n,
  // anchor and words alone (the compiler would reload them otherwise).
  std::uint64_t atLeast[kN][kLabelMarkerWords];
  std::uint64_t done[kLabelMarkerWords];

  Search(const Prepared& prepared, const MarkerFrame& f, const LabelWorkspace& workspace, std::size_t minMatchedMarkers)
      : p(prepared), frame(f), ws(workspace), minMatched(minMatchedMarkers), n(prepared.tmpl.count),
        words((f.count + 63) / 64) {}

  bool used(std::int16_t j, std::size_t upTo) const {
    for (std::size_t c = anchor; c < upTo; ++c) {
      if (assign[c] == j) return true;
    }
    return false;
  }

  void leaf(std::size_t count) {
    if (count < limits::kMinMarkersPerObject) return;
    const std::uint64_t key = leafKey++;
    if (count > bestCount) {
      bestCount = count;
      tieCount = 0;
      overflowTies = false;
    } else if (count < bestCount) {
      return;
    }
    // Each assignment is visited once, so an equal count is a different one.
    if (tieCount == limits::kMaxLabelTies) {
      overflowTies = true;
      return;
    }
    for (std::size_t b = 0; b < n; ++b) ties[tieCount][b] = assign[b];
    tieKeys[tieCount] = key;
    ++tieCount;
  }

  // Ties in key order: the order the frame-order scan finds them in.
  void sortTies() {
    for (std::size_t t = 1; t < tieCount; ++t) {
      for (std::size_t u = t; u > 0 && tieKeys[u - 1] > tieKeys[u]; --u) {
        const std::uint64_t key = tieKeys[u];
        tieKeys[u] = tieKeys[u - 1];
        tieKeys[u - 1] = key;
        for (std::size_t b = 0; b < kN; ++b) {
          const std::int16_t f = ties[u][b];
          ties[u][b] = ties[u - 1][b];
          ties[u - 1][b] = f;
        }
      }
    }
  }

  void recurse(std::size_t b, std::size_t count) {
    if (b == n) {
      leaf(count);
      return;
    }
    // Assignments with fewer markers than the best cannot change the answer.
    const std::size_t reachable = count + (n - b);
    if (reachable < bestCount || reachable < limits::kMinMarkersPerObject) return;
    for (std::size_t k = 0; k < candidateCount[b]; ++k) {
      const std::int16_t j = candidates[b][k];
      if (used(j, b)) continue;
      bool consistent = true;
      for (std::size_t c = anchor + 1; c < b && consistent; ++c) {
        if (assign[c] < 0) continue;
        const double d2 = distanceSquared(frame.markers[static_cast<std::size_t>(j)],
                                          frame.markers[static_cast<std::size_t>(assign[c])]);
        consistent = d2 >= p.lowSquared[c][b] && d2 <= p.highSquared[c][b];
      }
      if (!consistent) continue;
      assign[b] = j;
      recurse(b + 1, count + 1);
      assign[b] = -1;
    }
    recurse(b + 1, count);
  }

  // Candidates of anchor marker i for each later template marker: the
  // neighbours of i at the right distance from it. Both lists are sorted by
  // distance: merge. Returns how many later template markers have one.
  std::size_t collectCandidates(std::size_t i) {
    std::size_t withCandidates = 0;
    const std::uint8_t* order = p.byDistance[anchor];
    const float* lowF = p.lowSquaredF[anchor];
    const float* highF = p.highSquaredF[anchor];
    const std::size_t later = n - 1 - anchor;
    const Marker& anchorMarker = frame.markers[i];
    std::size_t first = 0;
    const LabelNeighbour* nb = ws.neighbours + ws.neighbourOffset[i];
    const LabelNeighbour* end = ws.neighbours + ws.neighbourOffset[i + 1];
    for (; nb != end; ++nb) {
      const float d2f = nb->distanceSquared;
      while (first < later && highF[order[first]] < d2f) ++first;
      if (first == later) break;  // farther than every template distance
      if (lowF[order[first]] > d2f) continue;
      double d2 = -1.0;  // exact distance, computed on the first float match
      for (std::size_t t = first; t < later && lowF[order[t]] <= d2f; ++t) {
        const std::size_t b = order[t];
        if (d2f > highF[b]) continue;
        if (d2 < 0.0) d2 = distanceSquared(anchorMarker, frame.markers[nb->other]);
        if (d2 < p.lowSquared[anchor][b] || d2 > p.highSquared[anchor][b]) continue;
        if (candidateCount[b] == limits::kMaxLabelCandidates) {
          overflow = true;
          continue;
        }
        if (candidateCount[b] == 0) ++withCandidates;
        candidates[b][candidateCount[b]++] = static_cast<std::int16_t>(nb->other);
      }
    }
    return withCandidates;
  }

  // Every assignment with frame marker i as template marker `anchor`.
  void tryAnchorMarker(std::size_t i) {
    for (std::size_t b = 0; b < n; ++b) {
      assign[b] = -1;
      candidateCount[b] = 0;
    }
    assign[anchor] = static_cast<std::int16_t>(i);
    // Leaves of one anchor marker come in depth-first order; the marker and
    // the anchor rank them against other anchor markers' leaves.
    leafKey = (std::uint64_t{anchor} << 61) | (std::uint64_t{i} << 52);
    const std::size_t withCandidates = collectCandidates(i);
    if (1 + withCandidates < minMatched || 1 + withCandidates < bestCount) return;
    recurse(anchor + 1, 1);
  }

  // atLeast[m] for m = 0 .. n - 1 - anchor.
  void binLevels() {
    const std::size_t later = n - 1 - anchor;
    for (std::size_t w = 0; w < words; ++w) {
      atLeast[0][w] = ~std::uint64_t{0};
      for (std::size_t m = 1; m <= later; ++m) atLeast[m][w] = 0;
      for (std::size_t b = anchor + 1; b < n; ++b) {
        std::uint64_t members = 0;
        for (std::size_t q = p.binLow[anchor][b]; q <= p.binHigh[anchor][b]; ++q) members |= ws.binMembers[q][w];
        for (std::size_t m = later; m >= 1; --m) atLeast[m][w] |= atLeast[m - 1][w] & members;
      }
    }
  }

  // The anchor markers of the current anchor, prefiltered. tryAnchorMarker
  // needs max(minMatched, bestCount) - 1 later markers with candidates, so
  // markers below that level (binLevels) cannot add an assignment that
  // counts, and without a crowded neighbour list they cannot overflow
  // either: they are skipped. The best-placed markers go first, so
  // bestCount rises early and the level rises with it. The outcome does not
  // depend on this order: every assignment with the final count is still
  // found (each branch pruned could not reach it), and sortTies restores
  // the order of a scan in frame index order.
  void searchAnchor() {
    binLevels();
    for (std::size_t w = 0; w < words; ++w) done[w] = 0;
    for (std::size_t m = n - 1 - anchor; m >= 1; --m) {
      const std::size_t need = (bestCount > minMatched ? bestCount : minMatched) - 1;
      if (m < need) break;
      for (std::size_t w = 0; w < words; ++w) {
        std::uint64_t pending = atLeast[m][w] & ~done[w];
        done[w] |= pending;
        for (; pending != 0; pending &= pending - 1) {
          tryAnchorMarker(64 * w + static_cast<std::size_t>(std::countr_zero(pending)));
        }
      }
    }
    for (std::size_t w = 0; w < words; ++w) {
      for (std::uint64_t pending = ws.crowded[w] & ~done[w]; pending != 0; pending &= pending - 1) {
        tryAnchorMarker(64 * w + static_cast<std::size_t>(std::countr_zero(pending)));
      }
    }
  }

  void run() {
    for (std::size_t a = 0; a + limits::kMinMarkersPerObject <= n; ++a) {
      if (n - a < bestCount) break;  // cannot reach the best any more
      anchor = a;
      searchAnchor();
    }
    sortTies();
  }

  // A best assignment of exactly three markers on a triangle congruent to
  // one of another template: three markers of that object would match too.
  bool threeMarkerTieIsShared() const {
    if (bestCount != limits::kMinMarkersPerObject) return false;
    for (std::size_t t = 0; t < tieCount; ++t) {
      std::size_t matched[3] = {0, 0, 0};
      std::size_t m = 0;
      for (std::size_t b = 0; b < n; ++b) {
        if (ties[t][b] >= 0) matched[m++] = b;
      }
      if ((p.sharedTriangles >> triangleIndex(matched[0], matched[1], matched[2])) & 1U) return true;
    }
    return false;
  }
};

const char* toString(LabelOutcome outcome) {
  switch (outcome) {
    case LabelOutcome::kSeen: return "seen";
    case LabelOutcome::kTooFewMarkers: return "too_few_markers";
    case LabelOutcome::kAmbiguous: return "ambiguous";
    case LabelOutcome::kConflict: return "conflict";
    case LabelOutcome::kResidualTooHigh: return "residual_too_high";
    case LabelOutcome::kDegenerate: return "degenerate";
  }
  return "unknown";
}

double MarkerLabeler::Prepared::setBands(double tol) {
  for (std::size_t a = 0; a < kN; ++a) {
    for (std::size_t b = 0; b < kN; ++b) {
      lowSquared[a][b] = 0.0;
      highSquared[a][b] = -1.0;  // empty band for unused entries
      lowSquaredF[a][b] = 0.0F;
      highSquaredF[a][b] = -1.0F;
    }
  }
  double maxDistance = 0.0;
  for (std::size_t a = 0; a < tmpl.count; ++a) {
    for (std::size_t b = 0; b < tmpl.count; ++b) {
      if (a == b) continue;
      const double d = (tmpl.p_model[a] - tmpl.p_model[b]).norm();
      const double lo = d - tol;  // > 0: markers are at least 2 tol apart
      const double hi = d + tol;
      lowSquared[a][b] = lo * lo;
      highSquared[a][b] = hi * hi;
      lowSquaredF[a][b] = static_cast<float>(lowSquared[a][b]);
      highSquaredF[a][b] = static_cast<float>(highSquared[a][b]);
      if (d > maxDistance) maxDistance = d;
    }
  }
  return maxDistance;
}

void MarkerLabeler::Prepared::sortByDistance() {
  for (std::size_t a = 0; a < tmpl.count; ++a) {
    std::size_t m = 0;
    for (std::size_t b = a + 1; b < tmpl.count; ++b) {
      // Insertion by distance; equal distances keep index order.
      std::size_t at = m;
      while (at > 0 && highSquared[a][byDistance[a][at - 1]] > highSquared[a][b]) {
        byDistance[a][at] = byDistance[a][at - 1];
        --at;
      }
      byDistance[a][at] = static_cast<std::uint8_t>(b);
      ++m;
    }
  }
}

void MarkerLabeler::Prepared::setBins(float binScale) {
  for (std::size_t a = 0; a < kN; ++a) {
    for (std::size_t b = 0; b < kN; ++b) {
      const bool used = a != b && a < tmpl.count && b < tmpl.count;
      binLow[a][b] = static_cast<std::uint8_t>(used ? distanceBin(lowSquaredF[a][b], binScale) : 1);
      binHigh[a][b] = static_cast<std::uint8_t>(used ? distanceBin(highSquaredF[a][b], binScale) : 0);
    }
  }
}

// Triangles shared between templates: sides matching in sorted order within
// 2 tol (the best correspondence of two triangles' sides is the sorted one,
// so this catches every congruence up to the margin). Each side of a false
// match is within tol of one template and within the noise (taken as up to
// 2 tol) of the other: margin 3 tol.
void MarkerLabeler::markSharedTriangles(std::size_t count, double tol) {
  constexpr std::size_t kTriangles = 56;
  for (std::size_t k = 0; k < count; ++k) m_templates[k].sharedTriangles = 0;
  for (std::size_t k = 0; k < count; ++k) {
    Triangle mine[kTriangles];
    const std::size_t nk = triangles(m_templates[k].tmpl, mine);
    for (std::size_t j = k + 1; j < count; ++j) {
      Triangle theirs[kTriangles];
      const std::size_t nj = triangles(m_templates[j].tmpl, theirs);
      for (std::size_t x = 0; x < nk; ++x) {
        for (std::size_t y = 0; y < nj; ++y) {
          if (!congruent(mine[x], theirs[y], 3.0 * tol)) continue;
          m_templates[k].sharedTriangles |= std::uint64_t{1} << mine[x].index;
          m_templates[j].sharedTriangles |= std::uint64_t{1} << theirs[y].index;
        }
      }
    }
  }
}

Status MarkerLabeler::configure(const MarkerTemplate* templates, std::size_t count, const LabelSettings& settings) {
  m_count = 0;
  if (count > limits::kMaxTrackedObjects) return Status::kCapacityExceeded;
  if (count > 0 && templates == nullptr) return Status::kInvalidArgument;
  NAMO_TRY(checkSettings(settings));
  const double tol = settings.distanceTolerance;
  double maxDiameter = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    // Markers closer than the tolerance could swap labels: refuse them.
    NAMO_TRY(validateTemplate(templates[k], 2.0 * tol) == Status::kOk ? Status::kOk : Status::kInvalidArgument);
    Prepared& p = m_templates[k];
    p.tmpl = templates[k];
    const double diameter = p.setBands(tol);
    if (diameter > maxDiameter) maxDiameter = diameter;
    p.sortByDistance();
  }
  markSharedTriangles(count, tol);
  m_settings = settings;
  m_count = count;
  const double r = maxDiameter + tol;
  m_neighbourRadiusSquared = r * r;
  m_binScale = static_cast<float>(static_cast<double>(kLabelDistanceBins) / r);
  for (std::size_t k = 0; k < count; ++k) m_templates[k].setBins(m_binScale);
  return Status::kOk;
}

void MarkerLabeler::labelObject(std::size_t object, const MarkerFrame& frame, const LabelWorkspace& ws,
                                ObjectObservation& out) const {
  const Prepared& p = m_templates[object];
  Search s(p, frame, ws, m_settings.minMatchedMarkers);
  s.run();
  chooseAssignment(p, frame, s, out);
}

void MarkerLabeler::chooseAssignment(const Prepared& p, const MarkerFrame& frame, const Search& s,
                                     ObjectObservation& out) const {
  out = ObjectObservation{};
  if (s.overflow || s.overflowTies) {
    out.outcome = LabelOutcome::kAmbiguous;
    return;
  }
  if (s.bestCount < m_settings.minMatchedMarkers) {
    out.outcome = LabelOutcome::kTooFewMarkers;
    return;
  }
  if (s.threeMarkerTieIsShared()) {
    out.outcome = LabelOutcome::kAmbiguous;
    return;
  }
  // Every equally good assignment must pass the rigid fit to count: a
  // mirror-image labelling matches all distances but not a rotation.
  ObjectObservation passing[limits::kMaxLabelTies];
  std::size_t passed = 0;
  ObjectObservation closestFailure;
  for (std::size_t t = 0; t < s.tieCount; ++t) {
    ObjectObservation candidate;
    fitAssignment(p, frame, s.ties[t], candidate);
    if (candidate.seen()) {
      passing[passed++] = candidate;
    } else if (t == 0 || candidate.rmsResidual < closestFailure.rmsResidual) {
      closestFailure = candidate;  // reported when nothing passes
    }
  }
  if (passed == 0) {
    out = closestFailure;
  } else if (passed == 1) {
    out = passing[0];
  } else {
    chooseAmongFits(p, frame, passing, passed, out);
  }
}

// Several assignments fit. If they never disagree on a marker (subsets of
// one labelling whose union broke the tolerance on some pair, e.g. skin
// moving on a body), the labels are certain: the union when it fits, else
// the best-fitting one. Any disagreement is ambiguity.
void MarkerLabeler::chooseAmongFits(const Prepared& p, const MarkerFrame& frame, const ObjectObservation* passing,
                                    std::size_t passed, ObjectObservation& out) const {
  std::int16_t merged[kN];
  if (!mergeAgreeing(passing, passed, p.tmpl.count, merged)) {
    out.outcome = LabelOutcome::kAmbiguous;
    return;
  }
  ObjectObservation unionFit;
  fitAssignment(p, frame, merged, unionFit);
  if (unionFit.seen()) {
    out = unionFit;
    return;
  }
  std::size_t bestFit = 0;
  for (std::size_t t = 1; t < passed; ++t) {
    if (passing[t].rmsResidual < passing[bestFit].rmsResidual) bestFit = t;
  }
  out = passing[bestFit];
}

void MarkerLabeler::fitAssignment(const Prepared& p, const MarkerFrame& frame, const std::int16_t* assign,
                                  ObjectObservation& out) const {
  out = ObjectObservation{};
  Eigen::Vector3d model[kN];
  Eigen::Vector3d observed[kN];
  std::size_t m = 0;
  for (std::size_t b = 0; b < p.tmpl.count; ++b) {
    out.frameIndex[b] = assign[b];
    if (assign[b] < 0) continue;
    model[m] = p.tmpl.p_model[b];
    observed[m] = position(frame, static_cast<std::size_t>(assign[b]));
    ++m;
  }
  out.matchedCount = m;
  RigidFitResult fit;
  const Status status = solveRigidFit(RigidFitInput{model, observed, m}, m_settings.fit, fit);
  out.rmsResidual = fit.rmsResidual;
  out.rotationSigma = fit.rotationSigma;
  if (status == Status::kOk) {
    out.outcome = LabelOutcome::kSeen;
    out.T_tracker_model = fit.T_observed_model;
  } else if (status == Status::kOutOfRange) {
    out.outcome = LabelOutcome::kResidualTooHigh;
  } else {
    out.outcome = LabelOutcome::kDegenerate;
  }
}

Status MarkerLabeler::buildNeighbours(const MarkerFrame& frame, LabelWorkspace& ws) const {
  std::uint16_t byX[limits::kMaxMarkersPerFrame];
  const PairSweep sweep{frame, byX, sortValidByX(frame, byX), m_neighbourRadiusSquared};
  ws.neighbourCount = 0;
  MarkerCounts cursor;
  for (std::size_t i = 0; i < frame.count; ++i) cursor[i] = 0;
  std::size_t pairs = 0;
  NAMO_TRY(countPairs(sweep, ws, cursor, pairs));
  layOutLists(frame.count, cursor, ws);
  fillLists(sweep, pairs, m_binScale, cursor, ws);
  ws.neighbourCount = 2 * pairs;
  sortLists(frame.count, ws);
  return Status::kOk;
}

Status MarkerLabeler::label(const MarkerFrame& frame, LabelWorkspace& ws, LabelResult& result) const {
  result.objectCount = m_count;
  result.seenCount = 0;
  for (std::size_t k = 0; k < m_count; ++k) result.objects[k] = ObjectObservation{};
  if (frame.count > limits::kMaxMarkersPerFrame) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < frame.count; ++i) {
    if (!frame.valid[i]) continue;
    const Marker& mk = frame.markers[i];
    if (!std::isfinite(mk.x) || !std::isfinite(mk.y) || !std::isfinite(mk.z)) return Status::kInvalidArgument;
  }

  NAMO_TRY(buildNeighbours(frame, ws));
  for (std::size_t k = 0; k < m_count; ++k) labelObject(k, frame, ws, result.objects[k]);

  // A marker claimed by two seen objects: neither pose can be trusted.
  std::int16_t owner[limits::kMaxMarkersPerFrame];
  for (std::size_t i = 0; i < frame.count; ++i) owner[i] = -1;
  for (std::size_t k = 0; k < m_count; ++k) {
    const ObjectObservation& o = result.objects[k];
    if (!o.seen()) continue;
    for (std::size_t b = 0; b < kN; ++b) {
      if (o.frameIndex[b] < 0) continue;
      std::int16_t& w = owner[static_cast<std::size_t>(o.frameIndex[b])];
      w = w == -1 ? static_cast<std::int16_t>(k) : std::int16_t{-2};
    }
  }
  for (std::size_t k = 0; k < m_count; ++k) {
    ObjectObservation& o = result.objects[k];
    if (!o.seen()) continue;
    bool conflict = false;
    for (std::size_t b = 0; b < kN; ++b) {
      if (o.frameIndex[b] >= 0 && owner[static_cast<std::size_t>(o.frameIndex[b])] == -2) conflict = true;
    }
    if (conflict) {
      o = ObjectObservation{};
      o.outcome = LabelOutcome::kConflict;
    } else {
      ++result.seenCount;
    }
  }
  return Status::kOk;
}

}  // namespace namo::perception
