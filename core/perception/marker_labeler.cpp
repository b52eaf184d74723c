#include "core/perception/marker_labeler.hpp"

#include <cmath>

namespace namo::perception {

namespace {

using common::Status;
constexpr std::size_t kN = limits::kMaxMarkersPerObject;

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

// Depth-first enumeration of distance-consistent assignments for one object
// and one anchor (first matched template marker).
struct Search {
  const double (*low)[kN] = nullptr;
  const double (*high)[kN] = nullptr;
  const MarkerFrame* frame = nullptr;
  std::size_t n = 0;
  std::size_t anchor = 0;
  std::int16_t assign[kN] = {};
  std::int16_t candidates[kN][limits::kMaxLabelCandidates] = {};
  std::size_t candidateCount[kN] = {};
  std::size_t bestCount = 0;
  // The assignments with bestCount markers found so far.
  std::int16_t ties[limits::kMaxLabelTies][kN] = {};
  std::size_t tieCount = 0;
  bool overflowTies = false;
  bool overflow = false;

  bool used(std::int16_t j, std::size_t upTo) const {
    for (std::size_t c = anchor; c < upTo; ++c) {
      if (assign[c] == j) return true;
    }
    return false;
  }

  void leaf(std::size_t count) {
    if (count < limits::kMinMarkersPerObject) return;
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
    ++tieCount;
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
        const double d2 = distanceSquared(frame->markers[static_cast<std::size_t>(j)],
                                          frame->markers[static_cast<std::size_t>(assign[c])]);
        consistent = d2 >= low[c][b] && d2 <= high[c][b];
      }
      if (!consistent) continue;
      assign[b] = j;
      recurse(b + 1, count + 1);
      assign[b] = -1;
    }
    recurse(b + 1, count);
  }
};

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

}  // namespace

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

Status MarkerLabeler::configure(const MarkerTemplate* templates, std::size_t count, const LabelSettings& settings) {
  m_count = 0;
  if (count > limits::kMaxTrackedObjects) return Status::kCapacityExceeded;
  if (count > 0 && templates == nullptr) return Status::kInvalidArgument;
  const double tol = settings.distanceTolerance;
  if (settings.minMatchedMarkers < limits::kMinMarkersPerObject ||
      settings.minMatchedMarkers > limits::kMaxMarkersPerObject) {
    return Status::kInvalidArgument;
  }
  if (!std::isfinite(tol) || !(tol > 0.0) || !std::isfinite(settings.fit.maxRmsResidual) ||
      !(settings.fit.maxRmsResidual > 0.0)) {
    return Status::kInvalidArgument;
  }
  double maxDiameter = 0.0;
  for (std::size_t k = 0; k < count; ++k) {
    const MarkerTemplate& t = templates[k];
    // Markers closer than the tolerance could swap labels: refuse them.
    NAMO_TRY(validateTemplate(t, 2.0 * tol) == Status::kOk ? Status::kOk : Status::kInvalidArgument);
    Prepared& p = m_templates[k];
    p.tmpl = t;
    for (std::size_t a = 0; a < kN; ++a) {
      for (std::size_t b = 0; b < kN; ++b) {
        p.lowSquared[a][b] = 0.0;
        p.highSquared[a][b] = -1.0;  // empty band for unused entries
        p.lowSquaredF[a][b] = 0.0F;
        p.highSquaredF[a][b] = -1.0F;
      }
    }
    for (std::size_t a = 0; a < t.count; ++a) {
      for (std::size_t b = 0; b < t.count; ++b) {
        if (a == b) continue;
        const double d = (t.p_model[a] - t.p_model[b]).norm();
        const double lo = d - tol;  // > 0: markers are at least 2 tol apart
        const double hi = d + tol;
        p.lowSquared[a][b] = lo * lo;
        p.highSquared[a][b] = hi * hi;
        p.lowSquaredF[a][b] = static_cast<float>(p.lowSquared[a][b]);
        p.highSquaredF[a][b] = static_cast<float>(p.highSquared[a][b]);
        if (d > maxDiameter) maxDiameter = d;
      }
    }
    for (std::size_t a = 0; a < t.count; ++a) {
      std::size_t m = 0;
      for (std::size_t b = a + 1; b < t.count; ++b) {
        // Insertion by distance; equal distances keep index order.
        std::size_t at = m;
        while (at > 0 && p.highSquared[a][p.byDistance[a][at - 1]] > p.highSquared[a][b]) {
          p.byDistance[a][at] = p.byDistance[a][at - 1];
          --at;
        }
        p.byDistance[a][at] = static_cast<std::uint8_t>(b);
        ++m;
      }
    }
  }
  // Triangles shared between templates: sides matching in sorted order
  // within 2 tol (the best correspondence of two triangles' sides is the
  // sorted one, so this catches every congruence up to the margin). Each
  // side of a false match is within tol of one template and within the
  // noise (taken as up to 2 tol) of the other: margin 3 tol.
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
          if (std::fabs(mine[x].side[0] - theirs[y].side[0]) <= 3.0 * tol &&
              std::fabs(mine[x].side[1] - theirs[y].side[1]) <= 3.0 * tol &&
              std::fabs(mine[x].side[2] - theirs[y].side[2]) <= 3.0 * tol) {
            m_templates[k].sharedTriangles |= std::uint64_t{1} << mine[x].index;
            m_templates[j].sharedTriangles |= std::uint64_t{1} << theirs[y].index;
          }
        }
      }
    }
  }
  m_settings = settings;
  m_count = count;
  const double r = maxDiameter + tol;
  m_neighbourRadiusSquared = r * r;
  return Status::kOk;
}

void MarkerLabeler::labelObject(std::size_t object, const MarkerFrame& frame, const LabelWorkspace& ws,
                                ObjectObservation* out) const {
  const Prepared& p = m_templates[object];
  Search s;
  s.low = p.lowSquared;
  s.high = p.highSquared;
  s.frame = &frame;
  s.n = p.tmpl.count;
  const std::size_t n = s.n;
  for (std::size_t anchor = 0; anchor + limits::kMinMarkersPerObject <= n; ++anchor) {
    if (n - anchor < s.bestCount) break;  // cannot reach the best any more
    s.anchor = anchor;
    for (std::size_t i = 0; i < frame.count; ++i) {
      if (!frame.valid[i]) continue;
      for (std::size_t b = 0; b < n; ++b) {
        s.assign[b] = -1;
        s.candidateCount[b] = 0;
      }
      s.assign[anchor] = static_cast<std::int16_t>(i);
      // Candidates for each later template marker: neighbours of i at the
      // right distance from it. Both lists are sorted by distance: merge.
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
          if (s.candidateCount[b] == limits::kMaxLabelCandidates) {
            s.overflow = true;
            continue;
          }
          if (s.candidateCount[b] == 0) ++withCandidates;
          s.candidates[b][s.candidateCount[b]++] = static_cast<std::int16_t>(nb->other);
        }
      }
      if (1 + withCandidates < m_settings.minMatchedMarkers || 1 + withCandidates < s.bestCount) continue;
      s.recurse(anchor + 1, 1);
    }
  }

  *out = ObjectObservation{};
  if (s.overflow || s.overflowTies) {
    out->outcome = LabelOutcome::kAmbiguous;
    return;
  }
  if (s.bestCount < m_settings.minMatchedMarkers) {
    out->outcome = LabelOutcome::kTooFewMarkers;
    return;
  }
  // Every equally good assignment must pass the rigid fit to count: a
  // mirror-image labelling matches all distances but not a rotation.
  for (std::size_t t = 0; t < s.tieCount && s.bestCount == limits::kMinMarkersPerObject; ++t) {
    std::size_t matched[3] = {0, 0, 0};
    std::size_t m = 0;
    for (std::size_t b = 0; b < n; ++b) {
      if (s.ties[t][b] >= 0) matched[m++] = b;
    }
    if ((p.sharedTriangles >> triangleIndex(matched[0], matched[1], matched[2])) & 1U) {
      out->outcome = LabelOutcome::kAmbiguous;
      return;
    }
  }
  ObjectObservation passing[limits::kMaxLabelTies];
  std::size_t passed = 0;
  ObjectObservation closestFailure;
  for (std::size_t t = 0; t < s.tieCount; ++t) {
    ObjectObservation candidate;
    fitAssignment(p, frame, s.ties[t], &candidate);
    if (candidate.seen()) {
      passing[passed++] = candidate;
    } else if (t == 0 || candidate.rmsResidual < closestFailure.rmsResidual) {
      closestFailure = candidate;  // reported when nothing passes
    }
  }
  if (passed == 0) {
    *out = closestFailure;
    return;
  }
  if (passed == 1) {
    *out = passing[0];
    return;
  }
  // Several fit. If they never disagree on a marker (subsets of one
  // labelling whose union broke the tolerance on some pair, e.g. skin
  // moving on a body), the labels are certain: use the union when it fits,
  // else the best-fitting one. Any disagreement is ambiguity.
  std::int16_t merged[kN];
  for (std::size_t b = 0; b < kN; ++b) merged[b] = -1;
  for (std::size_t t = 0; t < passed; ++t) {
    for (std::size_t b = 0; b < n; ++b) {
      const std::int16_t f = passing[t].frameIndex[b];
      if (f < 0) continue;
      if (merged[b] >= 0 && merged[b] != f) {
        out->outcome = LabelOutcome::kAmbiguous;
        return;
      }
      for (std::size_t c = 0; c < n; ++c) {
        if (c != b && merged[c] == f) {
          out->outcome = LabelOutcome::kAmbiguous;
          return;
        }
      }
      merged[b] = f;
    }
  }
  ObjectObservation unionFit;
  fitAssignment(p, frame, merged, &unionFit);
  if (unionFit.seen()) {
    *out = unionFit;
    return;
  }
  std::size_t bestFit = 0;
  for (std::size_t t = 1; t < passed; ++t) {
    if (passing[t].rmsResidual < passing[bestFit].rmsResidual) bestFit = t;
  }
  *out = passing[bestFit];
}

void MarkerLabeler::fitAssignment(const Prepared& p, const MarkerFrame& frame, const std::int16_t* assign,
                                  ObjectObservation* out) const {
  *out = ObjectObservation{};
  Eigen::Vector3d model[kN];
  Eigen::Vector3d observed[kN];
  std::size_t m = 0;
  for (std::size_t b = 0; b < p.tmpl.count; ++b) {
    out->frameIndex[b] = assign[b];
    if (assign[b] < 0) continue;
    model[m] = p.tmpl.p_model[b];
    observed[m] = position(frame, static_cast<std::size_t>(assign[b]));
    ++m;
  }
  out->matchedCount = m;
  RigidFitResult fit;
  const Status status = fitRigid(model, observed, m, m_settings.fit, &fit);
  out->rmsResidual = fit.rmsResidual;
  out->rotationSigma = fit.rotationSigma;
  if (status == Status::kOk) {
    out->outcome = LabelOutcome::kSeen;
    out->T_tracker_model = fit.T_observed_model;
  } else if (status == Status::kOutOfRange) {
    out->outcome = LabelOutcome::kResidualTooHigh;
  } else {
    out->outcome = LabelOutcome::kDegenerate;
  }
}

Status MarkerLabeler::label(const MarkerFrame& frame, LabelWorkspace* workspace, LabelResult* result) const {
  if (workspace == nullptr || result == nullptr) return Status::kInvalidArgument;
  result->objectCount = m_count;
  result->seenCount = 0;
  for (std::size_t k = 0; k < m_count; ++k) result->objects[k] = ObjectObservation{};
  if (frame.count > limits::kMaxMarkersPerFrame) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < frame.count; ++i) {
    if (!frame.valid[i]) continue;
    const Marker& mk = frame.markers[i];
    if (!std::isfinite(mk.x) || !std::isfinite(mk.y) || !std::isfinite(mk.z)) return Status::kInvalidArgument;
  }

  // Neighbour lists: count (pass 1), lay out, fill (pass 2, recomputing the
  // distances: cheaper than a pair buffer), sort each list by distance.
  LabelWorkspace& ws = *workspace;
  ws.neighbourCount = 0;
  std::uint16_t cursor[limits::kMaxMarkersPerFrame];
  for (std::size_t i = 0; i < frame.count; ++i) cursor[i] = 0;
  std::size_t total = 0;
  for (std::size_t i = 0; i < frame.count; ++i) {
    if (!frame.valid[i]) continue;
    for (std::size_t j = i + 1; j < frame.count; ++j) {
      if (!frame.valid[j] || distanceSquared(frame.markers[i], frame.markers[j]) > m_neighbourRadiusSquared) continue;
      total += 2;
      if (total > 2 * limits::kMaxLabelPairs) return Status::kCapacityExceeded;
      ++cursor[i];
      ++cursor[j];
    }
  }
  ws.neighbourOffset[0] = 0;
  for (std::size_t i = 0; i < frame.count; ++i) {
    ws.neighbourOffset[i + 1] = static_cast<std::uint16_t>(ws.neighbourOffset[i] + cursor[i]);
    cursor[i] = ws.neighbourOffset[i];
  }
  for (std::size_t i = 0; i < frame.count; ++i) {
    if (!frame.valid[i]) continue;
    for (std::size_t j = i + 1; j < frame.count; ++j) {
      if (!frame.valid[j]) continue;
      const double d2 = distanceSquared(frame.markers[i], frame.markers[j]);
      if (d2 > m_neighbourRadiusSquared) continue;
      const float d2f = static_cast<float>(d2);
      ws.neighbours[cursor[i]++] = LabelNeighbour{d2f, static_cast<std::uint16_t>(j), 0};
      ws.neighbours[cursor[j]++] = LabelNeighbour{d2f, static_cast<std::uint16_t>(i), 0};
    }
  }
  ws.neighbourCount = total;
  // Each list by ascending distance (insertion sort: lists are short and
  // it is stable, so equal distances keep index order).
  for (std::size_t i = 0; i < frame.count; ++i) {
    LabelNeighbour* list = ws.neighbours + ws.neighbourOffset[i];
    const std::size_t len = ws.neighbourOffset[i + 1] - ws.neighbourOffset[i];
    for (std::size_t x = 1; x < len; ++x) {
      const LabelNeighbour e = list[x];
      std::size_t at = x;
      while (at > 0 && list[at - 1].distanceSquared > e.distanceSquared) {
        list[at] = list[at - 1];
        --at;
      }
      list[at] = e;
    }
  }

  for (std::size_t k = 0; k < m_count; ++k) labelObject(k, frame, ws, &result->objects[k]);

  // A marker claimed by two seen objects: neither pose can be trusted.
  std::int16_t owner[limits::kMaxMarkersPerFrame];
  for (std::size_t i = 0; i < frame.count; ++i) owner[i] = -1;
  for (std::size_t k = 0; k < m_count; ++k) {
    const ObjectObservation& o = result->objects[k];
    if (!o.seen()) continue;
    for (std::size_t b = 0; b < kN; ++b) {
      if (o.frameIndex[b] < 0) continue;
      std::int16_t& w = owner[static_cast<std::size_t>(o.frameIndex[b])];
      w = w == -1 ? static_cast<std::int16_t>(k) : std::int16_t{-2};
    }
  }
  for (std::size_t k = 0; k < m_count; ++k) {
    ObjectObservation& o = result->objects[k];
    if (!o.seen()) continue;
    bool conflict = false;
    for (std::size_t b = 0; b < kN; ++b) {
      if (o.frameIndex[b] >= 0 && owner[static_cast<std::size_t>(o.frameIndex[b])] == -2) conflict = true;
    }
    if (conflict) {
      o = ObjectObservation{};
      o.outcome = LabelOutcome::kConflict;
    } else {
      ++result->seenCount;
    }
  }
  return Status::kOk;
}

}  // namespace namo::perception
